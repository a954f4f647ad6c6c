#pragma once
/// \file The default step cap of an episode that runs a task file: what the tasks need, by the
/// planner's own step budgets, so the cap is never what stops a run the planner would continue.
#include "officebot/planner/library.hpp"
#include "officebot/planner/settings.hpp"
#include "officebot/planner/task_file.hpp"

namespace officebot::planner {

/// The step cap of `officebot episode --tasks` and of the `tasks` trial kind when none is given:
///
///   cap = (step of the last scripted event) + Σ over commands Σ over their module steps of the
///         module's budget (go-to-room: go_to_room_budget_steps, find-objects:
///         find_objects_budget_steps),
///
/// the commands being the task file's tasks and every scripted NewCommand, each expanded by the
/// library as it stands when the command arrives (scripted LibraryEdits applied in time order). A
/// command of a type the library lacks costs feedback_timeout_steps (the planner asks the user and
/// waits that long). Each budget is the longest the planner lets a sub-goal run before it gives up
/// on it, so the sum is the longest run without retries. For Table 1 (seven deliveries, four module
/// steps each, budgets 6000 and 1500): 7 × 15,000 = 105,000 steps.
[[nodiscard]] long task_file_step_cap(const TaskFile& tasks, const BehaviourLibrary& library, const PlannerSettings& settings);

}  // namespace officebot::planner
