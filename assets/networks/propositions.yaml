# The propositions the behaviour networks read, computed each step by perception (camera, IR,
# light sensors, gripper) or derived here from others. "Wanted", "target" and "goal room" are
# relative to the parameters the active task module was bound with (e.g. go-to-room room: 2):
# perception reads them from the decision. Derived propositions are computed in order after
# the observed ones (ModuleSet::step does it); they may only use propositions declared above.
format: officebot-network/1
kind: propositions
doc: Propositions of the paper's office delivery robot.
propositions:
  # The wanted door (its frame has the target room's colour; a closed door is black).
  - {name: door-seen, source: camera, doc: "the wanted door's colour is visible in the camera image"}
  - {name: door-centred, source: camera, doc: "the wanted door's colour blob is near the image centre (bearing within a tolerance)"}
  - {name: door-near, source: camera, doc: "the wanted door is close: its blob is large, or the front IR sees its posts"}
  - {name: door-closed, source: camera, doc: "the wanted door is closed (black panel where its colour was expected); read by the planner"}
  - {name: door-passed, source: odometry, doc: "the robot has just crossed the wanted doorway"}
  # Where the robot is (relative to the target room).
  - {name: in-corridor, source: camera, doc: "the robot is in the corridor (corridor floor colour below the camera)"}
  - {name: in-room, source: camera, doc: "the robot is inside the wanted room (its floor colour below the camera)"}
  - {name: at-goal-room, source: camera, doc: "in the wanted room and clear of its doorway: the go-to-room sub-goal is reached"}
  # Light (the object sits under its room's light).
  - {name: light-seen, source: light, doc: "some light sensor reads above the ambient level"}
  - {name: light-ahead, source: light, doc: "the front light sensors read the most"}
  - {name: under-light, source: light, doc: "light readings above the 'under the lamp' level"}
  # Objects and the gripper.
  - {name: object-near, source: gripper, doc: "an object is within reach of the gripper (front IR or presence sensor)"}
  - {name: object-held, source: gripper, doc: "the gripper holds an object (presence sensor between closed fingers)"}
  - {name: arm-down, source: gripper, doc: "the gripper arm is lowered"}
  - {name: object-handled, source: planner, doc: "find-objects sub-goal reached: fetch: the object is held; deliver: it was released under the light"}
  # Obstacles (IR): close enough to need avoiding (about 2 cm), on each side.
  - {name: obstacle-front, source: ir, doc: "front IR sensors (2, 3) read an obstacle within the danger distance"}
  - {name: obstacle-left, source: ir, doc: "left IR sensors (0, 1) read an obstacle within the danger distance"}
  - {name: obstacle-right, source: ir, doc: "right IR sensors (4, 5) read an obstacle within the danger distance"}
  # Walls in following range (farther than the danger distance, within about 6 cm).
  - {name: wall-left, source: ir, doc: "a wall is in following range on the left (sensor 0), not dangerously close"}
  - {name: wall-right, source: ir, doc: "a wall is in following range on the right (sensor 5), not dangerously close"}
  # Progress.
  - {name: corridor-ahead, source: camera, doc: "in a room that is not the wanted one, the floor ahead is mostly the corridor's (seen through the doorway) and the front IR sees nothing near: the way out lies straight ahead"}
  - {name: person-ahead, source: camera, doc: "the IR senses an obstacle near while the camera shows a person close by (the people's colour, a blob at least person_ahead_width wide): a person, who steps aside when waited for"}
  - {name: stuck, source: odometry, doc: "going to a room, the odometry has hardly moved for a while (pinned, rocking between behaviours): escape towards the most open side"}
  # Derived.
  - {name: path-clear, derived: {none_of: [obstacle-front, obstacle-left, obstacle-right]}, doc: "no obstacle near"}
  - {name: hand-empty, derived: {not: object-held}, doc: "the gripper holds nothing"}
  - {name: in-other-room, derived: {none_of: [in-corridor, in-room]}, doc: "in a room that is not the wanted one"}
  - {name: moving, derived: {not: stuck}, doc: "not stuck"}
