# Used by bad-task-file.yaml (not a case of its own).
format: officebot-tasks/1
tasks:
  - {id: 1, departure: 1, destination: 2, deadline: 1, colour: red}
