#include "officebot/sim/faults.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "officebot/sim/delivery.hpp"
#include "officebot/world/floor.hpp"

namespace officebot::sim {
namespace {

// How people keep off the walls, the doorways' posts, the parcels and the robot (metres).
constexpr double kWallClearance = 0.03;    // from a room's region edge (wall centre line) to a person's rim
constexpr double kPlaceClearance = 0.08;   // from a place (a parcel under its light) to a person's centre
constexpr double kDoorStep = 0.08;         // waypoints this far either side of a doorway, on its normal
constexpr double kRobotClearance = 0.01;   // a person stops when its next position is this close to the robot's rim
constexpr double kStartClearance = 0.15;   // people start this far from the robot's centre
constexpr int kDraws = 100;                // redraws of a point before the last one is kept
constexpr std::size_t kBehind = 4;         // waypoints a person remembers passing (to give way along)

// The people's colour: a pale, barely saturated beige (saturation 0.065, hue 40°), far from every
// door colour and from black (a black blob is a closed door to perception); the detector's person
// band (assets/networks/perception.yaml, person_*) is drawn round it.
constexpr world::Rgb kPersonColour{0.93f, 0.91f, 0.87f};
constexpr world::Rgb kBoxColour{0.80f, 0.78f, 0.74f};

std::string fixed(double v, int decimals = 2) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

double floor_height(const world::OfficeModel& office) {
  double z = -std::numeric_limits<double>::infinity();
  for (const auto& part : office.parts) {
    if (office.is_floor(part.node)) z = std::max(z, static_cast<double>(part.bounds.max().z()));
  }
  return std::isfinite(z) ? z : 0.0;
}

}  // namespace

void FaultConfig::apply_to(robot::RobotModel& model) const {
  if (ir_noise) model.ir_noise = *ir_noise;
  if (light_noise) model.light_noise = *light_noise;
  if (wheel_slip) model.slip = *wheel_slip;
}

std::vector<DoorToggle> door_schedule(const DoorFaults& faults, const world::OfficeModel& office, std::uint64_t seed,
                                      long horizon) {
  if (!(faults.mean_open_steps >= 1) || !(faults.mean_closed_steps >= 1)) {
    throw std::invalid_argument("door faults: the mean spells must be at least 1 step");
  }
  std::vector<DoorToggle> out;
  const Rng doors = Rng(seed).derive("faults-doors");
  for (std::size_t d = 0; d < office.doors.size(); ++d) {
    const auto& door = office.doors[d];
    if (!faults.rooms.empty() && std::find(faults.rooms.begin(), faults.rooms.end(), door.room) == faults.rooms.end()) continue;
    Rng spells = doors.derive(d);
    bool open = door.open;
    long at = 1;
    for (;;) {
      const double mean = open ? faults.mean_open_steps : faults.mean_closed_steps;
      const double length = std::max(1.0, std::round(-mean * std::log(1.0 - spells.uniform())));
      if (length > static_cast<double>(horizon)) break;
      at += static_cast<long>(length);
      if (at > horizon) break;
      open = !open;
      out.push_back({at, static_cast<int>(d), open});
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const DoorToggle& a, const DoorToggle& b) {
    return a.step != b.step ? a.step < b.step : a.door < b.door;
  });
  return out;
}

BoxObstacle corridor_block(const world::OfficeModel& office, const std::optional<Eigen::Vector2d>& at) {
  const world::FloorArea floor = world::FloorArea::corridor(office);
  if (floor.empty()) throw std::invalid_argument("the office has no corridor floor to block");
  // The corridor's local direction at the point: across it the floor's run is the narrower one
  // (an L- or T-shaped corridor's bounding box says nothing about a leg's width).
  const Eigen::Vector2d q = floor.nearest(at ? *at : floor.bounds().center());
  const auto run_x = floor.span(q, 0), run_y = floor.span(q, 1);
  const double wide_x = run_x.second - run_x.first, wide_y = run_y.second - run_y.first;
  const int across = wide_x <= wide_y ? 0 : 1;
  const auto run = across == 0 ? run_x : run_y;
  BoxObstacle box;
  box.centre = at ? *at : q;
  if (!at) box.centre[across] = 0.5 * (run.first + run.second);
  box.size[across] = run.second - run.first;
  box.size[1 - across] = 0.04;
  return box;
}

world::ObstacleSpec box_spec(const BoxObstacle& b, const world::OfficeModel& office) {
  world::ObstacleSpec spec;
  spec.shape = world::SceneObstacle::Shape::Box;
  spec.half_extents = Eigen::Vector3d(0.5 * b.size.x(), 0.5 * b.size.y(), 0.5 * b.height);
  spec.pose = Eigen::Translation3d(b.centre.x(), b.centre.y(), floor_height(office) + 0.5 * b.height);
  spec.colour = kBoxColour;
  return spec;
}

Faults::Faults(FaultConfig config, world::World& world, std::uint64_t seed, long horizon)
    : config_(std::move(config)),
      world_(&world),
      people_rng_(Rng(seed).derive("faults-people")),
      corridor_(world::FloorArea::corridor(world.office())) {
  const world::OfficeModel& office = world.office();
  if (config_.doors) schedule_ = door_schedule(*config_.doors, office, seed, horizon);
  if (config_.block) block_ = world.add_obstacle(box_spec(*config_.block, office));
  if (config_.object_removed_room != 0) {
    removed_ = object_of_room(office, config_.object_removed_room);
    if (removed_ < 0) {
      throw std::invalid_argument("room " + std::to_string(config_.object_removed_room) + " has no object to remove");
    }
    // Off the office's floor, where nothing looks (as a parcel its user took, sim/planned.cpp).
    const Eigen::Vector2d away = world::off_floor_point(office, removed_) - Eigen::Vector2d(0.0, 0.5);
    world.set_object_pose(removed_, Eigen::Isometry3d(Eigen::Translation3d(away.x(), away.y(), 0.0)));
  }
  if (config_.light && office.room_index(config_.light->room) < 0) {
    throw std::invalid_argument("no room " + std::to_string(config_.light->room) + " for the light failure");
  }
  if (config_.people && (config_.people->count < 0 || !(config_.people->speed >= 0) || !(config_.people->radius > 0))) {
    throw std::invalid_argument("people: count >= 0, speed >= 0 and radius > 0 expected");
  }
}

Eigen::Vector2d Faults::room_point(int room) {
  const world::OfficeModel& office = world_->office();
  const auto& r = office.rooms.at(static_cast<std::size_t>(office.room_index(room)));
  const double margin = config_.people->radius + kWallClearance;
  const Eigen::Vector2d lo = r.region.min() + Eigen::Vector2d::Constant(margin);
  const Eigen::Vector2d hi = r.region.max() - Eigen::Vector2d::Constant(margin);
  Eigen::Vector2d p;
  for (int i = 0; i < kDraws; ++i) {
    p = Eigen::Vector2d(people_rng_.uniform(lo.x(), hi.x()), people_rng_.uniform(lo.y(), hi.y()));
    bool near_place = false;
    for (const auto& place : office.places) {
      near_place = near_place || (place.room == room && (place.position - p).norm() < kPlaceClearance);
    }
    if (!near_place) break;
  }
  return p;
}

void Faults::plan_trip(Person& p) {
  const world::OfficeModel& office = world_->office();
  std::vector<int> others;
  for (const auto& r : office.rooms) {
    if (r.id != p.room) others.push_back(r.id);
  }
  if (others.empty()) return;
  const auto k = std::min(others.size() - 1, static_cast<std::size_t>(people_rng_.uniform() * static_cast<double>(others.size())));
  const int to = others[k];
  // Out of the room by its door (along the door's normal), along the corridor, in by the other's.
  const auto& from_door = office.doors.at(static_cast<std::size_t>(office.room_index(p.room)));
  const auto& to_door = office.doors.at(static_cast<std::size_t>(office.room_index(to)));
  // The corridor leg keeps to the corridor's floor: straight when it can, round the corners of
  // an L- or U-shaped corridor otherwise (never through a wall).
  const std::vector<Eigen::Vector2d> along = corridor_.route(from_door.centre - kDoorStep * from_door.into_room,
                                                             to_door.centre - kDoorStep * to_door.into_room);
  p.path = {from_door.centre + kDoorStep * from_door.into_room};
  p.path.insert(p.path.end(), along.begin(), along.end());
  p.path.push_back(to_door.centre + kDoorStep * to_door.into_room);
  p.path.push_back(room_point(to));
  p.room = to;
}

void Faults::place_people(const robot::Robot& robot) {
  const world::OfficeModel& office = world_->office();
  const PeopleFaults& cfg = *config_.people;
  const robot::Pose2 r = robot.pose();
  const double floor = floor_height(office);
  for (int i = 0; i < cfg.count; ++i) {
    Person p;
    for (int k = 0; k < kDraws; ++k) {
      const auto j = std::min(office.rooms.size() - 1,
                              static_cast<std::size_t>(people_rng_.uniform() * static_cast<double>(office.rooms.size())));
      p.room = office.rooms[j].id;
      p.at = room_point(p.room);
      if ((p.at - Eigen::Vector2d(r.x, r.y)).norm() >= kStartClearance) break;
    }
    world::ObstacleSpec spec;
    spec.shape = world::SceneObstacle::Shape::Cylinder;
    spec.half_extents = Eigen::Vector3d(cfg.radius, cfg.radius, 0.5 * cfg.height);
    spec.pose = Eigen::Translation3d(p.at.x(), p.at.y(), floor + 0.5 * cfg.height);
    spec.colour = kPersonColour;
    spec.kinematic = true;
    p.obstacle = world_->add_obstacle(spec);
    p.behind = {p.at};
    plan_trip(p);
    people_.push_back(std::move(p));
  }
}

namespace {

// The way a person gives way along from `at`: back through the waypoints it passed (`behind`,
// latest last), until `distance` is walked, then forward again the same way to `at`; empty when it
// has nowhere to step back to.
std::vector<Eigen::Vector2d> give_way_path(const Eigen::Vector2d& at, const std::vector<Eigen::Vector2d>& behind, double distance) {
  std::vector<Eigen::Vector2d> back;
  Eigen::Vector2d from = at;
  double left = distance;
  for (auto b = behind.rbegin(); b != behind.rend() && left > 1e-9; ++b) {
    const double d = (*b - from).norm();
    if (d < 1e-9) continue;
    const double go = std::min(left, d);
    from += go / d * (*b - from);
    back.push_back(from);
    left -= go;
  }
  if (back.empty()) return back;
  // The way forward again starts where it turned back.
  const std::vector<Eigen::Vector2d> out(back.rbegin() + 1, back.rend());
  back.insert(back.end(), out.begin(), out.end());
  back.push_back(at);
  return back;
}

}  // namespace

void Faults::walk(Person& p, const robot::Robot& robot) {
  const PeopleFaults& cfg = *config_.people;
  if (p.pause > 0) {
    --p.pause;
    return;
  }
  if (p.path.empty()) plan_trip(p);
  // Where this step's walk ends: along the waypoints, speed x step length.
  double budget = cfg.speed * world_->config().step;
  Eigen::Vector2d at = p.at;
  std::size_t reached = 0;
  double moved = 0;
  while (budget > 0 && reached < p.path.size()) {
    const Eigen::Vector2d to = p.path[reached];
    const double d = (to - at).norm();
    if (d <= budget) {
      at = to;
      budget -= d;
      moved += d;
      ++reached;
      if (!p.giving_way) {
        p.behind.push_back(to);
        if (p.behind.size() > kBehind) p.behind.erase(p.behind.begin());
      } else if (static_cast<long>(reached) == p.give_way_left) {
        break;  // the farthest point back: it stands there
      }
    } else {
      at += (to - at) / d * budget;
      moved += budget;
      budget = 0;
    }
  }
  // A person does not walk into the robot: it waits while its next position comes closer to the
  // robot than their radii and a margin.
  const robot::Pose2 r = robot.pose();
  const Eigen::Vector2d centre(r.x, r.y);
  const double keep = cfg.radius + robot.model().radius + kRobotClearance;
  if ((at - centre).norm() < keep && (at - centre).norm() < (p.at - centre).norm()) {
    // Kept waiting long enough: the person gives way, a step back along the way it came (never
    // off its path, so never into a wall), and stands there before trying again (two who wait
    // for each other would wait for ever: the robot waits for nothing it cannot see move).
    if (cfg.give_way_steps > 0 && !p.giving_way && ++p.waited >= cfg.give_way_steps) {
      const std::vector<Eigen::Vector2d> back = give_way_path(p.at, p.behind, cfg.give_way_distance);
      if (!back.empty()) {
        p.path.insert(p.path.begin(), back.begin(), back.end());
        p.giving_way = true;
        p.give_way_left = static_cast<long>(back.size() / 2);
      }
      p.waited = 0;
    }
    return;
  }
  p.waited = 0;
  if (p.giving_way && reached > 0) {
    // At the farthest point back: it stands as long as it waited, then goes on its way.
    p.give_way_left -= static_cast<long>(reached);
    if (p.give_way_left <= 0) {
      p.giving_way = false;
      p.pause = cfg.give_way_steps;
    }
  }
  p.at = at;
  p.walked += moved;
  p.path.erase(p.path.begin(), p.path.begin() + static_cast<long>(reached));
  if (p.path.empty()) p.pause = static_cast<long>(people_rng_.uniform() * static_cast<double>(cfg.max_pause_steps + 1));
  Eigen::Isometry3d pose = world_->obstacle_pose(p.obstacle);
  pose.translation().head<2>() = p.at;
  world_->set_obstacle_pose(p.obstacle, pose);
}

bool Faults::robot_in_doorway(int door, const robot::Robot& robot) const {
  const auto& d = world_->office().doors.at(static_cast<std::size_t>(door));
  const robot::Pose2 r = robot.pose();
  const Eigen::Vector2d v = Eigen::Vector2d(r.x, r.y) - d.centre;
  const Eigen::Vector2d across(-d.into_room.y(), d.into_room.x());
  const double radius = robot.model().radius;
  // The panel is 10 mm thick and fills the doorway: the robot's disc reaching into it, with 1 cm to spare.
  return std::abs(v.dot(d.into_room)) < 0.005 + radius + 0.01 && std::abs(v.dot(across)) < 0.5 * d.width + radius;
}

void Faults::before_step(long step, const robot::Robot& robot, std::vector<std::string>& records) {
  const world::OfficeModel& office = world_->office();
  if (step == 1) {
    if (config_.doors) {
      std::string rooms;
      for (const auto& d : office.doors) {
        const auto& want = config_.doors->rooms;
        if (want.empty() || std::find(want.begin(), want.end(), d.room) != want.end()) {
          rooms += (rooms.empty() ? "" : ", ") + std::to_string(d.room);
        }
      }
      records.push_back("fault: the doors of rooms " + rooms + " close and open at random (mean open " +
                        number(config_.doors->mean_open_steps) + " steps, closed " + number(config_.doors->mean_closed_steps) +
                        " steps; " + std::to_string(schedule_.size()) + " changes drawn)");
    }
    if (config_.block) {
      const BoxObstacle& b = *config_.block;
      records.push_back("fault: a box blocks the corridor at (" + fixed(b.centre.x()) + ", " + fixed(b.centre.y()) + "), " +
                        fixed(b.size.x()) + " x " + fixed(b.size.y()) + " m");
    }
    if (removed_ >= 0) {
      records.push_back("fault: " + office.objects[static_cast<std::size_t>(removed_)].id + " is taken out of room " +
                        std::to_string(config_.object_removed_room));
    }
    if (config_.ir_noise) records.push_back("fault: IR noise " + number(*config_.ir_noise));
    if (config_.light_noise) records.push_back("fault: light-sensor noise " + number(*config_.light_noise));
    if (config_.wheel_slip) records.push_back("fault: wheel slip " + number(*config_.wheel_slip));
    if (!config_.camera_noise.empty()) records.push_back("fault: camera noise " + config_.camera_noise);
    if (config_.people) {
      place_people(robot);
      const int n = config_.people->count;
      records.push_back("fault: " + std::to_string(n) + (n == 1 ? " person walks" : " people walk") +
                        " between the rooms at " + number(config_.people->speed) + " m/s");
    }
  }
  // Doors: the changes due, in order; a closing waits while the robot stands in the doorway (and
  // an opening due meanwhile cancels it: the door never closed).
  for (; next_toggle_ < schedule_.size() && schedule_[next_toggle_].step <= step; ++next_toggle_) {
    waiting_.push_back(schedule_[next_toggle_]);
  }
  std::vector<DoorToggle> still;
  for (const DoorToggle& t : waiting_) {
    const auto held = std::find_if(still.begin(), still.end(), [&](const DoorToggle& s) { return s.door == t.door; });
    if (held != still.end()) {
      if (t.open) still.erase(held);
      else still.push_back(t);
      continue;
    }
    if (world_->door_open(t.door) == t.open) continue;
    if (!t.open && robot_in_doorway(t.door, robot)) {
      still.push_back(t);
      continue;
    }
    world_->set_door_open(t.door, t.open);
    records.push_back("fault: door " + std::to_string(office.doors[static_cast<std::size_t>(t.door)].room) +
                      (t.open ? " opens" : " closes"));
  }
  waiting_ = std::move(still);
  if (config_.light && step == std::max(1L, config_.light->at_step)) {
    for (std::size_t l = 0; l < office.lights.size(); ++l) {
      if (office.lights[l].room != config_.light->room) continue;
      world_->set_light_on(static_cast<int>(l), false);
      records.push_back("fault: light " + std::to_string(config_.light->room) + " fails");
    }
  }
  for (Person& p : people_) walk(p, robot);
}

}  // namespace officebot::sim
