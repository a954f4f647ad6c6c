// The golden state hash (issue "Reliability"): for fixed seeds, the SHA-256 of the trace.csv of
// reference episodes is fixed here. The trace holds every step's true pose, odometry, sensors,
// propositions, module and behaviour, so any change to physics, rendering, perception, the
// networks or the planner that alters a single decision or a printed digit changes the hash.
// When a change is deliberate, run the test, read the new hash from its message, and update it
// here in the same commit, saying why.
#include <gtest/gtest.h>

#include <algorithm>

#include "delivery_support.hpp"
#include "officebot/lab/files.hpp"

namespace officebot::sim {
namespace {

TEST(GoldenTrace, ADeliveryHasItsRecordedHash) {
  const test::Run run = test::deliver(2, 1, 1, 1500);
  EXPECT_EQ(std::count(run.trace.begin(), run.trace.end(), '\n'), 1501);
  EXPECT_EQ(lab::sha256_hex(run.trace),
            "bcd1ce7abebbf6b6971033f45df0cf61e8de907b93d516aa7c0bb8ea682e04e2")
      << "the 1,500-step trace of delivery 2 -> 1, seed 1 changed";
}

TEST(GoldenTrace, AFromARoomDeliveryHasItsRecordedHash) {
  const test::Run run = test::deliver(3, 1, 9, 1500, "room-4");
  EXPECT_EQ(lab::sha256_hex(run.trace),
            "57372a6824c9344b597057ab4a94ee4b680272581f59fdbdf4285001576fc85d")
      << "the 1,500-step trace of delivery 3 -> 1 from room 4, seed 9 changed";
}

}  // namespace
}  // namespace officebot::sim
