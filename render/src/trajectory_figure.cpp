// The `trajectory` figure: runs drawn over render::TopDownFigure, as `officebot episode` draws its
// trajectory.png (segments coloured by the sub-goal active then, a legend entry per sub-goal).
#include "officebot/render/trajectory_figure.hpp"

#include <algorithm>
#include <stdexcept>

#include "officebot/lab/files.hpp"
#include "officebot/lab/run_path.hpp"
#include "officebot/render/png.hpp"
#include "officebot/sim/faults.hpp"
#include "officebot/trials/fault_params.hpp"
#include "officebot/trials/office_param.hpp"
#include "officebot/world/office.hpp"

namespace officebot::render {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// One colour per module label (the palette of officebot episode's figure, then four more: a
// planner episode of Table 1 runs up to 16 different sub-goals) ...
const world::Rgb kModuleColours[] = {
    {0.12f, 0.47f, 0.71f}, {1.00f, 0.50f, 0.05f}, {0.58f, 0.40f, 0.74f}, {0.84f, 0.15f, 0.16f},
    {0.17f, 0.63f, 0.17f}, {0.55f, 0.34f, 0.29f}, {0.89f, 0.47f, 0.76f}, {0.50f, 0.50f, 0.50f},
    {0.74f, 0.74f, 0.13f}, {0.09f, 0.75f, 0.81f}, {0.10f, 0.10f, 0.45f}, {0.60f, 0.00f, 0.30f},
};
// ... and one per run when colour_by: run (dark, saturated: readable over the pale room floors).
const world::Rgb kRunColours[] = {
    {0.84f, 0.15f, 0.16f}, {0.12f, 0.47f, 0.71f}, {0.17f, 0.55f, 0.17f}, {0.58f, 0.30f, 0.74f},
    {0.90f, 0.45f, 0.00f}, {0.10f, 0.10f, 0.10f}, {0.55f, 0.34f, 0.29f}, {0.00f, 0.55f, 0.55f},
};
constexpr world::Rgb kPathDark{0.1f, 0.1f, 0.1f};
constexpr std::size_t kMaxRuns = 8;

bool is_selector_word(const std::string& s) { return s == "min" || s == "median" || s == "max"; }

// A run selector: a trial index, or min / median / max of the metric.
void check_selector(const YamlDoc& doc, const YAML::Node& node) {
  if (!node.IsScalar()) doc.fail(node, "a run: expected min, median, max or a trial index");
  if (is_selector_word(node.Scalar())) return;
  const double v = doc.as_number(node, "a run (min, median, max or a trial index)");
  if (v < 0 || v != std::floor(v)) doc.fail(node, "a run: expected min, median, max or a trial index >= 0");
}

// The trial a selector picks among a variant's trials: the lab's rule for timeline figures
// (engine/lab/src/figures.cpp, representative(); not public, so repeated here): an index, or the
// min / median / max of `metric` sorted by value then index (ties go to the lower index); trials
// without a numeric metric are skipped; none numeric: the first trial.
const json* select_run(const json& selector, const std::vector<const json*>& mine, const std::string& metric) {
  if (mine.empty()) return nullptr;
  if (selector.is_number_integer()) {
    for (const json* t : mine) {
      if (t->at("index") == selector) return t;
    }
    return nullptr;
  }
  std::vector<std::pair<double, const json*>> ranked;
  for (const json* t : mine) {
    const json* m = lab::metric_at(t->at("metrics"), metric);
    if (m != nullptr && m->is_number()) ranked.emplace_back(m->get<double>(), t);
  }
  if (ranked.empty()) return mine.front();
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::string which = selector.get<std::string>();
  if (which == "min") return ranked.front().second;
  if (which == "max") return ranked.back().second;
  return ranked[(ranked.size() - 1) / 2].second;
}

std::string selector_text(const json& s) { return s.is_string() ? s.get<std::string>() : s.dump(); }

// "trial 12 (max): 4 -> 2, 5370 steps" (a failed delivery says so).
std::string run_label(const json& trial, const json& selector) {
  const json& m = trial.at("metrics");
  std::string s = "trial " + std::to_string(trial.at("index").get<int>());
  if (selector.is_string()) s += " (" + selector.get<std::string>() + ")";
  s += ":";
  if (m.contains("from") && m.contains("to") && m.at("from").is_number() && m.at("to").is_number()) {
    s += " " + std::to_string(m.at("from").get<int>()) + " -> " + std::to_string(m.at("to").get<int>()) + ",";
  }
  if (m.contains("steps") && m.at("steps").is_number()) s += " " + std::to_string(m.at("steps").get<long>()) + " steps";
  if (m.contains("success") && m.at("success").is_boolean() && !m.at("success").get<bool>()) s += ", failed";
  return s;
}

class TrajectoryFigure final : public lab::FigureMaker {
 public:
  explicit TrajectoryFigure(std::shared_ptr<trials::OfficeCatalogue> offices) : offices_(std::move(offices)) {}

  std::string_view type() const override { return "trajectory"; }

  void validate(const YamlDoc& doc, const YAML::Node& f) const override {
    doc.expect_map(f, {"id", "type", "title", "variant", "run", "runs", "colour_by", "metric"});
    if (f["variant"]) (void)doc.string(f, "variant");
    if (f["run"] && f["runs"]) doc.fail(f["runs"], "give 'run' (one run) or 'runs' (a list), not both");
    if (f["run"]) check_selector(doc, f["run"]);
    if (f["runs"]) {
      doc.expect_sequence(f["runs"], "runs: a list of runs (min, median, max or trial indices)");
      if (f["runs"].size() == 0 || f["runs"].size() > kMaxRuns) {
        doc.fail(f["runs"], "runs: expected 1 to " + std::to_string(kMaxRuns) + " runs");
      }
      for (const auto& r : f["runs"]) check_selector(doc, r);
    }
    if (f["colour_by"]) {
      const std::string c = doc.string(f, "colour_by");
      if (c != "module" && c != "run") doc.fail(f["colour_by"], "colour_by: expected module or run, got '" + c + "'");
    }
    if (f["metric"]) (void)doc.string(f, "metric");
  }

  void make(const lab::FigureInput& in, const fs::path& png) const override {
    const json& o = in.spec.options;
    if (in.trials.empty()) throw std::runtime_error("the experiment has no trials to draw");
    const std::string variant =
        o.contains("variant") ? o.at("variant").get<std::string>() : in.trials.front()->at("variant").get<std::string>();
    std::vector<const json*> mine;
    for (const json* t : in.trials) {
      if (t->at("variant") == variant) mine.push_back(t);
    }
    if (mine.empty()) throw std::runtime_error("no trial of variant '" + variant + "' to draw");
    json selectors = o.contains("runs") ? o.at("runs") : json::array({o.value("run", json("median"))});
    const std::string metric = o.value("metric", "steps");

    // The runs, each once, in the order the selectors name them.
    std::vector<std::pair<const json*, json>> runs;
    for (const json& s : selectors) {
      const json* t = select_run(s, mine, metric);
      if (t == nullptr) throw std::runtime_error("variant '" + variant + "' has no trial " + selector_text(s));
      if (std::none_of(runs.begin(), runs.end(), [&](const auto& r) { return r.first == t; })) runs.emplace_back(t, s);
    }
    const std::string colour_by = o.value("colour_by", runs.size() == 1 ? "module" : "run");

    std::vector<lab::RunPath> paths;
    for (const auto& [t, s] : runs) {
      const fs::path file = in.dir / "runs" / t->at("run").get<std::string>() / "path.json";
      if (!fs::is_regular_file(file)) {
        throw std::runtime_error("run " + t->at("run").get<std::string>() +
                                 " has no path.json (only the delivery and tasks kinds write one)");
      }
      paths.push_back(lab::RunPath::from_json(json::parse(lab::read_text(file))));
    }
    const lab::RunPath& first = paths.front();
    for (const auto& p : paths) {
      if (p.office_sha256 != first.office_sha256) throw std::runtime_error("the runs were made in different offices");
    }
    // A generated office is made again from the run's params (`officebot report` and `merge`
    // run where the process that ran the trials kept it is gone).
    if (const auto spec = trials::office_param(runs.front().first->value("params", json::object()))) (void)offices_->generated(*spec);
    const auto office_file = offices_->find(first.office_sha256);
    if (!office_file) {
      throw std::runtime_error("the office '" + first.office + "' of these runs (SHA-256 " + first.office_sha256.substr(0, 12) +
                               "...) is neither an office of this plan nor a shipped one: run the report where it is");
    }
    const world::OfficeModel office = world::load_office(*office_file);

    std::vector<render::Trajectory> drawn;
    std::vector<render::Trajectory> legend;
    // Module colours by label, in order of first appearance over the runs.
    std::vector<std::string> seen;
    auto colour_of = [&](const std::string& label) {
      auto it = std::find(seen.begin(), seen.end(), label);
      if (it == seen.end()) it = seen.insert(seen.end(), label);
      return kModuleColours[static_cast<std::size_t>(it - seen.begin()) % std::size(kModuleColours)];
    };
    for (std::size_t r = 0; r < paths.size(); ++r) {
      const lab::RunPath& p = paths[r];
      render::Trajectory t;
      t.label = run_label(*runs[r].first, runs[r].second);
      t.points = p.points;
      if (colour_by == "run") {
        t.colour = kRunColours[r % std::size(kRunColours)];
      } else {
        t.colour = paths.size() == 1 ? kPathDark : kRunColours[r % std::size(kRunColours)];
        for (int m : p.module) {
          t.segment_colours.push_back(m < 0 || static_cast<std::size_t>(m) >= p.labels.size() ? kPathDark
                                                                                               : colour_of(p.labels[m]));
        }
      }
      drawn.push_back(std::move(t));
    }
    if (colour_by == "module") {
      // One entry per sub-goal label; a single run's entries say the step each started.
      for (const auto& label : seen) {
        std::string text = label;
        if (paths.size() == 1) {
          const auto& p = paths.front();
          const auto k = static_cast<std::size_t>(std::find(p.labels.begin(), p.labels.end(), label) - p.labels.begin());
          if (k < p.starts.size()) text += " (step " + std::to_string(p.starts[k]) + ")";
        }
        legend.push_back({text, {}, colour_of(label), {}});
      }
    }
    for (auto& l : legend) drawn.push_back(std::move(l));
    // The office as the runs had it: with the box of a blocked_corridor fault (the first run's).
    world::SceneState scene;
    const json& params = runs.front().first->value("params", json::object());
    if (params.contains("faults") && params.at("faults").contains("blocked_corridor")) {
      trials::FaultContext context;
      const sim::FaultConfig faults = trials::fault_config(json{{"blocked_corridor", params.at("faults").at("blocked_corridor")}}, office, context);
      if (faults.block) {
        const world::ObstacleSpec box = sim::box_spec(*faults.block, office);
        scene.obstacles.push_back({box.shape, box.pose, box.half_extents, box.colour});
      }
    }
    render::TopDownFigure figure(office, trajectory_figure_options());
    render::write_png(scene.obstacles.empty() ? figure.render(drawn, in.spec.title) : figure.render(drawn, scene, in.spec.title), png);
  }

 private:
  std::shared_ptr<trials::OfficeCatalogue> offices_;
};

}  // namespace

TopDownOptions trajectory_figure_options() {
  TopDownOptions o;
  o.legend_width = 420;
  return o;
}

std::unique_ptr<lab::FigureMaker> make_trajectory_figure(std::shared_ptr<trials::OfficeCatalogue> offices) {
  return std::make_unique<TrajectoryFigure>(std::move(offices));
}

}  // namespace officebot::render
