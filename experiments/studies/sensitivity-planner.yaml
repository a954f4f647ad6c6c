# Sensitivity of the planner's sequence adjustment to its two main thresholds (trial kind
# abstract-tasks): the Eq. (5) slack threshold (switch_slack_steps) against the deadline unit
# (deadline_unit_steps), with adjustment on, on Table 1's tasks and the sub-goal costs measured in
# the simulator (as experiments/studies/table1-optimal.yaml), 10 seeded +-20 % cost jitters per
# cell. Heat maps of the mean steps and of the number of Eq. (5) switches. Runs in seconds:
#   officebot run experiments/studies/sensitivity-planner.yaml --out out/sensitivity-planner
# The behaviour networks' weights are swept over simulator episodes in
# experiments/studies/sensitivity-network.yaml.
format: officebot-experiment/1
name: sensitivity-planner
description: >-
  Table 1's tasks through the planner with sequence adjustment, sweeping the Eq. (5) slack
  threshold and the deadline unit, on sub-goal costs measured in the simulator.
planner: ../../assets/library/planner.yaml
library: ../../assets/library/library.yaml
kind: abstract-tasks
seed: 2012
repetitions: 10
params:
  tasks: ../paper/tasks/table1.yaml
  rooms: [1, 2, 3, 4]
  travel:
    - [0, 575, 942, 2245, 1097]
    - [575, 0, 1418, 2698, 4004]
    - [942, 2316, 0, 2402, 1204]
    - [2245, 1504, 1939, 0, 2050]
    - [1097, 3700, 1033, 2928, 0]
  fetch_steps: 396
  deliver_steps: 301
  jitter: 0.2
  adjustment: true
  max_steps: 200000
  trace: false
sweep:
  switch_slack_steps: [0, 1000, 2500, 5000, 10000]
  deadline_unit_steps: [1000, 2500, 5000, 10000]
tables:
  - id: sensitivity-steps
    title: "Steps for Table 1's tasks per (slack threshold, deadline unit)"
    type: summary
    metric: steps
figures:
  - id: sensitivity-steps-heatmap
    type: heatmap
    title: "Mean steps for Table 1's tasks (adjustment on, 10 seeds per cell)"
    metric: steps
    x: switch_slack_steps
    y: deadline_unit_steps
  - id: sensitivity-switches-heatmap
    type: heatmap
    title: "Mean Eq. (5) switches per episode"
    metric: switches
    x: switch_slack_steps
    y: deadline_unit_steps
