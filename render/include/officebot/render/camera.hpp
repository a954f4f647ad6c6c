#pragma once
/// \file The robot's camera rendered off-screen (OSMesa or EGL): robot::CameraPort's implementation.
#include <memory>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "officebot/core/image.hpp"
#include "officebot/render/context.hpp"
#include "officebot/render/ground_truth.hpp"
#include "officebot/render/scene_renderer.hpp"
#include "officebot/robot/camera.hpp"
#include "officebot/world/office.hpp"

namespace officebot::render {

/// World -> GL clip coordinates for a pinhole camera at `camera_to_world` (optical axis local +x,
/// local +z up in the image, local +y to the left), square pixels, horizontal field of view
/// from `intrinsics`. The image's top row lands on GL row 0 (so read-back needs no flip): faces
/// are mirrored, draw with SceneRenderer::draw(..., mirrored = true).
[[nodiscard]] Eigen::Matrix4f camera_view_projection(const Eigen::Isometry3d& camera_to_world,
                                                     const robot::CameraIntrinsics& intrinsics);

/// Where a world point appears in the camera's image: pixel coordinates with (0, 0) the top-left
/// corner of the top-left pixel (pixel (i, j) covers [i, i+1) x [j, j+1)); nullopt when the point
/// is behind the near plane. Not clipped to the image.
[[nodiscard]] std::optional<Eigen::Vector2d> project_to_pixel(const Eigen::Isometry3d& camera_to_world,
                                                              const robot::CameraIntrinsics& intrinsics,
                                                              const Eigen::Vector3d& world_point);

/// The robot camera: renders the office through its own GL context (OSMesa or EGL, the name is
/// historical; made in the constructing thread; capture() makes it current, so use a camera from one thread at a time — the runner
/// gives each worker thread its own camera). Resolution and field of view come with every
/// capture (robot::CameraIntrinsics: 160x120 and 60 degrees by default); a change of size
/// reallocates the framebuffer once.
class OsmesaCamera final : public robot::CameraPort {
 public:
  /// Lit as the office says (its `lighting:` key, render/lighting.hpp; the default preset without
  /// one), on the backend of $OFFICEBOT_GL (GlContext()).
  explicit OsmesaCamera(const world::OfficeModel& office);
  OsmesaCamera(const world::OfficeModel& office, const Lighting& lighting);
  OsmesaCamera(const world::OfficeModel& office, const Lighting& lighting, GlBackend backend);
  ~OsmesaCamera() override;
  OsmesaCamera(OsmesaCamera&&) noexcept;
  OsmesaCamera& operator=(OsmesaCamera&&) noexcept;

  /// RGB, top row first, intrinsics.width x intrinsics.height.
  Image capture(const world::SceneState& scene, const Eigen::Isometry3d& camera_to_world,
                const robot::CameraIntrinsics& intrinsics) override;
  /// The same into `out`, reusing its storage.
  void capture_into(const world::SceneState& scene, const Eigen::Isometry3d& camera_to_world,
                    const robot::CameraIntrinsics& intrinsics, Image& out) override;

  /// The colour frame (exactly capture_into's bytes) and its ground truth: label ids, depth in
  /// metres, and the doors in view with their boxes, visible fractions, distances and bearings
  /// (render/ground_truth.hpp). An opt-in second pass through the same context: the label
  /// pass costs about one more frame, plus a 3x-wider pass per door in view for its visible
  /// fraction; capture() and capture_into() are untouched by it.
  void capture_labelled(const world::SceneState& scene, const Eigen::Isometry3d& camera_to_world,
                        const robot::CameraIntrinsics& intrinsics, LabelledFrame& out);

  [[nodiscard]] GlContext& context() noexcept;
  [[nodiscard]] SceneRenderer& renderer() noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace officebot::render
