# Common module "avoid obstacles" (paper Fig. 2): turn away from an obstacle on the left, in
# front or on the right, backing off a little while turning (so a turn that the task module undoes
# next step still leaves the robot farther from the obstacle). The side behaviours come first so that, with an obstacle both in front
# and on a side, the tie goes to turning away from the side (ties go to the earlier behaviour).
format: officebot-network/1
kind: module
name: avoid-obstacles
doc: Turn away from obstacles the IR sensors read.
variant: paper
paper: {environment: 1.0, goal: 1.5, predecessor: 0.5, successor: 0.5, conflictor: 0.5, rounds: 2, carry_over: 0.0}
maes: {pi: 20, phi: 20, gamma: 70, delta: 50}
selection:
  paper: {threshold: 0.5, reduction: 0.1, max_reductions: 100}
  maes: {threshold: 45, reduction: 0.1, max_reductions: 1}
goal: [path-clear]
behaviours:
  - name: wait-for-person
    doc: >-
      The obstacle is a person close in front: stand still. People give way to a robot that waits
      (they step back and let it by); turning away from one loses the doorway being approached.
    preconditions: [person-ahead]
    add: [path-clear]
    delete: [person-ahead]
    action: {primitive: stop}
  - name: turn-from-left
    doc: Obstacle on the left; turn right.
    preconditions: [obstacle-left]
    add: [path-clear]
    delete: [obstacle-left]
    action: {primitive: turn, speed: -4, forward: -1}
  - name: turn-from-right
    doc: Obstacle on the right; turn left.
    preconditions: [obstacle-right]
    add: [path-clear]
    delete: [obstacle-right]
    action: {primitive: turn, speed: 4, forward: -1}
  - name: turn-from-front
    doc: >-
      Obstacle ahead only; turn left, or, at a corner of the corridor (a wall on the left, none on
      the right), right, the way the corridor goes on.
    preconditions: [obstacle-front]
    add: [path-clear]
    delete: [obstacle-front]
    action: {primitive: turn, speed: 4, forward: -1, towards: open}
