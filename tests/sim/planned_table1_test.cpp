// Integration (label "long"): Table 1's seven tasks in one episode through the planner (Bullet +
// OSMesa + OpenCV + behaviour networks + engine/planner), and the same with a door closed
// mid-episode.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "delivery_support.hpp"

namespace officebot::sim {
namespace {

constexpr long kCap = 60000;

std::string table1_text() {
  std::ifstream in(officebot::test::source_dir() / "experiments/paper/tasks/table1.yaml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// With sequence adjustment (the paper's planner), seed 1: all seven deliveries are done in one
// episode, each parcel within its destination's place radius (0.05 m).
TEST(Table1Episode, WithAdjustmentAllSevenAreDelivered) {
  const test::PlannedRun r = test::run_tasks_text(table1_text(), 1, kCap, true);
  std::printf("table 1 with adjustment: %ld steps, %s\n", r.result.episode.steps, r.result.episode.outcome.c_str());
  EXPECT_EQ(r.result.done, 7) << r.result.episode.outcome;
  EXPECT_TRUE(r.result.episode.finished);
  EXPECT_LT(r.result.episode.steps, kCap);
  ASSERT_EQ(r.result.tasks.size(), 7u);
  for (const auto& t : r.result.tasks) {
    EXPECT_EQ(t.state, TaskOutcome::State::Done) << "task " << t.task << ": " << t.reason;
    EXPECT_GE(t.object_distance, 0.0) << "task " << t.task;
    EXPECT_LE(t.object_distance, 0.05) << "task " << t.task;
  }
}

// Room 4's door closes at step 2000, before any task has gone there (tasks 5: 1 -> 4 and 7:
// 4 -> 1 need it). The planner meets the black door (or the sub-goal budget runs out), retries
// later and gives both up with the reason; the five tasks between rooms 1, 2 and 3 are done.
TEST(Table1Episode, ADoorClosedMidEpisodeFailsOnlyTheTasksThroughIt) {
  std::string text = table1_text();
  text += "events:\n  - {step: 2000, door: {room: 4, state: closed}}\n";
  const test::PlannedRun r = test::run_tasks_text(text, 1, kCap, true);
  std::printf("table 1, door 4 closed at step 2000: %ld steps, %s\n", r.result.episode.steps,
              r.result.episode.outcome.c_str());
  ASSERT_EQ(r.result.tasks.size(), 7u);
  for (const auto& t : r.result.tasks) {
    const bool through_4 = t.from == 4 || t.to == 4;
    if (through_4) {
      EXPECT_EQ(t.state, TaskOutcome::State::Failed) << "task " << t.task;
      EXPECT_FALSE(t.reason.empty()) << "task " << t.task;
      std::printf("task %d (%d -> %d): %s\n", t.task, t.from, t.to, t.reason.c_str());
    } else {
      EXPECT_EQ(t.state, TaskOutcome::State::Done) << "task " << t.task << ": " << t.reason;
    }
  }
  EXPECT_EQ(r.result.done, 5);
  EXPECT_EQ(r.result.failed, 2);
  EXPECT_TRUE(r.result.episode.finished);
  // The planner's exception handling is in its log: the closed door or the budget, then the failure.
  bool exception = false;
  for (const auto& line : r.log) exception = exception || line.rfind("exception:", 0) == 0;
  EXPECT_TRUE(exception);
}

}  // namespace
}  // namespace officebot::sim
