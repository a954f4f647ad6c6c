// Names of the planner's enums as written in files and traces.
#include "officebot/planner/command.hpp"
#include "officebot/planner/planner.hpp"
#include "officebot/planner/queue.hpp"

namespace officebot::planner {

std::string_view to_string(Module m) { return m == Module::GoToRoom ? "go-to-room" : "find-objects"; }
std::string_view to_string(FindMode m) { return m == FindMode::Fetch ? "fetch" : "deliver"; }
std::string_view to_string(RoomRef r) { return r == RoomRef::Departure ? "departure" : "destination"; }

std::string_view to_string(Feedback x) {
  switch (x) {
    case Feedback::Wait:
      return "wait";
    case Feedback::Critical:
      return "critical";
    case Feedback::Minor:
      return "minor";
  }
  return "?";
}

std::optional<Module> module_from(std::string_view name) {
  if (name == "go-to-room") return Module::GoToRoom;
  if (name == "find-objects") return Module::FindObjects;
  return std::nullopt;
}

std::optional<FindMode> find_mode_from(std::string_view name) {
  if (name == "fetch") return FindMode::Fetch;
  if (name == "deliver") return FindMode::Deliver;
  return std::nullopt;
}

std::optional<RoomRef> room_ref_from(std::string_view name) {
  if (name == "departure") return RoomRef::Departure;
  if (name == "destination") return RoomRef::Destination;
  return std::nullopt;
}

std::optional<Feedback> feedback_from(std::string_view name) {
  if (name == "wait") return Feedback::Wait;
  if (name == "critical") return Feedback::Critical;
  if (name == "minor") return Feedback::Minor;
  return std::nullopt;
}

std::string_view to_string(TaskState s) {
  switch (s) {
    case TaskState::AwaitingFeedback:
      return "awaiting-feedback";
    case TaskState::Queued:
      return "queued";
    case TaskState::Active:
      return "active";
    case TaskState::Held:
      return "held";
    case TaskState::Deferred:
      return "deferred";
  }
  return "?";
}

std::string_view to_string(RecordKind k) {
  switch (k) {
    case RecordKind::Queue:
      return "queue";
    case RecordKind::Accepted:
      return "accepted";
    case RecordKind::Refused:
      return "refused";
    case RecordKind::FeedbackRequest:
      return "feedback-request";
    case RecordKind::Feedback:
      return "feedback";
    case RecordKind::Library:
      return "library";
    case RecordKind::Activate:
      return "activate";
    case RecordKind::Switch:
      return "switch";
    case RecordKind::CheckPoint:
      return "check-point";
    case RecordKind::Done:
      return "done";
    case RecordKind::Exception:
      return "exception";
    case RecordKind::Failed:
      return "failed";
    case RecordKind::Idle:
      return "idle";
    case RecordKind::Note:
      return "note";
  }
  return "?";
}

std::string to_string(const ModuleActivation& a) {
  // Appended piece by piece: GCC 12 at -O3 warns falsely (-Wrestrict, GCC bug 105329) on
  // `" " + std::string(...)`.
  std::string s(to_string(a.module));
  if (a.module == Module::FindObjects) {
    s += ' ';
    s += to_string(a.mode);
  }
  s += ' ';
  s += std::to_string(a.room);
  return s;
}

}  // namespace officebot::planner
