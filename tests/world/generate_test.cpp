// Tests engine/world/src/generate.cpp: generated offices load through load_office and are what
// their layout says (doors on their rooms' boundaries facing the corridor, places and lights
// inside, hues apart, starts free, doorways clear), deterministically.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "officebot/perception/doors.hpp"
#include "officebot/sim/start_pose.hpp"
#include "officebot/world/generate.hpp"
#include "officebot/world/world.hpp"
#include "support/paths.hpp"

namespace officebot::world {
namespace {

namespace fs = std::filesystem;

struct Case {
  CorridorShape shape;
  int rooms;
};

// Every shape with 3, 5 and 8 rooms where it holds them (straight holds 6 at most, U 4 at least).
std::vector<Case> cases() {
  std::vector<Case> out;
  for (auto shape : {CorridorShape::Straight, CorridorShape::L, CorridorShape::T, CorridorShape::U}) {
    const RoomRange r = room_range(shape);
    for (int n : {3, 4, 5, 6, 8}) {
      if (n >= r.min && n <= r.max && (n != 4 || r.min == 4) && (n != 6 || r.max == 6)) out.push_back({shape, n});
    }
  }
  return out;
}

std::string label(const OfficeSpec& s) { return office_key(s); }

double hue_distance(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return std::min(d, 360.0 - d);
}

// Distance from p to the nearest edge of the box (negative outside).
double inset(const Eigen::AlignedBox2d& b, const Eigen::Vector2d& p) {
  return std::min({p.x() - b.min().x(), b.max().x() - p.x(), p.y() - b.min().y(), b.max().y() - p.y()});
}

TEST(GeneratedOffice, EveryShapeAndRoomCountLoadsAndMatchesItsLayout) {
  const fs::path dir = test::scratch("generate-all");
  for (const Case& c : cases()) {
    for (std::uint64_t seed : {1u, 7u}) {
      const OfficeSpec spec{c.rooms, c.shape, seed};
      SCOPED_TRACE(label(spec));
      const OfficeLayout layout = plan_office(spec);
      const OfficeModel office = load_office(generate_office(spec, dir / label(spec)));
      ASSERT_EQ(office.rooms.size(), static_cast<std::size_t>(c.rooms));
      ASSERT_EQ(office.doors.size(), office.rooms.size());
      ASSERT_EQ(office.lights.size(), office.rooms.size());
      ASSERT_EQ(office.objects.size(), office.rooms.size());
      std::set<double> widths;
      for (std::size_t i = 0; i < office.rooms.size(); ++i) {
        const Room& room = office.rooms[i];
        const PlannedRoom& plan = layout.rooms[i];
        EXPECT_EQ(room.id, static_cast<int>(i) + 1);
        EXPECT_TRUE(room.region.isApprox(plan.region, 1e-9));
        // The door, from its panel's bounds: where the layout put it, 0.14 m wide, on the boundary.
        const Door& door = office.doors[i];
        EXPECT_EQ(door.room, room.id);
        EXPECT_NEAR((door.centre - plan.door_centre).norm(), 0.0, 1e-5);
        EXPECT_NEAR(door.width, 0.14, 1e-5);
        EXPECT_NEAR(std::abs(inset(room.region, door.centre)), 0.0, 1e-5);
        // It faces the corridor: into_room agrees with the layout, and 0.1 m outside is corridor.
        EXPECT_NEAR((door.into_room - plan.into_room).norm(), 0.0, 1e-9);
        const Eigen::Vector2d outside = door.centre - 0.1 * door.into_room;
        EXPECT_EQ(office.room_at(outside), 0);
        EXPECT_TRUE(std::any_of(layout.corridor.begin(), layout.corridor.end(),
                                [&](const auto& leg) { return leg.contains(outside); }));
        // The door frame carries the room's colour (the mesh's material), saturated and bright.
        double h = 0, s = 0, v = 0;
        perception::rgb_to_hsv(room.colour.r, room.colour.g, room.colour.b, h, s, v);
        EXPECT_NEAR(hue_distance(h, plan.hue), 0.0, 0.5);
        EXPECT_GT(s, 0.85);
        EXPECT_GT(v, 0.80);
        // Place, light and object inside, >= 0.12 m from every wall and >= 0.25 m from the door.
        const Place& place = office.places[i];
        EXPECT_EQ(office.room_at(place.position), room.id);
        EXPECT_GE(inset(room.region, place.position), 0.12);
        EXPECT_GE((place.position - door.centre).norm(), 0.25);
        EXPECT_NEAR((office.lights[i].position.head<2>() - place.position).norm(), 0.0, 1e-9);
        EXPECT_NEAR(office.lights[i].position.z(), 0.09, 1e-9);
        EXPECT_NEAR((office.objects[i].position.head<2>() - place.position).norm(), 0.0, 1e-4);
        EXPECT_NEAR(office.objects[i].radius, 0.008, 2e-4);
        EXPECT_NEAR(office.objects[i].height, 0.02, 1e-5);
        EXPECT_NEAR(office.objects[i].mass, 0.005, 1e-12);
        widths.insert(std::round(std::max(room.region.sizes().x(), room.region.sizes().y()) * 100) / 100);
        EXPECT_NEAR(std::min(room.region.sizes().x(), room.region.sizes().y()), 0.45, 1e-9);
      }
      EXPECT_EQ(widths, (std::set<double>{0.55, 0.8}));
      // Rooms on both sides: the door normals of one corridor axis point both ways.
      int plus = 0, minus = 0;
      for (const auto& d : office.doors) (d.into_room.sum() > 0 ? plus : minus)++;
      EXPECT_GT(plus, 0);
      EXPECT_GT(minus, 0);
      // Hues pairwise >= 40 degrees apart.
      for (std::size_t a = 0; a < layout.rooms.size(); ++a) {
        for (std::size_t b = a + 1; b < layout.rooms.size(); ++b) {
          EXPECT_GE(hue_distance(layout.rooms[a].hue, layout.rooms[b].hue), 40.0) << a << " " << b;
        }
      }
    }
  }
}

TEST(GeneratedOffice, DoorsFaceAllFourWaysOverTheShapes) {
  std::set<std::pair<int, int>> facings;
  for (const Case& c : cases()) {
    for (const auto& r : plan_office({c.rooms, c.shape, 3}).rooms) {
      facings.emplace(static_cast<int>(std::lround(r.into_room.x())), static_cast<int>(std::lround(r.into_room.y())));
    }
  }
  EXPECT_EQ(facings, (std::set<std::pair<int, int>>{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}));
  // An L or T of 4 rooms and more has doors of all four orientations by itself.
  for (auto shape : {CorridorShape::L, CorridorShape::T}) {
    std::set<std::pair<int, int>> one;
    for (const auto& r : plan_office({5, shape, 11}).rooms) {
      one.emplace(static_cast<int>(std::lround(r.into_room.x())), static_cast<int>(std::lround(r.into_room.y())));
    }
    EXPECT_EQ(one.size(), 4u) << corridor_name(shape);
  }
}

TEST(GeneratedOffice, TheStraightShapeRunsEitherWayByTheSeed) {
  std::set<bool> east_west;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const OfficeLayout l = plan_office({4, CorridorShape::Straight, seed});
    ASSERT_EQ(l.corridor.size(), 1u);
    const Eigen::Vector2d size = l.corridor[0].sizes();
    EXPECT_NEAR(size.minCoeff(), 0.30, 1e-9);
    east_west.insert(size.x() > size.y());
  }
  EXPECT_EQ(east_west.size(), 2u);
}

TEST(GeneratedOffice, StartsAreFreeAndDoorwaysClearInTheBulletWorld) {
  const fs::path dir = test::scratch("generate-world");
  for (const Case& c : cases()) {
    const OfficeSpec spec{c.rooms, c.shape, 5};
    SCOPED_TRACE(label(spec));
    const OfficeLayout layout = plan_office(spec);
    const OfficeModel office = load_office(generate_office(spec, dir / label(spec)));
    World world(office);
    ASSERT_GE(office.starts.size(), layout.corridor.size() + 1 + office.rooms.size());
    ASSERT_NE(office.start("corridor"), nullptr);
    sim::FreePoseOptions free;  // the Khepera II's 35 mm radius plus 10 mm
    int in_corridor = 0;
    for (const auto& s : office.starts) {
      SCOPED_TRACE(s.name);
      EXPECT_TRUE(sim::pose_is_free(world, s.pose.head<2>(), free));
      const int room = office.room_at(s.pose.head<2>());
      if (s.name.rfind("corridor", 0) == 0) {
        EXPECT_EQ(room, 0);
        // Well inside the corridor: >= 0.1 m from the edges of its leg, across and along.
        double best = -1;
        for (const auto& leg : layout.corridor) best = std::max(best, inset(leg, s.pose.head<2>()));
        EXPECT_GE(best, 0.1 - 1e-9);
        ++in_corridor;
      } else {
        EXPECT_GT(room, 0);
      }
    }
    // A start in every dead end of the corridor (one per leg at least).
    EXPECT_GE(in_corridor, static_cast<int>(layout.corridor.size()) + 1);
    // Random corridor starts stay in the corridor's legs, never in the rooms between them.
    const world::FloorArea corridor_floor = sim::area_floor(office, sim::StartArea::parse("corridor"));
    for (const auto& leg : layout.corridor) EXPECT_TRUE(corridor_floor.contains(leg.center()));
    Rng rng(9);
    for (int i = 0; i < 20; ++i) {
      const robot::Pose2 p = sim::random_free_pose(world, office, rng, sim::StartArea::parse("corridor"), free);
      EXPECT_EQ(office.room_at({p.x, p.y}), 0);
    }
    // Through each doorway: clear from 0.1 m outside to 0.1 m inside at the sensors' height; a
    // closed door blocks the same line.
    for (std::size_t d = 0; d < office.doors.size(); ++d) {
      const Door& door = office.doors[d];
      const Eigen::Vector2d a = door.centre - 0.1 * door.into_room, b = door.centre + 0.1 * door.into_room;
      const Eigen::Vector3d from(a.x(), a.y(), 0.015), to(b.x(), b.y(), 0.015);
      EXPECT_TRUE(world.clear_line(from, to, kSensedGroups)) << "door " << door.room;
      // ... and 0.05 m to either side of the centre too (the robot is 0.07 m across).
      const Eigen::Vector2d side(-door.into_room.y(), door.into_room.x());
      for (double off : {-0.035, 0.035}) {
        const Eigen::Vector3d f2(a.x() + off * side.x(), a.y() + off * side.y(), 0.015);
        const Eigen::Vector3d t2(b.x() + off * side.x(), b.y() + off * side.y(), 0.015);
        EXPECT_TRUE(world.clear_line(f2, t2, kSensedGroups)) << "door " << door.room << " offset " << off;
      }
      world.set_door_open(static_cast<int>(d), false);
      EXPECT_FALSE(world.clear_line(from, to, kSensedGroups)) << "door " << door.room;
      world.set_door_open(static_cast<int>(d), true);
    }
    // Beside each doorway stands wall: 0.12 m along the wall from the door centre (the posts end at 0.10) the line is blocked.
    for (const Door& door : office.doors) {
      const Eigen::Vector2d side(-door.into_room.y(), door.into_room.x());
      const Eigen::Vector2d a = door.centre + 0.12 * side - 0.05 * door.into_room, b = a + 0.1 * door.into_room;
      EXPECT_FALSE(world.clear_line({a.x(), a.y(), 0.015}, {b.x(), b.y(), 0.015}, kSensedGroups)) << "door " << door.room;
    }
  }
}

TEST(GeneratedOffice, TheSameSpecGivesTheSameBytesAndAnotherSeedOtherHues) {
  const fs::path dir = test::scratch("generate-bytes");
  const OfficeSpec spec{5, CorridorShape::T, 42};
  generate_office(spec, dir / "a");
  generate_office(spec, dir / "b");
  for (const char* f : {"office.yaml", "office.obj", "office.mtl"}) {
    const std::string a = test::read_file(dir / "a" / f), b = test::read_file(dir / "b" / f);
    EXPECT_GT(a.size(), 500u) << f;
    EXPECT_EQ(a, b) << f;
  }
  // No timestamp or machine path in what assimp wrote.
  EXPECT_EQ(test::read_file(dir / "a/office.obj").find(dir.string()), std::string::npos);
  const OfficeLayout one = plan_office(spec), other = plan_office({5, CorridorShape::T, 43});
  int differ = 0;
  for (std::size_t i = 0; i < one.rooms.size(); ++i) differ += hue_distance(one.rooms[i].hue, other.rooms[i].hue) > 1.0;
  EXPECT_GE(differ, 4);
  EXPECT_NE(test::read_file(dir / "a/office.mtl"), [&] {
    generate_office({5, CorridorShape::T, 43}, dir / "c");
    return test::read_file(dir / "c/office.mtl");
  }());
}

TEST(GeneratedOffice, TheCacheMakesOneFolderPerSpecAndReusesIt) {
  const fs::path root = test::scratch("generate-cache");
  const OfficeSpec spec{4, CorridorShape::U, 2};
  const fs::path yaml = cached_office(spec, root);
  EXPECT_EQ(yaml, root / "U-4-2" / "office.yaml");
  const auto written = fs::last_write_time(yaml);
  EXPECT_EQ(cached_office(spec, root), yaml);
  EXPECT_EQ(fs::last_write_time(yaml), written);
  // Only the office's folder: no staging folder is left behind.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(root)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(GeneratedOffice, BadSpecsAreRefusedSayingWhatWasExpected) {
  const auto message = [](const OfficeSpec& s) {
    try {
      check_spec(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({2, CorridorShape::L, 1}), "rooms: expected 3 to 8 rooms, got 2");
  EXPECT_EQ(message({9, CorridorShape::T, 1}), "rooms: expected 3 to 8 rooms, got 9");
  EXPECT_EQ(message({8, CorridorShape::Straight, 1}), "rooms: a straight corridor holds 3 to 6 rooms, not 8");
  EXPECT_EQ(message({3, CorridorShape::U, 1}), "rooms: a U corridor holds 4 to 8 rooms, not 3");
  EXPECT_EQ(message({8, CorridorShape::U, 1}), "accepted");
  EXPECT_THROW((void)plan_office({3, CorridorShape::U, 1}), std::invalid_argument);
  EXPECT_FALSE(parse_corridor_shape("Z"));
  EXPECT_FALSE(parse_corridor_shape(""));
  EXPECT_EQ(parse_corridor_shape("l"), CorridorShape::L);
  EXPECT_EQ(office_key({5, CorridorShape::L, 3}), "L-5-3");
  // A file where the folder should be.
  const fs::path dir = test::scratch("generate-bad");
  test::write_file(dir / "file", "x");
  EXPECT_THROW(generate_office({4, CorridorShape::L, 1}, dir / "file"), std::invalid_argument);
}

}  // namespace
}  // namespace officebot::world
