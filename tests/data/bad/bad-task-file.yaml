# Its task file has a key tasks do not have.
format: officebot-experiment/1
name: bad-task-file
planner: ../../../assets/library/planner.yaml
library: ../../../assets/library/library.yaml
kind: abstract-tasks
params:
  tasks: bad-tasks.yaml
  travel: [[0, 1, 1, 1, 1], [1, 0, 1, 1, 1], [1, 1, 0, 1, 1], [1, 1, 1, 0, 1], [1, 1, 1, 1, 0]]
