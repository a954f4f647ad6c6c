#pragma once
/// \file Experiment files (`format: officebot-experiment/1`, every key in docs/experiments.md):
/// what to run (a trial kind and its parameters, variants, seed, repetitions) and what to report
/// (tables beside the paper's numbers, figures). A Plan is the top file plus everything it includes.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace officebot::lab {

class Registry;

/// One configuration to compare (e.g. adjustment on / off): the experiment's params with the
/// variant's overrides merged in (maps merge key by key, anything else is replaced).
struct Variant {
  std::string name;
  std::string description;
  nlohmann::json params = nlohmann::json::object();
  /// Values set by a sweep (dotted parameter path -> value); empty for listed variants.
  nlohmann::json sweep = nlohmann::json::object();
  /// The variant's own experiment seed (`seed:` in the variant, or a sweep over `seed`), for
  /// repeating the same trials over other draws; unset: the experiment's seed (paired variants).
  std::optional<std::uint64_t> seed;
};

/// A table of the report (declarative). Types:
///  compare  metric per variant (mean, 95 % CI, sd, min, max) and the reduction from `baseline`
///           to `treatment` with its CI, beside the paper's numbers;
///  summary  min / mean / max of a metric per variant beside the paper's (Table 2's form);
///  outcomes counts of each value of a categorical metric per variant.
struct TableSpec {
  std::string id;
  std::string title;
  std::string type;
  /// The metric's path in a trial's metrics ("steps", "tasks.done").
  std::string metric;
  /// Variants shown, in order (default: all of the experiment's).
  std::vector<std::string> variants;
  /// compare only.
  std::string baseline;
  std::string treatment;
  bool paired = true;
  double confidence = 0.95;
  /// summary only: digits after the point in the report's cells (1; ratios such as path_ratio want 3).
  int decimals = 1;
  /// The paper's numbers for this table (from the file's `paper.<id>`), or null.
  nlohmann::json paper;
};

/// A figure of the report: `type` is bars | histogram | heatmap | timeline | trace (drawn by the
/// lab with PLplot) or a type an app-registered FigureMaker draws (e.g. trajectory). All its keys
/// are kept in `options`.
struct FigureSpec {
  std::string id;
  std::string title;
  std::string type;
  nlohmann::json options = nlohmann::json::object();
};

/// A file the plan was read from, with its SHA-256 (provenance).
struct FileHash {
  /// Relative to the top file's folder.
  std::string path;
  std::string sha256;
};

struct Experiment {
  std::string name;
  std::string description;
  /// Where ours differ from the paper and why (markdown: paragraphs, "- " lists), printed after
  /// the experiment's tables and figures. Reasons only: the numbers are in the tables.
  std::string discussion;
  /// The file it came from, relative to the top file's folder; `folder` is where its relative
  /// paths are resolved (absolute or relative to the working directory).
  std::string file;
  std::filesystem::path folder;
  /// office, robot, modules, planner, library: paths resolved against `folder` (only those given).
  std::map<std::string, std::filesystem::path> assets;
  std::string kind;
  nlohmann::json params = nlohmann::json::object();
  std::vector<Variant> variants;
  /// The experiment seed; trial i of every variant without a seed of its own runs with
  /// trial_seed(i) (paired variants).
  std::uint64_t seed = 1;
  int repetitions = 1;
  std::vector<TableSpec> tables;
  std::vector<FigureSpec> figures;

  /// Rng(seed).derive(index).seed(): a function of the experiment seed and the index only.
  [[nodiscard]] std::uint64_t trial_seed(int index) const;
  /// The seed of trial `index` of `variant`: Rng(variant.seed or seed).derive(index).seed().
  [[nodiscard]] std::uint64_t trial_seed(const Variant& variant, int index) const;
  [[nodiscard]] const Variant* variant(std::string_view name) const;
};

/// One trial of a plan, by position.
struct TrialRef {
  std::size_t experiment = 0;
  std::size_t variant = 0;
  int index = 0;
};

struct Plan {
  std::string name;
  std::string description;
  std::vector<Experiment> experiments;
  /// Every file read (the top file first), with its hash.
  std::vector<FileHash> files;

  /// Trials in plan order: experiments in file order, then variants in order, then index 0..n-1.
  /// That order is the global trial index used by shards and MPI ranks, and the order of results.json.
  [[nodiscard]] std::vector<TrialRef> trials() const;
  /// The plan as stored in results.json (everything the report needs; no machine-local paths).
  [[nodiscard]] nlohmann::json to_json() const;
  /// Reads what to_json wrote (for `officebot report` / `merge`; assets and folders are not restored).
  static Plan from_json(const nlohmann::json& j);
};

/// Loads and validates an experiment file and its includes: every key, every variant's params
/// (by the kind's validate), every table and figure. Throws LoadError at file:line:column.
[[nodiscard]] Plan load_plan(const std::filesystem::path& file, const Registry& registry);

/// "<experiment>/<variant>/<index, 4 digits>": the run's folder under runs/.
[[nodiscard]] std::string run_id(const Experiment& e, const Variant& v, int index);

/// The metric at a dotted path of a trial's metrics (nullptr when absent).
[[nodiscard]] const nlohmann::json* metric_at(const nlohmann::json& metrics, std::string_view path);

}  // namespace officebot::lab
