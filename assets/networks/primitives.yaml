# The motor primitives behaviours may drive (implemented by engine/sim), with their parameters.
# Speeds are wheel angular speeds in rad/s, as Webots' Khepera II motors take them
# (10 rad/s ≈ 75 mm/s with the 7.5 mm wheels; reference/khepera2.md). Signs: positive turns
# are counter-clockwise seen from above (to the robot's left). docs/networks.md explains each.
format: officebot-network/1
kind: primitives
doc: Motor primitives of the Khepera II-class robot.
primitives:
  - name: stop
    doc: Both wheels at rest.

  - name: forward
    doc: Both wheels at the same speed (straight ahead; negative speed backs up).
    parameters:
      - {name: speed, unit: rad/s, min: -10, max: 10, default: 5, doc: wheel speed}
      - {name: centre, unit: rad/s per m, min: 0, max: 2000, default: 0, doc: "while a doorway's passage is latched: steer towards the middle between the posts the side IR sensors see, this many rad/s per metre off it (0: off)"}

  - name: turn
    doc: Spin on the spot (left wheel at -speed, right wheel at +speed), optionally while creeping forward or back.
    parameters:
      - {name: speed, unit: rad/s, min: -10, max: 10, default: 3, doc: "wheel speed; > 0 turns left (counter-clockwise)"}
      - {name: forward, unit: rad/s, min: -10, max: 10, default: 0, doc: "added to both wheels: < 0 backs away while turning"}
      - {name: towards, values: [fixed, open], default: fixed, doc: "fixed: the sign of speed says the side; open: |speed| towards the side the IR sees less on when an obstacle ahead came into range"}

  - name: follow_wall
    doc: >-
      Keep a wall on one side at a set distance (read by that side's IR sensors) while moving on:
      the wheel speeds differ by gain times the distance error. With no wall in range, curve
      gently towards that side to find it again (for `lost` m after it was last in range; beside
      a doorway perception saw from the corridor, straight on across its gap).
    parameters:
      - {name: side, values: [left, right, search], default: right, doc: "which side the wall is kept on; search: the side perception chose for this target's search (right, or towards the wanted room's doorway when the robot has seen it before)"}
      - {name: distance, unit: m, min: 0.005, max: 0.1, default: 0.03, doc: wanted gap between the body and the wall}
      - {name: speed, unit: rad/s, min: 0, max: 10, default: 5, doc: mean wheel speed}
      - {name: gain, unit: rad/s per m, min: 0, max: 2000, default: 150, doc: wheel speed difference per metre of error}
      - {name: lost, unit: m, min: 0, max: 1000, default: 1000, doc: "no wall in range: curve towards the side only this far (odometry) after the wall was last in range, then straight on; beside a doorway seen from the corridor, straight on"}

  - name: approach_bearing
    doc: >-
      Steer to the bearing perception reports for a target (the wanted door's colour blob, the
      object, the brightest light, or the way out of the room the robot is in): the wheel speeds
      differ by gain times the bearing error, and the mean speed falls with cos(bearing) (the
      robot turns on the spot to a target beside or behind it). speed 0 turns on the spot to face
      it. Without a bearing (target out of view) turn on the spot towards the side it was last
      seen, at `speed` (or 2 rad/s when speed is 0).
    parameters:
      - {name: target, values: [door, object, light, exit, open, corridor], default: door, doc: "whose bearing to steer to (exit: the door of the room the robot is in; open: away from what the IR sees, while stuck; corridor: the corridor's floor seen ahead through the doorway, while corridor-ahead holds)"}
      - {name: speed, unit: rad/s, min: 0, max: 10, default: 4, doc: mean wheel speed}
      - {name: gain, unit: rad/s per rad, min: 0, max: 100, default: 6, doc: wheel speed difference per radian of bearing error}
      - {name: centre, unit: rad/s per m, min: 0, max: 2000, default: 0, doc: "while a doorway's passage is latched: steer towards the middle between the posts the side IR sensors see, this many rad/s per metre off it (0: off)"}

  - name: follow_light
    doc: >-
      Phototaxis with the light sensors: the wheel speeds differ by gain times the normalised
      left-right difference of the light readings ((L - R) / (L + R), in [-1, 1]).
    parameters:
      - {name: speed, unit: rad/s, min: 0, max: 10, default: 4, doc: mean wheel speed (0 turns on the spot towards the light)}
      - {name: gain, unit: rad/s, min: 0, max: 20, default: 5, doc: wheel speed difference at a full left-right imbalance}

  - name: arm_down
    doc: Lower the gripper arm, fingers open; wheels stopped.

  - name: arm_up
    doc: Raise the gripper arm; wheels stopped.

  - name: grip
    doc: Close the fingers on what is between them, then raise the arm; wheels stopped.

  - name: release
    doc: Lower the arm, then open the fingers; wheels stopped.
