#pragma once
// What a delivery or planner episode loads before it runs: the office, the robot model, the module
// set and the perception thresholds, checked to fit together (the task modules exist, perception
// computes every observed proposition, every primitive is implemented). Shared by
// `officebot episode` (cmd_episode.cpp) and the lab's sim-backed trial kinds (trial_kinds.cpp),
// which load one per worker thread and reuse it for every trial there.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "officebot/behaviour/loader.hpp"
#include "officebot/behaviour/module_set.hpp"
#include "officebot/perception/propositions.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/sim/primitives.hpp"
#include "officebot/world/office.hpp"

namespace officebot::trials {

/// The files an episode is assembled from.
struct EpisodeFiles {
  std::filesystem::path office, robot, modules, perception;
  /// Changes to every module's activation form, weights and threshold (none: as the files say).
  behaviour::NetworkOverrides network;
};

/// The module set does not fit an episode: the task modules go-to-room and find-objects are
/// missing, or its vocabulary names a proposition perception does not compute or a primitive
/// the motor primitives do not implement. (Problems inside a file throw LoadError.)
class SetupError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Loaded once; built in place and never moved: the perceiver and the primitives keep references
/// into it. `perceiver` is the one of the first episode; an episode after another needs
/// fresh_perceiver() (a Perceiver is stateful), and its own copy of `modules` (copies share the
/// const networks and own their states).
struct Loaded {
  world::OfficeModel office;
  robot::RobotModel model;
  behaviour::ModuleSet modules;
  perception::PerceptionConfig perception_config;
  std::optional<perception::Perceiver> perceiver;
  std::optional<sim::MotorPrimitives> primitives;

  /// Throws LoadError for a bad file and SetupError when the parts do not fit together.
  explicit Loaded(const EpisodeFiles& files);
  Loaded(const Loaded&) = delete;
  Loaded& operator=(const Loaded&) = delete;

  /// A new Perceiver in `perceiver` (per-episode memory cleared) and a reference to it.
  perception::Perceiver& fresh_perceiver();
};

}  // namespace officebot::trials
