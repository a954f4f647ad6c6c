// Tests engine/world/src/world.cpp: the Bullet world (doors, objects, rays).
#include <gtest/gtest.h>

#include "officebot/world/world.hpp"
#include "support/paths.hpp"

namespace officebot::world {
namespace {

const OfficeModel& office() {
  static const OfficeModel o = load_office(test::asset("office/office.yaml"));
  return o;
}

TEST(World, RayThroughAnOpenDoorwayReachesTheRoomAndAClosedDoorStopsIt) {
  World world(office());
  // From the corridor, north through door 1 (x = 0.55) to the room's far wall (inner face y = 1.19).
  const Eigen::Vector3d from(0.55, 0.60, 0.015), to(0.55, 1.30, 0.015);
  auto hit = world.ray(from, to);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.y(), 1.19, 1e-4);
  EXPECT_EQ(hit->group, kGroupStatic);
  world.set_door_open(0, false);
  hit = world.ray(from, to);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.y(), 0.745, 1e-4);  // the 10 mm panel centred on y = 0.75
  EXPECT_EQ(hit->group, kGroupDoor);
  EXPECT_FALSE(world.scene().door_open[0]);
}

TEST(World, ObjectsRestOnTheFloorWhereTheMeshPutsThem) {
  World world(office());
  for (int i = 0; i < 100; ++i) world.step();
  EXPECT_NEAR(world.time(), 3.2, 1e-12);
  for (std::size_t o = 0; o < office().objects.size(); ++o) {
    const Eigen::Vector3d at = world.object_pose(static_cast<int>(o)).translation();
    EXPECT_LT((at - office().objects[o].position).norm(), 0.002) << o;
    EXPECT_TRUE(world.scene().object_motion[o].translation().isZero(0.002));
  }
}

TEST(World, RaysSeeObjectsButNotCarriedOnes) {
  World world(office());
  const auto& obj = office().objects[0];
  const Eigen::Vector3d from = obj.position + Eigen::Vector3d(-0.05, 0, 0.01), to = from + Eigen::Vector3d(0.1, 0, 0);
  auto hit = world.ray(from, to);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->group, kGroupObject);
  EXPECT_NEAR(hit->distance, 0.05 - obj.radius, 0.002);
  world.set_object_carried(0, true);
  hit = world.ray(from, to);
  EXPECT_TRUE(!hit || hit->group != kGroupObject);
}

}  // namespace
}  // namespace officebot::world
