// Detector evaluation (engine/perception/eval): the matching rule and the arithmetic on a
// hand-made dataset of three frames whose precision and recall were worked out by hand, and a
// dataset on disk read back and evaluated through the Detector interface.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "officebot/perception/eval.hpp"
#include "officebot/render/png.hpp"
#include "support/paths.hpp"

namespace officebot::perception::eval {
namespace {

constexpr double kPi = std::numbers::pi;

// Camera 160 x 120, 60 degrees: focal 138.564 px; column u has bearing atan((80 - u) / f).
double bearing_of_column(double u) { return std::atan((80.0 - u) / (80.0 / std::tan(kPi / 6))); }

Dataset hand_made() {
  Dataset d;
  d.office = "hand-made";
  d.camera.intrinsics = {};
  d.categories = {{1, "red door", 1, false, {0.85f, 0.08f, 0.08f}},
                  {2, "green door", 2, false, {0.08f, 0.70f, 0.12f}},
                  {3, "closed door", 0, true, {0, 0, 0}}};
  d.levels = {{"clean", "none"}, {"noisy", "gaussian_sigma=8"}};
  // Frame A (clean): a red door at columns [10, 50), 0.25 m; a green door at [100, 140), 0.5 m.
  ImageTruth a{1, "a.png", "clean", {}};
  a.doors.push_back({1, 0, 1, true, {10, 20, 50, 80}, 1000, 1.0, 0.0, 0.25, 0.25, 0.2});
  a.doors.push_back({2, 1, 2, true, {100, 20, 140, 80}, 800, 1.0, 0.0, 0.5, -0.2, 0.7});
  // Frame B (clean): a closed door at [60, 100), 0.35 m; a tiny red door (10 px < 38.4: optional).
  ImageTruth b{2, "b.png", "clean", {}};
  b.doors.push_back({3, 2, 0, false, {60, 30, 100, 90}, 1200, 1.0, 0.0, 0.35, 0.0, 0.1});
  b.doors.push_back({1, 0, 1, true, {0, 40, 3, 50}, 10, 0.1, 0.9, 0.9, 0.5, 0.4});
  // Frame C (noisy): a red door at [30, 70), 0.15 m.
  ImageTruth c{3, "c.png", "noisy", {}};
  c.doors.push_back({1, 0, 1, true, {30, 10, 70, 100}, 2000, 1.0, 0.0, 0.15, bearing_of_column(50), 0.0});
  d.images = {a, b, c};
  return d;
}

Detection colour(int room, double bearing, double distance = std::nan("")) {
  Detection d;
  d.room = room;
  d.bearing = bearing;
  d.distance = distance;
  return d;
}

Detection closed_at(double bearing) {
  Detection d;
  d.closed = true;
  d.bearing = bearing;
  return d;
}

std::vector<std::vector<Detection>> hand_made_detections() {
  return {
      // A: red at column 37 (bearing 0.30 vs truth 0.25: TP, error 0.05); a second red at
      // column 150 (no red door there: FP); the green door missed (FN).
      {colour(1, 0.30), colour(1, bearing_of_column(150))},
      // B: the closed door at column 80 (TP, error 0); red at column 1 finds the optional tiny
      // door (neither TP nor FP); green at column 20 with a 0.15 m range estimate (FP).
      {closed_at(0.0), colour(1, bearing_of_column(1)), colour(2, bearing_of_column(20), 0.15)},
      // C: red at column 50 (TP, error 0); a closed door at column 10 (FP).
      {colour(1, bearing_of_column(50)), closed_at(bearing_of_column(10))},
  };
}

const CategoryResult& cat(const LevelResult& l, int id) {
  for (const auto& c : l.categories)
    if (c.category.id == id) return c;
  throw std::runtime_error("no category");
}

TEST(Eval, MatchingFollowsTheRule) {
  const Dataset d = hand_made();
  const auto dets = hand_made_detections();
  const FrameMatch a = match_frame(d, d.images[0], dets[0], {});
  ASSERT_EQ(a.matched.size(), 1u);
  EXPECT_EQ(a.matched[0].detection, 0);
  EXPECT_EQ(a.matched[0].truth, 0);
  EXPECT_NEAR(a.matched[0].bearing_error, 0.05, 1e-12);
  EXPECT_EQ(a.false_positives, std::vector<int>{1});
  EXPECT_EQ(a.missed, std::vector<int>{1});
  const FrameMatch b = match_frame(d, d.images[1], dets[1], {});
  ASSERT_EQ(b.matched.size(), 1u);
  EXPECT_EQ(b.matched[0].truth, 0);
  EXPECT_EQ(b.optional_found, std::vector<int>{1});
  EXPECT_EQ(b.false_positives, std::vector<int>{2});
  EXPECT_TRUE(b.missed.empty());
  // Two red detections inside one red door: the nearer in bearing is the true positive.
  const FrameMatch two = match_frame(d, d.images[2], {colour(1, bearing_of_column(35)), colour(1, bearing_of_column(52))}, {});
  ASSERT_EQ(two.matched.size(), 1u);
  EXPECT_EQ(two.matched[0].detection, 1);
  EXPECT_EQ(two.false_positives, std::vector<int>{0});
  // A box, when given, decides the column: centred at 60 it is inside [30, 70).
  Detection boxed = colour(1, 1.0);
  boxed.box = Box{50, 10, 70, 50};
  EXPECT_EQ(match_frame(d, d.images[2], {boxed}, {}).matched.size(), 1u);
  // Outside the box by more than the margin: no match.
  EXPECT_EQ(match_frame(d, d.images[2], {colour(1, bearing_of_column(73))}, {}).matched.size(), 0u);
  EXPECT_EQ(match_frame(d, d.images[2], {colour(1, bearing_of_column(71.5))}, {}).matched.size(), 1u);
}

// Worked by hand from the three frames:
//   clean: red TP 1 FP 1 FN 0 -> P 1/2, R 1; green TP 0 FP 1 FN 1 -> P 0, R 0;
//          closed TP 1 FP 0 FN 0 -> P 1, R 1; open doors TP 1 FP 2 FN 1 -> P 1/3, R 1/2.
//   noisy: red TP 1 -> P 1, R 1; closed TP 0 FP 1 FN 0 -> P 0, R undefined.
TEST(Eval, PrecisionAndRecallEqualTheHandWorkedValues) {
  const Dataset d = hand_made();
  const Evaluation e = evaluate(d, hand_made_detections());
  ASSERT_EQ(e.levels.size(), 2u);
  const LevelResult& clean = e.levels[0];
  EXPECT_EQ(clean.level.name, "clean");
  EXPECT_EQ(clean.images, 2);
  EXPECT_DOUBLE_EQ(cat(clean, 1).all.precision(), 0.5);
  EXPECT_DOUBLE_EQ(cat(clean, 1).all.recall(), 1.0);
  EXPECT_DOUBLE_EQ(cat(clean, 2).all.precision(), 0.0);
  EXPECT_DOUBLE_EQ(cat(clean, 2).all.recall(), 0.0);
  EXPECT_DOUBLE_EQ(cat(clean, 3).all.precision(), 1.0);
  EXPECT_DOUBLE_EQ(cat(clean, 3).all.recall(), 1.0);
  EXPECT_EQ(clean.open_doors.all.tp, 1);
  EXPECT_EQ(clean.open_doors.all.fp, 2);
  EXPECT_EQ(clean.open_doors.all.fn, 1);
  EXPECT_DOUBLE_EQ(clean.open_doors.all.precision(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(clean.open_doors.all.recall(), 0.5);
  EXPECT_DOUBLE_EQ(clean.closed_doors.all.recall(), 1.0);
  const LevelResult& noisy = e.levels[1];
  EXPECT_DOUBLE_EQ(cat(noisy, 1).all.precision(), 1.0);
  EXPECT_DOUBLE_EQ(cat(noisy, 1).all.recall(), 1.0);
  EXPECT_DOUBLE_EQ(cat(noisy, 3).all.precision(), 0.0);
  EXPECT_TRUE(std::isnan(cat(noisy, 3).all.recall()));
  // Bearing errors of the red true positives in 'clean': one, of 0.05 rad.
  EXPECT_EQ(cat(clean, 1).bearing.n, 1);
  EXPECT_NEAR(cat(clean, 1).bearing.median_abs, 0.05, 1e-12);
  EXPECT_NEAR(cat(clean, 1).bearing.rms, 0.05, 1e-12);
  EXPECT_NEAR(noisy.open_doors.bearing.mean_abs, 0.0, 1e-12);
}

// Bins: distances 0.25 (red TP) in [0.2, 0.3), 0.5 (green FN) in [0.45, 0.6), the green FP's
// own 0.15 m estimate in [0.1, 0.2); the red FP without a distance only in the total.
TEST(Eval, OutcomesFallIntoTheirDistanceAndAngleBins) {
  const Dataset d = hand_made();
  const Evaluation e = evaluate(d, hand_made_detections());
  const LevelResult& clean = e.levels[0];
  const auto& edges = e.config.distance_edges;
  ASSERT_EQ(edges[2], 0.2);
  ASSERT_EQ(edges[4], 0.45);
  EXPECT_EQ(cat(clean, 1).by_distance[2].tp, 1);
  long red_fp_binned = 0;
  for (const auto& b : cat(clean, 1).by_distance) red_fp_binned += b.fp;
  EXPECT_EQ(red_fp_binned, 0);
  EXPECT_EQ(cat(clean, 2).by_distance[4].fn, 1);
  EXPECT_EQ(cat(clean, 2).by_distance[1].fp, 1);
  // Viewing angles: red TP at 0.2 rad = 11.5 deg (bin 0-15), green FN at 0.7 rad = 40 deg (30-45).
  EXPECT_EQ(cat(clean, 1).by_angle[0].tp, 1);
  EXPECT_EQ(cat(clean, 2).by_angle[2].fn, 1);
}

TEST(Eval, JsonAndReportCarryTheNumbers) {
  const Dataset d = hand_made();
  const Evaluation e = evaluate(d, hand_made_detections(), {}, "hand");
  const std::string json = to_json(e, d);
  EXPECT_NE(json.find("\"detector\": \"hand\""), std::string::npos);
  EXPECT_NE(json.find("\"precision\": 0.333333"), std::string::npos);
  EXPECT_NE(json.find("\"recall\": null"), std::string::npos);  // closed doors in 'noisy'
  const std::string md = report_markdown(e, d, {"figures/pr_by_distance.png"});
  EXPECT_NE(md.find("| red door | 1 | 1 | 0 | 0.500 | 1.000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Closed-door detection rate: 1.000 (1 of 1)"), std::string::npos) << md;
  EXPECT_NE(md.find("![pr_by_distance](figures/pr_by_distance.png)"), std::string::npos);
}

// A whole annotations.json of two frames (format officebot-frames/2, every required field).
std::string disk_annotations() {
  return R"({
 "info": {"format": "officebot-frames/2", "office": "disk"},
 "lighting": {"preset": "dim", "background": [0, 0, 0]},
 "camera": {"width": 160, "height": 120, "horizontal_fov_deg": 60, "near_m": 0.005, "far_m": 5,
            "mount": {"position_m": [0.02, 0, 0.045], "pitch_deg": -5}},
 "levels": [{"name": "clean", "spec": "none"}],
 "categories": [{"id": 1, "name": "red door", "room": 1, "colour": [0.85, 0.08, 0.08], "closed": false},
                {"id": 2, "name": "closed door", "room": 0, "colour": [0, 0, 0], "closed": true}],
 "images": [{"id": 1, "file_name": "images/clean/000001.png", "level": "clean"},
            {"id": 2, "file_name": "images/clean/000002.png", "level": "clean"}],
 "annotations": [{"id": 1, "image_id": 1, "category_id": 1, "door": 0, "room": 1, "open": true, "bbox": [40, 20, 20, 60],
                  "pixels": 1200, "visible_fraction": 1, "truncation": 0, "distance_m": 0.3, "bearing_rad": 0.2,
                  "viewing_angle_rad": 0.1, "door_position_m": [0.4, 0.75, 0.04], "door_normal": [0, 1, 0],
                  "frame_height_m": 0.08},
                 {"id": 2, "image_id": 2, "category_id": 2, "door": 1, "room": 2, "open": false, "bbox": [0, 0, 10, 10],
                  "pixels": 100, "visible_fraction": 1, "truncation": 0, "distance_m": 0.3, "bearing_rad": 0.3,
                  "viewing_angle_rad": 0.1, "door_position_m": [1.2, 0.75, 0.04], "door_normal": [0, 1, 0],
                  "frame_height_m": 0.08}]
})";
}

// On disk: annotations.json and two frames, read back; a user detector (a function that finds
// red pixels) plugged in through the Detector interface.
TEST(Eval, DatasetOnDiskThroughTheDetectorInterface) {
  const auto dir = test::scratch("eval-disk");
  Image red(160, 120), grey(160, 120);
  for (int y = 20; y < 80; ++y)
    for (int x = 40; x < 60; ++x) red.at(x, y)[0] = 220;
  render::write_png(red, dir / "images/clean/000001.png");
  render::write_png(grey, dir / "images/clean/000002.png");
  test::write_file(dir / "annotations.json", disk_annotations());
  const Dataset d = load_dataset(dir);
  ASSERT_EQ(d.images.size(), 2u);
  EXPECT_EQ(d.images[0].doors.size(), 1u);
  EXPECT_NEAR(d.camera.pitch, -5 * kPi / 180, 1e-12);
  EXPECT_EQ(d.lighting.preset, "dim");
  EXPECT_NEAR(d.images[1].doors[0].position.x(), 1.2, 1e-12);
  EXPECT_NEAR(d.images[1].doors[0].normal.y(), 1.0, 1e-12);
  EXPECT_NEAR(d.images[1].doors[0].frame_height, 0.08, 1e-12);
  EXPECT_EQ(d.detector_office().rooms.size(), 1u);
  int calls = 0;
  const Detector finds_red = [&](const Image& im) {
    ++calls;
    std::vector<Detection> out;
    double sum = 0;
    int n = 0;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x)
        if (im.at(x, y)[0] > 200) {
          sum += x + 0.5;
          ++n;
        }
    if (n > 0) out.push_back(colour(1, bearing_of_column(sum / n)));
    return out;
  };
  const Evaluation e = evaluate_dataset(d, finds_red, {}, "finds-red");
  EXPECT_EQ(calls, 2);
  const LevelResult& l = e.levels.at(0);
  EXPECT_EQ(cat(l, 1).all.tp, 1);
  EXPECT_EQ(cat(l, 1).all.fp, 0);
  EXPECT_EQ(cat(l, 2).all.fn, 1);  // the closed door was not looked for
  // Bearing error: column 50 has bearing atan(30 / 138.56) = 0.21357; truth 0.2.
  EXPECT_NEAR(cat(l, 1).bearing.median_abs, std::atan(30.0 / (80.0 / std::tan(kPi / 6))) - 0.2, 1e-9);
  EXPECT_THROW((void)load_dataset(dir / "nowhere"), std::runtime_error);
}

// The loader refuses a dataset with a required field missing, naming the file, the entry, the
// field and what was expected (a missing bearing_rad used to become 0), and an old format.
TEST(Eval, LoaderRefusesMissingFields) {
  const auto dir = test::scratch("eval-missing");
  const std::string whole = disk_annotations();
  const auto without = [&](const std::string& field) {
    std::string text = whole;
    const auto at = text.find(field);
    EXPECT_NE(at, std::string::npos) << field;
    text.erase(at, field.size());
    test::write_file(dir / "annotations.json", text);
  };
  const auto refusal = [&]() -> std::string {
    try {
      (void)load_dataset(dir);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  without(R"("bearing_rad": 0.3,)");
  std::string what = refusal();
  EXPECT_NE(what.find("annotations.json: annotation 2: missing 'bearing_rad' (expected radians from the optical axis"),
            std::string::npos) << what;
  without(R"(, "door_normal": [0, 1, 0])");
  what = refusal();
  EXPECT_NE(what.find("annotation 1: missing 'door_normal'"), std::string::npos) << what;
  without(R"("lighting": {"preset": "dim", "background": [0, 0, 0]},)");
  what = refusal();
  EXPECT_NE(what.find("annotations.json: missing 'lighting'"), std::string::npos) << what;
  without(R"(, "level": "clean")");
  what = refusal();
  EXPECT_NE(what.find("images[0]"), std::string::npos) << what;
  std::string text = whole;
  text.replace(text.find("officebot-frames/2"), 18, "officebot-frames/1");
  test::write_file(dir / "annotations.json", text);
  EXPECT_NE(refusal().find("write the dataset again"), std::string::npos);
  test::write_file(dir / "annotations.json", whole);
  EXPECT_EQ(refusal(), "");
}

// detections.jsonl: one "detection" row per detection (with its outcome, and the matched door's
// truth and bearing error for a true positive), one "missed" row per required door not found;
// the hand-made frames' counts: 7 detections (3 TP, 3 FP, 1 optional), 1 miss (the green door).
TEST(Eval, DetectionsJsonlHasARowPerDetectionWithItsMatch) {
  const Dataset d = hand_made();
  const std::string text = detections_jsonl(d, hand_made_detections(), {});
  std::vector<nlohmann::json> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) rows.push_back(nlohmann::json::parse(line));
  long detections = 0, missed = 0, tp = 0, fp = 0, optional = 0;
  for (const auto& r : rows) {
    if (r["row"] == "detection") {
      ++detections;
      tp += r["outcome"] == "tp";
      fp += r["outcome"] == "fp";
      optional += r["outcome"] == "optional";
      if (r["outcome"] == "tp") {
        ASSERT_TRUE(r["truth"].is_object());
        EXPECT_TRUE(r["bearing_error_deg"].is_number());
      } else {
        EXPECT_TRUE(r["truth"].is_null());
      }
    } else {
      ++missed;
      EXPECT_EQ(r["row"], "missed");
    }
  }
  EXPECT_EQ(detections, 7);
  EXPECT_EQ(tp, 3);
  EXPECT_EQ(fp, 3);
  EXPECT_EQ(optional, 1);
  EXPECT_EQ(missed, 1);
  // The first row: frame A's red detection at bearing 0.30 matched the red door at 0.25.
  const auto& first = rows.at(0);
  EXPECT_EQ(first["image_id"], 1);
  EXPECT_EQ(first["class"], "open");
  EXPECT_EQ(first["truth"]["category_id"], 1);
  EXPECT_NEAR(first["bearing_deg"].get<double>(), 0.30 * 180 / kPi, 1e-3);
  EXPECT_NEAR(first["truth"]["bearing_deg"].get<double>(), 0.25 * 180 / kPi, 1e-3);
  EXPECT_NEAR(first["bearing_error_deg"].get<double>(), 0.05 * 180 / kPi, 1e-3);
  // The miss is frame A's green door.
  for (const auto& r : rows) {
    if (r["row"] == "missed") {
      EXPECT_EQ(r["truth"]["category_id"], 2);
    }
  }
}

// The contact sheet: the worst frames only (those with an error), worst first, as one PNG of
// 4 columns of 2x tiles with a caption band.
TEST(Eval, ContactSheetDrawsTheFramesWithErrors) {
  const auto dir = test::scratch("eval-sheet");
  Dataset d = hand_made();
  d.dir = dir;
  for (const auto& im : d.images) render::write_png(Image(160, 120), dir / im.file);
  // Frame C's detections made perfect: only A and B have errors.
  auto dets = hand_made_detections();
  dets[2].pop_back();
  EXPECT_EQ(write_contact_sheet(d, dets, {}, dir / "sheet.png", 24, 2), 2);
  const Image sheet = render::read_png(dir / "sheet.png");
  EXPECT_EQ(sheet.width, 2 * 320);
  EXPECT_EQ(sheet.height, 240 + 34);
  EXPECT_EQ(write_contact_sheet(d, dets, {}, dir / "one.png", 1, 1), 1);
}

}  // namespace
}  // namespace officebot::perception::eval
