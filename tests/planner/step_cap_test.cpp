// Tests engine/planner/src/step_cap.cpp: the default step cap of a task-file episode is the
// planner's sub-goal budgets summed over the sub-goals its commands need.
#include <gtest/gtest.h>

#include "officebot/planner/step_cap.hpp"
#include "support.hpp"

namespace officebot::planner::test {
namespace {

// Regression: `officebot episode --tasks table1.yaml` stopped at the fixed 12,000 steps, short of
// the ~30,000 Table 1 needs. deliver = fetch (go-to-room, find-objects) + bring (go-to-room,
// find-objects): 2 x 6000 + 2 x 1500 = 15,000 a task, 105,000 for seven.
TEST(TaskFileStepCap, Table1IsSevenDeliveriesOfFourBudgetedSubGoals) {
  const PlannerSettings s = shipped_settings();
  ASSERT_EQ(s.go_to_room_budget_steps, 6000);
  ASSERT_EQ(s.find_objects_budget_steps, 1500);
  EXPECT_EQ(task_file_step_cap(table1(), shipped_library(), s), 105000);
  // The budgets are the planner's settings: halving them halves the cap.
  PlannerSettings half = s;
  half.go_to_room_budget_steps = 3000;
  half.find_objects_budget_steps = 750;
  EXPECT_EQ(task_file_step_cap(table1(), shipped_library(), half), 52500);
}

// Later commands count from the step they arrive; a type taught by a scripted library edit counts
// with the modules it was taught; an unknown type costs the feedback timeout.
TEST(TaskFileStepCap, LaterCommandsTaughtTypesAndUnknownTypes) {
  const TaskFile tf = TaskFile::parse(R"(format: officebot-tasks/1
tasks:
  - {deadline: 2, departure: 1, destination: 2}
events:
  - step: 260
    teach: {user: bob, type: go, subtasks: [{name: go, modules: [{module: go-to-room, room: destination}]}]}
  - {step: 300, command: {user: bob, type: go, deadline: 1, departure: 3, destination: 4}}
  - {step: 4000, command: {user: eve, type: dance, deadline: 1, departure: 3, destination: 4}}
)",
                                      "t.yaml");
  const PlannerSettings s = shipped_settings();
  // 4000 (last event) + deliver 15,000 + go 6000 + dance: feedback timeout.
  EXPECT_EQ(task_file_step_cap(tf, shipped_library(), s), 4000 + 15000 + 6000 + s.feedback_timeout_steps);
}

}  // namespace
}  // namespace officebot::planner::test
