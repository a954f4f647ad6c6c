# A trial kind the program does not have.
format: officebot-experiment/1
name: unknown-kind
planner: ../../../assets/library/planner.yaml
library: ../../../assets/library/library.yaml
kind: teleport
params:
  tasks: ../../../experiments/paper/tasks/table1.yaml
  travel: [[0, 1, 1, 1, 1], [1, 0, 1, 1, 1], [1, 1, 0, 1, 1], [1, 1, 1, 0, 1], [1, 1, 1, 1, 0]]
