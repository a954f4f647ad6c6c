// The planner's check event: feedback, library changes, refusals, exceptions and Eq. (5) switches,
// each against an order or a message worked out by hand.
#include <gtest/gtest.h>

#include "support.hpp"

namespace officebot::planner::test {
namespace {

AbstractLog run(const TaskFile& tf, PlannerSettings s, AbstractWorld w = office()) {
  Planner p(s, shipped_library(), kRooms);
  return run_abstract_episode(p, tf, w);
}

PlannerSettings without_adjustment() {
  PlannerSettings s = shipped_settings();
  s.adjustment = false;
  return s;
}

Command deliver(TaskId id, long deadline, int from, int to, std::string type = "deliver") {
  Command c;
  c.id = id;
  c.user = "u" + std::to_string(id);
  c.type = std::move(type);
  c.deadline = deadline;
  c.departure = from;
  c.destination = to;
  return c;
}

// --- user feedback ---------------------------------------------------------------------------------

// Baseline (adjustment off): 1 2 5 7 3 6 4 (abstract_episode_test.cpp). Critical on task 4 at step
// 50, while task 1 is on its way to room 1: task 4 gets f = +10 and pre-empts task 1 at task 1's
// next check event, its arrival in room 1 at step 100 (task 1 has no check point yet: it resumes
// from its start). T4 (3->1): go 3 (+150 = 250), fetch 300, go 1 (+150 = 450), 500.
//   500 (room 1): deadline-1 tasks t = 500, time .9: T1 .9+.09 (O=1) beats T2 .98, T5 .96, T7 .94
//     -> T1: in room 1, fetch 550, go 2 (+200 = 750), 800.
//   800 (room 2): T2 .96+.09 -> go 3 (+250 = 1050), fetch 1100, go 1 (+150 = 1250), 1300.
//   1300 (room 1): deadline 1 overdue: T5 1+.08 = 1.08 > T7 1.06 > T3 .86+.09 -> T5: fetch 1350,
//     go 4 (+250 = 1600), 1650.
//   1650 (room 4): T7 1.07 > T3 .93+.09 > T6 .93+.08 -> T7: fetch 1700, go 1 (+250 = 1950), 2000.
//   2000: T3 1.09 > T6 1.08 -> T3: go 2 (+200 = 2200), fetch 2250, go 3 (+250 = 2500), 2550.
//   2550 (room 3): T6: fetch 2600, go 2 (+250 = 2850), 2900.
TEST(Feedback, CriticalPreemptsAtTheNextCheckEvent) {
  TaskFile tf = table1();
  tf.events.push_back({50, UserFeedback{"user", Feedback::Critical, 4, 0}});
  const AbstractLog log = run(tf, without_adjustment());
  EXPECT_EQ(log.completed, (std::vector<TaskId>{4, 1, 2, 5, 7, 3, 6}));
  EXPECT_EQ(log.steps, 2900);
  EXPECT_TRUE(has_text(log.records, RecordKind::Switch,
                       "task 4 (critical) pre-empts task 1 at its check event; task 1 resumes later from its start "
                       "(no check point yet)"));
  EXPECT_EQ(log.activations[1], "100 t4 go-to-room 3");
}

// Wait on task 2 at step 0 for 2000 steps (adjustment off): task 2 is skipped until step 2000.
//   0: T1 (done 400, as in the baseline).
//   400 (room 2): T5 .88+.06 = .94 > T7 .92 > T3 .76 -> T5 (1->4): go 1 (+200 = 600), fetch 650,
//     go 4 (+250 = 900), 950.
//   950 (room 4): t = 50 / 1050 / 2050: T7 .99+.05 = 1.04 > T3 .79+.08 -> T7: fetch 1000, go 1
//     (+250 = 1250), 1300.
//   1300 (room 1): T3 .86+.08 = .94 > T6 .86+.05 > T4 .66+.07 -> T3: go 2 (+200 = 1500), fetch
//     1550, go 3 (+250 = 1800), 1850.
//   1850 (room 3): T6 .97+.07 = 1.04 > T4 .77+.08 -> T6: fetch 1900, go 2 (+250 = 2150), 2200
//     (task 2's hold ends at 2000, while task 6 is on its way: no change).
//   2200 (room 2): T2 overdue 1+.09 > T4 .84+.08 -> T2: go 3 (+250 = 2450), fetch 2500, go 1
//     (+150 = 2650), 2700.
//   2700 (room 1): T4: go 3 (+150 = 2850), fetch 2900, go 1 (+150 = 3050), 3100.
TEST(Feedback, WaitHoldsTheTaskForItsSteps) {
  TaskFile tf = table1();
  tf.events.push_back({0, UserFeedback{"user", Feedback::Wait, 2, 2000}});
  const AbstractLog log = run(tf, without_adjustment());
  EXPECT_EQ(log.completed, (std::vector<TaskId>{1, 5, 7, 3, 6, 2, 4}));
  EXPECT_EQ(log.steps, 3100);
  EXPECT_TRUE(has_text(log.records, RecordKind::Feedback, "task 2: wait from user: held until step 2000"));
  EXPECT_TRUE(has_text(log.records, RecordKind::Feedback, "task 2: wait over; back in the queue"));
}

// Minor on task 1 at step 0 (adjustment off): f = -0.5 puts it below every other task.
//   0: T1 .89-.5 = .39 < T2 .88 -> T2 (3->1): go 3 (100), fetch 150, go 1 (+150 = 300), 350.
//   350 (room 1): T5 .87+.06 = .93 > T7 .91 > T3 .75 > T6 .72 > T4 .54 > T1 .46 -> T5: fetch
//     400, go 4 (+250 = 650), 700.
//   700 (room 4): T7 .94+.05 = .99 -> fetch 750, go 1 (+250 = 1000), 1050.
//   1050 (room 1): T3 .81+.08 = .89 > T6 .87 > T4 .68 > T1 1.09-.5 = .59 -> T3: go 2 (+200 =
//     1250), fetch 1300, go 3 (+250 = 1550), 1600.
//   1600 (room 3): T6 .92+.07 = .99 > T4 .80 > T1 .59 -> T6: fetch 1650, go 2 (+250 = 1900), 1950.
//   1950 (room 2): T4 .79+.08 = .87 > T1 .59 -> T4: go 3 (+250 = 2200), fetch 2250, go 1 (+150 =
//     2400), 2450.
//   2450 (room 1): T1: fetch 2500, go 2 (+200 = 2700), 2750.
TEST(Feedback, MinorLowersThePriority) {
  TaskFile tf = table1();
  tf.events.push_back({0, UserFeedback{"user", Feedback::Minor, 1, 0}});
  const AbstractLog log = run(tf, without_adjustment());
  EXPECT_EQ(log.completed, (std::vector<TaskId>{2, 5, 7, 3, 6, 4, 1}));
  EXPECT_EQ(log.steps, 2750);
  EXPECT_TRUE(has_text(log.records, RecordKind::Feedback, "task 1: minor from user: f(S) = -0.5000"));
}

// A Wait on the task in progress suspends it at once; a release puts it back; it resumes from its
// check point (here: none, so from its start) once the task taken meanwhile is done.
TEST(Feedback, WaitOnTheActiveTaskSuspendsItUntilReleased) {
  Planner p(shipped_settings(), shipped_library(), kRooms);
  PlannerDecision d = p.check({0, 1, {NewCommand{deliver(1, 1, 1, 2)}, NewCommand{deliver(2, 2, 3, 4)}}});
  ASSERT_EQ(d.active_task, 1);
  EXPECT_EQ(d.module, (ModuleActivation{Module::FindObjects, 1, FindMode::Fetch}));
  d = p.check({10, 1, {UserFeedback{"u1", Feedback::Wait, 1, 0}}});
  EXPECT_EQ(d.active_task, 2);
  EXPECT_TRUE(d.module_changed);
  EXPECT_EQ(d.module, (ModuleActivation{Module::GoToRoom, 3, FindMode::Fetch}));
  EXPECT_TRUE(has_text(d.records, RecordKind::Feedback, "task 1: wait from u1: held until released"));
  EXPECT_EQ(p.queue().find(1)->state, TaskState::Held);
  d = p.check({20, 0, {Release{"u1", 1}}});
  EXPECT_EQ(p.queue().find(1)->state, TaskState::Queued);
  EXPECT_EQ(d.active_task, 2);
  EXPECT_FALSE(d.module_changed);
  // Task 2 runs to its end: arrive 3, fetch, arrive 4, deliver.
  p.check({30, 3, {SubGoalAchieved{}}});
  p.check({40, 3, {SubGoalAchieved{}}});
  p.check({50, 4, {SubGoalAchieved{}}});
  d = p.check({60, 4, {SubGoalAchieved{}}});
  EXPECT_EQ(p.completed(), (std::vector<TaskId>{2}));
  EXPECT_EQ(d.active_task, 1);
  EXPECT_EQ(d.module, (ModuleActivation{Module::GoToRoom, 1, FindMode::Fetch}));
}

// --- the library ------------------------------------------------------------------------------------

// A user replaces "deliver" by fetch + bring + "report" (go back to the departure). Task 1,
// queued before the change, keeps two sub-tasks; task 2, given after it, has three.
TEST(Library, AChangeTakesEffectForTheNextCommand) {
  const TaskFile tf = TaskFile::parse(R"(format: officebot-tasks/1
tasks:
  - {id: 1, deadline: 3, departure: 1, destination: 2}
events:
  - step: 10
    teach:
      user: boss
      type: deliver
      subtasks:
        - use: fetch
        - use: bring
        - name: report
          modules: [{module: go-to-room, room: departure}]
  - {step: 10, command: {id: 2, deadline: 3, departure: 3, destination: 4}}
)",
                                      "teach.yaml");
  Planner p(shipped_settings(), shipped_library(), kRooms);
  const AbstractLog log = run_abstract_episode(p, tf, office());
  EXPECT_TRUE(has_text(log.records, RecordKind::Library,
                       "library version 2: boss replaced command type 'deliver' (commands already queued keep their "
                       "sequence)"));
  EXPECT_TRUE(has_text(log.records, RecordKind::Accepted,
                       "task 2 accepted: deliver from room 3 to room 4 for user, due at step 3010, library version 2, "
                       "sequence fetch[go-to-room 3, find-objects fetch 3] bring[go-to-room 4, find-objects deliver 4] "
                       "report[go-to-room 3]"));
  // Task 1 (1->2): go 1 (100) fetch 150 go 2 (350) deliver 400 and ends; task 2: go 3 (+250 = 650)
  // fetch 700 go 4 (+200 = 900) deliver 950, then its new sub-task: go 3 (+200 = 1150).
  EXPECT_EQ(log.activations, (std::vector<std::string>{
                                 "0 t1 go-to-room 1", "100 t1 find-objects fetch 1", "150 t1 go-to-room 2",
                                 "350 t1 find-objects deliver 2", "400 t2 go-to-room 3", "650 t2 find-objects fetch 3",
                                 "700 t2 go-to-room 4", "900 t2 find-objects deliver 4", "950 t2 go-to-room 3"}));
  EXPECT_EQ(log.steps, 1150);
}

// A command of a type the library lacks: a feedback request, no module toward it; the user's
// sequence arriving in time queues it; without one it is refused at the timeout.
TEST(Library, UnknownTypeRequestsFeedbackAndWaits) {
  const std::string head = R"(format: officebot-tasks/1
tasks:
  - {id: 1, deadline: 3, departure: 1, destination: 2}
  - {id: 2, user: ann, type: water-plants, deadline: 3, departure: 3, destination: 4}
)";
  PlannerSettings s = shipped_settings();
  {
    Planner p(s, shipped_library(), kRooms);
    const AbstractLog log = run_abstract_episode(p, TaskFile::parse(head, "unknown.yaml"), office());
    EXPECT_TRUE(has_text(log.records, RecordKind::FeedbackRequest,
                         "task 2: command type 'water-plants' is not in the library (version 1); feedback requested "
                         "from ann; refused at step 1000 without it"));
    for (const auto& a : log.activations) EXPECT_EQ(a.find(" t2 "), std::string::npos) << a;
    EXPECT_TRUE(has_text(log.records, RecordKind::Refused,
                         "task 2 refused: no sequence for command type 'water-plants' after 1000 steps waiting for "
                         "feedback"));
    ASSERT_EQ(p.refused().size(), 1u);
    EXPECT_EQ(p.refused()[0].first.type, "water-plants");
    EXPECT_EQ(log.steps, 1000);
    EXPECT_EQ(log.completed, (std::vector<TaskId>{1}));
  }
  {
    // Taught at step 200: go to the departure, then the destination (no object).
    Planner p(s, shipped_library(), kRooms);
    const AbstractLog log = run_abstract_episode(p,
                                                 TaskFile::parse(head + R"(events:
  - step: 200
    teach:
      user: ann
      type: water-plants
      subtasks:
        - name: water
          modules: [{module: go-to-room, room: departure}, {module: go-to-room, room: destination}]
)",
                                                                 "taught.yaml"),
                                                 office());
    // Task 1 ends at 400 in room 2; task 2: go 3 (+250 = 650), go 4 (+200 = 850).
    EXPECT_EQ(log.completed, (std::vector<TaskId>{1, 2}));
    EXPECT_EQ(log.activations.back(), "650 t2 go-to-room 4");
    EXPECT_EQ(log.steps, 850);
    EXPECT_TRUE(p.refused().empty());
  }
}

// --- refusals ----------------------------------------------------------------------------------------

TEST(Refusal, EachBadCommandIsRefusedWithItsReason) {
  PlannerSettings s = shipped_settings();
  s.max_queue = 7;
  Planner p(s, shipped_library(), kRooms);
  CheckInput in{0, 0, {}};
  for (const auto& c : table1().tasks) in.events.push_back(NewCommand{c});
  in.events.push_back(NewCommand{deliver(8, 1, 2, 4)});
  PlannerDecision d = p.check(in);
  EXPECT_TRUE(has_text(d.records, RecordKind::Refused,
                       "task 8 refused: the queue is full (max_queue 7); the queue is unchanged"));
  EXPECT_EQ(p.queue().size(), 7u);

  Planner q(shipped_settings(), shipped_library(), kRooms);
  d = q.check({0,
               0,
               {NewCommand{deliver(1, 1, 9, 2)}, NewCommand{deliver(2, 1, 2, 2)}, NewCommand{deliver(3, -1, 1, 2)},
                NewCommand{deliver(4, 1, 1, 2)}, NewCommand{deliver(4, 2, 3, 4)}}});
  const std::vector<std::string> want{"task 1 refused: unknown room 9 (valid rooms: 1, 2, 3, 4)",
                                      "task 2 refused: departure equals destination (room 2)",
                                      "task 3 refused: negative deadline -1",
                                      "task 4 refused: id 4 was already given in this episode"};
  EXPECT_EQ(texts(d.records, RecordKind::Refused), want);
  EXPECT_EQ(q.queue().size(), 1u);
  ASSERT_EQ(q.refused().size(), 4u);
  EXPECT_EQ(q.refused()[2].first.deadline, -1);  // the refused command is kept whole
  EXPECT_EQ(d.active_task, 4);
}

// --- exceptions --------------------------------------------------------------------------------------

// Door 1 closed until step 400. Task 1 (1->2, O = 1) goes first: the robot sees the door black at
// the halfway step 50; task 1 is deferred to 350 and room 1 avoided as long; task 2 (3->4) goes
// meanwhile: go 3 (+100 = 150), fetch 200, go 4 (+200 = 400), 450. Task 1 again from room 4:
// halfway at 575 the door is open: arrive 700, fetch 750, go 2 (+200 = 950), 1000.
TEST(Exception, ClosedDoorReordersAndRetriesLater) {
  TaskFile tf;
  tf.tasks = {deliver(1, 3, 1, 2), deliver(2, 3, 3, 4)};
  tf.events = {{0, DoorChange{1, false}}, {400, DoorChange{1, true}}};
  const AbstractLog log = run(tf, shipped_settings());
  EXPECT_TRUE(has_text(log.records, RecordKind::Exception,
                       "task 1: door of room 1 closed; retried from step 350 (attempt 1 of 3)"));
  EXPECT_EQ(log.started, (std::vector<TaskId>{1, 2}));
  EXPECT_EQ(log.completed, (std::vector<TaskId>{2, 1}));
  EXPECT_EQ(log.activations[1], "50 t2 go-to-room 3");
  EXPECT_EQ(log.activations[5], "450 t1 go-to-room 1");
  EXPECT_EQ(log.steps, 1000);
}

// Door 1 never opens: attempts at steps 0, 350 and 700 each meet it at the halfway step (50, 400,
// 750); the third is the last.
TEST(Exception, ClosedDoorFailsTheTaskAfterItsAttempts) {
  TaskFile tf;
  tf.tasks = {deliver(1, 3, 1, 2)};
  tf.events = {{0, DoorChange{1, false}}};
  const AbstractLog log = run(tf, shipped_settings());
  EXPECT_EQ(log.failed, (std::vector<TaskId>{1}));
  EXPECT_TRUE(has_text(log.records, RecordKind::Exception,
                       "task 1: door of room 1 closed; retried from step 700 (attempt 2 of 3)"));
  EXPECT_TRUE(has_text(log.records, RecordKind::Failed, "task 1 failed: door of room 1 closed (attempt 3 of 3)"));
  EXPECT_EQ(log.steps, 750);
}

// The object was moved away from room 1: find-objects never succeeds and the planner's budget
// (200 steps here) ends it at 300, 800 (retry at 600) and 1300 (retry at 1100).
TEST(Exception, ObjectNotFoundWithinTheBudget) {
  TaskFile tf;
  tf.tasks = {deliver(1, 3, 1, 2)};
  tf.events = {{0, ObjectMoved{1, 3}}};
  PlannerSettings s = shipped_settings();
  s.find_objects_budget_steps = 200;
  const AbstractLog log = run(tf, s);
  EXPECT_TRUE(has_text(log.records, RecordKind::Exception,
                       "task 1: object not found in room 1 within 200 steps; retried from step 600 (attempt 1 of 3)"));
  EXPECT_TRUE(has_text(log.records, RecordKind::Failed,
                       "task 1 failed: object not found in room 1 within 200 steps (attempt 3 of 3)"));
  EXPECT_EQ(log.steps, 1300);
}

TEST(Exception, SubGoalTimeout) {
  PlannerSettings s = shipped_settings();
  s.go_to_room_budget_steps = 100;
  s.max_attempts = 1;
  Planner p(s, shipped_library(), kRooms);
  p.check({0, 0, {NewCommand{deliver(1, 3, 1, 2)}}});
  EXPECT_TRUE(p.check({99, 0, {}}).records.empty());
  const PlannerDecision d = p.check({100, 0, {}});
  EXPECT_TRUE(has_text(d.records, RecordKind::Failed,
                       "task 1 failed: go-to-room 1: sub-goal not reached within 100 steps (attempt 1 of 1)"));
  EXPECT_TRUE(d.module_changed);
  EXPECT_FALSE(d.module.has_value());
  EXPECT_TRUE(p.finished());
}

// --- Eq. (5) -------------------------------------------------------------------------------------

// Task 1 (1->2, deadline 3) is on its way to room 1 when the robot passes through room 3, where
// task 2 (3->4) starts. Task 1's slack 3000 - 40 = 2960 > 500: switch. With a threshold of 3000 it
// continues; without adjustment nothing is considered.
TEST(Eq5, SwitchesToATaskStartingWhereTheRobotIsWhenThereIsSlack) {
  const CheckInput start{0, 0, {NewCommand{deliver(1, 3, 1, 2)}, NewCommand{deliver(2, 5, 3, 4)}}};
  const CheckInput pass{40, 3, {}};
  {
    Planner p(shipped_settings(), shipped_library(), kRooms);
    EXPECT_EQ(p.check(start).module, (ModuleActivation{Module::GoToRoom, 1, FindMode::Fetch}));
    const PlannerDecision d = p.check(pass);
    EXPECT_EQ(d.active_task, 2);
    EXPECT_TRUE(d.module_changed);
    EXPECT_EQ(d.module, (ModuleActivation{Module::FindObjects, 3, FindMode::Fetch}));
    EXPECT_TRUE(has_text(d.records, RecordKind::Switch,
                         "Eq. (5): task 2 starts in room 3 and task 1 has slack 2960 > 500: switch; task 1 resumes "
                         "later from its start (no check point yet)"));
  }
  {
    PlannerSettings s = shipped_settings();
    s.switch_slack_steps = 3000;
    Planner p(s, shipped_library(), kRooms);
    p.check(start);
    const PlannerDecision d = p.check(pass);
    EXPECT_EQ(d.active_task, 1);
    EXPECT_FALSE(d.module_changed);
    EXPECT_TRUE(has_text(d.records, RecordKind::Note,
                         "Eq. (5): task 2 starts in room 3 and task 1 has slack 2960 <= 3000: continue task 1"));
  }
  {
    Planner p(without_adjustment(), shipped_library(), kRooms);
    p.check(start);
    const PlannerDecision d = p.check(pass);
    EXPECT_EQ(d.active_task, 1);
    EXPECT_TRUE(texts(d.records, RecordKind::Note).empty());
  }
}

// With a gripper for two objects, a task interrupted after its fetch resumes at its check point:
// the next module is go-to-room of its destination, not the fetch again.
TEST(Eq5, InterruptedTaskResumesFromItsCheckPoint) {
  PlannerSettings s = shipped_settings();
  s.carry_capacity = 2;
  Planner p(s, shipped_library(), kRooms);
  p.check({0, 1, {NewCommand{deliver(1, 3, 1, 2)}, NewCommand{deliver(2, 5, 3, 4)}}});  // t1: fetch 1
  PlannerDecision d = p.check({50, 1, {SubGoalAchieved{}}});
  EXPECT_EQ(d.module, (ModuleActivation{Module::GoToRoom, 2, FindMode::Fetch}));
  d = p.check({90, 3, {}});  // passes through room 3
  EXPECT_EQ(d.active_task, 2);
  EXPECT_TRUE(has_text(d.records, RecordKind::Switch,
                       "Eq. (5): task 2 starts in room 3 and task 1 has slack 2910 > 500: switch; task 1 resumes "
                       "later from its check point (sub-task 1 'fetch' done)"));
  EXPECT_TRUE(p.queue().find(1)->carrying);
  p.check({140, 3, {SubGoalAchieved{}}});      // t2 fetched
  p.check({340, 4, {SubGoalAchieved{}}});      // t2 in room 4
  d = p.check({390, 4, {SubGoalAchieved{}}});  // t2 delivered
  EXPECT_EQ(p.completed(), (std::vector<TaskId>{2}));
  EXPECT_EQ(d.active_task, 1);
  EXPECT_EQ(d.module, (ModuleActivation{Module::GoToRoom, 2, FindMode::Fetch}));
}

}  // namespace
}  // namespace officebot::planner::test
