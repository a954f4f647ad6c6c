#include "officebot/planner/settings.hpp"

#include <limits>

#include "officebot/core/yaml.hpp"
#include "parse.hpp"

namespace officebot::planner {
namespace {

constexpr long kBig = std::numeric_limits<int>::max();

PlannerSettings from(const YamlDoc& doc) {
  doc.expect_format("officebot-planner", 1);
  const YAML::Node& root = doc.root();
  doc.expect_map(root, {"format", "description", "adjustment", "deadline_unit_steps", "max_deadline", "max_queue",
                        "priority", "feedback", "switch_slack_steps", "carry_capacity", "exceptions", "budgets"});
  PlannerSettings s;
  using detail::integer_in_or;
  s.adjustment = doc.boolean_or(root, "adjustment", s.adjustment);
  s.deadline_unit_steps = integer_in_or(doc, root, "deadline_unit_steps", 1, kBig, s.deadline_unit_steps);
  s.max_deadline = integer_in_or(doc, root, "max_deadline", 1, kBig, s.max_deadline);
  s.max_queue = static_cast<int>(integer_in_or(doc, root, "max_queue", 1, 10000, s.max_queue));
  s.switch_slack_steps = integer_in_or(doc, root, "switch_slack_steps", 0, kBig, s.switch_slack_steps);
  s.carry_capacity = static_cast<int>(integer_in_or(doc, root, "carry_capacity", 1, 100, s.carry_capacity));

  if (const YAML::Node p = root["priority"]; p.IsDefined()) {
    doc.expect_map(p, {"w_time", "w_order", "w_position"});
    s.w_time = doc.number_in_or(p, "w_time", 0, 1e6, s.w_time);
    s.w_order = doc.number_in_or(p, "w_order", 0, 1e6, s.w_order);
    s.w_position = doc.number_in_or(p, "w_position", 0, 1e6, s.w_position);
  }
  if (const YAML::Node f = root["feedback"]; f.IsDefined()) {
    doc.expect_map(f, {"critical", "minor", "wait_steps", "timeout_steps"});
    s.f_critical = doc.number_in_or(f, "critical", 0, 1e6, s.f_critical);
    s.f_minor = doc.number_in_or(f, "minor", -1e6, 0, s.f_minor);
    s.wait_steps = integer_in_or(doc, f, "wait_steps", 0, kBig, s.wait_steps);
    s.feedback_timeout_steps = integer_in_or(doc, f, "timeout_steps", 1, kBig, s.feedback_timeout_steps);
  }
  if (const YAML::Node e = root["exceptions"]; e.IsDefined()) {
    doc.expect_map(e, {"retry_delay_steps", "max_attempts"});
    s.retry_delay_steps = integer_in_or(doc, e, "retry_delay_steps", 0, kBig, s.retry_delay_steps);
    s.max_attempts = static_cast<int>(integer_in_or(doc, e, "max_attempts", 1, 1000, s.max_attempts));
  }
  if (const YAML::Node b = root["budgets"]; b.IsDefined()) {
    doc.expect_map(b, {"go-to-room", "find-objects"});
    s.go_to_room_budget_steps = integer_in_or(doc, b, "go-to-room", 1, kBig, s.go_to_room_budget_steps);
    s.find_objects_budget_steps = integer_in_or(doc, b, "find-objects", 1, kBig, s.find_objects_budget_steps);
  }
  return s;
}

}  // namespace

PlannerSettings PlannerSettings::load(const std::filesystem::path& path) { return from(YamlDoc::load(path)); }

PlannerSettings PlannerSettings::parse(const std::string& text, std::string name) {
  return from(YamlDoc::parse(text, std::move(name)));
}

}  // namespace officebot::planner
