#pragma once
/// \file The command queue Q = {q_i : q_i = d_1..d_k, i < max_queue} (§2.2.1-2.2.2).
///
/// Each entry holds the user's fields (the Command) and the planner's own: the decomposed sequence,
/// the check point, the state, feedback, retry bookkeeping and the positions it involves.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "officebot/planner/command.hpp"
#include "officebot/planner/library.hpp"

namespace officebot::planner {

/// The last completed sub-task of a task; a resumed task starts at the sub-task after it.
struct CheckPoint {
  /// Index into QueueEntry::subtasks; -1 = none completed yet.
  int subtask = -1;
  /// Step at which it was completed (0 while none).
  long step = 0;
};

enum class TaskState {
  /// Its type is not in the library: feedback requested, not scheduled until the library has it.
  AwaitingFeedback,
  /// Ready to be chosen.
  Queued,
  /// The task in progress (at most one).
  Active,
  /// Held by a Wait feedback (until released, or until `until`).
  Held,
  /// Waiting to be retried after an exception (until `until`).
  Deferred,
};
[[nodiscard]] std::string_view to_string(TaskState s);

struct QueueEntry {
  Command command;
  /// Step the command arrived; its deadline falls at arrival + deadline * deadline_unit_steps.
  long arrival = 0;
  /// Arrival number across the episode (1, 2, ...): ranks O_i.
  long sequence = 0;
  /// The decomposed command d_1..d_k (empty while AwaitingFeedback), fixed when the command was
  /// expanded: later library changes do not alter it.
  std::vector<SubTask> subtasks;
  CheckPoint check_point;
  /// Next module within the current sub-task. An interrupted task keeps it, moved back to the
  /// go-to-room before a pending find-objects (the robot may have left the room).
  int module = 0;
  TaskState state = TaskState::Queued;
  /// f(S) of Eq. (4) set by the last Critical or Minor feedback.
  double f = 0;
  bool critical = false;
  /// Held / Deferred: the state ends at this step (Held with 0: until released). AwaitingFeedback:
  /// the step at which the command is refused.
  long until = 0;
  /// Exceptions so far (door closed, object not found, sub-goal timeout).
  int attempts = 0;
  /// The object of this task is in the gripper.
  bool carrying = false;
  /// Pos_i of Eq. (5): the rooms the task's modules visit, in order, without repeats.
  std::vector<int> positions;

  /// Index of the sub-task to do next.
  [[nodiscard]] int current_subtask() const { return check_point.subtask + 1; }
  [[nodiscard]] bool finished() const { return current_subtask() >= static_cast<int>(subtasks.size()); }
  /// The next module step (requires !subtasks.empty() && !finished()).
  [[nodiscard]] const ModuleStep& next_step() const;
  /// From(i): the room where the task goes on (the next module's room; the departure while the
  /// sequence is unknown).
  [[nodiscard]] int from() const;
  /// The next sub-task picks an object up.
  [[nodiscard]] bool next_picks() const;
};

/// The bounded queue. Entries leave it when done, failed or refused.
class CommandQueue {
 public:
  explicit CommandQueue(int max_length) : max_length_(max_length) {}
  [[nodiscard]] int max_length() const { return max_length_; }
  [[nodiscard]] bool full() const { return static_cast<int>(entries_.size()) >= max_length_; }
  [[nodiscard]] std::size_t size() const { return entries_.size(); }
  [[nodiscard]] bool empty() const { return entries_.empty(); }
  /// Appends the entry and numbers it (sequence); requires !full().
  QueueEntry& push(QueueEntry e);
  [[nodiscard]] QueueEntry* find(TaskId id);
  [[nodiscard]] const QueueEntry* find(TaskId id) const;
  void erase(TaskId id);
  /// O_i: 1 + the number of entries that arrived before this one.
  [[nodiscard]] int order_rank(const QueueEntry& e) const;
  /// Entries holding an object.
  [[nodiscard]] int carried() const;
  [[nodiscard]] std::vector<QueueEntry>& entries() { return entries_; }
  [[nodiscard]] const std::vector<QueueEntry>& entries() const { return entries_; }

 private:
  int max_length_;
  long next_sequence_ = 1;
  std::vector<QueueEntry> entries_;
};

}  // namespace officebot::planner
