# The paper's qualitative behaviours (section 3.2: exceptions and user feedback), one episode each
# through the planner (trial kind tasks): a door closing mid-task, and each kind of user feedback
# X = {Wait, Critical, Minor} (docs/planner.md §5-6). Each scenario is a task file under
# tasks/qualitative/ with its events; the timeline figures show the module sequence with the events
# marked (door changes, feedback, exceptions, switches, each task's end). About a minute:
#   officebot run experiments/paper/qualitative.yaml --out out/qualitative
format: officebot-experiment/1
name: qualitative
description: >-
  A door closing mid-task, and the user feedback Wait, Critical and Minor: one planner episode
  each, with the module timeline and the events.
office: ../../assets/office/office.yaml
robot: ../../assets/robots/khepera2.yaml
modules: ../../assets/networks/paper.yaml
planner: ../../assets/library/planner.yaml
library: ../../assets/library/library.yaml
kind: tasks
seed: 2012
repetitions: 1
params:
  tasks: tasks/qualitative/door-closes.yaml
  perception: ../../assets/networks/perception.yaml
  camera_every: 4          # a frame every 4th step (7.8 Hz): docs/performance.md, "The camera rate"
  start: corridor
  adjustment: true
  max_steps: 30000
  trace: false
variants:
  - name: door-closes
    description: room 1's door closes at step 200 (task 1 departs there) and opens at step 9000
    params: {tasks: tasks/qualitative/door-closes.yaml}
  - name: wait
    description: Wait on task 1 at step 300, for 6000 steps
    params: {tasks: tasks/qualitative/wait.yaml}
  - name: critical
    description: Critical on task 2 at step 300, while task 1 is in progress
    params: {tasks: tasks/qualitative/critical.yaml}
  - name: minor
    description: Minor on task 1 at step 1, before it starts
    params: {tasks: tasks/qualitative/minor.yaml}
tables:
  - id: qualitative-steps
    title: "Steps of each scenario"
    type: summary
    metric: steps
  - id: qualitative-order
    title: "The order the tasks were done in"
    type: outcomes
    metric: order
  - id: qualitative-outcomes
    title: "Outcome of each scenario"
    type: outcomes
    metric: outcome
figures:
  - id: qualitative-door-timeline
    type: timeline
    title: "Room 1's door closes at step 200 and opens at step 9000"
    variant: door-closes
    run: 0
  - id: qualitative-wait-timeline
    type: timeline
    title: "Wait on task 1 at step 300 (6000 steps)"
    variant: wait
    run: 0
  - id: qualitative-critical-timeline
    type: timeline
    title: "Critical on task 2 at step 300"
    variant: critical
    run: 0
  - id: qualitative-minor-timeline
    type: timeline
    title: "Minor on task 1 at step 1"
    variant: minor
    run: 0
  - id: qualitative-door-trajectory
    type: trajectory
    title: "Room 1's door closed: the path, by sub-goal"
    variant: door-closes
    run: 0
    colour_by: module
