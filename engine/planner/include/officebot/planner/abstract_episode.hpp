#pragma once
/// \file A deterministic abstract episode: the planner driven without a simulator.
///
/// Sub-goals take a number of steps from tables (travel between rooms, fetching, delivering); closed
/// doors and missing objects come from the task file's world events. Used by the tests to compute
/// Table 1's order of execution with and without adjustment, and handy for planner-only studies.
#include <string>
#include <vector>

#include "officebot/planner/planner.hpp"
#include "officebot/planner/task_file.hpp"

namespace officebot::planner {

struct AbstractWorld {
  /// travel[a][b]: steps of go-to-room b from room a (index 0 = corridor); square.
  std::vector<std::vector<long>> travel;
  /// Steps of find-objects fetch / deliver when the object is there.
  long fetch_steps = 50;
  long deliver_steps = 50;
  /// Where the robot starts (0 = corridor).
  int start_room = kCorridor;
  /// The episode ends here if the planner has not finished.
  long max_steps = 100000;
};

struct AbstractLog {
  /// The step at which the planner finished (or max_steps).
  long steps = 0;
  bool finished = false;
  /// Tasks in the order they were first activated / completed / failed.
  std::vector<TaskId> started;
  std::vector<TaskId> completed;
  std::vector<TaskId> failed;
  /// Every module activation: "step task module" e.g. "150 t1 go-to-room 2".
  std::vector<std::string> activations;
  /// Every trace record of the episode.
  std::vector<TraceRecord> records;
};

/// Runs the task file through the planner. Rules: a go-to-room from room a to b takes travel[a][b]
/// steps, the robot is in the corridor meanwhile; if b's door is closed at the halfway step the
/// robot reports DoorFoundClosed there (and stays in the corridor). find-objects fetch takes
/// fetch_steps if the room holds an object (each arriving command puts one at its departure) and
/// never succeeds otherwise (the planner's step budget ends it); deliver takes deliver_steps.
AbstractLog run_abstract_episode(Planner& planner, const TaskFile& tasks, const AbstractWorld& world);

/// The best order of a task file's deliveries by exhaustive search (the optimal baseline): each
/// task in turn goes to its departure, fetches, goes to its destination and delivers, with the
/// abstract world's costs (travel, fetch_steps, deliver_steps; going to the room the robot is in
/// costs nothing). Deadlines do not count: the total of steps is minimised.
struct OptimalOrder {
  long steps = 0;
  std::vector<TaskId> order;   ///< the tasks' ids; ties go to the lexicographically first order
  long orders_tried = 0;       ///< n! for n tasks
};
/// Throws std::invalid_argument for more than 10 tasks (10! orders) or a room outside `travel`.
OptimalOrder optimal_order(const TaskFile& tasks, const AbstractWorld& world);

}  // namespace officebot::planner
