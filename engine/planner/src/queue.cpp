#include "officebot/planner/queue.hpp"

#include <algorithm>

namespace officebot::planner {

const ModuleStep& QueueEntry::next_step() const {
  return subtasks[static_cast<std::size_t>(current_subtask())].modules[static_cast<std::size_t>(module)];
}

int QueueEntry::from() const {
  if (subtasks.empty() || finished()) return command.departure;
  return resolve(next_step().room, command);
}

bool QueueEntry::next_picks() const {
  if (subtasks.empty() || finished()) return false;
  const auto& steps = subtasks[static_cast<std::size_t>(current_subtask())].modules;
  return std::any_of(steps.begin() + module, steps.end(),
                     [](const ModuleStep& s) { return s.module == Module::FindObjects && s.mode == FindMode::Fetch; });
}

QueueEntry& CommandQueue::push(QueueEntry e) {
  e.sequence = next_sequence_++;
  entries_.push_back(std::move(e));
  return entries_.back();
}

QueueEntry* CommandQueue::find(TaskId id) {
  auto it = std::find_if(entries_.begin(), entries_.end(), [id](const QueueEntry& e) { return e.command.id == id; });
  return it == entries_.end() ? nullptr : &*it;
}

const QueueEntry* CommandQueue::find(TaskId id) const {
  auto it = std::find_if(entries_.begin(), entries_.end(), [id](const QueueEntry& e) { return e.command.id == id; });
  return it == entries_.end() ? nullptr : &*it;
}

void CommandQueue::erase(TaskId id) {
  std::erase_if(entries_, [id](const QueueEntry& e) { return e.command.id == id; });
}

int CommandQueue::order_rank(const QueueEntry& e) const {
  return 1 + static_cast<int>(std::count_if(entries_.begin(), entries_.end(),
                                            [&](const QueueEntry& o) { return o.sequence < e.sequence; }));
}

int CommandQueue::carried() const {
  return static_cast<int>(
      std::count_if(entries_.begin(), entries_.end(), [](const QueueEntry& e) { return e.carrying; }));
}

}  // namespace officebot::planner
