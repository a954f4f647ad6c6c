# Table 2 and Fig. 5 of Yoon & Cho (2012): 30 random deliveries, each from a random free start pose
# (anywhere: the corridor or a room) between two distinct random rooms (trial kind delivery). The
# paper reports min / mean / max steps 804 / 1,930 / 5,370, and draws the trajectories of the
# maximum (a) and the minimum (b) run. Each trial's seed draws its rooms (stream "rooms"), its start
# (stream "start") and the sensor noise. The set of 30 is then drawn again under four more
# experiment seeds (the variants' own `seed`), and the spread of min / mean / max over the five
# sets is reported. The 150 trials take about 45 s on two cores:
#   officebot run experiments/paper/table2.yaml --out out/table2
format: officebot-experiment/1
name: table2
description: >-
  Table 2: steps of 30 random deliveries (random rooms, random free start pose), beside the paper's
  minimum, average and maximum; Fig. 5: the trajectories of the longest and the shortest run.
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
# The paper's one set of 30 (seed 2012, the experiment's), then the same 30 drawn again under
# other seeds: other rooms, starts and noise.
variants:
  - name: seed-2012
    description: the set of Table 2 and Fig. 5 (the experiment's seed)
  - {name: seed-2013, seed: 2013}
  - {name: seed-2014, seed: 2014}
  - {name: seed-2015, seed: 2015}
  - {name: seed-2016, seed: 2016}
tables:
  - id: table2
    title: "Table 2: minimum, average and maximum steps of 30 random deliveries"
    type: summary
    metric: steps
    variants: [seed-2012]
  - id: table2-spread
    title: "Table 2 repeated: the 30 random deliveries under five seeds"
    type: spread
    metric: steps
  - id: table2-success
    title: "Table 2: deliveries that succeeded within 12,000 steps, per set"
    type: outcomes
    metric: success
  # Over the path oracle (docs/experiments.md, "The path oracle"): each run's driven length and
  # steps over the shortest collision-free path's from its start through both places, at the
  # robot's cruise speed (0.045 m/s). Failed runs count too (their ratios up to the cap).
  - id: table2-path-ratio
    title: "Table 2 over the oracle: driven path length / shortest collision-free path length"
    type: summary
    metric: path_ratio
    decimals: 3
  - id: table2-steps-ratio
    title: "Table 2 over the oracle: steps / the oracle's steps at the cruise speed"
    type: summary
    metric: steps_ratio
    decimals: 3
paper:
  table2:
    seed-2012: {min: 804, mean: 1930, max: 5370}
    source: Yoon & Cho (2012), Table 2 and section 3.3 (simulated Khepera II, Webots)
  table2-spread:
    min: 804
    mean: 1930
    max: 5370
    source: Yoon & Cho (2012), Table 2 (one set of 30)
figures:
  - id: table2-histogram
    type: histogram
    title: "Steps of 30 random deliveries"
    metric: steps
    variants: [seed-2012]
    bins: 12
  - id: fig5
    type: trajectory
    title: "Fig. 5: trajectories of the runs with the most (a) and the fewest (b) steps"
    runs: [max, min]
    colour_by: run
  - id: fig5a
    type: trajectory
    title: "Fig. 5(a): the run with the most steps"
    run: max
    colour_by: module
  - id: fig5b
    type: trajectory
    title: "Fig. 5(b): the run with the fewest steps"
    run: min
    colour_by: module
discussion: |
  - Absolute steps are several times the paper's. Our step is 32 ms and the simulated Khepera II
    drives at most 0.15 m/s (docs/robot.md); the behaviours cruise at 0.04-0.05 m/s, so the 1.6 m
    corridor alone takes about 1,000 steps. The paper's Webots step length and speeds are not
    given, so only ratios compare.
  - Our random starts include rooms with any heading; a delivery that starts inside a room must
    first find its way out by colour. A failure would count at the 12,000-step cap. Issue 15's
    changes to the reactive level (doorways passed centred by IR, door estimates checked against
    the camera, a search that keeps to one wall and crosses the doorways it has seen as wall;
    docs/networks.md) took the five sets from 107 to 150 of 150 delivered and a set's mean from
    about 7,400 to about 3,500 steps, so the maximum is now a delivery's (docs/experiments.md).
  - The oracle tables compare each run with the shortest collision-free path from the office
    model at the robot's cruise speed (docs/experiments.md, "The path oracle"): the robot drives
    about one and a half times the shortest length, and takes about twice its steps (turning on
    the spot to scan and to face doors costs steps without length).
  - The paper gives one set of 30. Drawn again under other seeds, a set's mean moves by a few
    hundred steps and its maximum by more (one long delivery decides it): the spread table shows
    how far one set of 30 can be trusted, and that the gap to the paper's numbers is far larger
    than the spread.
