// Tests engine/sim/src/planned.cpp: the planner sequencing a real episode (Bullet + OSMesa +
// OpenCV + behaviour networks) through PlannerSubGoals.
#include <gtest/gtest.h>

#include "delivery_support.hpp"
#include "officebot/sim/planned.hpp"

namespace officebot::sim {
namespace {

struct PlannedRun {
  TasksResult result;
  std::vector<std::string> log;
};

PlannedRun run_file(const std::string& text, std::uint64_t seed, long max_steps) {
  const test::Assets& a = test::assets();
  const auto* s = a.office.start("corridor");
  world::World world(a.office);
  robot::Robot robot(a.khepera, world, {s->pose.x(), s->pose.y(), s->pose.z()});
  render::OsmesaCamera camera(a.office);
  const perception::DoorDetector detector(a.office, a.khepera.camera, a.perception.detector);
  perception::Perceiver perceiver(a.modules.vocabulary(), a.khepera, a.perception);
  behaviour::ModuleSet modules = a.modules;
  const MotorPrimitives primitives(modules.vocabulary().primitives, a.khepera);
  planner::Planner plan(planner::PlannerSettings::load(officebot::test::asset("library/planner.yaml")),
                        planner::BehaviourLibrary::load(officebot::test::asset("library/library.yaml")), {1, 2, 3, 4});
  const planner::TaskFile tasks = planner::TaskFile::parse(text, "inline.yaml");
  PlannerSubGoals goals(plan, tasks, world, robot);
  DeliveryConfig config;
  config.seed = seed;
  config.max_steps = max_steps;
  PlannedRun run;
  run.result = run_tasks({world, robot, camera, detector, perceiver, modules, primitives, goals}, goals, config);
  run.log = goals.log();
  return run;
}

// One command through the planner: the library's deliver = fetch + bring gives the same module
// sequence as the fixed list, and the planner reports it done with the parcel at room 1's place.
TEST(PlannedEpisode, OneDeliveryThroughThePlanner) {
  const PlannedRun run = run_file(R"(format: officebot-tasks/1
name: one
tasks:
  - {id: 1, user: ann, type: deliver, deadline: 5, departure: 2, destination: 1}
)", 1, 12000);
  ASSERT_EQ(run.result.tasks.size(), 1u);
  const TaskOutcome& t = run.result.tasks[0];
  EXPECT_EQ(t.state, "done") << run.result.episode.outcome;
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
  const PlannedRun run = run_file(R"(format: officebot-tasks/1
name: refused
tasks:
  - {id: 1, user: ann, type: deliver, deadline: 1, departure: 3, destination: 3}
)", 1, 200);
  ASSERT_EQ(run.result.tasks.size(), 1u);
  EXPECT_EQ(run.result.tasks[0].state, "refused");
  EXPECT_NE(run.result.tasks[0].reason.find("departure"), std::string::npos) << run.result.tasks[0].reason;
  EXPECT_TRUE(run.result.episode.finished);
  EXPECT_LE(run.result.episode.steps, 2);
}

}  // namespace
}  // namespace officebot::sim
