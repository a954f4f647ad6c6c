#include "officebot/sim/start_pose.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace officebot::sim {

StartArea StartArea::parse(std::string_view text) {
  if (text == "anywhere") return {Kind::Anywhere, 0};
  if (text == "corridor") return {Kind::Corridor, 0};
  constexpr std::string_view prefix = "room-";
  if (text.substr(0, prefix.size()) == prefix) {
    const std::string_view digits = text.substr(prefix.size());
    int room = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), room);
    if (ec == std::errc() && end == digits.data() + digits.size() && room >= 1) return {Kind::Room, room};
  }
  throw std::invalid_argument("start area '" + std::string(text) + "': expected anywhere, corridor or room-k (k a room id)");
}

std::string StartArea::label() const {
  switch (kind) {
    case Kind::Anywhere:
      return "anywhere";
    case Kind::Corridor:
      return "corridor";
    case Kind::Room:
      break;
  }
  return "room-" + std::to_string(room);
}

world::FloorArea area_floor(const world::OfficeModel& office, const StartArea& area) {
  if (area.kind == StartArea::Kind::Room) {
    if (office.room_index(area.room) < 0) {
      throw std::invalid_argument("start area: the office has no room " + std::to_string(area.room));
    }
    world::FloorArea floor = world::FloorArea::room(office, area.room);
    if (floor.empty()) throw std::invalid_argument("start area " + area.label() + ": the room names no floor node with triangles");
    return floor;
  }
  world::FloorArea floor = world::FloorArea::corridor(office);
  if (floor.empty()) throw std::invalid_argument("start area: the office names no corridor floor node with geometry");
  if (area.kind == StartArea::Kind::Anywhere) floor = world::FloorArea::whole(office);
  return floor;
}

bool pose_is_free(const world::World& world, const Eigen::Vector2d& at, const FreePoseOptions& options) {
  const double reach = options.radius + options.margin;
  const Eigen::Vector3d centre(at.x(), at.y(), options.height);
  const auto rim = [&](int i) {
    const double a = 2.0 * std::numbers::pi * i / options.rays;
    return Eigen::Vector3d(centre + reach * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
  };
  for (int i = 0; i < options.rays; ++i) {
    const Eigen::Vector3d at_rim = rim(i);
    // Outwards finds what stands around; inwards finds a centre inside a collider (a ray that
    // starts inside a convex shape need not report it); the chord to the next rim point finds a
    // corner poking in between two spokes (deeper than reach * (1 - cos(pi / rays)): 0.2 mm).
    if (!world.clear_line(centre, at_rim, world::kSensedGroups) || !world.clear_line(at_rim, centre, world::kSensedGroups) ||
        !world.clear_line(at_rim, rim(i + 1), world::kSensedGroups)) {
      return false;
    }
  }
  return true;
}

robot::Pose2 random_free_pose(const world::World& world, const world::OfficeModel& office, Rng& rng,
                              const StartArea& area, const FreePoseOptions& options) {
  const world::FloorArea floor = area_floor(office, area);
  if (!(floor.area() > 0)) throw std::invalid_argument("start area " + area.label() + ": its floor has no area");
  for (int draw = 0; draw < options.max_draws; ++draw) {
    const Eigen::Vector2d at = floor.sample(rng);
    const double heading = rng.uniform(-std::numbers::pi, std::numbers::pi);
    // A floor node may reach under a wall and through a doorway (the built-in corridor's does, by
    // 1 cm): a corridor start stands where room_at says "corridor", a room start in its room.
    const int room = area.kind == StartArea::Kind::Corridor ? 0 : area.room;
    if (area.kind != StartArea::Kind::Anywhere && office.room_at(at) != room) continue;
    if (pose_is_free(world, at, options)) return {at.x(), at.y(), heading};
  }
  throw std::runtime_error("no free start pose in " + area.label() + " after " + std::to_string(options.max_draws) +
                           " draws (radius " + std::to_string(options.radius) + " m + margin " +
                           std::to_string(options.margin) + " m)");
}

}  // namespace officebot::sim
