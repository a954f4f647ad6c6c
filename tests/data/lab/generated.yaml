# Deliveries in generated offices (docs/office.md, "Generated offices") for
# tests/app/office_cli_test.cpp: an L office named by its parameters, a variant in a T office,
# and a sweep over the L office's seed; 150 steps each (the robot is still leaving the corridor).
format: officebot-experiment/1
name: generated-test
robot: ../../../assets/robots/khepera2.yaml
modules: ../../../assets/networks/paper.yaml
kind: delivery
seed: 5
repetitions: 2
params:
  perception: ../../../assets/networks/perception.yaml
  office: {corridor: L, rooms: 5, seed: 3}
  from: random
  to: random
  start: corridor
  max_steps: 150
variants:
  - name: l-office
  - name: t-office
    params: {office: {corridor: T, rooms: 4}}
sweep:
  office.seed: [3, 4]
tables:
  - id: generated-test-steps
    type: summary
    metric: steps
figures:
  - id: generated-test-path
    type: trajectory
    title: "A delivery in a generated L office"
    variant: l-office@office.seed=3
    run: 0
