# A number far out of range.
format: officebot-experiment/1
name: huge-number
planner: ../../../assets/library/planner.yaml
library: ../../../assets/library/library.yaml
kind: abstract-tasks
params:
  tasks: ../../../experiments/paper/tasks/table1.yaml
  travel: [[0, 1, 1, 1, 1], [1, 0, 1, 1, 1], [1, 1, 0, 1, 1], [1, 1, 1, 0, 1], [1, 1, 1, 1, 0]]
repetitions: 1e300
