# Tasks and events for tests/data/lab/events.yaml.
format: officebot-tasks/1
name: events
tasks:
  - {id: 1, user: ann, type: deliver, deadline: 1, departure: 2, destination: 1}
  - {id: 2, user: bob, type: deliver, deadline: 2, departure: 4, destination: 3}
events:
  - {step: 5, door: {room: 3, state: closed}}
  - {step: 10, feedback: {user: ann, task: 1, x: wait, steps: 50}}
  - {step: 20, door: {room: 3, state: open}}
  - {step: 30, feedback: {user: bob, task: 2, x: critical}}
  - {step: 40, feedback: {user: bob, task: 2, x: minor}}
