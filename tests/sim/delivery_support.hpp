#pragma once
// Runs real delivery episodes (Bullet + OSMesa + OpenCV + behaviour networks) for the sim tests.
#include <memory>
#include <sstream>
#include <string>

#include "officebot/behaviour/loader.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/planner/library.hpp"
#include "officebot/planner/settings.hpp"
#include "officebot/sim/delivery.hpp"
#include "officebot/sim/planned.hpp"
#include "support/paths.hpp"

namespace officebot::sim::test {

/// The shipped office, robot, module set and perception file, loaded once.
struct Assets {
  world::OfficeModel office = world::load_office(officebot::test::asset("office/office.yaml"));
  robot::RobotModel khepera = robot::load_robot(officebot::test::asset("robots/khepera2.yaml"));
  behaviour::ModuleSet modules = behaviour::load_module_set(officebot::test::asset("networks/paper.yaml"));
  perception::PerceptionConfig perception =
      perception::load_perception_config(officebot::test::asset("networks/perception.yaml"));
};

inline const Assets& assets() {
  static const Assets a;
  return a;
}

/// The parts of one episode from a start pose of the office, each fresh: for tests that call
/// run_delivery or run_tasks themselves (with their own camera port or config).
struct Rig {
  world::World world{assets().office};
  robot::Robot robot;
  render::OsmesaCamera camera{assets().office};
  perception::DoorDetector detector{assets().office, assets().khepera, assets().perception.detector};
  perception::Perceiver perceiver{assets().modules.vocabulary(), assets().khepera, assets().perception};
  behaviour::ModuleSet modules = assets().modules;  // copies share the model, own their state
  MotorPrimitives primitives{modules.vocabulary().primitives, assets().khepera};

  explicit Rig(const std::string& start = "corridor") : robot(assets().khepera, world, pose_of(start)) {}
  /// The episode's parts with `goals`, seen through `port` (default: the OSMesa camera).
  DeliveryParts parts(SubGoalSource& goals, robot::CameraPort* port = nullptr) {
    return {world, robot, port != nullptr ? *port : camera, detector, perceiver, modules, primitives, goals};
  }

 private:
  static robot::Pose2 pose_of(const std::string& start) {
    const auto* s = assets().office.start(start);
    return {s->pose.x(), s->pose.y(), s->pose.z()};
  }
};

struct Run {
  DeliveryResult result;
  std::string trace;
};

/// One delivery from `start` (a start pose name of the office) with its own world and camera.
inline Run deliver(int from, int to, std::uint64_t seed, long max_steps, const std::string& start = "corridor",
                   StepProfile* profile = nullptr, int camera_every = 1) {
  Rig rig(start);
  FixedSubGoals goals = FixedSubGoals::delivery(from, to);
  std::ostringstream text;
  DeliveryCsvTrace trace(text);
  DeliveryConfig config;
  config.seed = seed;
  config.max_steps = max_steps;
  config.profile = profile;
  config.camera_every = camera_every;
  Run run;
  run.result = run_delivery(rig.parts(goals), {from, to}, config, {&trace});
  run.trace = text.str();
  return run;
}

struct PlannedRun {
  TasksResult result;
  std::vector<std::string> log;
};

/// A task file's text through the shipped planner in one episode from the corridor start
/// (`adjustment` overrides the planner file's switch).
inline PlannedRun run_tasks_text(const std::string& text, std::uint64_t seed, long max_steps, bool adjustment = true) {
  Rig rig;
  planner::PlannerSettings settings = planner::PlannerSettings::load(officebot::test::asset("library/planner.yaml"));
  settings.adjustment = adjustment;
  planner::Planner plan(settings, planner::BehaviourLibrary::load(officebot::test::asset("library/library.yaml")),
                        {1, 2, 3, 4});
  const planner::TaskFile tasks = planner::TaskFile::parse(text, "inline.yaml");
  PlannerSubGoals goals(plan, tasks, rig.world, rig.robot);
  DeliveryConfig config;
  config.seed = seed;
  config.max_steps = max_steps;
  PlannedRun run;
  run.result = run_tasks(rig.parts(goals), goals, config);
  run.log = goals.log();
  return run;
}

}  // namespace officebot::sim::test
