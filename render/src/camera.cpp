#include "officebot/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "officebot/render/gl_api.hpp"
#include "officebot/render/gl_objects.hpp"
#include "officebot/render/lighting.hpp"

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
  // Ground truth only (capture_labelled): the 3x-wider target of the visibility pass, scratch.
  RenderTarget wide_target;
  std::vector<std::uint8_t> rgba;
  std::vector<float> window_depth;

  // What the ground truth needs of the office (rooms, doors, door frames' bounds), copied so
  // that the camera does not depend on the model's lifetime.
  world::OfficeModel doors_only;

  Impl(const world::OfficeModel& office, const Lighting& lighting, GlBackend backend)
      : context(backend), renderer(office, lighting) {
    doors_only.rooms = office.rooms;
    doors_only.doors = office.doors;
    for (const auto& door : office.doors) {
      const int p = office.part_index(door.frame_node);
      if (p < 0) continue;
      world::MeshPart frame;
      frame.node = door.frame_node;
      frame.bounds = office.parts[static_cast<std::size_t>(p)].bounds;
      doors_only.parts.push_back(std::move(frame));
    }
  }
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

OsmesaCamera::OsmesaCamera(const world::OfficeModel& office) : OsmesaCamera(office, office_lighting(office)) {}
OsmesaCamera::OsmesaCamera(const world::OfficeModel& office, const Lighting& lighting)
    : OsmesaCamera(office, lighting, gl_backend_from_environment()) {}
OsmesaCamera::OsmesaCamera(const world::OfficeModel& office, const Lighting& lighting, GlBackend backend)
    : impl_(std::make_unique<Impl>(office, lighting, backend)) {}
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

namespace {

std::uint16_t label_at(const std::uint8_t* rgba, std::size_t i) {
  return static_cast<std::uint16_t>(rgba[4 * i] | (rgba[4 * i + 1] << 8));
}

// Each door's box and pixel count in a label image (a door not in view: no pixels).
std::vector<DoorInView> doors_in_labels(const std::vector<std::uint16_t>& labels, int w, int h, std::size_t doors) {
  std::vector<DoorInView> found(doors);
  for (std::size_t d = 0; d < doors; ++d) {
    found[d].door = static_cast<int>(d);
    found[d].box = {w, h, 0, 0};
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint16_t l = labels[static_cast<std::size_t>(y) * w + x];
      if (!is_door_label(l)) continue;
      const auto d = static_cast<std::size_t>(label_instance(l));
      if (d >= doors) continue;
      DoorInView& v = found[d];
      ++v.pixels;
      v.box.x0 = std::min(v.box.x0, x);
      v.box.y0 = std::min(v.box.y0, y);
      v.box.x1 = std::max(v.box.x1, x + 1);
      v.box.y1 = std::max(v.box.y1, y + 1);
    }
  return found;
}

}  // namespace

void OsmesaCamera::capture_labelled(const world::SceneState& scene, const Eigen::Isometry3d& camera_to_world,
                                    const robot::CameraIntrinsics& intrinsics, LabelledFrame& out) {
  Impl& m = *impl_;
  capture_into(scene, camera_to_world, intrinsics, out.colour);
  const int w = intrinsics.width, h = intrinsics.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  const Eigen::Matrix4f view_projection = camera_view_projection(camera_to_world, intrinsics);
  // Second pass into the same target: labels in the colour attachment, depth as drawn.
  m.target.bind();
  m.renderer.draw_labels(scene, view_projection, true);
  m.rgba.resize(n * 4);
  m.window_depth.resize(n);
  m.target.read_rgba(m.rgba.data());
  m.target.read_depth(m.window_depth.data());
  out.labels.resize(n);
  out.depth.resize(n);
  // Window depth -> distance along the optical axis (the projection's inverse; 1 = nothing).
  const double near = intrinsics.near_clip, far = intrinsics.far_clip;
  for (std::size_t i = 0; i < n; ++i) {
    out.labels[i] = label_at(m.rgba.data(), i);
    const double d = m.window_depth[i];
    out.depth[i] = d >= 1.0 ? 0.0f
                            : static_cast<float>(2.0 * far * near / ((far + near) - (2.0 * d - 1.0) * (far - near)));
  }

  // Doors in view: boxes and pixel counts from the labels.
  const std::size_t doors = m.renderer.start_state().door_open.size();
  std::vector<DoorInView> found = doors_in_labels(out.labels, w, h, doors);
  // Visibility: each door in view drawn alone on an image plane 3x as wide and high at the same
  // focal length (the camera's image is its centre third).
  robot::CameraIntrinsics wide = intrinsics;
  wide.width = 3 * w;
  wide.height = 3 * h;
  wide.horizontal_fov = 2.0 * std::atan(3.0 * std::tan(0.5 * intrinsics.horizontal_fov));
  out.doors.clear();
  for (std::size_t d = 0; d < doors; ++d) {
    DoorInView& v = found[d];
    if (v.pixels == 0) continue;
    if (m.wide_target.empty() || m.wide_target.width() != wide.width || m.wide_target.height() != wide.height)
      m.wide_target = RenderTarget(wide.width, wide.height);
    m.wide_target.bind();
    m.renderer.draw_labels(scene, camera_view_projection(camera_to_world, wide), true, static_cast<int>(d));
    m.rgba.resize(static_cast<std::size_t>(wide.width) * wide.height * 4);
    m.wide_target.read_rgba(m.rgba.data());
    for (int y = 0; y < wide.height; ++y)
      for (int x = 0; x < wide.width; ++x) {
        if (!is_door_label(label_at(m.rgba.data(), static_cast<std::size_t>(y) * wide.width + x))) continue;
        ++v.unoccluded_pixels;
        if (x >= w && x < 2 * w && y >= h && y < 2 * h) ++v.in_image_pixels;
      }
    // Rasterisation of the two passes can differ by an edge pixel: never report more than all.
    v.unoccluded_pixels = std::max(v.unoccluded_pixels, v.pixels);
    v.in_image_pixels = std::clamp(v.in_image_pixels, v.pixels, v.unoccluded_pixels);
    v.visible_fraction = static_cast<double>(v.pixels) / v.unoccluded_pixels;
    v.truncation = 1.0 - static_cast<double>(v.in_image_pixels) / v.unoccluded_pixels;
    v.occlusion = 1.0 - static_cast<double>(v.pixels) / v.in_image_pixels;
    out.doors.push_back(v);
  }
  const world::SceneState start = m.renderer.start_state();
  for (auto& v : out.doors) {
    const auto d = static_cast<std::size_t>(v.door);
    v.open = d < scene.door_open.size() ? static_cast<bool>(scene.door_open[d]) : static_cast<bool>(start.door_open[d]);
  }
  for (auto& v : out.doors) {
    const world::Door& door = m.doors_only.doors[static_cast<std::size_t>(v.door)];
    v.room = door.room;
    v.colour = m.doors_only.rooms[static_cast<std::size_t>(door.room_index)].colour;
    door_geometry(m.doors_only, v.door, camera_to_world, v);
  }
}

}  // namespace officebot::render
