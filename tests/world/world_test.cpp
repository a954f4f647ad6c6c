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


// A body added at run time is a sensed collider (kGroupObstacle, in kSensedGroups) and a part of
// the scene; moving it moves what rays hit at once, and a kinematic one pushes an object it
// walks into during World::step.
TEST(World, ObstaclesAreSeenByRaysAndFollowTheirPoses) {
  World world(office());
  const Eigen::Vector3d from(0.40, 0.60, 0.015), to(0.90, 0.60, 0.015);
  const auto before = world.ray(from, to);
  EXPECT_FALSE(before && before->distance < 0.45);  // the corridor is clear along y = 0.60
  ObstacleSpec box;
  box.half_extents = {0.02, 0.15, 0.03};
  box.pose = Eigen::Translation3d(0.80, 0.60, 0.03);
  EXPECT_EQ(world.add_obstacle(box), 0);
  auto hit = world.ray(from, to);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->group, kGroupObstacle);
  EXPECT_NEAR(hit->point.x(), 0.78, 1e-4);  // the box's west face
  ObstacleSpec person;
  person.shape = SceneObstacle::Shape::Cylinder;
  person.half_extents = {0.02, 0.02, 0.06};
  person.pose = Eigen::Translation3d(0.60, 0.60, 0.06);
  person.kinematic = true;
  EXPECT_EQ(world.add_obstacle(person), 1);
  hit = world.ray(from, to);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.x(), 0.58, 1e-3);  // the cylinder's rim
  world.set_obstacle_pose(1, Eigen::Isometry3d(Eigen::Translation3d(0.70, 0.60, 0.06)));
  hit = world.ray(from, to);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->point.x(), 0.68, 1e-3);
  EXPECT_NEAR(world.obstacle_pose(1).translation().x(), 0.70, 1e-9);
  const SceneState scene = world.scene();
  ASSERT_EQ(scene.obstacles.size(), 2u);
  EXPECT_EQ(scene.obstacles[1].shape, SceneObstacle::Shape::Cylinder);
  EXPECT_NEAR(scene.obstacles[1].pose.translation().x(), 0.70, 1e-6);
  EXPECT_NEAR(scene.obstacles[0].half_extents.y(), 0.15, 1e-12);

  // The person walks into parcel1 (radius 8 mm at its place): the parcel is pushed along.
  const Eigen::Vector3d parcel = office().objects[0].position;
  world.set_obstacle_pose(1, Eigen::Isometry3d(Eigen::Translation3d(parcel.x() - 0.04, parcel.y(), 0.06)));
  for (int k = 1; k <= 40; ++k) {
    world.set_obstacle_pose(1, Eigen::Isometry3d(Eigen::Translation3d(parcel.x() - 0.04 + 0.002 * k, parcel.y(), 0.06)));
    world.step();
  }
  // The cylinder (0.08 m in 40 steps) ends 0.04 m east of the parcel's old centre: the parcel
  // (8 mm, resting before) was pushed at least 2 cm east.
  EXPECT_GT(world.object_pose(0).translation().x() - parcel.x(), 0.02);
}

}  // namespace
}  // namespace officebot::world
