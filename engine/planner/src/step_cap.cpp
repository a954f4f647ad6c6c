#include "officebot/planner/step_cap.hpp"

#include <algorithm>
#include <variant>

namespace officebot::planner {

long task_file_step_cap(const TaskFile& tasks, const BehaviourLibrary& library, const PlannerSettings& settings) {
  BehaviourLibrary known = library;  // as the planner will know it: scripted edits in time order
  long last_event = 0;
  long work = 0;
  for (const ScheduledEvent& e : tasks.timeline()) {
    last_event = std::max(last_event, e.step);
    if (const auto* edit = std::get_if<LibraryEdit>(&e.event)) {
      (void)known.define(edit->definition);  // a refused edit leaves the library as it was, as in the planner
    } else if (const auto* command = std::get_if<NewCommand>(&e.event)) {
      const std::vector<SubTask> subtasks = known.expand(command->command.type);
      if (subtasks.empty()) work += settings.feedback_timeout_steps;
      for (const SubTask& s : subtasks) {
        for (const ModuleStep& m : s.modules) {
          work += m.module == Module::GoToRoom ? settings.go_to_room_budget_steps : settings.find_objects_budget_steps;
        }
      }
    }
  }
  return last_event + work;
}

}  // namespace officebot::planner
