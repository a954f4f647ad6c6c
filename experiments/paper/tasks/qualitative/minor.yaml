# Qualitative scenario (experiments/paper/qualitative.yaml): Minor. Task 1's user says it is
# minor as the episode starts; task 1 drops 2.5 deadline units below task 2 (Minor changes the
# order, it pre-empts nothing), so task 2 is done first and task 1 after it.
format: officebot-tasks/1
name: minor
description: Ann marks task 1 minor at step 1, before it starts.
tasks:
  - {id: 1, user: ann, type: deliver, deadline: 1, departure: 1, destination: 2}
  - {id: 2, user: bob, type: deliver, deadline: 2, departure: 3, destination: 4}
events:
  - {step: 1, feedback: {user: ann, task: 1, x: minor}}
