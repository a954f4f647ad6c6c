# Table 1 of Yoon & Cho (2012): seven delivery tasks, all given at the start. Task i's order O_i is
# its place in this list; deadlines are in the planner's deadline unit (assets/library/planner.yaml:
# 1000 steps). Run with and without sequence adjustment (the paper: 3,956 vs 3,264 steps).
format: officebot-tasks/1
name: table1
description: Table 1 - seven delivery tasks (deadline, departure room, destination room)
tasks:
  - {id: 1, user: user, type: deliver, deadline: 1, departure: 1, destination: 2}
  - {id: 2, user: user, type: deliver, deadline: 1, departure: 3, destination: 1}
  - {id: 3, user: user, type: deliver, deadline: 2, departure: 2, destination: 3}
  - {id: 4, user: user, type: deliver, deadline: 3, departure: 3, destination: 1}
  - {id: 5, user: user, type: deliver, deadline: 1, departure: 1, destination: 4}
  - {id: 6, user: user, type: deliver, deadline: 2, departure: 3, destination: 2}
  - {id: 7, user: user, type: deliver, deadline: 1, departure: 4, destination: 1}
