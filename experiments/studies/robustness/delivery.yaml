# Faults in the world, one at a time, against the same random deliveries (trial kind delivery,
# param `faults`; docs/reliability.md "Faults in the world"). 15 random deliveries from random
# corridor starts; trial i of every variant shares its seed, so the rooms and start are the same
# draws (a start drawn on the corridor box is redrawn). Every variant runs with the fixed list's
# step budgets, the planner's defaults (go-to-room 6000, find-objects 1500 steps), so a robot that
# cannot reach or find what it seeks gives up with the reason instead of running to the cap.
format: officebot-experiment/1
name: robustness-delivery
description: >-
  One fault at a time against the same 15 random corridor deliveries: doors closing and opening
  at random, a box across the corridor, people walking between the rooms, the departure room's
  object removed, IR and camera noise, wheel slip, the destination's light failing.
office: ../../../assets/office/office.yaml
robot: ../../../assets/robots/khepera2.yaml
modules: ../../../assets/networks/paper.yaml
kind: delivery
seed: 2012
repetitions: 15
params:
  perception: ../../../assets/networks/perception.yaml
  from: random
  to: random
  start: random
  start_area: corridor
  max_steps: 12000
  budgets: {go-to-room: 6000, find-objects: 1500}
  faults: {}
variants:
  - name: none
    description: no fault (an empty faults map)
  - name: doors
    description: every door closes and opens at random (mean open 2000 steps, closed 1000)
    params: {faults: {doors: {mean_open_steps: 2000, mean_closed_steps: 1000}}}
  - name: blocked-corridor
    description: a box 4 cm long fills the corridor at its middle (x 0.80 m)
    params: {faults: {blocked_corridor: true}}
  - name: people
    description: >-
      three people (cylinders 4 cm across, 12 cm tall) walk between the rooms at 0.05 m/s; one
      kept waiting 60 steps by the robot steps 0.2 m back along its way and stands there 60 steps
    params: {faults: {people: 3}}
  - name: people-patient
    description: the same three people, who wait for as long as the robot stays in their way
    params: {faults: {people: {count: 3, give_way_steps: 0}}}
  - name: object-removed
    description: the departure room's parcel is not there
    params: {faults: {object_removed: true}}
  - name: ir-noise
    description: IR readings with 10 % relative noise (the robot file's 1 %)
    params: {faults: {ir_noise: 0.10}}
  - name: camera-noise
    description: camera frames with the perception datasets' low noise (read noise sigma 4 levels, shot gain 0.5)
    params: {faults: {camera_noise: "gaussian_sigma=4,shot_gain=0.5"}}
  - name: wheel-slip
    description: the wheels lose 10 % of their travel (odometry counts it all)
    params: {faults: {wheel_slip: 0.1}}
  - name: light-fails
    description: the destination room's light goes out at step 1500
    params: {faults: {light_fails: {light: to, at_step: 1500}}}
tables:
  - id: robustness-delivery-outcomes
    title: "Outcome of each delivery per fault (done / timed out / failed)"
    type: outcomes
    metric: status
  - id: robustness-delivery-steps
    title: "Steps per delivery per fault (failures at their give-up or cap step)"
    type: summary
    metric: steps
  - id: robustness-delivery-reasons
    title: "Why deliveries did not succeed (none: delivered)"
    type: outcomes
    metric: failed_reason
figures:
  - id: robustness-delivery-success
    type: bars
    title: "Deliveries done per fault (success rate, mean, 95 % CI)"
    metric: success
    ylabel: success rate
  - id: robustness-delivery-blocked
    type: trajectory
    title: "A box across the corridor: the longest run"
    variant: blocked-corridor
    run: max
    colour_by: module
discussion: |
  - **Every stuck run ends with its reason.** The fixed list's budgets end a sub-goal that cannot
    be reached or found, so no run reaches the step cap; the reasons table says which sub-goal
    gave up. The baseline's own failures (the reactive level losing its door, docs/episode.md)
    come back as "go-to-room not reached" in every variant on the same seeds.
  - **Doors.** The fixed list cannot replan: a door found closed is reported and the robot keeps
    searching the corridor; it gets in when the door opens again in time, otherwise the go-to-room
    budget ends the run. The planner handles the same fault with its exceptions (robustness-tasks).
  - **Blocked corridor.** Only deliveries whose rooms both lie on the start's side of the box can
    succeed; the others give up on go-to-room, the right reason.
  - **People.** They walk the same 0.28 m corridor and doorways as the robot: avoid-obstacles wins
    about half the steps of a traced failing run, each dodge restarts the door approach, and people
    hide doors from the camera. A person kept waiting by the robot gives way (steps back along its
    way); the patient variant's people never do, and a robot and a person then wait for each
    other face to face in a doorway (docs/reliability.md, "Where the people runs fail"). The
    camera tells a person from a wall (the detector's person class): with one close ahead,
    avoid-obstacles' wait-for-person stands still for up to 100 steps rather than turning away
    (docs/networks.md, "a person close ahead is waited for"). In a room, a person between the robot and the lamp makes
    avoid-obstacles turn it away and face-light turn it back, for the whole fetch budget in a traced
    run (people wait while the robot is in their way), so find-objects can give up "object not
    found" with the parcel in its place.
  - **Object removed.** Every run that reaches the departure room gives up "object not found" after
    the fetch budget; these runs are shorter than the baseline's because the budget ends them.
  - **IR noise** ten times the robot file's changes little: the obstacle thresholds have
    hysteresis, and a reading 10 % off moves a wall's distance by millimetres.
  - **Camera noise** at the perception datasets' low level, where the door detector keeps its full
    recall, used to break the episodes: noise lifted the corridor's grey pixels out of the grey
    band (then saturation below 0.08; now 0.045, so that the people's beige is not floor), so the
    robot never knew which room it was in. The floor strip is
    now box-averaged over floor_cell (5) pixels square before it is classified, which cuts the
    noise five-fold and keeps a one-coloured floor's colour (docs/episode.md, "Where the robot is").
  - **Wheel slip.** Door estimates, stand-off points and the passage latch live in the odometry
    frame, which over-counts every metre and radian by 1 / (1 - slip): the distances perception
    measures and those the robot drives disagree, passages end short, and most runs give up on a
    go-to-room.
  - **Light fails.** The destination's place is found by its light; with the light out, the
    camera finds the lamp's dark body hanging over the place (its colour above the horizon, its
    range from the height of its lower edge) and the light's propositions follow from where it
    hangs (docs/episode.md, "A dark lamp, found by the camera").
