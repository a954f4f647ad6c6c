# A downstream project's own module (tests/downstream/extend.cpp registers what it uses): in the
# corridor, with something close ahead (front-near, a proposition the project registers, computed
# from the front IR readings), spin on the spot (spin, a motor primitive the project registers)
# until the way ahead is clear.
format: officebot-network/1
kind: module
name: caution
doc: Spin away from what is close ahead in the corridor.
variant: paper
paper: {environment: 1.0, goal: 1.5, predecessor: 0.5, successor: 0.5, conflictor: 0.5, rounds: 2, carry_over: 0.0}
maes: {pi: 20, phi: 20, gamma: 70, delta: 50}
selection:
  paper: {threshold: 0.5, reduction: 0.1, max_reductions: 100}
  maes: {threshold: 45, reduction: 0.1, max_reductions: 1}
goal: [front-clear]
behaviours:
  - name: spin-away
    doc: Something close ahead in the corridor; spin left on the spot.
    preconditions: [front-near]
    add: [front-clear]
    delete: [front-near]
    action: {primitive: spin, speed: 3}
