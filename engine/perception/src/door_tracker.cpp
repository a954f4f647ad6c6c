#include "officebot/perception/door_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "officebot/perception/propositions.hpp"

namespace officebot::perception {
namespace {

constexpr double kPi = std::numbers::pi;
// m: closer than this to a door's wall line, which side the robot is on is not trusted.
constexpr double kWallSideBand = 0.03;

using detail::wrap;

}  // namespace

std::optional<Eigen::Vector2d> TrackView::floor_point(double u, double v) const { return point_at_height(u, v, 0.0); }

std::optional<Eigen::Vector2d> TrackView::point_at_height(double u, double v, double z) const {
  // The ray through (u, v) in the camera frame (x optical axis, y left, z up), into the robot
  // frame, to the plane at height z (the floor: z = 0 in the robot frame).
  const double w = robot->camera.width, h = robot->camera.height;
  const Eigen::Vector3d ray((1.0), (0.5 - u) * w / focal, (0.5 - v) * h / focal);
  const Eigen::Vector3d dir = robot->camera_mount.linear() * ray;
  const Eigen::Vector3d origin = robot->camera_mount.translation();
  const double rise = z - origin.z();
  if (rise * dir.z() <= 0 || std::abs(dir.z()) < 1e-6) return std::nullopt;
  const double t = rise / dir.z();
  return Eigen::Vector2d(origin.x() + t * dir.x(), origin.y() + t * dir.y());
}

Eigen::Vector2d TrackView::to_odometry(const Eigen::Vector2d& p) const {
  const double c = std::cos(frame_odo.theta), s = std::sin(frame_odo.theta);
  return {frame_odo.x + c * p.x() - s * p.y(), frame_odo.y + s * p.x() + c * p.y()};
}

double TrackView::now_bearing(double frame_bearing) const {
  return fresh ? frame_bearing : wrap(frame_bearing - wrap(odo.theta - frame_odo.theta));
}

std::pair<double, double> TrackView::bearing_range(const Eigen::Vector2d& q) const {
  const Eigen::Vector2d d = q - Eigen::Vector2d(odo.x, odo.y);
  return {wrap(std::atan2(d.y(), d.x()) - odo.theta), d.norm()};
}

bool TrackView::cut_left(const DoorSighting& s) const { return s.left <= thresholds->door_edge_margin; }
bool TrackView::cut_right(const DoorSighting& s) const { return s.right >= 1.0 - thresholds->door_edge_margin; }

bool TrackView::whole_in_view(const DoorSighting& s) const {
  const double aspect = (s.width * robot->camera.width) / std::max(1e-9, s.height * robot->camera.height);
  return !cut_left(s) && !cut_right(s) && aspect >= thresholds->door_min_aspect;
}

std::optional<Eigen::Vector2d> DoorTracker::wall_normal(const TrackView& v) const {
  const Memory& m = m_;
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
  // Towards the robot's side of the wall. Near the wall's line that side is uncertain: there the
  // last normal's side is kept, or the waypoint in front of the door would jump across the wall as
  // the robot turns.
  const double robot_side = n.dot(Eigen::Vector2d(v.odo.x, v.odo.y) - *m.at);
  if (std::abs(robot_side) < kWallSideBand && m.last_normal) {
    if (n.dot(*m.last_normal) < 0) n = -n;
  } else if (robot_side < 0) {
    n = -n;
  }
  return n;
}

void DoorTracker::drop() {
  const int side = m_.side;
  m_ = {};
  m_.side = side;
}

DoorTracker::Track DoorTracker::update(const DoorSighting* s, bool commit_rules, bool blind, const TrackView& v) {
  const PropositionThresholds& t = *v.thresholds;
  const double w = v.robot->camera.width;
  Memory& m = m_;
  Track out;
  out.sighting = s;
  std::optional<double> whole;  // bearing of the frame's centre, when all of it is in view
  if (s != nullptr) {
    const double c = 0.5 * (s->left + s->right);
    const double bc = v.now_bearing(std::atan((0.5 - c) * w / v.focal));
    m.side = bc >= 0 ? 1 : -1;
    if (v.whole_in_view(*s)) whole = bc;
  }
  // What the frame says of where the door is: once per frame (an earlier frame's sighting
  // between frames only steers, its bearing turned by the odometry since).
  if (s != nullptr && v.fresh) observe(s, whole.has_value(), v);
  std::optional<std::pair<double, double>> predicted;
  forget(s, whole, blind, predicted, v);
  steer(s, whole, predicted, out, v);
  if (!pass(v)) return Track{s, std::nullopt, false};
  if (m.passing) out.steer = whole ? *whole : 0.0;
  // Not while still in a doorway: only once the robot is clear_distance into the corridor (or room).
  const bool clear = v.travelled - v.place_since >= t.clear_distance;
  if (commit_rules && !m.committed && predicted && clear) {
    // Committed once the frame's edges are known (triangulated, or the floor under its posts).
    const bool known = (m.edge[0] || m.frame_edges) && predicted->second <= t.door_reach;
    const bool facing = s != nullptr && s->width >= t.door_facing_width && out.steer && std::abs(*out.steer) <= 3 * t.door_centred;
    if (known || facing) m.committed = true;
  }
  if (m.committed && (!predicted || predicted->second > 1.5 * t.door_reach)) m.committed = false;
  return out;
}

void DoorTracker::observe(const DoorSighting* s, bool whole, const TrackView& v) {
  const PropositionThresholds& t = *v.thresholds;
  const double w = v.robot->camera.width;
  Memory& m = m_;
  const double c = 0.5 * (s->left + s->right);
  m.seen_at = v.travelled;
  // The floor point under a blob's lower edge, only when that edge is in view: a blob cut by
  // the image's bottom (a post seen from close by) stands on floor nearer than the image shows,
  // and its "foot" put the door right in front of the camera (issue 15: leaving a room from
  // beside its door, the exit was placed under the robot and the passage latched into the wall).
  const auto foot = [&](double u, double row) -> std::optional<Eigen::Vector2d> {
    if (row >= 1.0 - t.door_edge_margin) return std::nullopt;
    return v.floor_point(u, row);
  };
  const auto ground = m.fixed_normal ? std::nullopt : foot(c, s->bottom);
  // A blob cut by the image's side shows part of the door: the floor under its middle is not
  // under the door's (issue 15: from beside a room's door, the exit was placed on a post and
  // the passage latched into it). It gives no first estimate; the robot turns to see it whole.
  const bool cut = v.cut_left(*s) || v.cut_right(*s);
  if (whole && m.fixed_normal) {
    // Position from odometry memory; the wall's direction from the floor under the posts.
    const auto gl = foot(s->left, s->bottom_left);
    const auto gr = foot(s->right, s->bottom_right);
    if (gl && gr) m.frame_edges = std::array<Eigen::Vector2d, 2>{v.to_odometry(*gl), v.to_odometry(*gr)};
    m.frame_close = gl && gr && 0.5 * (gl->norm() + gr->norm()) <= t.door_ground_range;
  }
  if (whole && !m.fixed_normal) {
    // Bearing rays from the camera to the frame's outer edges (fixed points of the wall): a
    // moving robot's rays to each meet there; the door is midway, its wall runs through both.
    const Eigen::Vector2d o = v.to_odometry(v.robot->camera_mount.translation().head<2>());
    const double edge[2] = {s->left, s->right};
    for (std::size_t k = 0; k < 2; ++k) {
      const double phi = v.frame_odo.theta + std::atan((0.5 - edge[k]) * w / v.focal);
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
    if (gl && gr) m.frame_edges = std::array<Eigen::Vector2d, 2>{v.to_odometry(*gl), v.to_odometry(*gr)};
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
      m.at = v.to_odometry(*ground);
    }
  } else if (!m.at && ground && !cut) {
    m.at = v.to_odometry(*ground);
  }
}

void DoorTracker::forget(const DoorSighting* s, std::optional<double> whole, bool blind,
                         std::optional<std::pair<double, double>>& predicted, const TrackView& v) {
  const PropositionThresholds& t = *v.thresholds;
  Memory& m = m_;
  if (m.at && !m.fixed_normal && s == nullptr && v.travelled - m.seen_at > t.door_memory) {
    m_ = {};
  }
  if (m.at) predicted = v.bearing_range(*m.at);
  // An estimate the camera should see now (within reach, well inside the view) but has not seen
  // for door_miss_frames fresh frames is wrong (a blob taken for the door, a far rough guess):
  // it is dropped and the door sought again. A doorway known from odometry is kept.
  if (predicted && v.fresh && !m.fixed_normal && !m.passing && !blind) {
    const bool in_view = predicted->second <= t.door_reach &&
                         std::abs(predicted->first) <= 0.3 * v.robot->camera.horizontal_fov;
    m.missed = s != nullptr ? 0 : m.missed + (in_view ? 1 : 0);
    // Seen whole, but not where the estimate says (its bearing from the camera off the frame's by
    // more than door_bearing_gate): the estimate came from something else, and is made anew.
    if (whole) {
      const Eigen::Vector2d camera = Eigen::Vector2d(v.odo.x, v.odo.y) +
                                     Eigen::Rotation2Dd(v.odo.theta) * v.robot->camera_mount.translation().head<2>();
      const Eigen::Vector2d d = *m.at - camera;
      const double off = std::abs(wrap(std::atan2(d.y(), d.x()) - v.odo.theta - *whole));
      m.astray = off > t.door_bearing_gate ? m.astray + 1 : 0;
    }
    if (m.missed >= t.door_miss_frames || m.astray >= t.door_miss_frames) {
      drop();
      predicted.reset();
    }
  }
}

void DoorTracker::steer(const DoorSighting* s, std::optional<double> whole,
                        const std::optional<std::pair<double, double>>& predicted, Track& out, const TrackView& v) {
  const PropositionThresholds& t = *v.thresholds;
  Memory& m = m_;
  const auto normal = wall_normal(v);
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
    const Eigen::Vector2d rel = Eigen::Vector2d(v.odo.x, v.odo.y) - *m.at;
    const bool aside = std::abs(along.dot(rel)) > t.door_lateral;
    const bool askew = normal->dot(rel) < 0.5 * t.door_standoff &&
                       std::abs(wrap(v.odo.theta - std::atan2(-normal->y(), -normal->x()))) > t.door_align;
    if (aside || askew) m.waypoint_done = false;
  }
  if (!m.passing && !m.waypoint_done && normal) {
    m.waypoint = *m.at + t.door_standoff * *normal;
    const auto [b, r] = v.bearing_range(*m.waypoint);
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
      out.steer = v.bearing_range(*m.at - 0.5 * t.door_standoff * *normal).first;
    } else if (whole) {
      out.steer = whole;
    } else if (predicted) {
      out.steer = predicted->first;
    } else if (s != nullptr) {
      // Cut by one side of the image: towards that side, until the whole frame is in view.
      const double half = 0.5 * v.robot->camera.horizontal_fov;
      out.steer = v.now_bearing(v.cut_left(*s) != v.cut_right(*s) ? (v.cut_left(*s) ? half : -half) : s->bearing);
    }
    out.centred = (s != nullptr || m.fixed_normal) && out.steer && std::abs(*out.steer) <= t.door_centred;
    bool near = out.centred && ((s != nullptr && s->width >= t.door_near_width) || (predicted && predicted->second <= t.door_near_range));
    // Only straight at the doorway: the heading within door_align of the normal into it.
    if (near && normal) near = std::abs(wrap(v.odo.theta - std::atan2(-normal->y(), -normal->x()))) <= t.door_align;
    if (near && !m.passing) {
      m.passing = true;
      m.passing_since = v.travelled;
      m.passing_heading = v.odo.theta;
      m.passing_normal = normal;
      m.passing_place = v.place;
      m.nudged = false;
    }
  }
}

bool DoorTracker::pass(const TrackView& v) {
  const PropositionThresholds& t = *v.thresholds;
  Memory& m = m_;
  // Something ahead (the front IR) during a passage: the doorway is not where the estimate puts
  // it (a post, the wall beside it). At the end of the door_bumps-th such passage the estimate is
  // dropped (a doorway known from odometry too: it drifted) and the door sought again by colour.
  // (A person ahead, who steps aside, is no sign of that; person-ahead as the last update set it:
  // the IR's propositions of this update come after the doors'.)
  if (m.passing && v.obstacle_front && !v.person_ahead && !m.bumped) {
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
  if (m.passing && !m.nudged && m.fixed_normal && v.obstacle_left != v.obstacle_right && m.at && m.passing_normal) {
    const Eigen::Vector2d along(-m.passing_normal->y(), m.passing_normal->x());
    const Eigen::Vector2d away = v.obstacle_left ? Eigen::Vector2d(std::sin(v.odo.theta), -std::cos(v.odo.theta))
                                              : Eigen::Vector2d(-std::sin(v.odo.theta), std::cos(v.odo.theta));
    const double sign = along.dot(away) >= 0 ? 1.0 : -1.0;
    *m.at += sign * t.door_nudge * along;
    m.nudged = true;
  }
  // The passage ends after door_pass_distance, or when something (avoiding an obstacle) turned
  // the robot off its line: then the approach starts again from the stand-off point.
  if (m.passing && (v.travelled - m.passing_since > t.door_pass_distance ||
                    std::abs(wrap(v.odo.theta - m.passing_heading)) > t.door_align)) {
    if (v.travelled - m.passing_since <= t.door_pass_distance) m.waypoint_done = false;
    // Driven its whole length without the place changing: no doorway was crossed (an estimate
    // with a wrong wall direction sent the robot along the room's wall, lap after lap).
    if (v.travelled - m.passing_since > t.door_pass_distance && v.place == m.passing_place && !m.bumped) ++m.bumps;
    m.passing = false;
    m.bumped = false;
    if (m.bumps >= t.door_bumps) {
      drop();
      return false;
    }
  }
  return true;
}

}  // namespace officebot::perception
