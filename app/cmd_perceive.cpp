// officebot perceive: runs a door detector on every frame of a dataset of `officebot frames` and
// compares it to the ground truth; writes perception.json, perception.md, detections.jsonl and figures
// (docs/perception-datasets.md).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "officebot/perception/eval.hpp"
#include "officebot/perception/propositions.hpp"
#include "officebot/lab/charts.hpp"
#include "officebot/render/png.hpp"

namespace officebot::app {
namespace {

namespace ev = perception::eval;

struct PerceiveArgs {
  std::string dataset, out, detector = "builtin", perception;
  double min_pixels_fraction = 0.002, column_margin = 2.0;
  int worst_frames = 24;
};

// One line per category (colours, then closed) of a value over the distance or angle bins.
std::vector<lab::charts::Line> by_bins(const ev::LevelResult& lr, const std::vector<double>& edges, bool angle,
                                       bool precision, const std::string& prefix) {
  std::vector<lab::charts::Line> out;
  for (const auto& c : lr.categories) {
    lab::charts::Line line;
    line.name = prefix + c.category.name;
    const auto& bins = angle ? c.by_angle : c.by_distance;
    for (std::size_t b = 0; b < bins.size(); ++b) {
      line.x.push_back(0.5 * (edges[b] + edges[b + 1]));
      line.y.push_back(precision ? bins[b].precision() : bins[b].recall());
    }
    out.push_back(std::move(line));
  }
  return out;
}

// The figures, drawn with PLplot (engine/lab's charts): one file per effect level for the
// by-distance and by-angle curves (the first level keeps the plain name), and the metrics
// against the effect level.
std::vector<std::string> write_figures(const ev::Evaluation& e, const std::filesystem::path& dir) {
  std::vector<std::string> files;
  const auto& config = e.config;
  std::filesystem::create_directories(dir);
  for (std::size_t l = 0; l < e.levels.size(); ++l) {
    const auto& lr = e.levels[l];
    const std::string suffix = l == 0 ? "" : "_" + lr.level.name;
    std::vector<lab::charts::Line> lines = by_bins(lr, config.distance_edges, false, true, "precision ");
    for (auto& line : by_bins(lr, config.distance_edges, false, false, "recall ")) lines.push_back(std::move(line));
    const std::string pr = "pr_by_distance" + suffix + ".png";
    lab::charts::line_chart(dir / pr, "Door detection by distance - " + lr.level.name, "distance to the doorway (m)",
                            "precision, recall", lines, {});
    files.push_back("figures/" + pr);
    const std::string angle = "recall_by_viewing_angle" + suffix + ".png";
    lab::charts::line_chart(dir / angle, "Recall by viewing angle - " + lr.level.name,
                            "viewing angle from the door's normal (deg)", "recall",
                            by_bins(lr, config.angle_edges_deg, true, false, ""), {});
    files.push_back("figures/" + angle);
  }
  if (!e.levels.empty()) {
    // x: the effect level's index (0 = the first level named in the dataset).
    std::string levels;
    for (std::size_t l = 0; l < e.levels.size(); ++l) {
      levels += (l ? ", " : "") + std::to_string(l) + " " + e.levels[l].level.name;
    }
    const std::size_t n = e.levels.front().categories.size();
    std::vector<lab::charts::Line> recall, bearing;
    for (std::size_t k = 0; k < n; ++k) {
      lab::charts::Line r, b;
      r.name = b.name = e.levels.front().categories[k].category.name;
      for (std::size_t l = 0; l < e.levels.size(); ++l) {
        const ev::CategoryResult& c = e.levels[l].categories[k];
        r.x.push_back(static_cast<double>(l));
        r.y.push_back(c.all.recall());
        b.x.push_back(static_cast<double>(l));
        b.y.push_back(c.bearing.median_abs * 180.0 / M_PI);
      }
      recall.push_back(std::move(r));
      bearing.push_back(std::move(b));
    }
    lab::charts::line_chart(dir / "error_vs_noise.png", "Recall against camera effects", "effect level (" + levels + ")",
                            "recall", recall, {});
    files.push_back("figures/error_vs_noise.png");
    lab::charts::line_chart(dir / "bearing_error_vs_noise.png", "Bearing error against camera effects",
                            "effect level (" + levels + ")", "median |bearing error| (deg)", bearing, {});
    files.push_back("figures/bearing_error_vs_noise.png");
  }
  return files;
}

// What the closed-door test needs of the scene, from the dataset: its camera's height and pitch, the
// door frames' heights of its annotations and their widest opening (door_width_m, optional: no width
// test without it).
perception::DoorGeometry dataset_geometry(const ev::Dataset& dataset) {
  perception::DoorGeometry g;
  g.camera_height = dataset.camera.height;
  g.camera_pitch = dataset.camera.pitch;
  for (const auto& im : dataset.images) {
    for (const auto& d : im.doors) {
      if (d.frame_height <= 0) continue;
      g.frame_height_min = g.frame_height_min > 0 ? std::min(g.frame_height_min, d.frame_height) : d.frame_height;
      g.frame_height_max = std::max(g.frame_height_max, d.frame_height);
    }
  }
  std::ifstream in(dataset.dir / "annotations.json");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_object() && j.contains("annotations") && j["annotations"].is_array()) {
    for (const auto& a : j["annotations"]) {
      if (a.contains("door_width_m") && a["door_width_m"].is_number()) {
        g.door_width_max = std::max(g.door_width_max, a["door_width_m"].get<double>());
      }
    }
  }
  if (g.frame_height_max <= 0) g.camera_height = 0;  // no door in view anywhere: nothing to compare with
  return g;
}

void run_perceive(const PerceiveArgs& a) {
  const ev::Dataset dataset = ev::load_dataset(a.dataset);
  if (a.detector != "builtin")
    throw CLI::ValidationError("--detector", "'" + a.detector + "': only 'builtin' is built in (plug your own in "
                               "through perception::eval::Detector, docs/perception-datasets.md)");
  const std::filesystem::path out = a.out.empty() ? std::filesystem::path(a.dataset) : std::filesystem::path(a.out);
  prepare_out_dir(out);
  const world::OfficeModel rooms = dataset.detector_office();
  const perception::DetectorConfig thresholds =
      a.perception.empty() ? perception::DetectorConfig{} : perception::load_perception_config(a.perception).detector;
  auto detector = std::make_shared<const perception::DoorDetector>(rooms, dataset.camera.intrinsics, thresholds,
                                                                   dataset_geometry(dataset));
  ev::EvalConfig config;
  config.min_pixels_fraction = a.min_pixels_fraction;
  config.column_margin = a.column_margin;
  const auto started = std::chrono::steady_clock::now();
  const ev::Detector detect = ev::builtin_detector(detector, dataset.camera);
  std::vector<std::vector<ev::Detection>> detections;
  detections.reserve(dataset.images.size());
  for (const auto& im : dataset.images) detections.push_back(detect(ev::load_image(dataset, im)));
  const ev::Evaluation e = ev::evaluate(dataset, detections, config, a.detector);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  write_atomically(out / "perception.json", ev::to_json(e, dataset));
  // Per image: every detection with its match, every missed door; and the worst frames drawn.
  write_atomically(out / "detections.jsonl", ev::detections_jsonl(dataset, detections, config));
  std::filesystem::create_directories(out / "figures");
  const int worst = ev::write_contact_sheet(dataset, detections, config, out / "figures" / "worst_frames.png", a.worst_frames);
  std::vector<std::string> figures = write_figures(e, out / "figures");
  figures.push_back("figures/worst_frames.png");
  write_atomically(out / "perception.md", ev::report_markdown(e, dataset, figures));
  std::printf("evaluated detector '%s' on %zu images (lighting %s) in %.2f s (%.0f images/s); wrote "
              "%s/{perception.json,perception.md,detections.jsonl,figures/} (worst_frames.png: %d frames)\n",
              a.detector.c_str(), dataset.images.size(), dataset.lighting.preset.c_str(), seconds,
              dataset.images.size() / std::max(seconds, 1e-9), out.string().c_str(), worst);
  for (const auto& lr : e.levels) {
    std::printf("  %-10s", lr.level.name.c_str());
    for (const auto& c : lr.categories)
      std::printf("  %s P %.3f R %.3f", c.category.name.c_str(), c.all.precision(), c.all.recall());
    std::printf("\n");
  }
}

}  // namespace

void add_perceive_command(CLI::App& app) {
  auto args = std::make_shared<PerceiveArgs>();
  CLI::App* cmd = app.add_subcommand(
      "perceive", "Run a door detector on a dataset of officebot frames and compare it to the ground truth");
  cmd->add_option("dataset", args->dataset, "Dataset folder (written by officebot frames)")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--detector", args->detector, "Detector to evaluate")->check(CLI::IsMember({"builtin"}))->capture_default_str();
  cmd->add_option("--out", args->out, "Output folder (default: the dataset folder)");
  cmd->add_option("--perception", args->perception,
                  "Perception file whose detector: thresholds the builtin detector uses (default: the built-in "
                  "defaults, equal to assets/networks/perception.yaml's)")->check(CLI::ExistingFile);
  cmd->add_option("--min-pixels-fraction", args->min_pixels_fraction,
                  "Doors smaller than this share of the image are optional")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--column-margin", args->column_margin, "Matching tolerance around a door's box, pixels")
      ->check(CLI::Range(0.0, 1000.0))->capture_default_str();
  cmd->add_option("--worst-frames", args->worst_frames, "Frames on the contact sheet of the worst frames (figures/worst_frames.png)")
      ->check(CLI::Range(0, 1000))->capture_default_str();
  cmd->callback([args] { run_perceive(*args); });
}

}  // namespace officebot::app
