#pragma once
/// \file The deliberative planner: one `check` per step (the "check event" phase of §2.2).
///
/// The episode loop calls `check` every step with the step number, the robot's room and the events
/// of that step; the planner answers which task is active, which task module to run with which
/// parameters, and what to write in the trace. It knows nothing of physics or cameras: a table of
/// events drives it in a unit test (see abstract_episode.hpp).
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "officebot/planner/events.hpp"
#include "officebot/planner/library.hpp"
#include "officebot/planner/priority.hpp"
#include "officebot/planner/queue.hpp"
#include "officebot/planner/settings.hpp"

namespace officebot::planner {

struct CheckInput {
  long step = 0;
  /// The robot's current room (0 = corridor).
  int room = kCorridor;
  /// This step's events, applied in order. Put the active module's report (sub-goal achieved,
  /// door closed, ...) before user events.
  std::vector<PlannerEvent> events;
};

/// A task module to run, with its parameters.
struct ModuleActivation {
  Module module = Module::GoToRoom;
  /// go-to-room: the room to reach; find-objects: the room it searches.
  int room = 0;
  /// find-objects only.
  FindMode mode = FindMode::Fetch;
  /// "go-to-room" or "find-objects".
  [[nodiscard]] std::string_view name() const { return to_string(module); }
  bool operator==(const ModuleActivation&) const = default;
};

/// "go-to-room 3", "find-objects fetch 1".
[[nodiscard]] std::string to_string(const ModuleActivation& a);

enum class RecordKind {
  Queue,            ///< queue contents and priorities at a check event
  Accepted,         ///< a command entered the queue, with its chosen sequence
  Refused,          ///< a command was refused, with the reason
  FeedbackRequest,  ///< a command's type is not in the library: the robot asks its user
  Feedback,         ///< a user's feedback was applied (or ignored, with why)
  Library,          ///< the library changed (or a change was refused)
  Activate,         ///< a task module is activated for a task
  Switch,           ///< the task in progress changed before it was done, with the reason
  CheckPoint,       ///< a sub-task was completed
  Done,             ///< a task was completed
  Exception,        ///< door closed / object not found / sub-goal timeout: retried later
  Failed,           ///< a task was given up, with the reason
  Idle,             ///< nothing can be done now
  Note,             ///< anything else worth reading (an event ignored, Eq. (5) declined, ...)
};
/// "queue", "accepted", "refused", "feedback-request", ...
[[nodiscard]] std::string_view to_string(RecordKind k);

/// One queue entry as seen at a check event.
struct QueueRow {
  TaskId task = 0;
  TaskState state = TaskState::Queued;
  Priority priority;
  /// t_i (steps; negative once overdue), O_i, From(i).
  long remaining = 0;
  int order = 0;
  int from = 0;
  int check_point = -1;
};

/// One line of the trace. `text` is a complete, single-line sentence; `queue` is filled for Queue.
struct TraceRecord {
  long step = 0;
  RecordKind kind = RecordKind::Note;
  /// The task concerned (0: none).
  TaskId task = 0;
  std::string text;
  /// Queue records: the rows in plan order (highest priority first).
  std::vector<QueueRow> queue;
};

struct PlannerDecision {
  /// The task in progress (nullopt: idle).
  std::optional<TaskId> active_task;
  /// The task module to run now (nullopt: none; the robot stays put).
  std::optional<ModuleActivation> module;
  /// True when a module was (re)started this step: the sim must reset the module's network and
  /// begin the new sub-goal. Also true when the module stops (module == nullopt after one).
  bool module_changed = false;
  /// Records of this step, in the order they happened.
  std::vector<TraceRecord> records;
};

class Planner {
 public:
  /// `rooms`: the office's valid room ids (the corridor 0 is not a valid departure or destination).
  Planner(PlannerSettings settings, BehaviourLibrary library, std::vector<int> rooms);

  /// The check-event phase of step `in.step` (steps must not decrease). Never throws on bad
  /// input: refusals, ignored events and failures come back as records.
  PlannerDecision check(const CheckInput& in);

  /// Nothing queued: every command was completed, failed or refused.
  [[nodiscard]] bool finished() const { return queue_.empty(); }
  [[nodiscard]] const CommandQueue& queue() const { return queue_; }
  [[nodiscard]] const BehaviourLibrary& library() const { return library_; }
  [[nodiscard]] const PlannerSettings& settings() const { return settings_; }
  /// The queue in plan order with each priority, as at the last check (Eq. (3)-(4) at that step).
  [[nodiscard]] std::vector<QueueRow> rows() const;
  /// Commands refused so far, with the reason: nothing a user gave is lost.
  [[nodiscard]] const std::vector<std::pair<Command, std::string>>& refused() const { return refused_; }
  [[nodiscard]] const std::vector<TaskId>& completed() const { return completed_; }
  [[nodiscard]] const std::vector<std::pair<TaskId, std::string>>& failed() const { return failed_; }

 private:
  // Event handlers (they append to out_).
  void admit(const Command& c);
  void on_feedback(const UserFeedback& fb);
  void on_release(const Release& r);
  void on_library_edit(const LibraryEdit& edit);
  void on_subgoal();
  void on_exception(const std::string& what, int blocked_room);
  void run_timers();
  void check_budget();
  void decide(bool subgoal, bool entered_room);

  // Helpers.
  [[nodiscard]] Priority priority_of(const QueueEntry& e) const;
  [[nodiscard]] bool eligible(const QueueEntry& e) const;
  /// The eligible entry of highest P' (only those whose From(i) is the robot's room if only_here).
  [[nodiscard]] QueueEntry* best(bool only_here);
  [[nodiscard]] long remaining(const QueueEntry& e) const;
  /// Eq. (5) for task q (in progress, or next in line when none is): the task that starts in the
  /// robot's room and takes its place, or nullptr. Records the decision either way.
  [[nodiscard]] QueueEntry* replacement(const QueueEntry& q, bool in_progress);
  [[nodiscard]] QueueEntry* active();
  void activate(QueueEntry& e);
  void interrupt(QueueEntry& e, TaskState to);
  void complete_trivial_steps();
  void expand(QueueEntry& e);
  void record(RecordKind k, TaskId task, std::string text);
  [[nodiscard]] std::string describe(const QueueEntry& e) const;

  PlannerSettings settings_;
  BehaviourLibrary library_;
  std::vector<int> rooms_;
  CommandQueue queue_;

  long now_ = 0;
  int room_ = kCorridor;
  bool started_ = false;
  std::optional<TaskId> active_;
  std::optional<ModuleActivation> emitted_;
  long module_since_ = 0;
  bool module_changed_ = false;
  /// Rooms whose door was found closed, with the step until which they are avoided.
  std::map<int, long> blocked_until_;
  std::vector<TaskId> used_ids_;
  std::vector<std::pair<Command, std::string>> refused_;
  std::vector<TaskId> completed_;
  std::vector<std::pair<TaskId, std::string>> failed_;
  std::vector<TraceRecord> out_;
};

}  // namespace officebot::planner
