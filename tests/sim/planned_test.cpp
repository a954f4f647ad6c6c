// Tests engine/sim/src/planned.cpp: the planner sequencing a real episode (Bullet + OSMesa +
// OpenCV + behaviour networks) through PlannerSubGoals.
#include <gtest/gtest.h>

#include "delivery_support.hpp"

namespace officebot::sim {
namespace {

using test::PlannedRun;

// One command through the planner: the library's deliver = fetch + bring gives the same module
// sequence as the fixed list, and the planner reports it done with the parcel at room 1's place.
TEST(PlannedEpisode, OneDeliveryThroughThePlanner) {
  const PlannedRun run = test::run_tasks_text(R"(format: officebot-tasks/1
name: one
tasks:
  - {id: 1, user: ann, type: deliver, deadline: 5, departure: 2, destination: 1}
)", 1, 12000);
  ASSERT_EQ(run.result.tasks.size(), 1u);
  const TaskOutcome& t = run.result.tasks[0];
  EXPECT_EQ(t.state, TaskOutcome::State::Done) << run.result.episode.outcome;
  EXPECT_EQ(run.result.done, 1);
  EXPECT_TRUE(run.result.episode.finished);
  std::vector<std::string> seq;
  for (const auto& m : run.result.episode.modules) seq.push_back(m.label);
  EXPECT_EQ(seq, (std::vector<std::string>{"go-to-room 2", "find-objects fetch 2", "go-to-room 1", "find-objects deliver 1"}));
  EXPECT_GE(t.object_distance, 0.0);
  EXPECT_LE(t.object_distance, 0.05);
  EXPECT_LT(run.result.episode.steps, 12000);
  // The planner's records reached the trace: accepted, four activations, done.
  int activations = 0;
  for (const auto& line : run.log) activations += line.rfind("activate:", 0) == 0 ? 1 : 0;
  EXPECT_EQ(activations, 4);
  EXPECT_EQ(run.log.front().rfind("accepted: task 1 accepted", 0), 0u) << run.log.front();
}

// A command the planner refuses (departure = destination) ends the episode at once, refused.
TEST(PlannedEpisode, ARefusedCommandEndsTheEpisodeWithItsReason) {
  const PlannedRun run = test::run_tasks_text(R"(format: officebot-tasks/1
name: refused
tasks:
  - {id: 1, user: ann, type: deliver, deadline: 1, departure: 3, destination: 3}
)", 1, 200);
  ASSERT_EQ(run.result.tasks.size(), 1u);
  EXPECT_EQ(run.result.tasks[0].state, TaskOutcome::State::Refused);
  EXPECT_NE(run.result.tasks[0].reason.find("departure"), std::string::npos) << run.result.tasks[0].reason;
  EXPECT_TRUE(run.result.episode.finished);
  EXPECT_LE(run.result.episode.steps, 2);
}

}  // namespace
}  // namespace officebot::sim
