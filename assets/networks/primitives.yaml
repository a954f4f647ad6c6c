# The motor primitives behaviours may drive. Each is registered by name with its parameters
# (name, type, range, default, doc) and its control law: the engine's in engine/sim
# (declared in engine/behaviour/src/catalog.cpp, implemented in engine/sim/src/primitives.cpp),
# a downstream project's by a registration call (docs/extending.md). This file lists the ones the
# module set uses, by name; `officebot networks` and docs/networks.md show their parameters.
format: officebot-network/1
kind: primitives
doc: Motor primitives of the Khepera II-class robot.
primitives:
  - stop
  - forward
  - turn
  - follow_wall
  - approach_bearing
  - follow_light
  - arm_down
  - arm_up
  - grip
  - release
