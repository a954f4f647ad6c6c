# An asset that does not exist.
format: officebot-experiment/1
name: missing-file
planner: ../../../assets/library/nowhere.yaml
library: ../../../assets/library/library.yaml
kind: abstract-tasks
params:
  tasks: ../../../experiments/paper/tasks/table1.yaml
  travel: [[0, 1, 1, 1, 1], [1, 0, 1, 1, 1], [1, 1, 0, 1, 1], [1, 1, 1, 0, 1], [1, 1, 1, 1, 0]]
