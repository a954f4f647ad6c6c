#include "officebot/world/floor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace officebot::world {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The point of segment ab nearest to p.
Eigen::Vector2d on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

bool in_triangle(const std::array<Eigen::Vector2d, 3>& t, const Eigen::Vector2d& p) {
  // Same side of all three edges (either winding); 1 nm² of slack keeps shared edges inside.
  constexpr double kSlack = 1e-18;
  const double d0 = cross(t[1] - t[0], p - t[0]);
  const double d1 = cross(t[2] - t[1], p - t[1]);
  const double d2 = cross(t[0] - t[2], p - t[2]);
  const bool has_neg = d0 < -kSlack || d1 < -kSlack || d2 < -kSlack;
  const bool has_pos = d0 > kSlack || d1 > kSlack || d2 > kSlack;
  return !(has_neg && has_pos);
}

}  // namespace

FloorArea::FloorArea(const OfficeModel& office, const std::vector<std::string>& nodes) {
  bounds_.setEmpty();
  for (const auto& part : office.parts) {
    if (std::find(nodes.begin(), nodes.end(), part.node) == nodes.end()) continue;
    for (std::size_t i = 0; i + 2 < part.indices.size(); i += 3) {
      const auto at = [&](std::size_t k) { return Eigen::Vector2d(part.positions[part.indices[i + k]].head<2>().cast<double>()); };
      push(at(0), at(1), at(2));
    }
  }
}

FloorArea FloorArea::whole(const OfficeModel& office) {
  FloorArea out = corridor(office);
  for (const auto& r : office.rooms) out.add(FloorArea(office, r.floor_nodes));
  return out;
}

FloorArea FloorArea::corridor(const OfficeModel& office) { return {office, office.corridor_floor_nodes}; }

FloorArea FloorArea::room(const OfficeModel& office, int id) {
  const int r = office.room_index(id);
  if (r < 0) throw std::invalid_argument("the office has no room " + std::to_string(id));
  return {office, office.rooms[static_cast<std::size_t>(r)].floor_nodes};
}

void FloorArea::push(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  // A floor's side faces (if the mesh gives the floor a thickness) project to lines: no area.
  const double area = 0.5 * std::abs(cross(b - a, c - a));
  if (!(area > 1e-12)) return;
  if (triangles_.empty()) bounds_.setEmpty();
  triangles_.push_back({a, b, c});
  cumulative_.push_back(area + (cumulative_.empty() ? 0.0 : cumulative_.back()));
  for (const auto& v : {a, b, c}) bounds_.extend(v);
}

void FloorArea::add(const FloorArea& other) {
  for (const auto& t : other.triangles_) push(t[0], t[1], t[2]);
}

bool FloorArea::contains(const Eigen::Vector2d& p) const {
  if (triangles_.empty() || !bounds_.contains(p)) return false;
  return std::any_of(triangles_.begin(), triangles_.end(), [&](const auto& t) { return in_triangle(t, p); });
}

Eigen::Vector2d FloorArea::sample(Rng& rng) const {
  if (triangles_.empty()) throw std::logic_error("FloorArea::sample: no floor triangles");
  // A triangle by its share of the area, then a uniform point in it (the square-root warp of
  // two uniforms onto barycentric coordinates): uniform over the union.
  const double pick = rng.uniform() * area();
  const auto k = static_cast<std::size_t>(
      std::min<std::ptrdiff_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), pick) - cumulative_.begin(),
                               static_cast<std::ptrdiff_t>(triangles_.size()) - 1));
  const double r1 = std::sqrt(rng.uniform());
  const double r2 = rng.uniform();
  const auto& t = triangles_[k];
  return (1.0 - r1) * t[0] + r1 * (1.0 - r2) * t[1] + r1 * r2 * t[2];
}

std::pair<double, double> FloorArea::span(const Eigen::Vector2d& p, int axis) const {
  if (!contains(p)) return {p[axis], p[axis]};
  // March out in 2 mm steps (narrower than any wall gap a floor would have), then bisect the
  // last step to 0.1 mm: a floor's run need not be one triangle's edge.
  const auto end = [&](double direction) {
    constexpr double kStep = 0.002, kTolerance = 1e-4;
    Eigen::Vector2d on = p;
    for (;;) {
      Eigen::Vector2d next = on;
      next[axis] += direction * kStep;
      if (!contains(next)) {
        Eigen::Vector2d off = next;
        while (std::abs(off[axis] - on[axis]) > kTolerance) {
          Eigen::Vector2d mid = 0.5 * (on + off);
          (contains(mid) ? on : off) = mid;
        }
        return on[axis];
      }
      on = next;
    }
  };
  return {end(-1.0), end(1.0)};
}

bool FloorArea::holds_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.005)));
  for (int i = 0; i <= n; ++i) {
    if (!contains(a + (b - a) * (static_cast<double>(i) / n))) return false;
  }
  return true;
}

std::vector<Eigen::Vector2d> FloorArea::route(const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  if (triangles_.empty()) return {from, to};
  const Eigen::Vector2d a = nearest(from), b = nearest(to);
  if (holds_segment(a, b)) return {a, b};
  // Waypoints: every centroid, and the midpoint of every edge two triangles share (the ways
  // from one triangle into the next). Dijkstra over the legs that stay on the floor.
  std::vector<Eigen::Vector2d> nodes{a, b};
  for (const auto& t : triangles_) nodes.push_back((t[0] + t[1] + t[2]) / 3.0);
  for (std::size_t i = 0; i < triangles_.size(); ++i) {
    for (std::size_t j = i + 1; j < triangles_.size(); ++j) {
      for (int e = 0; e < 3; ++e) {
        for (int f = 0; f < 3; ++f) {
          const auto& p = triangles_[i];
          const auto& q = triangles_[j];
          const bool same = ((p[e] - q[f]).norm() < 1e-9 && (p[(e + 1) % 3] - q[(f + 1) % 3]).norm() < 1e-9) ||
                            ((p[e] - q[(f + 1) % 3]).norm() < 1e-9 && (p[(e + 1) % 3] - q[f]).norm() < 1e-9);
          if (same) nodes.push_back(0.5 * (p[e] + p[(e + 1) % 3]));
        }
      }
    }
  }
  const std::size_t n = nodes.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> previous(n, n);
  std::vector<bool> done(n, false);
  dist[0] = 0;
  for (;;) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!done[i] && std::isfinite(dist[i]) && (u == n || dist[i] < dist[u])) u = i;
    }
    if (u == n || u == 1) break;
    done[u] = true;
    for (std::size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double d = dist[u] + (nodes[v] - nodes[u]).norm();
      if (d < dist[v] && holds_segment(nodes[u], nodes[v])) dist[v] = d, previous[v] = u;
    }
  }
  if (!std::isfinite(dist[1])) return {a, b};
  std::vector<Eigen::Vector2d> path;
  for (std::size_t v = 1; v != n; v = previous[v]) path.push_back(nodes[v]);
  std::reverse(path.begin(), path.end());
  return path;
}

Eigen::Vector2d FloorArea::nearest(const Eigen::Vector2d& p) const {
  if (triangles_.empty()) throw std::logic_error("FloorArea::nearest: no floor triangles");
  if (contains(p)) return p;
  Eigen::Vector2d best = triangles_.front()[0];
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& t : triangles_) {
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector2d q = on_segment(p, t[e], t[(e + 1) % 3]);
      if (const double d = (q - p).squaredNorm(); d < best_d) best_d = d, best = q;
    }
  }
  return best;
}

}  // namespace officebot::world
