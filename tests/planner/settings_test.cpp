// Planner settings: the shipped file holds the documented defaults; errors name their lines.
#include <gtest/gtest.h>

#include "support.hpp"

namespace officebot::planner::test {
namespace {

TEST(Settings, ShippedFileHoldsTheDefaults) {
  const PlannerSettings f = shipped_settings();
  const PlannerSettings d;
  EXPECT_EQ(f.adjustment, d.adjustment);
  EXPECT_EQ(f.deadline_unit_steps, 1000);
  EXPECT_EQ(f.deadline_unit_steps, d.deadline_unit_steps);
  EXPECT_EQ(f.max_deadline, d.max_deadline);
  EXPECT_EQ(f.max_queue, d.max_queue);
  EXPECT_DOUBLE_EQ(f.w_time, d.w_time);
  EXPECT_DOUBLE_EQ(f.w_order, d.w_order);
  EXPECT_DOUBLE_EQ(f.w_position, d.w_position);
  EXPECT_DOUBLE_EQ(f.f_critical, d.f_critical);
  EXPECT_DOUBLE_EQ(f.f_minor, d.f_minor);
  EXPECT_EQ(f.wait_steps, d.wait_steps);
  EXPECT_EQ(f.feedback_timeout_steps, d.feedback_timeout_steps);
  EXPECT_EQ(f.switch_slack_steps, d.switch_slack_steps);
  EXPECT_EQ(f.carry_capacity, d.carry_capacity);
  EXPECT_EQ(f.retry_delay_steps, d.retry_delay_steps);
  EXPECT_EQ(f.max_attempts, d.max_attempts);
  EXPECT_EQ(f.go_to_room_budget_steps, d.go_to_room_budget_steps);
  EXPECT_EQ(f.find_objects_budget_steps, d.find_objects_budget_steps);
}

TEST(Settings, AbsentKeysKeepDefaultsAndBaselineSwitchReads) {
  const PlannerSettings s =
      PlannerSettings::parse("format: officebot-planner/1\nadjustment: false\npriority: {w_position: 0.5}\n", "s.yaml");
  EXPECT_FALSE(s.adjustment);
  EXPECT_DOUBLE_EQ(s.w_position, 0.5);
  EXPECT_DOUBLE_EQ(s.w_time, 1.0);
}

TEST(Settings, ErrorsNameTheirLines) {
  auto error = [](const std::string& text) -> std::pair<int, std::string> {
    try {
      (void)PlannerSettings::parse(text, "s.yaml");
    } catch (const LoadError& e) {
      return {e.mark().line, e.message()};
    }
    return {0, "no error"};
  };
  EXPECT_EQ(error("format: officebot-planner/1\nadjustment: true\nmax_queue: 0\n"),
            std::make_pair(3, std::string("'max_queue' = 0 is out of range: expected an integer in [1, 10000]")));
  EXPECT_EQ(error("format: officebot-planner/1\nfeedback:\n  minor: 0.5\n"),
            std::make_pair(3, std::string("'minor' = 0.5 is out of range: expected a number in [-1e+06, 0]")));
  EXPECT_EQ(error("format: officebot-planner/1\nbudgets: {go-to-room: 10, dance: 3}\n").first, 2);
  EXPECT_EQ(error("format: officebot-planner/1\nadjustmnet: false\n"),
            std::make_pair(2, std::string("unknown key 'adjustmnet' (expected one of: format, description, adjustment, "
                                          "deadline_unit_steps, max_deadline, max_queue, priority, feedback, "
                                          "switch_slack_steps, carry_capacity, exceptions, budgets)")));
}

}  // namespace
}  // namespace officebot::planner::test
