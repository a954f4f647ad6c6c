#pragma once
/// \file Labelled frame datasets (`officebot frames`): camera poses over an office, and a
/// folder of PNG frames per camera-effect level, label and depth PNGs and COCO-style
/// annotations (docs/perception-datasets.md).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "officebot/render/camera_effects.hpp"
#include "officebot/render/scene_renderer.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/world/office.hpp"

namespace officebot::render {

/// Where the robot stands for one frame, and the doors' states then.
struct DatasetPose {
  robot::Pose2 base;            ///< the robot's base on the floor (metres, radians)
  std::vector<bool> door_open;  ///< per door (OfficeModel::doors)
};

enum class PoseMode {
  Random,      ///< uniform over the free floor (rooms and corridor), uniform heading
  Trajectory,  ///< `count` rows evenly spaced along a trace.csv of `officebot drive`
  Grid,        ///< a square grid over the free floor: count/8 positions evenly spread, 8 headings each
};

struct PoseSpec {
  PoseMode mode = PoseMode::Random;
  std::filesystem::path trace;     ///< Trajectory: the trace.csv (columns step,time,x,y,theta,...)
  int count = 100;                 ///< frames wanted (Trajectory: at most the trace's rows)
  std::uint64_t seed = 1;          ///< positions (Random) and door states (every mode)
  double closed_probability = 0.25;///< each door closed independently per frame
  double clearance = 0.04;         ///< metres of free floor around the robot's centre (Random, Grid)
};

/// Parses "random", "grid" or "trajectory:FILE" into spec.mode (and spec.trace); throws
/// std::invalid_argument otherwise.
void parse_pose_mode(const std::string& text, PoseSpec& spec);

/// The robot poses of a trace.csv (x, y, theta columns found by the header). Throws
/// std::runtime_error naming the file and line if it cannot be read.
[[nodiscard]] std::vector<robot::Pose2> read_trace_poses(const std::filesystem::path& trace_csv);

/// The poses of a dataset, a function of the office and `spec` only.
[[nodiscard]] std::vector<DatasetPose> make_poses(const world::OfficeModel& office, const PoseSpec& spec);

/// One camera model: the same frames are written once per level.
struct EffectLevel {
  std::string name = "clean";   ///< folder name under images/ (letters, digits, '-', '_')
  CameraEffects effects;
};

/// Parses "NAME:key=value,..." (or "NAME" alone: no effect) into a level; throws
/// std::invalid_argument for a bad name or effect.
[[nodiscard]] EffectLevel parse_effect_level(const std::string& text);

struct DatasetSpec {
  std::filesystem::path out;                ///< the dataset folder
  std::string office_file;                  ///< recorded in annotations.json, as given
  std::string poses = "random";             ///< recorded: how the poses were made
  robot::CameraIntrinsics intrinsics;       ///< resolution, field of view, clip planes
  Eigen::Isometry3d camera_mount = Eigen::Isometry3d::Identity();  ///< camera in the robot frame
  std::vector<EffectLevel> levels{EffectLevel{}};
  std::uint64_t seed = 1;                   ///< noise streams (and recorded)
  double closed_probability = 0.25;         ///< recorded
  bool previews = false;                    ///< also write previews/NNNNNN.png (false-colour labels)
  /// How the frames are lit (recorded in annotations.json's "lighting"); nullopt: the office's.
  std::optional<Lighting> lighting;
  /// Called after each pose's files are written, with the number of poses done (none: silent).
  std::function<void(std::size_t done)> progress;
};

struct DatasetSummary {
  int frames = 0;          ///< poses rendered
  int images = 0;          ///< frames x levels
  int annotations = 0;     ///< doors in view, over every image
  double seconds = 0;      ///< wall time of the whole write
};

/// Renders and writes the dataset (layout in docs/perception-datasets.md): the per-pose files,
/// then annotations.json last and atomically. The folder's images/, labels/, depth/ and
/// previews/ are replaced. The bytes written depend only on the office, the poses and `spec`.
DatasetSummary write_dataset(const world::OfficeModel& office, const std::vector<DatasetPose>& poses,
                             const DatasetSpec& spec);

}  // namespace officebot::render
