# The people fault on its own, in three sets of 90 random corridor deliveries (seeds 2012-2014):
# the sample issue 15's people target (>= 90 % delivered) is judged on. A set of 90 moves by 3 or 4
# runs either way with a change that makes no difference (docs/reliability.md, "People waited for"),
# so judge a change on all three sets. The settings are the robustness study's people variant
# (robustness/delivery.yaml); trial i < 15 of the seed-2012 set is that study's trial i.
# Run: officebot run experiments/studies/people.yaml --out out/people --jobs 2 (about 6 minutes on
# two cores).
format: officebot-experiment/1
name: people
description: >-
  Three people walking between the rooms at 0.05 m/s, against 270 random corridor deliveries in
  three seed sets of 90: how many arrive, and why the others do not.
office: ../../assets/office/office.yaml
robot: ../../assets/robots/khepera2.yaml
modules: ../../assets/networks/paper.yaml
kind: delivery
seed: 2012
repetitions: 90
params:
  perception: ../../assets/networks/perception.yaml
  from: random
  to: random
  start: random
  start_area: corridor
  max_steps: 12000
  budgets: {go-to-room: 6000, find-objects: 1500}
  faults: {people: 3}
variants:
  - name: seed-2012
    description: the robustness study's seed (its people variant is this set's first 15)
  - {name: seed-2013, seed: 2013}
  - {name: seed-2014, seed: 2014}
tables:
  - id: people-success
    title: "Deliveries that arrived, per set of 90"
    type: outcomes
    metric: success
  - id: people-spread
    title: "Steps per delivery, per set and pooled (failures at their give-up step)"
    type: spread
    metric: steps
  - id: people-reasons
    title: "Why deliveries did not arrive (none: delivered)"
    type: outcomes
    metric: failed_reason
  - id: people-path-ratio
    title: "Driven path length over the oracle's"
    type: summary
    metric: path_ratio
    decimals: 3
discussion: |
  - Issue 15's target is 90 % delivered under three people walking. At 0174381: 225 of 270
    (83.3 %), the sets 74, 78 and 73 of 90 (docs/reliability.md, "People waited for"). Of the 45
    lost: go-to-room not reached 35, find-objects deliver not reached 5, object not found 4, the
    step cap during a go-to-room 1. Three more sets (seeds 2015-2017, the same build): 217 of 270;
    over the six, 442 of 540 (81.9 %). The target is missed by about 8 points.
  - Where they fail (docs/reliability.md, "Where the 45 fail"): about half are the robot and a
    person meeting in a doorway, each waiting for the other and then stepping back along the same
    line (15 at the wanted door, 9 leaving the departure room); 9 in find-objects, 7 in the search.
  - The people walk the same 0.28 m corridor and doorways as the robot. With one close ahead the
    robot waits (wait-for-person, up to 100 steps), and people kept waiting give way. Most failing
    runs spend their go-to-room budget in the corridor: the approach to the wanted door is cut short
    by people, the estimate is lost, and the search goes round the corridor again.
