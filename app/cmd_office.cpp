// officebot office generate: an office from a few parameters (engine/world/generate.hpp), written
// as a folder any --office option reads (docs/office.md, "Generated offices").
#include <cstdio>
#include <memory>

#include "cli_common.hpp"
#include "officebot/world/generate.hpp"

namespace officebot::app {
namespace {

struct OfficeArgs {
  int rooms = 4;
  std::string corridor = "straight";
  std::uint64_t seed = 1;
  std::string out;
};

// The compass direction a door faces, seen from the corridor (the way into the room).
const char* facing(const Eigen::Vector2d& into_room) {
  if (into_room.y() > 0.5) return "north";
  if (into_room.y() < -0.5) return "south";
  return into_room.x() > 0 ? "east" : "west";
}

void run_generate(const OfficeArgs& a) {
  world::OfficeSpec spec;
  spec.rooms = a.rooms;
  spec.seed = a.seed;
  const auto shape = world::parse_corridor_shape(a.corridor);
  if (!shape) throw CLI::ValidationError("--corridor", "expected straight, L, T or U, got '" + a.corridor + "'");
  spec.corridor = *shape;
  try {
    world::check_spec(spec);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--rooms", e.what());
  }
  const world::OfficeLayout layout = world::plan_office(spec);
  std::filesystem::path yaml;
  try {
    yaml = world::generate_office(spec, a.out);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--out", e.what());
  }
  std::printf("wrote %s: %s corridor, %d rooms, seed %llu, %.2f x %.2f m\n", yaml.string().c_str(),
              std::string(world::corridor_name(spec.corridor)).c_str(), spec.rooms,
              static_cast<unsigned long long>(spec.seed), layout.bounds.sizes().x(), layout.bounds.sizes().y());
  for (const auto& r : layout.rooms) {
    std::printf("  room %d: %.2f x %.2f m at (%.2f, %.2f), door at (%.3f, %.3f) into the %s, hue %.0f deg\n", r.id,
                r.region.sizes().x(), r.region.sizes().y(), r.region.min().x(), r.region.min().y(), r.door_centre.x(),
                r.door_centre.y(), facing(r.into_room), r.hue);
  }
  std::string starts;
  for (const auto& s : layout.starts) starts += (starts.empty() ? "" : ", ") + s.name;
  std::printf("  starts: %s\n", starts.c_str());
}

}  // namespace

void add_office_command(CLI::App& app) {
  auto args = std::make_shared<OfficeArgs>();
  CLI::App* office = app.add_subcommand("office", "Offices: generate one from a few parameters");
  office->require_subcommand(1);
  CLI::App* gen = office->add_subcommand(
      "generate", "Write an office (office.yaml + OBJ/MTL mesh) with N rooms on a straight, L, T or U corridor");
  gen->add_option("--rooms", args->rooms, "Number of rooms (3..8; straight 3..6, U 4..8)")
      ->check(CLI::Range(3, 8))
      ->capture_default_str();
  gen->add_option("--corridor", args->corridor, "Corridor shape: straight, L, T or U")->capture_default_str();
  gen->add_option("--seed", args->seed, "Seed of the hues, room sizes, door places and rotation")->capture_default_str();
  gen->add_option("--out", args->out, "Folder to write (made if missing)")->required();
  gen->callback([args] { run_generate(*args); });
}

}  // namespace officebot::app
