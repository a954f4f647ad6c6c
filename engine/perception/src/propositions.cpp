#include "officebot/perception/propositions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string_view>

#include <Eigen/Geometry>

#include "officebot/core/yaml.hpp"

namespace officebot::perception {

namespace {

constexpr double kPi = std::numbers::pi;
// m: closer than this to a door's wall line, which side the robot is on is not trusted.
constexpr double kWallSideBand = 0.03;

double wrap(double a) { return std::remainder(a, 2 * kPi); }

// A bearing to steer by, kept on the side it was last on while the target stays nearly behind
// the robot: wrapped to (-pi, pi] it would flip sign each step and the robot would rock on the spot.
std::optional<double> steady(std::optional<double> b, std::optional<double> previous) {
  constexpr double kBehind = 0.85 * kPi;
  if (b && previous && std::abs(*b) > kBehind && std::abs(*previous) > kBehind && (*b > 0) != (*previous > 0)) {
    return *b > 0 ? *b - 2 * kPi : *b + 2 * kPi;
  }
  return b;
}

// The names of the propositions the Perceiver computes, in Perceiver::Id order.
constexpr std::string_view kNames[] = {
    "door-seen",  "door-centred", "door-near",      "door-closed",    "door-passed",   "in-corridor",   "in-room",
    "at-goal-room", "light-seen", "light-ahead",    "under-light",    "object-near",   "object-held",   "arm-down",
    "object-handled", "obstacle-front", "obstacle-left", "obstacle-right", "wall-left", "wall-right",
    "stuck", "corridor-ahead", "person-ahead",
};

PerceptionConfig read_config(const YamlDoc& doc) {
  doc.expect_format("officebot-perception", 1);
  const YAML::Node& root = doc.root();
  doc.expect_map(root, {"format", "doc", "detector", "propositions"});
  PerceptionConfig c;
  c.source = doc.file();
  if (const YAML::Node d = root["detector"]) {
    doc.expect_map(d, {"door_saturation", "door_value", "hue_tolerance", "black_value", "min_area", "floor_strip",
                       "floor_saturation_min", "floor_saturation_max", "grey_saturation", "grey_value_max",
                       "floor_majority", "floor_cell", "lamp_saturation", "lamp_value", "lamp_strip", "lamp_lit",
                       "person_hue", "person_hue_tolerance", "person_saturation_min", "person_saturation_max",
                       "person_value", "person_min_area"});
    DetectorConfig& k = c.detector;
    k.door_saturation = doc.number_in_or(d, "door_saturation", 0, 1, k.door_saturation);
    k.door_value = doc.number_in_or(d, "door_value", 0, 1, k.door_value);
    k.hue_tolerance = doc.number_in_or(d, "hue_tolerance", 1, 90, k.hue_tolerance);
    k.black_value = doc.number_in_or(d, "black_value", 0, 1, k.black_value);
    k.min_area = doc.number_in_or(d, "min_area", 0, 1, k.min_area);
    k.floor_strip = doc.number_in_or(d, "floor_strip", 0.01, 1, k.floor_strip);
    k.floor_saturation_min = doc.number_in_or(d, "floor_saturation_min", 0, 1, k.floor_saturation_min);
    k.floor_saturation_max = doc.number_in_or(d, "floor_saturation_max", 0, 1, k.floor_saturation_max);
    k.grey_saturation = doc.number_in_or(d, "grey_saturation", 0, 1, k.grey_saturation);
    k.grey_value_max = doc.number_in_or(d, "grey_value_max", 0, 1, k.grey_value_max);
    k.floor_majority = doc.number_in_or(d, "floor_majority", 0, 1, k.floor_majority);
    k.floor_cell = static_cast<int>(doc.number_in_or(d, "floor_cell", 1, 15, k.floor_cell));
    k.lamp_saturation = doc.number_in_or(d, "lamp_saturation", 0, 1, k.lamp_saturation);
    k.lamp_value = doc.number_in_or(d, "lamp_value", 0, 1, k.lamp_value);
    k.lamp_strip = doc.number_in_or(d, "lamp_strip", 0.01, 1, k.lamp_strip);
    k.lamp_lit = doc.number_in_or(d, "lamp_lit", 0, 1, k.lamp_lit);
    k.person_hue = doc.number_in_or(d, "person_hue", 0, 360, k.person_hue);
    k.person_hue_tolerance = doc.number_in_or(d, "person_hue_tolerance", 1, 90, k.person_hue_tolerance);
    k.person_saturation_min = doc.number_in_or(d, "person_saturation_min", 0, 1, k.person_saturation_min);
    k.person_saturation_max = doc.number_in_or(d, "person_saturation_max", 0, 1, k.person_saturation_max);
    k.person_value = doc.number_in_or(d, "person_value", 0, 1, k.person_value);
    k.person_min_area = doc.number_in_or(d, "person_min_area", 0, 1, k.person_min_area);
    if (k.person_saturation_min > k.person_saturation_max) {
      doc.fail(d["person_saturation_min"], "person_saturation_min must not exceed person_saturation_max");
    }
    if (k.floor_saturation_min > k.floor_saturation_max) {
      doc.fail(d["floor_saturation_min"], "floor_saturation_min must not exceed floor_saturation_max");
    }
  }
  if (const YAML::Node p = root["propositions"]) {
    doc.expect_map(p, {"door_reach", "door_facing_width", "door_centred", "door_near_width",
                       "door_near_range", "door_edge_margin", "door_spread", "door_min_aspect", "door_ray_gate", "door_ray_fade", "door_ground_range", "door_align", "door_lateral", "door_pass_distance", "door_memory", "door_miss_frames", "door_bearing_gate", "door_bumps", "door_nudge", "door_closed_width", "door_closed_bearing", "door_closed_search", "doorway_range", "doorway_alongside", "doorway_lateral", "doorway_ahead", "doorway_across",
                       "door_standoff", "waypoint_radius", "floor_match_radius", "floor_memory",
                       "floor_sample_spacing", "clear_distance", "light_seen", "under_light", "object_zone",
                       "lamp_range", "lamp_ahead", "lamp_under", "lamp_zone",
                       "obstacle", "obstacle_release", "obstacle_beside", "corridor_ahead_share",
                       "corridor_ahead_clear", "person_ahead_width", "person_wait_steps", "wall", "object_near", "object_seen", "stuck_steps",
                       "stuck_distance", "stuck_turn", "escape_distance"});
    PropositionThresholds& t = c.thresholds;
    t.door_reach = doc.number_in_or(p, "door_reach", 0.01, 10, t.door_reach);
    t.door_facing_width = doc.number_in_or(p, "door_facing_width", 0, 1, t.door_facing_width);
    t.door_centred = doc.number_in_or(p, "door_centred", 0, kPi, t.door_centred);
    t.door_near_width = doc.number_in_or(p, "door_near_width", 0, 1, t.door_near_width);
    t.door_near_range = doc.number_in_or(p, "door_near_range", 0, 10, t.door_near_range);
    t.door_edge_margin = doc.number_in_or(p, "door_edge_margin", 0, 0.5, t.door_edge_margin);
    t.door_spread = doc.number_in_or(p, "door_spread", 0, kPi, t.door_spread);
    t.door_min_aspect = doc.number_in_or(p, "door_min_aspect", 0, 100, t.door_min_aspect);
    t.door_ray_gate = doc.number_in_or(p, "door_ray_gate", 0.001, 10, t.door_ray_gate);
    t.door_ray_fade = doc.number_in_or(p, "door_ray_fade", 0, 1, t.door_ray_fade);
    t.door_ground_range = doc.number_in_or(p, "door_ground_range", 0, 10, t.door_ground_range);
    t.door_align = doc.number_in_or(p, "door_align", 0, kPi, t.door_align);
    t.door_lateral = doc.number_in_or(p, "door_lateral", 0.001, 1, t.door_lateral);
    t.door_pass_distance = doc.number_in_or(p, "door_pass_distance", 0, 10, t.door_pass_distance);
    t.door_memory = doc.number_in_or(p, "door_memory", 0, 100, t.door_memory);
    t.door_bearing_gate = doc.number_in_or(p, "door_bearing_gate", 0.01, kPi, t.door_bearing_gate);
    t.door_miss_frames = static_cast<int>(doc.number_in_or(p, "door_miss_frames", 1, 100000, t.door_miss_frames));
    t.doorway_range = doc.number_in_or(p, "doorway_range", 0, 10, t.doorway_range);
    t.doorway_alongside = doc.number_in_or(p, "doorway_alongside", 0, 10, t.doorway_alongside);
    t.doorway_lateral = doc.number_in_or(p, "doorway_lateral", 0, 10, t.doorway_lateral);
    t.doorway_ahead = doc.number_in_or(p, "doorway_ahead", 0, 10, t.doorway_ahead);
    t.doorway_across = doc.number_in_or(p, "doorway_across", 0, 10, t.doorway_across);
    t.door_bumps = static_cast<int>(doc.number_in_or(p, "door_bumps", 1, 100000, t.door_bumps));
    t.door_nudge = doc.number_in_or(p, "door_nudge", 0, 1, t.door_nudge);
    t.door_closed_width = doc.number_in_or(p, "door_closed_width", 0, 1, t.door_closed_width);
    t.door_closed_bearing = doc.number_in_or(p, "door_closed_bearing", 0, kPi, t.door_closed_bearing);
    t.door_closed_search = doc.number_in_or(p, "door_closed_search", 0, 100, t.door_closed_search);
    t.door_standoff = doc.number_in_or(p, "door_standoff", 0, 1, t.door_standoff);
    t.waypoint_radius = doc.number_in_or(p, "waypoint_radius", 0.001, 1, t.waypoint_radius);
    t.floor_match_radius = doc.number_in_or(p, "floor_match_radius", 0.001, 1, t.floor_match_radius);
    t.floor_memory = static_cast<int>(doc.number_in_or(p, "floor_memory", 1, 100000, t.floor_memory));
    t.floor_sample_spacing = doc.number_in_or(p, "floor_sample_spacing", 0, 1, t.floor_sample_spacing);
    t.clear_distance = doc.number_in_or(p, "clear_distance", 0, 10, t.clear_distance);
    t.light_seen = doc.number_in_or(p, "light_seen", 0, 1e6, t.light_seen);
    t.under_light = doc.number_in_or(p, "under_light", 0, 1e6, t.under_light);
    t.object_zone = doc.number_in_or(p, "object_zone", 0, 1e6, t.object_zone);
    t.lamp_range = doc.number_in_or(p, "lamp_range", 0, 100, t.lamp_range);
    t.lamp_ahead = doc.number_in_or(p, "lamp_ahead", 0, 3.2, t.lamp_ahead);
    t.lamp_under = doc.number_in_or(p, "lamp_under", 0, 1, t.lamp_under);
    t.lamp_zone = doc.number_in_or(p, "lamp_zone", 0, 1, t.lamp_zone);
    t.obstacle = doc.number_in_or(p, "obstacle", 0, 1023, t.obstacle);
    t.obstacle_release = doc.number_in_or(p, "obstacle_release", 0, 1023, t.obstacle_release);
    t.obstacle_beside = doc.number_in_or(p, "obstacle_beside", 1, 1023, t.obstacle_beside);
    t.corridor_ahead_share = doc.number_in_or(p, "corridor_ahead_share", 0, 1, t.corridor_ahead_share);
    t.corridor_ahead_clear = doc.number_in_or(p, "corridor_ahead_clear", 0, 1023, t.corridor_ahead_clear);
    t.person_ahead_width = doc.number_in_or(p, "person_ahead_width", 0, 1, t.person_ahead_width);
    t.person_wait_steps = static_cast<int>(doc.number_in_or(p, "person_wait_steps", 0, 100000, t.person_wait_steps));
    t.wall = doc.number_in_or(p, "wall", 0, 1023, t.wall);
    t.object_near = doc.number_in_or(p, "object_near", 0, 1023, t.object_near);
    t.object_seen = doc.number_in_or(p, "object_seen", 0, 1023, t.object_seen);
    t.stuck_steps = static_cast<int>(doc.number_in_or(p, "stuck_steps", 10, 100000, t.stuck_steps));
    t.stuck_distance = doc.number_in_or(p, "stuck_distance", 0, 1, t.stuck_distance);
    t.stuck_turn = doc.number_in_or(p, "stuck_turn", 0, 100, t.stuck_turn);
    t.escape_distance = doc.number_in_or(p, "escape_distance", 0.001, 1, t.escape_distance);
    if (t.obstacle_release > t.obstacle) doc.fail(p, "obstacle_release must not exceed obstacle");
    if (t.wall >= t.obstacle) doc.fail(p, "wall must be below obstacle (a wall in following range is farther than an obstacle)");
  }
  return c;
}

}  // namespace

PerceptionConfig load_perception_config(const std::filesystem::path& file) {
  return read_config(YamlDoc::load(file));
}

PerceptionConfig parse_perception_config(const std::string& text, const std::string& name) {
  return read_config(YamlDoc::parse(text, name));
}

Perceiver::Perceiver(const behaviour::Vocabulary& vocabulary, const robot::RobotModel& robot, PerceptionConfig config)
    : config_(std::move(config)), robot_(robot) {
  ambient_ = robot_.light_ambient;
  focal_ = 0.5 * robot_.camera.width / std::tan(0.5 * robot_.camera.horizontal_fov);
  const double strip = std::max(1, static_cast<int>(config_.detector.floor_strip * robot_.camera.height));
  if (auto p = floor_point(0.5, 1.0 - 0.5 * strip / robot_.camera.height)) look_ahead_ = *p;

  const auto& props = vocabulary.propositions;
  ids_.fill(-1);
  for (std::size_t k = 0; k < ids_.size(); ++k) {
    if (auto id = props.find(kNames[k])) ids_[k] = *id;
  }
  for (const auto& p : props.all()) {
    if (p.derivation != behaviour::Derivation::None) continue;
    if (std::find(std::begin(kNames), std::end(kNames), p.name) == std::end(kNames)) {
      throw std::invalid_argument("perception computes no proposition '" + p.name + "' (declared in " +
                                  props.origin + ")");
    }
  }
  table_ = behaviour::PropositionTable(props.size());
  floor_.reserve(static_cast<std::size_t>(config_.thresholds.floor_memory));
}

void Perceiver::set_target(const Target& target) {
  target_ = target;
  search_side_.reset();
  door_ = {};
  exit_ = {};
  lamp_.reset();
  search_start_ = travelled_;
  recent_.clear();
  recent_next_ = 0;
  escape_.reset();
  exit_room_ = -1;
  entered_at_.reset();
  in_room_at_start_ = false;
  first_update_ = true;
  door_passed_ = false;
  released_here_ = false;
}

void Perceiver::set(Id id, bool value) {
  const int k = ids_[static_cast<std::size_t>(id)];
  if (k >= 0) table_.set(static_cast<behaviour::PropositionId>(k), value);
}

std::optional<Eigen::Vector2d> Perceiver::floor_point(double u, double v) const { return point_at_height(u, v, 0.0); }

std::optional<Eigen::Vector2d> Perceiver::point_at_height(double u, double v, double z) const {
  // The ray through (u, v) in the camera frame (x optical axis, y left, z up), into the robot
  // frame, to the plane at height z (the floor: z = 0 in the robot frame).
  const double w = robot_.camera.width, h = robot_.camera.height;
  const Eigen::Vector3d ray((1.0), (0.5 - u) * w / focal_, (0.5 - v) * h / focal_);
  const Eigen::Vector3d dir = robot_.camera_mount.linear() * ray;
  const Eigen::Vector3d origin = robot_.camera_mount.translation();
  const double rise = z - origin.z();
  if (rise * dir.z() <= 0 || std::abs(dir.z()) < 1e-6) return std::nullopt;
  const double t = rise / dir.z();
  return Eigen::Vector2d(origin.x() + t * dir.x(), origin.y() + t * dir.y());
}

void Perceiver::update_lamp(const SensorInput& in) {
  if (target_.kind != Target::Kind::FindObjects) return;
  if (!fresh_ || in.findings == nullptr || !in.findings->lamp) return;
  const LampSighting& l = *in.findings->lamp;
  const PropositionThresholds& t = config_.thresholds;
  // A lit lamp is the light sensors' to follow: only a dark one is placed by the camera.
  if (l.lit) return;
  // The lower edge must be the lamp's own, not the search strip's edge or the image's sides.
  if (l.bottom >= config_.detector.lamp_strip - 1.0 / robot_.camera.height) return;
  if (l.left <= t.door_edge_margin || l.right >= 1.0 - t.door_edge_margin) return;
  const double u = 0.5 - std::tan(l.bearing) * focal_ / robot_.camera.width;
  const auto edge = point_at_height(u, l.bottom, l.underside);
  if (!edge || edge->norm() > t.lamp_range) return;
  // The lower edge seen is the underside's near side: the centre is half the body further on.
  const Eigen::Vector2d from_camera = *edge - robot_.camera_mount.translation().head<2>();
  const Eigen::Vector2d centre = *edge + l.half_depth * from_camera.normalized();
  lamp_ = to_odometry(centre);
}

bool Perceiver::cut_left(const DoorSighting& s) const { return s.left <= config_.thresholds.door_edge_margin; }
bool Perceiver::cut_right(const DoorSighting& s) const { return s.right >= 1.0 - config_.thresholds.door_edge_margin; }

bool Perceiver::whole_in_view(const DoorSighting& s) const {
  const double aspect = (s.width * robot_.camera.width) / std::max(1e-9, s.height * robot_.camera.height);
  return !cut_left(s) && !cut_right(s) && aspect >= config_.thresholds.door_min_aspect;
}

Eigen::Vector2d Perceiver::to_odometry(const Eigen::Vector2d& p) const {
  const double c = std::cos(frame_odo_.theta), s = std::sin(frame_odo_.theta);
  return {frame_odo_.x + c * p.x() - s * p.y(), frame_odo_.y + s * p.x() + c * p.y()};
}

double Perceiver::now_bearing(double frame_bearing) const {
  return fresh_ ? frame_bearing : wrap(frame_bearing - wrap(odo_.theta - frame_odo_.theta));
}

std::pair<double, double> Perceiver::bearing_range(const Eigen::Vector2d& q) const {
  const Eigen::Vector2d d = q - Eigen::Vector2d(odo_.x, odo_.y);
  return {wrap(std::atan2(d.y(), d.x()) - odo_.theta), d.norm()};
}

void Perceiver::update_place(const SensorInput& in) {
  const PropositionThresholds& t = config_.thresholds;
  const Eigen::Vector2d here(odo_.x, odo_.y);
  if (in.findings != nullptr && in.findings->floor_room >= 0) {
    const int seen = in.findings->floor_room;
    // The floor strip's class, stored at the odometry point it was seen at (once per frame).
    const Eigen::Vector2d q = to_odometry(look_ahead_);
    const bool changed = !floor_.empty() && floor_[(floor_next_ + floor_.size() - 1) % floor_.size()].room != seen;
    if (fresh_ && (!last_sample_ || (q - *last_sample_).norm() >= t.floor_sample_spacing || changed)) {
      if (floor_.size() < static_cast<std::size_t>(t.floor_memory)) {
        floor_.push_back({q, seen});
        floor_next_ = floor_.size() % static_cast<std::size_t>(t.floor_memory);
      } else {
        floor_[floor_next_] = {q, seen};
        floor_next_ = (floor_next_ + 1) % floor_.size();
      }
      last_sample_ = q;
    }
    // Before any sample lies under the robot: the floor ahead is taken to continue under it.
    if (place_ < 0) place_ = seen;
  }
  // The most recent floor sample under the robot says where it is.
  const std::size_t n = floor_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const FloorSample& s = floor_[(floor_next_ + n - 1 - i) % n];
    if ((s.at - here).norm() <= t.floor_match_radius) {
      if (place_ == 0 && s.room > 0) {
        if (entered_by_.size() <= static_cast<std::size_t>(s.room)) entered_by_.resize(s.room + 1);
        const Eigen::Vector2d heading(std::cos(odo_.theta), std::sin(odo_.theta));
        // Only a passage through the door it was tracking is remembered, as that door's estimate
        // (centre, and the wall normal of the moment the passage latched, the frame whole in view
        // from the stand-off point). A change of floor elsewhere (a belief corrected, a doorway
        // crossed by chance) says nothing about where the door is: the way out is then found by
        // its colour.
        entered_by_[s.room].reset();
        if (s.room == target_.room && door_.at && (*door_.at - here).norm() <= 2 * t.door_near_range + 0.1) {
          if (const auto normal = door_.passing_normal ? door_.passing_normal : door_normal(door_)) {
            entered_by_[s.room] = Entry{*door_.at, normal->dot(heading) >= 0 ? *normal : Eigen::Vector2d(-*normal)};
          }
        }
      }
      if (s.room != place_) place_since_ = travelled_;
      // Out of a room into the corridor: the doorway's wall is beside the robot, on both sides.
      // The wall follower then curves to its side and follows that wall (issue 15, Fig. 4 (b):
      // out of room 4 with room 3 on its left, the room's walls, far off, had been out of range
      // for longer than follow_wall's `lost`, and the doorway it stood in counted as one beside
      // it, to be crossed straight on; so it drove across the corridor and followed the far wall,
      // east, away from room 3). That doorway is not "beside" until the robot is doorway_lateral
      // out of it (update_doorways).
      if (s.room == 0 && place_ > 0) {
        wall_seen_at_ = {travelled_, travelled_};
        left_room_ = place_;
      }
      place_ = s.room;
      break;
    }
  }
}

std::optional<Eigen::Vector2d> Perceiver::door_normal(const DoorMemory& m) const {
  if (!m.at) return std::nullopt;
  // A doorway known from odometry keeps the normal it was passed with: from inside the doorway
  // the floor under the posts (the frame half out of view) gives no usable wall direction.
  if (m.fixed_normal) return m.fixed_normal;
  Eigen::Vector2d along;
  if (m.frame_close && m.frame_edges) {
    along = (*m.frame_edges)[1] - (*m.frame_edges)[0];
  } else if (m.edge[0] && m.edge[1]) {
    along = *m.edge[1] - *m.edge[0];
  } else if (m.frame_edges) {
    along = (*m.frame_edges)[1] - (*m.frame_edges)[0];
  } else {
    return std::nullopt;
  }
  if (along.norm() < 1e-3) return std::nullopt;
  Eigen::Vector2d n(-along.y(), along.x());
  n.normalize();
  // Towards the robot's side of the wall. Near the wall's line that side is uncertain: there the last normal's side is kept,
  // or the waypoint in front of the door would jump across the wall as the robot turns.
  const double side = n.dot(Eigen::Vector2d(odo_.x, odo_.y) - *m.at);
  if (std::abs(side) < kWallSideBand && m.last_normal) {
    if (n.dot(*m.last_normal) < 0) n = -n;
  } else if (side < 0) {
    n = -n;
  }
  return n;
}

Perceiver::Track Perceiver::track(DoorMemory& m, int room, bool commit_rules, const SensorInput& in) {
  const PropositionThresholds& t = config_.thresholds;
  const double w = robot_.camera.width;
  Track out;
  // The wanted door is taken in only from outside other rooms: seen from inside one, through its
  // doorway, the floor under the blob lies beyond walls the camera cannot tell from floor.
  const bool blind = commit_rules && place_ > 0 && place_ != target_.room;
  const DoorSighting* s = (in.findings != nullptr && room > 0 && !blind) ? in.findings->door(room) : nullptr;
  out.sighting = s;
  std::optional<double> whole;  // bearing of the frame's centre, when all of it is in view
  if (s != nullptr) {
    const double c = 0.5 * (s->left + s->right);
    const double bc = now_bearing(std::atan((0.5 - c) * w / focal_));
    m.side = bc >= 0 ? 1 : -1;
    if (whole_in_view(*s)) whole = bc;
  }
  // What the frame says of where the door is: once per frame (an earlier frame's sighting
  // between frames only steers, its bearing turned by the odometry since).
  if (s != nullptr && fresh_) {
    const double c = 0.5 * (s->left + s->right);
    m.seen_at = travelled_;
    // The floor point under a blob's lower edge, only when that edge is in view: a blob cut by
    // the image's bottom (a post seen from close by) stands on floor nearer than the image shows,
    // and its "foot" put the door right in front of the camera (issue 15: leaving a room from
    // beside its door, the exit was placed under the robot and the passage latched into the wall).
    const auto foot = [&](double u, double v) -> std::optional<Eigen::Vector2d> {
      if (v >= 1.0 - t.door_edge_margin) return std::nullopt;
      return floor_point(u, v);
    };
    const auto ground = m.fixed_normal ? std::nullopt : foot(c, s->bottom);
    // A blob cut by the image's side shows part of the door: the floor under its middle is not
    // under the door's (issue 15: from beside a room's door, the exit was placed on a post and
    // the passage latched into it). It gives no first estimate; the robot turns to see it whole.
    const bool cut = cut_left(*s) || cut_right(*s);
    if (whole && m.fixed_normal) {
      // Position from odometry memory; the wall's direction from the floor under the posts.
      const auto gl = foot(s->left, s->bottom_left);
      const auto gr = foot(s->right, s->bottom_right);
      if (gl && gr) m.frame_edges = std::array<Eigen::Vector2d, 2>{to_odometry(*gl), to_odometry(*gr)};
      m.frame_close = gl && gr && 0.5 * (gl->norm() + gr->norm()) <= t.door_ground_range;
    }
    if (whole && !m.fixed_normal) {
      // Bearing rays from the camera to the frame's outer edges (fixed points of the wall): a
      // moving robot's rays to each meet there; the door is midway, its wall runs through both.
      const Eigen::Vector2d o = to_odometry(robot_.camera_mount.translation().head<2>());
      const double edge[2] = {s->left, s->right};
      for (std::size_t k = 0; k < 2; ++k) {
        const double phi = frame_odo_.theta + std::atan((0.5 - edge[k]) * w / focal_);
        const Eigen::Vector2d n(-std::sin(phi), std::cos(phi));
        // A ray far from this edge's estimate saw something else (a post alone, another blob).
        if (m.edge[k] && m.spread_hi[k] - m.spread_lo[k] >= 2.5 * t.door_spread &&
            std::abs(n.dot(*m.edge[k] - o)) > t.door_ray_gate) {
          continue;
        }
        // Older rays fade (odometry drifts, near rays are better).
        const Eigen::Matrix2d nn = n * n.transpose();
        m.normal[k] = t.door_ray_fade * m.normal[k] + nn;
        m.rhs[k] = t.door_ray_fade * m.rhs[k] + nn * o;
        if (!m.first_ray[k]) m.first_ray[k] = phi;
        const double rel = wrap(phi - *m.first_ray[k]);
        m.spread_lo[k] = std::min(m.spread_lo[k], rel);
        m.spread_hi[k] = std::max(m.spread_hi[k], rel);
        if (m.spread_hi[k] - m.spread_lo[k] >= t.door_spread && std::abs(m.normal[k].determinant()) > 1e-12) {
          m.edge[k] = m.normal[k].inverse() * m.rhs[k];
        }
      }
      // The floor under each post in this frame (ground-plane range): one frame's wall line.
      const auto gl = foot(s->left, s->bottom_left);
      const auto gr = foot(s->right, s->bottom_right);
      if (gl && gr) m.frame_edges = std::array<Eigen::Vector2d, 2>{to_odometry(*gl), to_odometry(*gr)};
      // Close by, the floor under the posts is the better estimate (its error grows with the
      // square of the range); farther away, the triangulated edges.
      const bool close = gl && gr && 0.5 * (gl->norm() + gr->norm()) <= t.door_ground_range;
      m.frame_close = close;
      if (close) {
        m.at = 0.5 * ((*m.frame_edges)[0] + (*m.frame_edges)[1]);
      } else if (m.edge[0] && m.edge[1]) {
        m.at = 0.5 * (*m.edge[0] + *m.edge[1]);
      } else if (m.frame_edges) {
        m.at = 0.5 * ((*m.frame_edges)[0] + (*m.frame_edges)[1]);
      } else if (ground) {
        m.at = to_odometry(*ground);
      }
    } else if (!m.at && ground && !cut) {
      m.at = to_odometry(*ground);
    }
  }
  if (m.at && !m.fixed_normal && s == nullptr && travelled_ - m.seen_at > t.door_memory) {
    m = DoorMemory{};
  }
  std::optional<std::pair<double, double>> predicted;
  if (m.at) predicted = bearing_range(*m.at);
  // An estimate the camera should see now (within reach, well inside the view) but has not seen
  // for door_miss_frames fresh frames is wrong (a blob taken for the door, a far rough guess):
  // it is dropped and the door sought again. A doorway known from odometry is kept.
  if (predicted && fresh_ && !m.fixed_normal && !m.passing && !blind) {
    const bool in_view = predicted->second <= t.door_reach &&
                         std::abs(predicted->first) <= 0.3 * robot_.camera.horizontal_fov;
    m.missed = s != nullptr ? 0 : m.missed + (in_view ? 1 : 0);
    // Seen whole, but not where the estimate says (its bearing from the camera off the frame's by
    // more than door_bearing_gate): the estimate came from something else, and is made anew.
    if (whole) {
      const Eigen::Vector2d camera = Eigen::Vector2d(odo_.x, odo_.y) +
                                     Eigen::Rotation2Dd(odo_.theta) * robot_.camera_mount.translation().head<2>();
      const Eigen::Vector2d d = *m.at - camera;
      const double off = std::abs(wrap(std::atan2(d.y(), d.x()) - odo_.theta - *whole));
      m.astray = off > t.door_bearing_gate ? m.astray + 1 : 0;
    }
    if (m.missed >= t.door_miss_frames || m.astray >= t.door_miss_frames) {
      const int side = m.side;
      m = DoorMemory{};
      m.side = side;
      predicted.reset();
    }
  }
  const auto normal = door_normal(m);
  if (normal) m.last_normal = normal;
  // First to the stand-off point on the door's normal (once its edges are triangulated), so
  // that the robot faces the doorway squarely; then at the door itself.
  bool to_waypoint = false;
  m.waypoint.reset();
  // Off the door's normal line by more than door_lateral (knocked aside, or the estimate moved),
  // or close to the doorway (within half the stand-off) without facing it: the final approach
  // would hit a post, so the stand-off point is approached again.
  if (m.waypoint_done && !m.passing && normal) {
    const Eigen::Vector2d along(-normal->y(), normal->x());
    const Eigen::Vector2d rel = Eigen::Vector2d(odo_.x, odo_.y) - *m.at;
    const bool aside = std::abs(along.dot(rel)) > t.door_lateral;
    const bool askew = normal->dot(rel) < 0.5 * t.door_standoff &&
                       std::abs(wrap(odo_.theta - std::atan2(-normal->y(), -normal->x()))) > t.door_align;
    if (aside || askew) m.waypoint_done = false;
  }
  if (!m.passing && !m.waypoint_done && normal) {
    m.waypoint = *m.at + t.door_standoff * *normal;
    const auto [b, r] = bearing_range(*m.waypoint);
    if (r <= t.waypoint_radius || (r <= 2 * t.waypoint_radius && std::abs(b) > 0.5 * kPi)) {
      m.waypoint_done = true;
    } else {
      to_waypoint = true;
      out.steer = b;
      out.centred = std::abs(b) <= t.door_centred;
    }
  }
  if (!to_waypoint) {
    // From the stand-off point, along the door's normal: steer at a point on the normal half a
    // stand-off beyond the doorway, so that the robot stays on the line through the door's
    // centre. Without a normal: by the camera while the whole frame is in view, else by the estimate.
    if (normal && m.waypoint_done) {
      out.steer = bearing_range(*m.at - 0.5 * t.door_standoff * *normal).first;
    } else if (whole) {
      out.steer = whole;
    } else if (predicted) {
      out.steer = predicted->first;
    } else if (s != nullptr) {
      // Cut by one side of the image: towards that side, until the whole frame is in view.
      const double half = 0.5 * robot_.camera.horizontal_fov;
      out.steer = now_bearing(cut_left(*s) != cut_right(*s) ? (cut_left(*s) ? half : -half) : s->bearing);
    }
    out.centred = (s != nullptr || m.fixed_normal) && out.steer && std::abs(*out.steer) <= t.door_centred;
    bool near = out.centred && ((s != nullptr && s->width >= t.door_near_width) || (predicted && predicted->second <= t.door_near_range));
    // Only straight at the doorway: the heading within door_align of the normal into it.
    if (near && normal) near = std::abs(wrap(odo_.theta - std::atan2(-normal->y(), -normal->x()))) <= t.door_align;
    if (near && !m.passing) {
      m.passing = true;
      m.passing_since = travelled_;
      m.passing_heading = odo_.theta;
      m.passing_normal = normal;
      m.passing_place = place_;
      m.nudged = false;
    }
  }
  // Something ahead (the front IR) during a passage: the doorway is not where the estimate puts
  // it (a post, the wall beside it). At the end of the door_bumps-th such passage the estimate is
  // dropped (a doorway known from odometry too: it drifted) and the door sought again by colour.
  // (A person ahead, who steps aside, is no sign of that; person-ahead as the last update set it:
  // the IR's propositions of this update come after the doors'.)
  if (m.passing && obstacle_[0] && !person_ahead_ && !m.bumped) {
    m.bumped = true;
    ++m.bumps;
  }
  // A post felt on one side during a passage through a doorway known from odometry memory (issue
  // 15: leaving a room from beside its door, an exit remembered 3.5 cm off the doorway's centre
  // latched passage after passage into the post, each ended by the turn from it, for the whole
  // budget; sightings do not move such an estimate): the doorway's centre lies further to the
  // other side. The estimate moves door_nudge along the wall, away from the post, once per
  // passage; the stand-off point and the line through the door follow it. (An estimate from
  // sightings is made anew by the next frame.)
  if (m.passing && !m.nudged && m.fixed_normal && obstacle_[1] != obstacle_[2] && m.at && m.passing_normal) {
    const Eigen::Vector2d along(-m.passing_normal->y(), m.passing_normal->x());
    const Eigen::Vector2d away = obstacle_[1] ? Eigen::Vector2d(std::sin(odo_.theta), -std::cos(odo_.theta))
                                              : Eigen::Vector2d(-std::sin(odo_.theta), std::cos(odo_.theta));
    const double sign = along.dot(away) >= 0 ? 1.0 : -1.0;
    *m.at += sign * t.door_nudge * along;
    m.nudged = true;
  }
  // The passage ends after door_pass_distance, or when something (avoiding an obstacle) turned
  // the robot off its line: then the approach starts again from the stand-off point.
  if (m.passing && (travelled_ - m.passing_since > t.door_pass_distance ||
                    std::abs(wrap(odo_.theta - m.passing_heading)) > t.door_align)) {
    if (travelled_ - m.passing_since <= t.door_pass_distance) m.waypoint_done = false;
    // Driven its whole length without the place changing: no doorway was crossed (an estimate
    // with a wrong wall direction sent the robot along the room's wall, lap after lap).
    if (travelled_ - m.passing_since > t.door_pass_distance && place_ == m.passing_place && !m.bumped) ++m.bumps;
    m.passing = false;
    m.bumped = false;
    if (m.bumps >= t.door_bumps) {
      const int side = m.side;
      m = DoorMemory{};
      m.side = side;
      out = Track{s, std::nullopt, false};
      return out;
    }
  }
  if (m.passing) out.steer = whole ? *whole : 0.0;
  // Not while still in a doorway: only once the robot is clear_distance into the corridor (or room).
  const bool clear = travelled_ - place_since_ >= t.clear_distance;
  if (commit_rules && !m.committed && predicted && clear) {
    // Committed once the frame's edges are known (triangulated, or the floor under its posts).
    const bool known = (m.edge[0] || m.frame_edges) && predicted->second <= t.door_reach;
    const bool facing = s != nullptr && s->width >= t.door_facing_width && out.steer && std::abs(*out.steer) <= 3 * t.door_centred;
    if (known || facing) m.committed = true;
  }
  if (m.committed && (!predicted || predicted->second > 1.5 * t.door_reach)) m.committed = false;
  return out;
}

void Perceiver::update_doors(const SensorInput& in) {
  const PropositionThresholds& t = config_.thresholds;
  // The wanted door (the target room's).
  const Track d = track(door_, target_.room, true, in);
  const DoorSighting* s = d.sighting;
  percept_.door = steady(d.steer, percept_.door);
  percept_.door_side = d.steer ? (*d.steer >= 0 ? 1 : -1) : door_.side;
  set(Id::DoorSeen, door_.committed || door_.passing);
  set(Id::DoorCentred, door_.passing || (door_.committed && d.centred));
  set(Id::DoorNear, door_.passing);

  // The way out of the room the robot is in (its own door, by the room's colour), for
  // leave-room: first to the stand-off point in front of it, then through it.
  if (place_ > 0 && place_ != target_.room) {
    if (exit_room_ != place_) {
      exit_ = {};
      exit_room_ = place_;
      // Came in by this room's door: leave by the same doorway, known from odometry.
      if (static_cast<std::size_t>(exit_room_) < entered_by_.size() && entered_by_[exit_room_]) {
        const Entry& e = *entered_by_[exit_room_];
        exit_.at = e.at;
        exit_.fixed_normal = e.into;
      }
    }
    const Track e = track(exit_, exit_room_, false, in);
    const std::optional<double> bearing = steady(e.steer, percept_.exit);
    percept_.exit_waypoint = exit_.waypoint;
    percept_.exit = bearing;
    percept_.exit_side = bearing ? (*bearing >= 0 ? 1 : -1) : exit_.side;
  } else {
    percept_.exit.reset();
    percept_.exit_waypoint.reset();
    exit_room_ = -1;
    exit_.passing = false;
  }
  percept_.passing = door_.passing || exit_.passing;
  percept_.door_at = door_.at;
  percept_.door_waypoint = door_.waypoint;
  percept_.exit_at = exit_room_ > 0 ? exit_.at : std::nullopt;

  // A closed (black) door faced closely while looking for the wanted one, once the search has
  // gone door_closed_search through the corridor without the wanted colour in view: a black door
  // has no colour to tell which it is, and before that it is more likely another room's.
  bool closed = false;
  const double searched = travelled_ - std::max(search_start_, door_.seen_at);
  if (in.findings != nullptr && !in.findings->closed.empty() && s == nullptr && target_.kind == Target::Kind::GoToRoom &&
      place_ == 0 && searched >= t.door_closed_search) {
    const ClosedDoorSighting& c = in.findings->closed.front();
    closed = c.width >= t.door_closed_width && std::abs(now_bearing(c.bearing)) <= t.door_closed_bearing;
  }
  set(Id::DoorClosed, closed);
}

// The way out straight ahead (issue 15): in a room that is not the wanted one, the floor strip
// shows mostly the corridor's grey and the front IR nothing near, so the strip is floor, seen
// through the doorway. From just inside a doorway the frame is out of view or cut to one post
// (the exit estimated on the post, passage after passage into it); the grey beyond it is not.
void Perceiver::update_corridor_ahead(const SensorInput& in) {
  const PropositionThresholds& t = config_.thresholds;
  percept_.corridor.reset();
  const bool ahead = place_ > 0 && place_ != target_.room && in.findings != nullptr &&
                     in.findings->corridor_share >= t.corridor_ahead_share &&
                     std::max(in.ir[2], in.ir[3]) < t.corridor_ahead_clear;
  if (ahead) percept_.corridor = now_bearing(in.findings->corridor_bearing);
  set(Id::CorridorAhead, ahead);
}

// Doorways seen from the corridor, of every colour: where each room's doorway is (the floor under
// both posts of a frame seen whole, within doorway_range), and whether one is beside the robot now.
// Not from inside a room: seen through its doorway, the floor under a blob lies beyond walls.
void Perceiver::update_doorways(const SensorInput& in) {
  const PropositionThresholds& t = config_.thresholds;
  if (in.findings != nullptr && fresh_ && place_ == 0) {
    for (const DoorSighting& s : in.findings->doors) {
      if (s.room <= 0 || !whole_in_view(s)) continue;
      if (s.bottom_left >= 1.0 - t.door_edge_margin || s.bottom_right >= 1.0 - t.door_edge_margin) continue;
      const auto gl = floor_point(s.left, s.bottom_left), gr = floor_point(s.right, s.bottom_right);
      if (!gl || !gr || 0.5 * (gl->norm() + gr->norm()) > t.doorway_range) continue;
      if (doorways_.size() <= static_cast<std::size_t>(s.room)) doorways_.resize(s.room + 1);
      doorways_[s.room] = to_odometry(0.5 * (*gl + *gr));
    }
  }
  // The search's side, once per target, when the robot first stands in the corridor: towards
  // the wanted room's doorway if the map has it (seen before), else the right.
  if (!search_side_ && place_ == 0 && target_.room > 0) {
    search_side_ = -1;
    const auto r = static_cast<std::size_t>(target_.room);
    if (r < doorways_.size() && doorways_[r]) search_side_ = bearing_range(*doorways_[r]).first >= 0 ? 1 : -1;
  }
  percept_.search_side = search_side_.value_or(-1);
  percept_.doorway_beside = {false, false};
  percept_.doorway_ahead = false;
  const double c = std::cos(odo_.theta), sn = std::sin(odo_.theta);
  for (std::size_t room = 0; room < doorways_.size(); ++room) {
    const auto& d = doorways_[room];
    // The wanted room's doorway is no wall: the robot may take it (go-to-room does, once it
    // has the door in view).
    if (!d || static_cast<int>(room) == target_.room) continue;
    // The doorway just come out of is the one the robot stands in, not one beside it.
    if (static_cast<int>(room) == left_room_ && place_ == 0 && travelled_ - place_since_ < t.doorway_lateral) continue;
    const Eigen::Vector2d rel = *d - Eigen::Vector2d(odo_.x, odo_.y);
    const double ahead = c * rel.x() + sn * rel.y(), lateral = -sn * rel.x() + c * rel.y();
    if (std::abs(ahead) <= t.doorway_alongside && std::abs(lateral) <= t.doorway_lateral) {
      percept_.doorway_beside[lateral >= 0 ? 0 : 1] = true;
    }
    if (place_ == 0 && ahead > 0 && ahead <= t.doorway_ahead && std::abs(lateral) <= t.doorway_across) {
      percept_.doorway_ahead = true;
    }
  }
}

// Stuck: while a task module is active (going to a room, finding objects), the odometry has stayed within stuck_distance over stuck_steps
// updates (pinned against a wall while two behaviours undo each other's turns). Then, for
// escape_distance of odometry, `stuck` holds and `open` points away from what the IR sees.
void Perceiver::update_stuck(const SensorInput& in) {
  const PropositionThresholds& t = config_.thresholds;
  const Eigen::Vector2d here(odo_.x, odo_.y);
  const auto n = static_cast<std::size_t>(t.stuck_steps);
  if (last_heading_) turned_ += wrap(odo_.theta - *last_heading_);
  last_heading_ = odo_.theta;
  // An escape ends after escape_distance of odometry, or after stuck_steps updates whatever happened.
  if (escape_ && (travelled_ >= escape_->until || --escape_->updates_left <= 0)) escape_.reset();
  // Also during a doorway's passage: one latched with a person in the doorway never ends by the
  // distance driven (issue 15: 5,000 steps face to face, the passage latched, never stuck).
  if (!escape_ && target_.kind != Target::Kind::None) {
    // Heading unwrapped, so that a robot scanning on the spot (turning on and on) is not stuck.
    const Eigen::Vector3d now(here.x(), here.y(), turned_);
    if (recent_.size() < n) {
      recent_.push_back(now);
    } else {
      recent_[recent_next_] = now;
    }
    recent_next_ = (recent_next_ + 1) % n;
    if (recent_.size() == n) {
      double spread = 0, turn = 0;
      for (const auto& q : recent_) {
        spread = std::max(spread, (q.head<2>() - here).norm());
        turn = std::max(turn, std::abs(q.z() - turned_));
      }
      if (spread < t.stuck_distance && turn < t.stuck_turn) {
        // A passage in progress ends: the approach starts again from the stand-off point.
        door_.passing = false;
        exit_.passing = false;
        // Away from what the IR sees (the readings' vector sum, reversed), fixed in the odometry
        // frame for the whole escape; nothing in range: back the way it came.
        Eigen::Vector2d push(0, 0);
        for (std::size_t i = 0; i < robot_.sensors.size(); ++i) {
          const double h = robot_.sensors[i].heading;
          push -= in.ir[i] * Eigen::Vector2d(std::cos(h), std::sin(h));
        }
        const double away = push.norm() > 1e-9 ? std::atan2(push.y(), push.x()) : kPi;
        escape_ = Escape{wrap(odo_.theta + away), travelled_ + t.escape_distance, t.stuck_steps};
        recent_.clear();
        recent_next_ = 0;
        // The approach starts afresh from wherever the escape ends.
        door_.waypoint_done = false;
        exit_.waypoint_done = false;
      }
    }
  } else if (!escape_) {
    recent_.clear();
    recent_next_ = 0;
  }
  percept_.open.reset();
  if (escape_) percept_.open = wrap(escape_->heading - odo_.theta);
  set(Id::Stuck, escape_.has_value());
}

const behaviour::PropositionTable& Perceiver::update(const SensorInput& in) {
  const PropositionThresholds& t = config_.thresholds;
  odo_ = in.odometry;
  fresh_ = in.fresh_frame;
  frame_odo_ = fresh_ ? in.odometry : in.frame_odometry;
  const Eigen::Vector2d here(odo_.x, odo_.y);
  if (last_odo_) travelled_ += (here - *last_odo_).norm();
  last_odo_ = here;

  update_place(in);
  percept_.room = place_;

  // Where the robot is, relative to the target room.
  const bool in_room = target_.room > 0 && place_ == target_.room;
  if (first_update_) in_room_at_start_ = in_room;
  if (!in_room) {
    in_room_at_start_ = false;
    entered_at_.reset();
  } else if (!entered_at_) {
    entered_at_ = travelled_;
    if (door_.passing) door_passed_ = true;
  }
  set(Id::InCorridor, place_ == 0);
  set(Id::InRoom, in_room);
  set(Id::AtGoalRoom, in_room && (in_room_at_start_ || travelled_ - *entered_at_ >= t.clear_distance));

  update_doors(in);
  update_corridor_ahead(in);
  update_doorways(in);
  set(Id::DoorPassed, door_passed_);
  update_stuck(in);

  // Light: strongest reading, which sensor, the vector sum's bearing.
  const auto& light = in.light;
  const auto brightest = std::max_element(light.begin(), light.end());
  const int arg = static_cast<int>(brightest - light.begin());
  percept_.light_max = *brightest;
  bool light_seen = *brightest - ambient_ >= t.light_seen;
  {
    double sx = 0, sy = 0;
    for (int i = 0; i < robot::kSensorCount; ++i) {
      const double v = std::max(0.0, light[i] - ambient_);
      sx += v * std::cos(robot_.sensors[i].heading);
      sy += v * std::sin(robot_.sensors[i].heading);
    }
    if (light_seen) {
      percept_.light = std::atan2(sy, sx);
      percept_.light_side = *percept_.light >= 0 ? 1 : -1;
    } else {
      percept_.light.reset();
    }
  }
  bool under = *brightest >= t.under_light;
  bool ahead = light_seen && (arg == 2 || arg == 3);
  bool near_lamp = *brightest >= t.object_zone;
  // A dark lamp (the sensors see no light) seen by the camera while finding objects: the light's
  // propositions follow from where it hangs, the grip point's distance below its centre.
  update_lamp(in);
  percept_.light_by_camera = false;
  if (!light_seen && lamp_ && target_.kind == Target::Kind::FindObjects) {
    const auto [b, r] = bearing_range(*lamp_);
    const Eigen::Vector2d grip = Eigen::Vector2d(odo_.x, odo_.y) + Eigen::Rotation2Dd(odo_.theta) * robot_.grip_point;
    const double below = (grip - *lamp_).norm();
    percept_.light = b;
    percept_.light_side = b >= 0 ? 1 : -1;
    percept_.light_by_camera = true;
    light_seen = true;
    ahead = std::abs(b) <= t.lamp_ahead || below <= t.lamp_under;
    under = below <= t.lamp_under;
    near_lamp = below <= t.lamp_zone;
  }
  set(Id::LightSeen, light_seen);
  set(Id::LightAhead, ahead);
  set(Id::UnderLight, under);

  // IR. Near the lamp, while finding objects, the front arc's echoes are the object there.
  const auto& ir = in.ir;
  const bool zone = target_.kind == Target::Kind::FindObjects && near_lamp;
  const double front = std::max(ir[2], ir[3]);
  // The sensors across the heading count only closer (obstacle_beside), on the obstacle scale;
  // in the corridor, outside a doorway's passage, the side of the wall the search follows keeps
  // its sensor at obstacle (the follower's guard along that wall).
  const bool doorway = place_ > 0 || door_.passing || exit_.passing;
  const bool follows_right = search_side_.value_or(-1) < 0;
  const double beside = t.obstacle / t.obstacle_beside;
  const double left = zone ? ir[0] : std::max((doorway || follows_right ? beside : 1.0) * ir[0], ir[1]);
  const double right = zone ? ir[5] : std::max(ir[4], (doorway || !follows_right ? beside : 1.0) * ir[5]);
  // With hysteresis: an obstacle stays until its reading falls below obstacle_release, so that
  // avoiding it is not undone by the next step's behaviour turning back into it.
  const double reading[3] = {zone ? 0.0 : front, left, right};
  const bool front_before = obstacle_[0];
  for (int k = 0; k < 3; ++k) obstacle_[k] = reading[k] >= (obstacle_[k] ? t.obstacle_release : t.obstacle);
  // An obstacle ahead, new this step, at a corner of the corridor (a wall in following range on
  // one side, none on the other): turn from it to the open side, the way the corridor goes on; kept
  // until it is out of range. Anywhere else (a wall met head-on, a room: its lamp, its object, a
  // doorway's posts) the turn keeps its fixed side, to the left.
  if (obstacle_[0] && !front_before) {
    const bool wall_left = ir[0] >= t.wall, wall_right = ir[5] >= t.wall;
    percept_.open_side = place_ == 0 && wall_left && !wall_right ? -1 : 1;
  }
  set(Id::ObstacleFront, obstacle_[0]);
  set(Id::ObstacleLeft, obstacle_[1]);
  set(Id::ObstacleRight, obstacle_[2]);
  // A person close in view while the IR senses something near: the person, who gives way.
  const PersonSighting* person = in.findings != nullptr && in.findings->person ? &*in.findings->person : nullptr;
  const bool person_close = (obstacle_[0] || obstacle_[1] || obstacle_[2]) && person != nullptr &&
                            person->right - person->left >= t.person_ahead_width;
  person_steps_ = person_close ? person_steps_ + 1 : 0;
  person_ahead_ = person_close && person_steps_ <= t.person_wait_steps;
  set(Id::PersonAhead, person_ahead_);
  if (std::max(ir[0], ir[1]) >= t.wall) wall_seen_at_[0] = travelled_;
  if (std::max(ir[5], ir[4]) >= t.wall) wall_seen_at_[1] = travelled_;
  percept_.wall_since = {travelled_ - wall_seen_at_[0], travelled_ - wall_seen_at_[1]};
  set(Id::WallLeft, ir[0] >= t.wall && ir[0] < t.obstacle);
  set(Id::WallRight, ir[5] >= t.wall && ir[5] < t.obstacle);
  {
    double sum = 0, weighted = 0, arc = 0;
    for (int i = 1; i <= 4; ++i) {
      sum += ir[i];
      weighted += ir[i] * robot_.sensors[i].heading;
      arc = std::max(arc, ir[i]);
    }
    if (zone && arc >= t.object_seen && sum > 0) {
      percept_.object = weighted / sum;
    } else {
      percept_.object = percept_.light;
    }
    if (percept_.object) percept_.object_side = *percept_.object >= 0 ? 1 : -1;
  }

  // Gripper.
  const bool held = in.grip_closed && in.object_present;
  set(Id::ObjectHeld, held);
  set(Id::ArmDown, in.arm_down);
  set(Id::ObjectNear, (in.arm_down && !in.grip_closed && in.object_present) || (zone && front >= t.object_near));
  if (target_.kind == Target::Kind::FindObjects && target_.deliver && was_held_ && !held && in_room && under) {
    released_here_ = true;
  }
  was_held_ = held;
  bool handled = false;
  if (target_.kind == Target::Kind::FindObjects) handled = target_.deliver ? released_here_ : held;
  set(Id::ObjectHandled, handled);

  first_update_ = false;
  return table_;
}

}  // namespace officebot::perception
