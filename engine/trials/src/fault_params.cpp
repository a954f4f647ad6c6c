// The `faults` parameter of the trial kinds: its checks and its reading into sim::FaultConfig.
#include "officebot/trials/fault_params.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "officebot/sim/delivery.hpp"
#include "officebot/world/floor.hpp"

namespace officebot::trials {
namespace {

using nlohmann::json;

constexpr int kMaxPeople = 20;
constexpr double kMaxCameraSigma = 64;   // 8-bit levels of read noise
constexpr double kMaxSlip = 0.9;

// true / false as the lab reads them into the trial's params (engine/lab's to_json).
std::optional<bool> boolean_scalar(const YAML::Node& n) {
  if (!n.IsScalar() || n.Tag() == "!") return std::nullopt;
  const std::string& s = n.Scalar();
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  return std::nullopt;
}

// A scalar that reads whole as a finite number.
std::optional<double> number_scalar(const YAML::Node& n) {
  if (!n.IsScalar() || n.Tag() == "!" || n.Scalar().empty()) return std::nullopt;
  const std::string& s = n.Scalar();
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(s.c_str(), &end);
  if (errno != 0 || end != s.c_str() + s.size() || !std::isfinite(d)) return std::nullopt;
  return d;
}

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

std::string rooms_list(const world::OfficeModel& office) {
  std::string s;
  for (const auto& r : office.rooms) s += (s.empty() ? "" : ", ") + std::to_string(r.id);
  return s;
}

// A room id of the office at `n`.
int room_at(const YamlDoc& doc, const YAML::Node& n, const world::OfficeModel& office, const std::string& what) {
  const auto v = number_scalar(n);
  if (!v || *v != std::floor(*v) || office.room_index(static_cast<int>(*v)) < 0) {
    doc.fail(n, what + ": expected a room of " + office.name + " (" + rooms_list(office) + "), got '" +
                    (n.IsScalar() ? n.Scalar() : std::string("a ") + (n.IsMap() ? "map" : "list")) + "'");
  }
  return static_cast<int>(*v);
}

void check_integer(const YamlDoc& doc, const YAML::Node& map, const char* key, long lo, long hi) {
  if (!map[key]) return;
  const long v = doc.integer(map, key);
  if (v < lo || v > hi) doc.fail(map[key], std::string(key) + ": expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
}

int room_of(const json& v, const FaultContext& rooms) {
  if (v.is_boolean()) return v.get<bool>() ? (rooms.delivery ? rooms.from : rooms.first_departure) : 0;
  if (v.is_string()) return v.get<std::string>() == "from" ? rooms.from : rooms.to;
  return static_cast<int>(v.get<double>());
}

// doors: {mean_open_steps, mean_closed_steps, rooms}.
void check_doors(const YamlDoc& doc, const YAML::Node& d, const world::OfficeModel& office) {
  if (!d.IsMap()) doc.fail(d, "doors: expected {mean_open_steps, mean_closed_steps, rooms}");
  doc.expect_map(d, {"mean_open_steps", "mean_closed_steps", "rooms"});
  (void)doc.number_in(d, "mean_open_steps", 1, 1e9);
  (void)doc.number_in(d, "mean_closed_steps", 1, 1e9);
  if (const YAML::Node r = d["rooms"]) {
    doc.expect_sequence(r, "rooms (room ids)");
    for (const auto& item : r) (void)room_at(doc, item, office, "doors: rooms");
  }
}

// blocked_corridor: true, false or {position, size, height}; a fixed start must stay clear of it.
void check_block(const YamlDoc& doc, const YAML::Node& b, const world::OfficeModel& office, const FaultContext& rooms) {
  if (b.IsScalar()) {
    if (!boolean_scalar(b)) {
      doc.fail(b, "blocked_corridor: expected true, false or {position: [x, y], size: [sx, sy], height: h}, got '" +
                      b.Scalar() + "'");
    }
  } else {
    doc.expect_map(b, {"position", "size", "height"});
    if (b["position"]) {
      const auto v = doc.numbers(b, "position", 2);
      // On the floor's triangles, not in its bounding box (an L-shaped office's box holds the outside).
      if (!world::FloorArea::whole(office).contains(Eigen::Vector2d(v[0], v[1]))) {
        doc.fail(b["position"], "blocked_corridor: the position lies outside the office (off its floor)");
      }
    }
    if (b["size"]) {
      for (double s : doc.numbers(b, "size", 2)) {
        if (s < 0.005 || s > 2) doc.fail(b["size"], "blocked_corridor: size: expected two numbers in [0.005, 2] (m)");
      }
    }
    (void)doc.number_in_or(b, "height", 0.005, 1, 0.06);
  }
  sim::BoxObstacle box;
  try {
    std::optional<Eigen::Vector2d> at;
    if (b.IsMap() && b["position"]) {
      const auto v = doc.numbers(b, "position", 2);
      at = Eigen::Vector2d(v[0], v[1]);
    }
    box = sim::corridor_block(office, at);
  } catch (const std::invalid_argument& e) {
    doc.fail(b, std::string("blocked_corridor: ") + e.what());
  }
  if (b.IsMap() && b["size"]) {
    const auto v = doc.numbers(b, "size", 2);
    box.size = {v[0], v[1]};
  }
  // The robot's disc at a fixed start must stay clear of the box (a random start avoids it).
  const bool on = !b.IsScalar() || *boolean_scalar(b);
  if (on && rooms.start) {
    const Eigen::Vector2d gap = ((*rooms.start - box.centre).cwiseAbs() - 0.5 * box.size).cwiseMax(0.0);
    if (gap.norm() <= rooms.start_clearance) {
      doc.fail(b, "blocked_corridor: the box at (" + fixed(box.centre.x()) + ", " + fixed(box.centre.y()) +
                      ") would overlap the robot at its start (" + fixed(rooms.start->x()) + ", " + fixed(rooms.start->y()) +
                      "); move the box (position) or the start");
    }
  }
}

// people: a count or {count, speed, radius, height, max_pause_steps, give_way_steps, give_way_distance}.
void check_people(const YamlDoc& doc, const YAML::Node& pn) {
  if (pn.IsScalar()) {
    const auto v = number_scalar(pn);
    if (!v || *v != std::floor(*v) || *v < 0 || *v > kMaxPeople) {
      doc.fail(pn, "people: expected a count in 0.." + std::to_string(kMaxPeople) +
                       " or {count, speed, radius, height, max_pause_steps, give_way_steps, give_way_distance}, got '" + pn.Scalar() + "'");
    }
  } else {
    doc.expect_map(pn, {"count", "speed", "radius", "height", "max_pause_steps", "give_way_steps", "give_way_distance"});
    if (!pn["count"]) doc.fail(pn, "people: needs 'count'");
    check_integer(doc, pn, "count", 0, kMaxPeople);
    (void)doc.number_in_or(pn, "speed", 0, 0.5, 0.05);
    (void)doc.number_in_or(pn, "radius", 0.005, 0.1, 0.02);
    (void)doc.number_in_or(pn, "height", 0.01, 0.5, 0.12);
    check_integer(doc, pn, "max_pause_steps", 0, 1000000);
    check_integer(doc, pn, "give_way_steps", 0, 1000000);
    (void)doc.number_in_or(pn, "give_way_distance", 0, 1, 0.20);
  }
}

// object_removed: true, false or a room id with an object.
void check_object_removed(const YamlDoc& doc, const YAML::Node& o, const world::OfficeModel& office, const FaultContext& rooms) {
  int room = 0;
  if (const auto b = boolean_scalar(o)) {
    if (*b && !rooms.delivery && rooms.first_departure == 0) doc.fail(o, "object_removed: true needs a task (its departure room)");
    room = *b ? (rooms.delivery ? rooms.from : rooms.first_departure) : 0;
  } else {
    room = room_at(doc, o, office, "object_removed (true, false or a room id)");
  }
  if (room != 0 && sim::object_of_room(office, room) < 0) {
    doc.fail(o, "object_removed: room " + std::to_string(room) + " has no object to remove");
  }
}

// camera_noise: a read-noise sigma or an effects spec the media reads.
void check_camera_noise(const YamlDoc& doc, const YAML::Node& c, const Media& media) {
  if (const auto v = number_scalar(c)) {
    if (*v < 0 || *v > kMaxCameraSigma) doc.fail(c, "camera_noise: expected a read-noise sigma in [0, 64] (8-bit levels) or an effects spec");
  } else {
    try {
      (void)media.camera_effects(json(doc.as_string(c, "camera_noise")));
    } catch (const std::invalid_argument& e) {
      doc.fail(c, std::string("camera_noise: ") + e.what());
    }
  }
}

// light_fails: {light, at_step}: a lit room (or from / to for a delivery) and a step.
void check_light_fails(const YamlDoc& doc, const YAML::Node& l, const world::OfficeModel& office, const FaultContext& rooms) {
  if (!l.IsMap()) doc.fail(l, "light_fails: expected {light, at_step}");
  doc.expect_map(l, {"light", "at_step"});
  if (!l["light"]) doc.fail(l, "light_fails: needs 'light' (a room id" + std::string(rooms.delivery ? ", from or to)" : ")"));
  const YAML::Node which = l["light"];
  const bool named = which.IsScalar() && (which.Scalar() == "from" || which.Scalar() == "to");
  if (named && !rooms.delivery) doc.fail(which, "light_fails: light: from and to are for the delivery kind; give a room id");
  if (!named) {
    const int room = room_at(doc, which, office, std::string("light_fails: light (a room id") + (rooms.delivery ? ", from or to)" : ")"));
    bool lit = false;
    for (const auto& light : office.lights) lit = lit || light.room == room;
    if (!lit) doc.fail(which, "light_fails: room " + std::to_string(room) + " has no light");
  }
  check_integer(doc, l, "at_step", 1, 1000000000);
}

}  // namespace

void check_faults(const YamlDoc& doc, const YAML::Node& f, const world::OfficeModel& office, const FaultContext& rooms,
                  const Media& media) {
  if (!f.IsMap()) {
    doc.fail(f, "faults: expected a map of doors, blocked_corridor, people, object_removed, ir_noise, light_noise, "
                "camera_noise, wheel_slip, light_fails");
  }
  doc.expect_map(f, {"doors", "blocked_corridor", "people", "object_removed", "ir_noise", "light_noise", "camera_noise",
                     "wheel_slip", "light_fails"});
  if (const YAML::Node d = f["doors"]) check_doors(doc, d, office);
  if (const YAML::Node b = f["blocked_corridor"]) check_block(doc, b, office, rooms);
  if (const YAML::Node pn = f["people"]) check_people(doc, pn);
  if (const YAML::Node o = f["object_removed"]) check_object_removed(doc, o, office, rooms);
  for (const char* key : {"ir_noise", "light_noise"}) (void)doc.number_in_or(f, key, 0, 1, 0);
  (void)doc.number_in_or(f, "wheel_slip", 0, kMaxSlip, 0);
  if (const YAML::Node c = f["camera_noise"]) check_camera_noise(doc, c, media);
  if (const YAML::Node l = f["light_fails"]) check_light_fails(doc, l, office, rooms);
}

sim::FaultConfig fault_config(const json& f, const world::OfficeModel& office, const FaultContext& rooms, const Media* media) {
  sim::FaultConfig c;
  if (f.contains("doors")) {
    const json& d = f.at("doors");
    sim::DoorFaults doors;
    doors.mean_open_steps = d.at("mean_open_steps").get<double>();
    doors.mean_closed_steps = d.at("mean_closed_steps").get<double>();
    for (const auto& r : d.value("rooms", json::array())) doors.rooms.push_back(static_cast<int>(r.get<double>()));
    c.doors = doors;
  }
  if (f.contains("blocked_corridor")) {
    const json& b = f.at("blocked_corridor");
    if (!b.is_boolean() || b.get<bool>()) {
      std::optional<Eigen::Vector2d> at;
      if (b.is_object() && b.contains("position")) {
        at = Eigen::Vector2d(b.at("position").at(0).get<double>(), b.at("position").at(1).get<double>());
      }
      sim::BoxObstacle box = sim::corridor_block(office, at);
      if (b.is_object()) {
        if (b.contains("size")) box.size = {b.at("size").at(0).get<double>(), b.at("size").at(1).get<double>()};
        box.height = b.value("height", box.height);
      }
      c.block = box;
    }
  }
  if (f.contains("people")) {
    const json& p = f.at("people");
    sim::PeopleFaults people;
    if (p.is_number()) {
      people.count = static_cast<int>(p.get<double>());
    } else {
      people.count = static_cast<int>(p.at("count").get<double>());
      people.speed = p.value("speed", people.speed);
      people.radius = p.value("radius", people.radius);
      people.height = p.value("height", people.height);
      people.max_pause_steps = static_cast<long>(p.value("max_pause_steps", static_cast<double>(people.max_pause_steps)));
      people.give_way_steps = static_cast<long>(p.value("give_way_steps", static_cast<double>(people.give_way_steps)));
      people.give_way_distance = p.value("give_way_distance", people.give_way_distance);
    }
    if (people.count > 0) c.people = people;
  }
  if (f.contains("object_removed")) c.object_removed_room = room_of(f.at("object_removed"), rooms);
  if (f.contains("light_fails")) {
    const json& l = f.at("light_fails");
    c.light = sim::LightFailure{room_of(l.at("light"), rooms), static_cast<long>(l.value("at_step", 1.0))};
  }
  if (f.contains("ir_noise")) c.ir_noise = f.at("ir_noise").get<double>();
  if (f.contains("light_noise")) c.light_noise = f.at("light_noise").get<double>();
  if (f.contains("wheel_slip")) c.wheel_slip = f.at("wheel_slip").get<double>();
  if (media != nullptr && f.contains("camera_noise")) c.camera_noise = media->camera_effects(f.at("camera_noise"));
  return c;
}

}  // namespace officebot::trials
