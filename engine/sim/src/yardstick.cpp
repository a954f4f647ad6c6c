#include "officebot/sim/yardstick.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "officebot/sim/delivery.hpp"

namespace officebot::sim {

double cruise_speed(const behaviour::ModuleSet& modules, const robot::RobotModel& robot) {
  const auto& primitives = modules.vocabulary().primitives;
  double wheel = 0;
  for (const auto& m : modules.modules()) {
    for (const auto& b : m.network.behaviours()) {
      const auto& a = b.action;
      if (a.delegates() || a.primitive >= primitives.size()) continue;
      const auto& p = primitives[a.primitive];
      // forward and follow_wall drive both wheels at `speed` (follow_wall steers about it); the
      // others turn, or slow with the bearing (docs/networks.md).
      if (p.name != "forward" && p.name != "follow_wall") continue;
      const auto k = p.parameter("speed");
      if (k && *k < a.parameters.size()) wheel = std::max(wheel, a.parameters[*k]);
    }
  }
  return std::min(wheel, robot.max_wheel_speed) * robot.wheel_radius;
}

world::OracleConfig oracle_config(const robot::RobotModel& robot, const std::vector<bool>& doors_open) {
  world::OracleConfig c;
  c.radius = robot.radius;
  c.height = robot.height;
  c.doors_open = doors_open;
  return c;
}

DeliveryYardstick delivery_yardstick(const world::Oracle& oracle, const world::OfficeModel& office,
                                     const Eigen::Vector2d& start, int from, int to, double cruise, double step) {
  const int pf = place_of_room(office, from), pt = place_of_room(office, to);
  if (pf < 0 || pt < 0) {
    throw std::invalid_argument("no place in room " + std::to_string(pf < 0 ? from : to) + " for the oracle");
  }
  const world::OraclePath path =
      oracle.shortest_path({start, office.places[static_cast<std::size_t>(pf)].position,
                            office.places[static_cast<std::size_t>(pt)].position});
  DeliveryYardstick y;
  y.reachable = path.reachable;
  y.cruise_speed = cruise;
  y.step = step;
  for (const auto& leg : path.legs) {
    y.snapped_m = std::max({y.snapped_m, leg.snapped_from, leg.snapped_to});
    if (!leg.reachable && y.why.empty()) y.why = leg.why;
  }
  if (y.reachable) {
    y.fetch_m = path.legs[0].length;
    y.deliver_m = path.legs[1].length;
    y.length_m = path.length_m;
    if (cruise > 0 && step > 0) y.steps = y.length_m / (cruise * step);
    y.polyline = path.polyline;
  }
  return y;
}

double ratio(double driven, double oracle) {
  return oracle > 0 ? driven / oracle : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace officebot::sim
