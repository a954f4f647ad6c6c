// The path oracle (engine/world/src/oracle.cpp): lengths against paths worked by hand on a tiny
// office written here (OBJ + YAML in a scratch folder), closed doors, snapping, that every point of
// a path is free for the robot in Bullet, and determinism. The built-in office's deliveries are in
// tests/sim/yardstick_test.cpp.
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "officebot/sim/start_pose.hpp"
#include "officebot/world/oracle.hpp"
#include "officebot/world/world.hpp"
#include "support/paths.hpp"

namespace officebot::world {
namespace {

// An OBJ written box by box: each face its own four vertices and normal (assimp keeps them).
class ObjWriter {
 public:
  void box(const std::string& name, const std::string& material, double x0, double x1, double y0, double y1, double z0,
           double z1) {
    begin(name, material);
    face({x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}, {0, 0, -1});
    face({x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, {0, 0, 1});
    face({x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, {0, -1, 0});
    face({x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, {0, 1, 0});
    face({x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}, {-1, 0, 0});
    face({x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}, {1, 0, 0});
  }
  // More boxes in the node begun last.
  void more_box(double x0, double x1, double y0, double y1, double z0, double z1) {
    face({x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}, {0, 0, -1});
    face({x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, {0, 0, 1});
    face({x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, {0, -1, 0});
    face({x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, {0, 1, 0});
    face({x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}, {-1, 0, 0});
    face({x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}, {1, 0, 0});
  }
  void floor(const std::string& name, const std::string& material, double x0, double x1, double y0, double y1) {
    begin(name, material);
    face({x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}, {0, 0, 1});
  }
  [[nodiscard]] std::string text() const { return "mtllib tiny.mtl\n" + out_.str(); }

 private:
  using V = std::array<double, 3>;
  void begin(const std::string& name, const std::string& material) { out_ << "o " << name << "\nusemtl " << material << "\n"; }
  void face(V a, V b, V c, V d, V n) {
    for (const V& p : {a, b, c, d}) out_ << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
    out_ << "vn " << n[0] << " " << n[1] << " " << n[2] << "\n";
    const int k = next_;
    const int m = normal_;
    out_ << "f " << k << "//" << m << " " << k + 1 << "//" << m << " " << k + 2 << "//" << m << "\n";
    out_ << "f " << k << "//" << m << " " << k + 2 << "//" << m << " " << k + 3 << "//" << m << "\n";
    next_ += 4;
    normal_ += 1;
  }
  std::ostringstream out_;
  int next_ = 1, normal_ = 1;
};

// The tiny office: a corridor x in [0, 1], y in [0, 0.29] and one room above it, y in [0.31, 0.8],
// behind a 20 mm wall at y = 0.30 with a doorway x in [0.43, 0.57] between two 30 x 30 mm posts
// (x in [0.40, 0.43] and [0.57, 0.60], y in [0.285, 0.315]); outer walls 20 mm thick, 0.1 m high.
OfficeModel tiny_office(bool door_open = true) {
  ObjWriter obj;
  obj.box("walls", "wall", -0.02, 0.0, -0.02, 0.82, 0, 0.1);
  obj.more_box(1.0, 1.02, -0.02, 0.82, 0, 0.1);
  obj.more_box(0.0, 1.0, -0.02, 0.0, 0, 0.1);
  obj.more_box(0.0, 1.0, 0.8, 0.82, 0, 0.1);
  obj.more_box(0.0, 0.40, 0.29, 0.31, 0, 0.1);
  obj.more_box(0.60, 1.0, 0.29, 0.31, 0, 0.1);
  obj.floor("floor_corridor", "floor", 0.0, 1.0, 0.0, 0.30);
  obj.floor("floor_room", "floor", 0.0, 1.0, 0.30, 0.8);
  obj.box("door_frame", "frame", 0.40, 0.43, 0.285, 0.315, 0, 0.1);
  obj.more_box(0.57, 0.60, 0.285, 0.315, 0, 0.1);
  obj.more_box(0.43, 0.57, 0.285, 0.315, 0.075, 0.1);  // the lintel, above the robot
  obj.box("door_panel", "panel", 0.43, 0.57, 0.295, 0.305, 0, 0.075);
  obj.box("object1", "object", 0.792, 0.808, 0.592, 0.608, 0, 0.02);
  const auto dir = test::scratch(std::string("oracle-tiny-") + (door_open ? "open" : "closed"));
  test::write_file(dir / "tiny.obj", obj.text());
  test::write_file(dir / "tiny.mtl",
                   "newmtl wall\nKd 0.8 0.8 0.8\nnewmtl floor\nKd 0.5 0.5 0.5\nnewmtl frame\nKd 0.85 0.08 0.08\n"
                   "newmtl panel\nKd 0 0 0\nnewmtl object\nKd 0.9 0.9 0.2\n");
  const std::string yaml = std::string(R"(format: officebot-office/1
name: tiny office
mesh: {file: tiny.obj, up: z, unit: 1.0}
corridor: {floor: [floor_corridor]}
rooms:
  - id: 1
    name: room 1
    region: {min: [0.0, 0.3], max: [1.0, 0.8]}
    floor: [floor_room]
    door: {frame: door_frame, panel: door_panel, open: )") + (door_open ? "true" : "false") + R"(}
    light: {id: light1, position: [0.8, 0.6, 0.09]}
    places: [{id: place1, position: [0.8, 0.6]}]
    objects: [{id: parcel1, node: object1}]
starts:
  - {name: corridor, pose: [0.10, 0.15, 0]}
)";
  test::write_file(dir / "tiny.yaml", yaml);
  return load_office(dir / "tiny.yaml");
}

const OfficeModel& tiny() {
  static const OfficeModel office = tiny_office(true);
  return office;
}

OracleConfig tiny_config() {
  OracleConfig c;
  c.radius = 0.035;
  c.margin = 0.005;
  return c;
}

// The taut string from a to b around one convex corner c, kept `r` away from it:
// L = sqrt(|ac|^2 - r^2) + sqrt(|bc|^2 - r^2) + r * phi, phi = theta - acos(r/|ac|) - acos(r/|bc|),
// theta the angle at c between ca and cb measured through the free side (here > pi).
double around_corner(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, double r, double theta) {
  const double ac = (a - c).norm(), bc = (b - c).norm();
  const double phi = theta - std::acos(r / ac) - std::acos(r / bc);
  return std::sqrt(ac * ac - r * r) + std::sqrt(bc * bc - r * r) + r * phi;
}

// Every 2 mm along the polyline, the robot's disc (radius, no margin) overlaps nothing in Bullet.
void expect_path_free(const OfficeModel& office, const std::vector<Eigen::Vector2d>& polyline, double radius,
                      const std::vector<bool>& doors_open = {}) {
  World world(office);
  for (std::size_t d = 0; d < doors_open.size(); ++d) world.set_door_open(static_cast<int>(d), doors_open[d]);
  // Objects are no obstacles for the oracle (the robot fetches them); hide them from the rays.
  for (std::size_t o = 0; o < office.objects.size(); ++o) world.set_object_carried(static_cast<int>(o), true);
  sim::FreePoseOptions free;
  free.radius = radius;
  free.margin = 0;
  long samples = 0;
  for (std::size_t k = 1; k < polyline.size(); ++k) {
    const Eigen::Vector2d a = polyline[k - 1], b = polyline[k];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.002)));
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
      ASSERT_TRUE(sim::pose_is_free(world, p, free)) << "at (" << p.x() << ", " << p.y() << ")";
      ++samples;
    }
  }
  EXPECT_GT(samples, 100);
}

TEST(Oracle, TinyOfficeGridCoversTheFloorAndKeepsTheClearance) {
  const Oracle oracle(tiny(), tiny_config());
  // 1.04 x 0.84 m of bounds plus a cell each side, at 5 mm.
  EXPECT_NEAR(oracle.cols(), 210, 1);
  EXPECT_NEAR(oracle.rows(), 170, 1);
  // The corridor's middle is free; 35 mm from a wall is not (radius 35 + margin 5 mm).
  EXPECT_TRUE(oracle.is_free({0.5, 0.15}));
  EXPECT_FALSE(oracle.is_free({0.5, 0.035}));
  EXPECT_TRUE(oracle.is_free({0.5, 0.05}));
  EXPECT_FALSE(oracle.is_free({-0.01, 0.15}));  // inside the west wall
  // Clearance at (0.2, 0.15): the nearest obstacle is the middle wall's face at y = 0.29, 0.14 m
  // off (the south wall is 0.15 m); the grid's lower bound is within a cell of it, never above.
  EXPECT_NEAR(oracle.clearance({0.2, 0.15}), 0.14, 0.006);
  EXPECT_LE(oracle.clearance({0.2, 0.15}), 0.14);
  // Free area: corridor (1 - 0.08) x (0.285 - 0.08) less the posts' bites, the room
  // (1 - 0.08) x (0.49 - 0.08), and the doorway: about 0.189 + 0.377 + 0.007 m^2, less a strip of
  // up to half a cell diagonal along the ~5 m of free boundary (the clearance's lower bound).
  EXPECT_NEAR(static_cast<double>(oracle.free_cells()) * 25e-6, 0.573 - 0.009, 0.012);
}

TEST(Oracle, StraightLineAlongTheCorridorIsItsEuclideanLength) {
  const Oracle oracle(tiny(), tiny_config());
  const OraclePath p = oracle.shortest_path({{0.10, 0.15}, {0.90, 0.15}});
  ASSERT_TRUE(p.reachable);
  EXPECT_NEAR(p.length_m, 0.80, 0.80 * 0.005);
  ASSERT_EQ(p.legs.size(), 1u);
  EXPECT_EQ(p.legs[0].snapped_from, 0.0);
  EXPECT_EQ(p.legs[0].snapped_to, 0.0);
  EXPECT_EQ(p.polyline.front(), Eigen::Vector2d(0.10, 0.15));
  EXPECT_EQ(p.polyline.back(), Eigen::Vector2d(0.90, 0.15));
}

TEST(Oracle, ThroughTheDoorwayMatchesTheTautStringAroundThePost) {
  const Oracle oracle(tiny(), tiny_config());
  // From the corridor's west end to the room above the doorway: the string wraps round the west
  // post's south-east corner (0.43, 0.285), 40 mm off (radius + margin). By hand: |ac| = 0.35655,
  // |bc| = 0.32268, theta = 235.22 deg (4.1054 rad) through the free side, phi = 1.2006 rad:
  // L = 0.35430 + 0.32020 + 0.04 * 1.2006 = 0.7225 m.
  const Eigen::Vector2d a(0.10, 0.15), b(0.50, 0.60), c(0.43, 0.285);
  // Counter-clockwise from ca (-157.75 deg) to cb (77.47 deg), through south and east.
  const double theta = std::atan2(b.y() - c.y(), b.x() - c.x()) - std::atan2(a.y() - c.y(), a.x() - c.x());
  const double hand = around_corner(a, b, c, 0.04, theta);
  EXPECT_NEAR(hand, 0.7225, 0.0005);
  const OraclePath p = oracle.shortest_path({a, b});
  ASSERT_TRUE(p.reachable) << p.legs[0].why;
  EXPECT_NEAR(p.length_m, hand, hand * 0.015);
  EXPECT_GE(p.length_m, hand - 0.002);  // the grid never beats the exact clearance by more than rounding
  // Back the same way: the same length within a cell (A* and string pulling run the other way).
  const OraclePath back = oracle.shortest_path({b, a});
  EXPECT_NEAR(back.length_m, p.length_m, 0.005);
  expect_path_free(tiny(), p.polyline, 0.035);
}

TEST(Oracle, ViaPointsAddTheirLegs) {
  const Oracle oracle(tiny(), tiny_config());
  const OraclePath p = oracle.shortest_path({{0.10, 0.15}, {0.90, 0.15}, {0.10, 0.15}});
  ASSERT_TRUE(p.reachable);
  ASSERT_EQ(p.legs.size(), 2u);
  EXPECT_NEAR(p.legs[0].length, 0.80, 0.004);
  EXPECT_NEAR(p.legs[1].length, 0.80, 0.004);
  EXPECT_NEAR(p.length_m, p.legs[0].length + p.legs[1].length, 1e-12);
}

TEST(Oracle, AClosedDoorMakesItsRoomUnreachable) {
  OracleConfig c = tiny_config();
  c.doors_open = {false};
  const Oracle closed(tiny(), c);
  const OraclePath p = closed.shortest_path({{0.10, 0.15}, {0.50, 0.60}});
  EXPECT_FALSE(p.reachable);
  ASSERT_EQ(p.legs.size(), 1u);
  EXPECT_FALSE(p.legs[0].reachable);
  EXPECT_EQ(p.legs[0].length, 0.0);
  EXPECT_NE(p.legs[0].why.find("not connected"), std::string::npos) << p.legs[0].why;
  // The corridor itself is still searchable, and the room's own points join each other.
  EXPECT_TRUE(closed.shortest_path({{0.10, 0.15}, {0.90, 0.15}}).reachable);
  EXPECT_TRUE(closed.shortest_path({{0.20, 0.60}, {0.80, 0.60}}).reachable);
  // The office file's own state: a door closed there is closed for a default config too.
  const OfficeModel shut = tiny_office(false);
  EXPECT_FALSE(Oracle(shut, tiny_config()).shortest_path({{0.10, 0.15}, {0.50, 0.60}}).reachable);
  OracleConfig reopened = tiny_config();
  reopened.doors_open = {true};
  EXPECT_TRUE(Oracle(shut, reopened).shortest_path({{0.10, 0.15}, {0.50, 0.60}}).reachable);
}

TEST(Oracle, APointInAWallSnapsToTheNearestFreeCell) {
  const Oracle oracle(tiny(), tiny_config());
  // (0.2, 0.30) is inside the middle wall: free cells start 40 mm past its faces (y = 0.25 and
  // 0.35), a little farther on the grid's lower bound.
  const OraclePath p = oracle.shortest_path({{0.20, 0.30}, {0.90, 0.15}});
  ASSERT_TRUE(p.reachable);
  EXPECT_NEAR(p.legs[0].snapped_from, 0.052, 0.006);
  EXPECT_EQ(p.legs[0].snapped_to, 0.0);
  EXPECT_TRUE(oracle.is_free(p.legs[0].from));
  // Out of reach of any free cell, or off the grid: unreachable with the reason, no throw.
  OracleConfig tight = tiny_config();
  tight.max_snap = 0.02;
  const OraclePath q = Oracle(tiny(), tight).shortest_path({{0.20, 0.30}, {0.90, 0.15}});
  EXPECT_FALSE(q.reachable);
  EXPECT_NE(q.legs[0].why.find("no free cell within 0.020 m of (0.200, 0.300)"), std::string::npos) << q.legs[0].why;
  EXPECT_FALSE(oracle.shortest_path({{5.0, 5.0}, {0.90, 0.15}}).reachable);
}

TEST(Oracle, BadConfigsAreRefusedWithTheReason) {
  OracleConfig c;
  c.cell = 0;
  EXPECT_THROW({ Oracle o(tiny(), c); }, std::invalid_argument);
  c = {};
  c.doors_open = {true, false};
  try {
    const Oracle o(tiny(), c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "oracle: doors_open has 2 entries, the office 1 doors");
  }
}

TEST(Oracle, SameInputsGiveTheSameNumbersOnAnyThread) {
  const Oracle a(tiny(), tiny_config());
  const Oracle b(tiny(), tiny_config());
  const std::vector<Eigen::Vector2d> way{{0.10, 0.15}, {0.50, 0.60}, {0.90, 0.10}};
  const OraclePath pa = a.shortest_path(way);
  EXPECT_EQ(pa.length_m, b.shortest_path(way).length_m);
  EXPECT_EQ(pa.polyline, b.shortest_path(way).polyline);
  // Queries on one const oracle from several threads give the bits of the single-threaded one.
  std::vector<double> lengths(4, 0);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    threads.emplace_back([&, i] { lengths[i] = a.shortest_path(way).length_m; });
  }
  for (auto& t : threads) t.join();
  for (double l : lengths) EXPECT_EQ(l, pa.length_m);
}

}  // namespace
}  // namespace officebot::world
