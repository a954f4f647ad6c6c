# A tiny delivery experiment for tests/app/lab_kinds_test.cpp: 2 -> 1 from the corridor, capped at
# 600 steps (the robot is still looking for room 2's door then), and a variant with random rooms
# and a random free start, and one with the monolithic network; two trials each.
format: officebot-experiment/1
name: delivery-test
office: ../../../assets/office/office.yaml
robot: ../../../assets/robots/khepera2.yaml
modules: ../../../assets/networks/paper.yaml
kind: delivery
seed: 17
repetitions: 2
params:
  perception: ../../../assets/networks/perception.yaml
  from: 2
  to: 1
  start: corridor
  max_steps: 600
variants:
  - name: corridor
  - name: random
    params: {from: random, to: random, start: random, start_area: anywhere, trace: true}
  - name: monolithic
    params: {modules: ../../../assets/networks/monolithic.yaml}
tables:
  - id: delivery-test-steps
    type: summary
    metric: steps
figures:
  - id: delivery-test-path
    type: trajectory
    title: "2 -> 1 from the corridor, 600 steps"
    variant: corridor
    run: 0
  - id: delivery-test-runs
    type: trajectory
    title: "Random deliveries: both runs"
    variant: random
    runs: [min, max]
    colour_by: run
