# Faults the deliberative planner handles (trial kind tasks, param `faults`): doors closing and
# opening at random (the planner hears "door found closed", defers the task, avoids the room,
# retries) and task 1's parcel missing (find-objects fetch meets its budget: "object not found",
# retried, failed at the third attempt). Two tasks (robustness/two-tasks.yaml) from the corridor
# start, 6 seeds with start jitter; the planner file's budgets and retries (docs/planner.md §6).
format: officebot-experiment/1
name: robustness-tasks
description: >-
  The planner's exception handling under faults: random doors and a missing parcel, two tasks,
  6 seeds.
office: ../../../assets/office/office.yaml
robot: ../../../assets/robots/khepera2.yaml
modules: ../../../assets/networks/paper.yaml
planner: ../../../assets/library/planner.yaml
library: ../../../assets/library/library.yaml
kind: tasks
seed: 2012
repetitions: 6
params:
  tasks: two-tasks.yaml
  perception: ../../../assets/networks/perception.yaml
  start: corridor
  start_jitter: {xy: 0.01, heading: 5}
  max_steps: 30000
  faults: {}
variants:
  - name: none
    description: no fault
  - name: doors
    description: every door closes and opens at random (mean open 2000 steps, closed 1000)
    params: {faults: {doors: {mean_open_steps: 2000, mean_closed_steps: 1000}}}
  - name: object-removed
    description: task 1's parcel (room 1's) is not there
    params: {faults: {object_removed: true}}
tables:
  - id: robustness-tasks-outcomes
    title: "Outcome of each planner episode (done / timed out / failed)"
    type: outcomes
    metric: status
  - id: robustness-tasks-reasons
    title: "Why an episode did not finish all tasks (none: all done)"
    type: outcomes
    metric: failed_reason
  - id: robustness-tasks-steps
    title: "Steps per episode"
    type: summary
    metric: steps
  - id: robustness-tasks-exceptions
    title: "Planner exceptions per episode (door found closed, object not found, budget)"
    type: summary
    metric: exceptions
  - id: robustness-tasks-done
    title: "Tasks done per episode (of 2)"
    type: summary
    metric: done
figures:
  - id: robustness-tasks-doors-timeline
    type: timeline
    title: "Random doors: the run with the most planner exceptions (door changes in its trace)"
    variant: doors
    run: max
    metric: exceptions
    events: [exception, switch, t1, t2]
  - id: robustness-tasks-missing-timeline
    type: timeline
    title: "Task 1's parcel missing: each attempt ends in an exception, the third fails the task"
    variant: object-removed
    run: 0
    events: [exception, switch, t1, t2, removed]
discussion: |
  - **Doors.** The planner hears "door found closed" when go-to-room sees the black door, defers
    the task, avoids the room for the retry delay and takes the other task; a task fails only at
    its third exception, with that exception's reason ("door closed", or the go-to-room budget).
    The exceptions table and the timeline show the handling; every door change is in the trial's
    timeline events (and in trace.csv with `trace: true`).
  - **A missing parcel.** Every episode fails task 1 at its third exception with "object not
    found" (the earlier ones are fetch budgets, or a go-to-room budget on the way) and still does
    task 2: the planner gives up one task, not the episode.
  - Episodes with faults take longer: deferred tasks are retried after the other one, and the
    budgets spent on a missing parcel or a shut door count.
