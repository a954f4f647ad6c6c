# A 2-D sweep of the planner's parameters on Table 1's tasks in the abstract office (trial kind
# abstract-tasks): the Eq. (5) slack threshold against the deadline unit, with adjustment on, 10
# seeded travel-cost jitters per cell. Draws a heat map of the mean step count. Runs in seconds:
#   officebot run experiments/examples/abstract-sweep.yaml --out out/abstract-sweep
format: officebot-experiment/1
name: abstract-sweep
description: >-
  Table 1's tasks through the planner with sequence adjustment, sweeping the Eq. (5) slack threshold
  (switch_slack_steps) and the deadline unit (deadline_unit_steps).
planner: ../../assets/library/planner.yaml
library: ../../assets/library/library.yaml
kind: abstract-tasks
seed: 5
repetitions: 10
params:
  tasks: ../paper/tasks/table1.yaml
  rooms: [1, 2, 3, 4]
  travel:
    - [0, 100, 100, 100, 100]
    - [100, 0, 200, 150, 250]
    - [100, 200, 0, 250, 150]
    - [100, 150, 250, 0, 200]
    - [100, 250, 150, 200, 0]
  jitter: 0.2
  adjustment: true
  max_steps: 20000
sweep:
  switch_slack_steps: [0, 250, 500, 1000, 2000]
  deadline_unit_steps: [250, 500, 1000, 2000]
tables:
  - id: sweep-steps
    title: "Steps for Table 1's tasks per (slack threshold, deadline unit)"
    type: summary
    metric: steps
figures:
  - id: sweep-heatmap
    type: heatmap
    title: "Mean steps for Table 1's tasks (adjustment on, 10 seeds per cell)"
    metric: steps
    x: switch_slack_steps
    y: deadline_unit_steps
