# Deliveries in the built-in office, issue 15's measure (docs/experiments.md, "Table 2 over ten
# seeds"): Table 2's 30 random deliveries (random rooms, random free start anywhere, any heading)
# drawn under ten seeds, 2012-2021: 300 deliveries, each measured against the path oracle. The
# first five sets are Table 2's (experiments/paper/table2.yaml). About 100 s on two cores:
#   officebot run experiments/studies/deliveries.yaml --out out/deliveries --jobs 2
format: officebot-experiment/1
name: deliveries
description: >-
  Issue 15's yardstick in the built-in office: 300 random deliveries (Table 2's set of 30 under
  ten seeds) from random free starts, their outcomes and failure reasons, and their driven length
  and steps over the path oracle's.
office: ../../assets/office/office.yaml
robot: ../../assets/robots/khepera2.yaml
modules: ../../assets/networks/paper.yaml
kind: delivery
seed: 2012
repetitions: 30
params:
  perception: ../../assets/networks/perception.yaml
  camera_every: 4          # a frame every 4th step (7.8 Hz): docs/performance.md, "The camera rate"
  from: random
  to: random
  start: random
  start_area: anywhere
  max_steps: 12000
  trace: false
# Ten sets of 30: other rooms, starts and noise under each seed.
variants:
  - {name: seed-2012, seed: 2012}
  - {name: seed-2013, seed: 2013}
  - {name: seed-2014, seed: 2014}
  - {name: seed-2015, seed: 2015}
  - {name: seed-2016, seed: 2016}
  - {name: seed-2017, seed: 2017}
  - {name: seed-2018, seed: 2018}
  - {name: seed-2019, seed: 2019}
  - {name: seed-2020, seed: 2020}
  - {name: seed-2021, seed: 2021}
tables:
  - id: deliveries-outcomes
    title: "Deliveries per set of 30 (done / timed out / failed)"
    type: outcomes
    metric: status
  - id: deliveries-reasons
    title: "Why deliveries did not succeed (none: delivered)"
    type: outcomes
    metric: failed_reason
  - id: deliveries-path-ratio
    title: "Driven path length / the oracle's shortest collision-free path"
    type: summary
    metric: path_ratio
    decimals: 3
  - id: deliveries-steps-ratio
    title: "Steps / the oracle's steps at the cruise speed"
    type: summary
    metric: steps_ratio
    decimals: 3
  - id: deliveries-steps
    title: "Steps per delivery"
    type: summary
    metric: steps
