#pragma once
/// \file Task files (`format: officebot-tasks/1`): the command set given at the start (Table 1's
/// format) and events at given steps (doors, objects, new commands, user feedback, library changes).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "officebot/planner/events.hpp"

namespace officebot::planner {

struct ScheduledEvent {
  long step = 0;
  ScriptEvent event;
};

struct TaskFile {
  std::string name;
  /// The command set: commands given at step 0, in order (their order O_i).
  std::vector<Command> tasks;
  /// Later events, sorted by step (file order kept within a step).
  std::vector<ScheduledEvent> events;

  /// Everything in time order: the tasks as NewCommand at step 0 first, then the events.
  [[nodiscard]] std::vector<ScheduledEvent> timeline() const;

  /// Throws LoadError naming file and line. Commands are checked for form here (integers, keys);
  /// whether the planner accepts them (rooms, deadline, queue) is decided when they arrive.
  static TaskFile load(const std::filesystem::path& path);
  static TaskFile parse(const std::string& text, std::string name);
};

/// The event as the planner receives it; nullopt for world events (doors, objects).
[[nodiscard]] std::optional<PlannerEvent> to_planner_event(const ScriptEvent& e);

}  // namespace officebot::planner
