# The propositions the behaviour networks read, computed each step by perception (camera, IR,
# light sensors, gripper) or derived here from others. The observed ones are registered by name
# with their source and meaning (the engine's: engine/behaviour/src/catalog.cpp declares them,
# engine/perception computes them; a downstream project adds its own by a registration call,
# docs/extending.md); this file lists them by name. "Wanted", "target" and "goal room" are
# relative to the parameters the active task module was bound with (e.g. go-to-room room: 2):
# perception reads them from the decision. Derived propositions are computed in order after
# the observed ones (ModuleSet::step does it); they may only use propositions declared above.
format: officebot-network/1
kind: propositions
doc: Propositions of the paper's office delivery robot.
propositions:
  # The wanted door (its frame has the target room's colour; a closed door is black).
  - door-seen
  - door-centred
  - door-near
  - door-closed
  - door-passed
  # Where the robot is (relative to the target room).
  - in-corridor
  - in-room
  - at-goal-room
  # Light (the object sits under its room's light).
  - light-seen
  - light-ahead
  - under-light
  # Objects and the gripper.
  - object-near
  - object-held
  - arm-down
  - object-handled
  # Obstacles (IR): close enough to need avoiding (about 2 cm), on each side.
  - obstacle-front
  - obstacle-left
  - obstacle-right
  # Walls in following range (farther than the danger distance, within about 6 cm).
  - wall-left
  - wall-right
  # Progress.
  - corridor-ahead
  - person-ahead
  - stuck
  # Derived.
  - {name: path-clear, derived: {none_of: [obstacle-front, obstacle-left, obstacle-right]}, doc: "no obstacle near"}
  - {name: hand-empty, derived: {not: object-held}, doc: "the gripper holds nothing"}
  - {name: in-other-room, derived: {none_of: [in-corridor, in-room]}, doc: "in a room that is not the wanted one"}
  - {name: moving, derived: {not: stuck}, doc: "not stuck"}
