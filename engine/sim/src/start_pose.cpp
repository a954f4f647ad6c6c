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

std::vector<Eigen::AlignedBox2d> area_rectangles(const world::OfficeModel& office, const StartArea& area) {
  std::vector<Eigen::AlignedBox2d> out;
  if (area.kind == StartArea::Kind::Room) {
    const int r = office.room_index(area.room);
    if (r < 0) throw std::invalid_argument("start area: the office has no room " + std::to_string(area.room));
    out.push_back(office.rooms[r].region);
    return out;
  }
  // The corridor's rectangles: one per floor node (an L, T or U corridor is several legs, and the
  // bounds of them all would take in the rooms between the legs).
  for (const auto& node : office.corridor_floor_nodes) {
    Eigen::AlignedBox2d leg;
    leg.setEmpty();
    for (const auto& part : office.parts) {
      if (part.node == node && !part.bounds.isEmpty()) {
        leg.extend(part.bounds.min().head<2>().cast<double>());
        leg.extend(part.bounds.max().head<2>().cast<double>());
      }
    }
    if (!leg.isEmpty()) out.push_back(leg);
  }
  if (out.empty()) throw std::invalid_argument("start area: the office names no corridor floor node with geometry");
  if (area.kind == StartArea::Kind::Anywhere) {
    for (const auto& room : office.rooms) out.push_back(room.region);
  }
  return out;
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
  const std::vector<Eigen::AlignedBox2d> rects = area_rectangles(office, area);
  double total = 0;
  for (const auto& r : rects) total += r.volume();
  if (!(total > 0)) throw std::invalid_argument("start area " + area.label() + ": its floor has no area");
  for (int draw = 0; draw < options.max_draws; ++draw) {
    // A rectangle by its share of the area, then a point uniform in it: uniform over the union.
    double pick = rng.uniform() * total;
    std::size_t k = 0;
    while (k + 1 < rects.size() && pick >= rects[k].volume()) pick -= rects[k++].volume();
    const Eigen::AlignedBox2d& r = rects[k];
    const Eigen::Vector2d at(rng.uniform(r.min().x(), r.max().x()), rng.uniform(r.min().y(), r.max().y()));
    const double heading = rng.uniform(-std::numbers::pi, std::numbers::pi);
    if (pose_is_free(world, at, options)) return {at.x(), at.y(), heading};
  }
  throw std::runtime_error("no free start pose in " + area.label() + " after " + std::to_string(options.max_draws) +
                           " draws (radius " + std::to_string(options.radius) + " m + margin " +
                           std::to_string(options.margin) + " m)");
}

}  // namespace officebot::sim
