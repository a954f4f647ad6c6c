# Common module "navigate" (paper Fig. 2): leave a room that is not the wanted one (by its door's
# colour), travel the corridor following its walls, and scan for the wanted door's colour. It serves the task
# module that delegates to it (go-to-room's find-door) or that selects nothing.
format: officebot-network/1
kind: module
name: navigate
doc: Travel the corridor and look for the wanted door.
variant: paper
paper: {environment: 1.0, goal: 1.5, predecessor: 0.5, successor: 0.5, conflictor: 0.5, rounds: 2, carry_over: 0.0}
maes: {pi: 20, phi: 20, gamma: 70, delta: 50}
selection:
  paper: {threshold: 0.5, reduction: 0.1, max_reductions: 100}
  maes: {threshold: 45, reduction: 0.1, max_reductions: 1}
goal: [door-seen]
behaviours:
  - name: step-out
    doc: >-
      In a room that is not the wanted one, with the corridor's floor straight ahead through the
      doorway (corridor-ahead): drive out, steering at the grey's middle. From just inside a
      doorway its frame is out of view or cut to one post, and the exit estimated from it lies on
      the post; the corridor's floor beyond the doorway shows where the opening is.
    preconditions: [in-other-room, corridor-ahead]
    add: [in-corridor]
    delete: [in-other-room]
    action: {primitive: approach_bearing, target: corridor, speed: 4, gain: 6, centre: 150}
  - name: leave-room
    doc: >-
      In a room that is not the wanted one, head for the way out: the room's own door, found by
      its colour; first to a point in front of it, then through it.
    preconditions: [in-other-room]
    add: [in-corridor]
    delete: [in-other-room]
    action: {primitive: approach_bearing, target: exit, speed: 4, gain: 6, centre: 150}
  - name: follow-wall
    doc: >-
      Search the corridor along one wall, always the same one for a target: a wall follower that
      keeps to one side goes round the whole boundary of the corridor system, so it passes every
      doorway whatever the corridor's shape (straight, L, T, U), without loops. The side is the
      right, or, when the wanted room's doorway was seen before, the side it lies on as the search
      starts (either side is complete; that one is shorter). Where the wall's gap is a doorway
      seen from the corridor, it crosses it straight on, as if it were wall.
    preconditions: [in-corridor]
    add: [door-seen]
    action: {primitive: follow_wall, side: search, distance: 0.06, speed: 6, gain: 150, lost: 0.25}
