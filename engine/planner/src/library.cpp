#include "officebot/planner/library.hpp"

#include <algorithm>
#include <set>

#include "parse.hpp"

namespace officebot::planner {
namespace detail {

long integer_in(const YamlDoc& doc, const YAML::Node& map, std::string_view key, long lo, long hi) {
  const long v = doc.integer(map, key);
  if (v < lo || v > hi) {
    doc.fail(doc.child(map, key), "'" + std::string(key) + "' = " + std::to_string(v) +
                                      " is out of range: expected an integer in [" + std::to_string(lo) + ", " +
                                      std::to_string(hi) + "]");
  }
  return v;
}

long integer_in_or(const YamlDoc& doc, const YAML::Node& map, std::string_view key, long lo, long hi, long fallback) {
  const YAML::Node v = map[std::string(key)];
  return (v.IsDefined() && !v.IsNull()) ? integer_in(doc, map, key, lo, hi) : fallback;
}

namespace {

ModuleStep parse_step(const YamlDoc& doc, const YAML::Node& node) {
  if (!node.IsMap()) doc.fail(node, "expected a module step: a map with keys module, room (and mode for find-objects)");
  const YAML::Node name = doc.child(node, "module");
  const auto module = module_from(doc.as_string(name, "module"));
  if (!module) {
    doc.fail(name, "unknown module '" + name.Scalar() + "' (the planner schedules: go-to-room, find-objects)");
  }
  ModuleStep step;
  step.module = *module;
  if (*module == Module::GoToRoom) {
    doc.expect_map(node, {"module", "room"});
  } else {
    doc.expect_map(node, {"module", "mode", "room"});
    const YAML::Node mode = doc.child(node, "mode");
    const auto m = find_mode_from(doc.as_string(mode, "mode"));
    if (!m) doc.fail(mode, "unknown find-objects mode '" + mode.Scalar() + "' (expected fetch or deliver)");
    step.mode = *m;
  }
  const YAML::Node room = doc.child(node, "room");
  const auto r = room_ref_from(doc.as_string(room, "room"));
  if (!r) doc.fail(room, "unknown room reference '" + room.Scalar() + "' (expected departure or destination)");
  step.room = *r;
  return step;
}

SubTaskItem parse_item(const YamlDoc& doc, const YAML::Node& node) {
  SubTaskItem item;
  item.mark = doc.mark(node);
  if (node.IsMap() && node["use"].IsDefined()) {
    doc.expect_map(node, {"use"});
    item.use = doc.string(node, "use");
    return item;
  }
  doc.expect_map(node, {"name", "modules"});
  item.subtask.name = doc.string(node, "name");
  const YAML::Node modules = doc.child(node, "modules");
  doc.expect_sequence(modules, "module steps");
  if (modules.size() == 0) doc.fail(modules, "sub-task '" + item.subtask.name + "' has no module steps");
  std::set<RoomRef> reached;
  for (const auto& m : modules) {
    const ModuleStep step = parse_step(doc, m);
    // find-objects searches the room the robot is in: a go-to-room to it must come first.
    if (step.module == Module::FindObjects && !reached.contains(step.room)) {
      doc.fail(m, "find-objects in " + std::string(to_string(step.room)) + " must come after go-to-room " +
                      std::string(to_string(step.room)) + " in the same sub-task");
    }
    if (step.module == Module::GoToRoom) {
      reached = {step.room};
    }
    item.subtask.modules.push_back(step);
  }
  return item;
}

}  // namespace

CommandTypeDef parse_command_type(const YamlDoc& doc, const YAML::Node& subtasks, std::string name,
                                  const YAML::Node& at) {
  CommandTypeDef def;
  def.name = std::move(name);
  def.mark = doc.mark(at);
  doc.expect_sequence(subtasks, "sub-tasks");
  if (subtasks.size() == 0) doc.fail(subtasks, "command type '" + def.name + "' has no sub-tasks");
  for (const auto& s : subtasks) def.items.push_back(parse_item(doc, s));
  return def;
}

}  // namespace detail

bool SubTask::picks() const {
  return std::any_of(modules.begin(), modules.end(),
                     [](const ModuleStep& s) { return s.module == Module::FindObjects && s.mode == FindMode::Fetch; });
}

bool SubTask::drops() const {
  return std::any_of(modules.begin(), modules.end(), [](const ModuleStep& s) {
    return s.module == Module::FindObjects && s.mode == FindMode::Deliver;
  });
}

BehaviourLibrary BehaviourLibrary::load(const std::filesystem::path& path) { return from(YamlDoc::load(path)); }

BehaviourLibrary BehaviourLibrary::parse(const std::string& text, std::string name) {
  return from(YamlDoc::parse(text, std::move(name)));
}

BehaviourLibrary BehaviourLibrary::from(const YamlDoc& doc) {
  doc.expect_format("officebot-library", 1);
  const YAML::Node& root = doc.root();
  doc.expect_map(root, {"format", "version", "description", "commands"});
  BehaviourLibrary lib;
  lib.source_ = doc.file();
  lib.version_ = static_cast<int>(detail::integer_in(doc, root, "version", 1, 1000000));
  const YAML::Node commands = doc.child(root, "commands");
  if (!commands.IsMap() || commands.size() == 0) doc.fail(commands, "expected a map of command types under 'commands'");
  for (const auto& kv : commands) {
    const std::string name = doc.as_string(kv.first, "command type");
    doc.expect_map(kv.second, {"description", "subtasks"});
    lib.types_[name] = detail::parse_command_type(doc, doc.child(kv.second, "subtasks"), name, kv.first);
  }
  for (const auto& [name, def] : lib.types_) {
    if (auto problem = lib.check(name)) throw LoadError(problem->first, problem->second);
  }
  return lib;
}

bool BehaviourLibrary::contains(std::string_view type) const { return types_.find(type) != types_.end(); }

std::vector<std::string> BehaviourLibrary::types() const {
  std::vector<std::string> out;
  for (const auto& kv : types_) out.push_back(kv.first);
  return out;
}

namespace {

// A command type expands to a handful of sub-tasks. `use` may repeat a type (deliver = fetch +
// bring), so types that each use the next twice double at every level: thirty of them, a
// kilobyte, would expand to 2^30 sub-tasks (and a walk of every path to as many steps).
constexpr std::size_t kMaxSubTasks = 10'000;

}  // namespace

std::optional<std::pair<SourceMark, std::string>> BehaviourLibrary::check(const std::string& root) const {
  // Depth-first along `use`, keeping the path so that a cycle can be named, and each checked
  // type's number of sub-tasks once expanded (a type used again is not walked again).
  std::vector<std::string> path;
  std::map<std::string, std::size_t, std::less<>> sizes;
  std::optional<std::pair<SourceMark, std::string>> problem;
  auto visit = [&](auto&& self, const std::string& type) -> std::size_t {
    if (const auto it = sizes.find(type); it != sizes.end()) return it->second;
    path.push_back(type);
    std::size_t n = 0;
    for (const auto& item : types_.find(type)->second.items) {
      if (problem) break;
      if (item.use.empty()) {
        ++n;
      } else if (!contains(item.use)) {
        problem = {item.mark, "command type '" + type + "' uses '" + item.use + "', which is not in the library"};
      } else if (std::find(path.begin(), path.end(), item.use) != path.end()) {
        std::string chain;
        for (auto it = std::find(path.begin(), path.end(), item.use); it != path.end(); ++it) chain += *it + " -> ";
        problem = {item.mark, "cycle in the library: " + chain + item.use};
      } else {
        n += self(self, item.use);
      }
      if (!problem && n > kMaxSubTasks) {
        problem = {item.mark, "command type '" + type + "' expands to more than " + std::to_string(kMaxSubTasks) +
                                  " sub-tasks (types that use others again and again?)"};
      }
    }
    path.pop_back();
    sizes.emplace(type, n);
    return n;
  };
  visit(visit, root);
  return problem;
}

void BehaviourLibrary::expand_into(const std::string& type, std::vector<SubTask>& out) const {
  for (const auto& item : types_.find(type)->second.items) {
    if (item.use.empty()) {
      out.push_back(item.subtask);
    } else {
      expand_into(item.use, out);
    }
  }
}

std::vector<SubTask> BehaviourLibrary::expand(std::string_view type) const {
  std::vector<SubTask> out;
  if (auto it = types_.find(type); it != types_.end()) expand_into(it->first, out);
  return out;
}

std::optional<std::string> BehaviourLibrary::define(CommandTypeDef def) {
  BehaviourLibrary next = *this;
  const std::string name = def.name;
  next.types_[name] = std::move(def);
  // A replacement can close a cycle through any type that uses it: check them all.
  for (const auto& kv : next.types_) {
    if (auto problem = next.check(kv.first)) return problem->second;
  }
  next.version_ = version_ + 1;
  *this = std::move(next);
  return std::nullopt;
}

}  // namespace officebot::planner
