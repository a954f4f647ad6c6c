#include "officebot/perception/propositions.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string_view>

#include <Eigen/Geometry>

#include "officebot/core/yaml.hpp"
#include "officebot/perception/registry.hpp"

namespace officebot::perception {

namespace {

constexpr double kPi = std::numbers::pi;

using detail::wrap;

// A bearing to steer by, kept on the side it was last on while the target stays nearly behind
// the robot: wrapped to (-pi, pi] it would flip sign each step and the robot would rock on the spot.
std::optional<double> steady(std::optional<double> b, std::optional<double> previous) {
  constexpr double kBehind = 0.85 * kPi;
  if (b && previous && std::abs(*b) > kBehind && std::abs(*previous) > kBehind && (*b > 0) != (*previous > 0)) {
    return *b > 0 ? *b - 2 * kPi : *b + 2 * kPi;
  }
  return b;
}

PerceptionConfig read_config(const YamlDoc& doc) {
  doc.expect_format("officebot-perception", 1);
  const YAML::Node& root = doc.root();
  doc.expect_map(root, {"format", "doc", "detector", "propositions"});
  PerceptionConfig c;
  c.source = doc.file();
  if (const YAML::Node d = root["detector"]) {
    doc.expect_map(d, {"door_saturation", "door_value", "door_value_relative", "hue_tolerance", "brightness_percentile",
                       "black_value", "black_relative", "black_saturation", "black_any_value", "closed_horizon_margin",
                       "closed_top_min", "closed_row_tolerance", "closed_row_slack", "closed_width_slack",
                       "closed_frame_width", "closed_fill", "closed_merge_gap", "min_area", "floor_strip",
                       "floor_saturation_min", "floor_saturation_max", "grey_saturation", "grey_value_max",
                       "floor_majority", "floor_cell", "lamp_saturation", "lamp_value", "lamp_strip", "lamp_lit",
                       "person_hue", "person_hue_tolerance", "person_saturation_min", "person_saturation_max",
                       "person_value", "person_min_area"});
    DetectorConfig& k = c.detector;
    k.door_saturation = doc.number_in_or(d, "door_saturation", 0, 1, k.door_saturation);
    k.door_value = doc.number_in_or(d, "door_value", 0, 1, k.door_value);
    k.hue_tolerance = doc.number_in_or(d, "hue_tolerance", 1, 90, k.hue_tolerance);
    k.door_value_relative = doc.number_in_or(d, "door_value_relative", 0, 1, k.door_value_relative);
    k.brightness_percentile = doc.number_in_or(d, "brightness_percentile", 0, 1, k.brightness_percentile);
    k.black_value = doc.number_in_or(d, "black_value", 0, 1, k.black_value);
    k.black_relative = doc.number_in_or(d, "black_relative", 0, 1, k.black_relative);
    k.black_saturation = doc.number_in_or(d, "black_saturation", 0, 1, k.black_saturation);
    k.black_any_value = doc.number_in_or(d, "black_any_value", 0, 1, k.black_any_value);
    k.closed_horizon_margin = doc.number_in_or(d, "closed_horizon_margin", 0, 100, k.closed_horizon_margin);
    k.closed_top_min = doc.number_in_or(d, "closed_top_min", 0, 1, k.closed_top_min);
    k.closed_row_tolerance = doc.number_in_or(d, "closed_row_tolerance", 0, 100, k.closed_row_tolerance);
    k.closed_row_slack = doc.number_in_or(d, "closed_row_slack", 0, 10, k.closed_row_slack);
    k.closed_width_slack = doc.number_in_or(d, "closed_width_slack", 0, 100, k.closed_width_slack);
    k.closed_frame_width = doc.number_in_or(d, "closed_frame_width", 1, 10, k.closed_frame_width);
    k.closed_fill = doc.number_in_or(d, "closed_fill", 0, 1, k.closed_fill);
    k.closed_merge_gap = static_cast<int>(doc.number_in_or(d, "closed_merge_gap", 1, 100, k.closed_merge_gap));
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
    : Perceiver(vocabulary, robot, std::move(config), PropositionRegistry::builtin()) {}

Perceiver::Perceiver(const behaviour::Vocabulary& vocabulary, const robot::RobotModel& robot, PerceptionConfig config,
                     const PropositionRegistry& registry)
    : config_(std::move(config)), robot_(robot) {
  ambient_ = robot_.light_ambient;
  focal_ = 0.5 * robot_.camera.width / std::tan(0.5 * robot_.camera.horizontal_fov);
  const double strip = std::max(1, static_cast<int>(config_.detector.floor_strip * robot_.camera.height));
  if (auto p = view().floor_point(0.5, 1.0 - 0.5 * strip / robot_.camera.height)) look_ahead_ = *p;

  // Every observed proposition of the vocabulary by its registered rule, in vocabulary order.
  const auto& props = vocabulary.propositions;
  for (std::size_t i = 0; i < props.size(); ++i) {
    const auto id = static_cast<behaviour::PropositionId>(i);
    const behaviour::Proposition& p = props[id];
    if (p.derivation != behaviour::Derivation::None) continue;
    const PropositionRegistry::Entry* entry = registry.find(p.name);
    if (entry == nullptr) {
      throw std::invalid_argument("perception computes no proposition '" + p.name + "' (declared in " + props.origin +
                                  "; registered: " + behaviour::join_names(registry.names()) + ")");
    }
    const auto values = props.parameters(id);
    if (values.size() != entry->declaration.parameters.size()) {
      throw std::invalid_argument("proposition '" + p.name + "' of " + props.origin + " has " +
                                  std::to_string(values.size()) + " parameter values; its registration declares " +
                                  std::to_string(entry->declaration.parameters.size()));
    }
    observed_.push_back({id, entry->implementation, std::vector<double>(values.begin(), values.end())});
  }
  table_ = behaviour::PropositionTable(props.size());
  floor_.reserve(static_cast<std::size_t>(config_.thresholds.floor_memory));
}

void Perceiver::set_target(const Target& target) {
  target_ = target;
  search_side_.reset();
  door_.reset();
  exit_.reset();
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

TrackView Perceiver::view() const {
  TrackView v;
  v.thresholds = &config_.thresholds;
  v.robot = &robot_;
  v.focal = focal_;
  v.odo = odo_;
  v.frame_odo = frame_odo_;
  v.fresh = fresh_;
  v.travelled = travelled_;
  v.place_since = place_since_;
  v.place = place_;
  v.obstacle_front = obstacle_[0];
  v.obstacle_left = obstacle_[1];
  v.obstacle_right = obstacle_[2];
  v.person_ahead = person_ahead_;
  return v;
}

void Perceiver::set(Id id, bool value) { facts_.values[static_cast<std::size_t>(id)] = value; }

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
  const TrackView v = view();
  const auto edge = v.point_at_height(u, l.bottom, l.underside);
  if (!edge || edge->norm() > t.lamp_range) return;
  // The lower edge seen is the underside's near side: the centre is half the body further on.
  const Eigen::Vector2d from_camera = *edge - robot_.camera_mount.translation().head<2>();
  const Eigen::Vector2d centre = *edge + l.half_depth * from_camera.normalized();
  lamp_ = v.to_odometry(centre);
}

void Perceiver::update_place(const SensorInput& in) {
  const PropositionThresholds& t = config_.thresholds;
  const Eigen::Vector2d here(odo_.x, odo_.y);
  if (in.findings != nullptr && in.findings->floor_room >= 0) {
    const int seen = in.findings->floor_room;
    // The floor strip's class, stored at the odometry point it was seen at (once per frame).
    const Eigen::Vector2d q = view().to_odometry(look_ahead_);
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
        if (s.room == target_.room && door_.at() && (*door_.at() - here).norm() <= 2 * t.door_near_range + 0.1) {
          if (const auto normal = door_.passing_normal() ? door_.passing_normal() : door_.wall_normal(view())) {
            entered_by_[s.room] = Entry{*door_.at(), normal->dot(heading) >= 0 ? *normal : Eigen::Vector2d(-*normal)};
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

void Perceiver::update_doors(const SensorInput& in) {
  const PropositionThresholds& t = config_.thresholds;
  const TrackView v = view();
  // The wanted door (the target room's), taken in only from outside other rooms: seen from inside
  // one, through its doorway, the floor under the blob lies beyond walls the camera cannot tell
  // from floor.
  const bool blind = place_ > 0 && place_ != target_.room;
  const DoorSighting* s = (in.findings != nullptr && target_.room > 0 && !blind) ? in.findings->door(target_.room) : nullptr;
  const DoorTracker::Track d = door_.update(s, true, blind, v);
  percept_.door = steady(d.steer, percept_.door);
  percept_.door_side = d.steer ? (*d.steer >= 0 ? 1 : -1) : door_.side();
  set(Id::DoorSeen, door_.committed() || door_.passing());
  set(Id::DoorCentred, door_.passing() || (door_.committed() && d.centred));
  set(Id::DoorNear, door_.passing());

  // The way out of the room the robot is in (its own door, by the room's colour), for
  // leave-room: first to the stand-off point in front of it, then through it.
  if (place_ > 0 && place_ != target_.room) {
    if (exit_room_ != place_) {
      exit_.reset();
      exit_room_ = place_;
      // Came in by this room's door: leave by the same doorway, known from odometry.
      if (static_cast<std::size_t>(exit_room_) < entered_by_.size() && entered_by_[exit_room_]) {
        const Entry& e = *entered_by_[exit_room_];
        exit_.remember(e.at, e.into);
      }
    }
    const DoorSighting* es = (in.findings != nullptr && exit_room_ > 0) ? in.findings->door(exit_room_) : nullptr;
    const DoorTracker::Track e = exit_.update(es, false, false, v);
    const std::optional<double> bearing = steady(e.steer, percept_.exit);
    percept_.exit_waypoint = exit_.waypoint();
    percept_.exit = bearing;
    percept_.exit_side = bearing ? (*bearing >= 0 ? 1 : -1) : exit_.side();
  } else {
    percept_.exit.reset();
    percept_.exit_waypoint.reset();
    exit_room_ = -1;
    exit_.end_passage();
  }
  percept_.passing = door_.passing() || exit_.passing();
  percept_.door_at = door_.at();
  percept_.door_waypoint = door_.waypoint();
  percept_.exit_at = exit_room_ > 0 ? exit_.at() : std::nullopt;

  // A closed (black) door faced closely while looking for the wanted one, once the search has
  // gone door_closed_search through the corridor without the wanted colour in view: a black door
  // has no colour to tell which it is, and before that it is more likely another room's.
  bool closed = false;
  const double searched = travelled_ - std::max(search_start_, door_.seen_at());
  if (in.findings != nullptr && !in.findings->closed.empty() && s == nullptr && target_.kind == Target::Kind::GoToRoom &&
      place_ == 0 && searched >= t.door_closed_search) {
    const ClosedDoorSighting& c = in.findings->closed.front();
    closed = c.width >= t.door_closed_width && std::abs(v.now_bearing(c.bearing)) <= t.door_closed_bearing;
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
  if (ahead) percept_.corridor = view().now_bearing(in.findings->corridor_bearing);
  set(Id::CorridorAhead, ahead);
}

// Doorways seen from the corridor, of every colour: where each room's doorway is (the floor under
// both posts of a frame seen whole, within doorway_range), and whether one is beside the robot now.
// Not from inside a room: seen through its doorway, the floor under a blob lies beyond walls.
void Perceiver::update_doorways(const SensorInput& in) {
  const PropositionThresholds& t = config_.thresholds;
  if (in.findings != nullptr && fresh_ && place_ == 0) {
    const TrackView v = view();
    for (const DoorSighting& s : in.findings->doors) {
      if (s.room <= 0 || !v.whole_in_view(s)) continue;
      if (s.bottom_left >= 1.0 - t.door_edge_margin || s.bottom_right >= 1.0 - t.door_edge_margin) continue;
      const auto gl = v.floor_point(s.left, s.bottom_left), gr = v.floor_point(s.right, s.bottom_right);
      if (!gl || !gr || 0.5 * (gl->norm() + gr->norm()) > t.doorway_range) continue;
      if (doorways_.size() <= static_cast<std::size_t>(s.room)) doorways_.resize(s.room + 1);
      doorways_[s.room] = v.to_odometry(0.5 * (*gl + *gr));
    }
  }
  // The search's side, once per target, when the robot first stands in the corridor: towards
  // the wanted room's doorway if the map has it (seen before), else the right.
  if (!search_side_ && place_ == 0 && target_.room > 0) {
    search_side_ = -1;
    const auto r = static_cast<std::size_t>(target_.room);
    if (r < doorways_.size() && doorways_[r]) search_side_ = view().bearing_range(*doorways_[r]).first >= 0 ? 1 : -1;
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
        door_.end_passage();
        exit_.end_passage();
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
        door_.approach_again();
        exit_.approach_again();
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
  odo_ = in.odometry;
  fresh_ = in.fresh_frame;
  frame_odo_ = fresh_ ? in.odometry : in.frame_odometry;
  const Eigen::Vector2d here(odo_.x, odo_.y);
  if (last_odo_) travelled_ += (here - *last_odo_).norm();
  last_odo_ = here;

  update_place(in);
  percept_.room = place_;
  const bool in_room = update_room();

  update_doors(in);
  update_corridor_ahead(in);
  update_doorways(in);
  set(Id::DoorPassed, door_passed_);
  update_stuck(in);

  const Lights lights = update_light(in);
  // Near the lamp, while finding objects, the front arc's echoes are the object there.
  const bool zone = target_.kind == Target::Kind::FindObjects && lights.near_lamp;
  update_ir(in, zone);
  update_gripper(in, in_room, lights.under, zone);

  // The vocabulary's observed propositions, each by its registered rule.
  for (const Observed& o : observed_) table_.set(o.id, o.rule(PropositionCall{in, percept_, facts_, target_, o.parameters}));
  first_update_ = false;
  return table_;
}

// Where the robot is, relative to the target room: in-corridor, in-room, at-goal-room.
bool Perceiver::update_room() {
  const PropositionThresholds& t = config_.thresholds;
  const bool in_room = target_.room > 0 && place_ == target_.room;
  if (first_update_) in_room_at_start_ = in_room;
  if (!in_room) {
    in_room_at_start_ = false;
    entered_at_.reset();
  } else if (!entered_at_) {
    entered_at_ = travelled_;
    if (door_.passing()) door_passed_ = true;
  }
  set(Id::InCorridor, place_ == 0);
  set(Id::InRoom, in_room);
  set(Id::AtGoalRoom, in_room && (in_room_at_start_ || travelled_ - *entered_at_ >= t.clear_distance));
  return in_room;
}

// Light: the light sensors' propositions, or a dark lamp's seen by the camera.
Perceiver::Lights Perceiver::update_light(const SensorInput& in) {
  const PropositionThresholds& t = config_.thresholds;
  // The strongest reading, which sensor, the vector sum's bearing.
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
    const auto [b, r] = view().bearing_range(*lamp_);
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
  return {under, near_lamp};
}

// IR: obstacles (with hysteresis), person-ahead, walls in following range, the object's bearing.
void Perceiver::update_ir(const SensorInput& in, bool zone) {
  const PropositionThresholds& t = config_.thresholds;
  const auto& ir = in.ir;
  const double front = std::max(ir[2], ir[3]);
  // The sensors across the heading count only closer (obstacle_beside), on the obstacle scale;
  // in the corridor, outside a doorway's passage, the side of the wall the search follows keeps
  // its sensor at obstacle (the follower's guard along that wall).
  const bool doorway = place_ > 0 || door_.passing() || exit_.passing();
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
}

// Gripper: held, arm down, the object near, handled.
void Perceiver::update_gripper(const SensorInput& in, bool in_room, bool under, bool zone) {
  const PropositionThresholds& t = config_.thresholds;
  const double front = std::max(in.ir[2], in.ir[3]);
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
}

}  // namespace officebot::perception
