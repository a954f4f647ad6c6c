# A tiny planner episode for tests/app/lab_kinds_test.cpp: two tasks, capped at 1,500 steps.
format: officebot-experiment/1
name: tasks-test
office: ../../../assets/office/office.yaml
robot: ../../../assets/robots/khepera2.yaml
modules: ../../../assets/networks/paper.yaml
planner: ../../../assets/library/planner.yaml
library: ../../../assets/library/library.yaml
kind: tasks
seed: 5
repetitions: 1
params:
  tasks: two_tasks.yaml
  perception: ../../../assets/networks/perception.yaml
  adjustment: true
  start: corridor
  start_jitter: {xy: 0.01, heading: 5}
  max_steps: 1500
  trace: true
figures:
  - id: tasks-test-timeline
    type: timeline
    variant: default
    run: 0
  - id: tasks-test-path
    type: trajectory
    title: "Two tasks, 1,500 steps"
