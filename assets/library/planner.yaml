# The deliberative planner's parameters (paper, §2.2: Eq. (3)-(5), user feedback, exceptions).
# The forms, the reasoning behind each default and every key: docs/planner.md.
format: officebot-planner/1
description: defaults for the paper's office and Table 1
# false = the paper's "without sequence adjustment" baseline (plain priority order).
adjustment: true
# Table 1's deadlines (1, 2, 3) are read in this unit: deadline 1 = 1000 steps = 32 s at 32 ms.
deadline_unit_steps: 1000
# t_max = max_deadline * deadline_unit_steps normalises the remaining time in Eq. (3).
max_deadline: 5
# The queue holds at most this many commands; also O_max in Eq. (3).
max_queue: 10
priority:
  w_time: 1.0        # Eq. (3): weight of 1 - t_i / t_max
  w_order: 0.1       # Eq. (3): weight of 1 - O_i / O_max (below one deadline unit: breaks ties)
  w_position: 0.3    # Eq. (4): bonus when From(i) is the robot's room (worth 1.5 deadline units)
feedback:
  critical: 10.0     # f(S) after Critical: above any task without it
  minor: -0.5        # f(S) after Minor: 2.5 deadline units later
  wait_steps: 0      # hold of a Wait that gives no duration; 0 = until the user releases it
  timeout_steps: 1000  # an unknown command type waits this long for the user's sequence
# Eq. (5): switch to a task starting in the robot's room only if the task in progress has more
# than this many steps left before its deadline.
switch_slack_steps: 500
# The Khepera II gripper holds one object.
carry_capacity: 1
exceptions:
  retry_delay_steps: 300   # a task that met an exception (and a closed door's room) waits this long
  max_attempts: 3          # ... and is reported failed at its third exception
budgets:                   # steps a module may run before the planner gives up on its sub-goal
  go-to-room: 6000
  find-objects: 1500
