# A behaviour library whose command types use each other in a cycle.
format: officebot-library/1
version: 1
commands:
  fetch:
    subtasks:
      - name: fetch
        modules:
          - {module: go-to-room, room: departure}
  deliver:
    subtasks:
      - {use: relay}
  relay:
    subtasks:
      - {use: deliver}
