#include "officebot/planner/planner.hpp"

#include <algorithm>
#include <cstdio>

namespace officebot::planner {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

std::string task_name(TaskId id) { return "task " + std::to_string(id); }

/// How an interrupted task will resume.
std::string resumes(const QueueEntry& e) {
  const std::string name = task_name(e.command.id);
  if (e.check_point.subtask < 0) return name + " resumes later from its start (no check point yet)";
  return name + " resumes later from its check point (sub-task " + std::to_string(e.check_point.subtask + 1) + " '" +
         e.subtasks[static_cast<std::size_t>(e.check_point.subtask)].name + "' done)";
}

/// Where a task resumes within its current sub-task: a find-objects needs the robot in its room, so
/// it goes back to the go-to-room before it (the library guarantees there is one).
int resume_index(const SubTask& s, int module) {
  while (module > 0 && s.modules[static_cast<std::size_t>(module)].module != Module::GoToRoom) --module;
  return module;
}

}  // namespace

Planner::Planner(PlannerSettings settings, BehaviourLibrary library, std::vector<int> rooms)
    : settings_(settings), library_(std::move(library)), rooms_(std::move(rooms)), queue_(settings.max_queue) {
  std::sort(rooms_.begin(), rooms_.end());
}

// --- helpers ----------------------------------------------------------------------------------------

void Planner::record(RecordKind k, TaskId task, std::string text) {
  out_.push_back({now_, k, task, std::move(text), {}});
}

QueueEntry* Planner::active() { return active_ ? queue_.find(*active_) : nullptr; }

long Planner::remaining(const QueueEntry& e) const {
  return e.arrival + e.command.deadline * settings_.deadline_unit_steps - now_;
}

Priority Planner::priority_of(const QueueEntry& e) const {
  return priority(settings_, remaining(e), queue_.order_rank(e), e.from() == room_, e.f);
}

bool Planner::eligible(const QueueEntry& e) const {
  if (e.state != TaskState::Queued || e.subtasks.empty() || e.finished()) return false;
  if (auto it = blocked_until_.find(e.from()); it != blocked_until_.end() && it->second > now_) return false;
  // The gripper: a sub-task that picks an object up needs a free slot.
  return !e.next_picks() || queue_.carried() < settings_.carry_capacity;
}

QueueEntry* Planner::best(bool only_here) {
  QueueEntry* top = nullptr;
  double top_p = 0;
  for (auto& e : queue_.entries()) {
    if (!eligible(e) || (only_here && e.from() != room_)) continue;
    const double p = priority_of(e).total();
    // Ties go to the earlier arrival (entries are kept in arrival order).
    if (!top || p > top_p) {
      top = &e;
      top_p = p;
    }
  }
  return top;
}

std::string Planner::describe(const QueueEntry& e) const {
  std::string s;
  for (const auto& sub : e.subtasks) {
    if (!s.empty()) s += " ";
    s += sub.name + "[";
    for (std::size_t i = 0; i < sub.modules.size(); ++i) {
      const auto& m = sub.modules[i];
      if (i) s += ", ";
      s += to_string(ModuleActivation{m.module, resolve(m.room, e.command), m.mode});
    }
    s += "]";
  }
  return s;
}

void Planner::expand(QueueEntry& e) {
  e.subtasks = library_.expand(e.command.type);
  e.positions.clear();
  for (const auto& sub : e.subtasks) {
    for (const auto& m : sub.modules) {
      const int r = resolve(m.room, e.command);
      if (e.positions.empty() || e.positions.back() != r) e.positions.push_back(r);
    }
  }
  e.state = TaskState::Queued;
  record(RecordKind::Accepted, e.command.id,
         task_name(e.command.id) + " accepted: " + e.command.type + " from room " +
             std::to_string(e.command.departure) + " to room " + std::to_string(e.command.destination) + " for " +
             e.command.user + ", due at step " +
             std::to_string(e.arrival + e.command.deadline * settings_.deadline_unit_steps) + ", library version " +
             std::to_string(library_.version()) + ", sequence " + describe(e));
}

void Planner::activate(QueueEntry& e) {
  e.state = TaskState::Active;
  active_ = e.command.id;
  emitted_.reset();  // a fresh activation, even if it happens to equal the previous module
}

void Planner::interrupt(QueueEntry& e, TaskState to) {
  e.state = to;
  if (!e.finished()) e.module = resume_index(e.subtasks[static_cast<std::size_t>(e.current_subtask())], e.module);
  if (active_ == e.command.id) active_.reset();
}

// --- events -------------------------------------------------------------------------------------------

void Planner::admit(const Command& c) {
  auto refuse = [&](const std::string& why) {
    record(RecordKind::Refused, c.id, task_name(c.id) + " refused: " + why);
    refused_.emplace_back(c, why);
  };
  auto valid_room = [&](int r) { return std::binary_search(rooms_.begin(), rooms_.end(), r); };
  auto room_list = [&] {
    std::string s;
    for (int r : rooms_) s += (s.empty() ? "" : ", ") + std::to_string(r);
    return s;
  };
  if (std::find(used_ids_.begin(), used_ids_.end(), c.id) != used_ids_.end()) {
    return refuse("id " + std::to_string(c.id) + " was already given in this episode");
  }
  for (int r : {c.departure, c.destination}) {
    if (!valid_room(r)) return refuse("unknown room " + std::to_string(r) + " (valid rooms: " + room_list() + ")");
  }
  if (c.departure == c.destination)
    return refuse("departure equals destination (room " + std::to_string(c.departure) + ")");
  if (c.deadline < 0) return refuse("negative deadline " + std::to_string(c.deadline));
  if (queue_.full()) {
    return refuse("the queue is full (max_queue " + std::to_string(queue_.max_length()) + "); the queue is unchanged");
  }
  used_ids_.push_back(c.id);
  QueueEntry e;
  e.command = c;
  e.arrival = now_;
  QueueEntry& q = queue_.push(std::move(e));
  if (library_.contains(c.type)) {
    expand(q);
    return;
  }
  // Never guess: ask the user, and wait.
  q.state = TaskState::AwaitingFeedback;
  q.until = now_ + settings_.feedback_timeout_steps;
  record(RecordKind::FeedbackRequest, c.id,
         task_name(c.id) + ": command type '" + c.type + "' is not in the library (version " +
             std::to_string(library_.version()) + "); feedback requested from " + c.user + "; refused at step " +
             std::to_string(q.until) + " without it");
}

void Planner::on_feedback(const UserFeedback& fb) {
  const std::string what = std::string(to_string(fb.x)) + " from " + fb.user;
  QueueEntry* e = queue_.find(fb.task);
  if (!e) {
    return record(RecordKind::Feedback, fb.task,
                  "feedback " + what + " about " + task_name(fb.task) + " ignored: it is not in the queue");
  }
  const std::string name = task_name(fb.task);
  switch (fb.x) {
    case Feedback::Critical:
      e->f = settings_.f_critical;
      e->critical = true;
      if (e->state == TaskState::Held) e->state = TaskState::Queued;
      return record(RecordKind::Feedback, fb.task,
                    name + ": " + what + ": f(S) = " + fixed(e->f) +
                        "; it pre-empts the task in progress at that task's next check event");
    case Feedback::Minor:
      e->f = settings_.f_minor;
      e->critical = false;
      return record(RecordKind::Feedback, fb.task, name + ": " + what + ": f(S) = " + fixed(e->f));
    case Feedback::Wait: {
      if (e->state == TaskState::AwaitingFeedback) {
        return record(RecordKind::Feedback, fb.task, name + ": " + what + " ignored: the task waits for its sequence");
      }
      const long steps = fb.steps > 0 ? fb.steps : settings_.wait_steps;
      interrupt(*e, TaskState::Held);
      e->until = steps > 0 ? now_ + steps : 0;
      return record(RecordKind::Feedback, fb.task,
                    name + ": " + what + ": held " +
                        (steps > 0 ? "until step " + std::to_string(e->until) : std::string("until released")));
    }
  }
}

void Planner::on_release(const Release& r) {
  QueueEntry* e = queue_.find(r.task);
  if (!e || e->state != TaskState::Held) {
    return record(RecordKind::Feedback, r.task,
                  "release from " + r.user + " about " + task_name(r.task) + " ignored: it is not held");
  }
  e->state = TaskState::Queued;
  e->until = 0;
  record(RecordKind::Feedback, r.task, task_name(r.task) + ": released by " + r.user + "; back in the queue");
}

void Planner::on_library_edit(const LibraryEdit& edit) {
  const std::string type = edit.definition.name;
  const bool existed = library_.contains(type);
  if (auto why = library_.define(edit.definition)) {
    return record(RecordKind::Library, 0, "library change from " + edit.user + " refused: " + *why);
  }
  record(RecordKind::Library, 0,
         "library version " + std::to_string(library_.version()) + ": " + edit.user +
             (existed ? " replaced" : " added") + " command type '" + type +
             "' (commands already queued keep their sequence)");
  for (auto& e : queue_.entries()) {
    if (e.state == TaskState::AwaitingFeedback && library_.contains(e.command.type)) expand(e);
  }
}

void Planner::on_subgoal() {
  QueueEntry* a = active();
  if (!a || !emitted_) {
    return record(RecordKind::Note, 0, "sub-goal achieved reported while no task module is active: ignored");
  }
  const ModuleStep& step = a->next_step();
  if (step.module == Module::FindObjects) a->carrying = step.mode == FindMode::Fetch;
  const auto& sub = a->subtasks[static_cast<std::size_t>(a->current_subtask())];
  if (++a->module < static_cast<int>(sub.modules.size())) return;
  // The sub-task is complete: its check point.
  a->check_point = {a->current_subtask(), now_};
  a->module = 0;
  record(RecordKind::CheckPoint, a->command.id,
         task_name(a->command.id) + ": sub-task " + std::to_string(a->check_point.subtask + 1) + "/" +
             std::to_string(a->subtasks.size()) + " '" + sub.name + "' done (check point)");
  if (!a->finished()) return;
  const long late = -remaining(*a);
  record(RecordKind::Done, a->command.id,
         task_name(a->command.id) + " done at step " + std::to_string(now_) + " (" +
             (late > 0 ? std::to_string(late) + " steps after" : std::to_string(-late) + " steps before") +
             " its deadline)");
  completed_.push_back(a->command.id);
  const TaskId id = a->command.id;
  active_.reset();
  queue_.erase(id);
}

void Planner::on_exception(const std::string& what, int blocked_room) {
  QueueEntry* a = active();
  if (!a) return;
  const TaskId id = a->command.id;
  if (blocked_room != kCorridor) blocked_until_[blocked_room] = now_ + settings_.retry_delay_steps;
  ++a->attempts;
  const std::string attempt =
      "attempt " + std::to_string(a->attempts) + " of " + std::to_string(settings_.max_attempts);
  if (a->attempts >= settings_.max_attempts) {
    const std::string why = what + " (" + attempt + ")";
    record(RecordKind::Failed, id,
           task_name(id) + " failed: " + why + (a->carrying ? "; the object it carried is given up" : ""));
    failed_.emplace_back(id, why);
    active_.reset();
    queue_.erase(id);
    return;
  }
  interrupt(*a, TaskState::Deferred);
  a->until = now_ + settings_.retry_delay_steps;
  record(RecordKind::Exception, id,
         task_name(id) + ": " + what + "; retried from step " + std::to_string(a->until) + " (" + attempt + ")");
}

void Planner::run_timers() {
  std::vector<TaskId> timed_out;
  for (auto& e : queue_.entries()) {
    const std::string name = task_name(e.command.id);
    if (e.state == TaskState::AwaitingFeedback && now_ >= e.until) {
      timed_out.push_back(e.command.id);
    } else if (e.state == TaskState::Held && e.until > 0 && now_ >= e.until) {
      e.state = TaskState::Queued;
      e.until = 0;
      record(RecordKind::Feedback, e.command.id, name + ": wait over; back in the queue");
    } else if (e.state == TaskState::Deferred && now_ >= e.until) {
      e.state = TaskState::Queued;
      record(RecordKind::Note, e.command.id, name + ": back in the queue for a retry");
    }
  }
  for (TaskId id : timed_out) {
    const QueueEntry& e = *queue_.find(id);
    const std::string why = "no sequence for command type '" + e.command.type + "' after " +
                            std::to_string(settings_.feedback_timeout_steps) + " steps waiting for feedback";
    record(RecordKind::Refused, id, task_name(id) + " refused: " + why);
    refused_.emplace_back(e.command, why);
    queue_.erase(id);
  }
}

void Planner::check_budget() {
  QueueEntry* a = active();
  if (!a || !emitted_) return;
  const bool go = emitted_->module == Module::GoToRoom;
  const long budget = go ? settings_.go_to_room_budget_steps : settings_.find_objects_budget_steps;
  if (now_ - module_since_ < budget) return;
  const std::string room = std::to_string(emitted_->room);
  if (!go && emitted_->mode == FindMode::Fetch) {
    on_exception("object not found in room " + room + " within " + std::to_string(budget) + " steps", kCorridor);
  } else {
    on_exception(to_string(*emitted_) + ": sub-goal not reached within " + std::to_string(budget) + " steps",
                 kCorridor);
  }
}

// --- the check event ------------------------------------------------------------------------------

void Planner::complete_trivial_steps() {
  // A go-to-room to the room the robot is in is achieved already.
  for (QueueEntry* a = active();
       a && a->next_step().module == Module::GoToRoom && resolve(a->next_step().room, a->command) == room_;
       a = active()) {
    record(RecordKind::Note, a->command.id,
           task_name(a->command.id) + ": go-to-room " + std::to_string(room_) +
               " already achieved (the robot is in room " + std::to_string(room_) + ")");
    emitted_ = ModuleActivation{Module::GoToRoom, room_, FindMode::Fetch};
    on_subgoal();
    emitted_.reset();
  }
}

QueueEntry* Planner::replacement(const QueueEntry& q, bool in_progress) {
  if (!settings_.adjustment || room_ == kCorridor || q.from() == room_ || q.critical) return nullptr;
  const std::string qn = task_name(q.command.id);
  const std::string here = " starts in room " + std::to_string(room_);
  QueueEntry* b = best(true);
  if (!b) {
    // Say why a task that starts here is not taken when only the gripper prevents it.
    for (const auto& e : queue_.entries()) {
      if (e.state == TaskState::Queued && e.from() == room_ && e.next_picks() &&
          queue_.carried() >= settings_.carry_capacity) {
        record(RecordKind::Note, e.command.id,
               "Eq. (5): " + task_name(e.command.id) + here + " but the gripper is full: continue " + qn);
        break;
      }
    }
    return nullptr;
  }
  const long slack = remaining(q);
  const std::string theta = std::to_string(settings_.switch_slack_steps);
  const std::string where = "Eq. (5): " + task_name(b->command.id) + here + " and " +
                            (in_progress ? qn : "the next task, " + qn + ",") + " has slack " + std::to_string(slack);
  if (slack <= settings_.switch_slack_steps) {
    record(RecordKind::Note, b->command.id, where + " <= " + theta + ": continue " + qn);
    return nullptr;
  }
  record(RecordKind::Switch, b->command.id,
         where + " > " + theta + ": " + (in_progress ? "switch; " + resumes(q) : task_name(b->command.id) + " first"));
  return b;
}

void Planner::decide(bool subgoal, bool entered_room) {
  QueueEntry* a = active();

  // Critical feedback: pre-empts the task in progress at its next check event.
  if (a && subgoal && !a->critical) {
    QueueEntry* c = nullptr;
    for (auto& e : queue_.entries()) {
      if (e.critical && eligible(e) && (!c || priority_of(e).total() > priority_of(*c).total())) c = &e;
    }
    if (c) {
      record(RecordKind::Switch, c->command.id,
             task_name(c->command.id) + " (critical) pre-empts " + task_name(a->command.id) + " at its check event; " +
                 resumes(*a));
      interrupt(*a, TaskState::Queued);
      activate(*c);
      a = c;
    }
  }

  // Eq. (5) for the task in progress, at its sub-goal or when the robot enters a room.
  if (a && (subgoal || entered_room)) {
    if (QueueEntry* b = replacement(*a, true)) {
      interrupt(*a, TaskState::Queued);
      activate(*b);
    }
  }

  // Nothing in progress: the highest priority (Eq. (4)), unless Eq. (5) puts a local task first.
  for (int guard = 0; guard < 1000; ++guard) {
    if (!active()) {
      QueueEntry* h = best(false);
      if (!h) break;
      QueueEntry* b = replacement(*h, false);
      activate(b ? *b : *h);
    }
    const std::optional<TaskId> before = active_;
    complete_trivial_steps();
    if (active_ == before) break;  // still the same task: it has a module to run
  }

  // What the sim runs now.
  std::optional<ModuleActivation> want;
  if (QueueEntry* now_active = active()) {
    const ModuleStep& s = now_active->next_step();
    want = ModuleActivation{s.module, resolve(s.room, now_active->command), s.mode};
  }
  if (want && want == emitted_) return;
  if (!want && !emitted_) return;
  module_changed_ = true;
  emitted_ = want;
  module_since_ = now_;
  if (want) {
    const QueueEntry& e = *active();
    const auto& sub = e.subtasks[static_cast<std::size_t>(e.current_subtask())];
    record(RecordKind::Activate, e.command.id,
           task_name(e.command.id) + ": " + to_string(*want) + " (sub-task " + std::to_string(e.current_subtask() + 1) +
               "/" + std::to_string(e.subtasks.size()) + " '" + sub.name + "', module " + std::to_string(e.module + 1) +
               "/" + std::to_string(sub.modules.size()) + ")");
  } else {
    int held = 0, deferred = 0, waiting = 0, blocked = 0;
    for (const auto& e : queue_.entries()) {
      held += e.state == TaskState::Held;
      deferred += e.state == TaskState::Deferred;
      waiting += e.state == TaskState::AwaitingFeedback;
      blocked += e.state == TaskState::Queued;  // queued yet not eligible
    }
    record(RecordKind::Idle, 0,
           queue_.empty()
               ? std::string("idle: the queue is empty")
               : "idle: no queued task can start now (" + std::to_string(held) + " held, " + std::to_string(deferred) +
                     " deferred, " + std::to_string(waiting) + " awaiting feedback, " + std::to_string(blocked) +
                     " blocked by a closed door or a full gripper)");
  }
}

std::vector<QueueRow> Planner::rows() const {
  std::vector<QueueRow> out;
  for (const auto& e : queue_.entries()) {
    out.push_back(
        {e.command.id, e.state, priority_of(e), remaining(e), queue_.order_rank(e), e.from(), e.check_point.subtask});
  }
  // Plan order: highest priority first, earlier arrival on ties.
  std::stable_sort(out.begin(), out.end(),
                   [](const QueueRow& a, const QueueRow& b) { return a.priority.total() > b.priority.total(); });
  return out;
}

PlannerDecision Planner::check(const CheckInput& in) {
  out_.clear();
  module_changed_ = false;
  now_ = in.step;
  const bool entered_room = started_ && in.room != room_ && in.room != kCorridor;
  started_ = true;
  room_ = in.room;

  run_timers();
  bool subgoal = false;
  for (const auto& ev : in.events) {
    std::visit(
        Overloaded{
            [&](const SubGoalAchieved&) {
              subgoal = subgoal || active_.has_value();
              on_subgoal();
            },
            [&](const DoorFoundClosed& d) {
              const std::string door = "door of room " + std::to_string(d.room) + " closed";
              if (active() && emitted_ && emitted_->module == Module::GoToRoom && emitted_->room == d.room) {
                on_exception(door, d.room);
              } else {
                blocked_until_[d.room] = now_ + settings_.retry_delay_steps;
                record(RecordKind::Note, 0,
                       door + " (seen on the way); tasks starting there wait until step " +
                           std::to_string(blocked_until_[d.room]));
              }
            },
            [&](const ObjectNotFound&) {
              if (active() && emitted_ && emitted_->module == Module::FindObjects) {
                on_exception("object not found in room " + std::to_string(emitted_->room), kCorridor);
              } else {
                record(RecordKind::Note, 0, "object-not-found reported while find-objects is not active: ignored");
              }
            },
            [&](const SubGoalTimeout&) {
              if (active() && emitted_) {
                on_exception(to_string(*emitted_) + ": sub-goal not reached (reported by the module)", kCorridor);
              } else {
                record(RecordKind::Note, 0, "sub-goal timeout reported while no task module is active: ignored");
              }
            },
            [&](const NewCommand& c) { admit(c.command); },
            [&](const UserFeedback& fb) { on_feedback(fb); },
            [&](const Release& r) { on_release(r); },
            [&](const LibraryEdit& e) { on_library_edit(e); },
        },
        ev);
  }
  if (!subgoal) check_budget();
  const bool event = !in.events.empty() || entered_room || !out_.empty();
  decide(subgoal, entered_room);

  // The queue with its priorities, at every check event.
  if (event) {
    TraceRecord q{now_, RecordKind::Queue, 0, "queue at room " + std::to_string(room_) + ":", rows()};
    if (q.queue.empty()) q.text += " empty";
    for (const auto& r : q.queue) {
      q.text += " " + task_name(r.task) + " " + std::string(to_string(r.state)) + " P=" + fixed(r.priority.total()) +
                " (time " + fixed(r.priority.time) + " order " + fixed(r.priority.order) + " position " +
                fixed(r.priority.position) + " f " + fixed(r.priority.feedback) + "; t=" + std::to_string(r.remaining) +
                " O=" + std::to_string(r.order) + " from " + std::to_string(r.from) + " check point " +
                (r.check_point < 0 ? std::string("none") : std::to_string(r.check_point + 1)) + ");";
    }
    if (q.text.back() == ';') q.text.pop_back();
    out_.push_back(std::move(q));
  }

  PlannerDecision d;
  d.active_task = active_;
  d.module = emitted_;
  d.module_changed = module_changed_;
  d.records = std::move(out_);
  out_.clear();
  return d;
}

}  // namespace officebot::planner
