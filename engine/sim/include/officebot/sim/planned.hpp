#pragma once
/// \file The deliberative planner as the episode's sub-goal source (paper §2.2): each step's check
/// phase hands the planner the active module's report and the task file's scripted events, and
/// runs the task module it answers with.
#include <string>
#include <vector>

#include "officebot/planner/planner.hpp"
#include "officebot/planner/task_file.hpp"
#include <cstdint>
#include <string_view>

#include "officebot/sim/delivery.hpp"

namespace officebot::sim {

/// What happened to one task of the task file, judged from the planner and the world.
struct TaskOutcome {
  enum class State : std::uint8_t {
    Pending,                       ///< not finished in time
    Done,
    Failed,
    Refused,
  };
  planner::TaskId task = 0;
  int from = 0, to = 0;
  State state = State::Pending;
  std::string reason;              ///< why it failed or was refused
  long started = 0;                ///< step its first module started (0: never)
  long finished = 0;               ///< step it was done or given up (0: never)
  int object = -1;                 ///< the object it carried
  double object_distance = -1;     ///< after delivery: from the destination's place, metres
};

/// "pending", "done", "failed" or "refused": the word results, traces and reports use.
[[nodiscard]] std::string_view to_string(TaskOutcome::State s);

/// Adapts planner::Planner to SubGoalSource and applies the task file's world events (doors,
/// objects) to the World at their steps.
///
/// Objects: a task's parcel must stand at its departure when its fetch starts. The office has one
/// object per room; when a fetch starts in room k and no free object stands at k's place, the one
/// delivered longest ago (a user has taken it: it is back in the pool), else any object standing
/// at a place that no pending task departs from, is put there. docs/episode.md says more.
class PlannerSubGoals final : public SubGoalSource {
 public:
  PlannerSubGoals(planner::Planner& planner, const planner::TaskFile& tasks, world::World& world,
                  robot::Robot& robot);
  SubGoalUpdate check(const SubGoalCheck& in) override;
  /// No parcel is ever put out in `room` (the fault "object removed": its fetch must fail).
  void withhold_parcels(int room) { withheld_.push_back(room); }

  [[nodiscard]] const planner::Planner& planner() const { return *planner_; }
  /// Per task, in the task file's order (commands arriving later are appended).
  [[nodiscard]] const std::vector<TaskOutcome>& outcomes() const { return outcomes_; }
  /// Every planner record so far, as written to the trace ("kind: text").
  [[nodiscard]] const std::vector<std::string>& log() const { return log_; }

 private:
  void apply_world_event(const planner::ScriptEvent& e);
  void ensure_object_at(int room);
  void settle(long step);
  TaskOutcome* outcome(planner::TaskId id);

  planner::Planner* planner_;
  world::World* world_;
  robot::Robot* robot_;
  std::vector<planner::ScheduledEvent> timeline_;
  std::size_t next_ = 0;
  int last_room_ = 0;
  std::vector<TaskOutcome> outcomes_;
  std::vector<long> delivered_at_;     ///< per object: step of its last delivery (-1: never)
  std::vector<std::string> log_;
  std::vector<int> withheld_;          ///< rooms that get no parcel
  std::optional<planner::TaskId> active_;
  std::optional<SubGoal> running_;     ///< the task module running now
};

struct TasksResult {
  DeliveryResult episode;          ///< steps, path, module sequence of the whole episode
  std::vector<TaskOutcome> tasks;
  int done = 0, failed = 0, refused = 0, pending = 0;
};

/// Runs every task of the task file in one episode, sequenced by the planner (`parts.goals`
/// must be `goals`). Ends when the planner has nothing left and the file's events are used up,
/// or at config.max_steps.
TasksResult run_tasks(DeliveryParts parts, PlannerSubGoals& goals, const DeliveryConfig& config,
                      const std::vector<DeliveryObserver*>& observers = {});

}  // namespace officebot::sim
