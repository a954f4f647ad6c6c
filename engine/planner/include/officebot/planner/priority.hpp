#pragma once
/// \file Eq. (3) and Eq. (4): a task's priority, term by term.
#include "officebot/planner/settings.hpp"

namespace officebot::planner {

/// The terms of P'_i = P_i + position + f, with P_i = time + order (Eq. (3)).
struct Priority {
  /// w_time (1 - min(t_i, t_max) / t_max), t_i = remaining steps (0 once overdue).
  double time = 0;
  /// w_order (1 - O_i / O_max), O_i = arrival rank in the queue (1 = oldest), O_max = max_queue.
  double order = 0;
  /// Eq. (4): w_position when From(i) is the robot's room and adjustment is on; else 0.
  double position = 0;
  /// Eq. (4): f(S), the priority set by feedback (f_critical, f_minor or 0).
  double feedback = 0;
  [[nodiscard]] double base() const { return time + order; }
  [[nodiscard]] double total() const { return time + order + position + feedback; }
};

/// Eq. (3)-(4) for one task. `remaining_steps` may be negative (overdue); `order_rank` counts from 1.
[[nodiscard]] Priority priority(const PlannerSettings& s, long remaining_steps, int order_rank, bool from_here,
                                double f);

}  // namespace officebot::planner
