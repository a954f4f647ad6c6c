#include "officebot/render/camera.hpp"

#include <cmath>

#include "officebot/render/gl_api.hpp"
#include "officebot/render/gl_objects.hpp"

namespace officebot::render {
namespace {

// Robot camera axes (x forward, y left, z up) -> GL eye axes (x right, y up, looking down -z).
Eigen::Matrix4d camera_to_gl_eye() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 1) = -1.0;  // x_gl = -y_cam
  m(1, 2) = 1.0;   // y_gl =  z_cam
  m(2, 0) = -1.0;  // z_gl = -x_cam
  m(3, 3) = 1.0;
  return m;
}

}  // namespace

Eigen::Matrix4f camera_view_projection(const Eigen::Isometry3d& camera_to_world,
                                       const robot::CameraIntrinsics& intrinsics) {
  const double n = intrinsics.near_clip, f = intrinsics.far_clip;
  const double fx = 1.0 / std::tan(0.5 * intrinsics.horizontal_fov);
  const double fy = fx * intrinsics.width / intrinsics.height;  // square pixels
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = fx;
  projection(1, 1) = -fy;  // mirrored: the image's top row is GL row 0
  projection(2, 2) = (f + n) / (n - f);
  projection(2, 3) = 2.0 * f * n / (n - f);
  projection(3, 2) = -1.0;
  const Eigen::Matrix4d view = camera_to_gl_eye() * camera_to_world.inverse(Eigen::Isometry).matrix();
  return (projection * view).cast<float>();
}

std::optional<Eigen::Vector2d> project_to_pixel(const Eigen::Isometry3d& camera_to_world,
                                                const robot::CameraIntrinsics& intrinsics,
                                                const Eigen::Vector3d& world_point) {
  const Eigen::Vector3d c = camera_to_world.inverse(Eigen::Isometry) * world_point;
  if (c.x() < intrinsics.near_clip) return std::nullopt;
  const double focal = 0.5 * intrinsics.width / std::tan(0.5 * intrinsics.horizontal_fov);
  return Eigen::Vector2d(0.5 * intrinsics.width - focal * c.y() / c.x(),
                         0.5 * intrinsics.height - focal * c.z() / c.x());
}

struct OsmesaCamera::Impl {
  // Declaration order is destruction order reversed: GL owners die while the context lives.
  GlContext context;
  SceneRenderer renderer;
  RenderTarget target;

  Impl(const world::OfficeModel& office, const Lighting& lighting) : context(), renderer(office, lighting) {}
  ~Impl() {
    // GL objects are deleted in their own context.
    if (!context.is_current()) {
      try {
        context.make_current();
      } catch (...) {
      }
    }
  }
};

OsmesaCamera::OsmesaCamera(const world::OfficeModel& office, const Lighting& lighting)
    : impl_(std::make_unique<Impl>(office, lighting)) {}
OsmesaCamera::~OsmesaCamera() = default;
OsmesaCamera::OsmesaCamera(OsmesaCamera&&) noexcept = default;
OsmesaCamera& OsmesaCamera::operator=(OsmesaCamera&&) noexcept = default;

GlContext& OsmesaCamera::context() noexcept { return impl_->context; }
SceneRenderer& OsmesaCamera::renderer() noexcept { return impl_->renderer; }

Image OsmesaCamera::capture(const world::SceneState& scene, const Eigen::Isometry3d& camera_to_world,
                            const robot::CameraIntrinsics& intrinsics) {
  Image image;
  capture_into(scene, camera_to_world, intrinsics, image);
  return image;
}

void OsmesaCamera::capture_into(const world::SceneState& scene, const Eigen::Isometry3d& camera_to_world,
                                const robot::CameraIntrinsics& intrinsics, Image& out) {
  Impl& m = *impl_;
  m.context.make_current();
  if (m.target.empty() || m.target.width() != intrinsics.width || m.target.height() != intrinsics.height)
    m.target = RenderTarget(intrinsics.width, intrinsics.height);
  m.target.bind();
  m.renderer.draw(scene, camera_view_projection(camera_to_world, intrinsics), true);
  if (out.width != intrinsics.width || out.height != intrinsics.height) out = Image(intrinsics.width, intrinsics.height);
  m.target.read_rgb(out.rgb.data());
}

}  // namespace officebot::render
