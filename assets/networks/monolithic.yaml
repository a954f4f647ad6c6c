# The monolithic configuration, for the ablation the paper's argument implies (modular vs one
# network): every behaviour of the five modules of paper.yaml in ONE flat network, with no
# arbitration between modules. The planner still activates a task module per sub-goal, so the set
# holds the flat network twice, under the names the planner binds: the same 19 behaviours and
# links, differing only in the goal that injects energy (the sub-goal's proposition plus the common
# modules' path-clear and moving) and in the parameter the planner binds. `done_when` keeps the
# sub-goals ending exactly as in the modular set. Delegating behaviours (go-to-room's find-door)
# are dropped by merge: navigate's behaviours are in the same network.
format: officebot-network/1
kind: module-set
name: monolithic
doc: All behaviours of paper.yaml in one flat network per sub-goal; no module arbitration.
propositions: propositions.yaml
primitives: primitives.yaml
modules:
  - role: task
    module:
      name: go-to-room
      doc: The flat network pursuing go-to-room's sub-goal.
      merge: [go_to_room.yaml, find_objects.yaml, navigate.yaml, avoid_obstacles.yaml, escape.yaml]
      parameters:
        - {name: room, domain: rooms, doc: "the target room: any of the office's room ids (its door and floor share its colour)"}
      goal: [at-goal-room, path-clear, moving]
      done_when: [at-goal-room]
      variant: paper
      paper: {environment: 1.0, goal: 1.5, predecessor: 0.5, successor: 0.5, conflictor: 0.5, rounds: 2, carry_over: 0.0}
      maes: {pi: 20, phi: 20, gamma: 70, delta: 50}
      selection:
        paper: {threshold: 0.5, reduction: 0.1, max_reductions: 100}
        maes: {threshold: 45, reduction: 0.1, max_reductions: 1}
  - role: task
    module:
      name: find-objects
      doc: The flat network pursuing find-objects' sub-goal.
      merge: [go_to_room.yaml, find_objects.yaml, navigate.yaml, avoid_obstacles.yaml, escape.yaml]
      parameters:
        - {name: mode, values: [fetch, deliver], doc: "fetch the object under the light, or deliver the one held"}
      goal: [object-handled, path-clear, moving]
      done_when: [object-handled]
      variant: paper
      paper: {environment: 1.0, goal: 1.5, predecessor: 0.5, successor: 0.5, conflictor: 0.5, rounds: 2, carry_over: 0.0}
      maes: {pi: 20, phi: 20, gamma: 70, delta: 50}
      selection:
        paper: {threshold: 0.5, reduction: 0.1, max_reductions: 100}
        maes: {threshold: 45, reduction: 0.1, max_reductions: 1}
arbitration:
  - {module: task, when: selects, why: "the one network acts"}
