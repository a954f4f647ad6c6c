// Tests engine/sim/src/faults.cpp: faults in the world (docs/reliability.md, "Faults in the
// world") on the shipped office with Bullet bodies, the robot's sensors and, for the episodes, the
// OSMesa camera, perception and the behaviour networks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>

#include "delivery_support.hpp"
#include "officebot/lab/files.hpp"
#include "officebot/sim/faults.hpp"
#include "officebot/world/floor.hpp"
#include "support/l_office.hpp"
#include "support/paths.hpp"

namespace officebot::sim {
namespace {

using test::assets;

const world::OfficeModel& office() { return assets().office; }

bool has(const std::vector<std::string>& records, const std::string& text) {
  return std::find(records.begin(), records.end(), text) != records.end();
}

// --- doors ----------------------------------------------------------------------------------

// The schedule is a function of the seed (and the office's doors and the means) only; each door
// alternates from its start state (open), and over a long horizon its spells average the means.
TEST(DoorSchedule, IsAFunctionOfTheSeedOnlyAndItsSpellsAverageTheMeans) {
  const DoorFaults doors{2000, 1000, {}};
  const auto a = door_schedule(doors, office(), 7, 3'000'000);
  EXPECT_EQ(a, door_schedule(doors, office(), 7, 3'000'000));
  EXPECT_NE(a, door_schedule(doors, office(), 8, 3'000'000));
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end(), [](const DoorToggle& x, const DoorToggle& y) { return x.step < y.step; }));
  double open = 0, closed = 0;
  long opens = 0, closes = 0;
  for (int d = 0; d < 4; ++d) {
    bool state = true;
    long last = 1;
    for (const DoorToggle& t : a) {
      if (t.door != d) continue;
      ASSERT_EQ(t.open, !state) << "door " << d << " at " << t.step;  // alternates
      (state ? open : closed) += static_cast<double>(t.step - last);
      (state ? opens : closes) += 1;
      state = t.open;
      last = t.step;
    }
  }
  // About 1,000 spells of each kind per door: the pooled mean's sd is ~1.6 % of the mean.
  EXPECT_NEAR(open / static_cast<double>(opens), 2000, 2000 * 0.06);
  EXPECT_NEAR(closed / static_cast<double>(closes), 1000, 1000 * 0.06);
  // Only the doors of the listed rooms toggle: room 2's is door 1.
  for (const DoorToggle& t : door_schedule({2000, 1000, {2}}, office(), 7, 100000)) EXPECT_EQ(t.door, 1);
}

// The world's door is closed from the step its closing was drawn for (the robot far from it),
// open again from the next change, each with its record.
TEST(Faults, TheDoorIsClosedInTheWorldAtItsDrawnStep) {
  world::World world(office());
  robot::Robot robot(assets().khepera, world, {0.10, 0.60, 0});
  FaultConfig config;
  config.doors = DoorFaults{300, 100, {}};
  Faults faults(config, world, 3, 5000);
  const DoorToggle first = faults.schedule().at(0);
  EXPECT_FALSE(first.open);
  const auto next = std::find_if(faults.schedule().begin() + 1, faults.schedule().end(),
                                 [&](const DoorToggle& t) { return t.door == first.door; });
  ASSERT_NE(next, faults.schedule().end());
  const std::string room = std::to_string(office().doors[first.door].room);
  for (long step = 1; step <= next->step; ++step) {
    std::vector<std::string> records;
    faults.before_step(step, robot, records);
    EXPECT_EQ(world.door_open(first.door), step < first.step || step >= next->step) << "step " << step;
    if (step == first.step) {
      EXPECT_TRUE(has(records, "fault: door " + room + " closes")) << step;
    }
    if (step == next->step) {
      EXPECT_TRUE(has(records, "fault: door " + room + " opens")) << step;
    }
    if (step == 1) {
      EXPECT_NE(records.at(0).find("close and open at random"), std::string::npos) << records.at(0);
    }
  }
  EXPECT_FALSE(world.scene().door_open.empty());
}

// A door does not close on the robot: the closing waits while it stands in the doorway.
TEST(Faults, AClosingWaitsWhileTheRobotStandsInTheDoorway) {
  world::World world(office());
  const auto& door = office().doors[0];  // room 1's, at (0.55, 0.75), into the room +y
  robot::Robot robot(assets().khepera, world, {door.centre.x(), door.centre.y(), std::numbers::pi / 2});
  FaultConfig config;
  config.doors = DoorFaults{50, 1e9, {1}};  // closes once, then stays closed
  Faults faults(config, world, 5, 2000);
  const long at = faults.schedule().at(0).step;
  for (long step = 1; step <= at + 100; ++step) {
    std::vector<std::string> records;
    faults.before_step(step, robot, records);
    EXPECT_FALSE(has(records, "fault: door 1 closes")) << step;
  }
  EXPECT_TRUE(world.door_open(0));
}

// --- people ---------------------------------------------------------------------------------

// A person walks at its speed (speed x step length per step) from step 1, and a ray from above
// hits the top of its cylinder where Faults says it is.
TEST(Faults, APersonWalksAtItsSpeedAndRaysHitItWhereItIs) {
  world::World world(office());
  robot::Robot robot(assets().khepera, world, {0.10, 0.60, 0});
  FaultConfig config;
  config.people = PeopleFaults{1, 0.05, 0.02, 0.12, 0};
  Faults faults(config, world, 11, 10000);
  std::vector<std::string> records;
  faults.before_step(1, robot, records);
  EXPECT_TRUE(has(records, "fault: 1 person walks between the rooms at 0.05 m/s"));
  const Eigen::Vector2d start = faults.person_position(0);
  ASSERT_EQ(faults.people(), 1);
  for (long step = 2; step <= 60; ++step) faults.before_step(step, robot, records);
  const double dt = world.config().step;
  EXPECT_NEAR(faults.person_walked(0), 0.05 * dt * 60, 1e-9);
  const Eigen::Vector2d at = faults.person_position(0);
  EXPECT_GT((at - start).norm(), 0);
  EXPECT_LE((at - start).norm(), 0.05 * dt * 59 + 1e-9);  // a straight line is never longer than the walk
  // From 0.5 m above, straight down onto its top (0.12 m; the walls are 0.10 high).
  const auto hit = world.ray({at.x(), at.y(), 0.5}, {at.x(), at.y(), 0.0});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->group, world::kGroupObstacle);
  EXPECT_NEAR(hit->point.z(), 0.12, 1e-3);
  // ... and at IR height, from 5 cm east, its rim (radius 0.02; obstacles only, a wall may be nearer).
  const auto side = world.ray({at.x() + 0.05, at.y(), 0.015}, {at.x(), at.y(), 0.015}, world::kGroupObstacle);
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->distance, 0.03, 1e-3);
  EXPECT_NEAR((world.obstacle_pose(faults.person_obstacle(0)).translation().head<2>() - at).norm(), 0, 1e-6);  // Bullet's floats
}

TEST(Faults, PeopleWalkTheSameWaysForTheSameSeed) {
  const auto walk = [](std::uint64_t seed) {
    world::World world(office());
    robot::Robot robot(assets().khepera, world, {0.10, 0.60, 0});
    FaultConfig config;
    config.people = PeopleFaults{3, 0.05, 0.02, 0.12, 100};
    Faults faults(config, world, seed, 10000);
    std::vector<std::string> records;
    std::vector<double> xy;
    for (long step = 1; step <= 2000; ++step) {
      faults.before_step(step, robot, records);
      if (step % 500 == 0) {
        for (int i = 0; i < faults.people(); ++i) xy.insert(xy.end(), {faults.person_position(i).x(), faults.person_position(i).y()});
      }
    }
    return xy;
  };
  EXPECT_EQ(walk(4), walk(4));
  EXPECT_NE(walk(4), walk(5));
}

// A person waits while its next position would come within its radius + the robot's + 1 cm.
TEST(Faults, APersonDoesNotWalkIntoTheRobot) {
  world::World world(office());
  robot::Robot robot(assets().khepera, world, {0.10, 0.60, 0});
  FaultConfig config;
  config.people = PeopleFaults{1, 0.05, 0.02, 0.12, 0};
  Faults faults(config, world, 11, 10000);
  std::vector<std::string> records;
  faults.before_step(1, robot, records);
  // Then a robot stands 66.5 mm ahead of it, on its way.
  for (long step = 2; step <= 3; ++step) faults.before_step(step, robot, records);
  const Eigen::Vector2d a = faults.person_position(0);
  faults.before_step(4, robot, records);
  const Eigen::Vector2d heading = (faults.person_position(0) - a).normalized();
  world::World world2(office());
  const Eigen::Vector2d ahead = faults.person_position(0) + heading * (0.02 + 0.035 + 0.0105);
  robot::Robot blocker(assets().khepera, world2, {ahead.x(), ahead.y(), 0});
  const double walked = faults.person_walked(0);
  faults.before_step(5, blocker, records);
  EXPECT_EQ(faults.person_walked(0), walked);  // its next 1.6 mm would bring it within 65 mm: it waits
  for (long step = 6; step <= 50; ++step) {
    faults.before_step(step, blocker, records);
    EXPECT_GE((faults.person_position(0) - ahead).norm(), 0.02 + 0.035 + 0.01 - 1e-9) << step;
  }
}

// A person kept waiting give_way_steps (60) by the robot in its way gives way: it walks back along
// the way it came, give_way_distance (0.2 m) or to where its walk began, stands there 60 steps,
// and walks on. With give_way_steps 0 it waits for as long as the robot stays.
TEST(Faults, APersonKeptWaitingGivesWayAlongTheWayItCame) {
  const auto run = [](long give_way_steps) {
    world::World world(office());
    robot::Robot robot(assets().khepera, world, {0.10, 0.60, 0});
    FaultConfig config;
    config.people = PeopleFaults{1, 0.05, 0.02, 0.12, 0};
    config.people->give_way_steps = give_way_steps;
    Faults faults(config, world, 11, 10000);
    std::vector<std::string> records;
    // It walks 200 steps (0.32 m), then a robot stands 66.5 mm ahead of it, on its way.
    for (long step = 1; step <= 200; ++step) faults.before_step(step, robot, records);
    const Eigen::Vector2d a = faults.person_position(0);
    faults.before_step(201, robot, records);
    const Eigen::Vector2d stop = faults.person_position(0);
    const Eigen::Vector2d heading = (stop - a).normalized();
    world::World world2(office());
    const Eigen::Vector2d ahead = stop + heading * (0.02 + 0.035 + 0.0105);
    robot::Robot blocker(assets().khepera, world2, {ahead.x(), ahead.y(), 0});
    std::vector<double> from_stop;  // the person's distance from where it stopped, per step
    for (long step = 202; step <= 700; ++step) {
      faults.before_step(step, blocker, records);
      from_stop.push_back((faults.person_position(0) - stop).norm());
    }
    return std::pair{from_stop, faults.person_walked(0)};
  };
  const double dt = 0.032, per_step = 0.05 * dt;
  {
    const auto [from_stop, walked] = run(0);
    EXPECT_NEAR(*std::max_element(from_stop.begin(), from_stop.end()), 0, 1e-12);  // never moves
    EXPECT_NEAR(walked, 201 * per_step, 1e-9);  // steps 1..201
  }
  const auto [from_stop, walked] = run(60);
  // Waits 60 steps (202..261), walks back 0.2 m in 125 steps, stands 60, walks forward again.
  for (std::size_t i = 0; i < 60; ++i) EXPECT_NEAR(from_stop[i], 0, 1e-12) << i;
  const auto far = std::max_element(from_stop.begin(), from_stop.end());
  EXPECT_NEAR(*far, 0.20, 2 * per_step);
  const auto stood = std::count_if(from_stop.begin(), from_stop.end(), [&](double d) { return d > *far - 1e-9; });
  EXPECT_GE(stood, 60);
  EXPECT_LE(stood, 62);
  // Then on its way again: back towards where it stopped, which the robot still blocks.
  EXPECT_LT(from_stop.back(), *far - 0.1);
  EXPECT_GT(walked, 201 * per_step + 0.2 + 0.1);
}

// --- the corridor box ---------------------------------------------------------------------

// A box across the corridor is a sensed collider: the front IR sensors facing it from 5 mm past the
// robot's rim read an obstacle (450 is perception's threshold), where they read nothing without it.
TEST(Faults, ABlockedCorridorRaisesTheFrontIrReading) {
  const BoxObstacle box = corridor_block(office());
  EXPECT_NEAR(box.centre.x(), 0.80, 0.01);
  EXPECT_NEAR(box.size.y(), 0.32, 1e-6);  // the corridor's floor node, under both walls
  const robot::Pose2 facing{box.centre.x() - 0.5 * box.size.x() - assets().khepera.radius - 0.005, 0.60, 0};
  Rng noise(1);
  world::World clear(office());
  robot::Robot r0(assets().khepera, clear, facing);
  const auto ir0 = r0.read_ir(noise);
  world::World blocked(office());
  FaultConfig config;
  config.block = box;
  Faults faults(config, blocked, 1, 100);
  EXPECT_GE(faults.block_obstacle(), 0);
  robot::Robot r1(assets().khepera, blocked, facing);
  const auto ir1 = r1.read_ir(noise);
  EXPECT_EQ(ir0[2], 0);
  EXPECT_EQ(ir0[3], 0);
  EXPECT_GE(ir1[2], 450);
  EXPECT_GE(ir1[3], 450);
  std::vector<std::string> records;
  faults.before_step(1, r1, records);
  EXPECT_TRUE(has(records, "fault: a box blocks the corridor at (0.80, 0.60), 0.04 x 0.32 m")) << records.at(0);
}

// The camera sees a box: from the corridor, facing room 1's door 23 cm away, the detector finds
// the red door; with a 6 cm high box 5 cm ahead (the camera is 4.5 cm up) it finds no door.
TEST(Faults, TheCameraSeesTheBoxAndLosesTheDoorBehindIt) {
  test::Rig rig;
  const robot::Pose2 facing{0.55, 0.52, std::numbers::pi / 2};
  world::World clear(office());
  robot::Robot r0(assets().khepera, clear, facing);
  const perception::Findings seen = rig.detector.detect(rig.camera.capture(clear.scene(), r0.camera_pose(), assets().khepera.camera));
  ASSERT_NE(seen.door(1), nullptr);
  EXPECT_NEAR(seen.door(1)->bearing, 0, 0.05);
  world::World blocked(office());
  FaultConfig config;
  config.block = BoxObstacle{{0.55, 0.60}, {0.12, 0.02}, 0.06};
  Faults faults(config, blocked, 1, 100);
  robot::Robot r1(assets().khepera, blocked, facing);
  const perception::Findings hidden =
      rig.detector.detect(rig.camera.capture(blocked.scene(), r1.camera_pose(), assets().khepera.camera));
  EXPECT_EQ(hidden.door(1), nullptr);
  EXPECT_TRUE(hidden.doors.empty());
}

// --- light, noise, slip -----------------------------------------------------------------------

// From its step on, the failed light adds nothing: every light sensor reads the ambient level.
TEST(Faults, AFailingLightDropsTheLightReadingToAmbientFromItsStep) {
  world::World world(office());
  robot::Robot robot(assets().khepera, world, {0.18, 1.00, std::numbers::pi / 2});  // 6 cm south of light 1, facing it
  FaultConfig config;
  config.light = LightFailure{1, 5};
  Faults faults(config, world, 1, 100);
  Rng noise(2);
  const double ambient = assets().khepera.light_ambient;
  for (long step = 1; step <= 8; ++step) {
    std::vector<std::string> records;
    faults.before_step(step, robot, records);
    const auto light = robot.read_light(noise);
    const double max = *std::max_element(light.begin(), light.end());
    if (step < 5) {
      EXPECT_GT(max, ambient + 100) << step;
    } else {
      for (double v : light) EXPECT_NEAR(v, ambient, 1.0) << step;  // noise 2 % of 5
    }
    EXPECT_EQ(has(records, "fault: light 1 fails"), step == 5) << step;
  }
  EXPECT_FALSE(world.light_on(0));
}

// Odometry counts the wheels' turns; with slip the body travels less: the dead reckoning drifts
// from the true pose by about slip x the distance, against under 2 mm without.
TEST(Faults, WheelSlipMakesOdometryDriftFromTheTruePose) {
  const auto drift = [](std::optional<double> slip) {
    FaultConfig config;
    config.wheel_slip = slip;
    robot::RobotModel model = assets().khepera;
    config.apply_to(model);
    world::World world(office());
    robot::Robot robot(model, world, {0.10, 0.60, 0});
    for (int k = 0; k < 200; ++k) {
      robot.set_wheels(5, 5);
      world.step();
      robot.after_step();
    }
    const robot::Pose2 o = robot.odometry(), p = robot.pose();
    return std::pair{std::hypot(o.x - p.x, o.y - p.y), std::hypot(o.x - 0.10, o.y - 0.60)};
  };
  const auto [none, travelled] = drift(std::nullopt);
  const auto [slipped, counted] = drift(0.3);
  EXPECT_NEAR(travelled, 5 * 0.0075 * 200 * 0.032, 0.005);  // 0.24 m
  EXPECT_LT(none, 0.002);
  EXPECT_NEAR(slipped, 0.3 * counted, 0.01);
  EXPECT_GT(slipped, 10 * none);
}

TEST(Faults, NoiseAndSlipOverrideOnlyWhatIsGiven) {
  robot::RobotModel model = assets().khepera;
  FaultConfig config;
  config.ir_noise = 0.08;
  config.apply_to(model);
  EXPECT_DOUBLE_EQ(model.ir_noise, 0.08);
  EXPECT_DOUBLE_EQ(model.light_noise, assets().khepera.light_noise);
  EXPECT_DOUBLE_EQ(model.slip, assets().khepera.slip);
}

// --- episodes -------------------------------------------------------------------------------

// Delivery 2 -> 1 with seed 1 under `faults`, to `max_steps`: its result and its trace.csv.
struct FaultRun {
  DeliveryResult result;
  std::string trace;
};
FaultRun deliver_2_to_1(test::Rig& rig, Faults& faults, FixedSubGoals& goals, long max_steps) {
  std::ostringstream text;
  DeliveryCsvTrace trace(text);
  DeliveryConfig config;
  config.seed = 1;
  config.max_steps = max_steps;
  config.faults = &faults;
  DeliveryResult result = run_delivery(rig.parts(goals), {2, 1}, config, {&trace});
  return {std::move(result), text.str()};
}

// With an empty set of faults the episode is the golden one, byte for byte
// (tests/sim/golden_trace_test.cpp holds the same hash).
TEST(FaultsEpisode, NoFaultsLeaveTheGoldenTraceUnchanged) {
  test::Rig rig;
  Faults faults(FaultConfig{}, rig.world, 1, 1500);
  FixedSubGoals goals = FixedSubGoals::delivery(2, 1);
  EXPECT_EQ(lab::sha256_hex(deliver_2_to_1(rig, faults, goals, 1500).trace), "7c750e7e1e1ad228e13017b265ab516f415e430d26bf09bf61fc1eccd74badcf");
}

// Room 2's parcel is gone: find-objects fetch searches under the light for its budget, then the
// fixed list gives up: the episode ends failed, with the reason, long before the cap.
TEST(FaultsEpisode, ARemovedObjectEndsTheDeliveryFailedWithItsReasonBeforeTheCap) {
  test::Rig rig("room-2");
  FaultConfig config;
  config.object_removed_room = 2;
  Faults faults(config, rig.world, 1, 12000);
  EXPECT_EQ(faults.removed_object(), 1);
  FixedSubGoals goals = FixedSubGoals::delivery(2, 1, SubGoalBudgets{6000, 600});
  const FaultRun run = deliver_2_to_1(rig, faults, goals, 12000);
  const DeliveryResult& r = run.result;
  EXPECT_TRUE(r.finished);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.failure, "object not found in room 2 within 600 steps");
  EXPECT_EQ(r.outcome, "gave up: object not found in room 2 within 600 steps");
  ASSERT_EQ(r.modules.size(), 2u);
  EXPECT_EQ(r.modules[1].label, "find-objects fetch 2");
  EXPECT_EQ(r.steps, r.modules[1].step + 600);  // the budget's step ends it
  EXPECT_LT(r.steps, 12000);
  const std::string& csv = run.trace;
  EXPECT_NE(csv.find("fault: parcel2 is taken out of room 2"), std::string::npos);
  EXPECT_NE(csv.find("gave up: object not found in room 2 within 600 steps"), std::string::npos);
}

// A light dark from the first step: the robot finds the place under it by the camera, which sees
// the dark lamp's body hanging there (perception: the lamp's bearing and the height of its lower
// edge), and delivers within the place's radius; fetching under a dark lamp, the camera's lamp
// gives the object zone and the front IR the object. Every reading stays at ambient meanwhile.
TEST(FaultsEpisode, UnderADarkLampTheCameraFindsThePlaceAndTheObject) {
  for (const int dark : {1, 2}) {
    test::Rig rig;
    FaultConfig config;
    config.light = LightFailure{dark, 1};
    Faults faults(config, rig.world, 1, 12000);
    FixedSubGoals goals = FixedSubGoals::delivery(2, 1, SubGoalBudgets{6000, 1500});
    const FaultRun run = deliver_2_to_1(rig, faults, goals, 12000);
    const DeliveryResult& r = run.result;
    EXPECT_FALSE(rig.world.light_on(dark - 1)) << dark;
    EXPECT_NE(run.trace.find("fault: light " + std::to_string(dark) + " fails"), std::string::npos) << dark;
    EXPECT_TRUE(r.success) << dark << ": " << r.outcome;
    EXPECT_LT(r.object_distance, 0.05) << dark;  // the place's radius
    // Under the dark lamp the camera's estimate puts it down closer than the light sensors do
    // (about 3 cm under a lit lamp).
    if (dark == 1) {
      EXPECT_LT(r.object_distance, 0.025);
    }
  }
}

// Through the planner: the task's fetch meets the planner's find-objects budget at every attempt
// (each an exception in the log, retried), and the task fails with the reason at the last one.
TEST(FaultsEpisode, ARemovedObjectFailsThePlannersTaskWithItsReason) {
  test::Rig rig("room-2");
  planner::PlannerSettings settings = planner::PlannerSettings::load(officebot::test::asset("library/planner.yaml"));
  settings.find_objects_budget_steps = 300;
  settings.max_attempts = 2;
  settings.retry_delay_steps = 50;
  planner::Planner plan(settings, planner::BehaviourLibrary::load(officebot::test::asset("library/library.yaml")), {1, 2, 3, 4});
  const planner::TaskFile tasks = planner::TaskFile::parse(
      "format: officebot-tasks/1\ntasks:\n  - {id: 1, deadline: 1, departure: 2, destination: 1}\n", "inline.yaml");
  PlannerSubGoals goals(plan, tasks, rig.world, rig.robot);
  FaultConfig config;
  config.object_removed_room = 2;
  Faults faults(config, rig.world, 1, 20000);
  goals.withhold_parcels(2);
  DeliveryConfig dc;
  dc.seed = 1;
  dc.max_steps = 20000;
  dc.faults = &faults;
  const TasksResult r = run_tasks(rig.parts(goals), goals, dc);
  ASSERT_EQ(r.tasks.size(), 1u);
  EXPECT_EQ(r.tasks[0].state, TaskOutcome::State::Failed);
  EXPECT_EQ(r.tasks[0].reason, "object not found in room 2 within 300 steps (attempt 2 of 2)");
  EXPECT_TRUE(r.episode.finished);
  EXPECT_LT(r.episode.steps, 20000);
  long exceptions = 0;
  for (const auto& line : goals.log()) exceptions += line.rfind("exception: task 1: object not found in room 2", 0) == 0 ? 1 : 0;
  EXPECT_EQ(exceptions, 1);  // the first attempt is retried; the second fails the task
}

// --- any office: the L-shaped test office (tests/support/l_office.hpp) ---------------------------

const world::OfficeModel& l_office() {
  static const world::OfficeModel o = world::load_office(officebot::test::write_l_office(officebot::test::scratch("faults-l")));
  return o;
}

// Regression: the corridor box filled the corridor floor's bounding box's short side, which for an
// L-shaped corridor is 1.5 m across rooms and the outside. Read from the triangles, it spans the
// leg it stands in (0.3 m between the wall centre lines) and is 0.04 m along it.
TEST(CorridorBlockAnyOffice, TheBoxSpansTheLegItStandsIn) {
  const BoxObstacle in_h = corridor_block(l_office(), Eigen::Vector2d(1.0, 0.2));
  EXPECT_NEAR(in_h.centre.x(), 1.0, 1e-9);
  EXPECT_NEAR(in_h.centre.y(), 0.2, 1e-9);
  EXPECT_NEAR(in_h.size.x(), 0.04, 1e-9);
  EXPECT_NEAR(in_h.size.y(), 0.3, 1e-6);
  const BoxObstacle in_v = corridor_block(l_office(), Eigen::Vector2d(0.1, 1.0));
  EXPECT_NEAR(in_v.size.x(), 0.3, 1e-6);
  EXPECT_NEAR(in_v.size.y(), 0.04, 1e-9);
  // The default: the corridor point nearest to its bounding box's centre (0.75, 0.75) is on a
  // leg's inner edge 0.45 m away ((0.3, 0.75) or (0.75, 0.3)), and the box is centred across that
  // leg, at (0.15, 0.75) or (0.75, 0.15): 0.6 m from the box's centre either way.
  const BoxObstacle mid = corridor_block(l_office());
  EXPECT_TRUE(world::FloorArea::corridor(l_office()).contains(mid.centre)) << mid.centre.transpose();
  EXPECT_NEAR(std::max(mid.size.x(), mid.size.y()), 0.3, 1e-6);
  EXPECT_NEAR(std::min(mid.size.x(), mid.size.y()), 0.04, 1e-9);
  EXPECT_NEAR((mid.centre - Eigen::Vector2d(0.75, 0.75)).norm(), 0.6, 1e-6);
}

// People walk between the rooms of an L-shaped office on its floor: 3 people over 6000 steps never
// stand off the floor's triangles (a straight door-to-door walk would cross room 1 or the outside).
TEST(PeopleAnyOffice, PeopleKeepToTheFloorOfAnLShapedOffice) {
  world::World world(l_office());
  robot::Robot robot(assets().khepera, world, {0.15, 0.15, 0});
  FaultConfig config;
  config.people = PeopleFaults{3, 0.2, 0.02, 0.12, 0};
  Faults faults(config, world, 4, 6000);
  const world::FloorArea floor = world::FloorArea::whole(l_office());
  std::vector<std::string> records;
  double walked = 0;
  for (long step = 1; step <= 6000; ++step) {
    faults.before_step(step, robot, records);
    for (int i = 0; i < faults.people(); ++i) {
      ASSERT_TRUE(floor.contains(faults.person_position(i))) << "person " << i << " at step " << step << ": "
                                                             << faults.person_position(i).transpose();
    }
  }
  for (int i = 0; i < faults.people(); ++i) walked += faults.person_walked(i);
  // They walk (6000 steps x 0.2 m/s x 32 ms = 38.4 m each at most; waiting for the robot only slows them).
  EXPECT_GT(walked, 3 * 10.0);
}

}  // namespace
}  // namespace officebot::sim
