# Malformed inputs a user can give (tests/lab/cli_lab_test.cpp, LabCli.EveryCatalogueCaseIsRefused):
# each experiment file is refused by `officebot validate` and by `officebot run` with exit code 2,
# the place (file:line:column) and the message below (and `then` later on the line, when given),
# and `run` writes nothing. Files named by no case (include-cycle-b.yaml, bad-tasks.yaml, garbage.obj) are
# parts of the cases that name them.
cases:
  - {file: alias-bomb.yaml, at: "alias-bomb.yaml:10:24", message: "the document expands to more than 1000000 nodes (YAML aliases that repeat aliases?)"}
  - {file: bad-task-file.yaml, at: "bad-tasks.yaml:4:56", message: "unknown key 'colour' (expected one of: id, user, type, deadline, departure, destination)"}
  - {file: bad-faults.yaml, at: "bad-faults.yaml:13:26", message: "light_fails: light (a room id, from or to): expected a room of built-in office (1, 2, 3, 4), got '7'"}
  - {file: deep-nesting.yaml, at: "deep-nesting.yaml:10:73", message: "nested more than 64 levels deep"}
  - {file: escaping-name.yaml, at: "escaping-name.yaml:11:12", message: "variant name '../../evil': names are 1-100 characters"}
  - {file: huge-number.yaml, at: "huge-number.yaml:10:14", message: "'repetitions' = 1e+300 is out of range: expected a number in [1, 1e+06]"}
  - {file: include-cycle.yaml, at: "include-cycle-b.yaml:4:11", message: "include cycle: include-cycle.yaml -> include-cycle-b.yaml -> include-cycle.yaml"}
  - {file: missing-file.yaml, at: "missing-file.yaml:4:10", message: "planner file '", then: "assets/library/nowhere.yaml' does not exist"}
  - {file: nan.yaml, at: "nan.yaml:10:11", message: "expected a finite number for jitter, got '.nan'"}
  - {file: sweep-explosion.yaml, at: "sweep-explosion.yaml:15:24", message: "the sweep makes more than 10000 variants"}
  - {file: too-many-trials.yaml, at: "too-many-trials.yaml:10:14", message: "the plan would have 2000000 trials; at most 1000000"}
  - {file: truncated.yaml, at: "truncated.yaml:12:1", message: "malformed YAML: end of sequence flow not found"}
  - {file: unknown-kind.yaml, at: "unknown-kind.yaml:6:7", message: "unknown trial kind 'teleport' (registered: abstract-tasks, delivery, tasks)"}
  - {file: wrong-type.yaml, at: "wrong-type.yaml:10:14", message: "expected a number for repetitions, got 'many'"}
# The other loaders, through the command that reads them: {file} is the case's file, {out} a
# folder that must not be made.
  - {file: library-cycle.yaml, command: "episode --library {file} --tasks ../../../experiments/paper/tasks/table1.yaml --out {out}", at: "library-cycle.yaml:15:9", message: "cycle in the library: deliver -> relay -> deliver"}
  - {file: tasks-unknown-event.yaml, command: "episode --tasks {file} --out {out}", at: "tasks-unknown-event.yaml:6:17", message: "unknown key 'earthquake' (expected step and one of: door, object_moved, command, feedback, release, teach)"}
  - {file: module-unknown-proposition.yaml, command: "episode --from 2 --to 1 --modules {file} --out {out}", at: "module-unknown-proposition.yaml:15:40", message: "unknown proposition 'door-telepathy' in 'preconditions' of 'hope'"}
  - {file: office-unknown-node.yaml, command: "episode --from 2 --to 1 --office {file} --out {out}", at: "office-unknown-node.yaml:33:39", message: "unknown mesh node 'door9_panel' (not in the mesh file)"}
  - {file: office-missing-mesh.yaml, command: "episode --from 2 --to 1 --office {file} --out {out}", at: "office-missing-mesh.yaml:7:9", message: "mesh file '", then: "no-such-mesh.obj' not found"}
  - {file: office-garbage-mesh.yaml, command: "episode --from 2 --to 1 --office {file} --out {out}", at: "office-garbage-mesh.yaml:7:9", message: "", then: "garbage.obj: cannot load the mesh: OBJ: vertex index out of range"}
  - {file: robot-negative-wheel.yaml, command: "episode --from 2 --to 1 --robot {file} --out {out}", at: "robot-negative-wheel.yaml:11:17", message: "'wheel_radius' = -0.0075 is out of range: expected a number in [0.001, 1]"}
  - {file: robot-wrong-type.yaml, command: "episode --from 2 --to 1 --robot {file} --out {out}", at: "robot-wrong-type.yaml:32:10", message: "expected a number for noise"}
