#include "officebot/planner/priority.hpp"

#include <algorithm>

namespace officebot::planner {

Priority priority(const PlannerSettings& s, long remaining_steps, int order_rank, bool from_here, double f) {
  Priority p;
  // Eq. (3): remaining time and order, each normalised by its possible maximum; an overdue task's
  // remaining time counts as 0, a task due beyond t_max as t_max.
  const double t_max = static_cast<double>(s.max_deadline) * static_cast<double>(s.deadline_unit_steps);
  const double t = std::clamp(static_cast<double>(remaining_steps), 0.0, t_max);
  p.time = s.w_time * (1.0 - t / t_max);
  p.order = s.w_order * (1.0 - static_cast<double>(order_rank) / static_cast<double>(s.max_queue));
  // Eq. (4): the robot's state S (its room) and the feedback f(S).
  p.position = (s.adjustment && from_here) ? s.w_position : 0.0;
  p.feedback = f;
  return p;
}

}  // namespace officebot::planner
