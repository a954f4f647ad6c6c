// Tests engine/sim/src/step_cap.cpp: one delivery's default step cap follows from the office's
// size: 5 crossings of the floor (width + height of its triangles' bounding box) at a quarter of
// the robot's top speed, rounded up to hundreds.
#include <gtest/gtest.h>

#include "officebot/robot/robot.hpp"
#include "officebot/sim/step_cap.hpp"
#include "support/l_office.hpp"
#include "support/paths.hpp"

namespace officebot::sim {
namespace {

const robot::RobotModel& khepera() {
  static const robot::RobotModel m = robot::load_robot(test::asset("robots/khepera2.yaml"));
  return m;
}

// Built-in office: floor nodes 1.58 x 1.18 m (inside the outer walls' inner faces), extent 2.76 m;
// cruise 20 rad/s / 4 x 7.5 mm = 37.5 mm/s; 2.76 / 0.0375 / 0.032 = 2300 steps a crossing;
// x 5 = 11,500.
TEST(DeliveryStepCap, BuiltInOfficeIsFiveCrossingsOfItsFloor) {
  const world::OfficeModel office = world::load_office(test::asset("office/office.yaml"));
  const DeliveryCapRule r = delivery_cap_rule(office, khepera(), 0.032);
  EXPECT_NEAR(r.extent_m, 2.76, 1e-6);
  EXPECT_NEAR(r.cruise_m_s, 0.0375, 1e-12);
  EXPECT_NEAR(r.crossing_steps, 2300.0, 1e-3);
  EXPECT_EQ(r.cap, 11500);
  EXPECT_EQ(delivery_step_cap(office, khepera(), 0.032), 11500);
  // Half the step length, twice the steps.
  EXPECT_EQ(delivery_step_cap(office, khepera(), 0.016), 23000);
}

// The L-shaped office: floor 1.5 x 1.5 m, extent 3.0 m: 2500 steps a crossing, cap 12,500.
TEST(DeliveryStepCap, LShapedOfficeFollowsItsExtent) {
  const world::OfficeModel office = world::load_office(test::write_l_office(test::scratch("step-cap-l-office")));
  const DeliveryCapRule r = delivery_cap_rule(office, khepera(), 0.032);
  EXPECT_NEAR(r.extent_m, 3.0, 1e-6);
  EXPECT_NEAR(r.crossing_steps, 2500.0, 1e-6);
  EXPECT_EQ(r.cap, 12500);
  // A robot twice as fast needs half the steps.
  robot::RobotModel fast = khepera();
  fast.max_wheel_speed *= 2;
  EXPECT_EQ(delivery_step_cap(office, fast, 0.032), 6300);  // 6250 rounded up to hundreds
}

}  // namespace
}  // namespace officebot::sim
