# The escape module (common): when the robot is stuck while going to a room (pinned against a
# wall, two behaviours undoing each other's turns; perception's `stuck`), it turns away from what
# the IR sensors see and drives that way for a few centimetres. A module of its own, so that its
# behaviour shares no goal with avoid-obstacles' (a goal's activation is divided among the
# behaviours that achieve it).
format: officebot-network/1
kind: module
name: escape
doc: Get unstuck.
variant: paper
paper: {environment: 1.0, goal: 1.5, predecessor: 0.5, successor: 0.5, conflictor: 0.5, rounds: 2, carry_over: 0.0}
maes: {pi: 20, phi: 20, gamma: 70, delta: 50}
selection:
  paper: {threshold: 0.5, reduction: 0.1, max_reductions: 100}
  maes: {threshold: 45, reduction: 0.1, max_reductions: 1}
goal: [moving]
behaviours:
  - name: escape
    doc: Turn away from what the IR sensors see and drive that way.
    preconditions: [stuck]
    add: [moving]
    delete: [stuck]
    action: {primitive: approach_bearing, target: open, speed: 5, gain: 6}
