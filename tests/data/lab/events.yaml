# A planner episode with scripted events for tests/app/lab_kinds_test.cpp: doors and feedback
# within 150 steps, to check the timeline's event marks.
format: officebot-experiment/1
name: events-test
office: ../../../assets/office/office.yaml
robot: ../../../assets/robots/khepera2.yaml
modules: ../../../assets/networks/paper.yaml
planner: ../../../assets/library/planner.yaml
library: ../../../assets/library/library.yaml
kind: tasks
seed: 5
repetitions: 1
params:
  tasks: events_tasks.yaml
  perception: ../../../assets/networks/perception.yaml
  start: corridor
  max_steps: 150
