#pragma once
/// \file A camera port that adds seeded camera effects to the frames of another (the faults'
/// `camera_noise`, docs/reliability.md "Faults in the world").
#include <cstdint>

#include <nlohmann/json.hpp>

#include "officebot/render/camera_effects.hpp"
#include "officebot/robot/camera.hpp"

namespace officebot::render {

/// The camera effects of `camera_noise` (a number: read noise in 8-bit levels; a string: a
/// parse_effects spec). Throws std::invalid_argument for a bad spec.
[[nodiscard]] CameraEffects camera_noise(const nlohmann::json& value);

/// Adds seeded camera effects to every frame of another port: frame k's noise comes from
/// effects_stream(seed, k, "faults-camera"), a function of the trial's seed and the frame's
/// index only.
class NoisyCamera final : public robot::CameraPort {
 public:
  NoisyCamera(robot::CameraPort& inner, CameraEffects effects, std::uint64_t seed)
      : inner_(inner), effects_(effects), seed_(seed) {}
  Image capture(const world::SceneState& scene, const Eigen::Isometry3d& camera_to_world,
                const robot::CameraIntrinsics& intrinsics) override;
  void capture_into(const world::SceneState& scene, const Eigen::Isometry3d& camera_to_world,
                    const robot::CameraIntrinsics& intrinsics, Image& out) override;

 private:
  robot::CameraPort& inner_;
  CameraEffects effects_;
  std::uint64_t seed_;
  std::uint64_t frames_ = 0;
};

}  // namespace officebot::render
