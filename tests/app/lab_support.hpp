#pragma once
// Shared by the app tests that run the lab's kinds (episode_video_test, episode_replay_test): an
// experiment file over the shipped assets, and a plan run in one job.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "lab_setup.hpp"
#include "officebot/lab/cluster.hpp"
#include "officebot/lab/runner.hpp"
#include "officebot/lab/spec.hpp"
#include "support/paths.hpp"

namespace officebot::app::test_support {

/// DIR/NAME.yaml: experiment NAME of `kind` over the shipped office, robot, modules, planner and
/// library, with `params` (indented YAML lines) under `params:` (line 9 is "params:").
inline std::filesystem::path lab_experiment(const std::filesystem::path& dir, const std::string& name,
                                            const std::string& kind, const std::string& params) {
  const auto a = [](const char* rel) { return officebot::test::asset(rel).string(); };
  std::filesystem::create_directories(dir);
  const std::string text = "format: officebot-experiment/1\nname: " + name + "\noffice: " + a("office/office.yaml") +
                           "\nrobot: " + a("robots/khepera2.yaml") + "\nmodules: " + a("networks/paper.yaml") +
                           "\nplanner: " + a("library/planner.yaml") + "\nlibrary: " + a("library/library.yaml") +
                           "\nkind: " + kind + "\nparams:\n" + params;
  return officebot::test::write_file(dir / (name + ".yaml"), text);
}

/// Runs `file` into `out` with one job and no progress; returns its results.json.
inline nlohmann::json run_lab(const std::filesystem::path& file, const std::filesystem::path& out) {
  lab::Registry registry;
  register_lab(registry);
  const lab::Plan plan = lab::load_plan(file, registry);
  lab::RunOptions o;
  o.out = out;
  o.jobs = 1;
  o.progress = false;
  o.experiment_file = file;
  lab::Cluster one;
  (void)lab::run_plan(plan, registry, o, one);
  return nlohmann::json::parse(officebot::test::read_file(out / "results.json"));
}

}  // namespace officebot::app::test_support
