#include "officebot/planner/abstract_episode.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

namespace officebot::planner {

namespace {

// The running module's outcome: at `due`, report `event` and (go-to-room) arrive in `arrive`.
struct Pending {
  long due = -1;
  PlannerEvent event;
  int arrive = -1;
  int take_from = -1;
};

// The outcome of module `m` started at `step` in `room`: go-to-room arrives after its travel cost,
// or finds the door closed at the halfway step; find-objects delivers after deliver_steps and
// fetches after fetch_steps where an object waits. A go-to-room that travels leaves the robot in
// the corridor meanwhile (`room`).
std::optional<Pending> module_outcome(const ModuleActivation& m, long step, int& room, const AbstractWorld& world,
                                      const std::map<int, bool>& door_open, std::map<int, int>& objects,
                                      const std::vector<ScheduledEvent>& timeline, std::size_t next) {
  if (m.module == Module::GoToRoom) {
    const long cost = world.travel.at(static_cast<std::size_t>(room)).at(static_cast<std::size_t>(m.room));
    const auto door = door_open.find(m.room);
    const bool closed_halfway = [&] {
      // The door's state at the halfway step decides; scripted changes before then count.
      bool open = door == door_open.end() || door->second;
      for (std::size_t k = next; k < timeline.size() && timeline[k].step <= step + cost / 2; ++k) {
        if (const auto* dc = std::get_if<DoorChange>(&timeline[k].event); dc && dc->room == m.room)
          open = dc->open;
      }
      return !open;
    }();
    if (cost > 0) room = kCorridor;
    if (closed_halfway) {
      return Pending{step + std::max(1L, cost / 2), DoorFoundClosed{m.room}, kCorridor, -1};
    } else {
      return Pending{step + std::max(1L, cost), SubGoalAchieved{}, m.room, -1};
    }
  } else if (m.mode == FindMode::Deliver) {
    return Pending{step + world.deliver_steps, SubGoalAchieved{}, -1, -1};
  } else if (objects[m.room] > 0) {
    return Pending{step + world.fetch_steps, SubGoalAchieved{}, -1, m.room};
  }
  return std::nullopt;  // never found: the planner's find-objects budget ends it
}

}  // namespace

AbstractLog run_abstract_episode(Planner& planner, const TaskFile& tasks, const AbstractWorld& world) {
  AbstractLog log;
  const std::vector<ScheduledEvent> timeline = tasks.timeline();
  std::size_t next = 0;
  std::map<int, bool> door_open;  // absent: open
  std::map<int, int> objects;     // objects to fetch per room

  int room = world.start_room;
  std::optional<Pending> pending;

  for (long step = 0; step <= world.max_steps; ++step) {
    CheckInput in{step, room, {}};
    // The module's report first, then the scripted events of this step.
    if (pending && pending->due == step) {
      if (pending->arrive >= 0) room = pending->arrive;
      if (pending->take_from >= 0) --objects[pending->take_from];
      in.events.push_back(pending->event);
      pending.reset();
    }
    for (; next < timeline.size() && timeline[next].step == step; ++next) {
      const ScriptEvent& e = timeline[next].event;
      if (const auto* d = std::get_if<DoorChange>(&e)) door_open[d->room] = d->open;
      if (const auto* m = std::get_if<ObjectMoved>(&e); m && objects[m->from] > 0) {
        --objects[m->from];
        if (m->to != kCorridor) ++objects[m->to];
      }
      if (const auto* c = std::get_if<NewCommand>(&e)) ++objects[c->command.departure];
      if (auto pe = to_planner_event(e)) in.events.push_back(std::move(*pe));
    }
    in.room = room;

    PlannerDecision d = planner.check(in);
    for (auto& r : d.records) {
      if (r.kind == RecordKind::Done) log.completed.push_back(r.task);
      if (r.kind == RecordKind::Failed) log.failed.push_back(r.task);
      log.records.push_back(std::move(r));
    }
    if (d.module_changed) {
      pending.reset();
      if (d.module) {
        const ModuleActivation& m = *d.module;
        const TaskId task = *d.active_task;
        if (std::find(log.started.begin(), log.started.end(), task) == log.started.end()) log.started.push_back(task);
        log.activations.push_back(std::to_string(step) + " t" + std::to_string(task) + " " + to_string(m));
        pending = module_outcome(m, step, room, world, door_open, objects, timeline, next);
      }
    }
    if (planner.finished() && next >= timeline.size()) {
      log.steps = step;
      log.finished = true;
      return log;
    }
  }
  log.steps = world.max_steps;
  return log;
}


OptimalOrder optimal_order(const TaskFile& tasks, const AbstractWorld& world) {
  const std::vector<Command>& t = tasks.tasks;
  if (t.size() > 10) throw std::invalid_argument("optimal_order: " + std::to_string(t.size()) + " tasks (at most 10)");
  const auto rooms = static_cast<int>(world.travel.size());
  const auto cost = [&](int a, int b) -> long {
    if (a < 0 || b < 0 || a >= rooms || b >= rooms) {
      throw std::invalid_argument("optimal_order: room " + std::to_string(std::max(a, b)) + " is outside the travel table");
    }
    return a == b ? 0 : world.travel[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
  };
  std::vector<std::size_t> perm(t.size());
  for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = i;
  OptimalOrder best;
  best.steps = -1;
  do {
    long steps = 0;
    int at = world.start_room;
    for (std::size_t i : perm) {
      steps += cost(at, t[i].departure) + world.fetch_steps + cost(t[i].departure, t[i].destination) + world.deliver_steps;
      at = t[i].destination;
    }
    ++best.orders_tried;
    if (best.steps < 0 || steps < best.steps) {
      best.steps = steps;
      best.order.clear();
      for (std::size_t i : perm) best.order.push_back(t[i].id);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

}  // namespace officebot::planner
