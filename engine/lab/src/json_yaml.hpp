#pragma once
// YAML <-> JSON for experiment params, and the merging of variant overrides (internal).
#include <string_view>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

namespace officebot::lab::detail {

/// Plain scalars become null, bool, integer or double when they read as one; quoted ones stay strings.
nlohmann::json to_json(const YAML::Node& node);

/// A new map: base's entries, then override's (maps merge recursively, anything else replaces).
/// The nodes are shared, not copied, so their source marks survive for error messages.
YAML::Node merge(const YAML::Node& base, const YAML::Node& override_);

/// Sets `value` at a dotted path inside the map `root` (making the maps on the way).
void set_path(YAML::Node root, std::string_view path, const YAML::Node& value);

}  // namespace officebot::lab::detail
