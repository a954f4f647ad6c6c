// Tests engine/sim/src/start_pose.cpp: random free start poses in the shipped office lie in their
// area, keep radius + margin from everything a ray can hit, and depend only on the generator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "officebot/sim/start_pose.hpp"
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

TEST(StartArea, RectanglesAreTheRoomRegionsAndTheCorridorFloor) {
  const auto room2 = area_rectangles(office(), StartArea::parse("room-2"));
  ASSERT_EQ(room2.size(), 1u);
  EXPECT_NEAR(room2[0].min().x(), 0.8, 1e-9);
  EXPECT_NEAR(room2[0].max().y(), 1.2, 1e-9);
  const auto corridor = area_rectangles(office(), StartArea::parse("corridor"));
  ASSERT_EQ(corridor.size(), 1u);
  // The corridor lies between y = 0.45 and 0.75 (docs/office.md), across the whole office.
  EXPECT_NEAR(corridor[0].min().y(), 0.45, 0.02);
  EXPECT_NEAR(corridor[0].max().y(), 0.75, 0.02);
  EXPECT_NEAR(corridor[0].sizes().x(), 1.6, 0.03);
  EXPECT_EQ(area_rectangles(office(), StartArea{}).size(), 5u);
  EXPECT_THROW((void)area_rectangles(office(), StartArea::parse("room-9")), std::invalid_argument);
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
    const auto rects = area_rectangles(office(), area);
    for (const auto& p : draws(w, 11, area, 60)) {
      const Eigen::Vector2d at(p.x, p.y);
      if (c.room >= 0) {
        EXPECT_EQ(office().room_at(at), c.room) << c.area << " " << p.x << "," << p.y;
      }
      EXPECT_TRUE(std::any_of(rects.begin(), rects.end(), [&](const auto& r) { return r.contains(at); })) << c.area;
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

}  // namespace
}  // namespace officebot::sim
