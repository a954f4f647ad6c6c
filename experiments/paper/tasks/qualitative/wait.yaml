# Qualitative scenario (experiments/paper/qualitative.yaml): Wait. Task 1's user says wait while
# the robot is on its way to fetch it; task 1 is suspended at once, task 2 is done meanwhile, and
# task 1 is taken up again when the hold ends.
format: officebot-tasks/1
name: wait
description: Ann asks task 1 to wait for 6000 steps at step 300.
tasks:
  - {id: 1, user: ann, type: deliver, deadline: 1, departure: 1, destination: 2}
  - {id: 2, user: bob, type: deliver, deadline: 2, departure: 3, destination: 4}
events:
  - {step: 300, feedback: {user: ann, task: 1, x: wait, steps: 6000}}
