# Task module "go to a room" (paper Fig. 2): find the wanted door by its colour, face it,
# approach it, pass it and enter the room. Bound with the target room; perception computes
# door-* and in-room relative to it. While the door is not in view it hands over to navigate.
format: officebot-network/1
kind: module
name: go-to-room
doc: Reach the wanted room through its door, guided by the door's colour.
parameters:
  - {name: room, domain: rooms, doc: "the target room: any of the office's room ids (its door and floor share its colour)"}
variant: paper
paper: {environment: 1.0, goal: 1.5, predecessor: 0.5, successor: 0.5, conflictor: 0.5, rounds: 2, carry_over: 0.0}
maes: {pi: 20, phi: 20, gamma: 70, delta: 50}
selection:
  paper: {threshold: 0.5, reduction: 0.1, max_reductions: 100}
  maes: {threshold: 45, reduction: 0.1, max_reductions: 1}
goal: [at-goal-room]
behaviours:
  - name: find-door
    doc: The wanted colour is not in view; navigate travels the corridor and scans for it.
    preconditions: [in-corridor]
    add: [door-seen]
    action: {delegate: navigate}
  - name: centre-door
    doc: Turn on the spot until the door's colour is in the middle of the image.
    preconditions: [door-seen]
    add: [door-centred]
    action: {primitive: approach_bearing, target: door, speed: 0, gain: 6}
  - name: approach-door
    doc: Drive at the door, keeping it centred.
    preconditions: [door-seen, door-centred]
    add: [door-near]
    action: {primitive: approach_bearing, target: door, speed: 5, gain: 6, centre: 150}
  - name: pass-door
    doc: Go straight through the doorway.
    preconditions: [door-near, door-centred]
    add: [door-passed, in-room]
    delete: [in-corridor]
    action: {primitive: forward, speed: 5, centre: 150}
  - name: enter-room
    doc: Move on into the room, clear of the doorway.
    preconditions: [in-room]
    add: [at-goal-room]
    action: {primitive: forward, speed: 4}
