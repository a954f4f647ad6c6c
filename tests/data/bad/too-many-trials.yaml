# 2 variants x 1,000,000 repetitions.
format: officebot-experiment/1
name: too-many-trials
planner: ../../../assets/library/planner.yaml
library: ../../../assets/library/library.yaml
kind: abstract-tasks
params:
  tasks: ../../../experiments/paper/tasks/table1.yaml
  travel: [[0, 1, 1, 1, 1], [1, 0, 1, 1, 1], [1, 1, 0, 1, 1], [1, 1, 1, 0, 1], [1, 1, 1, 1, 0]]
repetitions: 1000000
variants:
  - {name: a}
  - {name: b}
