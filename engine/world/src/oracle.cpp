// The path oracle (oracle.hpp): floor and obstacle rasters, OpenCV's distance transform for the
// clearance, Boost.Graph's A* on the free cells, then string pulling by line of sight.
#include "officebot/world/oracle.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

#include <boost/graph/astar_search.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace officebot::world {
namespace {

constexpr double kHalfDiagonal = 0.70710678118654752;  // of a unit cell: centre to corner
constexpr long kMaxCells = 40'000'000;                  // ~0.5 GB of grid and graph: past it, ask for bigger cells

struct Step {
  double length = 0;  // metres between the two cells' centres
};
using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, Step>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

// The eight neighbours; the first four are the orthogonal ones.
constexpr std::array<std::array<int, 2>, 8> kNeighbours{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, 1}, {1, -1}, {-1, -1}}};

// Sutherland-Hodgman against z >= lo (keep_above) or z <= hi.
std::vector<Eigen::Vector3d> clip_z(const std::vector<Eigen::Vector3d>& poly, double z, bool keep_above) {
  std::vector<Eigen::Vector3d> out;
  const auto inside = [&](const Eigen::Vector3d& p) { return keep_above ? p.z() >= z : p.z() <= z; };
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector3d& a = poly[i];
    const Eigen::Vector3d& b = poly[(i + 1) % poly.size()];
    const bool ia = inside(a), ib = inside(b);
    if (ia) out.push_back(a);
    if (ia != ib) {
      const double t = (z - a.z()) / (b.z() - a.z());
      out.push_back(a + t * (b - a));
    }
  }
  return out;
}

// Distance from p to a convex polygon (possibly a segment or a point): 0 inside.
double distance_to(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  int positive = 0, negative = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % poly.size()];
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p).norm());
    const double side = ab.x() * (p - a).y() - ab.y() * (p - a).x();
    positive += side > 0 ? 1 : 0;
    negative += side < 0 ? 1 : 0;
  }
  if (poly.size() >= 3 && (positive == 0 || negative == 0) && positive + negative == static_cast<int>(poly.size())) return 0;
  return best;
}

// Builds a string like "(0.120, 1.060)" for messages.
std::string point_text(const Eigen::Vector2d& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f)", p.x(), p.y());
  return buf;
}

// Octile distance to the goal: the exact cost on an empty 8-connected grid, so admissible and
// consistent for A*.
class Octile : public boost::astar_heuristic<Graph, double> {
 public:
  Octile(const std::vector<int>& cell_of, int cols, int goal_cell, double cell)
      : cell_of_(&cell_of), cols_(cols), gx_(goal_cell % cols), gy_(goal_cell / cols), cell_(cell) {}
  double operator()(Vertex v) const {
    const int c = (*cell_of_)[v];
    const double dx = std::abs(c % cols_ - gx_), dy = std::abs(c / cols_ - gy_);
    return cell_ * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  }

 private:
  const std::vector<int>* cell_of_;
  int cols_, gx_, gy_;
  double cell_;
};

struct FoundGoal {};
// Boost.Graph's way to stop A* at the goal: the visitor throws when the goal is examined.
class StopAtGoal : public boost::default_astar_visitor {
 public:
  explicit StopAtGoal(Vertex goal) : goal_(goal) {}
  void examine_vertex(Vertex u, const Graph&) const {
    if (u == goal_) throw FoundGoal{};
  }

 private:
  Vertex goal_;
};

}  // namespace

struct Oracle::Grid {
  int cols = 0, rows = 0;
  double cell = 0;
  Eigen::Vector2d origin{0, 0};
  std::vector<std::uint8_t> floor;     // cell centre on a floor triangle
  std::vector<float> clearance;        // metres, lower bound (0 off the floor)
  std::vector<std::uint8_t> free;      // clearance >= radius + margin
  std::vector<int> region;             // connected free region (4-connected; 0: not free)
  std::vector<int> vertex_of;          // cell -> graph vertex (-1: not free)
  std::vector<int> cell_of;            // graph vertex -> cell
  Graph graph;
  long free_count = 0;

  // The constructor's steps, in its order: the floor and the obstacles' cells from the mesh, the
  // clearance and the free cells, their regions, the graph over them.
  void rasterise(const OfficeModel& office, const OracleConfig& c, double floor_z, std::vector<std::uint8_t>& obstacle,
                 std::vector<std::vector<Eigen::Vector2d>>& footprints);
  void clear(const OracleConfig& c, const std::vector<std::uint8_t>& obstacle,
             const std::vector<std::vector<Eigen::Vector2d>>& footprints);
  void label_regions();
  void build_graph(const OracleConfig& c);

  [[nodiscard]] int index(int ix, int iy) const { return iy * cols + ix; }
  [[nodiscard]] bool inside(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < cols && iy < rows; }
  [[nodiscard]] bool free_at(int ix, int iy) const { return inside(ix, iy) && free[index(ix, iy)] != 0; }
  [[nodiscard]] Eigen::Vector2d centre(int c) const {
    return origin + cell * Eigen::Vector2d(c % cols + 0.5, c / cols + 0.5);
  }
  // The cell holding p (may lie outside the grid).
  [[nodiscard]] std::array<int, 2> cell_at(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d u = (p - origin) / cell;
    return {static_cast<int>(std::floor(u.x())), static_cast<int>(std::floor(u.y()))};
  }

  // Every cell the segment a-b passes through (Amanatides & Woo); where it passes exactly through
  // a cell corner, both cells beside the corner count too.
  [[nodiscard]] bool segment_free(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    const Eigen::Vector2d ua = (a - origin) / cell, ub = (b - origin) / cell;
    int ix = static_cast<int>(std::floor(ua.x())), iy = static_cast<int>(std::floor(ua.y()));
    const int ex = static_cast<int>(std::floor(ub.x())), ey = static_cast<int>(std::floor(ub.y()));
    const double dx = ub.x() - ua.x(), dy = ub.y() - ua.y();
    const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double tx = dx != 0 ? ((ix + (sx > 0 ? 1 : 0)) - ua.x()) / dx : kInf;
    double ty = dy != 0 ? ((iy + (sy > 0 ? 1 : 0)) - ua.y()) / dy : kInf;
    const double dtx = dx != 0 ? std::abs(1.0 / dx) : kInf, dty = dy != 0 ? std::abs(1.0 / dy) : kInf;
    const long limit = std::labs(ex - ix) + std::labs(ey - iy) + 2;
    for (long n = 0; n <= limit; ++n) {
      if (!free_at(ix, iy)) return false;
      if (ix == ex && iy == ey) return true;
      if (std::abs(tx - ty) < 1e-12) {
        if (!free_at(ix + sx, iy) || !free_at(ix, iy + sy)) return false;
        ix += sx, iy += sy, tx += dtx, ty += dty;
      } else if (tx < ty) {
        ix += sx, tx += dtx;
      } else {
        iy += sy, ty += dty;
      }
    }
    return free_at(ex, ey) && ix == ex && iy == ey;
  }

  // String pulling: from each corner on to the farthest later point still in sight over free
  // cells (consecutive points always are: one cell, or neighbours the graph joined).
  [[nodiscard]] std::vector<Eigen::Vector2d> pull(const std::vector<Eigen::Vector2d>& points) const {
    std::vector<Eigen::Vector2d> out{points.front()};
    std::size_t i = 0;
    while (i + 1 < points.size()) {
      std::size_t j = points.size() - 1;
      while (j > i + 1 && !segment_free(points[i], points[j])) --j;
      out.push_back(points[j]);
      i = j;
    }
    return out;
  }

  // Moves each corner towards the chord of its neighbours as far as both its segments stay free
  // (bisection): every move shortens the path; a corner whose chord is free goes.
  [[nodiscard]] std::vector<Eigen::Vector2d> shrink(std::vector<Eigen::Vector2d> v) const {
    for (int pass = 0; pass < 8; ++pass) {
      bool moved = false;
      for (std::size_t k = 1; k + 1 < v.size();) {
        const Eigen::Vector2d a = v[k - 1], b = v[k + 1], corner = v[k];
        if (segment_free(a, b)) {
          v.erase(v.begin() + static_cast<std::ptrdiff_t>(k));
          moved = true;
          continue;
        }
        const Eigen::Vector2d ab = b - a;
        const double t = std::clamp((corner - a).dot(ab) / std::max(ab.squaredNorm(), 1e-18), 0.0, 1.0);
        const Eigen::Vector2d target = a + t * ab;
        double lo = 0, hi = 1;
        for (int i = 0; i < 20; ++i) {
          const double mid = 0.5 * (lo + hi);
          const Eigen::Vector2d p = corner + mid * (target - corner);
          (segment_free(a, p) && segment_free(p, b) ? lo : hi) = mid;
        }
        if (lo > 0 && lo * (target - corner).norm() > 1e-7) {
          v[k] = corner + lo * (target - corner);
          moved = true;
        }
        ++k;
      }
      if (!moved) break;
    }
    return v;
  }

  // Pulls the cell path, then, until it stops shortening, resamples it every half cell, pulls again
  // and shrinks its corners: they slide from cell centres towards the taut string's tangent points
  // (an elastic band), so the length approaches the Euclidean shortest path's.
  [[nodiscard]] std::vector<Eigen::Vector2d> pull_taut(const std::vector<Eigen::Vector2d>& points) const {
    std::vector<Eigen::Vector2d> best = shrink(pull(points));
    double best_length = polyline_length(best);
    for (int round = 0; round < 16; ++round) {
      std::vector<Eigen::Vector2d> dense{best.front()};
      for (std::size_t k = 1; k < best.size(); ++k) {
        const Eigen::Vector2d a = best[k - 1], b = best[k];
        const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.5 * cell))));
        for (int i = 1; i <= n; ++i) dense.push_back(a + (b - a) * (static_cast<double>(i) / n));
      }
      std::vector<Eigen::Vector2d> next = shrink(pull(dense));
      const double length = polyline_length(next);
      if (!(length < best_length - 1e-7)) break;
      best = std::move(next);
      best_length = length;
    }
    return best;
  }

  // The shortest path over free cells near `rough` (a pulled path): the Euclidean shortest path in
  // a polygonal domain bends only at its reflex corners, here the grid points with exactly one of
  // their four cells blocked. Dijkstra over those within kBand cells of `rough` (and rough's own
  // corners), joined where the segment between them is free; the result is never longer than rough.
  [[nodiscard]] std::vector<Eigen::Vector2d> taut(const std::vector<Eigen::Vector2d>& rough) const {
    constexpr int kBand = 6;
    std::vector<Eigen::Vector2d> nodes{rough.front()};
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(cols + 1) * static_cast<std::size_t>(rows + 1), 0);
    const auto blocked = [&](int ix, int iy) { return !free_at(ix, iy); };
    for (std::size_t k = 1; k < rough.size(); ++k) {
      const Eigen::Vector2d a = rough[k - 1], b = rough[k];
      const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / cell)));
      for (int s = 0; s <= n; ++s) {
        const auto [cx, cy] = cell_at(a + (b - a) * (static_cast<double>(s) / n));
        for (int vy = std::max(0, cy - kBand); vy <= std::min(rows, cy + kBand + 1); ++vy) {
          for (int vx = std::max(0, cx - kBand); vx <= std::min(cols, cx + kBand + 1); ++vx) {
            auto& mark = seen[static_cast<std::size_t>(vy) * static_cast<std::size_t>(cols + 1) + static_cast<std::size_t>(vx)];
            if (mark != 0) continue;
            mark = 1;
            // Grid point (vx, vy) is the corner shared by cells (vx-1..vx, vy-1..vy).
            const std::array<bool, 4> b4{blocked(vx - 1, vy - 1), blocked(vx, vy - 1), blocked(vx - 1, vy), blocked(vx, vy)};
            if (std::count(b4.begin(), b4.end(), true) != 1) continue;
            // Just inside the free cell diagonally opposite the blocked one.
            const int which = static_cast<int>(std::find(b4.begin(), b4.end(), true) - b4.begin());
            const Eigen::Vector2d away(which % 2 == 0 ? 1.0 : -1.0, which < 2 ? 1.0 : -1.0);
            nodes.push_back(origin + cell * (Eigen::Vector2d(vx, vy) + 1e-4 * away));
          }
        }
      }
    }
    for (std::size_t k = 1; k + 1 < rough.size(); ++k) nodes.push_back(rough[k]);
    nodes.push_back(rough.back());
    // Dijkstra, the visibility edges found as the nodes are settled.
    const std::size_t n = nodes.size(), goal = n - 1;
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    std::vector<std::size_t> pred(n, n);
    std::vector<std::uint8_t> done(n, 0);
    dist[0] = 0;
    for (;;) {
      std::size_t u = n;
      for (std::size_t i = 0; i < n; ++i) {
        if (done[i] == 0 && std::isfinite(dist[i]) && (u == n || dist[i] < dist[u])) u = i;
      }
      if (u == n || u == goal) break;
      done[u] = 1;
      for (std::size_t v = 0; v < n; ++v) {
        if (done[v] != 0) continue;
        const double d = dist[u] + (nodes[v] - nodes[u]).norm();
        if (d < dist[v] && segment_free(nodes[u], nodes[v])) dist[v] = d, pred[v] = u;
      }
    }
    if (!std::isfinite(dist[goal]) || !(dist[goal] < polyline_length(rough))) return rough;
    std::vector<Eigen::Vector2d> out;
    for (std::size_t v = goal; v != n; v = pred[v]) out.push_back(nodes[v]);
    std::reverse(out.begin(), out.end());
    return out;
  }

  [[nodiscard]] static double polyline_length(const std::vector<Eigen::Vector2d>& p) {
    double l = 0;
    for (std::size_t k = 1; k < p.size(); ++k) l += (p[k] - p[k - 1]).norm();
    return l;
  }

  // The free cell whose centre is nearest p within max_snap (row-major order breaks ties), or -1.
  [[nodiscard]] int snap(const Eigen::Vector2d& p, double max_snap) const {
    const auto [cx, cy] = cell_at(p);
    if (free_at(cx, cy)) return index(cx, cy);
    const int k = static_cast<int>(std::ceil(max_snap / cell)) + 1;
    int best = -1;
    double best_d = max_snap;
    for (int iy = std::max(0, cy - k); iy <= std::min(rows - 1, cy + k); ++iy) {
      for (int ix = std::max(0, cx - k); ix <= std::min(cols - 1, cx + k); ++ix) {
        if (free[index(ix, iy)] == 0) continue;
        const double d = (centre(index(ix, iy)) - p).norm();
        if (d < best_d || (best < 0 && d <= best_d)) best = index(ix, iy), best_d = d;
      }
    }
    return best;
  }
};

void Oracle::Grid::rasterise(const OfficeModel& office, const OracleConfig& c, double floor_z,
                             std::vector<std::uint8_t>& obstacle, std::vector<std::vector<Eigen::Vector2d>>& footprints) {
  const auto vertex = [](const MeshPart& part, std::uint32_t i) { return part.positions[i].cast<double>(); };
  for (const auto& part : office.parts) {
    const bool on_floor = office.is_floor(part.node);
    bool blocks = false;
    if (part.role == PartRole::Static) blocks = !on_floor;
    if (part.role == PartRole::DoorFrame) blocks = true;
    if (part.role == PartRole::DoorPanel) {
      const auto d = static_cast<std::size_t>(part.owner);
      blocks = d < office.doors.size() && !(c.doors_open.empty() ? office.doors[d].open : c.doors_open[d]);
    }
    if (!on_floor && !blocks) continue;
    for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
      const Eigen::Vector3d a = vertex(part, part.indices[t]), b = vertex(part, part.indices[t + 1]),
                            d = vertex(part, part.indices[t + 2]);
      if (on_floor) {
        // Floor: each cell whose centre lies on the projected triangle (edges included).
        const Eigen::Vector2d p0 = a.head<2>(), p1 = b.head<2>(), p2 = d.head<2>();
        const double area = (p1 - p0).x() * (p2 - p0).y() - (p1 - p0).y() * (p2 - p0).x();
        if (std::abs(area) < 1e-12) continue;  // a vertical face: covers no floor
        const auto [x0, y0] = cell_at(p0.cwiseMin(p1).cwiseMin(p2));
        const auto [x1, y1] = cell_at(p0.cwiseMax(p1).cwiseMax(p2));
        const auto edge = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v, const Eigen::Vector2d& q) {
          return (v - u).x() * (q - u).y() - (v - u).y() * (q - u).x();
        };
        for (int iy = std::max(0, y0); iy <= std::min(rows - 1, y1); ++iy) {
          for (int ix = std::max(0, x0); ix <= std::min(cols - 1, x1); ++ix) {
            const Eigen::Vector2d q = centre(index(ix, iy));
            const double e0 = edge(p0, p1, q) * area, e1 = edge(p1, p2, q) * area, e2 = edge(p2, p0, q) * area;
            if (e0 >= 0 && e1 >= 0 && e2 >= 0) floor[index(ix, iy)] = 1;
          }
        }
        continue;
      }
      // Obstacle: the triangle's part inside the robot's height slab, projected; every cell it
      // touches is marked (a separating-axis test per cell: conservative, unlike a fill rule).
      std::vector<Eigen::Vector3d> poly = clip_z({a, b, d}, floor_z + c.bottom, true);
      if (!poly.empty()) poly = clip_z(poly, floor_z + c.height, false);
      if (poly.empty()) continue;
      std::vector<Eigen::Vector2d> q;
      for (const auto& p : poly) q.emplace_back(p.head<2>());
      Eigen::Vector2d lo = q[0], hi = q[0];
      for (const auto& p : q) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      const auto [x0, y0] = cell_at(lo);
      const auto [x1, y1] = cell_at(hi);
      std::vector<Eigen::Vector2d> axes;
      for (std::size_t i = 0; i < q.size(); ++i) {
        const Eigen::Vector2d e = q[(i + 1) % q.size()] - q[i];
        if (e.norm() > 1e-12) axes.emplace_back(-e.y(), e.x());
      }
      for (int iy = std::max(0, y0); iy <= std::min(rows - 1, y1); ++iy) {
        for (int ix = std::max(0, x0); ix <= std::min(cols - 1, x1); ++ix) {
          const Eigen::Vector2d cmin = origin + c.cell * Eigen::Vector2d(ix, iy);
          const std::array<Eigen::Vector2d, 4> corners{cmin, cmin + Eigen::Vector2d(c.cell, 0),
                                                       cmin + Eigen::Vector2d(0, c.cell), cmin + Eigen::Vector2d(c.cell, c.cell)};
          bool touches = true;
          for (const auto& axis : axes) {
            double pmin = std::numeric_limits<double>::infinity(), pmax = -pmin, cmn = pmin, cmx = -pmin;
            for (const auto& p : q) pmin = std::min(pmin, axis.dot(p)), pmax = std::max(pmax, axis.dot(p));
            for (const auto& p : corners) cmn = std::min(cmn, axis.dot(p)), cmx = std::max(cmx, axis.dot(p));
            const double eps = 1e-12 * axis.norm();
            if (pmax < cmn - eps || cmx < pmin - eps) {
              touches = false;
              break;
            }
          }
          if (touches) obstacle[index(ix, iy)] = 1;
        }
      }
      footprints.push_back(std::move(q));
    }
  }
}

void Oracle::Grid::clear(const OracleConfig& c, const std::vector<std::uint8_t>& obstacle,
                         const std::vector<std::vector<Eigen::Vector2d>>& footprints) {
  const std::size_t n = static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows);
  // Clearance, by cv::distanceTransform (exact Euclidean with DIST_MASK_PRECISE) from the marked
  // obstacle cells: d cells from a cell's centre to the nearest marked centre. An obstacle touches
  // each marked cell, so the true distance e lies within half a cell diagonal of d * cell. Cells
  // whose interval straddles radius + margin get e exactly, from the footprints near them; the
  // others keep the lower bound. The floor's edge counts by the same bound from the off-floor cells.
  const auto transform = [&](const std::vector<std::uint8_t>& open_cells) {
    cv::Mat open(rows, cols, CV_8U);
    for (int iy = 0; iy < rows; ++iy) {
      for (int ix = 0; ix < cols; ++ix) open.at<std::uint8_t>(iy, ix) = open_cells[index(ix, iy)] != 0 ? 255 : 0;
    }
    cv::Mat padded, distance;
    cv::copyMakeBorder(open, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));  // beyond the grid: blocked
    cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    return cv::Mat(distance, cv::Rect(1, 1, cols, rows)).clone();
  };
  std::vector<std::uint8_t> unobstructed(n, 0);
  for (std::size_t i = 0; i < n; ++i) unobstructed[i] = obstacle[i] == 0 ? 1 : 0;
  const cv::Mat to_obstacle = transform(unobstructed);
  const cv::Mat to_edge = transform(floor);
  // The footprints by bucket of kBucket x kBucket cells, for the exact distances.
  constexpr int kBucket = 16;
  const int bcols = (cols + kBucket - 1) / kBucket, brows = (rows + kBucket - 1) / kBucket;
  std::vector<std::vector<std::size_t>> buckets(static_cast<std::size_t>(bcols) * static_cast<std::size_t>(brows));
  const double reach = c.radius + c.margin + 2 * c.cell;  // farther footprints cannot decide a cell
  for (std::size_t f = 0; f < footprints.size(); ++f) {
    Eigen::Vector2d lo = footprints[f][0], hi = lo;
    for (const auto& p : footprints[f]) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const auto [x0, y0] = cell_at(lo - Eigen::Vector2d::Constant(reach));
    const auto [x1, y1] = cell_at(hi + Eigen::Vector2d::Constant(reach));
    for (int by = std::max(0, y0 / kBucket); by <= std::min(brows - 1, std::max(0, y1) / kBucket); ++by) {
      for (int bx = std::max(0, x0 / kBucket); bx <= std::min(bcols - 1, std::max(0, x1) / kBucket); ++bx) {
        buckets[static_cast<std::size_t>(by * bcols + bx)].push_back(f);
      }
    }
  }
  const auto exact = [&](int ix, int iy) {
    const Eigen::Vector2d p = centre(index(ix, iy));
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t f : buckets[static_cast<std::size_t>((iy / kBucket) * bcols + ix / kBucket)]) {
      best = std::min(best, distance_to(footprints[f], p));
    }
    return best;
  };
  const double need = c.radius + c.margin;
  clearance.assign(n, 0.0f);
  free.assign(n, 0);
  for (int iy = 0; iy < rows; ++iy) {
    for (int ix = 0; ix < cols; ++ix) {
      const int i = index(ix, iy);
      if (floor[i] == 0 || obstacle[i] != 0) continue;
      const double d = static_cast<double>(to_obstacle.at<float>(iy, ix)) * c.cell;
      double e = d - kHalfDiagonal * c.cell;
      if (e < need && d + kHalfDiagonal * c.cell >= need) e = exact(ix, iy);
      const double edge = (static_cast<double>(to_edge.at<float>(iy, ix)) - kHalfDiagonal) * c.cell;
      const double clear = std::min(e, edge);
      clearance[i] = static_cast<float>(std::max(0.0, clear));
      if (clear >= need) {
        free[i] = 1;
        ++free_count;
      }
    }
  }
}

void Oracle::Grid::label_regions() {
  const std::size_t n = static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows);
  // Free regions, 4-connected: the graph below moves diagonally only where both orthogonal
  // neighbours are free, which connects exactly the 4-connected regions.
  cv::Mat free_mask(rows, cols, CV_8U, cv::Scalar(0));
  for (int iy = 0; iy < rows; ++iy) {
    for (int ix = 0; ix < cols; ++ix) {
      if (free[index(ix, iy)] != 0) free_mask.at<std::uint8_t>(iy, ix) = 255;
    }
  }
  cv::Mat labels;
  cv::connectedComponents(free_mask, labels, 4, CV_32S);
  region.assign(n, 0);
  for (int iy = 0; iy < rows; ++iy) {
    for (int ix = 0; ix < cols; ++ix) region[index(ix, iy)] = labels.at<int>(iy, ix);
  }
}

void Oracle::Grid::build_graph(const OracleConfig& c) {
  const std::size_t n = static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows);
  // The graph: one vertex per free cell, an edge to each free neighbour (h or h*sqrt(2) long; no
  // diagonal across a blocked corner). Edges come in source order, as the CSR graph wants.
  vertex_of.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (free[i] != 0) {
      vertex_of[i] = static_cast<int>(cell_of.size());
      cell_of.push_back(static_cast<int>(i));
    }
  }
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  std::vector<Step> steps;
  edges.reserve(cell_of.size() * 8);
  steps.reserve(cell_of.size() * 8);
  for (std::size_t v = 0; v < cell_of.size(); ++v) {
    const int cidx = cell_of[v];
    const int ix = cidx % cols, iy = cidx / cols;
    for (std::size_t k = 0; k < kNeighbours.size(); ++k) {
      const int nx = ix + kNeighbours[k][0], ny = iy + kNeighbours[k][1];
      if (!free_at(nx, ny)) continue;
      const bool diagonal = k >= 4;
      if (diagonal && (!free_at(nx, iy) || !free_at(ix, ny))) continue;
      edges.emplace_back(v, static_cast<std::size_t>(vertex_of[index(nx, ny)]));
      steps.push_back({diagonal ? c.cell * std::sqrt(2.0) : c.cell});
    }
  }
  // GCC 12 sees array bounds crossed in Boost's CSR constructor once it is inlined here (not in a
  // longer function): a false positive of -Warray-bounds, as the -Wrestrict ones CMakeLists.txt
  // turns off; the graph is the one the constructor built before (the oracle's tests).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Warray-bounds"
  graph = Graph(boost::edges_are_sorted, edges.begin(), edges.end(), steps.begin(), cell_of.size());
#pragma GCC diagnostic pop
}

Oracle::Oracle(const OfficeModel& office, OracleConfig config) : config_(std::move(config)), grid_(std::make_unique<Grid>()) {
  const OracleConfig& c = config_;
  if (!(c.cell > 0 && c.cell <= 0.1)) throw std::invalid_argument("oracle: cell must be in (0, 0.1] m");
  if (!(c.radius >= 0) || !(c.margin >= 0)) throw std::invalid_argument("oracle: radius and margin must be >= 0");
  if (!(c.height > c.bottom)) throw std::invalid_argument("oracle: height must exceed bottom");
  if (!(c.max_snap >= 0)) throw std::invalid_argument("oracle: max_snap must be >= 0");
  if (!c.doors_open.empty() && c.doors_open.size() != office.doors.size()) {
    throw std::invalid_argument("oracle: doors_open has " + std::to_string(c.doors_open.size()) + " entries, the office " +
                                std::to_string(office.doors.size()) + " doors");
  }
  // The floor's height, as World takes it (the floor nodes' top).
  double floor_z = -std::numeric_limits<double>::infinity();
  for (const auto& part : office.parts) {
    if (office.is_floor(part.node)) floor_z = std::max(floor_z, static_cast<double>(part.bounds.max().z()));
  }
  if (!std::isfinite(floor_z)) throw std::invalid_argument("oracle: " + office.name + " has no floor nodes");
  Grid& g = *grid_;
  g.cell = c.cell;
  // One cell of padding round the office, so that its edge is never the grid's edge.
  g.origin = office.bounds.min().head<2>().cast<double>() - Eigen::Vector2d::Constant(c.cell);
  const Eigen::Vector2d size = office.bounds.sizes().head<2>().cast<double>();
  const double cols = std::ceil(size.x() / c.cell) + 2, rows = std::ceil(size.y() / c.cell) + 2;
  if (!(cols * rows <= static_cast<double>(kMaxCells))) {
    throw std::invalid_argument("oracle: a grid of " + std::to_string(cols) + " x " + std::to_string(rows) +
                                " cells is too large; use bigger cells");
  }
  g.cols = static_cast<int>(cols);
  g.rows = static_cast<int>(rows);
  const std::size_t n = static_cast<std::size_t>(g.cols) * static_cast<std::size_t>(g.rows);
  g.floor.assign(n, 0);
  std::vector<std::uint8_t> obstacle(n, 0);
  std::vector<std::vector<Eigen::Vector2d>> footprints;  // the obstacles' projected slab sections
  g.rasterise(office, c, floor_z, obstacle, footprints);
  g.clear(c, obstacle, footprints);
  g.label_regions();
  g.build_graph(c);
}

Oracle::~Oracle() = default;
Oracle::Oracle(Oracle&&) noexcept = default;
Oracle& Oracle::operator=(Oracle&&) noexcept = default;

int Oracle::cols() const { return grid_->cols; }
int Oracle::rows() const { return grid_->rows; }
Eigen::Vector2d Oracle::origin() const { return grid_->origin; }
long Oracle::free_cells() const { return grid_->free_count; }

bool Oracle::is_free(const Eigen::Vector2d& p) const {
  const auto [ix, iy] = grid_->cell_at(p);
  return grid_->free_at(ix, iy);
}

double Oracle::clearance(const Eigen::Vector2d& p) const {
  const auto [ix, iy] = grid_->cell_at(p);
  return grid_->inside(ix, iy) ? grid_->clearance[grid_->index(ix, iy)] : 0.0;
}

bool Oracle::segment_free(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const { return grid_->segment_free(a, b); }

OraclePath Oracle::shortest_path(const std::vector<Eigen::Vector2d>& waypoints) const {
  const Grid& g = *grid_;
  OraclePath out;
  out.reachable = waypoints.size() >= 2;
  for (std::size_t w = 0; w + 1 < waypoints.size(); ++w) {
    OracleLeg leg;
    const Eigen::Vector2d a = waypoints[w], b = waypoints[w + 1];
    leg.from = a;
    leg.to = b;
    const int ca = g.snap(a, config_.max_snap), cb = g.snap(b, config_.max_snap);
    char limit[32];
    std::snprintf(limit, sizeof limit, "%.3f", config_.max_snap);
    if (ca < 0 || cb < 0) {
      leg.why = "no free cell within " + std::string(limit) + " m of " + point_text(ca < 0 ? a : b);
    } else if (g.region[static_cast<std::size_t>(ca)] != g.region[static_cast<std::size_t>(cb)]) {
      leg.why = point_text(a) + " and " + point_text(b) + " are not connected by free floor";
    } else {
      // Ends that are not free move to their snapped cell's centre.
      const Eigen::Vector2d from = is_free(a) ? a : g.centre(ca), to = is_free(b) ? b : g.centre(cb);
      leg.from = from;
      leg.to = to;
      leg.snapped_from = (from - a).norm();
      leg.snapped_to = (to - b).norm();
      // A* from the start's cell to the end's.
      std::vector<Eigen::Vector2d> points{from};
      if (ca != cb) {
        const auto nv = boost::num_vertices(g.graph);
        std::vector<Vertex> pred(nv);
        std::vector<double> dist(nv), rank(nv);
        std::vector<boost::default_color_type> colour(nv);
        const auto index = boost::get(boost::vertex_index, g.graph);
        const auto s = static_cast<Vertex>(g.vertex_of[static_cast<std::size_t>(ca)]);
        const auto t = static_cast<Vertex>(g.vertex_of[static_cast<std::size_t>(cb)]);
        bool found = false;
        try {
          boost::astar_search(g.graph, s, Octile(g.cell_of, g.cols, cb, g.cell),
                              boost::predecessor_map(boost::make_iterator_property_map(pred.begin(), index))
                                  .distance_map(boost::make_iterator_property_map(dist.begin(), index))
                                  .rank_map(boost::make_iterator_property_map(rank.begin(), index))
                                  .color_map(boost::make_iterator_property_map(colour.begin(), index))
                                  .weight_map(boost::get(&Step::length, g.graph))
                                  .visitor(StopAtGoal(t)));
        } catch (const FoundGoal&) {
          found = true;
        }
        if (!found) {
          leg.why = point_text(a) + " and " + point_text(b) + ": no path found";
          out.reachable = false;
          out.legs.push_back(leg);
          continue;
        }
        std::vector<int> cells;
        for (Vertex v = t;; v = pred[v]) {
          cells.push_back(g.cell_of[v]);
          if (v == s) break;
        }
        std::reverse(cells.begin(), cells.end());
        for (int cell : cells) points.push_back(g.centre(cell));
      }
      points.push_back(to);
      std::vector<Eigen::Vector2d> pulled = g.taut(g.pull_taut(points));
      for (std::size_t k = 1; k < pulled.size(); ++k) leg.length += (pulled[k] - pulled[k - 1]).norm();
      leg.reachable = true;
      const std::size_t first = out.polyline.empty() ? 0 : 1;  // a leg starts where the last one ended
      if (!out.polyline.empty() && (out.polyline.back() - pulled.front()).norm() > 1e-12) out.polyline.push_back(pulled.front());
      out.polyline.insert(out.polyline.end(), pulled.begin() + static_cast<std::ptrdiff_t>(first), pulled.end());
      out.length_m += leg.length;
    }
    if (!leg.reachable) out.reachable = false;
    out.legs.push_back(leg);
  }
  return out;
}

}  // namespace officebot::world
