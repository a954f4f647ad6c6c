# Issue 18, item 4: random deliveries under every lighting preset of the renderer, beside today's
# lighting, on the same seeds (each variant runs the same 60 trials: rooms, starts and noise are
# drawn from the trial's seed, not from the light). Only what the camera sees changes: the physics,
# the IR and the light sensors are the same in every variant. Issue 18's target: success within
# 3 points of `default`'s under every preset.
#   officebot run experiments/studies/lighting-deliveries.yaml --out results/lighting-deliveries
format: officebot-experiment/1
name: lighting-deliveries
description: >-
  60 random deliveries in the built-in office from random free starts under each lighting preset
  (docs/rendering.md, "Lighting presets") and under default and headlight with a black background;
  success, steps and path over the path oracle's, paired on the same seeds.
office: ../../assets/office/office.yaml
robot: ../../assets/robots/khepera2.yaml
modules: ../../assets/networks/paper.yaml
kind: delivery
seed: 2012
repetitions: 60
params:
  perception: ../../assets/networks/perception.yaml
  camera_every: 4          # a frame every 4th step (7.8 Hz): docs/performance.md, "The camera rate"
  from: random
  to: random
  start: random
  start_area: anywhere
  max_steps: 12000
variants:
  - {name: default, params: {lighting: default}}
  - {name: flat, params: {lighting: flat}}
  - {name: lambert, params: {lighting: lambert}}
  - {name: headlight, params: {lighting: headlight}}
  - {name: shadows, params: {lighting: shadows}}
  - {name: specular, params: {lighting: specular}}
  - {name: dim, params: {lighting: dim}}
  - {name: default-black, params: {lighting: default, background: black}}
  - {name: headlight-black, params: {lighting: headlight, background: black}}
tables:
  - id: lighting-deliveries-success
    title: "Deliveries that arrived, per lighting (share of 60)"
    type: summary
    metric: success
    decimals: 3
  - id: lighting-deliveries-steps
    title: "Steps per delivery"
    type: summary
    metric: steps
  - id: lighting-deliveries-path-ratio
    title: "Driven path length / the oracle's shortest collision-free path"
    type: summary
    metric: path_ratio
    decimals: 3
