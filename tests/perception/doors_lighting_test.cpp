// Tests engine/perception/src/doors.cpp (issue 18, item 2) on small datasets of officebot frames
// under other light, scored by engine/perception/eval: the detector holds where today's failed.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "officebot/perception/doors.hpp"
#include "officebot/perception/eval.hpp"
#include "officebot/render/dataset.hpp"
#include "officebot/render/lighting.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/world/office.hpp"
#include "support/paths.hpp"

namespace officebot::perception {
namespace {

namespace ev = eval;

// 200 random poses (seed 3: not the seed the thresholds were swept on), doors closed with
// probability 0.25, under `preset` and `background`, scored with the builtin detector built with
// `geometry` (the scene's, from the files; or none).
ev::LevelResult score(const std::string& preset, const std::string& background, bool with_geometry) {
  const world::OfficeModel office = world::load_office(test::asset("office/office.yaml"));
  const robot::RobotModel khepera = robot::load_robot(test::asset("robots/khepera2.yaml"));
  render::PoseSpec poses;
  poses.count = 200;
  poses.seed = 3;
  render::DatasetSpec spec;
  spec.out = test::scratch("doors-lighting-" + preset + "-" + (background.empty() ? "own" : background));
  spec.office_file = "office.yaml";
  spec.intrinsics = khepera.camera;
  spec.camera_mount = khepera.camera_mount;
  spec.seed = 3;
  spec.lighting = render::choose_lighting(office, preset, background);
  (void)render::write_dataset(office, render::make_poses(office, poses), spec);
  const ev::Dataset ds = ev::load_dataset(spec.out);
  const DoorGeometry geometry = with_geometry ? door_geometry(office, khepera) : DoorGeometry{};
  auto detector = std::make_shared<const DoorDetector>(ds.detector_office(), ds.camera.intrinsics, DetectorConfig{}, geometry);
  const ev::Evaluation e = ev::evaluate_dataset(ds, ev::builtin_detector(detector, ds.camera), {}, "builtin");
  return e.levels.at(0);
}

// Under a headlight with a black sky (today's detector: closed precision 0.076, recall 0.53 and
// open recall 0.83 on 1,000 frames) every class holds the targets on 200 other frames:
// open doors precision >= 0.99 and recall >= 0.97, closed doors precision >= 0.97 and recall >= 0.95
// (measured: all 1.000), the median bearing error of uncut open doors under 1.5 degrees.
TEST(DoorsLighting, AHeadlightWithABlackSkyKeepsEveryClass) {
  const ev::LevelResult l = score("headlight", "black", true);
  ASSERT_GT(l.closed_doors.all.tp + l.closed_doors.all.fn, 15);  // closed doors to find
  EXPECT_GE(l.open_doors.all.precision(), 0.99);
  EXPECT_GE(l.open_doors.all.recall(), 0.97);
  EXPECT_GE(l.closed_doors.all.precision(), 0.97);
  EXPECT_GE(l.closed_doors.all.recall(), 0.95);
  EXPECT_LE(l.open_doors.bearing_whole.median_abs * 180.0 / 3.141592653589793, 1.5);
}

// Without the scene's geometry (camera height unknown) the closed-door test has the fill alone: the
// black sky's regions are taken for doors again. The geometry is what keeps them out.
TEST(DoorsLighting, WithoutTheScenesGeometryABlackSkyPassesForClosedDoors) {
  const ev::LevelResult with = score("default", "black", true), without = score("default", "black", false);
  EXPECT_GE(with.closed_doors.all.precision(), 0.97);
  EXPECT_LT(without.closed_doors.all.precision(), 0.5);
  EXPECT_GT(without.closed_doors.all.fp, 50);
}

}  // namespace
}  // namespace officebot::perception
