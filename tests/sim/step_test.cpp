// Tests engine/sim/src/step.cpp and trace.cpp: the episode loop, its determinism, its trace.
#include <gtest/gtest.h>

#include <sstream>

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

TEST(Episode, WallFollowerTravelsTheCorridorWithoutTouchingWalls) {
  EpisodeResult res;
  drive_trace(1, 1500, &res);
  // 48 s at up to 60 mm/s: it covers most of that distance, staying in the office.
  EXPECT_GT(res.path_length, 1.5);
  for (const auto& p : res.path) {
    EXPECT_GT(p.x(), 0.01 + khepera().radius - 0.003);
    EXPECT_LT(p.y(), 1.19 - khepera().radius + 0.003);
  }
}

}  // namespace
}  // namespace officebot::sim
