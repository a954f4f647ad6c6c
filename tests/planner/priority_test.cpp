// Eq. (3)-(4): priorities of Table 1's seven tasks against values worked out by hand.
#include "officebot/planner/priority.hpp"

#include <gtest/gtest.h>

#include "support.hpp"

namespace officebot::planner::test {
namespace {

std::vector<QueueRow> table1_rows_after(long step, int room) {
  Planner p(shipped_settings(), shipped_library(), kRooms);
  CheckInput in{0, room, {}};
  for (const auto& c : table1().tasks) in.events.push_back(NewCommand{c});
  p.check(in);
  if (step > 0) p.check({step, room, {}});
  return p.rows();
}

// Step 0, robot in room 1, shipped settings (t_max = 5 * 1000 = 5000, O_max = 10, w_time 1,
// w_order 0.1, w_position 0.3, f = 0):
//   T1: 1 - 1000/5000 = 0.8;  0.1 (1 - 1/10) = 0.09;  From 1 = room 1: + 0.3  -> 1.19
//   T2: 0.8 + 0.1 (1 - 2/10) = 0.8 + 0.08                                   -> 0.88
//   T3: 1 - 2000/5000 = 0.6;  + 0.07                                        -> 0.67
//   T4: 1 - 3000/5000 = 0.4;  + 0.06                                        -> 0.46
//   T5: 0.8 + 0.05 + 0.3 (From 1)                                           -> 1.15
//   T6: 0.6 + 0.04                                                          -> 0.64
//   T7: 0.8 + 0.03                                                          -> 0.83
TEST(Priority, Table1AtTheStartFromRoom1) {
  const auto rows = table1_rows_after(0, 1);
  ASSERT_EQ(rows.size(), 7u);
  const double want[] = {1.19, 0.88, 0.67, 0.46, 1.15, 0.64, 0.83};
  for (TaskId id = 1; id <= 7; ++id) EXPECT_NEAR(row(rows, id).priority.total(), want[id - 1], 1e-9) << "task " << id;
  EXPECT_NEAR(row(rows, 1).priority.time, 0.8, 1e-9);
  EXPECT_NEAR(row(rows, 1).priority.order, 0.09, 1e-9);
  EXPECT_NEAR(row(rows, 1).priority.position, 0.3, 1e-9);
  EXPECT_NEAR(row(rows, 4).priority.time, 0.4, 1e-9);
  EXPECT_NEAR(row(rows, 7).priority.order, 0.03, 1e-9);
  // Plan order: highest first.
  std::vector<TaskId> plan;
  for (const auto& r : rows) plan.push_back(r.task);
  EXPECT_EQ(plan, (std::vector<TaskId>{1, 5, 2, 7, 3, 6, 4}));
}

// Step 1200, robot in room 3 (task 2, from room 3, was taken at step 0 and is fetching, so no
// task has left the queue and the orders are unchanged). t_i = deadline step - 1200:
//   deadline 1: t = -200 -> counts as 0: time 1.0;  deadline 2: t = 800: 1 - 800/5000 = 0.84;
//   deadline 3: t = 1800: 1 - 1800/5000 = 0.64.  From room 3: T2, T4, T6 get + 0.3.
//   T1 1.0 + 0.09 = 1.09;  T2 1.0 + 0.08 + 0.3 = 1.38;  T3 0.84 + 0.07 = 0.91;
//   T4 0.64 + 0.06 + 0.3 = 1.00;  T5 1.0 + 0.05 = 1.05;  T6 0.84 + 0.04 + 0.3 = 1.18;
//   T7 1.0 + 0.03 = 1.03.
TEST(Priority, Table1RemainingTimeShrinksAsTheEpisodeRuns) {
  const auto rows = table1_rows_after(1200, 3);
  const double want[] = {1.09, 1.38, 0.91, 1.00, 1.05, 1.18, 1.03};
  for (TaskId id = 1; id <= 7; ++id) EXPECT_NEAR(row(rows, id).priority.total(), want[id - 1], 1e-9) << "task " << id;
  EXPECT_EQ(row(rows, 1).remaining, -200);
  EXPECT_EQ(row(rows, 4).remaining, 1800);
  EXPECT_EQ(row(rows, 2).state, TaskState::Active);
}

TEST(Priority, TermsClampAndSwitchOff) {
  PlannerSettings s;  // defaults: t_max 5000, O_max 10
  // Due beyond t_max: time term 0; the last possible order: order term 0.
  Priority p = priority(s, 7000, 10, false, 0);
  EXPECT_NEAR(p.time, 0.0, 1e-12);
  EXPECT_NEAR(p.order, 0.0, 1e-12);
  // Minor: f(S) = -0.5 is added as it is: 1 - 2500/5000 = 0.5; 0.1 (1 - 3/10) = 0.07.
  p = priority(s, 2500, 3, true, s.f_minor);
  EXPECT_NEAR(p.total(), 0.5 + 0.07 + 0.3 - 0.5, 1e-12);
  // Without adjustment the robot's position does not count.
  s.adjustment = false;
  EXPECT_NEAR(priority(s, 2500, 3, true, 0).position, 0.0, 1e-12);
  EXPECT_NEAR(priority(s, 2500, 3, true, 0).total(), 0.57, 1e-12);
}

}  // namespace
}  // namespace officebot::planner::test
