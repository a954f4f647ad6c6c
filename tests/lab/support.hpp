#pragma once
// Shared by the lab tests: small experiment files written inline, runs into scratch folders.
#include <filesystem>
#include <string>

#include "officebot/lab/kind.hpp"
#include "officebot/lab/runner.hpp"
#include "officebot/lab/spec.hpp"
#include "support/paths.hpp"

namespace officebot::lab::test {

inline Registry registry() {
  Registry r;
  register_builtin_kinds(r);
  return r;
}

/// The abstract office of the planner tests (tests/planner/support.hpp), as experiment params.
inline const char* kOfficeParams = R"(
  rooms: [1, 2, 3, 4]
  travel:
    - [0, 100, 100, 100, 100]
    - [100, 0, 200, 150, 250]
    - [100, 200, 0, 250, 150]
    - [100, 150, 250, 0, 200]
    - [100, 250, 150, 200, 0]
  max_steps: 20000
)";

/// A Table 1 experiment (adjustment off / on) with `reps` seeds and travel jitter, written into
/// `dir` with the shipped planner, library and task file by absolute path. `extra` is appended.
inline std::filesystem::path table1_experiment(const std::filesystem::path& dir, int reps, double jitter = 0.2,
                                               const std::string& extra = "", const std::string& name = "t1") {
  const auto src = officebot::test::source_dir();
  std::string text = "format: officebot-experiment/1\nname: " + name + "\nkind: abstract-tasks\nseed: 7\nrepetitions: " +
                     std::to_string(reps) + "\nplanner: " + (src / "assets/library/planner.yaml").string() +
                     "\nlibrary: " + (src / "assets/library/library.yaml").string() + "\nparams:\n  tasks: " +
                     (src / "experiments/paper/tasks/table1.yaml").string() + "\n  jitter: " + std::to_string(jitter) +
                     kOfficeParams +
                     "variants:\n  - {name: no-adjustment, params: {adjustment: false}}\n"
                     "  - {name: adjustment, params: {adjustment: true}}\n"
                     "tables:\n  - {id: table1, type: compare, metric: steps, baseline: no-adjustment, treatment: adjustment}\n"
                     "  - {id: outcomes, type: outcomes, metric: outcome}\n"
                     "  - {id: spread, type: summary, metric: steps}\n"
                     "paper:\n  table1: {no-adjustment: 3956, adjustment: 3264}\n"
                     "  spread: {adjustment: {min: 804, mean: 1930, max: 5370}}\n"
                     "figures:\n  - {id: bars, type: bars, metric: steps, paper: table1}\n"
                     "  - {id: hist, type: histogram, metric: steps, bins: 8}\n"
                     "  - {id: timeline, type: timeline, variant: adjustment, run: median}\n" +
                     extra;
  return officebot::test::write_file(dir / (name + ".yaml"), text);
}

inline RunSummary run(const std::filesystem::path& file, const std::filesystem::path& out, int jobs, bool resume = false,
                      Shard shard = {}) {
  const Registry r = registry();
  const Plan plan = load_plan(file, r);
  RunOptions o;
  o.out = out;
  o.jobs = jobs;
  o.resume = resume;
  o.shard = shard;
  o.progress = false;
  o.experiment_file = file;
  Cluster one;
  return run_plan(plan, r, o, one);
}

}  // namespace officebot::lab::test
