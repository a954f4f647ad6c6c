# A task file with an event of a kind that does not exist.
format: officebot-tasks/1
tasks:
  - {id: 1, departure: 1, destination: 2, deadline: 1}
events:
  - {step: 100, earthquake: {strength: 9}}
