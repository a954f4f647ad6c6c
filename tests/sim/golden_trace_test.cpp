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
            "7c750e7e1e1ad228e13017b265ab516f415e430d26bf09bf61fc1eccd74badcf")
      << "the 1,500-step trace of delivery 2 -> 1, seed 1 changed";
}

TEST(GoldenTrace, AFromARoomDeliveryHasItsRecordedHash) {
  const test::Run run = test::deliver(3, 1, 9, 1500, "room-4");
  EXPECT_EQ(lab::sha256_hex(run.trace),
            "90624695cb2e67e07dfa6809c2e7c625938a898b682bd8334ced3ed2f5958acf")
      << "the 1,500-step trace of delivery 3 -> 1 from room 4, seed 9 changed";
}

}  // namespace
}  // namespace officebot::sim
