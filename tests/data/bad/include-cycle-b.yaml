# Part of include-cycle.yaml (not a case of its own).
format: officebot-experiment/1
name: include-cycle-b
include: [include-cycle.yaml]
