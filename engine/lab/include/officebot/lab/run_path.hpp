#pragma once
/// \file A run's path as the trial kinds write it (path.json, `format: officebot-path/1`) and
/// the `trajectory` figure reads it back (render/trajectory_figure.hpp).
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace officebot::lab {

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

}  // namespace officebot::lab
