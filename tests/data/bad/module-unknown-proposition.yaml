# A module set whose module reads a proposition the vocabulary does not have.
format: officebot-network/1
kind: module-set
name: bad
propositions: ../../../assets/networks/propositions.yaml
primitives: ../../../assets/networks/primitives.yaml
modules:
  - role: task
    module:
      name: go-to-room
      parameters:
        - {name: room, min: 1, max: 4}
      goal: [at-goal-room]
      behaviours:
        - {name: hope, preconditions: [door-telepathy], add: [at-goal-room], action: {primitive: stop}}
arbitration:
  - {module: task, when: selects}
