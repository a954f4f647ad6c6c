// Generated offices (generate.hpp; the layouts are drawn in docs/office.md, "Generated offices").
//
// A layout is made in a canonical frame (the shape's first leg along +x), from "slots": a row of
// rooms along one side of a corridor leg, starting at a point of the leg's wall line and running
// along it, each room reaching `room_depth` away from the corridor. The shape sets each slot's
// origin from the rows' lengths so no two rows overlap (at an inner corner one row takes the
// corner, the other starts a room depth further on). The whole layout is then turned by a
// multiple of 90 degrees (the seed's choice) and moved so its bounds start at (0, 0).
//
// Walls are not laid by hand per shape: every edge between two different regions (a room, the
// corridor, the outside) is a wall, found by sampling both sides of each elementary segment of
// the rectangles' edge lines; doorways are then cut out of the walls they stand in.
#include "officebot/world/generate.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <memory>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>
#include <yaml-cpp/yaml.h>

#include "officebot/core/rng.hpp"

namespace officebot::world {

namespace fs = std::filesystem;

std::optional<CorridorShape> parse_corridor_shape(std::string_view text) {
  if (text == "straight") return CorridorShape::Straight;
  if (text == "L" || text == "l") return CorridorShape::L;
  if (text == "T" || text == "t") return CorridorShape::T;
  if (text == "U" || text == "u") return CorridorShape::U;
  return std::nullopt;
}

std::string_view corridor_name(CorridorShape shape) {
  switch (shape) {
    case CorridorShape::Straight: return "straight";
    case CorridorShape::L: return "L";
    case CorridorShape::T: return "T";
    case CorridorShape::U: return "U";
  }
  return "straight";
}

RoomRange room_range(CorridorShape shape) {
  switch (shape) {
    case CorridorShape::Straight: return {3, 6};
    case CorridorShape::U: return {4, 8};
    case CorridorShape::L:
    case CorridorShape::T: return {3, 8};
  }
  return {3, 8};
}

void check_spec(const OfficeSpec& spec) {
  if (spec.rooms < 3 || spec.rooms > 8) {
    throw std::invalid_argument("rooms: expected 3 to 8 rooms, got " + std::to_string(spec.rooms));
  }
  const RoomRange r = room_range(spec.corridor);
  if (spec.rooms < r.min || spec.rooms > r.max) {
    throw std::invalid_argument("rooms: a " + std::string(corridor_name(spec.corridor)) + " corridor holds " +
                                std::to_string(r.min) + " to " + std::to_string(r.max) + " rooms, not " +
                                std::to_string(spec.rooms));
  }
}

std::string office_key(const OfficeSpec& spec) {
  return std::string(corridor_name(spec.corridor)) + "-" + std::to_string(spec.rooms) + "-" + std::to_string(spec.seed);
}

namespace {

using Eigen::AlignedBox2d;
using Eigen::Vector2d;

// Hue (degrees), saturation and value to linear RGB.
Rgb hsv_to_rgb(double h, double s, double v) {
  const double c = v * s;
  const double hp = std::fmod(h, 360.0) / 60.0;
  const double x = c * (1 - std::abs(std::fmod(hp, 2.0) - 1));
  double r = 0, g = 0, b = 0;
  if (hp < 1) {
    r = c, g = x;
  } else if (hp < 2) {
    r = x, g = c;
  } else if (hp < 3) {
    g = c, b = x;
  } else if (hp < 4) {
    g = x, b = c;
  } else if (hp < 5) {
    r = x, b = c;
  } else {
    r = c, b = x;
  }
  const double m = v - c;
  return {static_cast<float>(r + m), static_cast<float>(g + m), static_cast<float>(b + m)};
}

// Door colours: saturated and bright like the built-in office's (S 0.89-0.93, V 0.70-0.90), far
// from the perception's limits (S >= 0.55, V >= 0.20). Floors: the same hue, pale.
constexpr double kDoorSaturation = 0.90, kDoorValue = 0.88;
constexpr double kFloorSaturation = 0.35, kFloorValue = 0.93;
// Neighbouring hues at least this far apart (the perception takes +-20 degrees per room).
constexpr double kMinHueGap = 42.0;

// N hues around the circle: a random phase, then N gaps of kMinHueGap plus a random share of what
// is left of 360 degrees (so every pair is >= kMinHueGap apart), dealt to the rooms in random order.
std::vector<double> draw_hues(int n, Rng rng) {
  std::vector<double> share(n);
  double sum = 0;
  for (double& s : share) sum += (s = 0.05 + rng.uniform());
  const double spare = 360.0 - kMinHueGap * n;
  std::vector<double> hues;
  double h = rng.uniform(0, 360);
  for (int i = 0; i < n; ++i) {
    hues.push_back(std::fmod(h, 360.0));
    h += kMinHueGap + spare * share[i] / sum;
  }
  for (int i = n - 1; i > 0; --i) std::swap(hues[i], hues[static_cast<std::size_t>(rng.next() % (i + 1))]);
  return hues;
}

// A row of rooms along one side of a corridor leg: from `origin` (on the leg's wall line) along
// `along`, each room reaching room_depth in `outward`.
struct Slot {
  Vector2d origin = Vector2d::Zero(), along = Vector2d::UnitX(), outward = Vector2d::UnitY();
};

struct Canonical {
  std::vector<Slot> slots;
  std::vector<AlignedBox2d> corridor;
  std::vector<StartPose> starts;
};

AlignedBox2d box(double x0, double y0, double x1, double y1) {
  return {Vector2d(std::min(x0, x1), std::min(y0, y1)), Vector2d(std::max(x0, x1), std::max(y0, y1))};
}

StartPose start(std::string name, double x, double y, double heading) { return {std::move(name), {x, y, heading}}; }

// How many slots each shape has, in the order rooms are dealt to them (room i to slot i mod n):
// the first slots are on different legs and sides, so even three rooms spread over the shape.
std::size_t slot_count(CorridorShape shape) {
  switch (shape) {
    case CorridorShape::Straight: return 2;
    case CorridorShape::L: return 4;
    case CorridorShape::T:
    case CorridorShape::U: return 6;
  }
  return 2;
}

// The shape's slots, corridor legs and named starts, given each slot's row length `t`.
Canonical canonical(CorridorShape shape, const std::vector<double>& t, const OfficeDimensions& d) {
  const double c = d.corridor_width, dp = d.room_depth, in = d.start_inset, leg = d.min_leg;
  constexpr double pi = std::numbers::pi;
  const Vector2d ex = Vector2d::UnitX(), ey = Vector2d::UnitY();
  Canonical k;
  switch (shape) {
    case CorridorShape::Straight: {
      // One leg along x; rooms north and south.
      const double len = std::max({t[0], t[1], leg});
      k.slots = {{{0, c}, ex, ey}, {{0, 0}, ex, -ey}};
      k.corridor = {box(0, 0, len, c)};
      k.starts = {start("corridor", in, c / 2, 0), start("corridor-end-2", len - in, c / 2, pi),
                  start("corridor-centre", len / 2, c / 2, 0)};
      break;
    }
    case CorridorShape::L: {
      // Corner square [0, c]^2; an arm east along y in [0, c], an arm north along x in [0, c].
      // Slots: east arm south (outer), north arm east (inner, takes the inner corner), east arm
      // north (inner, starts a room depth east of the corner), north arm west (outer).
      const double xe = std::max({t[0], c + dp + t[2], c + leg});
      const double yn = std::max({t[3], c + t[1], c + leg});
      k.slots = {{{0, 0}, ex, -ey}, {{c, c}, ey, ex}, {{c + dp, c}, ex, ey}, {{0, 0}, ey, -ex}};
      k.corridor = {box(0, 0, xe, c), box(0, c, c, yn)};
      k.starts = {start("corridor", xe - in, c / 2, pi), start("corridor-end-2", c / 2, yn - in, -pi / 2),
                  start("corridor-corner", c / 2, c / 2, 0)};
      break;
    }
    case CorridorShape::T: {
      // Junction [0, c]^2; a west and an east arm (the bar), a stem south. Slots: bar north west
      // of x = c, east arm south (from a room depth east of the stem), stem west, stem east (the
      // first four face four ways), west arm south (a room depth west of the stem), bar north
      // east of x = c.
      const double xw = -std::max({t[0] - c, dp + t[4], leg});
      const double xe = c + std::max({t[5], dp + t[1], leg});
      const double ys = -std::max({t[2], t[3], leg});
      k.slots = {{{c, c}, -ex, ey},       {{c + dp, 0}, ex, -ey}, {{0, 0}, -ey, -ex},
                 {{c, 0}, -ey, ex},       {{-dp, 0}, -ex, -ey},   {{c, c}, ex, ey}};
      k.corridor = {box(xw, 0, xe, c), box(0, ys, c, 0)};
      k.starts = {start("corridor", xw + in, c / 2, 0), start("corridor-end-2", xe - in, c / 2, pi),
                  start("corridor-end-3", c / 2, ys + in, pi / 2), start("corridor-junction", c / 2, c / 2, 0)};
      break;
    }
    case CorridorShape::U: {
      // Corners [0, c]^2 and [x, x + c] x [0, c] joined by the bottom leg; a leg rises north from
      // each. Slots: left leg east and right leg west (inside the U, back to back or with the
      // bottom's inner rooms between them), left leg west, right leg east, bottom south, bottom
      // north (inside, between the legs' inner rows).
      const double x = std::max(c + 2 * dp + t[5], t[4] - c);
      const double yl = std::max({t[2], c + t[0], c + leg});
      const double yr = std::max({t[3], c + t[1], c + leg});
      k.slots = {{{c, c}, ey, ex},        {{x, c}, ey, -ex},  {{0, 0}, ey, -ex},
                 {{x + c, 0}, ey, ex},    {{0, 0}, ex, -ey},  {{c + dp, c}, ex, ey}};
      k.corridor = {box(0, 0, x + c, c), box(0, c, c, yl), box(x, c, x + c, yr)};
      k.starts = {start("corridor", c / 2, yl - in, -pi / 2), start("corridor-end-2", x + c / 2, yr - in, -pi / 2),
                  start("corridor-corner-1", c / 2, c / 2, 0), start("corridor-corner-2", x + c / 2, c / 2, pi)};
      break;
    }
  }
  return k;
}

// Rounds to micrometres, so the YAML and the mesh carry the same numbers.
double um(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;  // no "-0"
}
Vector2d um(const Vector2d& v) { return {um(v.x()), um(v.y())}; }

// Turns the layout by `quarter` quarter turns (0..3), then moves its bounds' corner to the origin,
// rounding every position to micrometres and every start's heading to whole degrees.
void turn_and_place(OfficeLayout& layout, int quarter) {
  const Eigen::Rotation2Dd rot(quarter * std::numbers::pi / 2);
  const auto turn_box = [&](const AlignedBox2d& b) {
    AlignedBox2d out;
    out.setEmpty();
    out.extend(rot * b.min());
    out.extend(rot * b.max());
    return out;
  };
  layout.bounds.setEmpty();
  for (auto& c : layout.corridor) layout.bounds.extend(c = turn_box(c));
  for (auto& r : layout.rooms) layout.bounds.extend(r.region = turn_box(r.region));
  const Vector2d shift = -layout.bounds.min();
  const auto place_box = [&](AlignedBox2d& b) { b = AlignedBox2d(um(b.min() + shift), um(b.max() + shift)); };
  for (auto& c : layout.corridor) place_box(c);
  for (auto& r : layout.rooms) {
    place_box(r.region);
    r.door_centre = um(rot * r.door_centre + shift);
    r.place = um(rot * r.place + shift);
    r.into_room = um(rot * r.into_room);
  }
  for (auto& s : layout.starts) {
    const Vector2d p = um(rot * s.pose.head<2>() + shift);
    // Headings in whole degrees, as the YAML holds them.
    double deg = std::round((s.pose.z() + quarter * std::numbers::pi / 2) * 180.0 / std::numbers::pi);
    deg = std::fmod(deg + 540.0, 360.0) - 180.0;
    s.pose = {p.x(), p.y(), deg * std::numbers::pi / 180.0};
  }
  place_box(layout.bounds);
}

}  // namespace

OfficeLayout plan_office(const OfficeSpec& spec, const OfficeDimensions& dims) {
  check_spec(spec);
  // Streams by name from the seed and the shape (an L and a T of one seed differ in more than shape).
  const Rng rng = Rng(spec.seed).derive(corridor_name(spec.corridor));
  const int n = spec.rooms;

  // Room widths: each wide or narrow; both sizes always occur.
  Rng sizes = rng.derive("office-sizes");
  std::vector<double> width(n);
  for (double& w : width) w = sizes.uniform() < 0.5 ? dims.room_wide : dims.room_narrow;
  if (std::all_of(width.begin(), width.end(), [&](double w) { return w == width[0]; })) {
    width[n - 1] = width[0] == dims.room_wide ? dims.room_narrow : dims.room_wide;
  }

  // Rooms dealt to the slots; each slot's row length sets the shape's legs.
  const std::size_t slots = slot_count(spec.corridor);
  std::vector<double> row(slots, 0.0);
  for (int i = 0; i < n; ++i) row[i % slots] += width[i];
  const Canonical k = canonical(spec.corridor, row, dims);

  // The door along the room's corridor wall (clear of the corners: posts reach door_width / 2 +
  // post from the centre); the place at the far side from the door, 0.15-0.19 m from the side
  // wall and 0.13-0.16 m from the back wall (the built-in office's 0.12-0.18 m).
  Rng doors = rng.derive("office-doors");
  const std::vector<double> hues = draw_hues(n, rng.derive("office-hues"));
  const double door_margin = dims.door_width / 2 + dims.post + 0.04;
  std::vector<double> filled(slots, 0.0);
  OfficeLayout layout;
  layout.spec = spec;
  layout.dims = dims;
  for (int i = 0; i < n; ++i) {
    const Slot& s = k.slots[i % slots];
    const double w = width[i], at = filled[i % slots];
    filled[i % slots] += w;
    PlannedRoom room;
    room.id = i + 1;
    const Vector2d a = s.origin + s.along * at, b = s.origin + s.along * (at + w) + s.outward * dims.room_depth;
    room.region = box(a.x(), a.y(), b.x(), b.y());
    const double u_door = doors.uniform(door_margin, w - door_margin);
    const double side = doors.uniform(0.15, 0.19), back = doors.uniform(0.13, 0.16);
    const double u_place = u_door < w / 2 ? w - side : side;
    room.door_centre = s.origin + s.along * (at + u_door);
    room.into_room = s.outward;
    room.place = s.origin + s.along * (at + u_place) + s.outward * (dims.room_depth - back);
    room.hue = hues[i];
    room.colour = hsv_to_rgb(room.hue, kDoorSaturation, kDoorValue);
    room.floor_colour = hsv_to_rgb(room.hue, kFloorSaturation, kFloorValue);
    layout.rooms.push_back(room);
  }
  layout.corridor = k.corridor;
  layout.starts = k.starts;
  // A start in each room, at its centre, facing its door.
  for (const auto& r : layout.rooms) {
    const Vector2d face = -r.into_room;
    layout.starts.push_back(start("room-" + std::to_string(r.id), r.region.center().x(), r.region.center().y(),
                                  std::atan2(face.y(), face.x())));
  }

  // Turn by the seed's quarter turns (0..3), then move the bounds' corner to the origin.
  Rng turn = rng.derive("office-rotation");
  turn_and_place(layout, static_cast<int>(turn.next() % 4));
  return layout;
}

namespace {

using Eigen::Vector3f;

// One mesh node: triangles with flat normals and one material (as generate_office.py builds them).
struct NodeMesh {
  std::string name;
  unsigned material = 0;
  std::vector<Vector3f> positions, normals;
  std::vector<unsigned> indices;

  void quad(const Vector3f& a, const Vector3f& b, const Vector3f& c, const Vector3f& d, const Vector3f& n) {
    const auto base = static_cast<unsigned>(positions.size());
    positions.insert(positions.end(), {a, b, c, d});
    normals.insert(normals.end(), 4, n);
    indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  void tri(const Vector3f& a, const Vector3f& b, const Vector3f& c, const Vector3f& n) {
    const auto base = static_cast<unsigned>(positions.size());
    positions.insert(positions.end(), {a, b, c});
    normals.insert(normals.end(), 3, n);
    indices.insert(indices.end(), {base, base + 1, base + 2});
  }
  // Six faces, counter-clockwise seen from outside.
  void box(double x0d, double x1d, double y0d, double y1d, double z0d, double z1d) {
    const auto f = [](double v) { return static_cast<float>(um(v)); };
    const float x0 = f(x0d), x1 = f(x1d), y0 = f(y0d), y1 = f(y1d), z0 = f(z0d), z1 = f(z1d);
    quad({x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, {0, 0, 1});
    quad({x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}, {x0, y0, z0}, {0, 0, -1});
    quad({x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, {0, -1, 0});
    quad({x1, y1, z0}, {x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {0, 1, 0});
    quad({x0, y1, z0}, {x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {-1, 0, 0});
    quad({x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}, {1, 0, 0});
  }
  void floor(const Eigen::AlignedBox2d& b) {
    const auto x0 = static_cast<float>(b.min().x()), x1 = static_cast<float>(b.max().x());
    const auto y0 = static_cast<float>(b.min().y()), y1 = static_cast<float>(b.max().y());
    quad({x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}, {0, 0, 1});
  }
  void cylinder(double cx, double cy, double r, double h, int sides) {
    const auto f = [](double v) { return static_cast<float>(um(v)); };
    const auto rim = [&](int i, float z) {
      const double a = 2 * std::numbers::pi * i / sides;
      return Vector3f(f(cx + r * std::cos(a)), f(cy + r * std::sin(a)), z);
    };
    const Vector3f top(f(cx), f(cy), f(h)), bottom(f(cx), f(cy), 0);
    for (int i = 0; i < sides; ++i) {
      const double am = 2 * std::numbers::pi * (i + 0.5) / sides;
      const Vector3f n(static_cast<float>(std::cos(am)), static_cast<float>(std::sin(am)), 0);
      quad(rim(i, 0), rim(i + 1, 0), rim(i + 1, f(h)), rim(i, f(h)), n);
      tri(top, rim(i, f(h)), rim(i + 1, f(h)), {0, 0, 1});
      tri(bottom, rim(i + 1, 0), rim(i, 0), {0, 0, -1});
    }
  }
};

struct Material {
  std::string name;
  Rgb diffuse;
  Rgb emissive;
};

constexpr Rgb kWall{0.82f, 0.82f, 0.80f}, kCorridorFloor{0.55f, 0.55f, 0.55f}, kPanel{0, 0, 0};
constexpr Rgb kLamp{1.0f, 0.95f, 0.75f}, kObject{0.92f, 0.92f, 0.95f};
constexpr int kObjectSides = 16;

// Which region holds p: a room's id, 0 for the corridor, -1 outside.
int region_at(const OfficeLayout& l, const Vector2d& p) {
  const auto inside = [&](const AlignedBox2d& b) { return (p.array() > b.min().array()).all() && (p.array() < b.max().array()).all(); };
  for (const auto& r : l.rooms) {
    if (inside(r.region)) return r.id;
  }
  for (const auto& c : l.corridor) {
    if (inside(c)) return 0;
  }
  return -1;
}

std::vector<double> edge_lines(const OfficeLayout& l, int axis) {
  std::vector<double> v;
  for (const auto& r : l.rooms) v.insert(v.end(), {r.region.min()[axis], r.region.max()[axis]});
  for (const auto& c : l.corridor) v.insert(v.end(), {c.min()[axis], c.max()[axis]});
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end(), [](double a, double b) { return std::abs(a - b) < 1e-7; }), v.end());
  return v;
}

// Every wall: along each edge line, the stretches with different regions on its two sides,
// joined into runs, minus the doorways (opening plus posts). A run's ends reach half a wall
// thickness further, so corners and T-junctions close.
void add_walls(const OfficeLayout& l, NodeMesh& walls) {
  const OfficeDimensions& d = l.dims;
  const double half = d.wall_thickness / 2, eps = 1e-4, gap = d.door_width / 2 + d.post;
  for (int along = 0; along < 2; ++along) {
    const int across = 1 - along;
    const std::vector<double> lines = edge_lines(l, across), cuts = edge_lines(l, along);
    for (double line : lines) {
      const auto point = [&](double t, double off) {
        Vector2d p;
        p[along] = t;
        p[across] = line + off;
        return p;
      };
      // Runs of wall along this line.
      std::vector<std::pair<double, double>> runs;
      for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double mid = 0.5 * (cuts[i] + cuts[i + 1]);
        if (region_at(l, point(mid, eps)) == region_at(l, point(mid, -eps))) continue;
        if (!runs.empty() && std::abs(runs.back().second - cuts[i]) < 1e-7) {
          runs.back().second = cuts[i + 1];
        } else {
          runs.emplace_back(cuts[i], cuts[i + 1]);
        }
      }
      for (const auto& [r0, r1] : runs) {
        // Doorways in this run, in order along it.
        std::vector<double> doors;
        for (const auto& room : l.rooms) {
          if (std::abs(room.into_room[across]) < 0.5 || std::abs(room.door_centre[across] - line) > 1e-7) continue;
          if (room.door_centre[along] > r0 && room.door_centre[along] < r1) doors.push_back(room.door_centre[along]);
        }
        std::sort(doors.begin(), doors.end());
        double from = r0 - half;
        for (double c : doors) {
          if (c - gap > from) {
            Vector2d lo = point(from, -half), hi = point(c - gap, half);
            walls.box(lo.x(), hi.x(), lo.y(), hi.y(), 0, d.wall_height);
          }
          from = c + gap;
        }
        if (r1 + half > from) {
          Vector2d lo = point(from, -half), hi = point(r1 + half, half);
          walls.box(lo.x(), hi.x(), lo.y(), hi.y(), 0, d.wall_height);
        }
      }
    }
  }
}

// A doorway's frame (two posts and a lintel, as deep as the posts are wide) and its panel.
void add_door(const OfficeDimensions& d, const PlannedRoom& r, NodeMesh& frame, NodeMesh& panel) {
  const int along = std::abs(r.into_room.x()) > 0.5 ? 1 : 0, across = 1 - along;
  const Vector2d c = r.door_centre;
  const auto slab = [&](NodeMesh& m, double t0, double t1, double depth, double z0, double z1) {
    Vector2d lo, hi;
    lo[along] = c[along] + t0;
    hi[along] = c[along] + t1;
    lo[across] = c[across] - depth / 2;
    hi[across] = c[across] + depth / 2;
    m.box(lo.x(), hi.x(), lo.y(), hi.y(), z0, z1);
  };
  const double w = d.door_width / 2;
  slab(frame, -w - d.post, -w, d.post, 0, d.wall_height);
  slab(frame, w, w + d.post, d.post, 0, d.wall_height);
  slab(frame, -w, w, d.post, d.lintel_z, d.wall_height);
  slab(panel, -w, w, d.panel_thickness, 0, d.lintel_z);
}

// The nodes and materials of the whole office.
void build_mesh(const OfficeLayout& l, std::vector<NodeMesh>& nodes, std::vector<Material>& materials) {
  const OfficeDimensions& d = l.dims;
  materials = {{"wall", kWall, {}}, {"corridor_floor", kCorridorFloor, {}}, {"door_panel", kPanel, {}},
               {"lamp", kLamp, kLamp}, {"object", kObject, {}}};
  const auto material = [&](const std::string& name) {
    for (std::size_t i = 0; i < materials.size(); ++i) {
      if (materials[i].name == name) return static_cast<unsigned>(i);
    }
    return 0u;
  };
  NodeMesh walls{"walls", material("wall"), {}, {}, {}};
  add_walls(l, walls);
  nodes.push_back(std::move(walls));
  for (std::size_t i = 0; i < l.corridor.size(); ++i) {
    NodeMesh floor{"floor_corridor" + std::to_string(i + 1), material("corridor_floor"), {}, {}, {}};
    floor.floor(l.corridor[i]);
    nodes.push_back(std::move(floor));
  }
  for (const auto& r : l.rooms) {
    const std::string id = std::to_string(r.id);
    materials.push_back({"room" + id + "_floor", r.floor_colour, {}});
    materials.push_back({"door" + id + "_frame", r.colour, {}});
    NodeMesh floor{"floor_room" + id, material("room" + id + "_floor"), {}, {}, {}};
    floor.floor(r.region);
    NodeMesh frame{"door" + id + "_frame", material("door" + id + "_frame"), {}, {}, {}};
    NodeMesh panel{"door" + id + "_panel", material("door_panel"), {}, {}, {}};
    add_door(d, r, frame, panel);
    NodeMesh lamp{"lamp" + id, material("lamp"), {}, {}, {}};
    const double s = d.lamp_size / 2;
    lamp.box(r.place.x() - s, r.place.x() + s, r.place.y() - s, r.place.y() + s, d.lamp_z - s, d.lamp_z + s);
    NodeMesh object{"object" + id, material("object"), {}, {}, {}};
    object.cylinder(r.place.x(), r.place.y(), d.object_radius, d.object_height, kObjectSides);
    for (auto* m : {&floor, &frame, &panel, &lamp, &object}) nodes.push_back(std::move(*m));
  }
}

// The nodes as an aiScene (the scene owns every array it points to, and frees them).
std::unique_ptr<aiScene> to_scene(const std::vector<NodeMesh>& nodes, const std::vector<Material>& materials) {
  auto scene = std::make_unique<aiScene>();
  scene->mRootNode = new aiNode("office");
  scene->mNumMaterials = static_cast<unsigned>(materials.size());
  scene->mMaterials = new aiMaterial*[materials.size()];
  for (std::size_t i = 0; i < materials.size(); ++i) {
    auto* m = new aiMaterial();
    const aiString name(materials[i].name);
    m->AddProperty(&name, AI_MATKEY_NAME);
    const aiColor3D kd(materials[i].diffuse.r, materials[i].diffuse.g, materials[i].diffuse.b);
    const aiColor3D ke(materials[i].emissive.r, materials[i].emissive.g, materials[i].emissive.b);
    m->AddProperty(&kd, 1, AI_MATKEY_COLOR_DIFFUSE);
    m->AddProperty(&ke, 1, AI_MATKEY_COLOR_EMISSIVE);
    scene->mMaterials[i] = m;
  }
  const auto count = static_cast<unsigned>(nodes.size());
  scene->mNumMeshes = count;
  scene->mMeshes = new aiMesh*[count];
  scene->mRootNode->mNumChildren = count;
  scene->mRootNode->mChildren = new aiNode*[count];
  for (unsigned k = 0; k < count; ++k) {
    const NodeMesh& n = nodes[k];
    auto* mesh = new aiMesh();
    mesh->mName = aiString(n.name);
    mesh->mMaterialIndex = n.material;
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mNumVertices = static_cast<unsigned>(n.positions.size());
    mesh->mVertices = new aiVector3D[n.positions.size()];
    mesh->mNormals = new aiVector3D[n.positions.size()];
    for (std::size_t v = 0; v < n.positions.size(); ++v) {
      mesh->mVertices[v] = aiVector3D(n.positions[v].x(), n.positions[v].y(), n.positions[v].z());
      mesh->mNormals[v] = aiVector3D(n.normals[v].x(), n.normals[v].y(), n.normals[v].z());
    }
    mesh->mNumFaces = static_cast<unsigned>(n.indices.size() / 3);
    mesh->mFaces = new aiFace[mesh->mNumFaces];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      mesh->mFaces[f].mNumIndices = 3;
      mesh->mFaces[f].mIndices = new unsigned[3]{n.indices[3 * f], n.indices[3 * f + 1], n.indices[3 * f + 2]};
    }
    scene->mMeshes[k] = mesh;
    auto* node = new aiNode(n.name);
    node->mParent = scene->mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{k};
    scene->mRootNode->mChildren[k] = node;
  }
  return scene;
}

// office.yaml through yaml-cpp's emitter: block maps at the top, flow maps inside, as the
// built-in office's file is laid out.
std::string office_yaml(const OfficeLayout& l) {
  const OfficeSpec& s = l.spec;
  YAML::Emitter out;
  out.SetDoublePrecision(9);
  const auto seq = [&](std::initializer_list<double> v) {
    out << YAML::Flow << YAML::BeginSeq;
    for (double x : v) out << um(x);
    out << YAML::EndSeq;
  };
  out << YAML::Comment("A generated office (docs/office.md, \"Generated offices\"): corridor " +
                       std::string(corridor_name(s.corridor)) + ", " + std::to_string(s.rooms) + " rooms, seed " +
                       std::to_string(s.seed) + ".\nRemake it with: officebot office generate --corridor " +
                       std::string(corridor_name(s.corridor)) + " --rooms " + std::to_string(s.rooms) + " --seed " +
                       std::to_string(s.seed) + " --out DIR\nUnits: metres; headings in degrees, counter-clockwise from +x (east).");
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "officebot-office/1";
  out << YAML::Key << "name" << YAML::Value << "generated office " + office_key(s);
  out << YAML::Key << "mesh" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "file" << YAML::Value
      << "office.obj" << YAML::Key << "up" << YAML::Value << "z" << YAML::Key << "unit" << YAML::Value << 1.0
      << YAML::EndMap;
  out << YAML::Key << "corridor" << YAML::Value << YAML::BeginMap << YAML::Key << "floor" << YAML::Value << YAML::Flow
      << YAML::BeginSeq;
  for (std::size_t i = 0; i < l.corridor.size(); ++i) out << "floor_corridor" + std::to_string(i + 1);
  out << YAML::EndSeq << YAML::EndMap;
  out << YAML::Key << "rooms" << YAML::Value << YAML::BeginSeq;
  for (const auto& r : l.rooms) {
    const std::string id = std::to_string(r.id);
    out << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << r.id;
    out << YAML::Key << "name" << YAML::Value << "room " + id;
    out << YAML::Key << "region" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "min" << YAML::Value;
    seq({r.region.min().x(), r.region.min().y()});
    out << YAML::Key << "max" << YAML::Value;
    seq({r.region.max().x(), r.region.max().y()});
    out << YAML::EndMap;
    out << YAML::Key << "floor" << YAML::Value << YAML::Flow << YAML::BeginSeq << "floor_room" + id << YAML::EndSeq;
    out << YAML::Key << "door" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "frame" << YAML::Value
        << "door" + id + "_frame" << YAML::Key << "panel" << YAML::Value << "door" + id + "_panel" << YAML::Key << "open"
        << YAML::Value << true << YAML::EndMap;
    out << YAML::Key << "light" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "id" << YAML::Value
        << "light" + id << YAML::Key << "position" << YAML::Value;
    seq({r.place.x(), r.place.y(), l.dims.lamp_z});
    out << YAML::Key << "intensity" << YAML::Value << 1.0 << YAML::Key << "lamp" << YAML::Value << "lamp" + id
        << YAML::EndMap;
    out << YAML::Key << "places" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::BeginMap << YAML::Key << "id"
        << YAML::Value << "place" + id << YAML::Key << "position" << YAML::Value;
    seq({r.place.x(), r.place.y()});
    out << YAML::EndMap << YAML::EndSeq;
    out << YAML::Key << "objects" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::BeginMap << YAML::Key << "id"
        << YAML::Value << "parcel" + id << YAML::Key << "node" << YAML::Value << "object" + id << YAML::Key << "mass"
        << YAML::Value << l.dims.object_mass << YAML::EndMap << YAML::EndSeq;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "starts" << YAML::Value << YAML::BeginSeq;
  for (const auto& st : l.starts) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << st.name << YAML::Key << "pose"
        << YAML::Value;
    seq({st.pose.x(), st.pose.y(), std::round(st.pose.z() * 180.0 / std::numbers::pi)});
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  if (!out.good()) throw std::logic_error("office.yaml: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f << text;
  if (!f.flush()) throw std::runtime_error("cannot write " + path.string());
}

// A name no other thread or process picks: pid, a counter and a random word.
std::string unique_suffix() {
  static std::atomic<unsigned> counter{0};
  std::random_device device;
  std::ostringstream s;
  s << ".tmp-" << ::getpid() << "-" << counter.fetch_add(1) << "-" << std::hex << device();
  return s.str();
}

const char* const kFiles[] = {"office.mtl", "office.obj", "office.yaml"};  // the order they go live

}  // namespace

fs::path write_office(const OfficeLayout& layout, const fs::path& folder) {
  std::vector<NodeMesh> nodes;
  std::vector<Material> materials;
  build_mesh(layout, nodes, materials);
  const std::unique_ptr<aiScene> scene = to_scene(nodes, materials);
  Assimp::Exporter exporter;
  // "obj" writes office.obj and, beside it, office.mtl (named from the .obj's stem).
  if (exporter.Export(scene.get(), "obj", (folder / "office.obj").string()) != AI_SUCCESS) {
    throw std::runtime_error("cannot write " + (folder / "office.obj").string() + ": " + exporter.GetErrorString());
  }
  const fs::path yaml = folder / "office.yaml";
  write_text(yaml, office_yaml(layout));
  return yaml;
}

fs::path generate_office(const OfficeSpec& spec, const fs::path& dir) {
  const OfficeLayout layout = plan_office(spec);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw std::invalid_argument(dir.string() + " exists and is not a folder");
  }
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  fs::create_directories(parent);
  const fs::path staging = parent / ("." + dir.filename().string() + unique_suffix());
  fs::create_directory(staging);
  try {
    write_office(layout, staging);
    // A new folder goes live in one rename; into an existing one the files go one by one, the
    // YAML (which makes it an office) last.
    if (!fs::exists(dir, ec)) {
      fs::rename(staging, dir, ec);
      if (!ec) return dir / "office.yaml";
    }
    for (const char* f : kFiles) fs::rename(staging / f, dir / f);
    fs::remove_all(staging, ec);
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
  return dir / "office.yaml";
}

fs::path cached_office(const OfficeSpec& spec, const fs::path& root) {
  check_spec(spec);
  const fs::path dir = root / office_key(spec), yaml = dir / "office.yaml";
  std::error_code ec;
  if (fs::is_regular_file(yaml, ec)) return yaml;
  fs::create_directories(root);
  const fs::path staging = root / ("." + office_key(spec) + unique_suffix());
  fs::create_directory(staging);
  try {
    write_office(plan_office(spec), staging);
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
  fs::rename(staging, dir, ec);
  if (ec) {
    // Another thread or process got there first: its copy has the same bytes.
    std::error_code ignored;
    fs::remove_all(staging, ignored);
    if (!fs::is_regular_file(yaml, ignored)) throw fs::filesystem_error("cannot make the office folder", dir, ec);
  }
  return yaml;
}

}  // namespace officebot::world
