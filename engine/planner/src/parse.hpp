#pragma once
// Shared by the planner's loaders: reading a command type's sub-tasks, bounded integers.
#include <string>
#include <string_view>

#include "officebot/core/yaml.hpp"
#include "officebot/planner/library.hpp"

namespace officebot::planner::detail {

/// A `subtasks` list (library file, or a user's library edit in a task file).
CommandTypeDef parse_command_type(const YamlDoc& doc, const YAML::Node& subtasks, std::string name,
                                  const YAML::Node& at);

/// An integer in [lo, hi] at `key` (which must exist unless `fallback` is given through the _or form).
long integer_in(const YamlDoc& doc, const YAML::Node& map, std::string_view key, long lo, long hi);
long integer_in_or(const YamlDoc& doc, const YAML::Node& map, std::string_view key, long lo, long hi, long fallback);

}  // namespace officebot::planner::detail
