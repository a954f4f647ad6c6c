#pragma once
/// \file One episode's step loop: fixed, named phases (Box2D/MuJoCo style).
///
///   sense   -> IR, light, gripper sensor; the camera every `camera_every` steps
///   control -> the controller turns readings into wheel speeds (and gripper commands)
///   act     -> the commands go to the robot
///   physics -> World::step (the only source of simulated time), then the robot's bookkeeping
///   record  -> observers see the step (trace, frames); nothing above writes a file
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "officebot/core/image.hpp"
#include "officebot/core/rng.hpp"
#include "officebot/robot/robot.hpp"

namespace officebot::sim {

/// What the robot sensed in one step.
struct Senses {
  robot::SensorReadings ir{};
  robot::SensorReadings light{};
  bool object_present = false;
  const Image* frame = nullptr;  ///< the camera frame of this step, when one was taken
};

struct Command {
  double left = 0, right = 0;    ///< wheel speeds, rad/s
};

/// A controller: readings in, commands out: the reflex wall follower (reflex.hpp) of `officebot
/// drive`. Deliveries are driven by the behaviour networks in run_delivery (delivery.hpp).
using Controller = std::function<Command(const Senses&)>;

/// Everything known about one step, for observers.
struct StepRecord {
  long step = 0;                 ///< 1-based index of the step just completed
  double time = 0;               ///< simulated seconds at its end
  robot::Pose2 pose;             ///< true pose at the end of the step
  robot::Pose2 odometry;
  Command command;
  Senses senses;                 ///< what was sensed at the start of the step
  int room = 0;                  ///< room id the robot is in (0 = corridor)
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void on_step(const StepRecord& record) = 0;
};

struct EpisodeConfig {
  long steps = 2000;
  std::uint64_t seed = 1;
  int camera_every = 0;          ///< take a frame every k steps (0: never)
};

struct EpisodeResult {
  long steps = 0;
  robot::Pose2 final_pose;
  double path_length = 0;        ///< metres, true pose
  std::vector<Eigen::Vector2d> path;  ///< true positions, one per step (plus the start)
};

/// The parts an episode is assembled from; each can be built alone.
struct EpisodeParts {
  world::World& world;
  robot::Robot& robot;
  robot::CameraPort* camera = nullptr;  ///< optional
};

/// Runs `config.steps` steps. Randomness comes only from streams derived from config.seed
/// ("ir", "light"), so the same seed gives the same episode.
EpisodeResult run_episode(EpisodeParts parts, const Controller& controller, const EpisodeConfig& config,
                          const std::vector<StepObserver*>& observers);

}  // namespace officebot::sim
