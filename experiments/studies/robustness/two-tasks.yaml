# Two deliveries for the planner cases of experiments/studies/robustness.yaml (no scripted
# events: the faults come from the experiment's `faults` param).
format: officebot-tasks/1
name: two-tasks
description: Task 1 from room 1 to room 2, then task 2 from room 3 to room 4.
tasks:
  - {id: 1, user: ann, type: deliver, deadline: 1, departure: 1, destination: 2}
  - {id: 2, user: bob, type: deliver, deadline: 2, departure: 3, destination: 4}
