#pragma once
/// \file One door remembered in the odometry frame from the camera's sightings: its estimated
/// position and wall, the approach to it (first the stand-off point on its normal, then along the
/// line through it) and the latched passage through its doorway. The Perceiver keeps two: the
/// wanted door, and the way out of the room it is in (docs/episode.md, "The wanted door").
///
/// A tracker reads nothing but what the Perceiver hands it each update (TrackView): the robot has
/// no map, and the true pose is never seen here.
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>

#include <Eigen/Core>

#include "officebot/perception/doors.hpp"
#include "officebot/robot/robot.hpp"

namespace officebot::perception {

struct PropositionThresholds;

namespace detail {
/// An angle wrapped to [-pi, pi].
inline double wrap(double a) { return std::remainder(a, 2 * std::numbers::pi); }
}  // namespace detail

/// The Perceiver's state at this update as a door tracker reads it, and the camera's geometry:
/// image fractions to bearings and to floor points, the frame's pose to the odometry frame.
struct TrackView {
  const PropositionThresholds* thresholds = nullptr;
  const robot::RobotModel* robot = nullptr;
  double focal = 1;                  ///< pixels
  robot::Pose2 odo;                  ///< the odometry now
  robot::Pose2 frame_odo;            ///< the odometry when the findings' frame was taken
  bool fresh = true;                 ///< the findings come from a frame taken now
  double travelled = 0;              ///< m of odometry so far
  double place_since = 0;            ///< travelled when the believed place last changed
  int place = -1;                    ///< the believed place: 0 the corridor, a room id, -1 unknown
  bool obstacle_front = false;       ///< obstacle-front, obstacle-left, obstacle-right as last set
  bool obstacle_left = false;
  bool obstacle_right = false;
  bool person_ahead = false;         ///< person-ahead as the last update set it

  /// The floor point (robot frame) seen at image coordinates (fractions of width and height).
  [[nodiscard]] std::optional<Eigen::Vector2d> floor_point(double u, double v) const;
  /// The same for the plane at height z (robot frame): where the ray meets it, ahead.
  [[nodiscard]] std::optional<Eigen::Vector2d> point_at_height(double u, double v, double z) const;
  /// A robot-frame point seen in the frame into the odometry frame (by the pose of the frame).
  [[nodiscard]] Eigen::Vector2d to_odometry(const Eigen::Vector2d& robot_frame) const;
  /// A bearing measured in the frame, from where the robot heads now.
  [[nodiscard]] double now_bearing(double frame_bearing) const;
  /// Bearing (rad, positive left) and range of an odometry-frame point from the robot.
  [[nodiscard]] std::pair<double, double> bearing_range(const Eigen::Vector2d& odometry_point) const;
  /// The blob touches the image's left / right side (within door_edge_margin): cut off there.
  [[nodiscard]] bool cut_left(const DoorSighting& s) const;
  [[nodiscard]] bool cut_right(const DoorSighting& s) const;
  /// The whole frame is in view: cut off on neither side, and wide enough for its height.
  [[nodiscard]] bool whole_in_view(const DoorSighting& s) const;
};

class DoorTracker {
 public:
  /// What one update says: the sighting it used, the bearing to steer by, and whether the door
  /// is seen and centred.
  struct Track {
    const DoorSighting* sighting = nullptr;
    std::optional<double> steer;     ///< bearing to steer by
    bool centred = false;            ///< seen and centred
  };

  /// One update with this door's sighting in the findings (nullptr: not in view). commit_rules:
  /// the wanted door's rule, committed to (door-seen) once its edges are known within door_reach
  /// or it is faced head-on; blind: the robot is in another room, where the wanted door is not
  /// taken in (the perceiver then passes no sighting, and a missed estimate is not dropped).
  Track update(const DoorSighting* s, bool commit_rules, bool blind, const TrackView& v);

  /// Unit normal of the door's wall (from its two triangulated edges), pointing to the robot's side.
  [[nodiscard]] std::optional<Eigen::Vector2d> wall_normal(const TrackView& v) const;

  /// Forget the door (a new target).
  void reset() { m_ = {}; }
  /// A doorway known from odometry (the robot came in by it): its centre and its normal into the
  /// room, which sightings do not move.
  void remember(const Eigen::Vector2d& at, const Eigen::Vector2d& into) {
    m_.at = at;
    m_.fixed_normal = into;
  }
  /// Unlatch the passage (the place changed, or the room was left).
  void end_passage() { m_.passing = false; }
  /// Approach the stand-off point again (knocked off the line).
  void approach_again() { m_.waypoint_done = false; }

  [[nodiscard]] const std::optional<Eigen::Vector2d>& at() const { return m_.at; }
  [[nodiscard]] const std::optional<Eigen::Vector2d>& waypoint() const { return m_.waypoint; }
  [[nodiscard]] const std::optional<Eigen::Vector2d>& passing_normal() const { return m_.passing_normal; }
  [[nodiscard]] bool committed() const { return m_.committed; }
  [[nodiscard]] bool passing() const { return m_.passing; }
  [[nodiscard]] int side() const { return m_.side; }
  [[nodiscard]] double seen_at() const { return m_.seen_at; }

 private:
  struct Memory {
    std::optional<Eigen::Vector2d> at; ///< estimated position (none: not seen)
    /// Bearing rays to the frame's two outer edges (fixed points of the wall), triangulated
    /// separately: Σ n nᵀ and Σ n nᵀ o per edge; the door is midway between them.
    std::array<Eigen::Matrix2d, 2> normal{Eigen::Matrix2d::Zero(), Eigen::Matrix2d::Zero()};
    std::array<Eigen::Vector2d, 2> rhs{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
    std::array<std::optional<double>, 2> first_ray;  ///< per edge: direction of its first ray (rad)
    std::array<double, 2> spread_lo{0, 0}, spread_hi{0, 0};  ///< per edge: ray directions relative to the first
    std::array<std::optional<Eigen::Vector2d>, 2> edge;  ///< triangulated outer edges (left, right in the image)
    /// The outer edges from the floor under the posts in the last frame that showed all of it.
    std::optional<std::array<Eigen::Vector2d, 2>> frame_edges;
    bool frame_close = false;          ///< the last whole frame was within door_ground_range
    /// Set from odometry memory (the doorway the robot came in by): sightings do not move it.
    std::optional<Eigen::Vector2d> fixed_normal;
    /// The normal of the last step (its side is kept while the robot is near the wall's line).
    std::optional<Eigen::Vector2d> last_normal;
    double seen_at = 0;                ///< travelled when last seen
    int side = 1;
    bool committed = false;            ///< door-seen was given: keep it while the estimate holds
    bool passing = false;              ///< a near, centred door: its passage is latched
    double passing_since = 0;
    double passing_heading = 0;        ///< odometry heading when the passage latched
    std::optional<Eigen::Vector2d> passing_normal;  ///< the door's normal when the passage latched
    bool waypoint_done = false;        ///< the stand-off point in front of it was reached
    std::optional<Eigen::Vector2d> waypoint;  ///< the stand-off point (odometry frame)
    int missed = 0;                    ///< fresh frames in a row without the door where it should be in view
    int astray = 0;                    ///< fresh frames in a row that saw it whole off its estimate's bearing
    int bumps = 0;                     ///< passages that met an obstacle ahead
    bool bumped = false;               ///< the passage latched now met one
    int passing_place = -1;            ///< the believed place when the passage latched
    bool nudged = false;               ///< this passage already moved the estimate away from a post
  };

  /// Forget the door but keep the side it was last seen on.
  void drop();
  /// A fresh frame's sighting: rays to the frame's edges, the floor under its posts, the estimate.
  void observe(const DoorSighting* s, bool whole, const TrackView& v);
  /// Drop an estimate unseen too long, or missed or seen astray where it should be in view; then
  /// predicted is the estimate's bearing and range from the robot (none: no estimate).
  void forget(const DoorSighting* s, std::optional<double> whole, bool blind,
              std::optional<std::pair<double, double>>& predicted, const TrackView& v);
  /// The bearing to steer by (the stand-off point, the line through the door, the frame) and the
  /// passage's latch.
  void steer(const DoorSighting* s, std::optional<double> whole, const std::optional<std::pair<double, double>>& predicted,
             Track& out, const TrackView& v);
  /// Obstacles during a passage and its end; false when the estimate was dropped.
  bool pass(const TrackView& v);

  Memory m_;
};

}  // namespace officebot::perception
