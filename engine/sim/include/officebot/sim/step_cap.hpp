#pragma once
/// \file The default step cap of one delivery, derived from the office it runs in (docs/episode.md,
/// "The step cap"): a bigger office gets more steps, the built-in one about the former fixed 12,000.
#include "officebot/robot/robot.hpp"
#include "officebot/world/office.hpp"

namespace officebot::sim {

/// What delivery_step_cap derives its number from (for the docs, the tests and summaries).
struct DeliveryCapRule {
  double extent_m = 0;       ///< width + height of the floor's plan bounding box (its triangles')
  double cruise_m_s = 0;     ///< cruise speed: kCruiseFraction of the robot's top wheel speed × wheel radius
  double crossing_steps = 0; ///< extent / cruise / step length: one rectilinear crossing of the floor
  long cap = 0;              ///< kCrossings × crossing_steps, rounded up to a multiple of 100
};

/// Cruise speed as a fraction of the top wheel speed: the shipped modules travel at 4-5 rad/s of
/// the Khepera II's 20 (forward's default 5 rad/s, 37.5 mm/s).
inline constexpr double kCruiseFraction = 0.25;
/// Crossings per delivery: two trips (to the departure room, then to the destination), each at
/// most one crossing, times 2.5 for what a map-less robot spends besides driving straight (scanning
/// for a door, following walls, leaving a room, backing off, searching for the light). 5 gives the
/// built-in office 11,500 steps, about the fixed cap the paper's experiments were measured with (12,000).
inline constexpr double kCrossings = 5.0;

/// The rule's figures for an office, a robot and a step length (seconds). Throws
/// std::invalid_argument when the office has no floor triangles or the robot cannot move.
[[nodiscard]] DeliveryCapRule delivery_cap_rule(const world::OfficeModel& office, const robot::RobotModel& robot,
                                                double step_seconds);
/// delivery_cap_rule(...).cap: the step cap of `officebot episode --from F --to T` and of the
/// `delivery` trial kind when no --max-steps / max_steps is given.
[[nodiscard]] long delivery_step_cap(const world::OfficeModel& office, const robot::RobotModel& robot, double step_seconds);

}  // namespace officebot::sim
