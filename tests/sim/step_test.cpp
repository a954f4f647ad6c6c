// Tests engine/sim/src/step.cpp and trace.cpp: the episode loop, its determinism, its trace.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "officebot/sim/reflex.hpp"
#include "officebot/sim/trace.hpp"
#include "support/paths.hpp"

namespace officebot::sim {
namespace {

const world::OfficeModel& office() {
  static const world::OfficeModel o = world::load_office(test::asset("office/office.yaml"));
  return o;
}
const robot::RobotModel& khepera() {
  static const robot::RobotModel m = robot::load_robot(test::asset("robots/khepera2.yaml"));
  return m;
}

std::string drive_trace(std::uint64_t seed, long steps, EpisodeResult* result = nullptr) {
  world::World w(office());
  const auto& s = office().start("corridor")->pose;
  robot::Robot r(khepera(), w, {s.x(), s.y(), s.z()});
  std::ostringstream text;
  CsvTrace trace(text);
  EpisodeConfig config;
  config.steps = steps;
  config.seed = seed;
  const auto res = run_episode({w, r, nullptr}, [](const Senses& in) { return follow_left_wall(in); }, config, {&trace});
  if (result != nullptr) *result = res;
  return text.str();
}

TEST(Episode, SameSeedGivesByteIdenticalTraces) {
  const std::string a = drive_trace(42, 400), b = drive_trace(42, 400);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, drive_trace(43, 400));  // the noise streams differ
  // Header + one row per step.
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 401);
}

TEST(Episode, TimeComesFromTheStepLengthOnly) {
  EpisodeResult res;
  const std::string t = drive_trace(1, 250, &res);
  EXPECT_EQ(res.steps, 250);
  EXPECT_EQ(res.path.size(), 251u);
  // The last row's time is 250 x 32 ms.
  const auto last = t.rfind("\n250,");
  ASSERT_NE(last, std::string::npos);
  EXPECT_EQ(t.substr(last + 5, 5), "8.000");
}

// The nearest static geometry (walls, door frames, objects) around the robot's centre at its IR
// sensors' height, over 72 rays 5 degrees apart, and the rooms it passes through.
class WallClearance final : public StepObserver {
 public:
  explicit WallClearance(const world::World& w) : world_(w) {}
  void on_step(const StepRecord& rec) override {
    if (rooms.empty() || rooms.back() != rec.room) rooms.push_back(rec.room);
    for (int k = 0; k < 72; ++k) {
      const double a = k * M_PI / 36;
      const Eigen::Vector3d from(rec.pose.x, rec.pose.y, 0.015);
      const Eigen::Vector3d to = from + 0.2 * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
      const auto hit = world_.ray(from, to, world::kGroupStatic | world::kGroupDoor | world::kGroupObject);
      if (hit) nearest = std::min(nearest, hit->distance);
    }
    // The centre's speed the wheels ask for: the mean of the two, times the wheel radius.
    commanded += 0.5 * (rec.command.left + rec.command.right) * khepera().wheel_radius * 0.032;
  }
  double nearest = 1.0;     // metres
  double commanded = 0;     // metres
  std::vector<int> rooms;   // in the order entered

 private:
  const world::World& world_;
};

// From the corridor start (0.10, 0.60) heading east, the left wall is the corridor's north wall;
// room 1's door is the first opening in it, so the follower turns in there, and after 48 s it is
// still following room 1's walls.
// Bullet's contacts hold it off the walls: it may rest on one (centre at radius 35 mm + the
// walls' 1 mm collision margin), never inside one (centre nearer than the radius).
// Its distance: the follower asks for 8 rad/s on both wheels on average when steering
// (speed·(1 + g·e) + speed·(1 − g·e) = 2·speed), less when arcing or turning on the spot, so the
// centre travels at most 8 · 0.0075 = 60 mm/s, 2.88 m in 1,500 steps of 32 ms; the true path
// follows the commands' distance within 1 % (measured 2.6632 m against 2.6637 m commanded).
TEST(Episode, WallFollowerEntersRoomOneWithoutPassingIntoAWall) {
  world::World w(office());
  const auto& s = office().start("corridor")->pose;
  robot::Robot r(khepera(), w, {s.x(), s.y(), s.z()});
  WallClearance seen(w);
  EpisodeConfig config;
  config.steps = 1500;
  config.seed = 1;
  const auto res = run_episode({w, r, nullptr}, [](const Senses& in) { return follow_left_wall(in); }, config, {&seen});
  EXPECT_EQ(seen.rooms, (std::vector<int>{0, 1}));
  // A ray reads the triangles themselves; 0.5 mm below the radius allows Bullet's penetration slop.
  EXPECT_GE(seen.nearest, khepera().radius - 0.0005);
  EXPECT_LE(seen.commanded, 2.88 + 1e-9);
  EXPECT_NEAR(res.path_length, seen.commanded, 0.01 * seen.commanded);
  EXPECT_GT(res.path_length, 0.85 * 2.88);
}

}  // namespace
}  // namespace officebot::sim
