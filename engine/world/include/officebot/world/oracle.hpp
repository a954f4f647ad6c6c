#pragma once
/// \file The path oracle: the shortest collision-free path for a disc robot through an office,
/// computed from the office model (never seen by the robot). It is the yardstick that turns
/// "the robot took a short path" into a number (docs/experiments.md, "The path oracle").
///
/// Build once per office, robot size and door state (about 10 ms for the built-in office at 5 mm
/// cells); the Oracle is then const, and queries on it may run from any number of threads (one
/// delivery's query, two legs, about 5-9 ms).
///
/// How (the reasons are in docs/experiments.md):
/// - a grid of square cells over the office's floor plane; a cell is *floor* when its centre lies on
///   a floor node's triangle (projected to the plane);
/// - *obstacles* are the colliders the robot can touch at its height: the triangles of static
///   non-floor parts, door frames and the panels of closed doors, clipped to the slab
///   [floor + bottom, floor + height] and projected; every cell such a footprint touches is marked
///   (lamps and objects are not obstacles);
/// - clearance: cv::distanceTransform from the marked cells bounds each cell centre's distance to
///   the obstacles within half a cell diagonal; where that decides nothing (the bound straddles
///   radius + margin) the exact distance to the nearby footprints is taken. A cell is *free* when
///   its clearance is at least radius + margin (and it is that far from the floor's edge, by the
///   distance transform's bound);
/// - search: Boost.Graph's astar_search on the free cells, 8-connected, with the octile distance
///   as the (admissible, consistent) heuristic; the cell path is then shortened by line of sight
///   over free cells (string pulling) and made taut over the free region's reflex corners near it.
///   Every point of the returned polyline lies in a free cell, so it keeps at least
///   radius + margin - cell/sqrt(2) from every obstacle.
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "officebot/world/office.hpp"

namespace officebot::world {

/// How the oracle's grid is built. Distances in metres.
struct OracleConfig {
  double cell = 0.005;          ///< grid cell side (5 mm: 330 x 250 cells for the built-in office)
  double radius = 0.035;        ///< the robot's radius (RobotModel::radius; Khepera II: 35 mm)
  double margin = 0.005;        ///< clearance kept beyond the radius (at least half a cell diagonal keeps
                                ///< every path point at >= radius from an obstacle)
  double bottom = 0.002;        ///< geometry below floor + bottom does not block (the floor itself, wall bases)
  double height = 0.030;        ///< the robot's height (RobotModel::height): geometry above it (door
                                ///< lintels at 75 mm) does not block
  double max_snap = 0.10;       ///< a point farther than this from every free cell cannot be snapped
  /// Open or closed, per door (index into OfficeModel::doors); empty: each door's own `open`.
  /// A closed door's panel is an obstacle.
  std::vector<bool> doors_open;
};

/// One leg of a query: from one waypoint to the next.
struct OracleLeg {
  bool reachable = false;
  double length = 0;            ///< metres along the shortened path (0 when unreachable)
  Eigen::Vector2d from{0, 0};   ///< where the leg starts (the waypoint, or the free cell it was snapped to)
  Eigen::Vector2d to{0, 0};     ///< where it ends (likewise)
  double snapped_from = 0;      ///< how far the start was moved to a free cell, metres (0: it was free)
  double snapped_to = 0;        ///< likewise for the end
  std::string why;              ///< unreachable: "no free cell within 0.10 m of (x, y)", "... not connected"
};

/// The answer to a query through several waypoints.
struct OraclePath {
  bool reachable = false;       ///< every leg is reachable
  double length_m = 0;          ///< sum of the reachable legs' lengths, metres
  std::vector<Eigen::Vector2d> polyline;  ///< the path's corners, first to last (reachable legs only)
  std::vector<OracleLeg> legs;  ///< one per consecutive pair of waypoints
};

/// The grid the oracle searches: cell (ix, iy) covers [origin + (ix, iy) * cell, + cell) on x, y.
class Oracle {
 public:
  /// Builds the grid for `office`. Throws std::invalid_argument for a config that makes no sense
  /// (cell <= 0 or larger than 0.1 m, negative radius or margin, a doors_open of the wrong length,
  /// an office without floor nodes).
  explicit Oracle(const OfficeModel& office, OracleConfig config = {});
  ~Oracle();
  Oracle(Oracle&&) noexcept;
  Oracle& operator=(Oracle&&) noexcept;
  Oracle(const Oracle&) = delete;
  Oracle& operator=(const Oracle&) = delete;

  [[nodiscard]] const OracleConfig& config() const { return config_; }

  /// The shortest path from the first waypoint through each of the others in turn. A waypoint
  /// that is not free is snapped to the nearest free cell centre (within config().max_snap); a leg
  /// whose ends lie in different free regions is unreachable. Never throws for a point outside the
  /// grid: that leg is unreachable with the reason in `why`.
  [[nodiscard]] OraclePath shortest_path(const std::vector<Eigen::Vector2d>& waypoints) const;
  [[nodiscard]] OraclePath shortest_path(std::initializer_list<Eigen::Vector2d> waypoints) const {
    return shortest_path(std::vector<Eigen::Vector2d>(waypoints));
  }

  /// True when the point lies in a free cell (the robot's centre may be there).
  [[nodiscard]] bool is_free(const Eigen::Vector2d& p) const;
  /// The cell's clearance, metres: the distance from the point's cell centre to the nearest
  /// obstacle or floor edge, exact within a cell of radius + margin, else a lower bound within half
  /// a cell diagonal (0 off the floor, in a marked cell or outside the grid).
  [[nodiscard]] double clearance(const Eigen::Vector2d& p) const;
  /// True when every cell the segment crosses is free.
  [[nodiscard]] bool segment_free(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  [[nodiscard]] int cols() const;
  [[nodiscard]] int rows() const;
  [[nodiscard]] Eigen::Vector2d origin() const;
  /// Number of free cells.
  [[nodiscard]] long free_cells() const;

 private:
  struct Grid;
  OracleConfig config_;
  std::unique_ptr<Grid> grid_;
};

}  // namespace officebot::world
