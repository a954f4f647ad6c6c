# The file ends inside a flow sequence.
format: officebot-experiment/1
name: truncated
planner: ../../../assets/library/planner.yaml
library: ../../../assets/library/library.yaml
kind: abstract-tasks
params:
  tasks: ../../../experiments/paper/tasks/table1.yaml
  travel: [[0, 1, 1, 1, 1], [1, 0, 1, 1, 1], [1, 1, 0, 1, 1], [1, 1, 1, 0, 1], [1, 1, 1, 1, 0]]
sweep:
  jitter: [0, 0.1,
