# Found while fuzzing (by review of what fuzz_experiment reaches): abstract-tasks converted each room
# id to size_t, and 1e300 is none (undefined behaviour, reported by UBSan).
format: officebot-experiment/1
kind: abstract-tasks
planner: ../../assets/library/planner.yaml
library: ../../assets/library/library.yaml
params:
  tasks: tasks/table1.yaml
  rooms: [1e300]
  travel: [[0, 1], [1, 0]]
