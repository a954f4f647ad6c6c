# Table 1's seven tasks through the deliberative planner without the simulator (trial kind
# abstract-tasks): sequence adjustment off vs on, 30 seeds. Each seed jitters the travel costs by up
# to +-20 % (trial i of both variants shares its seed, so the comparison is paired). Runs in seconds:
#   officebot run experiments/examples/abstract-table1.yaml --out out/abstract-table1
# The paper's numbers come from its simulator (3,956 vs 3,264 steps); this abstract office is
# smaller and its costs are made up, so only the direction and rough size of the reduction compare.
format: officebot-experiment/1
name: abstract-table1
description: >-
  Table 1 (seven delivery tasks) in the abstract office: the planner with and without sequence
  adjustment (Eq. (4)-(5)), 30 seeded jitters of the travel costs.
planner: ../../assets/library/planner.yaml
library: ../../assets/library/library.yaml
kind: abstract-tasks
seed: 2012
repetitions: 30
params:
  tasks: ../paper/tasks/table1.yaml
  rooms: [1, 2, 3, 4]
  # steps of go-to-room, row = from, column = to (0 = corridor): rooms 1, 2 north and 3, 4 south
  # of the corridor; across 150, along 200, diagonally 250, corridor to a room 100.
  travel:
    - [0, 100, 100, 100, 100]
    - [100, 0, 200, 150, 250]
    - [100, 200, 0, 250, 150]
    - [100, 150, 250, 0, 200]
    - [100, 250, 150, 200, 0]
  fetch_steps: 50
  deliver_steps: 50
  start_room: 0
  jitter: 0.2
  max_steps: 20000
variants:
  - name: no-adjustment
    description: plain priority order (Eq. (3) plus feedback), the paper's baseline
    params: {adjustment: false}
  - name: adjustment
    description: Eq. (4) position bonus and Eq. (5) switches
    params: {adjustment: true}
tables:
  - id: table1
    title: "Table 1: steps to complete the seven tasks, without and with sequence adjustment"
    type: compare
    metric: steps
    baseline: no-adjustment
    treatment: adjustment
  - id: table1-outcomes
    title: "Table 1: outcome of each trial"
    type: outcomes
    metric: outcome
paper:
  table1:
    no-adjustment: 3956
    adjustment: 3264
    source: Yoon & Cho (2012), Table 1 and section 3.2 (simulated Khepera II, Webots)
figures:
  - id: table1-steps
    type: bars
    title: "Steps for Table 1's tasks (mean, 95 % CI) beside the paper's"
    metric: steps
    paper: table1
  - id: table1-histogram
    type: histogram
    title: "Steps for Table 1's tasks over 30 seeds"
    metric: steps
    bins: 12
  - id: table1-timeline-adjustment
    type: timeline
    title: "Module timeline with adjustment (median run)"
    variant: adjustment
    run: median
  - id: table1-timeline-plain
    type: timeline
    title: "Module timeline without adjustment (median run)"
    variant: no-adjustment
    run: median
