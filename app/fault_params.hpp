#pragma once
// The `faults` parameter of the trial kinds `delivery` and `tasks` (docs/experiments.md §2,
// docs/reliability.md "Faults in the world"): its load-time checks (file:line:column), its
// reading into sim::FaultConfig for a trial, and the camera port that adds the camera noise.
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "officebot/core/yaml.hpp"
#include "officebot/render/camera_effects.hpp"
#include "officebot/robot/camera.hpp"
#include "officebot/sim/faults.hpp"
#include "officebot/world/office.hpp"

namespace officebot::app {

/// What the faults are checked and read against. Which rooms `true` and `from` / `to` stand for:
/// the delivery's rooms (0 when drawn at random per trial), or for the tasks kind the first
/// task's departure (`from`, `to` refused). A fixed start must stay clear of a box.
struct FaultContext {
  bool delivery = true;
  int from = 0, to = 0;                ///< delivery: the fixed rooms, 0 when random
  int first_departure = 0;             ///< tasks: the task file's first departure (0: no task)
  std::optional<Eigen::Vector2d> start;  ///< a fixed start position (none: random)
  double start_clearance = 0;          ///< the robot's radius and a margin, m
};

/// Checks `faults` (a map) against the office; throws LoadError at the bad node.
void check_faults(const YamlDoc& doc, const YAML::Node& faults, const world::OfficeModel& office, const FaultContext& rooms);

/// The trial's faults from the validated params (`rooms` with this trial's from / to).
[[nodiscard]] sim::FaultConfig fault_config(const nlohmann::json& faults, const world::OfficeModel& office,
                                            const FaultContext& rooms);

/// The camera effects of `camera_noise` (a number: read noise in 8-bit levels; a string: a
/// render::parse_effects spec). Throws std::invalid_argument for a bad spec.
[[nodiscard]] render::CameraEffects camera_noise(const nlohmann::json& value);

/// A camera port that adds seeded camera effects to every frame of another: frame k's noise
/// comes from render::effects_stream(seed, k, "faults-camera"), a function of the trial's seed
/// and the frame's index only.
class NoisyCamera final : public robot::CameraPort {
 public:
  NoisyCamera(robot::CameraPort& inner, render::CameraEffects effects, std::uint64_t seed)
      : inner_(inner), effects_(effects), seed_(seed) {}
  Image capture(const world::SceneState& scene, const Eigen::Isometry3d& camera_to_world,
                const robot::CameraIntrinsics& intrinsics) override;
  void capture_into(const world::SceneState& scene, const Eigen::Isometry3d& camera_to_world,
                    const robot::CameraIntrinsics& intrinsics, Image& out) override;

 private:
  robot::CameraPort& inner_;
  render::CameraEffects effects_;
  std::uint64_t seed_;
  std::uint64_t frames_ = 0;
};

}  // namespace officebot::app
