#pragma once
/// \file The behaviour library (§2.2): command type -> sub-tasks -> behaviour-module sequences.
///
/// File format `officebot-library/1` (docs/planner.md). A command type lists sub-tasks; each
/// sub-task is either a list of module steps or `use: <type>`, which inlines that type's sub-tasks
/// (so "deliver" = "fetch" + "bring"). Unknown modules, unknown `use` targets and cycles of `use`
/// are refused at load with the line.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "officebot/core/error.hpp"
#include "officebot/planner/command.hpp"

namespace officebot {
class YamlDoc;
}

namespace officebot::planner {

/// One behaviour-module activation of a sub-task: the module and its parameters.
struct ModuleStep {
  Module module = Module::GoToRoom;
  RoomRef room = RoomRef::Departure;
  /// Only for find-objects.
  FindMode mode = FindMode::Fetch;
  bool operator==(const ModuleStep&) const = default;
};

/// A sub-task d_j of a decomposed command: a named sequence of module steps (never empty).
struct SubTask {
  std::string name;
  std::vector<ModuleStep> modules;
  /// Where the sub-task starts: the room of its first module.
  [[nodiscard]] RoomRef place() const { return modules.front().room; }
  /// The sub-task picks an object up (holds find-objects fetch) and so needs a free gripper slot.
  [[nodiscard]] bool picks() const;
  /// The sub-task puts an object down (holds find-objects deliver).
  [[nodiscard]] bool drops() const;
  bool operator==(const SubTask&) const = default;
};

/// One entry of a command type's `subtasks` list: a sub-task, or `use` of another type.
struct SubTaskItem {
  /// Non-empty: inline the sub-tasks of this command type.
  std::string use;
  SubTask subtask;
  SourceMark mark;
};

/// A command type as written in the library (or taught by a user's feedback).
struct CommandTypeDef {
  std::string name;
  std::vector<SubTaskItem> items;
  SourceMark mark;
};

class BehaviourLibrary {
 public:
  BehaviourLibrary() = default;
  /// Reads `format: officebot-library/1`; throws LoadError naming file and line.
  static BehaviourLibrary load(const std::filesystem::path& path);
  static BehaviourLibrary parse(const std::string& text, std::string name);

  [[nodiscard]] bool contains(std::string_view type) const;
  /// The command type's sub-tasks with every `use` inlined; empty when the type is unknown.
  [[nodiscard]] std::vector<SubTask> expand(std::string_view type) const;
  /// Adds the type, or replaces it if it exists (user feedback that changes the library). Returns
  /// the reason when the definition is refused (a `use` of an unknown type, or a cycle); the
  /// library is then unchanged. A successful change bumps version().
  std::optional<std::string> define(CommandTypeDef def);
  /// The library's revision: the file's `version`, plus one for each accepted change.
  [[nodiscard]] int version() const { return version_; }
  [[nodiscard]] std::vector<std::string> types() const;
  [[nodiscard]] const std::string& source() const { return source_; }

 private:
  static BehaviourLibrary from(const YamlDoc& doc);
  /// The first `use` of an unknown type or cycle reachable from `root`, as a message.
  [[nodiscard]] std::optional<std::pair<SourceMark, std::string>> check(const std::string& root) const;
  void expand_into(const std::string& type, std::vector<SubTask>& out) const;

  std::map<std::string, CommandTypeDef, std::less<>> types_;
  int version_ = 1;
  std::string source_;
};

}  // namespace officebot::planner
