// Tests engine/sim/src/delivery.cpp: the fixed sub-goal list, and real delivery episodes
// (Bullet, OSMesa, OpenCV, the behaviour networks) from the corridor.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "delivery_support.hpp"

namespace officebot::sim {
namespace {

constexpr long kCap = 12000;

std::vector<std::string> labels(const DeliveryResult& r) {
  std::vector<std::string> out;
  for (const auto& m : r.modules) out.push_back(m.label);
  return out;
}

TEST(FixedSubGoals, ADeliveryIsFourSubGoalsAdvancedByAchievement) {
  FixedSubGoals goals = FixedSubGoals::delivery(2, 1);
  SubGoalUpdate u = goals.check({1, 0, {}});
  EXPECT_TRUE(u.changed);
  ASSERT_TRUE(u.active);
  EXPECT_EQ(u.active->label(), "go-to-room 2");
  EXPECT_EQ(u.active->bindings(), (std::vector<behaviour::Binding>{{"room", "2"}}));
  EXPECT_EQ(u.records, (std::vector<std::string>{"activate go-to-room 2"}));
  u = goals.check({2, 0, {}});
  EXPECT_FALSE(u.changed);
  // A closed door is noted but does not change a fixed list.
  u = goals.check({3, 0, {{SubGoalEvent::Kind::DoorClosed, 2}}});
  EXPECT_FALSE(u.changed);
  EXPECT_EQ(u.records.size(), 1u);
  const std::vector<std::string> expected{"find-objects fetch 2", "go-to-room 1", "find-objects deliver 1"};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    u = goals.check({10 + static_cast<long>(i), 2, {{SubGoalEvent::Kind::Achieved, 0}}});
    EXPECT_TRUE(u.changed);
    ASSERT_TRUE(u.active);
    EXPECT_EQ(u.active->label(), expected[i]);
    EXPECT_FALSE(u.finished);
  }
  EXPECT_EQ(u.active->bindings(), (std::vector<behaviour::Binding>{{"mode", "deliver"}}));
  EXPECT_EQ(u.active->target(), (perception::Target{perception::Target::Kind::FindObjects, 1, true}));
  u = goals.check({20, 1, {{SubGoalEvent::Kind::Achieved, 0}}});
  EXPECT_TRUE(u.finished);
  EXPECT_FALSE(u.active);
}

// Issue 15: find-objects away from its room (left room) steps the list back to that room's
// go-to-room, and on from there as before; a go-to-room has no step back.
TEST(FixedSubGoals, LeavingTheRoomDuringFindObjectsGoesBackToTheRoom) {
  FixedSubGoals goals = FixedSubGoals::delivery(2, 1);
  SubGoalUpdate u = goals.check({1, 0, {}});
  u = goals.check({2, 0, {{SubGoalEvent::Kind::LeftRoom, 2}}});
  EXPECT_FALSE(u.changed);
  ASSERT_TRUE(u.active);
  EXPECT_EQ(u.active->label(), "go-to-room 2");
  u = goals.check({10, 2, {{SubGoalEvent::Kind::Achieved, 0}}});
  ASSERT_TRUE(u.active);
  EXPECT_EQ(u.active->label(), "find-objects fetch 2");
  u = goals.check({100, 0, {{SubGoalEvent::Kind::LeftRoom, 2}}});
  EXPECT_TRUE(u.changed);
  ASSERT_TRUE(u.active);
  EXPECT_EQ(u.active->label(), "go-to-room 2");
  EXPECT_EQ(u.records, (std::vector<std::string>{"left room 2 during find-objects fetch 2", "activate go-to-room 2"}));
  u = goals.check({200, 2, {{SubGoalEvent::Kind::Achieved, 0}}});
  ASSERT_TRUE(u.active);
  EXPECT_EQ(u.active->label(), "find-objects fetch 2");
  u = goals.check({300, 2, {{SubGoalEvent::Kind::Achieved, 0}}});
  ASSERT_TRUE(u.active);
  EXPECT_EQ(u.active->label(), "go-to-room 1");
}

TEST(Delivery, ObjectAndPlaceOfEachRoomComeFromTheOffice) {
  const auto& office = test::assets().office;
  for (int room = 1; room <= 4; ++room) {
    const int o = object_of_room(office, room), p = place_of_room(office, room);
    ASSERT_GE(o, 0);
    ASSERT_GE(p, 0);
    EXPECT_EQ(office.objects[o].id, "parcel" + std::to_string(room));
    EXPECT_EQ(office.places[p].room, room);
  }
  EXPECT_EQ(object_of_room(office, 9), -1);
}

// The delivery: room 2 to room 1 from the corridor start, seed 1.
TEST(Delivery, TwoToOneFromTheCorridorSucceeds) {
  const test::Run run = test::deliver(2, 1, 1, kCap);
  const DeliveryResult& r = run.result;
  EXPECT_TRUE(r.success) << r.outcome;
  EXPECT_TRUE(r.finished);
  EXPECT_LT(r.steps, kCap);
  EXPECT_EQ(labels(r), (std::vector<std::string>{"go-to-room 2", "find-objects fetch 2", "go-to-room 1",
                                                 "find-objects deliver 1"}));
  EXPECT_EQ(r.modules.front().step, 1);
  EXPECT_TRUE(std::is_sorted(r.modules.begin(), r.modules.end(),
                             [](const ModuleStart& a, const ModuleStart& b) { return a.step < b.step; }));
  EXPECT_LE(r.object_distance, r.place_radius);
  EXPECT_EQ(test::assets().office.objects[r.object].id, "parcel2");
  // The object stands in room 1 at the end; the robot went into room 2 and room 1.
  EXPECT_EQ(test::assets().office.room_at(r.object_position), 1);
  EXPECT_EQ(r.path.size(), static_cast<std::size_t>(r.steps) + 1);
  EXPECT_EQ(r.path_module.size(), static_cast<std::size_t>(r.steps));
  // One trace row per step, plus the header.
  EXPECT_EQ(std::count(run.trace.begin(), run.trace.end(), '\n'), r.steps + 1);
  EXPECT_NE(run.trace.find("gripped parcel2"), std::string::npos);
  EXPECT_NE(run.trace.find("achieved find-objects deliver 1"), std::string::npos);
}

// The paper's experiments take a frame every 4th step (docs/performance.md, "The camera rate"):
// Fig. 4's two deliveries from the corridor still succeed, through the same four sub-goals, in
// fewer than twice the steps of those with a frame every step (a single run may take another
// way: experiments/studies/camera-rate.yaml compares the rates over many). Between frames the
// perceiver reads the last frame from the pose it was taken at (before it did, both ran to the cap).
TEST(Delivery, WithTheCameraEveryFourthStepFigureFoursDeliveriesStillSucceed) {
  for (const auto& [from, to] : {std::pair{2, 1}, std::pair{4, 3}}) {
    SCOPED_TRACE(std::to_string(from) + " -> " + std::to_string(to));
    const DeliveryResult every = test::deliver(from, to, 1, kCap).result;
    const DeliveryResult fourth = test::deliver(from, to, 1, kCap, "corridor", nullptr, 4).result;
    ASSERT_TRUE(every.success) << every.outcome;
    EXPECT_TRUE(fourth.success) << fourth.outcome;
    EXPECT_EQ(labels(fourth), labels(every));
    EXPECT_LT(fourth.steps, 2 * every.steps);
  }
}

// Determinism: the same seed gives a byte-identical trace; another seed changes the noise.
TEST(Delivery, TheSameSeedGivesAByteIdenticalTrace) {
  const test::Run a = test::deliver(4, 3, 7, 1500);
  const test::Run b = test::deliver(4, 3, 7, 1500);
  const test::Run c = test::deliver(4, 3, 8, 1500);
  EXPECT_EQ(a.result.steps, 1500);
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_NE(a.trace, c.trace);
}

// Observers see the camera frame the step's perception got (what --video films), and the last
// step is marked as such.
TEST(Delivery, EachRecordCarriesItsStepsCameraFrameAndTheLastIsMarked) {
  // A camera port that keeps a copy of what it last returned.
  class Recording final : public robot::CameraPort {
   public:
    explicit Recording(robot::CameraPort& inner) : inner_(inner) {}
    Image capture(const world::SceneState& scene, const Eigen::Isometry3d& pose, const robot::CameraIntrinsics& k) override {
      last = inner_.capture(scene, pose, k);
      return last;
    }
    Image last;

   private:
    robot::CameraPort& inner_;
  };
  class Check final : public DeliveryObserver {
   public:
    explicit Check(const Recording& camera) : camera_(camera) {}
    void on_step(const DeliveryRecord& r) override {
      if (r.frame != nullptr && r.frame->width == 160 && r.frame->height == 120 && r.frame->rgb == camera_.last.rgb) ++same;
      if (r.last) lasts.push_back(r.step);
    }
    int same = 0;
    std::vector<long> lasts;

   private:
    const Recording& camera_;
  };
  test::Rig rig;
  Recording camera(rig.camera);
  FixedSubGoals goals = FixedSubGoals::delivery(2, 1);
  DeliveryConfig config;
  config.max_steps = 40;
  Check check(camera);
  const DeliveryResult r = run_delivery(rig.parts(goals, &camera), {2, 1}, config, {&check});
  EXPECT_EQ(r.steps, 40);
  EXPECT_EQ(check.same, 40);
  EXPECT_EQ(check.lasts, std::vector<long>{40});
}

// Profiling changes nothing of the run, and the profile counts what the run did: 300 steps with a
// frame every step, then into the same profile (its counts add up, as DeliveryConfig::profile
// says) 300 steps with a frame at steps 1, 5, ..., 297: ceil(300 / 4) = 75. The phases' times
// are not asserted: speed is the bench's business.
TEST(Delivery, AProfiledRunIsTheSameRunAndCountsItsStepsAndFrames) {
  const test::Run plain = test::deliver(4, 3, 7, 300);
  StepProfile profile;
  const test::Run timed = test::deliver(4, 3, 7, 300, "corridor", &profile);
  EXPECT_EQ(timed.trace, plain.trace);
  EXPECT_EQ(profile.steps, 300);
  EXPECT_EQ(profile.frames, 300);
  const test::Run plain4 = test::deliver(4, 3, 7, 300, "corridor", nullptr, 4);
  const test::Run timed4 = test::deliver(4, 3, 7, 300, "corridor", &profile, 4);
  EXPECT_EQ(timed4.trace, plain4.trace);
  EXPECT_EQ(profile.steps, 600);
  EXPECT_EQ(profile.frames, 300 + 75);
}

TEST(Delivery, TheCameraEveryKthStepLooksOnceInKSteps) {
  class Counting final : public robot::CameraPort {
   public:
    explicit Counting(robot::CameraPort& inner) : inner_(inner) {}
    Image capture(const world::SceneState& scene, const Eigen::Isometry3d& pose, const robot::CameraIntrinsics& k) override {
      ++captures;
      return inner_.capture(scene, pose, k);
    }
    int captures = 0;

   private:
    robot::CameraPort& inner_;
  };
  for (const int every : {1, 4, 7}) {
    test::Rig rig;
    Counting camera(rig.camera);
    FixedSubGoals goals = FixedSubGoals::delivery(2, 1);
    DeliveryConfig config;
    config.max_steps = 100;
    config.camera_every = every;
    const DeliveryResult r = run_delivery(rig.parts(goals, &camera), {2, 1}, config);
    EXPECT_EQ(r.steps, 100);
    // Frames at steps 1, 1 + k, 1 + 2k, ...: ceil(100 / k).
    EXPECT_EQ(camera.captures, (100 + every - 1) / every) << every;
  }
  test::Rig rig;
  FixedSubGoals goals = FixedSubGoals::delivery(2, 1);
  DeliveryConfig bad;
  bad.camera_every = 0;
  EXPECT_THROW((void)run_delivery(rig.parts(goals), {2, 1}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace officebot::sim
