#pragma once
// A small L-shaped office for tests that must not assume the built-in floor plan: an OBJ + MTL +
// YAML written into a scratch folder. The building is an L (its bounding box's north-east square
// is outside it), the corridor is an L too (an east-west leg and a north-south one), there are
// five rooms, and two of the doors are in east-west facing walls.
//
//   y
//  1.5 +----+------+
//      |    |  r4  |               walls: 20 mm thick, 100 mm high, on the centre lines drawn
//      | V  d------+ 1.125         doors: 0.14 m clear (0.20 m gap, 30 mm posts, a lintel)
//      |    d  r3  |
//  0.75|    +------+-----+------+
//      |    |  r1  |  r2 |  r5  |
//  0.3 +    +--d---+--d--+--d---+
//      |           H            |
//  0   +------------------------+
//      0   0.3    0.9   1.2    1.5  x      (r3, r4: x in [0.3, 0.75])
#include <array>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/paths.hpp"

namespace officebot::test {

struct LOffice {
  // The corridor's legs as floor rectangles (their union is the corridor's floor).
  static constexpr std::array<double, 4> kLegH{0.0, 0.0, 1.5, 0.3};  // x0, y0, x1, y1
  static constexpr std::array<double, 4> kLegV{0.0, 0.3, 0.3, 1.5};
  // The square of the bounding box that is not part of the building.
  static constexpr std::array<double, 4> kOutside{0.75, 0.75, 1.5, 1.5};
  static constexpr int kRooms = 5;
};

namespace l_office_detail {

struct Obj {
  std::ostringstream v, f;
  int count = 0;
  std::string mtl;
  void node(const std::string& name, const std::string& material) {
    flush();
    v << "o " << name << "\n";
    mtl = material;
  }
  void flush() {
    if (f.tellp() > 0) {
      v << "usemtl " << mtl << "\n" << f.str();
      f.str("");
    }
  }
  int vertex(double x, double y, double z) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "v %.6f %.6f %.6f\n", x, y, z);
    v << buf;
    return ++count;
  }
  void tri(int a, int b, int c) { f << "f " << a << " " << b << " " << c << "\n"; }
  // An axis-aligned box, outward faces.
  void box(double x0, double y0, double z0, double x1, double y1, double z1) {
    const int b = count + 1;
    for (int k = 0; k < 8; ++k) vertex(k & 1 ? x1 : x0, k & 2 ? y1 : y0, k & 4 ? z1 : z0);
    const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : faces) {
      tri(b + q[0], b + q[1], b + q[2]);
      tri(b + q[0], b + q[2], b + q[3]);
    }
  }
  // A floor quad at z = 0, facing up.
  void quad(double x0, double y0, double x1, double y1) {
    const int a = vertex(x0, y0, 0), b = vertex(x1, y0, 0), c = vertex(x1, y1, 0), d = vertex(x0, y1, 0);
    tri(a, b, c);
    tri(a, c, d);
  }
  std::string text() {
    flush();
    return "mtllib l-office.mtl\n" + v.str();
  }
};

constexpr double kHalf = 0.01, kHeight = 0.10, kGap = 0.20, kPost = 0.03, kClear = 0.14, kLintel = 0.075;

// A wall along x (horizontal = true) or y from a to b at c, with door gaps centred at `doors`.
inline void wall(Obj& o, bool horizontal, double c, double a, double b, const std::vector<double>& doors) {
  double from = a - kHalf;
  auto piece = [&](double lo, double hi) {
    if (hi - lo < 1e-9) return;
    if (horizontal) {
      o.box(lo, c - kHalf, 0, hi, c + kHalf, kHeight);
    } else {
      o.box(c - kHalf, lo, 0, c + kHalf, hi, kHeight);
    }
  };
  for (double d : doors) {
    piece(from, d - 0.5 * kGap);
    from = d + 0.5 * kGap;
  }
  piece(from, b + kHalf);
}

// A door's frame (two posts and a lintel) or its panel, in a wall along x (horizontal) or y.
inline void door_part(Obj& o, bool horizontal, double c, double d, bool panel) {
  auto box = [&](double along0, double along1, double across, double z0, double z1) {
    if (horizontal) {
      o.box(along0, c - across, z0, along1, c + across, z1);
    } else {
      o.box(c - across, along0, z0, c + across, along1, z1);
    }
  };
  if (panel) {
    box(d - 0.5 * kClear, d + 0.5 * kClear, 0.005, 0, kLintel);
    return;
  }
  const double h = 0.5 * kGap, cross = 0.5 * kPost;
  box(d - h, d - h + kPost, cross, 0, kHeight);
  box(d + h - kPost, d + h, cross, 0, kHeight);
  box(d - h + kPost, d + h - kPost, cross, kLintel, kHeight);
}

}  // namespace l_office_detail

/// Writes l-office.{obj,mtl,yaml} into `dir` and returns the YAML's path. With `parcels`, every
/// room also has a light, a place and a parcel (a 16 x 16 x 20 mm box) at its centre, so that
/// deliveries can run between any two rooms.
inline std::filesystem::path write_l_office(const std::filesystem::path& dir, bool parcels = false) {
  using namespace l_office_detail;
  struct RoomSpec {
    int id;
    double x0, y0, x1, y1;
    bool horizontal;  // door in a wall along x (south wall) or along y (west wall)
    double c, d;      // the door wall's line and the door's centre along it
    const char* colour;
  };
  const std::vector<RoomSpec> rooms{
      {1, 0.3, 0.3, 0.9, 0.75, true, 0.3, 0.6, "0.85 0.08 0.08"},
      {2, 0.9, 0.3, 1.2, 0.75, true, 0.3, 1.05, "0.08 0.70 0.12"},
      {3, 0.3, 0.75, 0.75, 1.125, false, 0.3, 0.9375, "0.10 0.22 0.90"},
      {4, 0.3, 1.125, 0.75, 1.5, false, 0.3, 1.3125, "0.90 0.78 0.06"},
      {5, 1.2, 0.3, 1.5, 0.75, true, 0.3, 1.35, "0.80 0.10 0.75"},
  };
  Obj o;
  o.node("walls", "wall");
  wall(o, true, 0.0, 0.0, 1.5, {});                 // south
  wall(o, false, 1.5, 0.0, 0.75, {});               // east of H and r5
  wall(o, true, 0.75, 0.3, 1.5, {});                // north of r1, r2, r5 (and south of r3)
  wall(o, false, 0.75, 0.75, 1.5, {});              // east of r3, r4
  wall(o, true, 1.5, 0.0, 0.75, {});                // north of V and r4
  wall(o, false, 0.0, 0.0, 1.5, {});                // west
  wall(o, true, 0.3, 0.3, 1.5, {0.6, 1.05, 1.35});  // H's north side: doors of r1, r2, r5
  wall(o, false, 0.3, 0.3, 1.5, {0.9375, 1.3125});  // V's east side: doors of r3, r4
  wall(o, false, 0.9, 0.3, 0.75, {});               // r1 | r2
  wall(o, false, 1.2, 0.3, 0.75, {});               // r2 | r5
  wall(o, true, 1.125, 0.3, 0.75, {});              // r3 | r4
  o.node("floor_corridor", "corridor_floor");
  o.quad(LOffice::kLegH[0], LOffice::kLegH[1], LOffice::kLegH[2], LOffice::kLegH[3]);
  o.quad(LOffice::kLegV[0], LOffice::kLegV[1], LOffice::kLegV[2], LOffice::kLegV[3]);
  std::ostringstream mtl, yaml;
  mtl << "newmtl wall\nKd 0.82 0.82 0.80\nnewmtl corridor_floor\nKd 0.55 0.55 0.55\nnewmtl door_panel\nKd 0 0 0\n";
  yaml << "format: officebot-office/1\nname: L-shaped test office\nmesh: {file: l-office.obj, up: z, unit: 1.0}\n"
       << "corridor: {floor: [floor_corridor]}\nrooms:\n";
  for (const auto& r : rooms) {
    const std::string k = std::to_string(r.id);
    o.node("floor_room" + k, "room" + k + "_floor");
    o.quad(r.x0, r.y0, r.x1, r.y1);
    o.node("door" + k + "_frame", "door" + k + "_frame");
    door_part(o, r.horizontal, r.c, r.d, false);
    o.node("door" + k + "_panel", "door_panel");
    door_part(o, r.horizontal, r.c, r.d, true);
    mtl << "newmtl room" << k << "_floor\nKd 0.8 0.8 0.8\nnewmtl door" << k << "_frame\nKd " << r.colour << "\n";
    yaml << "  - id: " << k << "\n    name: room " << k << "\n    region: {min: [" << r.x0 << ", " << r.y0 << "], max: ["
         << r.x1 << ", " << r.y1 << "]}\n    floor: [floor_room" << k << "]\n    door: {frame: door" << k
         << "_frame, panel: door" << k << "_panel, open: true}\n";
    if (parcels) {
      const double cx = 0.5 * (r.x0 + r.x1), cy = 0.5 * (r.y0 + r.y1);
      o.node("object" + k, "object");
      o.box(cx - 0.008, cy - 0.008, 0, cx + 0.008, cy + 0.008, 0.02);
      yaml << "    light: {id: light" << k << ", position: [" << cx << ", " << cy << ", 0.09]}\n"
           << "    places: [{id: place" << k << ", position: [" << cx << ", " << cy << "]}]\n"
           << "    objects: [{id: parcel" << k << ", node: object" << k << ", mass: 0.005}]\n";
    }
  }
  if (parcels) mtl << "newmtl object\nKd 0.9 0.5 0.1\n";
  yaml << "starts:\n  - {name: corridor, pose: [0.15, 0.15, 0]}\n";
  write_file(dir / "l-office.obj", o.text());
  write_file(dir / "l-office.mtl", mtl.str());
  return write_file(dir / "l-office.yaml", yaml.str());
}

}  // namespace officebot::test
