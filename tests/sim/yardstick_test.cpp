// Tests engine/sim/src/yardstick.cpp on the shipped office: the cruise speed the modules drive,
// the oracle's delivery corridor -> room 2 -> room 1 against a hand estimate, every point of it free
// for the robot in Bullet, all 12 ordered pairs bounded by their straight lines, closed doors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "officebot/behaviour/loader.hpp"
#include "officebot/sim/delivery.hpp"
#include "officebot/sim/start_pose.hpp"
#include "officebot/sim/yardstick.hpp"
#include "officebot/world/world.hpp"
#include "support/paths.hpp"

namespace officebot::sim {
namespace {

struct Shipped {
  world::OfficeModel office = world::load_office(officebot::test::asset("office/office.yaml"));
  robot::RobotModel khepera = robot::load_robot(officebot::test::asset("robots/khepera2.yaml"));
  behaviour::ModuleSet modules = behaviour::load_module_set(officebot::test::asset("networks/paper.yaml"));
  world::Oracle oracle{office, oracle_config(khepera)};
};

const Shipped& shipped() {
  static const Shipped s;
  return s;
}

Eigen::Vector2d place(int room) {
  return shipped().office.places[static_cast<std::size_t>(place_of_room(shipped().office, room))].position;
}
Eigen::Vector2d corridor_start() { return shipped().office.start("corridor")->pose.head<2>(); }

TEST(Yardstick, TheCruiseSpeedIsNavigatesCorridorSpeed) {
  // navigate.yaml: follow-wall (the corridor search) at 6 rad/s, the fastest
  // forward/follow_wall of the set; x 7.5 mm wheels = 0.045 m/s.
  EXPECT_NEAR(cruise_speed(shipped().modules, shipped().khepera), 6 * 0.0075, 1e-12);
  // The robot's own top speed caps it.
  robot::RobotModel slow = shipped().khepera;
  slow.max_wheel_speed = 4;
  EXPECT_NEAR(cruise_speed(shipped().modules, slow), 4 * 0.0075, 1e-12);
}

TEST(Yardstick, CorridorToRoom2ToRoom1MatchesTheHandEstimate) {
  const DeliveryYardstick y =
      delivery_yardstick(shipped().oracle, shipped().office, corridor_start(), 2, 1, 0.045, 0.032);
  ASSERT_TRUE(y.reachable) << y.why;
  // By hand. A doorway is 0.14 m between two 30 x 30 mm posts (y in [0.735, 0.765]); the robot's
  // centre keeps radius + margin = 40 mm from them, so it crosses door 2 (x = 1.05) between its
  // gate points (1.02, 0.735) and (1.08, 0.765), door 1 (x = 0.55) between (0.58, 0.735) and
  // (0.52, 0.765) (40 mm beside the posts' inner corners), in an S-bend round the posts.
  //   fetch: start (0.10, 0.60) -> (1.02, 0.735) -> (1.08, 0.765) -> place2 (1.44, 1.07)
  //          = 0.92985 + 0.06708 + 0.47183 = 1.46876 m
  //   deliver: place2 -> (1.08, 0.765) -> (1.02, 0.735) -> (0.58, 0.735) -> (0.52, 0.765)
  //          -> place1 (0.18, 1.06) = 0.47183 + 0.06708 + 0.44 + 0.06708 + 0.45014 = 1.49613 m
  // Straight lines through points on the 40 mm circles round the posts' corners cut the arcs the
  // taut path follows there, so the oracle lies above them, by at most 3 % (four bends per leg).
  const double hand_fetch = 1.46876, hand_deliver = 1.49613;
  EXPECT_GE(y.fetch_m, hand_fetch * 0.995);
  EXPECT_LE(y.fetch_m, hand_fetch * 1.03);
  EXPECT_GE(y.deliver_m, hand_deliver * 0.995);
  EXPECT_LE(y.deliver_m, hand_deliver * 1.03);
  EXPECT_DOUBLE_EQ(y.length_m, y.fetch_m + y.deliver_m);
  // Steps at 0.045 m/s and 32 ms a step: 1.44 mm a step.
  EXPECT_NEAR(y.steps, y.length_m / (0.045 * 0.032), 1e-9);
  EXPECT_EQ(y.snapped_m, 0.0);  // the start and both places are free
  std::printf("corridor -> 2 -> 1: fetch %.4f m, deliver %.4f m, total %.4f m, %.1f steps\n", y.fetch_m, y.deliver_m,
              y.length_m, y.steps);
}

TEST(Yardstick, EveryPointOfTheDeliveryIsFreeForTheRobot) {
  const DeliveryYardstick y =
      delivery_yardstick(shipped().oracle, shipped().office, corridor_start(), 2, 1, 0.045, 0.032);
  ASSERT_TRUE(y.reachable);
  world::World world(shipped().office);
  for (std::size_t o = 0; o < shipped().office.objects.size(); ++o) world.set_object_carried(static_cast<int>(o), true);
  FreePoseOptions free;
  free.radius = shipped().khepera.radius;
  free.margin = 0;
  long samples = 0;
  for (std::size_t k = 1; k < y.polyline.size(); ++k) {
    const Eigen::Vector2d a = y.polyline[k - 1], b = y.polyline[k];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.002)));
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
      ASSERT_TRUE(pose_is_free(world, p, free)) << "(" << p.x() << ", " << p.y() << ")";
      ++samples;
    }
  }
  EXPECT_GT(samples, 1000);  // ~3 m at 2 mm
}

TEST(Yardstick, TheTwelvePairsLieBetweenTheirStraightLinesAndTheDetourThroughTheDoors) {
  std::printf("from to   fetch_m deliver_m  length_m   steps\n");
  for (const auto& from : shipped().office.rooms) {
    for (const auto& to : shipped().office.rooms) {
      if (from.id == to.id) continue;
      const DeliveryYardstick y =
          delivery_yardstick(shipped().oracle, shipped().office, corridor_start(), from.id, to.id, 0.045, 0.032);
      ASSERT_TRUE(y.reachable) << from.id << " -> " << to.id << ": " << y.why;
      const Eigen::Vector2d s = corridor_start(), a = place(from.id), b = place(to.id);
      // Never shorter than the straight lines; never longer than via both doorways' middles + 5 %.
      EXPECT_GE(y.fetch_m, (a - s).norm());
      EXPECT_GE(y.deliver_m, (b - a).norm());
      const Eigen::Vector2d da = shipped().office.doors[static_cast<std::size_t>(shipped().office.room_index(from.id))].centre;
      const Eigen::Vector2d db = shipped().office.doors[static_cast<std::size_t>(shipped().office.room_index(to.id))].centre;
      EXPECT_LE(y.fetch_m, 1.05 * ((da - s).norm() + (a - da).norm()));
      EXPECT_LE(y.deliver_m, 1.05 * ((da - a).norm() + (db - da).norm() + (b - db).norm()));
      std::printf("%4d %2d %9.4f %9.4f %9.4f %7.0f\n", from.id, to.id, y.fetch_m, y.deliver_m, y.length_m, y.steps);
    }
  }
}

TEST(Yardstick, AClosedDoorMakesItsRoomsLegUnreachable) {
  std::vector<bool> doors(shipped().office.doors.size(), true);
  doors[1] = false;  // room 2's door
  const world::Oracle closed(shipped().office, oracle_config(shipped().khepera, doors));
  const DeliveryYardstick y = delivery_yardstick(closed, shipped().office, corridor_start(), 2, 1, 0.045, 0.032);
  EXPECT_FALSE(y.reachable);
  EXPECT_EQ(y.length_m, 0.0);
  EXPECT_EQ(y.steps, 0.0);
  EXPECT_NE(y.why.find("not connected"), std::string::npos) << y.why;
  EXPECT_TRUE(delivery_yardstick(closed, shipped().office, corridor_start(), 3, 1, 0.045, 0.032).reachable);
  EXPECT_TRUE(std::isnan(ratio(1.0, 0.0)));
  EXPECT_DOUBLE_EQ(ratio(3.0, 2.0), 1.5);
}

TEST(Yardstick, ARoomWithoutAPlaceIsRefused) {
  EXPECT_THROW((void)delivery_yardstick(shipped().oracle, shipped().office, corridor_start(), 2, 9, 0.045, 0.032),
               std::invalid_argument);
}

}  // namespace
}  // namespace officebot::sim
