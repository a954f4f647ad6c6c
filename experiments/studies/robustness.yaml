# Robustness to faults in the world (docs/reliability.md, "Faults in the world"): one fault at a
# time against the same random deliveries (kind delivery), and the faults the planner handles
# with its exceptions (kind tasks). Success rate, steps, and the reasons of the failures.
# About 6 to 9 minutes on two shared cores (docs/reliability.md):
#   officebot run experiments/studies/robustness.yaml --out out/robustness --jobs 2
format: officebot-experiment/1
name: robustness
description: >-
  Faults in the world: doors closing at random, a blocked corridor, people, a missing object,
  sensor and camera noise, wheel slip, a failing light; and the planner's exception handling.
include:
  - robustness/delivery.yaml
  - robustness/tasks.yaml
