# The optimal baseline for Table 1 (trial kind abstract-tasks): the best order of the seven
# deliveries by exhaustive search over the 5,040 orders (`order: optimal`), beside the planner's
# order without and with sequence adjustment, all on the same travel costs. The costs were measured
# in the simulator: the mean steps of each sub-goal over the 24 corridor deliveries of
# tests/sim/delivery_pairs_test.cpp (12 ordered room pairs x seeds 1 and 2, 2026-12-13):
#   travel[0][k]  go-to-room k from the corridor start; travel[a][b]  go-to-room b from room a
#   (with the parcel); fetch_steps, deliver_steps  find-objects fetch / deliver.
# Each seed jitters every cost by up to +-20 % (trial i of the three variants shares its seed).
#   officebot run experiments/studies/table1-optimal.yaml --out out/table1-optimal
format: officebot-experiment/1
name: table1-optimal
description: >-
  Table 1's seven tasks: the exhaustive-search optimum against the planner without and with
  sequence adjustment, on travel costs measured in the simulator, 30 seeded jitters.
planner: ../../assets/library/planner.yaml
library: ../../assets/library/library.yaml
kind: abstract-tasks
seed: 2012
repetitions: 30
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
  start_room: 0
  jitter: 0.2
  max_steps: 200000
  trace: false
variants:
  - name: optimal
    description: the best order by exhaustive search (deadlines ignored)
    params: {order: optimal}
  - name: no-adjustment
    description: the planner, plain priority order (the paper's baseline)
    params: {adjustment: false}
  - name: adjustment
    description: the planner with Eq. (4)-(5)
    params: {adjustment: true}
tables:
  - id: optimal-vs-plain
    title: "Steps above the optimum: the planner without adjustment"
    type: compare
    metric: steps
    baseline: no-adjustment
    treatment: optimal
  - id: optimal-vs-adjusted
    title: "Steps above the optimum: the planner with adjustment"
    type: compare
    metric: steps
    baseline: adjustment
    treatment: optimal
figures:
  - id: optimal-bars
    type: bars
    title: "Steps for Table 1's tasks: optimum, planner without and with adjustment (mean, 95 % CI)"
    metric: steps
