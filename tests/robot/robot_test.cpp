// Tests engine/robot: the Khepera II's drive, IR and light sensors and gripper in the office.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "officebot/core/error.hpp"
#include "officebot/robot/robot.hpp"
#include "support/paths.hpp"

namespace officebot::robot {
namespace {

constexpr double kPi = std::numbers::pi;

const world::OfficeModel& office() {
  static const world::OfficeModel o = world::load_office(test::asset("office/office.yaml"));
  return o;
}

RobotModel khepera(bool noise_free = true) {
  RobotModel m = load_robot(test::asset("robots/khepera2.yaml"));
  if (noise_free) {
    m.ir_noise = 0;
    m.light_noise = 0;
  }
  return m;
}

void run(world::World& w, Robot& r, int steps) {
  for (int i = 0; i < steps; ++i) {
    w.step();
    r.after_step();
  }
}

TEST(RobotModel, KheperaFileCarriesTheManualsFigures) {
  const RobotModel m = khepera(false);
  EXPECT_DOUBLE_EQ(m.radius, 0.035);
  EXPECT_DOUBLE_EQ(m.wheel_radius, 0.0075);
  EXPECT_NEAR(m.sensors[2].heading, 10 * kPi / 180, 1e-12);
  EXPECT_NEAR(m.sensors[6].position.x(), -0.024, 1e-12);
  EXPECT_DOUBLE_EQ(lookup(m.ir_table, 0.020), 450);
  EXPECT_DOUBLE_EQ(lookup(m.ir_table, 0.025), 362.5);
  EXPECT_DOUBLE_EQ(lookup(m.ir_table, 0.005), 1023);
  EXPECT_EQ(m.camera.width, 160);
}

TEST(RobotModel, BadValueNamesLineAndRange) {
  std::string text = test::read_file(test::asset("robots/khepera2.yaml"));
  text.replace(text.find("axle_track: 0.053"), 17, "axle_track: -3");
  const auto file = test::write_file(test::scratch("robot_bad") / "robot.yaml", text);
  try {
    load_robot(file);
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.message(), "'axle_track' = -3 is out of range: expected a number in [0.005, 2]");
    const auto at = text.find("axle_track: -3");
    EXPECT_EQ(e.mark().line, 1 + std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  }
}

// Sensor 2 looks 10° left of the front: turning the robot 10° right makes it face east, along
// the corridor's axis, towards the east wall's inner face at x = 1.59.
TEST(Ir, ReadingsAtKnownDistancesMatchTheCalibrationTable) {
  const RobotModel m = khepera();
  const double theta = -10 * kPi / 180;
  const Eigen::Vector2d mount = Eigen::Rotation2Dd(theta) * m.sensors[2].position;
  for (const auto& [distance, value] : m.ir_table) {
    world::World w(office());
    const double x = 1.59 - distance - mount.x();
    Robot r(m, w, {x, 0.60, theta});
    Rng rng(1);
    EXPECT_NEAR(r.ir_distances()[2], distance, 2e-4) << distance;
    EXPECT_NEAR(r.read_ir(rng)[2], value, value * 0.01 + 1) << "at " << distance * 1000 << " mm";
  }
  world::World w(office());
  Robot far(m, w, {1.59 - 0.12 - mount.x(), 0.60, theta});
  Rng rng(1);
  EXPECT_EQ(far.read_ir(rng)[2], 0.0);  // beyond the 100 mm range
}

TEST(Ir, NoiseIsSeededAndAboutOnePercent) {
  const RobotModel m = khepera(false);
  world::World w(office());
  const double theta = -10 * kPi / 180;
  const Eigen::Vector2d mount = Eigen::Rotation2Dd(theta) * m.sensors[2].position;
  Robot r(m, w, {1.59 - 0.02 - mount.x(), 0.60, theta});
  Rng a(7), b(7);
  double sum = 0, sum2 = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double va = r.read_ir(a)[2];
    EXPECT_EQ(va, r.read_ir(b)[2]);
    sum += va;
    sum2 += va * va;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 450, 1.0);
  EXPECT_NEAR(sd, 4.5, 0.5);
}

TEST(Drive, StraightAtOmegaForOneSecondMovesOmegaRT) {
  const RobotModel m = khepera();
  world::World w(office());
  Robot r(m, w, {0.20, 0.60, 0.0});
  const double omega = 8.0;
  r.set_wheels(omega, omega);
  run(w, r, 125);  // 4 s at 32 ms
  const double expected = omega * m.wheel_radius * 4.0;  // 0.24 m
  EXPECT_NEAR(r.pose().x - 0.20, expected, 0.002);
  EXPECT_NEAR(r.pose().y, 0.60, 1e-4);
  EXPECT_NEAR(r.pose().theta, 0.0, 1e-4);
  EXPECT_NEAR(r.odometry().x - 0.20, expected, 0.0005);
}

TEST(Drive, OppositeWheelSpeedsRotateInPlace) {
  const RobotModel m = khepera();
  world::World w(office());
  Robot r(m, w, {0.80, 0.60, 0.0});
  const double omega = 5.0;
  r.set_wheels(-omega, omega);
  run(w, r, 25);  // 0.8 s
  const double expected = 2 * omega * m.wheel_radius / m.axle_track * 0.8;  // 1.132 rad
  EXPECT_NEAR(r.pose().theta, expected, 0.005);
  EXPECT_NEAR(r.pose().x, 0.80, 1e-4);
  EXPECT_NEAR(r.pose().y, 0.60, 1e-4);
}

TEST(Drive, AWallStopsTheRobotAtFullSpeed) {
  const RobotModel m = khepera();
  world::World w(office());
  Robot r(m, w, {1.40, 0.60, 0.0});
  r.set_wheels(m.max_wheel_speed, m.max_wheel_speed);
  run(w, r, 150);  // 4.8 s at 0.15 m/s: would be 0.72 m without the wall
  // The east wall's inner face is at x = 1.59: the body's edge rests against it.
  EXPECT_NEAR(r.pose().x, 1.59 - m.radius, 0.003);
  EXPECT_GT(r.odometry().x, 1.9);  // the wheels kept turning
}

TEST(Light, FallsWithDistanceAndAWallShadowsIt) {
  const RobotModel m = khepera();
  const auto& light = office().lights[0];  // room 1, at (0.18, 1.06)
  double previous = 1e9;
  for (double d : {0.15, 0.25, 0.40, 0.55}) {
    world::World w(office());
    Robot r(m, w, {light.position.x() + d, light.position.y(), kPi});  // facing the light
    Rng rng(1);
    const double front = r.read_light(rng)[2];
    EXPECT_LT(front, previous) << d;
    previous = front;
  }
  // Behind the corridor wall, 0.36 m from the light: only ambient.
  world::World w(office());
  Robot behind(m, w, {light.position.x(), 0.70, kPi / 2});
  Rng rng(1);
  const auto v = behind.read_light(rng);
  for (double s : v) EXPECT_EQ(s, m.light_ambient);
  // The same distance in the open room reads well above ambient.
  world::World w2(office());
  Robot open(m, w2, {light.position.x() + 0.36, light.position.y(), kPi});
  EXPECT_GT(open.read_light(rng)[2], 10 * m.light_ambient);
}

TEST(Gripper, PickDriveAndReleasePutsTheObjectAtTheReleasePoint) {
  const RobotModel m = khepera();
  world::World w(office());
  const auto& obj = office().objects[0];
  Robot r(m, w, {obj.position.x() - m.grip_point.x(), obj.position.y(), 0.0});
  run(w, r, 5);
  r.set_arm(true);
  EXPECT_TRUE(r.gripper().object_present);
  r.set_grip(true);
  ASSERT_EQ(r.gripper().held, 0);
  r.set_arm(false);
  r.set_wheels(8, 8);
  run(w, r, 104);  // 0.2 m at 0.06 m/s
  r.set_wheels(0, 0);
  run(w, r, 2);
  r.set_arm(true);
  const Eigen::Vector2d release = r.grip_point_world();
  r.set_grip(false);
  EXPECT_EQ(r.gripper().held, -1);
  run(w, r, 30);
  const Eigen::Vector3d at = w.object_pose(0).translation();
  EXPECT_NEAR((at.head<2>() - release).norm(), 0.0, 0.003);
  EXPECT_NEAR(at.x() - obj.position.x(), 0.2, 0.005);
  EXPECT_NEAR(at.z(), 0.0, 0.002);
}

}  // namespace
}  // namespace officebot::robot
