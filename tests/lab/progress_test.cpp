// ProgressLines (engine/core): progress as plain lines, for logs.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "officebot/core/progress.hpp"

namespace officebot {
namespace {

// What `write` printed through a ProgressLines on a temporary file (stderr redirected to a file).
template <class F>
std::string printed(F write) {
  std::FILE* f = std::tmpfile();
  EXPECT_NE(f, nullptr);
  write(f);
  std::rewind(f);
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f) != nullptr) out += buf;
  std::fclose(f);
  return out;
}

std::size_t count_lines(const std::string& s) {
  std::size_t n = 0;
  for (const char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

TEST(ProgressLines, TheLineSaysDoneOfTotalTheRatesAndTheTimeLeft) {
  const ProgressLines p(60, "trials", 10.0, stderr);
  // 36 of 60 in 90 s, all run here: 0.4 trials/s, 1.2e6 steps in 90 s, 24 more at 2.5 s each.
  EXPECT_EQ(p.line(36, 36, 1.2e6, 90), "progress: 36/60 trials (60 %), 0.4 trials/s, 1.33e+04 steps/s, ETA 1:00");
  // 30 of them kept from before: the rate is of the 6 run in 90 s, 15 s each, 24 to go.
  EXPECT_EQ(p.line(36, 6, -1, 90), "progress: 36/60 trials (60 %), 0.0667 trials/s, ETA 6:00");
  EXPECT_EQ(p.line(60, 60, -1, 150), "progress: 60/60 trials (100 %), 0.4 trials/s, ETA 0:00");
  EXPECT_EQ(p.line(0, 0, -1, 0), "progress: 0/60 trials (0 %), 0 trials/s, ETA --:--");
  // Counting steps, the unit's own rate is the steps/s (no second steps/s).
  EXPECT_EQ(ProgressLines(12000, "steps").line(2400, 2400, -1, 3), "progress: 2400/12000 steps (20 %), 800 steps/s, ETA 0:12");
}

TEST(ProgressLines, EveryUpdateThatMovesAtIntervalZeroAndOnlyTheEndOtherwise) {
  const std::string every = printed([](std::FILE* f) {
    ProgressLines p(5, "frames", 0.0, f);
    for (std::size_t i = 1; i <= 5; ++i) {
      EXPECT_TRUE(p.update(i, i));
      EXPECT_FALSE(p.update(i, i));  // nothing moved
    }
    EXPECT_FALSE(p.update(5, 5));
  });
  EXPECT_EQ(count_lines(every), 5u) << every;
  EXPECT_EQ(every.find("progress: 1/5 frames (20 %), "), 0u) << every;
  EXPECT_EQ(every.find('\r'), std::string::npos);
  // A long interval: the end's line only, once.
  const std::string end = printed([](std::FILE* f) {
    ProgressLines p(5, "frames", 1000.0, f);
    for (std::size_t i = 1; i <= 5; ++i) p.update(i, i);
    EXPECT_FALSE(p.update(5, 5));
  });
  EXPECT_EQ(count_lines(end), 1u) << end;
  EXPECT_EQ(end.find("progress: 5/5 frames (100 %), "), 0u) << end;
  EXPECT_NE(end.find(", ETA 0:00\n"), std::string::npos) << end;
  // Work that ends early (an episode done before its cap) says where it ended.
  const std::string early = printed([](std::FILE* f) {
    ProgressLines p(12000, "steps", 1000.0, f);
    for (std::size_t i = 1; i <= 4543; ++i) p.update(i, i, -1, i == 4543);
  });
  EXPECT_EQ(count_lines(early), 1u) << early;
  EXPECT_EQ(early.find("progress: 4543/12000 steps (37 %), "), 0u) << early;
  EXPECT_EQ(printed([](std::FILE* f) { EXPECT_FALSE(ProgressLines(0, "frames", 0.0, f).update(0, 0)); }), "");
}

}  // namespace
}  // namespace officebot
