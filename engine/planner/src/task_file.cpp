#include "officebot/planner/task_file.hpp"

#include <algorithm>
#include <limits>

#include "officebot/core/yaml.hpp"
#include "parse.hpp"

namespace officebot::planner {
namespace {

constexpr long kBig = std::numeric_limits<int>::max();

Command parse_command(const YamlDoc& doc, const YAML::Node& node, TaskId default_id) {
  doc.expect_map(node, {"id", "user", "type", "deadline", "departure", "destination"});
  Command c;
  c.id = static_cast<TaskId>(detail::integer_in_or(doc, node, "id", 1, kBig, default_id));
  c.user = doc.string_or(node, "user", c.user);
  c.type = doc.string_or(node, "type", c.type);
  // Range checks that depend on the office and the planner (rooms, negative deadlines) are the
  // planner's refusals when the command arrives; here only the form.
  c.deadline = detail::integer_in(doc, node, "deadline", -kBig, kBig);
  c.departure = static_cast<int>(detail::integer_in(doc, node, "departure", -kBig, kBig));
  c.destination = static_cast<int>(detail::integer_in(doc, node, "destination", -kBig, kBig));
  return c;
}

ScriptEvent parse_event(const YamlDoc& doc, const YAML::Node& node, TaskId& next_id) {
  static constexpr std::string_view kinds[] = {"door", "object_moved", "command", "feedback", "release", "teach"};
  std::string_view kind;
  for (auto k : kinds) {
    if (!node[std::string(k)].IsDefined()) continue;
    if (!kind.empty())
      doc.fail(node,
               "an event holds one of door, object_moved, command, feedback, release, teach; this one holds both '" +
                   std::string(kind) + "' and '" + std::string(k) + "'");
    kind = k;
  }
  if (kind.empty()) doc.fail(node, "an event needs one of: door, object_moved, command, feedback, release, teach");
  const YAML::Node v = doc.child(node, kind);
  if (kind == "door") {
    doc.expect_map(v, {"room", "state"});
    const YAML::Node state = doc.child(v, "state");
    const std::string s = doc.as_string(state, "state");
    if (s != "open" && s != "closed") doc.fail(state, "door state must be open or closed, got '" + s + "'");
    return DoorChange{static_cast<int>(detail::integer_in(doc, v, "room", 1, kBig)), s == "open"};
  }
  if (kind == "object_moved") {
    doc.expect_map(v, {"from", "to"});
    return ObjectMoved{static_cast<int>(detail::integer_in(doc, v, "from", 1, kBig)),
                       static_cast<int>(detail::integer_in(doc, v, "to", 0, kBig))};
  }
  if (kind == "command") return NewCommand{parse_command(doc, v, next_id++)};
  if (kind == "feedback") {
    doc.expect_map(v, {"user", "task", "x", "steps"});
    UserFeedback fb;
    fb.user = doc.string_or(v, "user", "user");
    fb.task = static_cast<TaskId>(detail::integer_in(doc, v, "task", 1, kBig));
    const YAML::Node x = doc.child(v, "x");
    const auto f = feedback_from(doc.as_string(x, "x"));
    if (!f) doc.fail(x, "unknown feedback '" + x.Scalar() + "' (expected wait, critical or minor)");
    fb.x = *f;
    fb.steps = detail::integer_in_or(doc, v, "steps", 0, kBig, 0);
    if (fb.steps != 0 && fb.x != Feedback::Wait) doc.fail(v["steps"], "'steps' is only for wait feedback");
    return fb;
  }
  if (kind == "release") {
    doc.expect_map(v, {"user", "task"});
    return Release{doc.string_or(v, "user", "user"), static_cast<TaskId>(detail::integer_in(doc, v, "task", 1, kBig))};
  }
  doc.expect_map(v, {"user", "type", "subtasks"});
  return LibraryEdit{doc.string_or(v, "user", "user"),
                     detail::parse_command_type(doc, doc.child(v, "subtasks"), doc.string(v, "type"), v)};
}

TaskFile from(const YamlDoc& doc) {
  doc.expect_format("officebot-tasks", 1);
  const YAML::Node& root = doc.root();
  doc.expect_map(root, {"format", "name", "description", "tasks", "events"});
  TaskFile tf;
  tf.name = doc.string_or(root, "name", std::filesystem::path(doc.file()).stem().string());
  std::vector<TaskId> ids;
  auto unique = [&](const YAML::Node& at, TaskId id) {
    if (std::find(ids.begin(), ids.end(), id) != ids.end())
      doc.fail(at, "task id " + std::to_string(id) + " is used twice");
    ids.push_back(id);
  };
  TaskId next_id = 1;
  if (const YAML::Node tasks = root["tasks"]; tasks.IsDefined()) {
    doc.expect_sequence(tasks, "tasks");
    for (const auto& t : tasks) {
      tf.tasks.push_back(parse_command(doc, t, next_id++));
      unique(t, tf.tasks.back().id);
    }
  }
  if (const YAML::Node events = root["events"]; events.IsDefined()) {
    doc.expect_sequence(events, "events");
    for (const auto& e : events) {
      if (!e.IsMap()) doc.fail(e, "expected an event: a map with 'step' and one event key");
      const long step = detail::integer_in(doc, e, "step", 0, std::numeric_limits<long>::max());
      for (const auto& kv : e) {
        const auto key = kv.first.as<std::string>();
        if (key != "step" && key != "door" && key != "object_moved" && key != "command" && key != "feedback" &&
            key != "release" && key != "teach") {
          doc.fail(kv.first, "unknown key '" + key +
                                 "' (expected step and one of: door, object_moved, command, feedback, release, teach)");
        }
      }
      ScheduledEvent se{step, parse_event(doc, e, next_id)};
      if (const auto* c = std::get_if<NewCommand>(&se.event)) unique(e, c->command.id);
      tf.events.push_back(std::move(se));
    }
  }
  std::stable_sort(tf.events.begin(), tf.events.end(),
                   [](const ScheduledEvent& a, const ScheduledEvent& b) { return a.step < b.step; });
  return tf;
}

}  // namespace

std::vector<ScheduledEvent> TaskFile::timeline() const {
  std::vector<ScheduledEvent> out;
  out.reserve(tasks.size() + events.size());
  for (const auto& c : tasks) out.push_back({0, NewCommand{c}});
  out.insert(out.end(), events.begin(), events.end());
  std::stable_sort(out.begin(), out.end(),
                   [](const ScheduledEvent& a, const ScheduledEvent& b) { return a.step < b.step; });
  return out;
}

TaskFile TaskFile::load(const std::filesystem::path& path) { return from(YamlDoc::load(path)); }

TaskFile TaskFile::parse(const std::string& text, std::string name) {
  return from(YamlDoc::parse(text, std::move(name)));
}

std::optional<PlannerEvent> to_planner_event(const ScriptEvent& e) {
  return std::visit(
      [](const auto& v) -> std::optional<PlannerEvent> {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, DoorChange> || std::is_same_v<T, ObjectMoved>) {
          return std::nullopt;
        } else {
          return PlannerEvent{v};
        }
      },
      e);
}

}  // namespace officebot::planner
