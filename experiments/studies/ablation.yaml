# Ablation of the reactive level (trial kind delivery), on the same 20 random deliveries from
# random corridor start poses (trial i of every variant shares its seed):
# - modular vs monolithic: the paper's five modules arbitrated by rules (assets/networks/paper.yaml)
#   against one flat network holding all their behaviours (assets/networks/monolithic.yaml: the
#   planner still picks the sub-goal, which sets the flat network's goal);
# - the paper's activation form (Eq. (1)-(2) as rebuilt in docs/model.md) against Maes' 1989 form.
# Selection cost: `selection_work`, behaviours + links of the networks stepped per step (machine
# free; `officebot bench` gives the microseconds). About 5 minutes on two cores:
#   officebot run experiments/studies/ablation.yaml --out out/ablation
format: officebot-experiment/1
name: ablation
description: >-
  Modular vs monolithic behaviour networks, and the paper's activation form vs Maes' (1989):
  success rate, steps and selection cost of the same 20 random deliveries.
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
  - name: monolithic
    description: all 17 behaviours in one flat network (its goal set by the sub-goal), paper activation
    params: {activation: paper, modules: ../../assets/networks/monolithic.yaml}
tables:
  - id: ablation-modularity
    title: "Steps per delivery: one monolithic network vs the paper's modules"
    type: compare
    metric: steps
    baseline: monolithic
    treatment: paper-activation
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
  - id: ablation-selection-cost
    title: "Selection cost: behaviours + links evaluated per step"
    type: summary
    metric: selection_work
figures:
  - id: ablation-bars
    type: bars
    title: "Steps per delivery (mean, 95 % CI)"
    metric: steps
  - id: ablation-success-bars
    type: bars
    title: "Success rate (mean, 95 % CI)"
    metric: success
  - id: ablation-selection-bars
    type: bars
    title: "Behaviours + links evaluated per step (mean, 95 % CI)"
    metric: selection_work
