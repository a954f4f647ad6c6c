# Table 1 of Yoon & Cho (2012) in the simulator: the seven tasks of experiments/paper/tasks/table1.yaml
# in one episode, sequenced by the deliberative planner, without and with sequence adjustment
# (Eq. (4)-(5)); 30 seeds, trial i of both variants sharing its seed (start jitter, sensor noise),
# so the comparison is paired. The paper: 3,956 steps without adjustment, 3,264 with (17.5 % fewer).
# The slowest study of the paper (2 x 30 episodes of 21,000-60,000 steps, about 70 s on two
# cores); spread it over more cores or shards:
#   officebot run experiments/paper/table1.yaml --out out/table1 --jobs 8
format: officebot-experiment/1
name: table1
description: >-
  Table 1: the seven delivery tasks in one simulated episode through the planner, without and with
  sequence adjustment, 30 seeds (start jitter in the corridor and sensor noise).
office: ../../assets/office/office.yaml
robot: ../../assets/robots/khepera2.yaml
modules: ../../assets/networks/paper.yaml
planner: ../../assets/library/planner.yaml
library: ../../assets/library/library.yaml
kind: tasks
seed: 2012
repetitions: 30
params:
  tasks: tasks/table1.yaml
  perception: ../../assets/networks/perception.yaml
  camera_every: 4          # a frame every 4th step (7.8 Hz): docs/performance.md, "The camera rate"
  start: corridor
  start_jitter: {xy: 0.02, heading: 10}
  max_steps: 60000
  trace: false
variants:
  - name: no-adjustment
    description: plain priority order (Eq. (3) plus feedback), the paper's baseline
    params: {adjustment: false}
  - name: adjustment
    description: Eq. (4) position bonus and Eq. (5) switches
    params: {adjustment: true}
tables:
  - id: table1
    title: "Table 1: steps to complete the seven tasks, without and with sequence adjustment"
    type: compare
    metric: steps
    baseline: no-adjustment
    treatment: adjustment
  - id: table1-outcomes
    title: "Table 1: outcome of each episode"
    type: outcomes
    metric: outcome
  - id: table1-done
    title: "Table 1: tasks done per episode (of 7)"
    type: summary
    metric: done
paper:
  table1:
    no-adjustment: 3956
    adjustment: 3264
    source: Yoon & Cho (2012), Table 1 and section 3.2 (simulated Khepera II, Webots)
figures:
  - id: table1-steps
    type: bars
    title: "Steps for Table 1's tasks (mean, 95 % CI) beside the paper's"
    metric: steps
    paper: table1
  - id: table1-histogram
    type: histogram
    title: "Steps for Table 1's tasks over 30 seeds"
    metric: steps
    bins: 12
  - id: table1-timeline
    type: timeline
    title: "Module timeline with adjustment (median run)"
    variant: adjustment
    run: median
  - id: table1-timeline-plain
    type: timeline
    title: "Module timeline without adjustment (median run)"
    variant: no-adjustment
    run: median
  - id: table1-trajectory
    type: trajectory
    title: "Table 1 with adjustment: the median run's path"
    variant: adjustment
    run: median
    colour_by: module
discussion: |
  - Absolute steps are several times the paper's. Our step is 32 ms and the simulated Khepera II
    drives at most 0.15 m/s (docs/robot.md); the behaviours cruise at 0.04-0.05 m/s, so the 1.6 m
    corridor alone takes about 1,000 steps. The paper's Webots step length and speeds are not
    given, so only ratios compare.
  - The paper reports every episode complete; ours finish all seven tasks in 29 of 30 seeds
    without adjustment and 30 of 30 with it (docs/experiments.md). The one left (seed index 12,
    no adjustment) stays in room 4 after its fourth task: its exit, remembered in the odometry
    frame after 15,000 steps of drift, lies on the doorway's west post, and leave-room and the
    turn from the post alternate until each go-to-room budget ends (docs/reliability.md). A run that gives a task up (the planner's budgets,
    docs/planner.md) counts at its end step; the outcomes table gives the counts.
  - The reduction is a paired comparison over 30 seeds (start jitter and sensor noise); the paper
    gives one run per variant and no interval.
