# Includes a file that includes this one.
format: officebot-experiment/1
name: include-cycle
include: [include-cycle-b.yaml]
