// ProgressLines (engine/core): a line per tenth of the work, for logs.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "officebot/core/progress.hpp"

namespace officebot {
namespace {

// What `write` printed through a ProgressLines on a temporary file.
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

TEST(ProgressLines, ALinePerTenthOfTheWork) {
  // 25 units one by one: the tenths fall at 3, 5, 8, 10, 13, 15, 18, 20, 23, 25.
  const std::string out = printed([](std::FILE* f) {
    ProgressLines p(25, "frames", f);
    for (std::size_t i = 1; i <= 25; ++i) p.update(i, i);
  });
  EXPECT_EQ(count_lines(out), 10u) << out;
  EXPECT_EQ(out.find("progress: 3 of 25 frames (12 %), "), 0u) << out;
  EXPECT_NE(out.find("progress: 13 of 25 frames (52 %), "), std::string::npos) << out;
  EXPECT_NE(out.find("progress: 25 of 25 frames (100 %), "), std::string::npos) << out;
  EXPECT_NE(out.find("about 0 s left\n"), std::string::npos) << out;
  EXPECT_EQ(out.find('\r'), std::string::npos);
}

TEST(ProgressLines, UnitsDoneTogetherShareALineAndKeptOnesPrintNothing) {
  const std::string out = printed([](std::FILE* f) {
    ProgressLines p(100, "trials", f);
    EXPECT_FALSE(p.update(40, 0));   // 40 kept from before: nothing ran yet, no line
    EXPECT_FALSE(p.update(45, 5));   // no new tenth
    EXPECT_TRUE(p.update(50, 10));   // the fifth
    EXPECT_TRUE(p.update(100, 60));  // the last five tenths at once: one line
    EXPECT_FALSE(p.update(100, 60));
  });
  EXPECT_EQ(count_lines(out), 2u) << out;
  EXPECT_EQ(out.find("progress: 50 of 100 trials (50 %), "), 0u) << out;
  EXPECT_NE(out.find("progress: 100 of 100 trials (100 %), "), std::string::npos) << out;
  EXPECT_EQ(printed([](std::FILE* f) { EXPECT_FALSE(ProgressLines(0, "frames", f).update(0, 0)); }), "");
}

}  // namespace
}  // namespace officebot
