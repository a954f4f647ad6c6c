// Golden images (Magnum style: max and mean per-pixel difference thresholds) of a camera frame
// and of a top-down figure, both of the built-in office.
//
// To regenerate after an intended change of the rendering, run
//   OFFICEBOT_REGENERATE_GOLDEN=1 ./officebot_render_test --gtest_filter='Golden*'
// from the build's tests/render folder: the PNGs under tests/data/golden/ are rewritten (and
// the tests skip); look at them before committing. On a mismatch the actual image and a diff
// are written to scratch/golden-*/ beside the test binary.
#include <gtest/gtest.h>

#include <cstdlib>

#include "officebot/render/camera.hpp"
#include "officebot/render/lighting.hpp"
#include "officebot/render/png.hpp"
#include "officebot/render/top_down.hpp"
#include "render/render_support.hpp"

namespace officebot::render {
namespace {

struct Difference {
  int max = 0;        // largest channel difference of any pixel, 0..255
  double mean = 0;    // mean over pixels of the largest channel difference
};

Difference compare(const Image& a, const Image& b, Image* diff) {
  Difference d;
  if (diff) *diff = Image(a.width, a.height);
  double sum = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const auto *p = a.at(x, y), *q = b.at(x, y);
      const int e = std::max({std::abs(p[0] - q[0]), std::abs(p[1] - q[1]), std::abs(p[2] - q[2])});
      d.max = std::max(d.max, e);
      sum += e;
      if (diff) {
        auto* r = diff->at(x, y);
        r[0] = r[1] = r[2] = static_cast<std::uint8_t>(std::min(255, e * 8));
      }
    }
  d.mean = sum / (a.width * a.height);
  return d;
}

// Compares with tests/data/golden/<name>.png, or rewrites it when OFFICEBOT_REGENERATE_GOLDEN is set.
void expect_golden(const Image& actual, const std::string& name, int max_threshold, double mean_threshold) {
  const std::filesystem::path golden = std::filesystem::path(OFFICEBOT_GOLDEN_DIR) / (name + ".png");
  if (const char* regenerate = std::getenv("OFFICEBOT_REGENERATE_GOLDEN"); regenerate && *regenerate) {
    write_png(actual, golden);
    GTEST_SKIP() << "regenerated " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " missing: regenerate it (see golden_test.cpp)";
  const Image expected = read_png(golden);
  ASSERT_EQ(expected.width, actual.width);
  ASSERT_EQ(expected.height, actual.height);
  Image diff;
  const Difference d = compare(actual, expected, &diff);
  if (d.max > max_threshold || d.mean > mean_threshold) {
    const auto dir = test::scratch("golden-" + name);
    write_png(actual, dir / "actual.png");
    write_png(diff, dir / "difference.png");
    ADD_FAILURE() << name << ": max difference " << d.max << " (threshold " << max_threshold << "), mean "
                  << d.mean << " (threshold " << mean_threshold << "); actual and difference in " << dir;
  }
  ::testing::Test::RecordProperty(name + "_max", d.max);
}

// From the corridor's west part looking east, slightly north: door 1 (red) near on the left,
// door 3 (blue) behind on the right is out of view, doors 2 and 4 further down; door 4 closed.
TEST(Golden, CameraFrameInTheCorridor) {
  OsmesaCamera camera(test::builtin_office());
  world::SceneState scene = camera.renderer().start_state();
  for (std::size_t i = 0; i < test::builtin_office().doors.size(); ++i)
    if (test::builtin_office().doors[i].room == 4) scene.door_open[i] = false;
  const double heading = 8.0 * M_PI / 180.0;
  const Eigen::Isometry3d pose = test::camera_pose({0.35, 0.58, 0.03}, {std::cos(heading), std::sin(heading)});
  const Image frame = camera.capture(scene, pose, {});
  // llvmpipe renders the same bytes run after run; the thresholds leave room for another Mesa
  // or LLVM moving an edge pixel.
  expect_golden(frame, "camera-corridor", 32, 0.25);
}

// Each lighting preset's frame of the same view (docs/rendering.md shows them): golden images of
// their own, so that a change of any preset's look is seen. The default's is camera-corridor above.
TEST(Golden, CameraFrameInTheCorridorUnderEveryPreset) {
  const double heading = 8.0 * M_PI / 180.0;
  const Eigen::Isometry3d pose = test::camera_pose({0.35, 0.58, 0.03}, {std::cos(heading), std::sin(heading)});
  for (const std::string& name : lighting_preset_names()) {
    if (name == "default") continue;
    OsmesaCamera camera(test::builtin_office(), lighting_preset(name));
    world::SceneState scene = camera.renderer().start_state();
    for (std::size_t i = 0; i < test::builtin_office().doors.size(); ++i)
      if (test::builtin_office().doors[i].room == 4) scene.door_open[i] = false;
    expect_golden(camera.capture(scene, pose, {}), "camera-corridor-" + name, 32, 0.25);
  }
}

// The top-down figure with one trajectory, its markers, labels and legend.
TEST(Golden, TopDownFigure) {
  TopDownFigure figure(test::builtin_office());
  Trajectory t;
  t.label = "room 2 -> room 1";
  t.colour = {0.80f, 0.10f, 0.45f};
  t.points = {{1.20, 0.98}, {1.05, 0.85}, {1.05, 0.62}, {0.80, 0.58}, {0.55, 0.62}, {0.55, 0.85}, {0.40, 0.98}};
  expect_golden(figure.render({t}, "golden figure"), "top-down", 64, 0.3);
}

}  // namespace
}  // namespace officebot::render
