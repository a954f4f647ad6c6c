#pragma once
/// \file The motor primitives: a behaviour's Action, with its parameters, turned into wheel speeds
/// and gripper commands by the control law registered under its name (PrimitiveRegistry).
/// docs/episode.md gives each built-in law; docs/extending.md shows how to register one.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "officebot/behaviour/catalog.hpp"
#include "officebot/behaviour/network.hpp"
#include "officebot/behaviour/vocabulary.hpp"
#include "officebot/perception/propositions.hpp"
#include "officebot/robot/robot.hpp"

namespace officebot::sim {

/// What one step drives.
struct MotorCommand {
  double left = 0, right = 0;          ///< wheel speeds, rad/s
  std::optional<bool> arm_down;        ///< set the arm (nullopt: leave it)
  std::optional<bool> grip_closed;     ///< set the fingers (nullopt: leave them)
  /// Closing happens before the arm moves (grip, then lift); opening after it (lower, then open).
  void apply(robot::Robot& robot) const;
  friend bool operator==(const MotorCommand&, const MotorCommand&) = default;
};

/// What a primitive may read: this step's readings and perception's bearings.
struct PrimitiveInput {
  const robot::SensorReadings& ir;
  const robot::SensorReadings& light;
  const perception::Percept& percept;
};

class MotorPrimitives;

/// What a primitive's control law reads: the action's parameter values (in the order its
/// declaration lists them), this step's input, and the steering aids of MotorPrimitives.
struct PrimitiveCall {
  std::span<const double> parameters;
  const PrimitiveInput& in;
  const MotorPrimitives& motors;       ///< the robot model, ir_distance, side_gap, centring, max_turn
};

/// A motor primitive's control law: this step's command. Must be a pure function of the call,
/// so that an episode stays deterministic for its seed.
using ControlLaw = std::function<MotorCommand(const PrimitiveCall&)>;

/// Motor primitives registered by name (BehaviorTree.CPP's registerNodeType): add(declaration,
/// law), the declaration (name, doc, parameters: behaviour/catalog.hpp) with its control law.
/// Copyable: a downstream project copies builtin() and adds its own (docs/extending.md).
class PrimitiveRegistry : public behaviour::Registry<behaviour::Primitive, ControlLaw> {
 public:
  /// The engine's primitives (register_builtin_primitives into an empty registry, once).
  [[nodiscard]] static const PrimitiveRegistry& builtin();
};

/// Registers the engine's motor primitives (behaviour::builtin_primitives(), with the laws of
/// primitives.cpp; docs/episode.md gives each). Throws std::logic_error when a declaration has no law.
void register_builtin_primitives(PrimitiveRegistry& registry);

/// The primitives of a vocabulary, resolved once by name. Const after construction.
class MotorPrimitives {
 public:
  /// With the engine's registry (PrimitiveRegistry::builtin()). Throws std::invalid_argument when
  /// the vocabulary names a primitive not registered, or one whose parameters differ from its
  /// registered declaration's.
  MotorPrimitives(const behaviour::Primitives& vocabulary, const robot::RobotModel& robot);
  /// With `registry` (a downstream project's); the laws are copied, the registry need not outlive this.
  MotorPrimitives(const behaviour::Primitives& vocabulary, const robot::RobotModel& robot,
                  const PrimitiveRegistry& registry);

  /// The command for `action` (null, or a delegating action: stop).
  [[nodiscard]] MotorCommand execute(const behaviour::Action* action, const PrimitiveInput& in) const;

  /// Distance (m) from an IR sensor to what it sees, from the calibration table; +inf for 0.
  [[nodiscard]] double ir_distance(double reading) const;
  /// m between the body and what one side's IR sensors (side and diagonal) see; infinity: nothing.
  [[nodiscard]] double side_gap(bool right, const PrimitiveInput& in) const;
  /// While a passage is latched: the turn (rad/s, + left) towards the middle between the posts.
  [[nodiscard]] double centring(double centre, double speed, const PrimitiveInput& in) const;
  [[nodiscard]] const robot::RobotModel& robot() const { return robot_; }

  /// Limits of the steering terms (rad/s): a turn term never exceeds this.
  double max_turn = 8.0;

 private:
  std::vector<ControlLaw> laws_;       ///< per vocabulary primitive
  robot::RobotModel robot_;
};

}  // namespace officebot::sim
