#pragma once
// The trial parameter `office: {corridor: L, rooms: 5, seed: 3}`: a generated office named by its
// parameters (engine/world/generate.hpp), usable in params, variants and sweeps (office.seed) of
// the delivery and tasks kinds, beside the experiment's top-level `office: FILE`, which it
// overrides (docs/office.md, "Generated offices"; docs/experiments.md §2).
#include <optional>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "officebot/core/yaml.hpp"
#include "officebot/world/generate.hpp"

namespace officebot::trials {

/// The spec of `params.office` when it is a map, checked at load: keys corridor (straight, L, T, U),
/// rooms (an integer the shape holds) and seed (an integer >= 0, default 1); doc.fail at the bad
/// node. nullopt when params has no `office`.
[[nodiscard]] std::optional<world::OfficeSpec> office_param(const YamlDoc& doc, const YAML::Node& params);

/// The same from a trial's (validated) params; nullopt when there is no `office`.
[[nodiscard]] std::optional<world::OfficeSpec> office_param(const nlohmann::json& params);

}  // namespace officebot::trials
