// Table 1 run through the planner without the simulator: the order of execution with sequence
// adjustment off and on, each worked out by hand from Eq. (3)-(5).
#include <gtest/gtest.h>

#include "support.hpp"

namespace officebot::planner::test {
namespace {

AbstractLog run_table1(bool adjustment) {
  PlannerSettings s = shipped_settings();
  s.adjustment = adjustment;
  Planner p(s, shipped_library(), kRooms);
  return run_abstract_episode(p, table1(), office());
}

// Shipped settings: unit U = 1000 steps, t_max = 5 U = 5000, O_max = max_queue = 10, w_time 1,
// w_order 0.1, w_position 0.3, slack threshold 500, gripper 1. The office() travel table; fetch
// and deliver 50 steps each; the robot starts in the corridor. A go-to-room to the room the robot
// is in is achieved at once. Time term 1 - t/5000 (t >= 0); order term 0.1 (1 - O/10).
//
// Without adjustment the planner takes the highest Eq. (3) priority whenever a task ends:
//   step 0 (corridor): P = T1 .89, T2 .88, T5 .85, T7 .83, T3 .67, T6 .64, T4 .46 -> T1 (1->2):
//     go 1 (100) fetch (150) go 2 (+200 = 350) deliver (400).
//   400 (room 2): t = 600 / 1600 / 2600 for deadlines 1/2/3: T2 .88+.09 = .97, T5 .94, T7 .92,
//     T3 .76, T6 .73, T4 .55 -> T2 (3->1): go 3 (+250 = 650) fetch 700, go 1 (+150 = 850), 900.
//   900 (room 1): t = 100 / 1100 / 2100: T5 .98+.07 = 1.05, T7 1.03, T3 .78+.09, T6 .84, T4 .66
//     -> T5 (1->4): already in 1, fetch 950, go 4 (+250 = 1200), 1250.
//   1250 (room 4): deadline-1 overdue (time 1): T7 1+.06 = 1.06, T3 .85+.09, T6 .92, T4 .73
//     -> T7 (4->1): fetch 1300, go 1 (+250 = 1550), 1600.
//   1600 (room 1): T3 .92+.09 = 1.01, T6 .92+.07 = .99, T4 .72+.08 -> T3 (2->3): go 2 (+200 =
//     1800) fetch 1850, go 3 (+250 = 2100), 2150.
//   2150 (room 3): T6 overdue 1+.08 = 1.08, T4 .83+.09 -> T6 (3->2): fetch 2200, go 2 (+250 =
//     2450), 2500.
//   2500 (room 2): T4 (3->1): go 3 (+250 = 2750) fetch 2800, go 1 (+150 = 2950), 3000.
TEST(AbstractEpisode, Table1WithoutAdjustmentRunsInPlainPriorityOrder) {
  const AbstractLog log = run_table1(false);
  ASSERT_TRUE(log.finished);
  EXPECT_EQ(log.completed, (std::vector<TaskId>{1, 2, 5, 7, 3, 6, 4}));
  EXPECT_EQ(log.started, log.completed);
  EXPECT_TRUE(log.failed.empty());
  EXPECT_EQ(log.steps, 3000);
  // The module sequence of the first two tasks, as the behaviour networks will receive it.
  const std::vector<std::string> head(log.activations.begin(), log.activations.begin() + 9);
  EXPECT_EQ(head, (std::vector<std::string>{"0 t1 go-to-room 1", "100 t1 find-objects fetch 1", "150 t1 go-to-room 2",
                                            "350 t1 find-objects deliver 2", "400 t2 go-to-room 3",
                                            "650 t2 find-objects fetch 3", "700 t2 go-to-room 1",
                                            "850 t2 find-objects deliver 1", "900 t5 find-objects fetch 1"}));
  EXPECT_TRUE(texts(log.records, RecordKind::Switch).empty());
}

// With adjustment, Eq. (4) adds 0.3 to tasks whose From(i) is the robot's room, and Eq. (5) may
// replace the next task by one that starts here (it never has to in this run: the bonus already
// puts a local task first whenever there is one, and at 150 / 1900 the only local candidates need
// the gripper, which holds the task in progress's object).
//   0 (corridor): no bonus, as above -> T1 (1->2), done at 400.
//   400 (room 2): T3 is the only task from room 2: .68+.08+.3 = 1.06 beats T2 .97 -> T3 (2->3):
//     fetch 450, go 3 (+250 = 700), 750.
//   750 (room 3): t = 250 / 1250 / 2250; from room 3: T2 .95+.09+.3 = 1.34, T6 1.11, T4 .93;
//     others T5 1.02, T7 1.00 -> T2 (3->1): fetch 800, go 1 (+150 = 950), 1000.
//   1000 (room 1): deadline-1 overdue: T5 1+.08+.3 = 1.38, T7 1.06, T6 .87, T4 .69 -> T5 (1->4):
//     fetch 1050, go 4 (+250 = 1300), 1350.
//   1350 (room 4): T7 1+.07+.3 = 1.37, T6 .87+.08, T4 .67+.09 -> T7 (4->1): fetch 1400, go 1
//     (+250 = 1650), 1700.
//   1700 (room 1): nothing starts here; T6 .94+.08 = 1.02, T4 .74+.09 -> T6 (3->2): go 3 (+150 =
//     1850) fetch 1900, go 2 (+250 = 2150), 2200.
//   2200 (room 2): T4 (3->1): go 3 (+250 = 2450) fetch 2500, go 1 (+150 = 2650), 2700.
// 2700 steps against 3000: 10 % fewer (the paper, in its simulator: 17.4 %).
TEST(AbstractEpisode, Table1WithAdjustmentStartsTasksWhereTheRobotIs) {
  const AbstractLog log = run_table1(true);
  ASSERT_TRUE(log.finished);
  EXPECT_EQ(log.completed, (std::vector<TaskId>{1, 3, 2, 5, 7, 6, 4}));
  EXPECT_EQ(log.started, log.completed);
  EXPECT_EQ(log.steps, 2700);
  EXPECT_TRUE(has_text(log.records, RecordKind::Note,
                       "Eq. (5): task 5 starts in room 1 but the gripper is full: continue task 1"));

  // The queue at the first choice after task 1 (step 400, room 2): t = 600 for deadline 1 and 1600
  // for deadline 2; O shifts by one now that task 1 has left (T2 is O = 1).
  //   T3: (1 - 1600/5000) + 0.1 (1 - 2/10) + 0.3 = 0.68 + 0.08 + 0.3 = 1.06
  //   T2: (1 - 600/5000) + 0.1 (1 - 1/10)     = 0.88 + 0.09       = 0.97
  //   T5: 0.88 + 0.1 (1 - 4/10) = 0.94;  T7: 0.88 + 0.04 = 0.92
  //   T6: 0.68 + 0.05 = 0.73;            T4: (1 - 2600/5000) + 0.07 = 0.55
  const TraceRecord* q400 = nullptr;
  for (const auto& r : log.records) {
    if (r.step == 400 && r.kind == RecordKind::Queue) q400 = &r;
  }
  ASSERT_NE(q400, nullptr);
  std::vector<TaskId> plan;
  for (const auto& r : q400->queue) plan.push_back(r.task);
  EXPECT_EQ(plan, (std::vector<TaskId>{3, 2, 5, 7, 6, 4}));
  EXPECT_NEAR(row(q400->queue, 3).priority.total(), 1.06, 1e-9);
  EXPECT_NEAR(row(q400->queue, 2).priority.total(), 0.97, 1e-9);
  EXPECT_NEAR(row(q400->queue, 5).priority.total(), 0.94, 1e-9);
  EXPECT_NEAR(row(q400->queue, 7).priority.total(), 0.92, 1e-9);
  EXPECT_NEAR(row(q400->queue, 6).priority.total(), 0.73, 1e-9);
  EXPECT_NEAR(row(q400->queue, 4).priority.total(), 0.55, 1e-9);
  EXPECT_EQ(row(q400->queue, 3).state, TaskState::Active);
}

TEST(AbstractEpisode, IsDeterministic) {
  const AbstractLog a = run_table1(true);
  const AbstractLog b = run_table1(true);
  ASSERT_EQ(a.records.size(), b.records.size());
  for (std::size_t i = 0; i < a.records.size(); ++i) EXPECT_EQ(a.records[i].text, b.records[i].text);
  EXPECT_EQ(a.activations, b.activations);
}

}  // namespace
}  // namespace officebot::planner::test

namespace officebot::planner::test {
namespace {

TaskFile two_tasks(int from1, int to1, int from2, int to2) {
  TaskFile f;
  f.tasks = {Command{1, "u", "deliver", 1, from1, to1}, Command{2, "u", "deliver", 1, from2, to2}};
  return f;
}

// By hand: corridor -> 1 costs 100, corridor -> 2 costs 300, 1 <-> 2 costs 50; fetch and deliver
// 10 each. T1 (1 -> 2) then T2 (2 -> 1): 100 + 10 + 50 + 10, then 0 + 10 + 50 + 10 = 240.
// T2 first: 300 + 10 + 50 + 10, then 70 = 440. So 240 with T1 first; swapping the tasks' rooms
// makes T2 first the best.
TEST(OptimalOrder, TwoTasksWorkedByHand) {
  AbstractWorld w;
  w.travel = {{0, 100, 300}, {100, 0, 50}, {300, 50, 0}};
  w.fetch_steps = 10;
  w.deliver_steps = 10;
  const OptimalOrder a = optimal_order(two_tasks(1, 2, 2, 1), w);
  EXPECT_EQ(a.steps, 240);
  EXPECT_EQ(a.order, (std::vector<TaskId>{1, 2}));
  EXPECT_EQ(a.orders_tried, 2);
  const OptimalOrder b = optimal_order(two_tasks(2, 1, 1, 2), w);
  EXPECT_EQ(b.steps, 240);
  EXPECT_EQ(b.order, (std::vector<TaskId>{2, 1}));
  // A room outside the table is refused.
  EXPECT_THROW((void)optimal_order(two_tasks(1, 3, 2, 1), w), std::invalid_argument);
}

// Table 1 in the abstract office: 7! orders; the best is no longer than either planner variant's
// episode (3,000 steps without adjustment, worked out above), and every task is in it once.
TEST(OptimalOrder, Table1IsNoLongerThanEitherPlannerOrder) {
  const OptimalOrder best = optimal_order(table1(), office());
  EXPECT_EQ(best.orders_tried, 5040);
  ASSERT_EQ(best.order.size(), 7u);
  std::vector<TaskId> sorted = best.order;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<TaskId>{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_LE(best.steps, run_table1(false).steps);
  EXPECT_LE(best.steps, run_table1(true).steps);
  // Seven deliveries cost at least 7 x (fetch 50 + deliver 50) plus one cross-room trip each.
  EXPECT_GE(best.steps, 7 * (50 + 50 + 150));
}

}  // namespace
}  // namespace officebot::planner::test
