// Labelled datasets (render/dataset.*): poses, the files written and their encodings.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <set>

#include "officebot/render/camera.hpp"
#include "officebot/render/dataset.hpp"
#include "officebot/render/lighting.hpp"
#include "officebot/render/png.hpp"
#include "officebot/world/floor.hpp"
#include "officebot/world/world.hpp"
#include "support/l_office.hpp"
#include "support/paths.hpp"
#include "render/render_support.hpp"

namespace officebot::render {
namespace {

using test::builtin_office;

// On a floor node's triangle (not merely in its bounding box).
bool on_floor(const world::OfficeModel& office, const robot::Pose2& p) {
  return world::FloorArea::whole(office).contains({p.x, p.y});
}

// Random poses: on the floor, 4 cm from any wall (16 rays), the same for one seed, different
// for another; about closed_probability of the doors closed.
TEST(DatasetPoses, RandomPosesAreFreeAndSeeded) {
  const auto& office = builtin_office();
  PoseSpec spec;
  spec.count = 200;
  spec.seed = 11;
  const auto a = make_poses(office, spec);
  ASSERT_EQ(a.size(), 200u);
  world::World world(office);
  int closed = 0, doors = 0;
  for (const auto& p : a) {
    EXPECT_TRUE(on_floor(office, p.base)) << p.base.x << ", " << p.base.y;
    for (int k = 0; k < 16; ++k) {
      const double t = 2 * M_PI * k / 16;
      const Eigen::Vector3d from(p.base.x, p.base.y, 0.015);
      // All doors open here: positions were tested with the frame's own doors, which can only add walls.
      EXPECT_TRUE(world.clear_line(from, from + 0.039 * Eigen::Vector3d(std::cos(t), std::sin(t), 0), world::kGroupStatic))
          << p.base.x << ", " << p.base.y;
    }
    ASSERT_EQ(p.door_open.size(), office.doors.size());
    for (bool open : p.door_open) {
      ++doors;
      closed += open ? 0 : 1;
    }
  }
  EXPECT_NEAR(static_cast<double>(closed) / doors, 0.25, 0.05);
  const auto again = make_poses(office, spec);
  EXPECT_EQ(again.back().base.x, a.back().base.x);
  EXPECT_EQ(again.back().door_open, a.back().door_open);
  spec.seed = 12;
  EXPECT_NE(make_poses(office, spec).back().base.x, a.back().base.x);
}

TEST(DatasetPoses, TrajectoryTakesEvenlySpacedRowsOfATrace) {
  const auto dir = test::scratch("dataset-trace");
  std::string csv = "step,time,x,y,theta,odo_x\n";
  for (int i = 1; i <= 11; ++i)
    csv += std::to_string(i) + ",0," + std::to_string(0.1 * i) + ",0.6," + std::to_string(0.01 * i) + ",0\n";
  test::write_file(dir / "trace.csv", csv);
  PoseSpec spec;
  parse_pose_mode("trajectory:" + (dir / "trace.csv").string(), spec);
  EXPECT_EQ(spec.mode, PoseMode::Trajectory);
  spec.count = 3;
  const auto poses = make_poses(builtin_office(), spec);
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_NEAR(poses[0].base.x, 0.1, 1e-9);
  EXPECT_NEAR(poses[1].base.x, 0.6, 1e-9);
  EXPECT_NEAR(poses[2].base.x, 1.1, 1e-9);
  EXPECT_NEAR(poses[2].base.theta, 0.11, 1e-9);
  spec.count = 50;
  EXPECT_EQ(make_poses(builtin_office(), spec).size(), 11u);
  test::write_file(dir / "bad.csv", "step,time,y,theta\n1,0,0.5,0\n");
  spec.trace = dir / "bad.csv";
  try {
    (void)make_poses(builtin_office(), spec);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.csv:1: no column 'x'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_pose_mode("spiral", spec), std::invalid_argument);
}

TEST(DatasetPoses, GridGivesTheCountWithEightHeadings) {
  PoseSpec spec;
  spec.mode = PoseMode::Grid;
  spec.count = 120;
  const auto poses = make_poses(builtin_office(), spec);
  ASSERT_EQ(poses.size(), 120u);
  std::set<long> headings;
  for (const auto& p : poses) {
    EXPECT_TRUE(on_floor(builtin_office(), p.base));
    headings.insert(std::lround(p.base.theta * 1000));
  }
  EXPECT_EQ(headings.size(), 8u);
}

// The files: label and depth PNGs decode to the ground truth (depth in mm), annotations.json
// names every file, and one annotation per door in view per image.
TEST(Dataset, FilesEncodeTheGroundTruth) {
  const auto& office = builtin_office();
  const auto dir = test::scratch("dataset-files");
  PoseSpec poses;
  poses.count = 4;
  poses.seed = 2;
  auto list = make_poses(office, poses);
  // One pose known to face door 0 from the corridor.
  const auto& door = office.doors[0];
  const Eigen::Vector2d eye = door.centre - 0.22 * door.into_room;
  list[0].base = {eye.x() - 0.02 * door.into_room.x(), eye.y() - 0.02 * door.into_room.y(),
                  std::atan2(door.into_room.y(), door.into_room.x())};
  list[0].door_open.assign(office.doors.size(), true);
  DatasetSpec spec;
  spec.out = dir;
  spec.camera_mount = robot::load_robot(test::asset("robots/khepera2.yaml")).camera_mount;
  spec.levels = {parse_effect_level("clean"), parse_effect_level("noisy:gaussian_sigma=5")};
  const DatasetSummary s = write_dataset(office, list, spec);
  EXPECT_EQ(s.frames, 4);
  EXPECT_EQ(s.images, 8);
  for (const char* f : {"annotations.json", "images/clean/000001.png", "images/noisy/000004.png", "labels/000002.png",
                        "depth/000003.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  // Re-render pose 0 and compare with the files.
  OsmesaCamera camera(office);
  world::SceneState scene = camera.renderer().start_state();
  scene.door_open = list[0].door_open;
  const Eigen::Isometry3d base = Eigen::Translation3d(list[0].base.x, list[0].base.y, 0.0) *
                                 Eigen::AngleAxisd(list[0].base.theta, Eigen::Vector3d::UnitZ());
  LabelledFrame frame;
  camera.capture_labelled(scene, base * spec.camera_mount, spec.intrinsics, frame);
  int w = 0, h = 0;
  EXPECT_EQ(read_png16(dir / "labels/000001.png", w, h), frame.labels);
  EXPECT_EQ(w, 160);
  EXPECT_EQ(h, 120);
  const std::vector<std::uint16_t> depth = read_png16(dir / "depth/000001.png", w, h);
  for (std::size_t i = 0; i < depth.size(); i += 97) EXPECT_NEAR(depth[i], frame.depth[i] * 1000.0, 0.5) << i;
  EXPECT_EQ(read_png(dir / "images/clean/000001.png").rgb, frame.colour.rgb);
  EXPECT_NE(read_png(dir / "images/noisy/000001.png").rgb, frame.colour.rgb);
  const std::string json = test::read_file(dir / "annotations.json");
  EXPECT_NE(json.find("\"file_name\": \"images/noisy/000004.png\""), std::string::npos);
  EXPECT_NE(json.find("\"format\": \"officebot-frames/2\""), std::string::npos);
  // The lighting it was rendered under, and each door's geometry with every annotation of it.
  const nlohmann::json doc = nlohmann::json::parse(json);
  EXPECT_EQ(doc["lighting"]["preset"], "default");
  EXPECT_NEAR(doc["lighting"]["background"][2].get<double>(), 0.32, 1e-6);
  const auto& door0 = doc["annotations"][0];
  const world::Door& d0 = office.doors[door0["door"].get<std::size_t>()];
  EXPECT_NEAR(door0["door_position_m"][0].get<double>(), d0.centre.x(), 1e-6);
  EXPECT_NEAR(door0["door_position_m"][1].get<double>(), d0.centre.y(), 1e-6);
  EXPECT_NEAR(door0["door_normal"][0].get<double>(), d0.into_room.x(), 1e-6);
  EXPECT_NEAR(door0["door_normal"][1].get<double>(), d0.into_room.y(), 1e-6);
  const auto& frame_bounds = office.parts[static_cast<std::size_t>(office.part_index(d0.frame_node))].bounds;
  EXPECT_NEAR(door0["frame_height_m"].get<double>(), frame_bounds.max().z() - frame_bounds.min().z(), 1e-6);
  EXPECT_NEAR(door0["door_position_m"][2].get<double>(), 0.5 * (frame_bounds.max().z() + frame_bounds.min().z()), 1e-6);
  ASSERT_FALSE(frame.doors.empty());
  EXPECT_EQ(s.annotations % 2, 0);  // the same doors in both levels' images
}

// A dataset rendered under another preset: its frames are that preset's (a black background
// above the walls), and annotations.json says so.
TEST(Dataset, RecordsItsLighting) {
  const auto& office = builtin_office();
  const auto dir = test::scratch("dataset-lighting");
  PoseSpec poses;
  poses.count = 2;
  DatasetSpec spec;
  spec.out = dir;
  spec.lighting = lighting_preset("headlight");
  spec.lighting->background = {0, 0, 0};
  (void)write_dataset(office, make_poses(office, poses), spec);
  const nlohmann::json doc = nlohmann::json::parse(test::read_file(dir / "annotations.json"));
  EXPECT_EQ(doc["lighting"]["preset"], "headlight");
  EXPECT_EQ(doc["lighting"]["model"], "pixel");
  EXPECT_EQ(doc["lighting"]["background"], nlohmann::json::array({0.0, 0.0, 0.0}));
  EXPECT_NEAR(doc["lighting"]["headlight"].get<double>(), spec.lighting->headlight, 1e-6);
  int w = 0, h = 0;
  const std::vector<std::uint16_t> labels = read_png16(dir / "labels/000001.png", w, h);
  const Image image = read_png(dir / "images/clean/000001.png");
  long above = 0, black = 0;
  for (int i = 0; i < w * h; ++i)
    if (label_class(labels[static_cast<std::size_t>(i)]) == LabelClass::None) {
      ++above;
      const auto* p = image.rgb.data() + 3 * i;
      black += (p[0] | p[1] | p[2]) == 0;
    }
  EXPECT_GT(above, 0);
  EXPECT_EQ(black, above);
}


// --- any office: the L-shaped test office (tests/support/l_office.hpp) ---------------------------

bool in_rect(const std::array<double, 4>& r, double x, double y) { return x >= r[0] && x <= r[2] && y >= r[1] && y <= r[3]; }

// Regression: dataset poses were drawn in each floor node's bounding box, so an L-shaped
// corridor's node put poses in the rooms inside its box and outside the building. Over the floor's
// triangles, 500 poses all lie on the floor, none in the bounding box's outside square; both
// corridor legs are covered near their share of the free floor. Free: centres 50 mm from wall
// centre lines (4 cm clearance + half a wall), so every rectangle shrinks by 0.1 m on both axes:
// H (y < 0.3) 1.4 x 0.2 + 0.2 x 0.05 = 0.29 m², V 0.2 x 1.15 = 0.23 m², rooms 0.5075 m²; shares
// 0.282 and 0.224 of 1.0275 m², tolerance 3 binomial sd (0.06).
TEST(DatasetPosesAnyOffice, RandomPosesStayOnAnLShapedFloor) {
  const world::OfficeModel office = world::load_office(officebot::test::write_l_office(officebot::test::scratch("dataset-l")));
  PoseSpec spec;
  spec.count = 500;
  spec.seed = 5;
  spec.closed_probability = 0;
  const auto poses = make_poses(office, spec);
  ASSERT_EQ(poses.size(), 500u);
  const world::FloorArea floor = world::FloorArea::whole(office);
  int h = 0, v = 0;
  for (const auto& p : poses) {
    EXPECT_TRUE(floor.contains({p.base.x, p.base.y})) << p.base.x << ", " << p.base.y;
    EXPECT_FALSE(in_rect(officebot::test::LOffice::kOutside, p.base.x, p.base.y)) << p.base.x << ", " << p.base.y;
    const bool corridor = office.room_at({p.base.x, p.base.y}) == 0;
    h += corridor && p.base.y < 0.3;
    v += corridor && p.base.y >= 0.3;
  }
  EXPECT_NEAR(h / 500.0, 0.282, 0.06);
  EXPECT_NEAR(v / 500.0, 0.224, 0.06);
  // The same seed, the same poses.
  const auto again = make_poses(office, spec);
  EXPECT_EQ(again.front().base.x, poses.front().base.x);
  EXPECT_EQ(again.back().base.y, poses.back().base.y);
}

// Grid poses keep to the floor's triangles too: no grid point in the outside square.
TEST(DatasetPosesAnyOffice, GridPosesStayOnAnLShapedFloor) {
  const world::OfficeModel office = world::load_office(officebot::test::write_l_office(officebot::test::scratch("dataset-l-grid")));
  PoseSpec spec;
  spec.mode = PoseMode::Grid;
  spec.count = 400;
  const auto poses = make_poses(office, spec);
  EXPECT_EQ(poses.size(), 400u);
  const world::FloorArea floor = world::FloorArea::whole(office);
  for (const auto& p : poses) {
    EXPECT_TRUE(floor.contains({p.base.x, p.base.y})) << p.base.x << ", " << p.base.y;
    EXPECT_FALSE(in_rect(officebot::test::LOffice::kOutside, p.base.x, p.base.y)) << p.base.x << ", " << p.base.y;
  }
}

}  // namespace
}  // namespace officebot::render
