// Ground truth beside the camera frame (render/ground_truth.*, OsmesaCamera::capture_labelled):
// labels agree with the colour frame, label boxes with the geometry projected independently,
// depth with known distances, visible fractions with what is cut off.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "officebot/render/camera.hpp"
#include "officebot/render/ground_truth.hpp"
#include "officebot/render/png.hpp"
#include "render/render_support.hpp"

namespace officebot::render {
namespace {

using test::builtin_office;
using test::hsv;

constexpr double kPi = std::numbers::pi;

OsmesaCamera& camera() {
  static OsmesaCamera c(builtin_office());
  return c;
}

world::SceneState all_open() {
  world::SceneState s = camera().renderer().start_state();
  s.door_open.assign(s.door_open.size(), true);
  return s;
}

// From the corridor, `distance` from door k's doorway, camera at `height`, facing the room.
Eigen::Isometry3d facing(const world::Door& door, double distance, double height = 0.045, double sideways = 0) {
  const Eigen::Vector2d side(-door.into_room.y(), door.into_room.x());
  const Eigen::Vector2d eye = door.centre - distance * door.into_room + sideways * side;
  return test::camera_pose({eye.x(), eye.y(), height}, door.into_room);
}

// The pinhole model written out (not project_to_pixel): u = W/2 - f Y/X, v = H/2 - f Z/X.
Eigen::Vector2d pinhole(const Eigen::Isometry3d& camera_to_world, const robot::CameraIntrinsics& k, const Eigen::Vector3d& p) {
  const Eigen::Vector3d c = camera_to_world.inverse() * p;
  const double f = 0.5 * k.width / std::tan(0.5 * k.horizontal_fov);
  return {0.5 * k.width - f * c.y() / c.x(), 0.5 * k.height - f * c.z() / c.x()};
}

TEST(Labels, PartLabelsFollowRolesAndFloors) {
  const auto& office = builtin_office();
  const std::vector<std::uint16_t> labels = part_labels(office);
  ASSERT_EQ(labels.size(), office.parts.size());
  for (std::size_t i = 0; i < office.parts.size(); ++i) {
    const auto& part = office.parts[i];
    if (part.node == "floor_corridor") {
      EXPECT_EQ(labels[i], make_label(LabelClass::Floor, 0));
    }
    if (part.node == "floor_room3") {
      EXPECT_EQ(labels[i], 2003);
    }
    if (part.role == world::PartRole::DoorFrame) {
      EXPECT_EQ(labels[i], 3000 + part.owner) << part.node;
    }
    if (part.role == world::PartRole::DoorPanel) {
      EXPECT_EQ(labels[i], 4000 + part.owner) << part.node;
    }
  }
  EXPECT_EQ(label_class(3002), LabelClass::DoorFrame);
  EXPECT_EQ(label_instance(3002), 2);
  EXPECT_TRUE(is_door_label(4001, 1));
  EXPECT_FALSE(is_door_label(4001, 2));
  EXPECT_FALSE(is_door_label(2001));
}

// The labelled capture is an extra pass: its colour frame is exactly the plain capture's.
TEST(Labels, LabelledCaptureLeavesTheColourFrameAsThePlainCaptureMakesIt) {
  const auto& door = builtin_office().doors[1];
  const Eigen::Isometry3d pose = facing(door, 0.3, 0.045, 0.05);
  const robot::CameraIntrinsics k;
  const Image plain = camera().capture(all_open(), pose, k);
  LabelledFrame frame;
  camera().capture_labelled(all_open(), pose, k, frame);
  EXPECT_EQ(frame.colour.rgb, plain.rgb);
  EXPECT_EQ(camera().capture(all_open(), pose, k).rgb, plain.rgb);
  ASSERT_EQ(frame.labels.size(), static_cast<std::size_t>(k.width * k.height));
  ASSERT_EQ(frame.depth.size(), frame.labels.size());
}

class DoorLabels : public ::testing::TestWithParam<int> {};

// Facing door k from the corridor in a noise-free frame: every pixel labelled door k's frame
// has door k's hue (within 3 degrees) and is saturated; every strongly saturated pixel of that
// hue is labelled door k.
TEST_P(DoorLabels, PixelsLabelledDoorKHaveDoorKsHue) {
  const int k = GetParam();
  const auto& office = builtin_office();
  const world::Door& door = office.doors[static_cast<std::size_t>(k)];
  const double hue = hsv(office.rooms[static_cast<std::size_t>(door.room_index)].colour).h;
  LabelledFrame frame;
  camera().capture_labelled(all_open(), facing(door, 0.25, 0.045, 0.03), {}, frame);
  const auto dir = test::scratch("labels-door-" + std::to_string(k));
  write_png(frame.colour, dir / "colour.png");
  write_png(label_preview(frame.labels, frame.width(), frame.height(), office), dir / "labels.png");
  int labelled = 0, agree = 0, saturated = 0, saturated_labelled = 0;
  for (int y = 0; y < frame.height(); ++y)
    for (int x = 0; x < frame.width(); ++x) {
      const auto c = hsv(frame.colour.at(x, y));
      const bool is_door = frame.label(x, y) == make_label(LabelClass::DoorFrame, k);
      if (is_door) {
        ++labelled;
        if (test::hue_distance(c.h, hue) < 3.0 && c.s > 0.6) ++agree;
      }
      if (c.s > 0.7 && test::hue_distance(c.h, hue) < 10.0) {
        ++saturated;
        if (is_door) ++saturated_labelled;
      }
    }
  EXPECT_GT(labelled, 1000);
  EXPECT_EQ(agree, labelled);
  EXPECT_EQ(saturated_labelled, saturated);
}

// The box of door k's labels holds the projections of its frame's corridor-side corners (from
// the mesh bounds and the intrinsics, within a pixel) and lies inside the box of all eight
// corners of the frame's bounds.
TEST_P(DoorLabels, LabelBoxContainsTheProjectedCorners) {
  const int k = GetParam();
  const auto& office = builtin_office();
  const world::Door& door = office.doors[static_cast<std::size_t>(k)];
  const auto& bounds = office.parts[static_cast<std::size_t>(office.part_index(door.frame_node))].bounds;
  const robot::CameraIntrinsics intr;
  const Eigen::Isometry3d pose = facing(door, 0.25);
  LabelledFrame frame;
  camera().capture_labelled(all_open(), pose, intr, frame);
  const DoorInView* seen = nullptr;
  for (const auto& d : frame.doors)
    if (d.door == k) seen = &d;
  ASSERT_NE(seen, nullptr);
  const double near_y = door.into_room.y() > 0 ? bounds.min().y() : bounds.max().y();
  Eigen::AlignedBox2d all;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner((c & 1) ? bounds.max().x() : bounds.min().x(), (c & 2) ? bounds.max().y() : bounds.min().y(),
                                 (c & 4) ? bounds.max().z() : bounds.min().z());
    const Eigen::Vector2d px = pinhole(pose, intr, corner);
    all.extend(px);
    if (std::fabs(corner.y() - near_y) > 1e-6) continue;
    EXPECT_GE(px.x(), seen->box.x0 - 1.0) << "corner " << c;
    EXPECT_LE(px.x(), seen->box.x1 + 1.0) << "corner " << c;
    EXPECT_GE(px.y(), seen->box.y0 - 1.0) << "corner " << c;
    EXPECT_LE(px.y(), seen->box.y1 + 1.0) << "corner " << c;
  }
  EXPECT_GE(seen->box.x0, all.min().x() - 1.0);
  EXPECT_LE(seen->box.x1, all.max().x() + 1.0);
  EXPECT_GE(seen->box.y0, all.min().y() - 1.0);
  EXPECT_LE(seen->box.y1, all.max().y() + 1.0);
  // In full view with nothing in front, it is wholly visible.
  EXPECT_GT(seen->visible_fraction, 0.98);
  EXPECT_LT(seen->truncation, 0.01);
  EXPECT_LT(seen->occlusion, 0.02);
  EXPECT_TRUE(seen->open);
  EXPECT_EQ(seen->room, door.room);
  // Geometry: 0.25 m in front (the camera 0.25 m from the doorway's centre line), on the axis.
  EXPECT_NEAR(seen->distance, 0.25, 1e-9);
  EXPECT_NEAR(seen->bearing, 0.0, 1e-9);
  EXPECT_NEAR(seen->viewing_angle, 0.0, 1e-9);
  EXPECT_FALSE(seen->from_room);
}

INSTANTIATE_TEST_SUITE_P(Doors, DoorLabels, ::testing::Values(0, 1, 2, 3));

// Facing the wall head-on, shifted sideways so that the doorway's centre is on the image's left
// edge, the door is cut in half (up to the posts' side faces): mostly truncated; a little is
// occluded (a post's side face seen obliquely is hidden by the wall it stands in).
TEST(Labels, VisibleFractionSeparatesTruncationFromOcclusion) {
  const auto& office = builtin_office();
  const world::Door& door = office.doors[0];
  const robot::CameraIntrinsics intr;
  const double distance = 0.25, shift = distance * std::tan(0.5 * intr.horizontal_fov);
  LabelledFrame frame;
  camera().capture_labelled(all_open(), facing(door, distance, 0.045, -shift), intr, frame);
  const DoorInView* seen = nullptr;
  for (const auto& d : frame.doors)
    if (d.door == 0) seen = &d;
  ASSERT_NE(seen, nullptr);
  write_png(label_preview(frame.labels, frame.width(), frame.height(), office), test::scratch("labels-cut") / "labels.png");
  EXPECT_NEAR(seen->truncation, 0.5, 0.08);
  EXPECT_LT(seen->occlusion, 0.12);
  EXPECT_NEAR(seen->visible_fraction, (1.0 - seen->truncation) * (1.0 - seen->occlusion), 1e-12);
  EXPECT_EQ(seen->box.x0, 0);
  EXPECT_NEAR(seen->bearing, 0.5 * intr.horizontal_fov, 1e-6);
  EXPECT_NEAR(seen->viewing_angle, 0.5 * intr.horizontal_fov, 1e-6);
  EXPECT_NEAR(seen->distance, std::hypot(distance, shift), 1e-9);
}

TEST(Labels, ClosedDoorsAreLabelledByTheirPanel) {
  const auto& office = builtin_office();
  const world::Door& door = office.doors[2];
  world::SceneState s = all_open();
  s.door_open[2] = false;
  LabelledFrame frame;
  camera().capture_labelled(s, facing(door, 0.25), {}, frame);
  const std::uint16_t centre = frame.label(frame.width() / 2, frame.height() / 2 + 10);
  EXPECT_EQ(centre, make_label(LabelClass::DoorPanel, 2));
  ASSERT_FALSE(frame.doors.empty());
  bool found = false;
  for (const auto& d : frame.doors)
    if (d.door == 2) {
      found = true;
      EXPECT_FALSE(d.open);
      EXPECT_GT(d.visible_fraction, 0.98);
    }
  EXPECT_TRUE(found);
  // The panel is black in the colour frame.
  const auto c = hsv(frame.colour.at(frame.width() / 2, frame.height() / 2 + 10));
  EXPECT_LT(c.v, 0.02);
}

// A tiny office: one wall (its face at x = 1) and a floor.
world::OfficeModel wall_office() {
  world::OfficeModel office;
  office.name = "wall";
  office.parts.push_back(test::floor_part({0.5f, 0.5f, 0.5f}, 3.0f));
  office.parts.back().node = "floor";
  office.parts.push_back(test::box_part("wall", world::PartRole::Static, -1, {0.8f, 0.8f, 0.8f},
                                        {1.0f, -2.0f, 0.0f}, {1.05f, 3.0f, 1.0f}));
  office.corridor_floor_nodes = {"floor"};
  test::finish(office);
  return office;
}

// Facing the wall head-on from known distances, depth at the image centre equals the distance
// within a millimetre; across the image it is the same (z-depth, not the ray's length).
TEST(Depth, FacingAWallDepthIsItsDistance) {
  const world::OfficeModel office = wall_office();
  OsmesaCamera cam(office);
  const robot::CameraIntrinsics intr;
  for (double d : {0.05, 0.2, 0.75, 2.0, 4.0}) {
    LabelledFrame frame;
    cam.capture_labelled(cam.renderer().start_state(), test::camera_pose({1.0 - d, 0.5, 0.5}, {1, 0}), intr, frame);
    EXPECT_NEAR(frame.depth_at(80, 60), d, 1e-3) << "distance " << d;
    EXPECT_NEAR(frame.depth_at(79, 59), d, 1e-3) << "distance " << d;
    EXPECT_NEAR(frame.depth_at(5, 60), d, 1e-3) << "distance " << d;
    EXPECT_EQ(frame.label(80, 60), make_label(LabelClass::Static, 0));
  }
}

// Over a floor, a horizontal camera at height h sees the floor in row v (centre v + 0.5) at
// z-depth h f / (v + 0.5 - H/2); nothing (depth 0) where only the background shows.
TEST(Depth, FloorRowsFollowTheGroundPlane) {
  const world::OfficeModel office = wall_office();
  OsmesaCamera cam(office);
  const robot::CameraIntrinsics intr;
  const double h = 0.1, f = 0.5 * intr.width / std::tan(0.5 * intr.horizontal_fov);
  LabelledFrame frame;
  // The wall behind, 1.8 m of floor ahead and nothing beyond it: high rows show the background.
  cam.capture_labelled(cam.renderer().start_state(), test::camera_pose({1.2, 0.5, h}, {1, 0}), intr, frame);
  for (int v : {70, 90, 110, 119}) {
    const double expected = h * f / (v + 0.5 - 0.5 * intr.height);
    EXPECT_NEAR(frame.depth_at(80, v), expected, std::max(1e-3, 1e-3 * expected)) << "row " << v;
    EXPECT_EQ(frame.label(80, v), make_label(LabelClass::Floor, 0)) << "row " << v;
  }
  EXPECT_EQ(frame.depth_at(80, 10), 0.0f);
  EXPECT_EQ(frame.label(80, 10), make_label(LabelClass::None, 0));
}

}  // namespace
}  // namespace officebot::render
