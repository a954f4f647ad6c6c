// Tests engine/perception/src/doors.cpp on frames rendered by render::OsmesaCamera.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "officebot/perception/doors.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/world/world.hpp"
#include "support/paths.hpp"

namespace officebot::perception {
namespace {

constexpr double kPi = std::numbers::pi;

struct Rig {
  world::OfficeModel office = world::load_office(test::asset("office/office.yaml"));
  robot::RobotModel khepera = robot::load_robot(test::asset("robots/khepera2.yaml"));
  world::World world{office};
  render::OsmesaCamera camera{office};
  DoorDetector detector{office, khepera.camera};

  Findings look(double x, double y, double theta) {
    const Eigen::Isometry3d base = Eigen::Translation3d(x, y, 0.0) * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ());
    return detector.detect(camera.capture(world.scene(), base * khepera.camera_mount, khepera.camera));
  }
};

Rig& rig() {
  static Rig r;
  return r;
}

TEST(Doors, RoomHuesComeFromTheOfficeFile) {
  const auto& hues = rig().detector.room_hues();
  ASSERT_EQ(hues.size(), 4u);
  EXPECT_NEAR(hues[0], 0.0, 0.5);     // red
  EXPECT_NEAR(hues[1], 123.8, 0.5);   // green (0.08, 0.70, 0.12)
  EXPECT_NEAR(hues[2], 231.0, 0.5);   // blue (0.10, 0.22, 0.90)
  EXPECT_NEAR(hues[3], 51.6, 0.5);    // yellow
}

// From the corridor, 0.25 m from each door's wall and 35 mm east or west of the doorway (its
// centre about 9 degrees off the axis, the whole frame in view), facing the wall: the door's
// colour is seen on the side geometry says, with the bearing of its centre within 0.05 rad.
TEST(Doors, EachColourIsSeenWithTheRightBearing) {
  Rig& r = rig();
  for (const auto& door : r.office.doors) {
    const double heading = door.into_room.y() > 0 ? kPi / 2 : -kPi / 2;
    for (double dx : {-0.035, 0.035}) {
      const double x = door.centre.x() + dx, y = door.centre.y() - 0.25 * door.into_room.y();
      const Findings f = r.look(x, y, heading);
      const DoorSighting* s = f.door(door.room);
      ASSERT_NE(s, nullptr) << "room " << door.room << " dx " << dx;
      // Where the doorway's centre really is, relative to the camera's axis (positive left).
      const Eigen::Vector2d cam(x + 0.02 * std::cos(heading), y + 0.02 * std::sin(heading));
      const Eigen::Vector2d to = door.centre - cam;
      const double truth = std::remainder(std::atan2(to.y(), to.x()) - heading, 2 * kPi);
      EXPECT_EQ(s->bearing > 0, truth > 0) << "room " << door.room << " dx " << dx;
      EXPECT_NEAR(s->bearing, truth, 0.05) << "room " << door.room << " dx " << dx;
      // No other room's colour in view.
      EXPECT_EQ(f.doors.size(), 1u) << "room " << door.room;
      EXPECT_TRUE(f.closed.empty());
    }
  }
}

TEST(Doors, AClosedDoorIsSeenAsClosedAndItsColourIsGone) {
  Rig& r = rig();
  r.world.set_door_open(1, false);  // room 2
  const auto& door = r.office.doors[1];
  const Findings f = r.look(door.centre.x() + 0.05, 0.60, kPi / 2);
  r.world.set_door_open(1, true);
  EXPECT_EQ(f.door(2), nullptr);
  ASSERT_EQ(f.closed.size(), 1u);
  EXPECT_GT(f.closed[0].width, 0.4);   // a doorway 0.15 m away fills much of the view
  EXPECT_GT(f.closed[0].bearing, 0.0); // the doorway is to the left (west) of the robot
}

TEST(Doors, APlainWallShowsNoDoor) {
  Rig& r = rig();
  // Facing the corridor's north wall between doors 1 and 2 (x = 0.80), 0.1 m away.
  const Findings f = r.look(0.80, 0.64, kPi / 2);
  EXPECT_TRUE(f.doors.empty());
  EXPECT_TRUE(f.closed.empty());
}

TEST(Doors, TheFloorAheadTellsTheRoom) {
  Rig& r = rig();
  EXPECT_EQ(r.look(0.40, 1.00, 0.0).floor_room, 1);
  EXPECT_EQ(r.look(1.20, 1.00, kPi).floor_room, 2);
  EXPECT_EQ(r.look(0.40, 0.20, 0.0).floor_room, 3);
  EXPECT_EQ(r.look(1.20, 0.20, kPi).floor_room, 4);
  EXPECT_EQ(r.look(0.30, 0.60, 0.0).floor_room, 0);
}

}  // namespace
}  // namespace officebot::perception
