// Tests app/cmd_frames.cpp and app/cmd_perceive.cpp: `officebot frames` and `officebot perceive`
// run as a user would.
#include <gtest/gtest.h>

#include <sstream>

#include <cstdio>
#include <map>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "officebot/render/png.hpp"
#include "support/paths.hpp"

namespace officebot::app {
namespace {

int officebot(const std::string& args, std::string* output = nullptr) {
  const std::string cmd = std::string(OFFICEBOT_BIN) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return -1;
  char buf[4096];
  std::string out;
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  if (output != nullptr) *output = out;
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Every file under `dir`, relative path -> bytes.
std::map<std::string, std::string> tree(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[std::filesystem::relative(e.path(), dir).string()] = test::read_file(e.path());
  return files;
}

constexpr const char* kArgs = " --count 30 --seed 4 --effects clean noisy:gaussian_sigma=6,shot_gain=1 --out ";

TEST(FramesCli, TheSameSeedWritesTheSameBytes) {
  const auto a = test::scratch("frames_a"), b = test::scratch("frames_b"), c = test::scratch("frames_c");
  std::string out;
  ASSERT_EQ(officebot(std::string("frames") + kArgs + a.string(), &out), 0);
  // Progress on stderr for a long dataset's log: every 10 s (this one is shorter) and at the end.
  EXPECT_NE(out.find("progress: 30/30 frames (100 %), "), std::string::npos) << out;
  EXPECT_EQ(out.find("progress: 1/30"), std::string::npos) << out;
  std::string quiet;
  ASSERT_EQ(officebot("frames --count 3 --seed 4 -q --out " + test::scratch("frames_quiet").string(), &quiet), 0);
  EXPECT_EQ(quiet.find("progress: "), std::string::npos) << quiet;
  ASSERT_EQ(officebot(std::string("frames") + kArgs + b.string()), 0);
  const auto ta = tree(a), tb = tree(b);
  // 30 frames: 2 levels of images, labels, depth, and annotations.json.
  EXPECT_EQ(ta.size(), 30u * 4 + 1);
  EXPECT_TRUE(ta == tb);
  ASSERT_EQ(officebot("frames --count 30 --seed 5 --effects clean noisy:gaussian_sigma=6,shot_gain=1 --out " + c.string()), 0);
  EXPECT_NE(tree(c).at("annotations.json"), ta.at("annotations.json"));
  int w = 0, h = 0;
  (void)render::read_png16(a / "depth/000007.png", w, h);
  EXPECT_EQ(w, 160);
  EXPECT_EQ(h, 120);
}

TEST(FramesCli, BadArgumentsExitTwoAndWriteNothing) {
  const auto dir = test::scratch("frames_bad");
  std::string out;
  EXPECT_EQ(officebot("frames --poses spiral --out " + (dir / "x").string(), &out), 2);
  EXPECT_NE(out.find("expected random, grid or trajectory:TRACE.csv"), std::string::npos) << out;
  EXPECT_EQ(officebot("frames --effects low:gausian_sigma=2 --out " + (dir / "x").string(), &out), 2);
  EXPECT_NE(out.find("unknown key 'gausian_sigma'"), std::string::npos) << out;
  EXPECT_EQ(officebot("frames --poses trajectory:" + (dir / "none.csv").string() + " --out " + (dir / "x").string(), &out), 2);
  EXPECT_EQ(officebot("frames --lighting sunny --out " + (dir / "x").string(), &out), 2);
  EXPECT_NE(out.find("--lighting: unknown lighting preset 'sunny' (expected one of default, flat"), std::string::npos) << out;
  EXPECT_EQ(officebot("frames --background 2,0,0 --out " + (dir / "x").string(), &out), 2);
  EXPECT_NE(out.find("channels in [0, 1]"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "x"));
  EXPECT_EQ(officebot("perceive " + dir.string(), &out), 1);
  EXPECT_NE(out.find("annotations.json: cannot read"), std::string::npos) << out;
}

// perceive: perception.json's counts add up to the dataset's annotations (every required door
// is a true positive or a miss), the ratios are the counts' ratios, and the figures exist.
TEST(FramesCli, PerceiveWritesPerceptionJsonThatAddsUp) {
  const auto dir = test::scratch("perceive");
  ASSERT_EQ(officebot(std::string("frames") + kArgs + dir.string()), 0);
  std::string out;
  ASSERT_EQ(officebot("perceive " + dir.string(), &out), 0) << out;
  const auto annotations = nlohmann::json::parse(test::read_file(dir / "annotations.json"));
  const auto result = nlohmann::json::parse(test::read_file(dir / "perception.json"));
  EXPECT_EQ(result.at("images").get<int>(), 60);
  const double min_pixels = 0.002 * 160 * 120;
  std::map<std::string, std::map<int, int>> required;  // level -> category -> doors
  std::map<int, std::string> level_of;
  for (const auto& im : annotations.at("images")) level_of[im.at("id").get<int>()] = im.at("level").get<std::string>();
  int total = 0;
  for (const auto& a : annotations.at("annotations"))
    if (a.at("pixels").get<int>() >= min_pixels) {
      ++required[level_of.at(a.at("image_id").get<int>())][a.at("category_id").get<int>()];
      ++total;
    }
  ASSERT_GT(total, 10);
  ASSERT_EQ(result.at("levels").size(), 2u);
  for (const auto& level : result.at("levels")) {
    const std::string name = level.at("name").get<std::string>();
    for (const auto& c : level.at("categories")) {
      const long tp = c.at("tp").get<long>(), fp = c.at("fp").get<long>(), fn = c.at("fn").get<long>();
      EXPECT_EQ(tp + fn, required[name][c.at("id").get<int>()]) << name << " " << c.at("name");
      if (tp + fp > 0) {
        EXPECT_NEAR(c.at("precision").get<double>(), static_cast<double>(tp) / (tp + fp), 1e-6);
      }
      if (tp + fn > 0) {
        EXPECT_NEAR(c.at("recall").get<double>(), static_cast<double>(tp) / (tp + fn), 1e-6);
      }
    }
    // The builtin detector on clean frames of the built-in office finds nearly every door.
    if (name == "clean") {
      EXPECT_GE(level.at("open_doors").at("recall").get<double>(), 0.9);
    }
  }
  for (const char* f : {"figures/pr_by_distance.png", "figures/error_vs_noise.png", "figures/recall_by_viewing_angle.png"})
    EXPECT_GT(render::read_png(dir / f).width, 800) << f;
  EXPECT_NE(test::read_file(dir / "perception.md").find("Closed-door detection rate"), std::string::npos);
  // detections.jsonl: a "missed" row per false negative of perception.json, all levels together.
  long fn = 0, missed_rows = 0;
  for (const auto& level : result.at("levels"))
    for (const auto& c : level.at("categories")) fn += c.at("fn").get<long>();
  std::istringstream rows(test::read_file(dir / "detections.jsonl"));
  for (std::string line; std::getline(rows, line);) missed_rows += nlohmann::json::parse(line).at("row") == "missed";
  EXPECT_EQ(missed_rows, fn);
  EXPECT_GT(render::read_png(dir / "figures/worst_frames.png").width, 0);
}

}  // namespace
}  // namespace officebot::app
