#pragma once
/// \file A reflex controller on the IR sensors: follows the wall on its left. It drives `officebot
/// drive` and the step loop's tests; deliveries are driven by the behaviour networks (delivery.hpp).
#include "officebot/sim/step.hpp"

namespace officebot::sim {

struct WallFollowerParams {
  double speed = 8.0;        ///< rad/s of both wheels when the way is clear (60 mm/s)
  double target = 300;       ///< wanted reading of the left sensors (about 30 mm from the wall)
  double gain = 0.6;         ///< steering per unit of relative error
  double front_block = 250;  ///< a front reading above this turns the robot right on the spot
  double search_turn = 0.45; ///< with no wall on the left: left wheel at this fraction (arc left)
};

/// Left-hand wall following: keep sensors 0 (left) and 1 (front-left) at `target`.
[[nodiscard]] Command follow_left_wall(const Senses& senses, const WallFollowerParams& params = {});

}  // namespace officebot::sim
