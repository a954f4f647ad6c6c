#include "officebot/sim/reflex.hpp"

#include <algorithm>

namespace officebot::sim {

Command follow_left_wall(const Senses& senses, const WallFollowerParams& p) {
  const auto& ir = senses.ir;
  const double front = std::max(ir[2], ir[3]);
  const double left = std::max(ir[0], ir[1]);
  if (front > p.front_block || ir[1] > 2.5 * p.target) return {p.speed, -p.speed};  // blocked: turn right
  if (left <= 0.0) return {p.search_turn * p.speed, p.speed};                     // no wall: arc left
  // Too close to the wall (reading above target): steer right, i.e. speed up the left wheel.
  const double e = std::clamp((left - p.target) / p.target, -1.0, 1.0);
  return {p.speed * (1.0 + p.gain * e), p.speed * (1.0 - p.gain * e)};
}

}  // namespace officebot::sim
