#include "officebot/trials/office_param.hpp"

#include <stdexcept>
#include <string>

namespace officebot::trials {

std::optional<world::OfficeSpec> office_param(const YamlDoc& doc, const YAML::Node& params) {
  if (!params.IsMap() || !params["office"]) return std::nullopt;
  const YAML::Node o = params["office"];
  if (!o.IsMap()) {
    doc.fail(o, "office: expected a generated office's parameters, e.g. {corridor: L, rooms: 5, seed: 3} (an office "
                "file is named by the experiment's top-level 'office')");
  }
  // Keys checked here rather than by expect_map: a map merged from params and a variant carries no
  // line of its own, its values do.
  for (const auto& kv : o) {
    const std::string key = kv.first.Scalar();
    if (key != "corridor" && key != "rooms" && key != "seed") {
      doc.fail(kv.second, "office: unknown key '" + key + "' (expected corridor, rooms, seed)");
    }
  }
  world::OfficeSpec spec;
  if (!o["corridor"]) doc.fail(o, "office: expected 'corridor' (straight, L, T or U)");
  const std::string shape = doc.string(o, "corridor");
  const auto parsed = world::parse_corridor_shape(shape);
  if (!parsed) doc.fail(o["corridor"], "office: corridor: expected straight, L, T or U, got '" + shape + "'");
  spec.corridor = *parsed;
  if (!o["rooms"]) doc.fail(o, "office: expected 'rooms' (an integer, 3 to 8)");
  const long rooms = doc.integer(o, "rooms");
  if (rooms < 3 || rooms > 8) doc.fail(o["rooms"], "office: rooms: expected 3 to 8 rooms, got " + std::to_string(rooms));
  spec.rooms = static_cast<int>(rooms);
  try {
    world::check_spec(spec);
  } catch (const std::invalid_argument& e) {
    doc.fail(o["rooms"], std::string("office: ") + e.what());
  }
  const long seed = doc.integer_or(o, "seed", 1);
  if (seed < 0) doc.fail(o["seed"], "office: seed: expected an integer >= 0");
  spec.seed = static_cast<std::uint64_t>(seed);
  return spec;
}

std::optional<world::OfficeSpec> office_param(const nlohmann::json& params) {
  if (!params.is_object() || !params.contains("office") || !params.at("office").is_object()) return std::nullopt;
  const nlohmann::json& o = params.at("office");
  world::OfficeSpec spec;
  const auto shape = world::parse_corridor_shape(o.at("corridor").get<std::string>());
  if (!shape) throw std::invalid_argument("office: unknown corridor shape");  // validated at load
  spec.corridor = *shape;
  spec.rooms = o.at("rooms").get<int>();
  spec.seed = o.value("seed", std::uint64_t{1});
  world::check_spec(spec);
  return spec;
}

}  // namespace officebot::trials
