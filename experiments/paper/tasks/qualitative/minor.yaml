# Qualitative scenario (experiments/paper/qualitative.yaml): Minor. Task 1's user says it is
# minor before the robot has reached its room; task 1 drops 2.5 deadline units below task 2,
# which is taken at the next check event; task 1 is done when nothing more urgent is left.
format: officebot-tasks/1
name: minor
description: Ann marks task 1 minor at step 300.
tasks:
  - {id: 1, user: ann, type: deliver, deadline: 1, departure: 1, destination: 2}
  - {id: 2, user: bob, type: deliver, deadline: 2, departure: 3, destination: 4}
events:
  - {step: 300, feedback: {user: ann, task: 1, x: minor}}
