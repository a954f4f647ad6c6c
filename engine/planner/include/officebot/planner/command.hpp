#pragma once
/// \file Commands, user feedback and the task modules the planner schedules (paper, §2.2).
#include <optional>
#include <string>
#include <string_view>

namespace officebot::planner {

/// A task's number: Table 1's "Task" row; unique within an episode.
using TaskId = int;

/// Room 0 is the corridor; rooms 1..N are the office's rooms.
inline constexpr int kCorridor = 0;

/// The user feedback set X = {Wait, Critical, Minor} of §2.2.1. What each does is in docs/planner.md:
/// Wait holds the task (until released or for a number of steps), Critical pre-empts the task in
/// progress at its next check event, Minor lowers the task's priority.
enum class Feedback { Wait, Critical, Minor };

/// A user's command (§2.2.2): an index of the user, a type of command, a deadline, a point of
/// departure and a destination.
struct Command {
  TaskId id = 0;
  std::string user = "user";
  /// A command type of the BehaviourLibrary (e.g. "deliver").
  std::string type = "deliver";
  /// Deadline in deadline units (PlannerSettings::deadline_unit_steps steps each), counted from the
  /// step the command arrives. Table 1's deadlines are 1, 2 or 3.
  long deadline = 1;
  int departure = 0;
  int destination = 0;
};

/// The task modules (behaviour networks) the planner activates, one per sub-goal. The common modules
/// (navigate, avoid obstacles) serve every task module and are not scheduled here.
enum class Module { GoToRoom, FindObjects };
/// What find-objects does in the room: pick the object up, or put it down.
enum class FindMode { Fetch, Deliver };
/// Which of the command's rooms a module step refers to.
enum class RoomRef { Departure, Destination };

/// "go-to-room" / "find-objects": the names of the behaviour-network module files.
[[nodiscard]] std::string_view to_string(Module m);
[[nodiscard]] std::string_view to_string(FindMode m);
[[nodiscard]] std::string_view to_string(RoomRef r);
/// "wait" / "critical" / "minor", as written in task files.
[[nodiscard]] std::string_view to_string(Feedback x);
[[nodiscard]] std::optional<Module> module_from(std::string_view name);
[[nodiscard]] std::optional<FindMode> find_mode_from(std::string_view name);
[[nodiscard]] std::optional<RoomRef> room_ref_from(std::string_view name);
[[nodiscard]] std::optional<Feedback> feedback_from(std::string_view name);

/// The room a reference stands for in a given command.
[[nodiscard]] inline int resolve(RoomRef r, const Command& c) {
  return r == RoomRef::Departure ? c.departure : c.destination;
}

}  // namespace officebot::planner
