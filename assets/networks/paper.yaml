# The paper's configuration (Fig. 2): two task modules (one active at a time, chosen and bound by
# the planner) and two common modules, arbitrated by the rules below (first that fires wins).
format: officebot-network/1
kind: module-set
name: paper
doc: Modular behaviour networks of Yoon & Cho (2012).
propositions: propositions.yaml
primitives: primitives.yaml
modules:
  - {module: go_to_room.yaml, role: task}
  - {module: find_objects.yaml, role: task}
  - {module: navigate.yaml, role: common}
  - {module: avoid_obstacles.yaml, role: common}
  - {module: escape.yaml, role: common}
arbitration:
  - {module: escape, when: above-threshold, why: "stuck: escape preempts"}
  - {module: avoid-obstacles, when: above-threshold, why: "an obstacle is near: avoid-obstacles preempts"}
  - {module: task, when: selects, why: "the active task module acts"}
  - {module: navigate, when: delegated, why: "the task module delegates to navigate"}
  - {module: navigate, when: task-idle, why: "the task module selects nothing: navigate serves"}
  - {module: avoid-obstacles, when: selects, why: "only avoid-obstacles has something to do"}
