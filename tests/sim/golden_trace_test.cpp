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
            "ca3dd30464b33c92f4ab6152ffe8e7d7b0c796616b0cdbca1250fa687b312b64")
      << "the 1,500-step trace of delivery 2 -> 1, seed 1 changed";
}

TEST(GoldenTrace, AFromARoomDeliveryHasItsRecordedHash) {
  const test::Run run = test::deliver(3, 1, 9, 1500, "room-4");
  EXPECT_EQ(lab::sha256_hex(run.trace),
            "b19eda760cf0e4baedd4132524478e2ccdb1c12f5c572e3f30e95997889792ce")
      << "the 1,500-step trace of delivery 3 -> 1 from room 4, seed 9 changed";
}

}  // namespace
}  // namespace officebot::sim
