#include "officebot/sim/planned.hpp"

#include "officebot/world/floor.hpp"

#include <algorithm>
#include <limits>

namespace officebot::sim {
namespace {

SubGoal to_subgoal(const planner::ModuleActivation& a) {
  SubGoal g;
  g.room = a.room;
  if (a.module == planner::Module::GoToRoom) {
    g.module = "go-to-room";
  } else {
    g.module = "find-objects";
    g.mode = a.mode == planner::FindMode::Fetch ? "fetch" : "deliver";
  }
  return g;
}

}  // namespace

PlannerSubGoals::PlannerSubGoals(planner::Planner& planner, const planner::TaskFile& tasks, world::World& world,
                                 robot::Robot& robot)
    : planner_(&planner), world_(&world), robot_(&robot), timeline_(tasks.timeline()) {
  delivered_at_.assign(world.office().objects.size(), -1);
}

std::string_view to_string(TaskOutcome::State s) {
  switch (s) {
    case TaskOutcome::State::Pending: return "pending";
    case TaskOutcome::State::Done: return "done";
    case TaskOutcome::State::Failed: return "failed";
    case TaskOutcome::State::Refused: return "refused";
  }
  return "pending";
}

TaskOutcome* PlannerSubGoals::outcome(planner::TaskId id) {
  for (auto& o : outcomes_) {
    if (o.task == id) return &o;
  }
  return nullptr;
}

void PlannerSubGoals::apply_world_event(const planner::ScriptEvent& e) {
  const auto& office = world_->office();
  if (const auto* d = std::get_if<planner::DoorChange>(&e)) {
    const int r = office.room_index(d->room);
    if (r >= 0) world_->set_door_open(r, d->open);
    log_.push_back("world: door of room " + std::to_string(d->room) + (d->open ? " opens" : " closes"));
  } else if (const auto* m = std::get_if<planner::ObjectMoved>(&e)) {
    // The free object at `from`'s place goes to `to`'s place, or out of the office (to = 0).
    const int src = place_of_room(office, m->from);
    if (src < 0) return;
    const Eigen::Vector2d at = office.places[src].position;
    for (std::size_t o = 0; o < office.objects.size(); ++o) {
      if (world_->object_carried(static_cast<int>(o))) continue;
      const Eigen::Vector3d p = world_->object_pose(static_cast<int>(o)).translation();
      if ((p.head<2>() - at).norm() > office.places[src].radius) continue;
      const int dst = m->to > 0 ? place_of_room(office, m->to) : -1;
      const Eigen::Vector2d to = dst >= 0 ? office.places[dst].position : world::off_floor_point(office, static_cast<int>(o));
      world_->set_object_pose(static_cast<int>(o), Eigen::Isometry3d(Eigen::Translation3d(to.x(), to.y(), 0.0)));
      log_.push_back("world: the object in room " + std::to_string(m->from) + " is moved " +
                     (m->to > 0 ? "to room " + std::to_string(m->to) : std::string("away")));
      return;
    }
  }
}

void PlannerSubGoals::ensure_object_at(int room) {
  const auto& office = world_->office();
  const int place = place_of_room(office, room);
  if (place < 0 || std::find(withheld_.begin(), withheld_.end(), room) != withheld_.end()) return;
  const auto& pl = office.places[place];
  const auto free_at = [&](int o, const world::Place& p) {
    if (world_->object_carried(o)) return false;
    return (world_->object_pose(o).translation().head<2>() - p.position).norm() <= p.radius;
  };
  const int n = static_cast<int>(office.objects.size());
  for (int o = 0; o < n; ++o) {
    if (free_at(o, pl)) return;
  }
  // The longest-delivered object (a user took it); else one at a place no pending task departs from.
  int pick = -1;
  long oldest = std::numeric_limits<long>::max();
  for (int o = 0; o < n; ++o) {
    if (delivered_at_[o] >= 0 && delivered_at_[o] < oldest && !world_->object_carried(o)) {
      oldest = delivered_at_[o];
      pick = o;
    }
  }
  if (pick < 0) {
    for (int o = 0; o < n && pick < 0; ++o) {
      if (world_->object_carried(o)) continue;
      bool needed = false;
      for (const auto& row : planner_->rows()) {
        const int p = place_of_room(office, row.from);
        if (row.from != room && p >= 0 && free_at(o, office.places[p])) needed = true;
      }
      if (!needed) pick = o;
    }
  }
  if (pick < 0) return;
  delivered_at_[pick] = -1;
  world_->set_object_pose(pick, Eigen::Isometry3d(Eigen::Translation3d(pl.position.x(), pl.position.y(), 0.0)));
  log_.push_back("world: a parcel is put out under the light of room " + std::to_string(room) + " (object " +
                 office.objects[pick].id + ")");
}

SubGoalUpdate PlannerSubGoals::check(const SubGoalCheck& in) {
  SubGoalUpdate up;
  const std::size_t log_before = log_.size();
  // The room the planner hears: the believed room, except while go-to-room runs and has not yet
  // reached its goal (clear of the doorway, at-goal-room): a robot still in the doorway would make
  // the planner call the sub-goal achieved and start find-objects too early.
  bool achieved = false;
  for (const auto& e : in.events) achieved = achieved || e.kind == SubGoalEvent::Kind::Achieved;
  const bool going = running_ && running_->module == "go-to-room" && !achieved;
  if (in.room >= 0 && !going) last_room_ = in.room;
  planner::CheckInput ci{in.step, last_room_, {}};
  // The active module's report first, then the scripted events due by now.
  for (const auto& e : in.events) {
    if (e.kind == SubGoalEvent::Kind::Achieved) ci.events.emplace_back(planner::SubGoalAchieved{});
    if (e.kind == SubGoalEvent::Kind::DoorClosed) ci.events.emplace_back(planner::DoorFoundClosed{e.room});
  }
  for (; next_ < timeline_.size() && timeline_[next_].step <= in.step; ++next_) {
    const auto& ev = timeline_[next_].event;
    apply_world_event(ev);
    if (const auto* nc = std::get_if<planner::NewCommand>(&ev)) {
      outcomes_.push_back({nc->command.id, nc->command.departure, nc->command.destination, TaskOutcome::State::Pending, "", 0, 0, -1, -1});
    }
    if (auto pe = planner::to_planner_event(ev)) ci.events.push_back(std::move(*pe));
  }

  const planner::PlannerDecision d = planner_->check(ci);
  for (const auto& r : d.records) log_.push_back(std::string(planner::to_string(r.kind)) + ": " + r.text);
  active_ = d.active_task;
  // Outcomes first: a parcel just delivered is taken by its user before a fetch here starts.
  settle(in.step);
  if (d.module) {
    up.active = to_subgoal(*d.module);
    if (d.module_changed && d.module->module == planner::Module::FindObjects && d.module->mode == planner::FindMode::Fetch) {
      ensure_object_at(d.module->room);
    }
  }
  up.changed = d.module_changed;
  if (d.module_changed) running_ = up.active;
  up.finished = planner_->finished() && next_ >= timeline_.size();
  up.records.assign(log_.begin() + static_cast<long>(log_before), log_.end());
  return up;
}

// Bookkeeping of outcomes from the planner's lists and the world's objects.
void PlannerSubGoals::settle(long step) {
  const auto& office = world_->office();
  if (active_) {
    if (auto* o = outcome(*active_); o != nullptr && o->started == 0) o->started = step;
  }
  const int held = robot_->gripper().held;
  if (held >= 0 && active_) {
    if (auto* o = outcome(*active_)) o->object = held;
  }
  for (planner::TaskId id : planner_->completed()) {
    auto* o = outcome(id);
    if (o == nullptr || o->state == TaskOutcome::State::Done) continue;
    o->state = TaskOutcome::State::Done;
    o->finished = step;
    const int place = place_of_room(office, o->to);
    if (o->object >= 0 && place >= 0) {
      const Eigen::Vector2d at = world_->object_pose(o->object).translation().head<2>();
      o->object_distance = (at - office.places[place].position).norm();
      delivered_at_[o->object] = step;
      // The user takes it (it leaves the floor: the gripper must not fetch it again here); it
      // is back in the pool ensure_object_at draws from.
      if (!world_->object_carried(o->object)) {
        const Eigen::Vector2d away = world::off_floor_point(office, o->object);
        world_->set_object_pose(o->object, Eigen::Isometry3d(Eigen::Translation3d(away.x(), away.y(), 0.0)));
        log_.push_back("world: the user of task " + std::to_string(o->task) + " takes " + office.objects[o->object].id +
                       " in room " + std::to_string(o->to));
      }
    }
  }
  for (const auto& [id, why] : planner_->failed()) {
    auto* o = outcome(id);
    if (o == nullptr || o->state == TaskOutcome::State::Failed) continue;
    o->state = TaskOutcome::State::Failed;
    o->reason = why;
    o->finished = step;
  }
  for (const auto& [cmd, why] : planner_->refused()) {
    auto* o = outcome(cmd.id);
    if (o == nullptr || o->state == TaskOutcome::State::Refused) continue;
    o->state = TaskOutcome::State::Refused;
    o->reason = why;
    o->finished = step;
  }
}

TasksResult run_tasks(DeliveryParts parts, PlannerSubGoals& goals, const DeliveryConfig& config,
                      const std::vector<DeliveryObserver*>& observers) {
  TasksResult out;
  // No single task for the loop to judge: the planner's outcomes count.
  out.episode = run_delivery(parts, DeliveryTask{}, config, observers);
  out.tasks = goals.outcomes();
  for (const auto& t : out.tasks) {
    if (t.state == TaskOutcome::State::Done) ++out.done;
    if (t.state == TaskOutcome::State::Failed) ++out.failed;
    if (t.state == TaskOutcome::State::Refused) ++out.refused;
    if (t.state == TaskOutcome::State::Pending) ++out.pending;
  }
  out.episode.success = out.episode.finished && out.pending == 0 && out.failed == 0 && out.refused == 0;
  out.episode.outcome = std::to_string(out.done) + " of " + std::to_string(out.tasks.size()) + " tasks done, " +
                        std::to_string(out.failed) + " failed, " + std::to_string(out.refused) + " refused" +
                        (out.episode.finished ? "" : " (step cap reached)");
  return out;
}

}  // namespace officebot::sim
