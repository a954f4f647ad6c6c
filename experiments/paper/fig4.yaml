# Fig. 4 of Yoon & Cho (2012): the robot's trajectory for one delivery from room 2 to room 1 (a)
# and one from room 4 to room 3 (b), both starting in the corridor (trial kind delivery: the
# simulator, the camera, perception and the behaviour networks, sequenced by the fixed sub-goal
# list go-to-room F, find-objects fetch, go-to-room T, find-objects deliver). Takes seconds:
#   officebot run experiments/paper/fig4.yaml --out out/fig4
format: officebot-experiment/1
name: fig4
description: >-
  Fig. 4: trajectories of single deliveries 2 -> 1 and 4 -> 3 from the corridor, each segment
  coloured by the task module active then.
office: ../../assets/office/office.yaml
robot: ../../assets/robots/khepera2.yaml
modules: ../../assets/networks/paper.yaml
kind: delivery
seed: 2012
repetitions: 1
params:
  perception: ../../assets/networks/perception.yaml
  camera_every: 4          # a frame every 4th step (7.8 Hz): docs/performance.md, "The camera rate"
  start: corridor
  max_steps: 12000
  trace: true
variants:
  - name: 2to1
    description: "Fig. 4(a): from room 2 to room 1"
    params: {from: 2, to: 1}
  - name: 4to3
    description: "Fig. 4(b): from room 4 to room 3"
    params: {from: 4, to: 3}
tables:
  - id: fig4-steps
    title: "Fig. 4: steps and outcome of each delivery"
    type: summary
    metric: steps
  - id: fig4-outcomes
    title: "Fig. 4: deliveries that succeeded"
    type: outcomes
    metric: success
figures:
  - id: fig4a
    type: trajectory
    title: "Fig. 4(a): delivery from room 2 to room 1, from the corridor"
    variant: 2to1
    run: 0
    colour_by: module
  - id: fig4b
    type: trajectory
    title: "Fig. 4(b): delivery from room 4 to room 3, from the corridor"
    variant: 4to3
    run: 0
    colour_by: module
  - id: fig4a-timeline
    type: timeline
    title: "Fig. 4(a): module timeline"
    variant: 2to1
    run: 0
discussion: |
  - The paper shows the trajectories only. Ours are drawn over the top-down render of the built-in
    office, coloured by the active sub-goal, with the step counts in the tables above.
  - The robot learns where the doorways it has seen from the corridor are, and its search keeps to
    the wall on the side of the wanted one when it has seen it before (docs/networks.md). Out of a
    room it follows the wall of the doorway it came out of (docs/episode.md). After the fetch, in
    (a) it drives west straight to room 1's door, and in (b) west straight to room 3's: no leg
    away from the destination (before issue 15 (a) first drove east; until 0db011c (b) crossed
    the corridor and followed its north wall east). The driven length over the oracle's is in the
    results (path_ratio): 1.26 and 1.25. Both runs begin with a detour into room 3's doorway,
    before the first leg's wanted door has been seen.
