# Part of experiments/studies/sensitivity-network.yaml: successor weight w_s x conflictor weight w_c.
format: officebot-experiment/1
name: sensitivity-spreading
description: >-
  The successor weight w_s of Eq. (2) against the conflictor weight w_c, every module, 10 random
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
  network: {successor: 0.5, conflictor: 0.5}
sweep:
  network.successor: [0.1, 0.5, 0.9]
  network.conflictor: [0.1, 0.5, 0.9]
tables:
  - id: sensitivity-spreading-steps
    title: "Steps per delivery per (successor weight, conflictor weight)"
    type: summary
    metric: steps
figures:
  - id: sensitivity-spreading-success
    type: heatmap
    title: "Success rate per (successor weight w_s, conflictor weight w_c)"
    metric: success
    x: network.successor
    y: network.conflictor
  - id: sensitivity-spreading-steps-heatmap
    type: heatmap
    title: "Mean steps per (successor weight w_s, conflictor weight w_c)"
    metric: steps
    x: network.successor
    y: network.conflictor
