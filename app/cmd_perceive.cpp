// officebot perceive: runs a door detector on every frame of a dataset of `officebot frames` and
// compares it to the ground truth; writes perception.json, perception.md and figures
// (docs/perception-datasets.md).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "cli_common.hpp"
#include "officebot/perception/eval.hpp"
#include "officebot/render/chart.hpp"
#include "officebot/render/png.hpp"

namespace officebot::app {
namespace {

namespace ev = perception::eval;

struct PerceiveArgs {
  std::string dataset, out, detector = "builtin";
  double min_pixels_fraction = 0.002, column_margin = 2.0;
};

world::Rgb series_colour(const ev::Category& c) {
  return c.closed ? world::Rgb{0.12f, 0.12f, 0.12f} : c.colour;
}

// One series per category (colours, then closed) of a value over the distance or angle bins.
std::vector<render::ChartSeries> by_bins(const ev::LevelResult& lr, const std::vector<double>& edges, bool angle,
                                         bool precision) {
  std::vector<render::ChartSeries> out;
  for (const auto& c : lr.categories) {
    render::ChartSeries s;
    s.label = c.category.name;
    s.colour = series_colour(c.category);
    const auto& bins = angle ? c.by_angle : c.by_distance;
    for (std::size_t b = 0; b < bins.size(); ++b) {
      const double x = 0.5 * (edges[b] + edges[b + 1]);
      s.points.emplace_back(x, precision ? bins[b].precision() : bins[b].recall());
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::string> write_figures(const ev::Evaluation& e, const std::filesystem::path& dir) {
  std::vector<std::string> files;
  const auto& config = e.config;
  {
    std::vector<render::ChartPanel> panels;
    for (const auto& lr : e.levels) {
      for (bool precision : {true, false}) {
        render::ChartPanel p;
        p.title = std::string(precision ? "precision" : "recall") + " by distance - " + lr.level.name;
        p.x_label = "distance to the doorway (m)";
        p.y_label = precision ? "precision" : "recall";
        p.y_min = 0;
        p.y_max = 1;
        p.x_min = config.distance_edges.front();
        p.x_max = config.distance_edges.back();
        p.series = by_bins(lr, config.distance_edges, false, precision);
        panels.push_back(std::move(p));
      }
    }
    render::ChartOptions o;
    o.columns = 2;
    render::ChartFigure chart(o);
    render::write_png(chart.render(panels, "Door detection: precision and recall by distance"), dir / "pr_by_distance.png");
    files.push_back("figures/pr_by_distance.png");
  }
  {
    std::vector<render::ChartPanel> panels;
    for (const auto& lr : e.levels) {
      render::ChartPanel p;
      p.title = "recall by viewing angle - " + lr.level.name;
      p.x_label = "viewing angle from the door's normal (deg)";
      p.y_label = "recall";
      p.y_min = 0;
      p.y_max = 1;
      p.x_min = config.angle_edges_deg.front();
      p.x_max = config.angle_edges_deg.back();
      p.series = by_bins(lr, config.angle_edges_deg, true, false);
      panels.push_back(std::move(p));
    }
    render::ChartOptions o;
    o.columns = 3;
    render::ChartFigure chart(o);
    render::write_png(chart.render(panels, "Door detection: recall by viewing angle"), dir / "recall_by_viewing_angle.png");
    files.push_back("figures/recall_by_viewing_angle.png");
  }
  {
    std::vector<std::string> levels;
    for (const auto& lr : e.levels) levels.push_back(lr.level.name);
    auto panel = [&](const std::string& title, const std::string& y, auto value, bool unit_range) {
      render::ChartPanel p;
      p.title = title;
      p.x_label = "camera-effect level";
      p.y_label = y;
      p.x_categories = levels;
      if (unit_range) {
        p.y_min = 0;
        p.y_max = 1;
      }
      const std::size_t n = e.levels.empty() ? 0 : e.levels.front().categories.size();
      for (std::size_t k = 0; k < n; ++k) {
        render::ChartSeries s;
        s.label = e.levels.front().categories[k].category.name;
        s.colour = series_colour(e.levels.front().categories[k].category);
        for (std::size_t l = 0; l < e.levels.size(); ++l)
          s.points.emplace_back(static_cast<double>(l), value(e.levels[l].categories[k]));
        p.series.push_back(std::move(s));
      }
      return p;
    };
    std::vector<render::ChartPanel> panels{
        panel("precision vs noise", "precision", [](const ev::CategoryResult& c) { return c.all.precision(); }, true),
        panel("recall vs noise", "recall", [](const ev::CategoryResult& c) { return c.all.recall(); }, true),
        panel("bearing error vs noise", "median |bearing error| (deg)",
              [](const ev::CategoryResult& c) { return c.bearing.median_abs * 180.0 / M_PI; }, false)};
    render::ChartFigure chart;
    render::write_png(chart.render(panels, "Door detection against camera effects"), dir / "error_vs_noise.png");
    files.push_back("figures/error_vs_noise.png");
  }
  return files;
}

void run_perceive(const PerceiveArgs& a) {
  const ev::Dataset dataset = ev::load_dataset(a.dataset);
  if (a.detector != "builtin")
    throw CLI::ValidationError("--detector", "'" + a.detector + "': only 'builtin' is built in (plug your own in "
                               "through perception::eval::Detector, docs/perception-datasets.md)");
  const std::filesystem::path out = a.out.empty() ? std::filesystem::path(a.dataset) : std::filesystem::path(a.out);
  prepare_out_dir(out);
  const world::OfficeModel rooms = dataset.detector_office();
  auto detector = std::make_shared<const perception::DoorDetector>(rooms, dataset.camera.intrinsics);
  ev::EvalConfig config;
  config.min_pixels_fraction = a.min_pixels_fraction;
  config.column_margin = a.column_margin;
  const auto started = std::chrono::steady_clock::now();
  const ev::Evaluation e = ev::evaluate_dataset(dataset, ev::builtin_detector(detector, dataset.camera), config, a.detector);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  write_atomically(out / "perception.json", ev::to_json(e, dataset));
  std::filesystem::create_directories(out / "figures");
  const std::vector<std::string> figures = write_figures(e, out / "figures");
  write_atomically(out / "perception.md", ev::report_markdown(e, dataset, figures));
  std::printf("evaluated detector '%s' on %zu images in %.2f s (%.0f images/s); wrote %s/{perception.json,perception.md,figures/}\n",
              a.detector.c_str(), dataset.images.size(), seconds, dataset.images.size() / std::max(seconds, 1e-9),
              out.string().c_str());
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
  cmd->add_option("--min-pixels-fraction", args->min_pixels_fraction,
                  "Doors smaller than this share of the image are optional")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--column-margin", args->column_margin, "Matching tolerance around a door's box, pixels")
      ->check(CLI::Range(0.0, 1000.0))->capture_default_str();
  cmd->callback([args] { run_perceive(*args); });
}

}  // namespace officebot::app
