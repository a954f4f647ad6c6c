#pragma once
// The lab's `trajectory` figure (the paper's Figs. 4 and 5): the true paths of one or more runs
// over a top-down render of the office, coloured by the module active on each segment or by run.
// The sim-backed trial kinds write each run's path as path.json (RunPath); the figure reads it.
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "officebot/lab/kind.hpp"
#include "officebot/render/top_down.hpp"
#include "officebot/world/generate.hpp"

namespace officebot::app {

/// A run's path, as path.json holds it (`format: officebot-path/1`).
struct RunPath {
  std::string office;                    ///< the office's name
  std::string office_sha256;             ///< SHA-256 of the office's YAML file: how the figure finds it again
  std::vector<Eigen::Vector2d> points;   ///< true positions (m): the start, then one per step
  std::vector<int> module;               ///< per step: index into `labels` of the sub-goal active then (-1: none)
  std::vector<std::string> labels;       ///< the module sequence ("go-to-room 2", ...)
  std::vector<long> starts;              ///< the step each of `labels` started

  /// Positions rounded to micrometres (a 12,000-step path is about 300 kB).
  [[nodiscard]] nlohmann::json to_json() const;
  /// Throws std::runtime_error when the object is not a path of this format.
  [[nodiscard]] static RunPath from_json(const nlohmann::json& j);
};

/// The office files the trial kinds ran in, by the SHA-256 of their YAML, so that the trajectory
/// figure (drawn from results.json, which holds no machine-local paths) renders the same office.
/// The kinds add theirs when an experiment is validated; find() also looks at the shipped offices
/// (assets_dir()/office/*.yaml), which is what `officebot report` and `merge` rely on. Thread-safe.
class OfficeCatalogue {
 public:
  OfficeCatalogue() = default;
  OfficeCatalogue(const OfficeCatalogue&) = delete;
  OfficeCatalogue& operator=(const OfficeCatalogue&) = delete;
  /// Removes the folder of the offices generated() made.
  ~OfficeCatalogue();
  /// The office.yaml of a generated office (an experiment's `office: {corridor, rooms, seed}`),
  /// added to the catalogue. Made once per spec for the whole process (all threads share it) in a
  /// folder of this catalogue's own under the system's temporary folder, removed with the
  /// catalogue; other processes (MPI ranks, shards) make their own byte-identical copies.
  std::filesystem::path generated(const world::OfficeSpec& spec);
  /// Remembers the file; returns its SHA-256.
  std::string add(const std::filesystem::path& yaml);
  /// The SHA-256 of a file already added (computed once).
  [[nodiscard]] std::string sha256(const std::filesystem::path& yaml);
  [[nodiscard]] std::optional<std::filesystem::path> find(const std::string& sha256);

 private:
  std::mutex mutex_;
  std::mutex generate_mutex_;               ///< held while an office is generated (not while hashing)
  std::filesystem::path generated_root_;    ///< empty until the first generated office
  std::map<std::string, std::filesystem::path> by_sha_;
  std::map<std::filesystem::path, std::string> sha_of_;
};

/// The top-down figure's options (a legend wide enough for "trial 29 (max): 2 -> 1, 12000 steps, failed").
[[nodiscard]] render::TopDownOptions trajectory_figure_options();

/// The `trajectory` figure maker (docs/experiments.md §2): keys variant, run | runs, colour_by,
/// metric, title.
[[nodiscard]] std::unique_ptr<lab::FigureMaker> make_trajectory_figure(std::shared_ptr<OfficeCatalogue> offices);

}  // namespace officebot::app
