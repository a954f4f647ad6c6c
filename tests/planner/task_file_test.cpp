// Task files: Table 1 as shipped, every event kind, and errors with their lines.
#include <gtest/gtest.h>

#include "support.hpp"

namespace officebot::planner::test {
namespace {

TEST(TaskFile, Table1IsThePapersSevenTasks) {
  const TaskFile tf = table1();
  EXPECT_EQ(tf.name, "table1");
  ASSERT_EQ(tf.tasks.size(), 7u);
  std::vector<long> deadline;
  std::vector<int> from, to;
  for (std::size_t i = 0; i < tf.tasks.size(); ++i) {
    EXPECT_EQ(tf.tasks[i].id, static_cast<TaskId>(i + 1));
    EXPECT_EQ(tf.tasks[i].type, "deliver");
    deadline.push_back(tf.tasks[i].deadline);
    from.push_back(tf.tasks[i].departure);
    to.push_back(tf.tasks[i].destination);
  }
  EXPECT_EQ(deadline, (std::vector<long>{1, 1, 2, 3, 1, 2, 1}));
  EXPECT_EQ(from, (std::vector<int>{1, 3, 2, 3, 1, 3, 4}));
  EXPECT_EQ(to, (std::vector<int>{2, 1, 3, 1, 4, 2, 1}));
  EXPECT_TRUE(tf.events.empty());
}

TEST(TaskFile, EveryEventKindReadsAndSortsByStep) {
  const TaskFile tf = TaskFile::parse(R"(format: officebot-tasks/1
tasks:
  - {deadline: 2, departure: 1, destination: 2}
events:
  - {step: 300, door: {room: 2, state: closed}}
  - {step: 100, object_moved: {from: 1, to: 0}}
  - {step: 200, command: {user: bob, deadline: 1, departure: 3, destination: 4}}
  - {step: 200, feedback: {user: bob, task: 2, x: wait, steps: 50}}
  - {step: 250, release: {user: bob, task: 2}}
  - step: 260
    teach: {user: bob, type: go, subtasks: [{name: go, modules: [{module: go-to-room, room: destination}]}]}
)",
                                      "all.yaml");
  ASSERT_EQ(tf.tasks.size(), 1u);
  EXPECT_EQ(tf.tasks[0].id, 1);
  EXPECT_EQ(tf.tasks[0].user, "user");
  ASSERT_EQ(tf.events.size(), 6u);
  EXPECT_EQ(tf.events[0].step, 100);
  EXPECT_EQ(std::get<ObjectMoved>(tf.events[0].event).to, 0);
  const Command& c = std::get<NewCommand>(tf.events[1].event).command;
  EXPECT_EQ(c.id, 2);
  EXPECT_EQ(c.user, "bob");
  const UserFeedback& fb = std::get<UserFeedback>(tf.events[2].event);
  EXPECT_EQ(fb.x, Feedback::Wait);
  EXPECT_EQ(fb.steps, 50);
  EXPECT_EQ(std::get<Release>(tf.events[3].event).task, 2);
  EXPECT_EQ(std::get<LibraryEdit>(tf.events[4].event).definition.name, "go");
  EXPECT_FALSE(std::get<DoorChange>(tf.events[5].event).open);
  // The planner sees users' events, not the world's.
  EXPECT_FALSE(to_planner_event(tf.events[0].event).has_value());
  EXPECT_TRUE(to_planner_event(tf.events[1].event).has_value());
  const auto tl = tf.timeline();
  ASSERT_EQ(tl.size(), 7u);
  EXPECT_EQ(std::get<NewCommand>(tl[0].event).command.id, 1);
}

TEST(TaskFile, ErrorsNameTheirLines) {
  auto error = [](const std::string& body) -> std::pair<int, std::string> {
    try {
      (void)TaskFile::parse("format: officebot-tasks/1\n" + body, "t.yaml");
    } catch (const LoadError& e) {
      return {e.mark().line, e.message()};
    }
    return {0, "no error"};
  };
  EXPECT_EQ(error("tasks:\n  - {deadline: 1, departure: 1, destination: 2, colour: red}\n"),
            std::make_pair(3, std::string("unknown key 'colour' (expected one of: id, user, type, deadline, departure, "
                                          "destination)")));
  EXPECT_EQ(error("tasks:\n  - {departure: 1, destination: 2}\n"),
            std::make_pair(3, std::string("missing required key 'deadline'")));
  EXPECT_EQ(error("tasks:\n  - {deadline: soon, departure: 1, destination: 2}\n"),
            std::make_pair(3, std::string("expected an integer for deadline, got 'soon'")));
  EXPECT_EQ(error("events:\n  - {step: 5, feedback: {task: 1, x: urgent}}\n"),
            std::make_pair(3, std::string("unknown feedback 'urgent' (expected wait, critical or minor)")));
  EXPECT_EQ(error("events:\n  - {step: 5, door: {room: 1, state: ajar}}\n"),
            std::make_pair(3, std::string("door state must be open or closed, got 'ajar'")));
  EXPECT_EQ(
      error("events:\n  - {step: 5}\n"),
      std::make_pair(3, std::string("an event needs one of: door, object_moved, command, feedback, release, teach")));
  EXPECT_EQ(error("tasks:\n  - {id: 1, deadline: 1, departure: 1, destination: 2}\n"
                  "  - {id: 1, deadline: 1, departure: 2, destination: 3}\n"),
            std::make_pair(4, std::string("task id 1 is used twice")));
  EXPECT_EQ(error("events:\n  - {step: 5, teach: {type: t, subtasks: [{name: s, modules: [{module: fly, room: "
                  "departure}]}]}}\n")
                .second,
            "unknown module 'fly' (the planner schedules: go-to-room, find-objects)");
}

}  // namespace
}  // namespace officebot::planner::test
