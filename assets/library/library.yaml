# The behaviour library (paper, §2.2): what each command type decomposes into. A delivery is
# "fetch the object at the departure" + "bring it to the destination" (§2.2.2), each a sequence of
# task modules (behaviour networks): go-to-room and find-objects. The planner tracks a check point
# (the last completed sub-task) so that an interrupted delivery resumes where it stopped.
# Users can add or replace command types at run time (feedback that changes the library).
# Every key: docs/planner.md.
format: officebot-library/1
version: 1
description: Office delivery robot, Yoon & Cho (ICINCO 2012)
commands:
  fetch:
    description: go to the departure and pick the object up under its light
    subtasks:
      - name: fetch
        modules:
          - {module: go-to-room, room: departure}
          - {module: find-objects, mode: fetch, room: departure}
  bring:
    description: carry the object to the destination and put it down
    subtasks:
      - name: bring
        modules:
          - {module: go-to-room, room: destination}
          - {module: find-objects, mode: deliver, room: destination}
  deliver:
    description: the paper's delivery task, room A -> room B
    subtasks:
      - use: fetch
      - use: bring
