# Qualitative scenario (experiments/paper/qualitative.yaml): Critical. Task 2's user marks it
# critical while task 1 is in progress; task 2 heads the queue and pre-empts task 1 at task 1's
# next check event (its go-to-room achieved), before any parcel is held.
format: officebot-tasks/1
name: critical
description: Bob marks task 2 critical at step 300.
tasks:
  - {id: 1, user: ann, type: deliver, deadline: 1, departure: 1, destination: 2}
  - {id: 2, user: bob, type: deliver, deadline: 3, departure: 3, destination: 4}
events:
  - {step: 300, feedback: {user: bob, task: 2, x: critical}}
