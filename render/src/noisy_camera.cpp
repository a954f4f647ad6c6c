#include "officebot/render/noisy_camera.hpp"

namespace officebot::render {

CameraEffects camera_noise(const nlohmann::json& value) {
  if (value.is_number()) {
    CameraEffects e;
    e.gaussian_sigma = value.get<double>();
    return e;
  }
  return parse_effects(value.get<std::string>());
}

Image NoisyCamera::capture(const world::SceneState& scene, const Eigen::Isometry3d& camera_to_world,
                           const robot::CameraIntrinsics& intrinsics) {
  Image out;
  capture_into(scene, camera_to_world, intrinsics, out);
  return out;
}

void NoisyCamera::capture_into(const world::SceneState& scene, const Eigen::Isometry3d& camera_to_world,
                               const robot::CameraIntrinsics& intrinsics, Image& out) {
  inner_.capture_into(scene, camera_to_world, intrinsics, out);
  Rng noise = effects_stream(seed_, frames_++, "faults-camera");
  apply_effects(effects_, out, noise);
}

}  // namespace officebot::render
