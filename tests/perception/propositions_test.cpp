// Tests engine/perception/src/propositions.cpp: the Perceiver's propositions from hand-made
// sensor readings, and from frames rendered along scripted paths (odometry = the scripted pose).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <tuple>

#include "officebot/behaviour/loader.hpp"
#include "officebot/perception/propositions.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/world/world.hpp"
#include "support/paths.hpp"

namespace officebot::perception {
namespace {

constexpr double kPi = std::numbers::pi;

struct Rig {
  world::OfficeModel office = world::load_office(test::asset("office/office.yaml"));
  robot::RobotModel khepera = robot::load_robot(test::asset("robots/khepera2.yaml"));
  std::shared_ptr<const behaviour::Vocabulary> vocab =
      behaviour::load_vocabulary(test::asset("networks/propositions.yaml"), test::asset("networks/primitives.yaml"));
  PerceptionConfig config = load_perception_config(test::asset("networks/perception.yaml"));
  world::World world{office};
  render::OsmesaCamera camera{office};
  DoorDetector detector{office, khepera.camera, config.detector};

  Findings look(const robot::Pose2& p) {
    const Eigen::Isometry3d base = Eigen::Translation3d(p.x, p.y, 0.0) * Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ());
    return detector.detect(camera.capture(world.scene(), base * khepera.camera_mount, khepera.camera));
  }
  /// One step at `pose` (odometry = the pose) with the frame rendered there.
  void see(Perceiver& p, const robot::Pose2& pose) {
    SensorInput in;
    in.light.fill(5);
    const Findings f = look(pose);
    in.findings = &f;
    in.odometry = pose;
    p.update(in);
  }
  bool is(const Perceiver& p, const char* name) const { return p.propositions()[vocab->propositions.id(name)]; }
};

Rig& rig() {
  static Rig r;
  return r;
}

SensorInput quiet() {
  SensorInput in;
  in.light.fill(5);
  return in;
}

TEST(PerceptionFile, ShippedFileLoadsAndBadKeysAreRefusedWithTheirLine) {
  const PerceptionConfig& c = rig().config;
  EXPECT_DOUBLE_EQ(c.thresholds.obstacle, 450);
  EXPECT_DOUBLE_EQ(c.thresholds.under_light, 272);
  EXPECT_DOUBLE_EQ(c.detector.hue_tolerance, 20);
  try {
    (void)parse_perception_config("format: officebot-perception/1\npropositions:\n  obstacel: 3\n", "p.yaml");
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.mark().line, 3);
    EXPECT_NE(std::string(e.what()).find("obstacel"), std::string::npos);
  }
  EXPECT_THROW((void)parse_perception_config("format: officebot-perception/1\npropositions: {wall: 500, obstacle: 450}\n", "p.yaml"),
               LoadError);
  // The floor strip's averaging and the lamp's thresholds (issue 15) are read in their ranges.
  EXPECT_EQ(c.detector.floor_cell, 5);
  EXPECT_DOUBLE_EQ(c.detector.lamp_lit, 0.75);
  EXPECT_DOUBLE_EQ(c.thresholds.lamp_under, 0.015);
  EXPECT_DOUBLE_EQ(c.thresholds.door_nudge, 0.02);
  for (const char* bad : {"detector: {floor_cell: 0}", "detector: {lamp_strip: 0}", "propositions: {lamp_range: -1}",
                          "propositions: {door_nudge: 2}"}) {
    try {
      (void)parse_perception_config(std::string("format: officebot-perception/1\n") + bad + "\n", "p.yaml");
      ADD_FAILURE() << "no error for " << bad;
    } catch (const LoadError& e) {
      EXPECT_EQ(e.mark().line, 2) << bad;
    }
  }
}

TEST(Perceiver, RefusesAVocabularyWithAPropositionItCannotCompute) {
  Rig& r = rig();
  behaviour::Vocabulary v = *r.vocab;
  v.propositions.add({"door-smells", "camera", "", behaviour::Derivation::None, {}});
  EXPECT_THROW(Perceiver(v, r.khepera, r.config), std::invalid_argument);
}

// person-ahead: an IR obstacle while the frame shows a person at least person_ahead_width (0.4)
// of the image wide, for at most person_wait_steps (100) updates in a row; not for a narrower
// (farther) person, nor without the IR; a person standing on is then an obstacle like any other.
TEST(Perceiver, APersonCloseAheadIsWaitedForAHundredUpdatesAtMost) {
  Rig& r = rig();
  EXPECT_DOUBLE_EQ(r.config.thresholds.person_ahead_width, 0.4);
  EXPECT_EQ(r.config.thresholds.person_wait_steps, 100);
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 2, false});
  Findings f;
  f.person = PersonSighting{0.0, 0.25, 0.70, 1.0, 5000};  // 0.45 of the image wide
  SensorInput in = quiet();
  in.findings = &f;
  in.ir = {0, 0, 600, 600, 0, 0, 0, 0};  // obstacle-front
  int held = 0;
  for (int k = 0; k < 150; ++k) {
    p.update(in);
    ASSERT_TRUE(r.is(p, "obstacle-front"));
    if (r.is(p, "person-ahead")) ++held;
    else break;
  }
  EXPECT_EQ(held, 100);
  EXPECT_FALSE(r.is(p, "person-ahead"));  // standing on: turned from as an obstacle
  in.ir = {0, 0, 0, 0, 0, 0, 0, 0};      // clear: the count starts again
  p.update(in);
  EXPECT_FALSE(r.is(p, "person-ahead"));
  in.ir = {0, 600, 0, 0, 0, 0, 0, 0};    // an obstacle on the left (the 45° sensor)
  p.update(in);
  EXPECT_TRUE(r.is(p, "obstacle-left"));
  EXPECT_TRUE(r.is(p, "person-ahead"));
  f.person = PersonSighting{0.0, 0.40, 0.75, 1.0, 3000};  // 0.35 wide: farther than the IR's obstacle
  p.update(in);
  EXPECT_FALSE(r.is(p, "person-ahead"));
  f.person.reset();
  p.update(in);
  EXPECT_FALSE(r.is(p, "person-ahead"));
}

// IR thresholds: obstacle at 450 (≈ 20 mm), walls in following range from 85 up to 450.
TEST(Perceiver, ObstaclesAndWallsFromIr) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 2, false});
  SensorInput in = quiet();
  in.ir = {100, 0, 460, 0, 0, 500, 0, 0};
  p.update(in);
  EXPECT_TRUE(r.is(p, "obstacle-front"));
  EXPECT_FALSE(r.is(p, "obstacle-left"));
  EXPECT_TRUE(r.is(p, "obstacle-right"));
  EXPECT_TRUE(r.is(p, "wall-left"));    // 100 ≥ 85
  EXPECT_FALSE(r.is(p, "wall-right"));  // 500: dangerously close, not "in following range"
  in.ir = {84, 449, 0, 0, 0, 0, 0, 0};
  p.update(in);
  EXPECT_FALSE(r.is(p, "wall-left"));
  EXPECT_FALSE(r.is(p, "obstacle-left"));
}

// Issue 15: an obstacle ahead at a corner of the corridor (a wall in following range on the left,
// none on the right) is turned from to the right, the way the corridor goes on, and that side is
// kept while the obstacle stays; a wall met head-on, or any obstacle in a room, is turned from to
// the left as before.
TEST(Perceiver, AnObstacleAheadAtACorridorCornerIsLeftByItsOpenSide) {
  Rig& r = rig();
  for (const int floor : {0, 2}) {
    Perceiver p(*r.vocab, r.khepera, r.config);
    p.set_target({Target::Kind::GoToRoom, 1, false});
    Findings f;
    f.floor_room = floor;
    SensorInput in = quiet();
    in.findings = &f;
    in.ir = {120, 0, 300, 460, 0, 0, 0, 0};  // ahead, a wall on the left, nothing on the right
    p.update(in);
    ASSERT_TRUE(r.is(p, "obstacle-front"));
    EXPECT_EQ(p.percept().open_side, floor == 0 ? -1 : 1) << floor;
    in.ir = {0, 0, 400, 400, 0, 0, 0, 120};  // still ahead, the wall gone: the side is kept
    p.update(in);
    EXPECT_EQ(p.percept().open_side, floor == 0 ? -1 : 1) << floor;
    in.ir = {};
    p.update(in);
    in.ir = {0, 0, 460, 460, 0, 0, 0, 0};  // a wall met head-on: left
    p.update(in);
    EXPECT_EQ(p.percept().open_side, 1) << floor;
  }
}

// Light: seen 20 above ambient, ahead when sensor 2 or 3 is the brightest, under at 272; the
// bearing is the readings' vector sum.
TEST(Perceiver, LightPropositionsAndBearing) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::FindObjects, 2, false});
  SensorInput in = quiet();
  in.light[1] = 24;  // 19 above ambient: not yet seen
  p.update(in);
  EXPECT_FALSE(r.is(p, "light-seen"));
  in.light[1] = 60;
  p.update(in);
  EXPECT_TRUE(r.is(p, "light-seen"));
  EXPECT_FALSE(r.is(p, "light-ahead"));
  ASSERT_TRUE(p.percept().light);
  EXPECT_NEAR(*p.percept().light, kPi / 4, 1e-9);  // only sensor 1 (+45°) above ambient
  in.light = {5, 5, 280, 270, 5, 5, 5, 5};
  p.update(in);
  EXPECT_TRUE(r.is(p, "light-ahead"));
  EXPECT_TRUE(r.is(p, "under-light"));
  EXPECT_GT(*p.percept().light, 0.0);  // sensor 2 (+10°) reads more than 3 (−10°)
}

// Near the lamp while finding objects, the front IR echo is the object, not an obstacle.
TEST(Perceiver, TheObjectNearTheLampIsNoObstacle) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  SensorInput in = quiet();
  in.ir = {0, 0, 700, 650, 0, 0, 0, 0};
  in.light = {5, 5, 280, 270, 5, 5, 5, 5};
  p.set_target({Target::Kind::GoToRoom, 2, false});
  p.update(in);
  EXPECT_TRUE(r.is(p, "obstacle-front"));
  EXPECT_FALSE(r.is(p, "object-near"));
  p.set_target({Target::Kind::FindObjects, 2, false});
  p.update(in);
  EXPECT_FALSE(r.is(p, "obstacle-front"));
  EXPECT_TRUE(r.is(p, "object-near"));  // 700 ≥ 400
  ASSERT_TRUE(p.percept().object);
  EXPECT_GT(*p.percept().object, 0.0);  // sensor 2 (left of the axis) reads more
}

// Fetch: handled once the gripper holds; deliver: once released under the light in the room.
TEST(Perceiver, ObjectHandledFollowsTheMode) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  SensorInput in = quiet();
  p.set_target({Target::Kind::FindObjects, 2, false});
  in.arm_down = true;
  in.object_present = true;
  p.update(in);
  EXPECT_TRUE(r.is(p, "object-near"));
  EXPECT_TRUE(r.is(p, "arm-down"));
  EXPECT_FALSE(r.is(p, "object-handled"));
  in.grip_closed = true;
  in.arm_down = false;
  p.update(in);
  EXPECT_TRUE(r.is(p, "object-held"));
  EXPECT_TRUE(r.is(p, "object-handled"));

  // Deliver: held under the light in room 1 (the floor ahead is room 1's), then released.
  Perceiver q(*r.vocab, r.khepera, r.config);
  q.set_target({Target::Kind::FindObjects, 1, true});
  const Findings f = r.look({0.30, 1.00, kPi});
  ASSERT_EQ(f.floor_room, 1);
  in.findings = &f;
  in.light = {5, 5, 290, 285, 5, 5, 5, 5};
  q.update(in);
  EXPECT_TRUE(r.is(q, "in-room"));
  EXPECT_FALSE(r.is(q, "object-handled"));
  in.grip_closed = false;
  in.arm_down = true;
  in.object_present = false;
  q.update(in);
  EXPECT_TRUE(r.is(q, "object-handled"));
}

// Driving east along the corridor past door 2 (x = 1.05 on the north wall): door-seen comes
// before the robot is beside the door, and the frame's edges, triangulated from the moving robot,
// put the door within 3 cm of its centre, with the stand-off point 0.12 m in front of it.
// (The frame once stood 10 mm above the walls: its top's far corner, seen over the wall, pulled
// the left edge's rays and the estimate ended 0.10 m short. docs/office.md has the geometry.)
TEST(Perceiver, TheWantedDoorIsTriangulatedAndApproachedFromInFront) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 2, false});
  const Eigen::Vector2d door = r.office.doors[1].centre;
  double first_seen_x = -1, last_x = 0;
  for (int i = 0; i <= 110; ++i) {
    const double x = 0.40 + 0.005 * i;
    last_x = x;
    SensorInput in = quiet();
    const Findings f = r.look({x, 0.60, 0.0});
    in.findings = &f;
    in.odometry = {x, 0.60, 0.0};
    p.update(in);
    EXPECT_TRUE(r.is(p, "in-corridor")) << x;
    if (first_seen_x < 0 && r.is(p, "door-seen")) first_seen_x = x;
  }
  ASSERT_GT(first_seen_x, 0);
  EXPECT_LT(first_seen_x, door.x() - 0.30);
  ASSERT_TRUE(p.percept().door_at);
  EXPECT_NEAR(p.percept().door_at->x(), door.x(), 0.03);
  EXPECT_NEAR(p.percept().door_at->y(), door.y(), 0.03);
  ASSERT_TRUE(p.percept().door_waypoint);
  EXPECT_NEAR(p.percept().door_waypoint->x(), door.x(), 0.03);
  EXPECT_NEAR(p.percept().door_waypoint->y(), door.y() - r.config.thresholds.door_standoff, 0.03);
  // The robot steers to the stand-off point first.
  ASSERT_TRUE(p.percept().door);
  const Eigen::Vector2d to = *p.percept().door_waypoint - Eigen::Vector2d(last_x, 0.60);
  EXPECT_NEAR(*p.percept().door, std::atan2(to.y(), to.x()), 0.01);
  EXPECT_FALSE(r.is(p, "door-near"));
}

// Issue 15: a door estimate the camera should see (within reach, straight ahead) but does not see
// for door_miss_frames fresh frames is dropped, so that a wrong estimate cannot hold the robot
// turning at nothing; while the door stays in view the estimate is kept.
TEST(Perceiver, AnEstimateTheCameraNoLongerSeesWhereItShouldIsDropped) {
  Rig& r = rig();
  for (const bool shown : {true, false}) {
    Perceiver p(*r.vocab, r.khepera, r.config);
    p.set_target({Target::Kind::GoToRoom, 2, false});
    for (int i = 0; i <= 100; ++i) {
      const robot::Pose2 pose{0.40 + 0.005 * i, 0.60, 0.0};
      r.see(p, pose);
    }
    ASSERT_TRUE(p.percept().door_at) << shown;
    // Facing the estimate from 0.2 m: the frame shows the door, or (occluded) shows nothing.
    const Eigen::Vector2d at = *p.percept().door_at;
    const robot::Pose2 here{at.x() - 0.14, at.y() - 0.14, std::atan2(0.14, 0.14)};
    for (int k = 0; k < r.config.thresholds.door_miss_frames; ++k) {
      SensorInput in = quiet();
      Findings f = r.look(here);
      if (!shown) f.doors.clear();
      in.findings = &f;
      in.odometry = here;
      p.update(in);
      const bool last = k + 1 == r.config.thresholds.door_miss_frames;
      EXPECT_EQ(p.percept().door_at.has_value(), shown || !last) << "shown " << shown << ", frame " << k;
    }
  }
}

// Issue 15: a blob cut by a side of the image is part of a door: it gives no estimate (the floor
// under its middle lies under a post), and the robot turns towards the cut side to see it whole.
// A whole blob gives one.
TEST(Perceiver, ABlobCutByTheImageSideGivesNoEstimateAndTurnsTheRobotToIt) {
  Rig& r = rig();
  const double half = 0.5 * r.khepera.camera.horizontal_fov;
  for (const bool cut : {true, false}) {
    Perceiver p(*r.vocab, r.khepera, r.config);
    p.set_target({Target::Kind::GoToRoom, 2, false});
    Findings f;
    f.floor_room = 0;
    DoorSighting s;
    s.room = 2;
    s.left = cut ? 0.0 : 0.30;
    s.right = cut ? 0.25 : 0.55;
    s.width = s.right - s.left;
    s.height = 0.30;
    s.bearing = std::atan((0.5 - 0.5 * (s.left + s.right)) * r.khepera.camera.width /
                          (0.5 * r.khepera.camera.width / std::tan(half)));
    s.bottom = s.bottom_left = s.bottom_right = 0.80;
    f.doors.push_back(s);
    SensorInput in = quiet();
    in.findings = &f;
    in.odometry = {0.60, 0.60, 0.0};
    p.update(in);
    EXPECT_EQ(p.percept().door_at.has_value(), !cut);
    ASSERT_TRUE(p.percept().door) << cut;
    if (cut) {
      EXPECT_NEAR(*p.percept().door, half, 1e-9);
    }
  }
}

// Up door's normal from 0.30 m in front of it, a frame every 4 mm, until the passage latches:
// the pose it latched at (none: it never did).
std::optional<robot::Pose2> latch_passage(Rig& r, Perceiver& p, const Eigen::Vector2d& door) {
  for (int i = 0; i <= 60; ++i) {
    const robot::Pose2 pose{door.x(), door.y() - 0.30 + 0.004 * i, 0.5 * kPi};
    r.see(p, pose);
    if (p.percept().passing) return pose;
  }
  return std::nullopt;
}

// Issue 15: a passage that meets an obstacle ahead (the front IR) twice drops the door's estimate.
// From 0.09 m in front of door 2, facing it, the passage latches; the front IR then reads a post.
TEST(Perceiver, APassageThatRunsIntoSomethingTwiceDropsTheEstimate) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 2, false});
  const Eigen::Vector2d door = r.office.doors[1].centre;
  ASSERT_EQ(r.config.thresholds.door_bumps, 2);
  for (int attempt = 1; attempt <= 2; ++attempt) {
    const std::optional<robot::Pose2> latched = latch_passage(r, p, door);
    ASSERT_TRUE(latched) << attempt;
    const robot::Pose2 pose = *latched;
    // A post ahead, then the robot knocked 0.7 rad off its line: the passage ends.
    SensorInput bump = quiet();
    bump.odometry = pose;
    bump.ir[2] = bump.ir[3] = 600;
    p.update(bump);
    bump.ir[2] = bump.ir[3] = 0;
    bump.odometry = {pose.x, pose.y, pose.theta + 0.7};
    p.update(bump);
    EXPECT_FALSE(p.percept().passing);
    EXPECT_EQ(p.percept().door_at.has_value(), attempt < 2) << attempt;
  }
}

// Issue 15: leaving a room by the doorway it was entered by (known from odometry memory, which
// sightings do not move), a post felt on one side during the passage means the doorway's centre
// lies further the other way: the estimate moves door_nudge along the wall, away from the post,
// once per passage.
TEST(Perceiver, APostFeltLeavingByAKnownDoorwayMovesItsEstimateAwayFromIt) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 2, false});
  // Along the corridor (the door's edges triangulated, its wall's normal known), then in.
  for (int i = 0; i <= 110; ++i) r.see(p, {0.40 + 0.005 * i, 0.60, 0.0});
  ASSERT_TRUE(p.percept().door_at);
  const double x = p.percept().door_at->x();
  for (double y = 0.60; y <= 0.95; y += 0.004) r.see(p, {x, y, kPi / 2});
  ASSERT_EQ(p.percept().room, 2);
  // Now for room 1: room 2 is another room, left by the doorway it was entered by.
  p.set_target({Target::Kind::GoToRoom, 1, false});
  std::optional<robot::Pose2> latched;
  bool free = false;  // the entry's passage (latched on the way in) has ended
  for (double y = 0.95; y >= 0.80 && !latched; y -= 0.004) {
    r.see(p, {x, y, -kPi / 2});
    if (!p.percept().passing) free = true;
    if (free && p.percept().passing) latched = robot::Pose2{x, y, -kPi / 2};
  }
  ASSERT_TRUE(latched);
  ASSERT_TRUE(p.percept().exit_at);
  const Eigen::Vector2d before = *p.percept().exit_at;
  const double nudge = r.config.thresholds.door_nudge;
  ASSERT_NEAR(nudge, 0.02, 1e-12);
  // Facing south out of room 2, the left IR reads the east post for three steps (perception
  // takes in the IR after the doors, so the estimate moves on the step after the post is felt;
  // beside the robot, in a room, a post counts from obstacle_beside, about 10 mm).
  for (int k = 0; k < 3; ++k) {
    SensorInput in = quiet();
    in.odometry = *latched;
    in.ir[0] = r.config.thresholds.obstacle_beside + 10;
    p.update(in);
    EXPECT_TRUE(p.percept().passing) << k;
  }
  ASSERT_TRUE(p.percept().exit_at);
  const Eigen::Vector2d moved = *p.percept().exit_at - before;
  EXPECT_NEAR(moved.x(), -nudge, 0.002);  // west: away from the post on the left, once
  EXPECT_NEAR(moved.y(), 0.0, 0.003);
}

// Issue 15: a passage driven its whole length (door_pass_distance) without the believed place
// changing crossed no doorway (an estimate with a wrong wall direction sent the robot along a
// room's wall, lap after lap, to the cap): twice, and the estimate is dropped.
TEST(Perceiver, APassageThatCrossesNoDoorwayTwiceDropsTheEstimate) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 2, false});
  const Eigen::Vector2d door = r.office.doors[1].centre;
  const double length = r.config.thresholds.door_pass_distance;
  for (int attempt = 1; attempt <= 2; ++attempt) {
    const std::optional<robot::Pose2> latched = latch_passage(r, p, door);
    ASSERT_TRUE(latched) << attempt;
    const robot::Pose2 pose = *latched;
    // The odometry runs on for the passage's length, beside the doorway, still in the corridor.
    for (int k = 1; k <= static_cast<int>(length / 0.01) + 2; ++k) {
      SensorInput in = quiet();
      in.odometry = {pose.x + 0.01 * k, pose.y, pose.theta};
      p.update(in);
    }
    EXPECT_FALSE(p.percept().passing);
    EXPECT_EQ(p.percept().room, 0);
    EXPECT_EQ(p.percept().door_at.has_value(), attempt < 2) << attempt;
  }
}

// Issue 15: the doorways seen from the corridor, of every colour, are remembered; while one is
// beside the robot (its centre within doorway_alongside ahead or behind), perception says on which
// side, so that follow_wall crosses its gap instead of turning into the room.
TEST(Perceiver, ADoorwaySeenFromTheCorridorIsKnownWhenTheRobotIsBesideIt) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 3, false});
  const Eigen::Vector2d door2 = r.office.doors[1].centre;  // north wall
  const double alongside = r.config.thresholds.doorway_alongside;
  // From 0.7 m before door 2 (seen whole from afar: beside it the camera no longer shows it).
  for (int i = 0; i <= 140; ++i) {
    const double x = door2.x() - 0.70 + 0.005 * i;
    const robot::Pose2 pose{x, 0.60, 0.0};
    r.see(p, pose);
    if (x < door2.x() - 0.30) continue;  // door 1 (x = 0.55) is beside until 0.70
    const bool beside = std::abs(x - door2.x()) <= alongside - 0.01;
    const bool clear = std::abs(x - door2.x()) >= alongside + 0.01;
    if (beside) {
      EXPECT_TRUE(p.percept().doorway_beside[0]) << x;
    }
    if (clear) {
      EXPECT_FALSE(p.percept().doorway_beside[0]) << x;
    }
    EXPECT_FALSE(p.percept().doorway_beside[1]) << x;  // door 4, south, is 0.2 m farther east
  }
}

// Issue 15, Fig. 4 (b): the doorway the robot has just come out of is the one it stands in, not
// one beside it (which follow_wall would cross straight on, across the corridor): it is not
// "beside" until the robot is doorway_lateral out of it. Standing in the same place without having
// come out of the room, it is beside.
TEST(Perceiver, TheDoorwayJustComeOutOfIsNotBesideTheRobot) {
  Rig& r = rig();
  const Eigen::Vector2d door2 = r.office.doors[1].centre;  // north wall
  const auto walk_corridor = [&](Perceiver& p) {
    p.set_target({Target::Kind::GoToRoom, 3, false});
    for (int i = 0; i <= 140; ++i) r.see(p, {door2.x() - 0.70 + 0.005 * i, 0.60, 0.0});
  };
  // Came out of room 2: in, then back out facing south.
  Perceiver out(*r.vocab, r.khepera, r.config);
  out.set_target({Target::Kind::GoToRoom, 2, false});
  for (int i = 0; i <= 140; ++i) r.see(out, {door2.x() - 0.70 + 0.005 * i, 0.60, 0.0});
  for (double y = 0.60; y <= 0.95; y += 0.004) r.see(out, {door2.x(), y, kPi / 2});
  ASSERT_EQ(out.percept().room, 2);
  out.set_target({Target::Kind::GoToRoom, 3, false});
  std::optional<double> out_at;  // y where the robot believed itself out in the corridor
  int checked = 0;
  for (double y = 0.95; y >= 0.55; y -= 0.004) {
    r.see(out, {door2.x(), y, -kPi / 2});
    if (out.percept().room != 0) continue;
    if (!out_at) out_at = y;
    // (Door 4, on the south wall 0.2 m east, comes beside on the left at the end of the walk.)
    const bool door4_beside = y - r.office.doors[3].centre.y() <= r.config.thresholds.doorway_alongside + 0.04;
    if (*out_at - y < r.config.thresholds.doorway_lateral - 0.02 && !door4_beside) {
      EXPECT_FALSE(out.percept().doorway_beside[0]) << y;
      EXPECT_FALSE(out.percept().doorway_beside[1]) << y;
      ++checked;
    }
  }
  ASSERT_TRUE(out_at);
  EXPECT_NEAR(*out_at, door2.y(), 0.05);
  EXPECT_GE(checked, 25);
  // The same spot in the doorway, facing south, reached along the corridor: beside (on the left).
  Perceiver along(*r.vocab, r.khepera, r.config);
  walk_corridor(along);
  SensorInput in = quiet();
  in.odometry = {door2.x(), 0.70, -kPi / 2};
  along.update(in);
  EXPECT_EQ(along.percept().room, 0);
  EXPECT_TRUE(along.percept().doorway_beside[0] || along.percept().doorway_beside[1]);
}

// Issue 15: a doorway seen from the corridor straight ahead and close (a corridor's end with a
// door in it, met by the wall follower) is "ahead" within doorway_ahead (0.15 m), not before.
TEST(Perceiver, ADoorwayStraightAheadIsKnownWithinItsDistance) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 3, false});
  const Eigen::Vector2d door2 = r.office.doors[1].centre;
  const double ahead = r.config.thresholds.doorway_ahead;
  int seen = 0;
  for (int i = 0; i <= 30; ++i) {
    const double y = 0.50 + 0.005 * i;
    const robot::Pose2 pose{door2.x(), y, 0.5 * kPi};
    r.see(p, pose);
    const double to = door2.y() - y;
    if (to >= ahead + 0.02) {  // the doorway is remembered within about a centimetre
      EXPECT_FALSE(p.percept().doorway_ahead) << y;
    }
    if (to <= ahead - 0.02) {
      EXPECT_TRUE(p.percept().doorway_ahead) << y;
      ++seen;
    }
  }
  EXPECT_GT(seen, 0);
}

// Issue 15: the search keeps its wall on the side where the wanted room's doorway lies, when the
// robot has seen that doorway before (the learned map); else on the right. Chosen once per target.
TEST(Perceiver, TheSearchSideIsTowardsAWantedDoorwaySeenBefore) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 3, false});
  const Eigen::Vector2d door2 = r.office.doors[1].centre;
  for (int i = 0; i <= 140; ++i) {  // east past door 2, from 0.7 m before it
    const robot::Pose2 pose{door2.x() - 0.70 + 0.005 * i, 0.60, 0.0};
    r.see(p, pose);
  }
  EXPECT_EQ(p.percept().search_side, -1);  // room 3's doorway was not seen: the right
  const auto side_at = [&](int room, double heading) {
    p.set_target({Target::Kind::GoToRoom, room, false});
    SensorInput in = quiet();
    in.odometry = {door2.x() + 0.35, 0.60, heading};
    p.update(in);
    const int first = p.percept().search_side;
    in.odometry.theta = heading + kPi;  // turned round: the side chosen is kept
    p.update(in);
    EXPECT_EQ(p.percept().search_side, first);
    return first;
  };
  EXPECT_EQ(side_at(2, 0.0), 1);   // heading east, door 2 behind on the left
  EXPECT_EQ(side_at(2, kPi), -1);  // heading west, ahead on the right
  EXPECT_EQ(side_at(4, kPi), 1);   // door 4 (south wall, seen ahead on the way), heading west: left
  EXPECT_EQ(side_at(3, kPi), -1);  // door 3 was behind the robot all along: not in the map, the right
}

// The camera every 4th step (DeliveryConfig::camera_every): between frames the perceiver reads the
// last frame's findings, taken at an earlier odometry pose. Weaving east past door 2 (heading
// swinging ±0.3 rad), the door is still triangulated within 3 cm, and on a step without a frame
// the robot steers by the bearing from where it is now, not from where the frame was taken.
// (Before, an earlier frame was taken in again at the current pose: its rays and floor points
// landed where the robot had moved to, and 16 of 20 deliveries failed at this rate.)
TEST(Perceiver, BetweenFramesTheLastFrameIsTurnedByTheOdometryNotTakenInAgain) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 2, false});
  const Eigen::Vector2d door = r.office.doors[1].centre;
  Findings f;
  robot::Pose2 framed;
  robot::Pose2 pose;
  for (int i = 0; i <= 110; ++i) {
    pose = {0.40 + 0.005 * i, 0.60, 0.3 * std::sin(0.25 * i)};
    SensorInput in = quiet();
    in.odometry = pose;
    in.fresh_frame = i % 4 == 0;
    if (in.fresh_frame) {
      f = r.look(pose);
      framed = pose;
    }
    in.findings = &f;
    in.frame_odometry = framed;
    p.update(in);
    EXPECT_TRUE(r.is(p, "in-corridor")) << i;
  }
  ASSERT_NE(pose.x, framed.x);  // the last update had no frame of its own
  ASSERT_TRUE(p.percept().door_at);
  EXPECT_NEAR(p.percept().door_at->x(), door.x(), 0.03);
  EXPECT_NEAR(p.percept().door_at->y(), door.y(), 0.03);
  ASSERT_TRUE(p.percept().door_waypoint);
  ASSERT_TRUE(p.percept().door);
  const Eigen::Vector2d to = *p.percept().door_waypoint - Eigen::Vector2d(pose.x, pose.y);
  EXPECT_NEAR(*p.percept().door, std::remainder(std::atan2(to.y(), to.x()) - pose.theta, 2 * kPi), 0.01);
}

// An earlier frame's floor is stored once, where that frame saw it: a robot turning on the spot
// after a frame that saw room 1's floor ahead, then driving to where it now faces, is not in room 1.
TEST(Perceiver, AnEarlierFramesFloorIsNotStoredWhereTheRobotLooksNow) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 2, false});
  Findings corridor;
  corridor.floor_room = 0;
  Findings room1;
  room1.floor_room = 1;
  SensorInput in = quiet();
  in.findings = &corridor;
  in.odometry = {0, 0, 0};
  p.update(in);  // corridor floor ahead (east)
  in.findings = &room1;
  in.odometry = {0, 0, kPi / 2};
  p.update(in);  // room 1's floor ahead (north), from a frame taken now
  // Turning to face west with no new frame: the last one (north) is read, not stored again.
  in.fresh_frame = false;
  in.frame_odometry = {0, 0, kPi / 2};
  for (int k = 1; k <= 10; ++k) {
    in.odometry = {0, 0, kPi / 2 + k * kPi / 20};
    p.update(in);
  }
  // Drive west to where the robot looked last (no frames now).
  in.findings = nullptr;
  for (double x = 0; x >= -0.13; x -= 0.005) {
    in.odometry = {x, 0, kPi};
    p.update(in);
  }
  EXPECT_EQ(p.percept().room, 0);
  // ... while driving north, where the frame did look, finds room 1.
  for (double y = 0; y <= 0.13; y += 0.005) {
    in.odometry = {-0.13, y, kPi / 2};
    p.update(in);
  }
  for (double x = -0.13; x <= 0; x += 0.005) {
    in.odometry = {x, 0.11, 0};
    p.update(in);
  }
  EXPECT_EQ(p.percept().room, 1);
}

// Facing door 2 and driving through it: door-near latches the passage, the floor seen ahead
// makes the belief "room 2" once the robot stands there (y ≈ 0.75), and at-goal-room follows
// 0.10 m further.
TEST(Perceiver, PassingTheDoorMakesTheRobotInTheRoom) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 2, false});
  const double x = r.office.doors[1].centre.x();
  double near_y = -1, room_y = -1, goal_y = -1;
  for (double y = 0.55; y <= 0.95; y += 0.004) {
    SensorInput in = quiet();
    const Findings f = r.look({x, y, kPi / 2});
    in.findings = &f;
    in.odometry = {x, y, kPi / 2};
    p.update(in);
    if (near_y < 0 && r.is(p, "door-near")) near_y = y;
    if (room_y < 0 && r.is(p, "in-room")) {
      room_y = y;
      EXPECT_TRUE(r.is(p, "door-passed"));
      EXPECT_FALSE(r.is(p, "in-corridor"));
    }
    if (goal_y < 0 && r.is(p, "at-goal-room")) goal_y = y;
  }
  ASSERT_GT(near_y, 0);
  EXPECT_LT(near_y, 0.60);  // a door faced head-on 0.15 m away is near at once
  EXPECT_NEAR(room_y, 0.75, 0.03);
  EXPECT_NEAR(goal_y - room_y, 0.10, 0.01);
  EXPECT_EQ(p.percept().room, 2);
}

// Another room's floor (room 1 while going to room 2) is "in another room": neither in-room nor
// in-corridor, and the exit bearing points at room 1's door.
TEST(Perceiver, InAnotherRoomTheExitIsItsOwnDoor) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 2, false});
  SensorInput in = quiet();
  const Eigen::Vector2d door = r.office.doors[0].centre;  // (0.55, 0.75)
  const robot::Pose2 at{0.40, 0.98, -1.2};
  const Findings f = r.look(at);
  ASSERT_NE(f.door(1), nullptr);
  in.findings = &f;
  in.odometry = at;
  p.update(in);
  EXPECT_FALSE(r.is(p, "in-room"));
  EXPECT_FALSE(r.is(p, "in-corridor"));
  EXPECT_EQ(p.percept().room, 1);
  ASSERT_TRUE(p.percept().exit);
  // The frame is cut by the image's left side (its left post out of view): the robot turns left,
  // towards the cut side (issue 15), by the image's half width.
  const double truth = std::remainder(std::atan2(door.y() - at.y, door.x() - at.x) - at.theta, 2 * kPi);
  EXPECT_LE(f.door(1)->left, r.config.thresholds.door_edge_margin);
  EXPECT_GT(truth, 0);
  EXPECT_NEAR(*p.percept().exit, 0.5 * r.khepera.camera.horizontal_fov, 1e-9);
  // Turned 0.3 rad left, the whole frame is in view: the door is estimated within 3 cm, and the
  // exit's bearing is that of the stand-off point 0.12 m in front of it, inside the room.
  const robot::Pose2 turned{at.x, at.y, at.theta + 0.3};
  const Findings g = r.look(turned);
  ASSERT_NE(g.door(1), nullptr);
  SensorInput again = quiet();
  again.findings = &g;
  again.odometry = turned;
  p.update(again);
  ASSERT_TRUE(p.percept().exit_at);
  EXPECT_NEAR((*p.percept().exit_at - door).norm(), 0.0, 0.03);
  const Eigen::Vector2d standoff = door + Eigen::Vector2d(0, r.config.thresholds.door_standoff);
  ASSERT_TRUE(p.percept().exit);
  EXPECT_NEAR(*p.percept().exit,
              std::remainder(std::atan2(standoff.y() - at.y, standoff.x() - at.x) - turned.theta, 2 * kPi), 0.12);
}

// Issue 15: just inside room 1's doorway (not the wanted room), facing out with the front IR
// clear, the floor strip is the corridor's grey: corridor-ahead holds and points at the opening.
// A wall read ahead by the front IR, or the room being the wanted one, and it does not.
TEST(Perceiver, CorridorAheadFromJustInsideAnotherRoomsDoorway) {
  Rig& r = rig();
  const Eigen::Vector2d door = r.office.doors[0].centre;  // (0.55, 0.75)
  const auto inside = [&](int target, robot::SensorReadings ir) {
    auto p = std::make_unique<Perceiver>(*r.vocab, r.khepera, r.config);
    p->set_target({Target::Kind::GoToRoom, target, false});
    r.see(*p, {door.x(), 0.95, -0.5 * kPi});  // room 1's floor ahead, under where the robot goes
    SensorInput in = quiet();
    const robot::Pose2 at{door.x() + 0.01, door.y() + 0.09, -0.5 * kPi};
    const Findings f = r.look(at);
    in.findings = &f;
    in.odometry = at;
    in.ir = ir;
    p->update(in);
    EXPECT_EQ(p->percept().room, 1);
    return p;
  };
  const auto out = inside(2, {0, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_TRUE(r.is(*out, "corridor-ahead"));
  EXPECT_FALSE(r.is(*out, "in-corridor"));
  EXPECT_FALSE(r.is(*out, "in-room"));
  ASSERT_TRUE(out->percept().corridor);
  EXPECT_NEAR(*out->percept().corridor, 0.0, 0.08);
  const auto wall = inside(2, {0, 0, 150, 0, 0, 0, 0, 0});  // ≈ 60 mm ahead: no floor in the strip
  EXPECT_FALSE(r.is(*wall, "corridor-ahead"));
  EXPECT_FALSE(wall->percept().corridor);
  const auto wanted = inside(1, {0, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_FALSE(r.is(*wanted, "corridor-ahead"));
}

// Issue 15: in a room, the sensors across the heading (0, 5) count an obstacle only at
// obstacle_beside (≈ 10 mm): a doorway's post or a person passing beside is no danger. In the
// corridor so does the side away from the wall the search follows (the right, before any doorway
// was seen), while the followed side's sensor counts at obstacle (≈ 20 mm), as the 45° sensors do
// everywhere.
TEST(Perceiver, BesideAnObstacleCountsOnlyCloserExceptAlongTheFollowedWall) {
  Rig& r = rig();
  const auto sides_at = [&](const robot::Pose2& at, robot::SensorReadings ir) {
    Perceiver p(*r.vocab, r.khepera, r.config);
    p.set_target({Target::Kind::GoToRoom, 2, false});
    r.see(p, at);
    SensorInput in = quiet();
    const Findings f = r.look(at);
    in.findings = &f;
    in.odometry = at;
    in.ir = ir;
    p.update(in);
    EXPECT_EQ(p.percept().search_side, -1);
    return std::tuple{p.percept().room, r.is(p, "obstacle-left"), r.is(p, "obstacle-right")};
  };
  const robot::Pose2 room{0.40, 1.00, 0.0}, corridor{0.30, 0.60, 0.0};
  const double beside = r.config.thresholds.obstacle_beside;
  EXPECT_EQ(sides_at(room, {500, 0, 0, 0, 0, 500, 0, 0}), std::tuple(1, false, false));
  EXPECT_EQ(sides_at(room, {beside + 1, 0, 0, 0, 0, beside + 1, 0, 0}), std::tuple(1, true, true));
  EXPECT_EQ(sides_at(room, {0, 500, 0, 0, 500, 0, 0, 0}), std::tuple(1, true, true));  // 45°: as before
  EXPECT_EQ(sides_at(corridor, {500, 0, 0, 0, 0, 500, 0, 0}), std::tuple(0, false, true));
  EXPECT_EQ(sides_at(corridor, {beside + 1, 0, 0, 0, 0, 0, 0, 0}), std::tuple(0, true, false));
}

}  // namespace
}  // namespace officebot::perception

namespace officebot::perception {
namespace {

// Door 2 (x = 1.05, north wall) closed, faced from the corridor 0.15 m away while looking for
// room 2: a black door has no colour to say whose it is, so door-closed waits until the search
// has gone door_closed_search (1.2 m) without green in view; then the same view gives it.
TEST(Perceiver, AClosedDoorCountsAsTheWantedOneOnlyAfterASearch) {
  Rig& r = rig();
  r.world.set_door_open(1, false);
  const robot::Pose2 facing{1.05, 0.60, kPi / 2};
  const Findings f = r.look(facing);
  r.world.set_door_open(1, true);
  ASSERT_FALSE(f.closed.empty());
  EXPECT_EQ(f.door(2), nullptr);

  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 2, false});
  SensorInput in = quiet();
  in.findings = &f;
  in.odometry = facing;
  p.update(in);
  EXPECT_TRUE(r.is(p, "in-corridor"));
  EXPECT_FALSE(r.is(p, "door-closed"));
  // Odometry says the robot has travelled 1.25 m (back and forth along the corridor) since the
  // target was set, with nothing green in view; then it faces the black door again.
  const Findings none{};
  for (int i = 1; i <= 25; ++i) {
    SensorInput step = quiet();
    step.findings = &none;
    step.odometry = {1.05 - 0.05 * (i % 2), 0.60, kPi / 2};
    p.update(step);
    EXPECT_FALSE(r.is(p, "door-closed")) << i;
  }
  in.odometry = {1.05, 0.60, kPi / 2};
  p.update(in);
  EXPECT_TRUE(r.is(p, "door-closed"));
}

}  // namespace
}  // namespace officebot::perception

namespace officebot::perception {
namespace {

// Going to room 2 with the odometry frozen (pinned) and the left IR sensors 0 (90°) and 1 (45°)
// reading 500: stuck holds from the 250th update (stuck_steps), and `open` points away from the
// readings' vector sum: -(cos 90° + cos 45°, sin 90° + sin 45°) -> -112.5° = -1.9635 rad.
// Turning on the spot instead (scanning: 0.02 rad per update) is never stuck.
TEST(Perceiver, StuckWhenNeitherMovingNorTurningAndEscapesAwayFromTheIr) {
  Rig& r = rig();
  Perceiver p(*r.vocab, r.khepera, r.config);
  p.set_target({Target::Kind::GoToRoom, 2, false});
  ASSERT_EQ(r.config.thresholds.stuck_steps, 250);
  for (int i = 1; i <= 250; ++i) {
    SensorInput in = quiet();
    in.ir[0] = in.ir[1] = 500;
    in.odometry = {0.60, 0.60, 0.0};
    p.update(in);
    ASSERT_EQ(r.is(p, "stuck"), i == 250) << i;
  }
  ASSERT_TRUE(p.percept().open);
  EXPECT_NEAR(*p.percept().open, -0.625 * kPi, 1e-9);

  // Finding objects too (issue 15: pinned at an object against a wall), and within stuck_distance.
  Perceiver o(*r.vocab, r.khepera, r.config);
  o.set_target({Target::Kind::FindObjects, 2, false});
  ASSERT_NEAR(r.config.thresholds.stuck_distance, 0.05, 1e-12);
  for (int i = 1; i <= 250; ++i) {
    SensorInput in = quiet();
    in.odometry = {0.60 + 0.045 * (i % 2), 0.60, 0.0};
    o.update(in);
    ASSERT_EQ(r.is(o, "stuck"), i == 250) << i;
  }

  Perceiver q(*r.vocab, r.khepera, r.config);
  q.set_target({Target::Kind::GoToRoom, 2, false});
  for (int i = 1; i <= 400; ++i) {
    SensorInput in = quiet();
    in.odometry = {0.60, 0.60, std::remainder(0.02 * i, 2 * kPi)};
    q.update(in);
    ASSERT_FALSE(r.is(q, "stuck")) << i;
  }
}

}  // namespace
}  // namespace officebot::perception
