# Six lists of ten values: a million variants.
format: officebot-experiment/1
name: sweep-explosion
planner: ../../../assets/library/planner.yaml
library: ../../../assets/library/library.yaml
kind: abstract-tasks
params:
  tasks: ../../../experiments/paper/tasks/table1.yaml
  travel: [[0, 1, 1, 1, 1], [1, 0, 1, 1, 1], [1, 1, 0, 1, 1], [1, 1, 1, 0, 1], [1, 1, 1, 1, 0]]
sweep:
  fetch_steps: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  deliver_steps: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  max_steps: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  switch_slack_steps: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  deadline_unit_steps: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
  jitter: [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
