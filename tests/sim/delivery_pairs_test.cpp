// Integration (label "long"): every ordered pair of the four rooms delivered from the corridor
// start, for two noise seeds each. Each case asserts success, the module sequence and the cap.
#include <gtest/gtest.h>

#include <cstdio>
#include <tuple>
#include <vector>

#include "delivery_support.hpp"

namespace officebot::sim {
namespace {

constexpr long kCap = 12000;

class AllPairs : public ::testing::TestWithParam<std::tuple<int, int, int>> {};

TEST_P(AllPairs, DeliversFromTheCorridor) {
  const auto [from, to, seed] = GetParam();
  const test::Run run = test::deliver(from, to, static_cast<std::uint64_t>(seed), kCap);
  const DeliveryResult& r = run.result;
  std::printf("pair %d->%d seed %d: %s, %ld steps, object %.3f m from the place\n", from, to, seed,
              r.success ? "success" : "FAILURE", r.steps, r.object_distance);
  EXPECT_TRUE(r.success) << r.outcome;
  EXPECT_LT(r.steps, kCap);
  std::vector<std::string> seq;
  for (const auto& m : r.modules) seq.push_back(m.label);
  const std::string f = std::to_string(from), t = std::to_string(to);
  EXPECT_EQ(seq, (std::vector<std::string>{"go-to-room " + f, "find-objects fetch " + f, "go-to-room " + t,
                                           "find-objects deliver " + t}));
  EXPECT_LE(r.object_distance, r.place_radius);
}

// From inside a room that is neither the departure nor the destination (start poses room-k,
// facing the room's door wall): the robot first finds its own room's door by colour and leaves by
// it. (Not every such start succeeds: experiments/paper/table2.yaml measures the rate.)
TEST(RoomStarts, DeliversFromInsideAnotherRoom) {
  for (const auto& [from, to, start] : {std::tuple<int, int, const char*>{1, 2, "room-3"}, {3, 1, "room-4"}, {4, 1, "room-2"}}) {
    const test::Run run = test::deliver(from, to, 1, kCap, start);
    std::printf("pair %d->%d from %s: %s, %ld steps\n", from, to, start, run.result.success ? "success" : "FAILURE",
                run.result.steps);
    EXPECT_TRUE(run.result.success) << start << ": " << run.result.outcome;
    EXPECT_LE(run.result.object_distance, run.result.place_radius) << start;
  }
}

std::vector<std::tuple<int, int, int>> pairs() {
  std::vector<std::tuple<int, int, int>> out;
  for (int from = 1; from <= 4; ++from) {
    for (int to = 1; to <= 4; ++to) {
      if (from == to) continue;
      for (int seed : {1, 2}) out.emplace_back(from, to, seed);
    }
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Rooms, AllPairs, ::testing::ValuesIn(pairs()),
                         [](const ::testing::TestParamInfo<std::tuple<int, int, int>>& param) {
                           return "from" + std::to_string(std::get<0>(param.param)) + "to" +
                                  std::to_string(std::get<1>(param.param)) + "seed" +
                                  std::to_string(std::get<2>(param.param));
                         });

}  // namespace
}  // namespace officebot::sim
