#pragma once
/// \file The planner's parameters: weights of Eq. (3)-(4), the Eq. (5) threshold, f(S) per feedback,
/// the deadline unit, the queue length, timeouts, step budgets and the adjustment switch.
///
/// File format `officebot-planner/1` (assets/library/planner.yaml; every key in docs/planner.md).
/// The defaults below are those of the shipped file.
#include <filesystem>
#include <string>

namespace officebot::planner {

struct PlannerSettings {
  /// Sequence adjustment: the position bonus of Eq. (4) and the switches of Eq. (5). false is the
  /// paper's "without adjustment" baseline: plain priority order (Eq. (3) plus feedback).
  bool adjustment = true;

  /// Steps per deadline unit: a deadline of 2 is due 2 * 1000 steps after the command arrives
  /// (32 s at the default 32 ms step).
  long deadline_unit_steps = 1000;
  /// The largest deadline in units; t_max = max_deadline * deadline_unit_steps normalises t_i.
  long max_deadline = 5;
  /// The queue holds at most this many commands (Q = {q_i : i < max_queue}); also O_max.
  int max_queue = 10;

  /// Eq. (3): P_i = w_time (1 - t_i / t_max) + w_order (1 - O_i / O_max).
  double w_time = 1.0;
  double w_order = 0.1;
  /// Eq. (4): bonus when From(i) is the robot's room.
  double w_position = 0.3;

  /// f(S) for the last Critical / Minor feedback on a task (Eq. (4)).
  double f_critical = 10.0;
  double f_minor = -0.5;
  /// A Wait without a duration holds the task this many steps; 0 = until the user releases it.
  long wait_steps = 0;
  /// A command of a type missing from the library waits this long for feedback, then is refused.
  long feedback_timeout_steps = 1000;

  /// Eq. (5): switch to a task that starts in the robot's room only if the task in progress has
  /// more remaining time than this (steps).
  long switch_slack_steps = 500;
  /// Objects the robot can hold at once (the Khepera II gripper holds one).
  int carry_capacity = 1;

  /// After an exception (door closed, object not found, sub-goal timeout) the task is retried no
  /// earlier than this many steps later (a closed door's room is avoided as long) ...
  long retry_delay_steps = 300;
  /// ... and reported failed at its max_attempts-th exception.
  int max_attempts = 3;
  /// Steps a module may run without reaching its sub-goal: go-to-room -> sub-goal timeout,
  /// find-objects -> object not found.
  long go_to_room_budget_steps = 6000;
  long find_objects_budget_steps = 1500;

  /// Reads `format: officebot-planner/1`; absent keys keep the defaults above; throws LoadError.
  static PlannerSettings load(const std::filesystem::path& path);
  static PlannerSettings parse(const std::string& text, std::string name);
};

}  // namespace officebot::planner
