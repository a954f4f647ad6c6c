# Part of identity.yaml: planner episodes of two tasks (kind tasks), with and without adjustment.
format: officebot-experiment/1
name: identity-tasks
office: ../../../assets/office/office.yaml
robot: ../../../assets/robots/khepera2.yaml
modules: ../../../assets/networks/paper.yaml
planner: ../../../assets/library/planner.yaml
library: ../../../assets/library/library.yaml
kind: tasks
seed: 29
repetitions: 3
params:
  tasks: two_tasks.yaml
  perception: ../../../assets/networks/perception.yaml
  start: corridor
  start_jitter: {xy: 0.02, heading: 10}
  max_steps: 2000
  trace: true
variants:
  - {name: adjustment, params: {adjustment: true}}
  - {name: no-adjustment, params: {adjustment: false}}
tables:
  - id: identity-tasks-steps
    type: compare
    metric: steps
    baseline: no-adjustment
    treatment: adjustment
figures:
  - id: identity-tasks-timeline
    type: timeline
    variant: adjustment
    run: 0
