// Tests engine/sim/src/reflex.cpp: the left wall follower's reflexes.
#include <gtest/gtest.h>

#include "officebot/sim/reflex.hpp"

namespace officebot::sim {
namespace {

TEST(WallFollower, AtTheTargetDistanceDrivesStraight) {
  Senses s;
  s.ir = {300, 120, 0, 0, 0, 0, 0, 0};
  const Command c = follow_left_wall(s);
  EXPECT_DOUBLE_EQ(c.left, 8.0);
  EXPECT_DOUBLE_EQ(c.right, 8.0);
}

TEST(WallFollower, TooCloseSteersRightTooFarSteersLeft) {
  Senses s;
  s.ir = {450, 0, 0, 0, 0, 0, 0, 0};  // e = +0.5
  Command c = follow_left_wall(s);
  EXPECT_DOUBLE_EQ(c.left, 8.0 * 1.3);
  EXPECT_DOUBLE_EQ(c.right, 8.0 * 0.7);
  s.ir = {150, 0, 0, 0, 0, 0, 0, 0};  // e = -0.5
  c = follow_left_wall(s);
  EXPECT_DOUBLE_EQ(c.left, 8.0 * 0.7);
  EXPECT_DOUBLE_EQ(c.right, 8.0 * 1.3);
}

TEST(WallFollower, BlockedAheadTurnsRightNoWallArcsLeft) {
  Senses s;
  s.ir = {300, 0, 400, 0, 0, 0, 0, 0};
  Command c = follow_left_wall(s);
  EXPECT_DOUBLE_EQ(c.left, 8.0);
  EXPECT_DOUBLE_EQ(c.right, -8.0);
  s.ir = {};
  c = follow_left_wall(s);
  EXPECT_DOUBLE_EQ(c.left, 0.45 * 8.0);
  EXPECT_DOUBLE_EQ(c.right, 8.0);
}

}  // namespace
}  // namespace officebot::sim
