#pragma once
/// \file The motor primitives (assets/networks/primitives.yaml): a behaviour's Action, with its
/// parameters, turned into wheel speeds and gripper commands. docs/episode.md gives each control law.
#include <array>
#include <cstdint>
#include <optional>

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

/// The primitives of a vocabulary, resolved once by name. Const after construction.
class MotorPrimitives {
 public:
  /// Throws std::invalid_argument when the vocabulary names a primitive not implemented here,
  /// or one whose parameters differ from those documented in docs/networks.md.
  MotorPrimitives(const behaviour::Primitives& vocabulary, const robot::RobotModel& robot);

  /// The command for `action` (null, or a delegating action: stop).
  [[nodiscard]] MotorCommand execute(const behaviour::Action* action, const PrimitiveInput& in) const;

  /// Distance (m) from an IR sensor to what it sees, from the calibration table; +inf for 0.
  [[nodiscard]] double ir_distance(double reading) const;

  /// Limits of the steering terms (rad/s): a turn term never exceeds this.
  double max_turn = 8.0;

 private:
  enum class Kind : std::uint8_t { Stop, Forward, Turn, FollowWall, ApproachBearing, FollowLight, ArmDown, ArmUp, Grip, Release };
  [[nodiscard]] MotorCommand follow_wall(const behaviour::Action& a, const PrimitiveInput& in) const;
  /// m between the body and what one side's IR sensors (side and diagonal) see; infinity: nothing.
  [[nodiscard]] double side_gap(bool right, const PrimitiveInput& in) const;
  /// While a passage is latched: the turn (rad/s, + left) towards the middle between the posts.
  [[nodiscard]] double centring(double centre, double speed, const PrimitiveInput& in) const;
  [[nodiscard]] MotorCommand approach(const behaviour::Action& a, const PrimitiveInput& in) const;
  [[nodiscard]] MotorCommand follow_light(const behaviour::Action& a, const PrimitiveInput& in) const;

  std::vector<Kind> kinds_;            ///< per vocabulary primitive
  robot::RobotModel robot_;
};

}  // namespace officebot::sim
