#pragma once
/// \file The events a check event reacts to, and the scripted events of a task file.
#include <string>
#include <variant>

#include "officebot/planner/command.hpp"
#include "officebot/planner/library.hpp"

namespace officebot::planner {

// --- reported by the sim about the active module ---------------------------------------------
/// The active task module reached its sub-goal (go-to-room: in the room; find-objects: object
/// picked up or put down).
struct SubGoalAchieved {};
/// The robot saw the door of `room` closed (black).
struct DoorFoundClosed {
  int room = 0;
};
/// find-objects gave up: the object is not in the room.
struct ObjectNotFound {};
/// The active module gave up on its sub-goal (the planner also counts its own step budgets).
struct SubGoalTimeout {};

// --- from users (scripted in task files, or live) ------------------------------------------------
struct NewCommand {
  Command command;
};
/// Feedback x of user `user` about task `task`; `steps` is the hold of a Wait (0 = the default).
struct UserFeedback {
  std::string user;
  Feedback x = Feedback::Minor;
  TaskId task = 0;
  long steps = 0;
};
/// Ends a Wait on the task.
struct Release {
  std::string user;
  TaskId task = 0;
};
/// Feedback that changes the library: add a command type, or replace its sequence. Takes effect for
/// commands that arrive afterwards (and for commands waiting for this type).
struct LibraryEdit {
  std::string user;
  CommandTypeDef definition;
};

using PlannerEvent = std::variant<SubGoalAchieved, DoorFoundClosed, ObjectNotFound, SubGoalTimeout, NewCommand,
                                  UserFeedback, Release, LibraryEdit>;

// --- about the world (applied by the sim to the office; the planner never sees them) -------------
/// The door of `room` closes (turns black) or opens.
struct DoorChange {
  int room = 0;
  bool open = false;
};
/// The object to fetch in room `from` is moved to room `to` (0: taken away).
struct ObjectMoved {
  int from = 0;
  int to = 0;
};

using ScriptEvent = std::variant<DoorChange, ObjectMoved, NewCommand, UserFeedback, Release, LibraryEdit>;

}  // namespace officebot::planner
