# The monolithic configuration, for the ablation the paper's argument implies: the behaviours of
# the four modules in one network with one global goal. Delegating behaviours (go-to-room's
# find-door) are dropped by merge: navigate's behaviours are in the same network.
format: officebot-network/1
kind: module-set
name: monolithic
doc: All behaviours of paper.yaml in one flat network.
propositions: propositions.yaml
primitives: primitives.yaml
modules:
  - role: task
    module:
      name: monolithic
      doc: One network; the planner binds the room and the mode of the current sub-task.
      merge: [go_to_room.yaml, find_objects.yaml, navigate.yaml, avoid_obstacles.yaml, escape.yaml]
      goal: [at-goal-room, object-handled, path-clear, moving]
      variant: paper
      paper: {environment: 1.0, goal: 1.5, predecessor: 0.5, successor: 0.5, conflictor: 0.5, rounds: 2, carry_over: 0.0}
      maes: {pi: 20, phi: 20, gamma: 70, delta: 50}
      selection:
        paper: {threshold: 0.5, reduction: 0.1, max_reductions: 100}
        maes: {threshold: 45, reduction: 0.1, max_reductions: 1}
arbitration:
  - {module: task, when: selects, why: "the one network acts"}
