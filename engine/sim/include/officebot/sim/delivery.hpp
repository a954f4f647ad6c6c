#pragma once
/// \file One delivery episode: the robot fetches the object under the departure room's light and
/// puts it down under the destination room's light, driven by the behaviour networks.
///
/// Each step has fixed, named phases:
///
///   sense     -> IR, light, gripper sensor, and a camera frame (every camera_every-th step)
///   perceive  -> door detection on a fresh frame (between frames the last one's findings); the
///                Perceiver sets the propositions
///   check     -> the sub-goal source (a delivery's fixed list, or the planner) hears whether the
///                active module's goal holds and answers which task module runs, bound how
///   decide    -> ModuleSet::step: the behaviour networks and their arbitration
///   act       -> the winning behaviour's motor primitive becomes wheel and gripper commands
///   physics   -> World::step (the only source of simulated time), then the robot's bookkeeping
///   record    -> observers see the step; nothing above writes a file
///
/// The true pose is used only for the record and to judge success, never for the propositions.
#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <ostream>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "officebot/behaviour/module_set.hpp"
#include "officebot/core/image.hpp"
#include "officebot/core/rng.hpp"
#include "officebot/perception/doors.hpp"
#include "officebot/perception/propositions.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/sim/primitives.hpp"
#include "officebot/world/world.hpp"

namespace officebot::sim {

/// One sub-goal: a task module with its binding (the planner's ModuleActivation in other words).
struct SubGoal {
  std::string module;                  ///< "go-to-room" or "find-objects"
  int room = 0;                        ///< go-to-room: the room to reach; find-objects: the room searched
  std::string mode;                    ///< find-objects: "fetch" or "deliver" ("" otherwise)
  /// The module's parameter bindings: go-to-room {room}, find-objects {mode}.
  [[nodiscard]] std::vector<behaviour::Binding> bindings() const;
  /// What perception's propositions are relative to.
  [[nodiscard]] perception::Target target() const;
  /// "go-to-room 2", "find-objects fetch 2".
  [[nodiscard]] std::string label() const;
  friend bool operator==(const SubGoal&, const SubGoal&) = default;
};

/// What the episode reports to the sub-goal source about the active module.
struct SubGoalEvent {
  enum class Kind : std::uint8_t {
    Achieved,        ///< the active task module's goal propositions all hold
    DoorClosed,      ///< go-to-room saw the wanted door closed (door-closed); `room` is its target
    /// find-objects runs but the robot has believed itself outside its room (`room`) for
    /// kLeftRoomSteps steps in a row (it followed another room's light through a doorway, or
    /// started in a doorway taken for the room): the room has to be reached again.
    LeftRoom,
  };
  Kind kind = Kind::Achieved;
  int room = 0;
  friend bool operator==(const SubGoalEvent&, const SubGoalEvent&) = default;
};

/// Steps in a row find-objects may run with the robot believing itself outside its room before
/// the episode reports SubGoalEvent::LeftRoom (about 2 s: a belief flickering in a doorway is not it).
inline constexpr long kLeftRoomSteps = 60;

/// The check phase's input (the planner's CheckInput: step, room, events).
struct SubGoalCheck {
  long step = 0;
  int room = -1;                       ///< where the robot believes it is (0 corridor, -1 unknown)
  std::vector<SubGoalEvent> events;
};

/// The check phase's answer (the planner's PlannerDecision).
struct SubGoalUpdate {
  std::optional<SubGoal> active;       ///< the task module to run now (nullopt: none)
  bool changed = false;                ///< (re)started this step: reset its network and perception's target
  bool finished = false;               ///< nothing is left to do: the episode ends after this step
  std::vector<std::string> records;    ///< single-line sentences for the trace's events column
  /// Why the source gave up (finished is then true): "object not found in room 2 within 1500 steps".
  std::string failure;
};

/// Who sequences the task modules: a delivery's fixed list (FixedSubGoals, below), or the
/// deliberative planner (engine/planner) through its adapter, PlannerSubGoals (planned.hpp).
class SubGoalSource {
 public:
  virtual ~SubGoalSource() = default;
  /// Called once per step, in the check phase; the first call (step 1) has no events.
  virtual SubGoalUpdate check(const SubGoalCheck& in) = 0;
};

/// Steps a sub-goal of a fixed list may run before the list gives up (0: no limit). The same
/// keys and meaning as the planner's `budgets` (docs/planner.md §6); a fixed list cannot retry.
struct SubGoalBudgets {
  long go_to_room = 0;                 ///< go-to-room: "go-to-room 2: sub-goal not reached within N steps"
  long find_objects = 0;               ///< fetch: "object not found in room 2 within N steps"; deliver: not reached
};

/// A fixed sequence of sub-goals: each one is replaced by the next when it is achieved.
class FixedSubGoals final : public SubGoalSource {
 public:
  explicit FixedSubGoals(std::vector<SubGoal> goals, SubGoalBudgets budgets = {});
  /// go-to-room(from), find-objects(fetch, from), go-to-room(to), find-objects(deliver, to).
  [[nodiscard]] static FixedSubGoals delivery(int from, int to, SubGoalBudgets budgets = {});
  /// With budgets, a sub-goal still not achieved after its budget's steps ends the list: the
  /// update is finished with the reason in `failure` (and a "gave up: ..." record).
  /// On LeftRoom, find-objects is replaced by the go-to-room of its room before it (when the list
  /// has one): the room is reached again, then find-objects runs anew.
  SubGoalUpdate check(const SubGoalCheck& in) override;
  [[nodiscard]] const std::vector<SubGoal>& goals() const { return goals_; }

 private:
  std::vector<SubGoal> goals_;
  SubGoalBudgets budgets_;
  std::size_t next_ = 0;               ///< index of the active goal once started
  bool started_ = false;
  long since_ = 0;                     ///< step the active goal started
  std::string failure_;
};

class Faults;

/// The delivery whose outcome run_delivery judges from the world. Both rooms 0: no single task
/// (the sub-goal source keeps its own outcomes, as the planner's adapter does).
struct DeliveryTask {
  int from = 0;                        ///< departure room (its object is fetched)
  int to = 0;                          ///< destination room (delivered under its light)
};

/// Where the time of the control steps goes (`officebot bench`): wall seconds per phase, summed
/// over the steps, measured with std::chrono::steady_clock at the phases' borders.
struct StepProfile {
  enum Phase : std::uint8_t {
    Sensors,     ///< IR and light rays, gripper, odometry
    Camera,      ///< the camera frame: draw and read-back (CameraPort::capture_into)
    Detect,      ///< DoorDetector::detect (OpenCV)
    Perceive,    ///< Perceiver::update: the propositions
    Check,       ///< the sub-goal check (with a planner: Planner::check)
    Networks,    ///< ModuleSet::step: the behaviour networks and arbitration
    Act,         ///< the motor primitive
    Physics,     ///< World::step (4 Bullet sub-steps) and the robot's bookkeeping
    Record,      ///< the step's record and the observers (trace, video)
    kPhases
  };
  static constexpr std::array<const char*, kPhases> kNames{"sensors", "camera", "detect", "perceive", "check",
                                                           "networks", "act", "physics", "record"};
  std::array<double, kPhases> seconds{};
  long steps = 0;
  long frames = 0;  ///< camera frames taken
};

struct DeliveryConfig {
  long max_steps = 12000;              ///< step cap (32 ms each: 6.4 simulated minutes)
  std::uint64_t seed = 1;              ///< every random stream derives from it ("ir", "light")
  /// A camera frame (and door detection) every this many steps, from the first; between frames
  /// perception reads the last frame's findings from the pose it was taken at. Default every
  /// step; the paper's experiments take 4 (docs/performance.md, "The camera rate").
  int camera_every = 1;
  StepProfile* profile = nullptr;      ///< when set, the phases' times are added to it
  /// When set, the world's faults (sim/faults.hpp) are applied at the start of every step and
  /// their records join the step's events; nullptr: the world changes only as the episode does.
  Faults* faults = nullptr;
};

/// Everything known about one step, for observers; valid during on_step only.
struct DeliveryRecord {
  long step = 0;                       ///< 1-based
  double time = 0;                     ///< simulated seconds at the end of the step
  robot::Pose2 pose;                   ///< true pose at the end of the step (trace only)
  robot::Pose2 odometry;
  int room = 0;                        ///< true room at the end of the step (trace only; 0 corridor)
  int believed_room = -1;              ///< perception's belief
  std::string subgoal;                 ///< active sub-goal's label ("" when none)
  std::string module;                  ///< the winning module ("" when none fired)
  std::string behaviour;               ///< its selected behaviour
  std::string why;                     ///< the arbitration rule's reason
  MotorCommand command;
  robot::SensorReadings ir{}, light{};
  const behaviour::ModuleSet* modules = nullptr;  ///< for activations (reports of this step)
  const perception::Percept* percept = nullptr;
  std::string changed;                 ///< propositions that changed this step: "+door-seen -in-corridor"
  std::vector<std::string> events;     ///< sub-goal records, gripper events
  bool held = false;                   ///< the gripper holds an object
  /// The camera frame of this step's sense phase, as perception got it (160 x 120 RGB by default).
  const Image* frame = nullptr;
  bool last = false;                   ///< the episode ends after this step (finished, or the step cap)
};

class DeliveryObserver {
 public:
  virtual ~DeliveryObserver() = default;
  virtual void on_step(const DeliveryRecord& record) = 0;
};

/// The parts a delivery episode is assembled from; each can be built alone.
struct DeliveryParts {
  world::World& world;
  robot::Robot& robot;
  robot::CameraPort& camera;
  const perception::DoorDetector& detector;
  perception::Perceiver& perceiver;
  behaviour::ModuleSet& modules;
  const MotorPrimitives& primitives;
  SubGoalSource& goals;
};

struct ModuleStart {
  long step = 0;                       ///< first step it ran
  std::string label;                   ///< SubGoal::label()
  friend bool operator==(const ModuleStart&, const ModuleStart&) = default;
};

struct DeliveryResult {
  long steps = 0;
  bool finished = false;               ///< the sub-goal source ran out of sub-goals
  bool success = false;                ///< finished, and the departure room's object stands released within the destination's place radius
  std::string outcome;                 ///< one sentence: why it succeeded or failed
  std::string failure;                 ///< the sub-goal source's reason when it gave up ("" otherwise)
  std::vector<ModuleStart> modules;    ///< the module sequence
  std::vector<Eigen::Vector2d> path;   ///< true positions: the start, then one per step
  std::vector<int> path_module;        ///< per step: index into `modules` of the sub-goal active then (-1: none)
  double path_length = 0;              ///< metres
  int object = -1;                     ///< index of the departure room's object
  Eigen::Vector2d object_position{0, 0};
  double object_distance = 0;          ///< from the destination place, metres
  double place_radius = 0;
  robot::Pose2 final_pose;
  std::uint64_t selection_work = 0;    ///< Σ over steps of behaviour::Decision::work
};

/// One delivery in progress, stepped by its caller (Box2D's b2World_Step: the caller owns the
/// loop). Each step() runs the phases of this file's header once and tells the observers;
/// finish() judges the episode from the world. The parts must outlive it.
class DeliveryEpisode {
 public:
  /// Throws std::invalid_argument when the task's rooms have no object or place, or when
  /// config.camera_every < 1.
  DeliveryEpisode(DeliveryParts parts, const DeliveryTask& task, const DeliveryConfig& config);
  /// One control step; false once the episode has ended (the sub-goal source finished, or
  /// config.max_steps): then step() does nothing and finish() gives the result.
  bool step(const std::vector<DeliveryObserver*>& observers = {});
  [[nodiscard]] bool ended() const { return ended_; }
  /// The result: success and the outcome judged from the world (the object's place), once.
  DeliveryResult finish();

 private:
  void sense(bool framed, perception::SensorInput& in);
  void perceive(bool framed, perception::SensorInput& in);
  /// The check phase: the active module's goal and events, the source's answer; true when the
  /// source has finished.
  bool check(const perception::SensorInput& in, DeliveryRecord& rec);
  void record(const behaviour::Decision& decision, const perception::SensorInput& in, bool finished,
              DeliveryRecord& rec, const std::vector<DeliveryObserver*>& observers);
  /// Phase times (config.profile): adds the time since the last lap to phase p.
  void lap(StepProfile::Phase phase);

  DeliveryParts parts_;
  DeliveryConfig config_;
  DeliveryResult result_;
  bool judged_ = false;                ///< a single task: the world judges its success
  int place_ = -1;                     ///< the destination's place (judged tasks)
  Rng ir_noise_, light_noise_;
  Image frame_;
  behaviour::PropositionTable before_;
  std::optional<SubGoal> active_;
  bool door_closed_reported_ = false;
  long away_steps_ = 0;                ///< find-objects running while believed outside its room
  bool was_held_ = false;
  perception::Findings findings_;
  robot::Pose2 frame_odometry_;        ///< the odometry when findings_' frame was taken
  std::chrono::steady_clock::time_point lap_start_;
  long step_ = 0;                      ///< steps done
  bool ended_ = false;
};

/// Runs one delivery until the sub-goal source finishes or `config.max_steps`: a
/// DeliveryEpisode stepped to its end. Deterministic for a seed. Throws std::invalid_argument
/// when the task's rooms have no object or place.
DeliveryResult run_delivery(DeliveryParts parts, const DeliveryTask& task, const DeliveryConfig& config,
                            const std::vector<DeliveryObserver*>& observers = {});

/// trace.csv of a delivery: a header, then one row per step (docs/episode.md lists the columns).
/// Fixed precision, so equal episodes give byte-identical files.
class DeliveryCsvTrace final : public DeliveryObserver {
 public:
  explicit DeliveryCsvTrace(std::ostream& out);
  void on_step(const DeliveryRecord& record) override;

 private:
  std::ostream& out_;
  std::string line_;
};

/// The object standing in room `room` at the start (index into OfficeModel::objects), or -1.
[[nodiscard]] int object_of_room(const world::OfficeModel& office, int room);
/// The first place of room `room` (index into OfficeModel::places), or -1.
[[nodiscard]] int place_of_room(const world::OfficeModel& office, int room);

}  // namespace officebot::sim
