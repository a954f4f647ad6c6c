# Found by fuzz_library: the colon after a flow map makes the map a key ({use: relay} -> null).
format: officebot-library/1
version: 1
commands:
  relay:
    subtasks:
      - {use: deliver}:
