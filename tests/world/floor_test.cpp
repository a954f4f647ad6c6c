// Tests engine/world/src/floor.cpp: the floor as triangles. Draws are uniform over the triangles
// (an L's legs by their areas), contains() follows the triangles, not their bounding box, the run
// across a corridor leg is its width, and a route between the legs turns the corner on the floor.
#include <gtest/gtest.h>

#include <cmath>

#include "officebot/world/floor.hpp"
#include "support/l_office.hpp"
#include "support/paths.hpp"

namespace officebot::world {
namespace {

const OfficeModel& l_office() {
  static const OfficeModel o = load_office(test::write_l_office(test::scratch("floor-l-office")));
  return o;
}

TEST(FloorArea, TheLShapedCorridorIsItsTwoLegs) {
  const FloorArea corridor = FloorArea::corridor(l_office());
  EXPECT_EQ(corridor.triangles(), 4u);
  EXPECT_NEAR(corridor.area(), 0.45 + 0.36, 1e-6);
  EXPECT_NEAR(corridor.bounds().min().x(), 0.0, 1e-6);
  EXPECT_NEAR(corridor.bounds().max().x(), 1.5, 1e-6);
  EXPECT_NEAR(corridor.bounds().max().y(), 1.5, 1e-6);
  EXPECT_TRUE(corridor.contains({1.4, 0.1}));    // east end of H
  EXPECT_TRUE(corridor.contains({0.1, 1.4}));    // north end of V
  EXPECT_TRUE(corridor.contains({0.3, 0.3}));    // the inner corner, on an edge
  EXPECT_FALSE(corridor.contains({0.6, 0.5}));   // room 1, inside the corridor's bounding box
  EXPECT_FALSE(corridor.contains({1.2, 1.2}));   // outside the building, inside the box
  EXPECT_FALSE(corridor.contains({-0.01, 0.1}));
  // The whole floor: corridor and five rooms; the bounding box's north-east square is not floor.
  const FloorArea whole = FloorArea::whole(l_office());
  EXPECT_NEAR(whole.area(), 0.81 + 0.27 + 0.135 + 0.135 + 2 * 0.16875, 1e-6);
  EXPECT_FALSE(whole.contains({1.1, 1.1}));
  EXPECT_THROW((void)FloorArea::room(l_office(), 9), std::invalid_argument);
}

// 20,000 draws: every one on the floor; the H leg gets 0.45 / 0.81 of them (binomial sd 0.0035,
// tolerance 4 sd); within H the mean x is 0.75 (uniform on [0, 1.5]: sd of the mean 0.003 x 3).
TEST(FloorArea, DrawsAreUniformOverTheTriangles) {
  const FloorArea corridor = FloorArea::corridor(l_office());
  Rng rng(3);
  int in_h = 0;
  double sum_x = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector2d p = corridor.sample(rng);
    ASSERT_TRUE(corridor.contains(p)) << p.transpose();
    if (p.y() < 0.3) ++in_h, sum_x += p.x();
  }
  EXPECT_NEAR(in_h / 20000.0, 0.45 / 0.81, 0.014);
  EXPECT_NEAR(sum_x / in_h, 0.75, 0.02);
  // Deterministic: the same stream, the same points.
  Rng a(9), b(9);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(corridor.sample(a), corridor.sample(b));
}

TEST(FloorArea, RunsAcrossALegAreItsWidth) {
  const FloorArea corridor = FloorArea::corridor(l_office());
  const auto across_h = corridor.span({1.0, 0.15}, 1);
  EXPECT_NEAR(across_h.first, 0.0, 2e-4);
  EXPECT_NEAR(across_h.second, 0.3, 2e-4);
  const auto along_h = corridor.span({1.0, 0.15}, 0);
  EXPECT_NEAR(along_h.first, 0.0, 2e-4);
  EXPECT_NEAR(along_h.second, 1.5, 2e-4);
  const auto across_v = corridor.span({0.15, 1.0}, 0);
  EXPECT_NEAR(across_v.second - across_v.first, 0.3, 4e-4);
  // The point of the floor nearest to one in room 1 is on H's north edge.
  EXPECT_NEAR((corridor.nearest({0.6, 0.5}) - Eigen::Vector2d(0.6, 0.3)).norm(), 0.0, 1e-6);  // float vertices
}

// From the east end of H to the north end of V: not straight (it would cross room 1 and the outside),
// but round the corner, every leg on the floor, and no longer than twice the Manhattan distance.
TEST(FloorArea, RoutesTurnTheCornerOnTheFloor) {
  const FloorArea corridor = FloorArea::corridor(l_office());
  const Eigen::Vector2d a(1.4, 0.15), b(0.15, 1.4);
  EXPECT_FALSE(corridor.holds_segment(a, b));
  const auto path = corridor.route(a, b);
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path.front(), a);
  EXPECT_EQ(path.back(), b);
  double length = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_TRUE(corridor.holds_segment(path[i - 1], path[i])) << path[i - 1].transpose() << " -> " << path[i].transpose();
    length += (path[i] - path[i - 1]).norm();
  }
  EXPECT_GT(length, (b - a).norm());
  EXPECT_LT(length, 2 * ((b - a).cwiseAbs().sum()));
  // Along one leg the route is the straight segment.
  EXPECT_EQ(corridor.route({0.1, 0.1}, {1.4, 0.2}).size(), 2u);
}

}  // namespace
}  // namespace officebot::world
