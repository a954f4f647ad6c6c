#pragma once
/// \file The camera port: the robot's view of "a camera" (pose in, image out).
/// engine never includes render; render implements this interface with OSMesa and app plugs it in.
#include <numbers>

#include <Eigen/Geometry>

#include "officebot/core/image.hpp"
#include "officebot/world/scene.hpp"

namespace officebot::robot {

struct CameraIntrinsics {
  int width = 160;                                   ///< pixels
  int height = 120;                                  ///< pixels
  double horizontal_fov = 60.0 * std::numbers::pi / 180.0;  ///< radians
  double near_clip = 0.005;                          ///< metres
  double far_clip = 5.0;                             ///< metres
};

/// Pose of a camera: its optical axis is its local +x, local +z is up in the image
/// (the robot's own convention: x forward, y left, z up).
class CameraPort {
 public:
  virtual ~CameraPort() = default;
  /// Renders the office in `scene` as seen from `camera_to_world`.
  virtual Image capture(const world::SceneState& scene, const Eigen::Isometry3d& camera_to_world,
                        const CameraIntrinsics& intrinsics) = 0;
  /// The same into `out`, reusing its storage when the size fits (the control loop's path: no
  /// allocation per frame). By default a capture() moved into `out`.
  virtual void capture_into(const world::SceneState& scene, const Eigen::Isometry3d& camera_to_world,
                            const CameraIntrinsics& intrinsics, Image& out) {
    out = capture(scene, camera_to_world, intrinsics);
  }
};

}  // namespace officebot::robot
