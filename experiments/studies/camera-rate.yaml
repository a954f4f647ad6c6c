# How often the camera must look (trial kind delivery, param camera_every): the same 20 random
# deliveries from random corridor starts with a frame every step (31 Hz at 32 ms steps), every
# 2nd, every 4th (the paper's experiments' rate) and every 8th step; between frames perception
# reads the last frame's findings from the pose it was taken at (the IR and light sensors are
# read every step). Success and steps per rate, paired by seed (docs/performance.md, "The camera
# rate"). About 30 s on two cores:
#   officebot run experiments/studies/camera-rate.yaml --out out/camera-rate
format: officebot-experiment/1
name: camera-rate
description: >-
  The camera every step, every 2nd, 4th and 8th step: success rate and steps of the same 20 random
  corridor deliveries.
office: ../../assets/office/office.yaml
robot: ../../assets/robots/khepera2.yaml
modules: ../../assets/networks/paper.yaml
kind: delivery
seed: 2012
repetitions: 20
params:
  perception: ../../assets/networks/perception.yaml
  from: random
  to: random
  start: random
  start_area: corridor
  max_steps: 12000
variants:
  - name: every-step
    params: {camera_every: 1}
  - name: every-2nd
    params: {camera_every: 2}
  - name: every-4th
    params: {camera_every: 4}
  - name: every-8th
    params: {camera_every: 8}
tables:
  - id: camera-rate-steps-2
    title: "Steps per delivery: camera every 2nd step vs every step"
    type: compare
    metric: steps
    baseline: every-step
    treatment: every-2nd
  - id: camera-rate-steps-4
    title: "Steps per delivery: camera every 4th step vs every step"
    type: compare
    metric: steps
    baseline: every-step
    treatment: every-4th
  - id: camera-rate-steps-8
    title: "Steps per delivery: camera every 8th step vs every step"
    type: compare
    metric: steps
    baseline: every-step
    treatment: every-8th
  - id: camera-rate-success
    title: "Deliveries that succeeded within 12,000 steps"
    type: outcomes
    metric: success
figures:
  - id: camera-rate-success-bars
    type: bars
    title: "Success rate per camera rate (mean, 95 % CI)"
    metric: success
