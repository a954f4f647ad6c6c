// Tests engine/sim/src/start_pose.cpp: random free start poses in the shipped office lie in their
// area, keep radius + margin from everything a ray can hit, and depend only on the generator.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "officebot/sim/start_pose.hpp"
#include "support/l_office.hpp"
#include "support/paths.hpp"

namespace officebot::sim {
namespace {

const world::OfficeModel& office() {
  static const world::OfficeModel o = world::load_office(officebot::test::asset("office/office.yaml"));
  return o;
}

// The nearest sensed hit around `at` over 360 horizontal rays of length `reach` (reach: none).
double nearest_hit(const world::World& w, const Eigen::Vector2d& at, double height, double reach) {
  double nearest = reach;
  for (int i = 0; i < 360; ++i) {
    const double a = i * std::numbers::pi / 180.0;
    const Eigen::Vector3d from(at.x(), at.y(), height);
    const auto hit = w.ray(from, from + reach * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
    if (hit) nearest = std::min(nearest, hit->distance);
  }
  return nearest;
}

std::vector<robot::Pose2> draws(const world::World& w, std::uint64_t seed, const StartArea& area, int n,
                                const FreePoseOptions& options = {}) {
  Rng rng = Rng(seed).derive("start");
  std::vector<robot::Pose2> out;
  for (int i = 0; i < n; ++i) out.push_back(random_free_pose(w, office(), rng, area, options));
  return out;
}

TEST(StartArea, ParsesTheThreeFormsAndRefusesOthers) {
  EXPECT_EQ(StartArea::parse("anywhere"), (StartArea{StartArea::Kind::Anywhere, 0}));
  EXPECT_EQ(StartArea::parse("corridor"), (StartArea{StartArea::Kind::Corridor, 0}));
  EXPECT_EQ(StartArea::parse("room-3"), (StartArea{StartArea::Kind::Room, 3}));
  EXPECT_EQ(StartArea::parse("room-3").label(), "room-3");
  for (const char* bad : {"room-", "room-0", "room-2x", "hall", "Room-1", ""}) {
    EXPECT_THROW((void)StartArea::parse(bad), std::invalid_argument) << bad;
  }
}

TEST(StartArea, FloorsAreTheRoomsAndTheCorridorsFloorTriangles) {
  const world::FloorArea room2 = area_floor(office(), StartArea::parse("room-2"));
  // Room 2's floor node is its region, x in [0.8, 1.6], y in [0.75, 1.2] (docs/office.md).
  EXPECT_NEAR(room2.bounds().min().x(), 0.8, 0.02);
  EXPECT_NEAR(room2.bounds().max().y(), 1.2, 0.02);
  EXPECT_NEAR(room2.area(), 0.8 * 0.45, 0.03);
  const world::FloorArea corridor = area_floor(office(), StartArea::parse("corridor"));
  // The corridor lies between y = 0.45 and 0.75 (docs/office.md), across the whole office.
  EXPECT_NEAR(corridor.bounds().min().y(), 0.45, 0.02);
  EXPECT_NEAR(corridor.bounds().max().y(), 0.75, 0.02);
  EXPECT_NEAR(corridor.bounds().sizes().x(), 1.6, 0.03);
  EXPECT_TRUE(corridor.contains({0.8, 0.6}));
  EXPECT_FALSE(corridor.contains({0.4, 0.9}));  // room 1's floor, not the corridor's
  // Anywhere: the corridor and the four rooms, 1.6 x 1.2 m between the outer walls' centre lines.
  EXPECT_NEAR(area_floor(office(), StartArea{}).area(), 1.6 * 1.2, 0.1);
  EXPECT_THROW((void)area_floor(office(), StartArea::parse("room-9")), std::invalid_argument);
}

TEST(PoseIsFree, WallsAndObjectsBlockAndTheOpenCorridorDoesNot) {
  const world::World w(office());
  EXPECT_TRUE(pose_is_free(w, {0.80, 0.60}));
  // On the wall between the corridor and room 1, away from its door (x = 0.55).
  EXPECT_FALSE(pose_is_free(w, {0.20, 0.75}));
  // 4 cm from parcel1 (radius 8 mm): 32 mm gap < 35 mm radius + 10 mm margin.
  const Eigen::Vector2d parcel = office().objects[0].position.head<2>();
  EXPECT_FALSE(pose_is_free(w, parcel + Eigen::Vector2d(0.04, 0.0)));
  // 40 mm from the inner face of the west wall (centre line x = 0, 20 mm thick): blocked; 90 mm: free.
  EXPECT_FALSE(pose_is_free(w, {0.050, 0.60}));
  EXPECT_TRUE(pose_is_free(w, {0.10, 0.60}));
}

TEST(RandomFreePose, PosesLieInTheirAreaClearOfEverythingByTheMargin) {
  const world::World w(office());
  const FreePoseOptions o;
  const double reach = o.radius + o.margin;
  struct Case {
    const char* area;
    int room;  // expected room_at; -1: any
  };
  for (const Case c : {Case{"corridor", 0}, Case{"room-1", 1}, Case{"room-2", 2}, Case{"room-3", 3}, Case{"room-4", 4},
                       Case{"anywhere", -1}}) {
    const StartArea area = StartArea::parse(c.area);
    const world::FloorArea floor = area_floor(office(), area);
    for (const auto& p : draws(w, 11, area, 60)) {
      const Eigen::Vector2d at(p.x, p.y);
      if (c.room >= 0) {
        EXPECT_EQ(office().room_at(at), c.room) << c.area << " " << p.x << "," << p.y;
      }
      EXPECT_TRUE(floor.contains(at)) << c.area;
      // No hit within radius + margin at the robot's low, middle and IR heights.
      for (double h : {0.005, 0.015, 0.025}) {
        EXPECT_GE(nearest_hit(w, at, h, reach), reach - 1e-3) << c.area << " at " << p.x << "," << p.y << " h " << h;
      }
      // The outer walls (centre lines x = 0, 1.6, y = 0, 1.2; 20 mm thick) are at least 10 mm + 45 mm away.
      EXPECT_GE(std::min({p.x, 1.6 - p.x, p.y, 1.2 - p.y}), 0.010 + reach - 1e-3) << c.area;
      EXPECT_GE(p.theta, -std::numbers::pi);
      EXPECT_LT(p.theta, std::numbers::pi);
    }
  }
}

TEST(RandomFreePose, PositionsAndHeadingsSpreadOverTheArea) {
  const world::World w(office());
  const auto poses = draws(w, 3, StartArea::parse("corridor"), 300);
  double mx = 0, c = 0, s = 0;
  for (const auto& p : poses) mx += p.x, c += std::cos(p.theta), s += std::sin(p.theta);
  mx /= static_cast<double>(poses.size());
  // Uniform over x in about [0.055, 1.545]: mean 0.8, sd of the mean 0.43 / sqrt(300) = 0.025.
  EXPECT_NEAR(mx, 0.8, 0.08);
  // Uniform headings: the mean unit vector is near zero (sd of each mean 0.041).
  EXPECT_NEAR(c / 300.0, 0.0, 0.15);
  EXPECT_NEAR(s / 300.0, 0.0, 0.15);
}

TEST(RandomFreePose, TheSameSeedGivesTheSamePosesAndAnotherSeedOthers) {
  const world::World w(office());
  const StartArea any;
  const auto a = draws(w, 42, any, 20), b = draws(w, 42, any, 20), other = draws(w, 43, any, 20);
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    EXPECT_EQ(a[i].theta, b[i].theta);
    differ += std::abs(a[i].x - other[i].x) > 1e-6 || std::abs(a[i].y - other[i].y) > 1e-6;
  }
  EXPECT_EQ(differ, 20);
}

TEST(RandomFreePose, GivesUpWithAMessageWhenNothingIsFree) {
  const world::World w(office());
  FreePoseOptions o;
  o.margin = 0.5;  // no point of the office is half a metre from every wall
  o.max_draws = 50;
  Rng rng(1);
  try {
    (void)random_free_pose(w, office(), rng, StartArea::parse("room-1"), o);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no free start pose in room-1 after 50 draws"), std::string::npos) << e.what();
  }
}

// --- any office: an L-shaped floor (tests/support/l_office.hpp) ---------------------------------

const world::OfficeModel& l_office() {
  static const world::OfficeModel o = world::load_office(test::write_l_office(test::scratch("start-pose-l-office")));
  return o;
}

bool in_rect(const std::array<double, 4>& r, double x, double y) { return x >= r[0] && x <= r[2] && y >= r[1] && y <= r[3]; }

// Regression (18 of 40 starts outside an L-shaped building): start poses were drawn in the floor
// nodes' bounding box. Over the floor's triangles, 500 corridor starts all lie on the corridor's
// floor (never in a room or outside the building), are free, and split between the legs by their
// areas: H 1.5 x 0.3 = 0.45 m², V 0.3 x 1.2 = 0.36 m², shares 0.556 / 0.444 (the free-pose margin
// trims both legs alike to 0.01); binomial sd of a share at n = 500: 0.022, tolerance 3 sd.
TEST(RandomFreePoseAnyOffice, CorridorStartsOfAnLShapedCorridorCoverBothLegsByArea) {
  const world::World w(l_office());
  const world::FloorArea corridor = area_floor(l_office(), StartArea::parse("corridor"));
  EXPECT_NEAR(corridor.area(), 0.45 + 0.36, 1e-6);  // float vertices
  const FreePoseOptions o;
  const auto poses = [&] {
    Rng rng = Rng(7).derive("start");
    std::vector<robot::Pose2> out;
    for (int i = 0; i < 500; ++i) out.push_back(random_free_pose(w, l_office(), rng, StartArea::parse("corridor"), o));
    return out;
  }();
  int h = 0, v = 0;
  for (const auto& p : poses) {
    const Eigen::Vector2d at(p.x, p.y);
    EXPECT_TRUE(corridor.contains(at)) << p.x << "," << p.y;
    EXPECT_EQ(l_office().room_at(at), 0) << p.x << "," << p.y;
    EXPECT_FALSE(in_rect(test::LOffice::kOutside, p.x, p.y)) << p.x << "," << p.y;
    EXPECT_TRUE(pose_is_free(w, at, o));
    h += in_rect(test::LOffice::kLegH, p.x, p.y) && p.y < 0.3;
    v += in_rect(test::LOffice::kLegV, p.x, p.y) && p.y >= 0.3;
  }
  EXPECT_EQ(h + v, 500);
  EXPECT_NEAR(h / 500.0, 0.45 / 0.81, 0.066);
  EXPECT_NEAR(v / 500.0, 0.36 / 0.81, 0.066);
}

// Anywhere in the L office: 500 starts, every one on a floor triangle and inside the L (none in the
// bounding box's outside square, where no wall would stop the free-pose check), free, in every room
// and both corridor legs; the corridor's share is near its share of the free floor.
TEST(RandomFreePoseAnyOffice, AnywhereStartsStayInsideAnLShapedBuilding) {
  const world::World w(l_office());
  const world::FloorArea floor = area_floor(l_office(), StartArea{});
  // Corridor 0.81 m² + rooms 0.27 + 0.135 + 0.135 + 0.16875 + 0.16875.
  EXPECT_NEAR(floor.area(), 0.81 + 0.27 + 0.135 + 0.135 + 2 * 0.16875, 1e-6);
  Rng rng = Rng(8).derive("start");
  std::array<int, 6> per_room{};  // index 0: corridor
  for (int i = 0; i < 500; ++i) {
    const robot::Pose2 p = random_free_pose(w, l_office(), rng, StartArea{});
    const Eigen::Vector2d at(p.x, p.y);
    ASSERT_TRUE(floor.contains(at)) << p.x << "," << p.y;
    EXPECT_FALSE(in_rect(test::LOffice::kOutside, p.x, p.y)) << p.x << "," << p.y;
    EXPECT_TRUE(pose_is_free(w, at));
    ++per_room.at(static_cast<std::size_t>(l_office().room_at(at)));
  }
  for (int r = 0; r <= test::LOffice::kRooms; ++r) EXPECT_GT(per_room[static_cast<std::size_t>(r)], 10) << "room " << r;
  // Free floor: centres 55 mm (radius + margin + half a wall) from every wall centre line, so each
  // rectangle shrinks by 0.11 m on both axes: corridor 1.39 x 0.19 + 0.19 x 1.2 = 0.492 m², rooms
  // 0.49 x 0.34 + 2 x 0.19 x 0.34 + 2 x 0.34 x 0.265 = 0.477 m²; the corridor's share 0.508
  // (doorways add a little to both), tolerance 3 binomial sd (0.067).
  EXPECT_NEAR(per_room[0] / 500.0, 0.508, 0.067);
}

// Room starts lie on that room's floor: room 3, whose door is in a north-south wall.
TEST(RandomFreePoseAnyOffice, RoomStartsLieOnTheirRoomsFloor) {
  const world::World w(l_office());
  Rng rng = Rng(9).derive("start");
  for (int room = 1; room <= test::LOffice::kRooms; ++room) {
    for (int i = 0; i < 40; ++i) {
      const robot::Pose2 p = random_free_pose(w, l_office(), rng, StartArea{StartArea::Kind::Room, room});
      EXPECT_EQ(l_office().room_at({p.x, p.y}), room) << p.x << "," << p.y;
    }
  }
  try {
    (void)area_floor(l_office(), StartArea::parse("room-9"));
    FAIL() << "room 9 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "start area: the office has no room 9");
  }
}

}  // namespace
}  // namespace officebot::sim
