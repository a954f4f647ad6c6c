#pragma once
/// \file The walkable floor of an office as its floor nodes' triangles, projected on the plan
/// (x, y). Whatever shape the floor has (an L-shaped corridor, a room that is not a rectangle),
/// a point drawn here lies on a floor triangle: random start poses, dataset poses and the
/// corridor's fault box all read the floor through this one class, never through bounding boxes.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "officebot/core/rng.hpp"
#include "officebot/world/office.hpp"

namespace officebot::world {

/// The plan triangles of some floor nodes, with their areas for area-weighted draws.
class FloorArea {
 public:
  FloorArea() = default;
  /// The triangles of the parts named in `nodes` (office frame, z dropped). Degenerate triangles
  /// (zero plan area: a floor's vertical edges) are left out. Unknown names contribute nothing.
  FloorArea(const OfficeModel& office, const std::vector<std::string>& nodes);

  /// Every floor node of the office (the corridor's and every room's).
  [[nodiscard]] static FloorArea whole(const OfficeModel& office);
  /// The corridor's floor nodes.
  [[nodiscard]] static FloorArea corridor(const OfficeModel& office);
  /// One room's floor nodes (by id). Throws std::invalid_argument for a room the office lacks.
  [[nodiscard]] static FloorArea room(const OfficeModel& office, int id);

  /// Adds another area's triangles (the union of two areas that do not overlap).
  void add(const FloorArea& other);

  [[nodiscard]] bool empty() const { return triangles_.empty(); }
  [[nodiscard]] std::size_t triangles() const { return triangles_.size(); }
  /// Triangle i's corners.
  [[nodiscard]] const std::array<Eigen::Vector2d, 3>& triangle(std::size_t i) const { return triangles_[i]; }
  /// Total plan area, m².
  [[nodiscard]] double area() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  /// The plan bounding box of the triangles (empty when there are none).
  [[nodiscard]] const Eigen::AlignedBox2d& bounds() const { return bounds_; }

  /// True when p lies on a triangle (edges included, to 1 nm).
  [[nodiscard]] bool contains(const Eigen::Vector2d& p) const;
  /// A point uniform over the area: a triangle with probability area_i / area(), then a uniform
  /// point in it. Draws exactly three numbers from `rng`. Throws std::logic_error when empty().
  [[nodiscard]] Eigen::Vector2d sample(Rng& rng) const;
  /// The run of floor through p along an axis (0: x, 1: y): the interval [lo, hi] of that
  /// coordinate over which the line through p stays on the area, to 10 nm. {p, p} when p is off it.
  [[nodiscard]] std::pair<double, double> span(const Eigen::Vector2d& p, int axis) const;
  /// A path on the area from a to b (both included), for walkers that must keep to the floor (the
  /// people fault): straight when the segment stays on the area; otherwise through the midpoints of
  /// the edges (or the overlapping parts of edges) the triangles share, on the shortest such chain,
  /// pulled tight where a straight leg stays on the floor. Points off the area are first moved to
  /// nearest(). Falls back to {a, b} when no chain exists (a floor in pieces).
  [[nodiscard]] std::vector<Eigen::Vector2d> route(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// True when the segment a-b lies on the area (checked every 5 mm).
  [[nodiscard]] bool holds_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// The point of the area nearest to p (p itself when contains(p)). Throws std::logic_error when empty().
  [[nodiscard]] Eigen::Vector2d nearest(const Eigen::Vector2d& p) const;

 private:
  void push(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

  std::vector<std::array<Eigen::Vector2d, 3>> triangles_;
  std::vector<double> cumulative_;  ///< running sum of the triangles' areas
  Eigen::AlignedBox2d bounds_;
};

/// Where an object leaves the office (taken by its user, removed by a fault): 1 m south-west of
/// the office's bounding box, `index` × 0.1 m further west, off every floor whatever the office's
/// coordinates (a fixed (-1, -1) lies inside an office that spans negative ones).
[[nodiscard]] Eigen::Vector2d off_floor_point(const OfficeModel& office, int index);

}  // namespace officebot::world
