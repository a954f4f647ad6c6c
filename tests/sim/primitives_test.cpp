// Tests engine/sim/src/primitives.cpp: each motor primitive's control law on hand-made inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "officebot/behaviour/loader.hpp"
#include "officebot/sim/primitives.hpp"
#include "support/paths.hpp"

namespace officebot::sim {
namespace {

struct Fixture {
  std::shared_ptr<const behaviour::Vocabulary> vocab =
      behaviour::load_vocabulary(test::asset("networks/propositions.yaml"), test::asset("networks/primitives.yaml"));
  robot::RobotModel khepera = robot::load_robot(test::asset("robots/khepera2.yaml"));
  MotorPrimitives primitives{vocab->primitives, khepera};
  robot::SensorReadings ir{}, light{};
  perception::Percept percept;

  behaviour::Action action(const char* name, std::vector<double> parameters) const {
    behaviour::Action a;
    a.primitive = *vocab->primitives.find(name);
    a.parameters = std::move(parameters);
    return a;
  }
  MotorCommand run(const char* name, std::vector<double> parameters) const {
    const behaviour::Action a = action(name, std::move(parameters));
    return primitives.execute(&a, {ir, light, percept});
  }
};

TEST(Primitives, NoActionOrADelegationStops) {
  Fixture f;
  EXPECT_EQ(f.primitives.execute(nullptr, {f.ir, f.light, f.percept}), MotorCommand{});
  behaviour::Action delegate;
  delegate.delegate = "navigate";
  EXPECT_EQ(f.primitives.execute(&delegate, {f.ir, f.light, f.percept}), MotorCommand{});
}

TEST(Primitives, ForwardAndTurnSetTheWheels) {
  Fixture f;
  const MotorCommand fw = f.run("forward", {5, 0});
  EXPECT_DOUBLE_EQ(fw.left, 5);
  EXPECT_DOUBLE_EQ(fw.right, 5);
  const MotorCommand t = f.run("turn", {3, 0, 0});  // > 0 turns left: left wheel back, right forward
  EXPECT_DOUBLE_EQ(t.left, -3);
  EXPECT_DOUBLE_EQ(t.right, 3);
  EXPECT_FALSE(t.arm_down.has_value());
  const MotorCommand back = f.run("turn", {4, -1, 0});  // turning while backing off
  EXPECT_DOUBLE_EQ(back.left, -5);
  EXPECT_DOUBLE_EQ(back.right, 3);
}

// turn towards open (issue 15): |speed| to the side perception found open, whatever speed's sign.
TEST(Primitives, TurnTowardsOpenTakesThePerceivedOpenSide) {
  Fixture f;
  f.percept.open_side = -1;
  const MotorCommand r = f.run("turn", {4, -1, 1});
  EXPECT_DOUBLE_EQ(r.left, -1 + 4);
  EXPECT_DOUBLE_EQ(r.right, -1 - 4);
  f.percept.open_side = 1;
  const MotorCommand l = f.run("turn", {-4, -1, 1});
  EXPECT_DOUBLE_EQ(l.left, -1 - 4);
  EXPECT_DOUBLE_EQ(l.right, -1 + 4);
}

// The IR calibration table inverted: 450 is 20 mm, 275 is 30 mm, halfway 362.5 is 25 mm.
TEST(Primitives, IrDistanceInvertsTheCalibrationTable) {
  Fixture f;
  EXPECT_NEAR(f.primitives.ir_distance(450), 0.020, 1e-9);
  EXPECT_NEAR(f.primitives.ir_distance(362.5), 0.025, 1e-9);
  EXPECT_NEAR(f.primitives.ir_distance(1023), 0.008, 1e-9);
  EXPECT_TRUE(std::isinf(f.primitives.ir_distance(0)));
}

// follow_wall right, wanted gap 30 mm, gain 150: sensor 5 (90° right, 24 mm off the axis) reads
// 150 = 50 mm, so the gap is 50 + 24 - 35 = 39 mm, 9 mm too far: steer right by 150 · 0.009.
TEST(Primitives, FollowWallSteersByTheGapError) {
  Fixture f;
  f.ir[5] = 150;
  const MotorCommand c = f.run("follow_wall", {1, 0.03, 5, 150, 1000});
  EXPECT_NEAR(c.left, 5 + 150 * 0.009, 1e-9);
  EXPECT_NEAR(c.right, 5 - 150 * 0.009, 1e-9);
  // The same wall on the left: steer left.
  f.ir[5] = 0;
  f.ir[0] = 150;
  const MotorCommand l = f.run("follow_wall", {0, 0.03, 5, 150, 1000});
  EXPECT_NEAR(l.left, 5 - 150 * 0.009, 1e-9);
  EXPECT_NEAR(l.right, 5 + 150 * 0.009, 1e-9);
  // No wall in range: curve gently towards the side (30 % of the speed).
  f.ir[0] = 0;
  const MotorCommand n = f.run("follow_wall", {1, 0.03, 5, 150, 1000});
  EXPECT_NEAR(n.left - n.right, 2 * 0.3 * 5, 1e-9);
  // Beside a doorway perception saw from the corridor, on that side: straight on across its gap.
  f.percept.doorway_beside = {false, true};
  const MotorCommand d = f.run("follow_wall", {1, 0.03, 5, 150, 1000});
  EXPECT_DOUBLE_EQ(d.left, 5);
  EXPECT_DOUBLE_EQ(d.right, 5);
  // A doorway on the other side does not stop the curve towards the followed side.
  f.percept.doorway_beside = {true, false};
  const MotorCommand o = f.run("follow_wall", {1, 0.03, 5, 150, 1000});
  EXPECT_NEAR(o.left - o.right, 2 * 0.3 * 5, 1e-9);
  // The wall lost longer ago than `lost` (0.25 m; 0.30 m travelled since): straight on, to find one ahead.
  f.percept.wall_since = {0.0, 0.30};
  const MotorCommand s = f.run("follow_wall", {1, 0.03, 5, 150, 0.25});
  EXPECT_DOUBLE_EQ(s.left, 5);
  EXPECT_DOUBLE_EQ(s.right, 5);
  f.percept.wall_since = {0.0, 0.20};
  const MotorCommand c2 = f.run("follow_wall", {1, 0.03, 5, 150, 0.25});
  EXPECT_NEAR(c2.left - c2.right, 2 * 0.3 * 5, 1e-9);
  // A doorway straight ahead while a wall is followed: turned from on the spot, away from the
  // followed side (right: left); with no wall on that side (crossing the corridor) it is not.
  f.percept.doorway_ahead = true;
  const MotorCommand x = f.run("follow_wall", {1, 0.03, 5, 150, 0.25});
  EXPECT_NEAR(x.left - x.right, 2 * 0.3 * 5, 1e-9);  // the curve towards the lost wall, as above
  f.ir[5] = 150;
  const MotorCommand a = f.run("follow_wall", {1, 0.03, 5, 150, 0.25});
  EXPECT_DOUBLE_EQ(a.left, -2.5);
  EXPECT_DOUBLE_EQ(a.right, 2.5);
  f.ir[5] = 0;
  f.ir[0] = 150;
  const MotorCommand al = f.run("follow_wall", {0, 0.03, 5, 150, 0.25});
  EXPECT_DOUBLE_EQ(al.left, 2.5);
  EXPECT_DOUBLE_EQ(al.right, -2.5);
  // side search (2): the side perception chose, here the left.
  f.percept.search_side = 1;
  const MotorCommand as = f.run("follow_wall", {2, 0.03, 5, 150, 0.25});
  EXPECT_DOUBLE_EQ(as.left, 2.5);
  EXPECT_DOUBLE_EQ(as.right, -2.5);
  f.percept.search_side = -1;
  f.ir[0] = 0;
  f.ir[5] = 150;
  const MotorCommand ar = f.run("follow_wall", {2, 0.03, 5, 150, 0.25});
  EXPECT_DOUBLE_EQ(ar.left, -2.5);
  EXPECT_DOUBLE_EQ(ar.right, 2.5);
}

// approach_bearing door, speed 4, gain 6: bearing 0.1 rad left gives turn 0.6, forward 4·cos 0.1.
TEST(Primitives, ApproachBearingSteersToThePerceivedBearing) {
  Fixture f;
  f.percept.door = 0.1;
  const MotorCommand c = f.run("approach_bearing", {0, 4, 6, 0});
  EXPECT_NEAR(c.left, 4 * std::cos(0.1) - 0.6, 1e-9);
  EXPECT_NEAR(c.right, 4 * std::cos(0.1) + 0.6, 1e-9);
  // Behind: turn on the spot, bounded by max_turn.
  f.percept.door = -2.5;
  const MotorCommand b = f.run("approach_bearing", {0, 4, 6, 0});
  EXPECT_NEAR(b.left, f.primitives.max_turn, 1e-9);
  EXPECT_NEAR(b.right, -f.primitives.max_turn, 1e-9);
  // Out of view, last seen on the right: turn right at 2 rad/s for speed 0.
  f.percept.door.reset();
  f.percept.door_side = -1;
  const MotorCommand s = f.run("approach_bearing", {0, 0, 6, 0});
  EXPECT_DOUBLE_EQ(s.left, 2);
  EXPECT_DOUBLE_EQ(s.right, -2);
  // The exit target reads the exit bearing.
  f.percept.exit = -0.2;
  const MotorCommand e = f.run("approach_bearing", {3, 0, 6, 0});
  EXPECT_NEAR(e.left, 1.2, 1e-9);
  EXPECT_NEAR(e.right, -1.2, 1e-9);
}

// Issue 15: through a doorway (a passage latched) forward and approach_bearing keep the body
// midway between the posts. Sensor 0 (90° left, 24 mm off the axis) reads 275 = 30 mm, so the left
// gap is 30 + 24 - 35 = 19 mm; sensor 5 reads 150 = 50 mm, a right gap of 39 mm: 10 mm off the
// middle towards the left post, so with centre 150 the robot turns right by 150 · 0.010 = 1.5 rad/s.
// With one post only, it keeps 20 mm from it; without a passage nothing changes.
TEST(Primitives, InADoorwayTheBodyIsKeptMidwayBetweenThePosts) {
  Fixture f;
  f.ir[0] = 275;
  f.ir[5] = 150;
  f.percept.passing = true;
  const MotorCommand c = f.run("forward", {5, 150});
  EXPECT_NEAR(c.left, 5 + 1.5, 1e-9);
  EXPECT_NEAR(c.right, 5 - 1.5, 1e-9);
  f.percept.door = 0.1;  // approach: the centring adds to the bearing's turn
  const MotorCommand a = f.run("approach_bearing", {0, 4, 6, 150});
  EXPECT_NEAR(a.left, 4 * std::cos(0.1) - (0.6 - 1.5), 1e-9);
  EXPECT_NEAR(a.right, 4 * std::cos(0.1) + (0.6 - 1.5), 1e-9);
  f.ir[5] = 0;  // the left post alone, 1 mm nearer than 20 mm: away from it by 150 · 0.001
  const MotorCommand one = f.run("forward", {5, 150});
  EXPECT_NEAR(one.left - one.right, 2 * 0.15, 1e-9);
  f.ir[5] = 150;
  f.percept.passing = false;
  const MotorCommand off = f.run("forward", {5, 150});
  EXPECT_DOUBLE_EQ(off.left, 5);
  EXPECT_DOUBLE_EQ(off.right, 5);
}

// follow_light: left sensors (0, 1, 2, 7) above ambient 5 sum to 300, right (3, 4, 5, 6) to 100:
// the wheels differ by gain · (300 − 100)/400.
TEST(Primitives, FollowLightTurnsToTheBrighterSide) {
  Fixture f;
  f.light.fill(5);
  f.light[1] = 205;
  f.light[2] = 105;
  f.light[3] = 105;
  f.percept.light = 0.3;
  const MotorCommand c = f.run("follow_light", {4, 5});
  EXPECT_NEAR(c.right - c.left, 2 * 5 * 200.0 / 400.0, 1e-9);
  EXPECT_NEAR(0.5 * (c.left + c.right), 4 * std::cos(0.3), 1e-9);
}

TEST(Primitives, GripperPrimitivesStopTheWheels) {
  Fixture f;
  const MotorCommand down = f.run("arm_down", {});
  EXPECT_EQ(down, (MotorCommand{0, 0, true, false}));
  const MotorCommand grip = f.run("grip", {});
  EXPECT_EQ(grip, (MotorCommand{0, 0, false, true}));
  const MotorCommand release = f.run("release", {});
  EXPECT_EQ(release, (MotorCommand{0, 0, true, false}));
}

TEST(Primitives, AnUnknownPrimitiveIsRefusedAtConstruction) {
  Fixture f;
  behaviour::Primitives extra = f.vocab->primitives;
  extra.add({"dance", "", {}});
  EXPECT_THROW(MotorPrimitives(extra, f.khepera), std::invalid_argument);
}

}  // namespace
}  // namespace officebot::sim
