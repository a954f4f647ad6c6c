# Part of experiments/studies/sensitivity-network.yaml: goal weight w_g x selection threshold θ.
format: officebot-experiment/1
name: sensitivity-goal-threshold
description: >-
  The goal weight w_g of Eq. (1) against the selection threshold θ, every module, 10 random
  corridor deliveries per cell.
office: ../../../assets/office/office.yaml
robot: ../../../assets/robots/khepera2.yaml
modules: ../../../assets/networks/paper.yaml
kind: delivery
seed: 2012
repetitions: 10
params:
  perception: ../../../assets/networks/perception.yaml
  from: random
  to: random
  start: random
  start_area: corridor
  max_steps: 12000
  network: {goal: 1.5, threshold: 0.5}
sweep:
  network.goal: [0.5, 1.5, 4.5]
  network.threshold: [0.25, 0.5, 2.0]
tables:
  - id: sensitivity-goal-threshold-steps
    title: "Steps per delivery per (goal weight, threshold)"
    type: summary
    metric: steps
figures:
  - id: sensitivity-goal-threshold-success
    type: heatmap
    title: "Success rate per (goal weight w_g, threshold θ)"
    metric: success
    x: network.goal
    y: network.threshold
  - id: sensitivity-goal-threshold-steps-heatmap
    type: heatmap
    title: "Mean steps per (goal weight w_g, threshold θ)"
    metric: steps
    x: network.goal
    y: network.threshold
