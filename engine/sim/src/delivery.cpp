#include "officebot/sim/delivery.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "officebot/core/rng.hpp"
#include "officebot/sim/faults.hpp"

namespace officebot::sim {

// --- sub-goals --------------------------------------------------------------------------------

std::vector<behaviour::Binding> SubGoal::bindings() const {
  if (module == "go-to-room") return {{"room", std::to_string(room)}};
  if (module == "find-objects") return {{"mode", mode}};
  return {};
}

perception::Target SubGoal::target() const {
  perception::Target t;
  t.room = room;
  if (module == "go-to-room") t.kind = perception::Target::Kind::GoToRoom;
  if (module == "find-objects") {
    t.kind = perception::Target::Kind::FindObjects;
    t.deliver = mode == "deliver";
  }
  return t;
}

std::string SubGoal::label() const {
  std::string s = module;
  if (!mode.empty()) {
    s += ' ';
    s += mode;
  }
  s += ' ';
  s += std::to_string(room);
  return s;
}

FixedSubGoals::FixedSubGoals(std::vector<SubGoal> goals, SubGoalBudgets budgets)
    : goals_(std::move(goals)), budgets_(budgets) {}

FixedSubGoals FixedSubGoals::delivery(int from, int to, SubGoalBudgets budgets) {
  return FixedSubGoals({{"go-to-room", from, ""},
                        {"find-objects", from, "fetch"},
                        {"go-to-room", to, ""},
                        {"find-objects", to, "deliver"}},
                       budgets);
}

SubGoalUpdate FixedSubGoals::check(const SubGoalCheck& in) {
  SubGoalUpdate out;
  if (!failure_.empty()) {
    out.finished = true;
    out.failure = failure_;
    return out;
  }
  if (!started_) {
    started_ = true;
    next_ = 0;
    since_ = in.step;
    out.changed = true;
    if (!goals_.empty()) out.records.push_back("activate " + goals_[0].label());
  }
  bool achieved = false;
  for (const SubGoalEvent& e : in.events) {
    if (next_ >= goals_.size()) break;
    switch (e.kind) {
      case SubGoalEvent::Kind::Achieved:
        out.records.push_back("achieved " + goals_[next_].label());
        ++next_;
        since_ = in.step;
        achieved = true;
        out.changed = true;
        if (next_ < goals_.size()) out.records.push_back("activate " + goals_[next_].label());
        break;
      case SubGoalEvent::Kind::DoorClosed:
        // A fixed list cannot replan; the planner will.
        out.records.push_back("door of room " + std::to_string(e.room) + " found closed (fixed list: carry on)");
        break;
      case SubGoalEvent::Kind::LeftRoom:
        if (next_ > 0 && goals_[next_ - 1].module == "go-to-room" && goals_[next_ - 1].room == goals_[next_].room) {
          out.records.push_back("left room " + std::to_string(e.room) + " during " + goals_[next_].label());
          --next_;
          since_ = in.step;
          out.changed = true;
          out.records.push_back("activate " + goals_[next_].label());
        }
        break;
    }
  }
  // The budget of the active goal (docs/planner.md §6's wording): over it, the list gives up.
  if (!achieved && next_ < goals_.size()) {
    const SubGoal& g = goals_[next_];
    const long budget = g.module == "go-to-room" ? budgets_.go_to_room : budgets_.find_objects;
    if (budget > 0 && in.step - since_ >= budget) {
      const std::string room = std::to_string(g.room);
      failure_ = g.module == "find-objects" && g.mode == "fetch"
                     ? "object not found in room " + room + " within " + std::to_string(budget) + " steps"
                     : g.label() + ": sub-goal not reached within " + std::to_string(budget) + " steps";
      out.records.push_back("gave up: " + failure_);
      out.failure = failure_;
      out.finished = true;
      return out;
    }
  }
  if (next_ < goals_.size()) out.active = goals_[next_];
  out.finished = next_ >= goals_.size();
  return out;
}

// --- helpers ----------------------------------------------------------------------------------

int object_of_room(const world::OfficeModel& office, int room) {
  for (std::size_t i = 0; i < office.objects.size(); ++i) {
    const auto& p = office.objects[i].position;
    if (office.room_at({p.x(), p.y()}) == room) return static_cast<int>(i);
  }
  return -1;
}

int place_of_room(const world::OfficeModel& office, int room) {
  for (std::size_t i = 0; i < office.places.size(); ++i) {
    if (office.places[i].room == room) return static_cast<int>(i);
  }
  return -1;
}

// --- the episode ------------------------------------------------------------------------------

DeliveryEpisode::DeliveryEpisode(DeliveryParts parts, const DeliveryTask& task, const DeliveryConfig& config)
    : parts_(parts),
      config_(config),
      ir_noise_(Rng(config.seed).derive("ir")),
      light_noise_(Rng(config.seed).derive("light")),
      before_(parts.modules.vocabulary().propositions.size()) {
  const world::OfficeModel& office = parts_.world.office();
  // DeliveryTask{} names no single task: the sub-goal source judges (planner episodes).
  judged_ = task.from != 0 || task.to != 0;
  result_.object = judged_ ? object_of_room(office, task.from) : -1;
  place_ = judged_ ? place_of_room(office, task.to) : -1;
  if (judged_ && result_.object < 0) throw std::invalid_argument("room " + std::to_string(task.from) + " has no object to fetch");
  if (judged_ && place_ < 0) throw std::invalid_argument("room " + std::to_string(task.to) + " has no place to deliver to");
  result_.place_radius = judged_ ? office.places[place_].radius : 0.0;
  // Parameters of domain "rooms" (go-to-room's room) take this office's room ids, whatever they are.
  std::vector<std::string> room_ids;
  for (const auto& r : office.rooms) room_ids.push_back(std::to_string(r.id));
  parts_.modules.set_domain("rooms", std::move(room_ids));

  result_.final_pose = parts_.robot.pose();
  result_.path.emplace_back(result_.final_pose.x, result_.final_pose.y);
  was_held_ = parts_.robot.gripper().held >= 0;
  if (config_.camera_every < 1) throw std::invalid_argument("camera_every must be at least 1");
  ended_ = config_.max_steps < 1;
}

void DeliveryEpisode::lap(StepProfile::Phase phase) {
  if (config_.profile == nullptr) return;
  const auto now = std::chrono::steady_clock::now();
  config_.profile->seconds[phase] += std::chrono::duration<double>(now - lap_start_).count();
  lap_start_ = now;
}

void DeliveryEpisode::sense(bool framed, perception::SensorInput& in) {
  in.ir = parts_.robot.read_ir(ir_noise_);
  in.light = parts_.robot.read_light(light_noise_);
  const robot::GripperState& g = parts_.robot.gripper();
  in.arm_down = g.arm_down;
  in.grip_closed = g.closed;
  in.object_present = g.object_present;
  in.odometry = parts_.robot.odometry();
  lap(StepProfile::Sensors);
  if (framed) {
    parts_.camera.capture_into(parts_.world.scene(), parts_.robot.camera_pose(), parts_.robot.model().camera, frame_);
    if (config_.profile != nullptr) ++config_.profile->frames;
  }
  lap(StepProfile::Camera);
}

void DeliveryEpisode::perceive(bool framed, perception::SensorInput& in) {
  if (framed) {
    findings_ = parts_.detector.detect(frame_);
    frame_odometry_ = in.odometry;
  }
  lap(StepProfile::Detect);
  in.findings = &findings_;
  in.fresh_frame = framed;
  in.frame_odometry = frame_odometry_;
  parts_.perceiver.update(in);
  lap(StepProfile::Perceive);
}

bool DeliveryEpisode::check(const perception::SensorInput& in, DeliveryRecord& rec) {
  const auto& vocab = parts_.modules.vocabulary().propositions;
  SubGoalCheck check;
  check.step = step_;
  check.room = parts_.perceiver.percept().room;
  if (active_) {
    const auto index = parts_.modules.find(active_->module);
    bool achieved = index.has_value();
    if (index) {
      behaviour::PropositionTable truth = parts_.perceiver.propositions();
      vocab.derive(truth);
      for (behaviour::PropositionId g : parts_.modules.module(*index).sub_goal()) achieved = achieved && truth[g];
    }
    if (achieved) check.events.push_back({SubGoalEvent::Kind::Achieved, active_->room});
    // Finding objects away from the room (believed elsewhere for kLeftRoomSteps in a row).
    away_steps_ = !achieved && active_->module == "find-objects" && check.room >= 0 && check.room != active_->room
                      ? away_steps_ + 1
                      : 0;
    if (away_steps_ == kLeftRoomSteps) check.events.push_back({SubGoalEvent::Kind::LeftRoom, active_->room});
    const auto closed = vocab.find("door-closed");
    if (!achieved && active_->module == "go-to-room" && closed && parts_.perceiver.propositions()[*closed]) {
      if (!door_closed_reported_) check.events.push_back({SubGoalEvent::Kind::DoorClosed, active_->room});
      door_closed_reported_ = true;
    }
  }
  SubGoalUpdate update = parts_.goals.check(check);
  for (auto& r : update.records) rec.events.push_back(std::move(r));
  if (!update.failure.empty()) result_.failure = update.failure;
  if (update.changed) {
    active_ = update.active;
    door_closed_reported_ = false;
    away_steps_ = 0;
    if (active_) {
      parts_.modules.activate(active_->module, active_->bindings());
      parts_.perceiver.set_target(active_->target());
      result_.modules.push_back({step_, active_->label()});
    } else {
      parts_.modules.deactivate();
      parts_.perceiver.set_target({});
    }
    // The propositions are relative to the target: perceive again for the new one.
    parts_.perceiver.update(in);
  }
  return update.finished;
}

void DeliveryEpisode::record(const behaviour::Decision& decision, const perception::SensorInput& in, bool finished,
                             DeliveryRecord& rec, const std::vector<DeliveryObserver*>& observers) {
  const world::OfficeModel& office = parts_.world.office();
  const auto& vocab = parts_.modules.vocabulary().propositions;
  rec.time = parts_.world.time();
  rec.pose = parts_.robot.pose();
  rec.odometry = parts_.robot.odometry();
  rec.room = office.room_at({rec.pose.x, rec.pose.y});
  rec.believed_room = parts_.perceiver.percept().room;
  rec.subgoal = active_ ? active_->label() : "";
  if (decision.module) {
    const auto& m = parts_.modules.module(*decision.module);
    rec.module = m.name();
    rec.behaviour = m.network.behaviour(*decision.behaviour).name;
    rec.why = std::string(decision.why);
  }
  rec.ir = in.ir;
  rec.light = in.light;
  rec.modules = &parts_.modules;
  rec.percept = &parts_.perceiver.percept();
  rec.frame = &frame_;
  rec.last = finished || step_ == config_.max_steps;
  const behaviour::PropositionTable& now = parts_.modules.propositions();
  for (behaviour::PropositionId p = 0; p < vocab.size(); ++p) {
    if (now[p] == before_[p]) continue;
    if (!rec.changed.empty()) rec.changed += ' ';
    rec.changed += (now[p] ? '+' : '-');
    rec.changed += vocab.name(p);
  }
  before_ = now;
  const bool held = parts_.robot.gripper().held >= 0;
  rec.held = held;
  if (held != was_held_) {
    const int obj = held ? parts_.robot.gripper().held : -1;
    rec.events.push_back(held ? "gripped " + office.objects[obj].id : std::string("released"));
  }
  was_held_ = held;
  const Eigen::Vector2d at(rec.pose.x, rec.pose.y);
  result_.path_length += (at - result_.path.back()).norm();
  result_.path.push_back(at);
  result_.path_module.push_back(active_ ? static_cast<int>(result_.modules.size()) - 1 : -1);
  for (DeliveryObserver* o : observers) o->on_step(rec);
}

bool DeliveryEpisode::step(const std::vector<DeliveryObserver*>& observers) {
  if (ended_) return false;
  ++step_;
  if (config_.profile != nullptr) lap_start_ = std::chrono::steady_clock::now();
  DeliveryRecord rec;
  rec.step = step_;
  perception::SensorInput in;
  const bool framed = (step_ - 1) % config_.camera_every == 0;
  // The world's faults for this step (doors, light, people) before anything senses it.
  if (config_.faults != nullptr) config_.faults->before_step(step_, parts_.robot, rec.events);
  sense(framed, in);
  perceive(framed, in);
  // Check: does the active module's goal hold? The source answers what runs now.
  const bool finished = check(in, rec);
  lap(StepProfile::Check);
  // Decide.
  const behaviour::Decision& decision = parts_.modules.step(parts_.perceiver.propositions());
  result_.selection_work += decision.work;
  lap(StepProfile::Networks);
  // Act.
  rec.command = finished ? MotorCommand{}
                         : parts_.primitives.execute(decision.action, {in.ir, in.light, parts_.perceiver.percept()});
  rec.command.apply(parts_.robot);
  lap(StepProfile::Act);
  // Physics.
  parts_.world.step();
  parts_.robot.after_step();
  lap(StepProfile::Physics);
  record(decision, in, finished, rec, observers);
  lap(StepProfile::Record);
  if (config_.profile != nullptr) ++config_.profile->steps;
  result_.steps = step_;
  result_.final_pose = rec.pose;
  if (finished) result_.finished = true;
  ended_ = finished || step_ >= config_.max_steps;
  return !ended_;
}

DeliveryResult DeliveryEpisode::finish() {
  const world::OfficeModel& office = parts_.world.office();
  DeliveryResult& result = result_;
  if (!judged_) {
    result.success = result.finished && result.failure.empty();
    result.outcome = !result.failure.empty() ? "gave up: " + result.failure
                     : result.finished      ? "the sub-goal source has nothing left to do"
                                            : "step cap " + std::to_string(config_.max_steps) + " reached";
    return std::move(result);
  }
  // Judge from the world: the departure room's object, released, within the place's radius.
  const Eigen::Isometry3d obj = parts_.world.object_pose(result.object);
  result.object_position = obj.translation().head<2>();
  result.object_distance = (result.object_position - office.places[place_].position).norm();
  const bool carried = parts_.world.object_carried(result.object);
  result.success = result.finished && result.failure.empty() && !carried && result.object_distance <= result.place_radius;
  char text[200];
  if (result.success) {
    std::snprintf(text, sizeof text, "delivered: %s released %.3f m from %s (radius %.3f m)",
                  office.objects[result.object].id.c_str(), result.object_distance, office.places[place_].id.c_str(),
                  result.place_radius);
  } else if (!result.failure.empty()) {
    std::snprintf(text, sizeof text, "gave up: %s", result.failure.c_str());
  } else if (!result.finished) {
    std::snprintf(text, sizeof text, "step cap %ld reached during %s", config_.max_steps,
                  result.modules.empty() ? "nothing" : result.modules.back().label.c_str());
  } else {
    std::snprintf(text, sizeof text, "sub-goals done but %s is %s %.3f m from %s (radius %.3f m)",
                  office.objects[result.object].id.c_str(), carried ? "still held," : "", result.object_distance,
                  office.places[place_].id.c_str(), result.place_radius);
  }
  result.outcome = text;
  return std::move(result);
}

DeliveryResult run_delivery(DeliveryParts parts, const DeliveryTask& task, const DeliveryConfig& config,
                            const std::vector<DeliveryObserver*>& observers) {
  DeliveryEpisode episode(parts, task, config);
  while (episode.step(observers)) {
  }
  return episode.finish();
}

// --- trace ------------------------------------------------------------------------------------

namespace {

// A CSV field: quoted when it holds a comma, a quote or a line break.
void field(std::string& line, const std::string& s) {
  line += ',';
  if (s.find_first_of(",\"\n") == std::string::npos) {
    line += s;
    return;
  }
  line += '"';
  for (char c : s) {
    if (c == '"') line += '"';
    line += c;
  }
  line += '"';
}

}  // namespace

DeliveryCsvTrace::DeliveryCsvTrace(std::ostream& out) : out_(out) {
  out_ << "step,time,x,y,theta,odo_x,odo_y,odo_theta,room,believed_room,subgoal,module,behaviour,left,right,"
          "held,light_max,door_bearing,exit_bearing,passing,door_x,door_y,exit_x,exit_y,activations,changed,events\n";
}

void DeliveryCsvTrace::on_step(const DeliveryRecord& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%ld,%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,%d", r.step, r.time, r.pose.x, r.pose.y,
                r.pose.theta, r.odometry.x, r.odometry.y, r.odometry.theta, r.room, r.believed_room);
  line_ = buf;
  field(line_, r.subgoal);
  field(line_, r.module);
  field(line_, r.behaviour);
  std::snprintf(buf, sizeof buf, ",%.3f,%.3f,%d,%.1f", r.command.left, r.command.right, r.held ? 1 : 0,
                r.percept != nullptr ? r.percept->light_max : 0.0);
  line_ += buf;
  // Perception's numbers: bearings (rad), the passage latch, door estimates (odometry frame, m).
  const auto number = [&](const std::optional<double>& v, const char* format) {
    if (v) {
      std::snprintf(buf, sizeof buf, format, *v);
      line_ += buf;
    } else {
      line_ += ',';
    }
  };
  const perception::Percept none;
  const perception::Percept& pc = r.percept != nullptr ? *r.percept : none;
  number(pc.door, ",%.4f");
  number(pc.exit, ",%.4f");
  line_ += pc.passing ? ",1" : ",0";
  number(pc.door_at ? std::optional<double>(pc.door_at->x()) : std::nullopt, ",%.4f");
  number(pc.door_at ? std::optional<double>(pc.door_at->y()) : std::nullopt, ",%.4f");
  number(pc.exit_at ? std::optional<double>(pc.exit_at->x()) : std::nullopt, ",%.4f");
  number(pc.exit_at ? std::optional<double>(pc.exit_at->y()) : std::nullopt, ",%.4f");
  // Activations of every module that ran this step: module/behaviour=value;...
  std::string acts;
  if (r.modules != nullptr) {
    const auto& set = *r.modules;
    for (std::size_t m = 0; m < set.modules().size(); ++m) {
      const auto& mod = set.module(m);
      if (mod.role == behaviour::ModuleRole::Task && set.active_task() != m) continue;
      const auto& report = set.report(m);
      for (std::size_t b = 0; b < report.behaviours.size(); ++b) {
        std::snprintf(buf, sizeof buf, "%s%s/%s=%.3f", acts.empty() ? "" : ";", mod.name().c_str(),
                      mod.network.behaviour(static_cast<behaviour::BehaviourId>(b)).name.c_str(),
                      report.behaviours[b].activation);
        acts += buf;
      }
    }
  }
  field(line_, acts);
  field(line_, r.changed);
  std::string ev;
  for (const auto& e : r.events) ev += (ev.empty() ? "" : "; ") + e;
  field(line_, ev);
  line_ += '\n';
  out_ << line_;
}

}  // namespace officebot::sim
