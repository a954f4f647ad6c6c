# Inputs found while fuzzing the loaders (docs/reliability.md, "Fuzzing"), replayed by
# tests/fuzz/fuzz_replay_test.cpp through the same call as their fuzz target
# (tests/fuzz/inputs.hpp): each is refused with a LoadError at `at` (line:column, when the
# place is in the file) whose message holds `message`. <target>/<file> is the case's file; every
# file under a target's folder must be listed here.
cases:
  - {target: mesh, file: obj-face-index-out-of-range.obj, message: "cannot load the mesh: OBJ: vertex index out of range"}
  - {target: robot, file: list-as-key.yaml, at: "4:19", message: "expected a name as the key, got a list"}
  - {target: library, file: map-as-key.yaml, at: "7:9", message: "expected a name as the key, got a map"}
  - {target: library, file: use-doubling.yaml, at: "113:9", message: "command type 't26' expands to more than 10000 sub-tasks"}
  - {target: tasks, file: list-as-explicit-key.yaml, at: "4:3", message: "expected a name as the key, got a list"}
  - {target: experiment, file: huge-room-id.yaml, at: "9:11", message: "rooms must be 1..N (the travel table's rows)"}
