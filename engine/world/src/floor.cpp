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
  // last step to 10 nm: a floor's run need not be one triangle's edge.
  const auto end = [&](double direction) {
    constexpr double kStep = 0.002, kTolerance = 1e-8;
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
  const std::size_t n = triangles_.size();
  const auto holding = [&](const Eigen::Vector2d& p) {
    for (std::size_t i = 0; i < n; ++i) {
      if (in_triangle(triangles_[i], p)) return i;
    }
    return n;
  };
  const std::size_t start = holding(a), goal = holding(b);
  if (start == n || goal == n) return {a, b};
  // Portals: where two triangles' edges lie on one line and overlap (a shared edge, or part of
  // one: meshes meet at T-junctions, as an L's two legs do), through the overlap's midpoint.
  struct Portal {
    std::size_t to;
    Eigen::Vector2d at;
  };
  std::vector<std::vector<Portal>> portals(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      for (int e = 0; e < 3; ++e) {
        const Eigen::Vector2d p0 = triangles_[i][e], p1 = triangles_[i][(e + 1) % 3];
        const Eigen::Vector2d d = p1 - p0;
        const double len = d.norm();
        if (!(len > 0)) continue;
        const Eigen::Vector2d u = d / len;
        for (int f = 0; f < 3; ++f) {
          const Eigen::Vector2d q0 = triangles_[j][f], q1 = triangles_[j][(f + 1) % 3];
          if (std::abs(cross(u, q0 - p0)) > 1e-7 || std::abs(cross(u, q1 - p0)) > 1e-7) continue;
          const double s0 = std::max(0.0, std::min(u.dot(q0 - p0), u.dot(q1 - p0)));
          const double s1 = std::min(len, std::max(u.dot(q0 - p0), u.dot(q1 - p0)));
          if (s1 - s0 < 1e-6) continue;
          const Eigen::Vector2d mid = p0 + 0.5 * (s0 + s1) * u;
          portals[i].push_back({j, mid});
          portals[j].push_back({i, mid});
        }
      }
    }
  }
  // Dijkstra over the triangles, each entered at a portal (the start's at a).
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<Eigen::Vector2d> entry(n, a);
  std::vector<std::size_t> previous(n, n);
  std::vector<bool> done(n, false);
  dist[start] = 0;
  for (;;) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!done[i] && std::isfinite(dist[i]) && (u == n || dist[i] < dist[u])) u = i;
    }
    if (u == n || u == goal) break;
    done[u] = true;
    for (const Portal& p : portals[u]) {
      const double dd = dist[u] + (p.at - entry[u]).norm();
      if (!done[p.to] && dd < dist[p.to]) dist[p.to] = dd, entry[p.to] = p.at, previous[p.to] = u;
    }
  }
  if (!std::isfinite(dist[goal])) return {a, b};
  std::vector<Eigen::Vector2d> chain{b};
  for (std::size_t t = goal; t != start; t = previous[t]) chain.push_back(entry[t]);
  chain.push_back(a);
  std::reverse(chain.begin(), chain.end());
  // Pulled tight: from each kept point, on to the farthest point still in straight view on the floor.
  std::vector<Eigen::Vector2d> path{a};
  for (std::size_t k = 0; k + 1 < chain.size();) {
    std::size_t m = chain.size() - 1;
    while (m > k + 1 && !holds_segment(chain[k], chain[m])) --m;
    path.push_back(chain[m]);
    k = m;
  }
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

Eigen::Vector2d off_floor_point(const OfficeModel& office, int index) {
  const Eigen::Vector2d corner = office.bounds.isEmpty() ? Eigen::Vector2d::Zero() : Eigen::Vector2d(office.bounds.min().head<2>().cast<double>());
  return corner - Eigen::Vector2d(1.0 + 0.1 * index, 1.0);
}

}  // namespace officebot::world
