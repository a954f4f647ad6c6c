# Two deliveries for the planner episode test (tests/app/lab_kinds_test.cpp): task 1 is due first.
format: officebot-tasks/1
name: two-tasks
tasks:
  - {id: 1, user: user, type: deliver, deadline: 1, departure: 2, destination: 1}
  - {id: 2, user: user, type: deliver, deadline: 2, departure: 4, destination: 3}
