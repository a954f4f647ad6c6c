#pragma once
/// \file Trial kinds (a registry by name, as BehaviorTree.CPP's factory registers node types) and
/// figure makers. The lab knows neither Bullet nor render: the app registers the kinds that need
/// them (delivery episodes, planner episodes) and the figures drawn from renders (trajectories).
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "officebot/core/yaml.hpp"
#include "officebot/lab/spec.hpp"

namespace officebot::lab {

/// Per-worker resources of a kind (a GL context, a camera, a loaded office...). The runner asks
/// each kind for one on each worker thread, on that thread, before its first trial there, and
/// destroys it on the same thread after its last: nothing is shared between threads.
class WorkerContext {
 public:
  virtual ~WorkerContext() = default;
};

/// One trial, as a kind receives it.
struct Trial {
  const Experiment& experiment;
  const Variant& variant;
  /// The trial's index within its variant (0..repetitions-1) and its seed, trial_seed(index).
  int index = 0;
  std::uint64_t seed = 0;
  /// The variant's merged params (validated at load).
  const nlohmann::json& params;
  /// An empty folder for the run's artefacts (trace.csv, images). A kind writes only here.
  std::filesystem::path run_dir;
};

struct TrialResult {
  /// Numbers, strings, lists: whatever the tables and figures read (steps, success, outcome,
  /// per-task steps, the module sequence...). By convention:
  ///   "steps"    the trial's step count (the progress bar's steps/s)
  ///   "timeline" {"segments": [[start, end, lane, label], ...], "events": [[step, label], ...]}
  ///              for module-timeline figures.
  nlohmann::json metrics = nlohmann::json::object();
  /// Files written into run_dir, relative to it ("trace.csv").
  std::vector<std::string> artefacts;
};

class TrialKind {
 public:
  virtual ~TrialKind() = default;
  /// The name experiment files use in `kind:` ("abstract-tasks").
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// One line for `officebot validate` and the docs.
  [[nodiscard]] virtual std::string_view description() const = 0;
  /// Checks one variant's merged params at load; throws LoadError (doc.fail) at the bad node.
  /// Paths inside params are relative to e.folder. The experiment's assets are already resolved.
  virtual void validate(const YamlDoc& doc, const YAML::Node& params, const Experiment& e) const = 0;
  /// Resources for one worker thread; nullptr when the kind needs none.
  [[nodiscard]] virtual std::unique_ptr<WorkerContext> make_worker_context(const Experiment& /*e*/) const {
    return nullptr;
  }
  /// Runs one trial. Must depend only on `trial` (params, seed): never on time, thread or order.
  /// Trouble in the trial goes in the metrics (outcome); an exception aborts the whole run.
  [[nodiscard]] virtual TrialResult run(const Trial& trial, WorkerContext* context) const = 0;
};

/// What a figure maker receives.
struct FigureInput {
  const FigureSpec& spec;
  /// The results.json object of the whole run ("plan", "trials", "tables"). Each trial object
  /// holds experiment, variant, index, seed, run (its folder under runs/), params, metrics, artefacts.
  const nlohmann::json& results;
  /// The trials of the figure's experiment, in plan order (result.json objects).
  std::vector<const nlohmann::json*> trials;
  /// The results folder (run artefacts are under runs/<run id>/).
  std::filesystem::path dir;
};

/// Draws figures of a type the lab does not draw itself (e.g. "trajectory", over a top-down
/// render of the office). Registered by the app.
class FigureMaker {
 public:
  virtual ~FigureMaker() = default;
  [[nodiscard]] virtual std::string_view type() const = 0;
  /// Checks the figure's keys at load (the map node of the figure); throws LoadError.
  virtual void validate(const YamlDoc& doc, const YAML::Node& figure) const = 0;
  /// Writes a PNG at `png`.
  virtual void make(const FigureInput& input, const std::filesystem::path& png) const = 0;
};

/// Trial kinds and figure makers by name. Built once at start-up, then read-only (shared by threads).
class Registry {
 public:
  /// Throws std::invalid_argument when the name is taken.
  void add_kind(std::unique_ptr<TrialKind> kind);
  void add_figure(std::unique_ptr<FigureMaker> maker);
  [[nodiscard]] const TrialKind* kind(std::string_view name) const;
  [[nodiscard]] const FigureMaker* figure(std::string_view type) const;
  [[nodiscard]] std::vector<std::string> kind_names() const;
  [[nodiscard]] std::vector<std::string> figure_types() const;

 private:
  std::map<std::string, std::unique_ptr<TrialKind>, std::less<>> kinds_;
  std::map<std::string, std::unique_ptr<FigureMaker>, std::less<>> figures_;
};

/// The kinds built into the lab: `abstract-tasks` (the planner's abstract episode on a task file).
void register_builtin_kinds(Registry& registry);

}  // namespace officebot::lab
