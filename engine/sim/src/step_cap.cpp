#include "officebot/sim/step_cap.hpp"

#include <cmath>
#include <stdexcept>

#include "officebot/world/floor.hpp"

namespace officebot::sim {

DeliveryCapRule delivery_cap_rule(const world::OfficeModel& office, const robot::RobotModel& robot, double step_seconds) {
  const world::FloorArea floor = world::FloorArea::whole(office);
  if (floor.empty()) throw std::invalid_argument("step cap: the office has no floor triangles");
  DeliveryCapRule r;
  r.extent_m = floor.bounds().sizes().sum();
  r.cruise_m_s = kCruiseFraction * robot.max_wheel_speed * robot.wheel_radius;
  if (!(r.cruise_m_s > 0) || !(step_seconds > 0)) throw std::invalid_argument("step cap: the robot cannot move");
  r.crossing_steps = r.extent_m / r.cruise_m_s / step_seconds;
  // Rounded up to whole hundreds so the figure reads well; the 1e-6 keeps 11,500.0000001 at 11,500.
  r.cap = 100 * static_cast<long>(std::ceil(kCrossings * r.crossing_steps / 100.0 - 1e-6));
  return r;
}

long delivery_step_cap(const world::OfficeModel& office, const robot::RobotModel& robot, double step_seconds) {
  return delivery_cap_rule(office, robot, step_seconds).cap;
}

}  // namespace officebot::sim
