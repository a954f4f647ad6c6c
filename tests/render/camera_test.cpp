// The robot camera (render/camera.*) on the built-in office: door colours, closed doors, the
// image's orientation and size.
#include <gtest/gtest.h>

#include "officebot/render/camera.hpp"
#include "officebot/render/png.hpp"
#include "render/render_support.hpp"

namespace officebot::render {
namespace {

using test::builtin_office;
using test::hsv;
using test::Hsv;

constexpr double kCameraHeight = 0.03;   // metres above the floor
constexpr double kDoorDistance = 0.15;   // from the doorway's centre line, in the corridor

OsmesaCamera& camera() {
  static OsmesaCamera c(builtin_office());
  return c;
}

const world::Door& door_of_room(int room) {
  for (const auto& d : builtin_office().doors)
    if (d.room == room) return d;
  throw std::runtime_error("no door for room " + std::to_string(room));
}

world::Rgb frame_colour(const world::Door& door) {
  return builtin_office().parts[static_cast<std::size_t>(builtin_office().part_index(door.frame_node))].colour;
}

Eigen::Isometry3d facing(const world::Door& door, double distance = kDoorDistance) {
  const Eigen::Vector2d eye = door.centre - distance * door.into_room;
  return test::camera_pose({eye.x(), eye.y(), kCameraHeight}, door.into_room);
}

world::SceneState with_door(int door_index, bool open) {
  world::SceneState s = camera().renderer().start_state();
  s.door_open[static_cast<std::size_t>(door_index)] = open;
  return s;
}

int door_index(const world::Door& door) {
  return static_cast<int>(&door - builtin_office().doors.data());
}

class DoorFacing : public ::testing::TestWithParam<int> {};

// Seen from the corridor, door k fills the frame: its colour is the dominant saturated hue.
TEST_P(DoorFacing, DominantHueIsTheDoorColour) {
  const world::Door& door = door_of_room(GetParam());
  const Image frame = camera().capture(with_door(door_index(door), true), facing(door), {});
  write_png(frame, test::scratch("camera-door-" + std::to_string(GetParam())) / "open.png");
  const auto dominant = test::dominant_saturated_hue(frame);
  EXPECT_GT(dominant.saturated_fraction, 0.10);
  EXPECT_LT(test::hue_distance(dominant.hue, hsv(frame_colour(door)).h), 3.0)
      << "frame hue " << dominant.hue << ", door colour hue " << hsv(frame_colour(door)).h;
}

// A closed door is black: the doorway's pixels have V near 0 and the door's hue is gone.
TEST_P(DoorFacing, ClosedDoorIsBlack) {
  const world::Door& door = door_of_room(GetParam());
  const robot::CameraIntrinsics intrinsics;
  const Eigen::Isometry3d pose = facing(door);
  const Image frame = camera().capture(with_door(door_index(door), false), pose, intrinsics);
  write_png(frame, test::scratch("camera-door-" + std::to_string(GetParam()) + "-closed") / "closed.png");
  // The panel's opening: door width across, 5..70 mm up (the lintel starts at 75 mm).
  const Eigen::Vector2d across(-door.into_room.y(), door.into_room.x());
  const Eigen::Vector2d a = door.centre + 0.45 * door.width * across, b = door.centre - 0.45 * door.width * across;
  const auto p0 = project_to_pixel(pose, intrinsics, {a.x(), a.y(), 0.070});
  const auto p1 = project_to_pixel(pose, intrinsics, {b.x(), b.y(), 0.005});
  ASSERT_TRUE(p0 && p1);
  const int x0 = std::max(0, static_cast<int>(std::min(p0->x(), p1->x())) + 1);
  const int x1 = std::min(intrinsics.width - 1, static_cast<int>(std::max(p0->x(), p1->x())) - 1);
  const int y0 = std::max(0, static_cast<int>(std::min(p0->y(), p1->y())) + 1);
  const int y1 = std::min(intrinsics.height - 1, static_cast<int>(std::max(p0->y(), p1->y())) - 1);
  ASSERT_GT((x1 - x0) * (y1 - y0), 1000) << "the doorway should cover a good part of the frame";
  double v_max = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) v_max = std::max(v_max, hsv(frame.at(x, y)).v);
  EXPECT_LT(v_max, 0.02);
  EXPECT_LT(test::dominant_saturated_hue(frame).saturated_fraction, 0.005);
}

INSTANTIATE_TEST_SUITE_P(Rooms, DoorFacing, ::testing::Values(1, 2, 3, 4));

// The camera keeps the four door hues at least 40 degrees apart (what perception relies on).
TEST(OsmesaCamera, DoorHuesStayApart) {
  std::vector<double> hues;
  for (int room = 1; room <= 4; ++room) {
    const world::Door& door = door_of_room(room);
    hues.push_back(test::dominant_saturated_hue(camera().capture(with_door(door_index(door), true), facing(door), {})).hue);
  }
  for (std::size_t i = 0; i < hues.size(); ++i)
    for (std::size_t j = i + 1; j < hues.size(); ++j)
      EXPECT_GT(test::hue_distance(hues[i], hues[j]), 40.0) << "rooms " << i + 1 << " and " << j + 1;
}

// Top row first, +y (left) on the left: from the corridor's west end looking east, the top row
// shows the background above the walls and the bottom row the corridor floor; door 1 (north
// wall, on the camera's left) lies in the left half of the image.
TEST(OsmesaCamera, ImageIsTopRowFirstAndLeftIsLeft) {
  const robot::CameraIntrinsics intrinsics;
  const world::Door& door = door_of_room(1);
  const Eigen::Vector3d eye(door.centre.x() - 0.25, 0.60, kCameraHeight);
  const Eigen::Isometry3d pose = test::camera_pose(eye, {1.0, 0.0});
  const Image frame = camera().capture(camera().renderer().start_state(), pose, intrinsics);
  write_png(frame, test::scratch("camera-orientation") / "east.png");
  const world::Rgb bg = camera().renderer().lighting().background;
  EXPECT_LE(test::channel_error(frame.at(intrinsics.width / 2, 0), bg), 1);
  const Hsv floor = hsv(frame.at(intrinsics.width / 2, intrinsics.height - 1));
  EXPECT_LT(floor.s, 0.05);
  EXPECT_GT(floor.v, 0.3);
  // Where the red frame shows up: the projection of its centre says where it must be.
  const auto expected = project_to_pixel(pose, intrinsics, {door.centre.x(), door.centre.y() - 0.015, 0.09});
  ASSERT_TRUE(expected);
  EXPECT_LT(expected->x(), intrinsics.width / 2.0);
  double sum_x = 0;
  int red = 0;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const Hsv c = hsv(frame.at(x, y));
      if (c.s > 0.5 && c.v > 0.15 && test::hue_distance(c.h, hsv(frame_colour(door)).h) < 10) {
        sum_x += x;
        ++red;
      }
    }
  ASSERT_GT(red, 20);
  EXPECT_LT(sum_x / red, intrinsics.width / 2.0);
}

// The frame has the size the intrinsics ask for, and a change of size between frames works.
TEST(OsmesaCamera, ResolutionFollowsIntrinsics) {
  const world::Door& door = door_of_room(2);
  for (const auto& [w, h] : {std::pair{80, 60}, std::pair{320, 240}, std::pair{160, 120}}) {
    robot::CameraIntrinsics intrinsics;
    intrinsics.width = w;
    intrinsics.height = h;
    const Image frame = camera().capture(camera().renderer().start_state(), facing(door), intrinsics);
    EXPECT_EQ(frame.width, w);
    EXPECT_EQ(frame.height, h);
    ASSERT_EQ(frame.rgb.size(), static_cast<std::size_t>(w * h * 3));
    EXPECT_LT(test::hue_distance(test::dominant_saturated_hue(frame).hue, hsv(frame_colour(door)).h), 3.0);
  }
}

// project_to_pixel agrees with the renderer: the image centre is on the optical axis, a point
// 10 cm ahead and tan(30 deg) * 10 cm to the left sits on the left edge (60 degree field).
TEST(OsmesaCamera, ProjectionMatchesFieldOfView) {
  const robot::CameraIntrinsics intrinsics;
  const Eigen::Isometry3d pose = test::camera_pose({0.2, 0.6, 0.03}, {1.0, 0.0});
  const auto centre = project_to_pixel(pose, intrinsics, {0.3, 0.6, 0.03});
  const auto left = project_to_pixel(pose, intrinsics, {0.3, 0.6 + 0.1 * std::tan(M_PI / 6), 0.03});
  ASSERT_TRUE(centre && left);
  EXPECT_NEAR(centre->x(), 80.0, 1e-9);
  EXPECT_NEAR(centre->y(), 60.0, 1e-9);
  EXPECT_NEAR(left->x(), 0.0, 1e-9);
  EXPECT_FALSE(project_to_pixel(pose, intrinsics, {0.1, 0.6, 0.03}));
}

}  // namespace
}  // namespace officebot::render
