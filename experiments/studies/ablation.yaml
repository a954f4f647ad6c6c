# Ablation of the reactive level (trial kind delivery): the paper's activation form (Eq. (1)-(2) as
# rebuilt in docs/model.md) against Maes' 1989 form, on the same 20 random deliveries from random
# corridor start poses (trial i of both variants shares its seed). The monolithic network
# (assets/networks/monolithic.yaml) cannot drive an episode yet: the episode's sub-goals bind the
# task modules go-to-room and find-objects by name, and the monolithic goal holds only at the end.
#   officebot run experiments/studies/ablation.yaml --out out/ablation
format: officebot-experiment/1
name: ablation
description: >-
  The paper's activation form vs Maes' (1989): success rate and steps of the same 20 random
  deliveries.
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
  - name: paper-activation
    description: the paper's five modules (go-to-room, find-objects, navigate, avoid-obstacles, escape), paper activation
    params: {activation: paper}
  - name: maes-activation
    description: the modules with Maes' 1989 activation spreading
    params: {activation: maes}
tables:
  - id: ablation-activation
    title: "Steps per delivery: Maes' activation form vs the paper's"
    type: compare
    metric: steps
    baseline: maes-activation
    treatment: paper-activation
  - id: ablation-success
    title: "Deliveries that succeeded within 12,000 steps"
    type: outcomes
    metric: success
figures:
  - id: ablation-bars
    type: bars
    title: "Steps per delivery (mean, 95 % CI)"
    metric: steps
  - id: ablation-success-bars
    type: bars
    title: "Success rate (mean, 95 % CI)"
    metric: success
