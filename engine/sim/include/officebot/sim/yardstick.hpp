#pragma once
/// \file The yardstick of a delivery: the path oracle's shortest path (world/oracle.hpp) from the
/// start to the departure room's place (the fetch) and on to the destination room's place (the
/// delivery), and the steps it takes at the robot's own cruise speed. The robot never sees it;
/// results report the driven length and steps over it (docs/experiments.md, "The path oracle").
#include <string>
#include <vector>

#include <Eigen/Core>

#include "officebot/behaviour/module_set.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/world/office.hpp"
#include "officebot/world/oracle.hpp"

namespace officebot::sim {

/// The robot's cruise speed, m/s: the fastest wheel speed its behaviours drive straight ahead
/// with (the `speed` of every `forward` and `follow_wall` action of the module set: navigate's
/// corridor travel, 6 rad/s in assets/networks/navigate.yaml), clamped to the robot's
/// max_wheel_speed, times its wheel radius. Khepera II with the paper's modules: 6 x 0.0075 =
/// 0.045 m/s. 0 when no behaviour drives forward.
[[nodiscard]] double cruise_speed(const behaviour::ModuleSet& modules, const robot::RobotModel& robot);

/// The oracle's config for a robot: its radius and height, default cell and margin.
[[nodiscard]] world::OracleConfig oracle_config(const robot::RobotModel& robot, const std::vector<bool>& doors_open = {});

struct DeliveryYardstick {
  bool reachable = false;              ///< both legs have a free path
  double fetch_m = 0;                  ///< start -> departure place, metres (0 when unreachable)
  double deliver_m = 0;                ///< departure place -> destination place
  double length_m = 0;                 ///< fetch_m + deliver_m
  double cruise_speed = 0;             ///< m/s (cruise_speed())
  double step = 0;                     ///< seconds per step (PhysicsConfig::step, 0.032)
  double steps = 0;                    ///< length_m / (cruise_speed * step); 0 when unreachable or no speed
  double snapped_m = 0;                ///< largest distance a place or the start was moved to a free cell
  std::string why;                     ///< unreachable: the first failing leg's reason
  std::vector<Eigen::Vector2d> polyline;
};

/// The yardstick of delivering from room `from` to room `to` starting at `start`. Throws
/// std::invalid_argument when a room has no place (as run_delivery does).
[[nodiscard]] DeliveryYardstick delivery_yardstick(const world::Oracle& oracle, const world::OfficeModel& office,
                                                   const Eigen::Vector2d& start, int from, int to, double cruise_speed,
                                                   double step);

/// Driven over oracle (path_ratio, steps_ratio); NaN when the oracle's value is 0.
[[nodiscard]] double ratio(double driven, double oracle);

}  // namespace officebot::sim
