# Qualitative scenario (experiments/paper/qualitative.yaml): room 1's door closes just after the
# start, while the robot goes to fetch task 1's parcel there, and opens again later. Expected: the
# robot finds the door black (exception), task 1 is deferred and room 1 avoided, task 2 is done
# first, and task 1 when the door is open again.
format: officebot-tasks/1
name: door-closes
description: Room 1's door closes at step 200 and opens at step 9000.
tasks:
  - {id: 1, user: ann, type: deliver, deadline: 1, departure: 1, destination: 2}
  - {id: 2, user: bob, type: deliver, deadline: 2, departure: 3, destination: 4}
events:
  - {step: 200, door: {room: 1, state: closed}}
  - {step: 9000, door: {room: 1, state: open}}
