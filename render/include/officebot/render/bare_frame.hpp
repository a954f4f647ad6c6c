#pragma once
/// \file The bare limit the camera is measured against (`officebot bench`, tests/bench): raw
/// GL drawing the office's meshes at a camera's size with nothing of the camera's own — its
/// own context drawing into the OSMesa buffer (EGL, which has no such buffer: into a framebuffer
/// object of that size), every part's triangles in one buffer, a minimal shader, one draw call,
/// depth test and back-face culling like the camera, glReadPixels in RGBA.
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "officebot/render/context.hpp"
#include "officebot/robot/camera.hpp"
#include "officebot/world/office.hpp"

namespace officebot::render {

/// The benchmarks' reference view of the built-in office: the camera in the corridor's west part,
/// 3 cm above the floor, looking east 8 degrees to the left (doors 1, 2 and 4 in view). Both
/// `officebot bench` and the Google Benchmark camera benchmarks measure from it.
[[nodiscard]] Eigen::Isometry3d benchmark_view();

/// A bare frame of the office: the limit the real camera is measured against.
class BareFrame {
 public:
  /// Makes its own context (core 3.3) of the intrinsics' size, looking from `camera_to_world`,
  /// on the backend of $OFFICEBOT_GL (GlContext()).
  BareFrame(const world::OfficeModel& office, const robot::CameraIntrinsics& intrinsics,
            const Eigen::Isometry3d& camera_to_world);
  BareFrame(const world::OfficeModel& office, const robot::CameraIntrinsics& intrinsics,
            const Eigen::Isometry3d& camera_to_world, GlBackend backend);
  ~BareFrame();
  BareFrame(const BareFrame&) = delete;
  BareFrame& operator=(const BareFrame&) = delete;

  /// Clear, draw, read back (RGBA). Makes the context current first.
  void frame();
  [[nodiscard]] const std::vector<std::uint8_t>& pixels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace officebot::render
