#include "figures.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "officebot/lab/charts.hpp"
#include "officebot/lab/files.hpp"
#include "officebot/lab/stats.hpp"
#include "officebot/lab/tables.hpp"

namespace officebot::lab::detail {
namespace {

using nlohmann::json;

std::vector<std::string> variants_of(const FigureSpec& f) {
  std::vector<std::string> out;
  if (f.options.contains("variants")) {
    for (const auto& v : f.options.at("variants")) out.push_back(v.get<std::string>());
  }
  return out;
}

std::string label_of(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// Parses one CSV line (RFC 4180 quoting).
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

// The trial's timeline events; with `only` (the figure's `events`), those whose label contains
// one of its texts.
std::vector<charts::Event> timeline_events(const json& trial, const json& only = json()) {
  std::vector<charts::Event> out;
  const json* t = metric_at(trial.at("metrics"), "timeline.events");
  if (t == nullptr || !t->is_array()) return out;
  for (const auto& e : *t) {
    const std::string label = label_of(e.at(1));
    const bool keep = !only.is_array() || std::any_of(only.begin(), only.end(), [&](const json& o) {
                        return label.find(o.get<std::string>()) != std::string::npos;
                      });
    if (keep) out.push_back({e.at(0).get<double>(), label});
  }
  return out;
}

std::vector<charts::Segment> timeline_segments(const json& trial) {
  std::vector<charts::Segment> out;
  const json* t = metric_at(trial.at("metrics"), "timeline.segments");
  if (t == nullptr || !t->is_array()) return out;
  for (const auto& s : *t) {
    out.push_back({s.at(0).get<double>(), s.at(1).get<double>(), label_of(s.at(2)), s.size() > 3 ? label_of(s.at(3)) : ""});
  }
  return out;
}

std::string run_label(const json& trial) {
  return trial.at("variant").get<std::string>() + ", trial " + std::to_string(trial.at("index").get<int>());
}

}  // namespace

const json* representative(const FigureSpec& f, const std::vector<const json*>& trials) {
  const std::string variant = f.options.value("variant", "");
  std::vector<const json*> mine;
  for (const json* t : trials) {
    if (t->at("variant") == variant) mine.push_back(t);
  }
  if (mine.empty()) return nullptr;
  const json run = f.options.value("run", json("median"));
  if (run.is_number_integer()) {
    for (const json* t : mine) {
      if (t->at("index") == run) return t;
    }
    return nullptr;
  }
  const std::string metric = f.options.value("metric", "steps");
  std::vector<std::pair<double, const json*>> ranked;
  for (const json* t : mine) {
    const json* m = metric_at(t->at("metrics"), metric);
    if (m != nullptr && m->is_number()) ranked.emplace_back(m->get<double>(), t);
  }
  if (ranked.empty()) return mine.front();
  // Sorted by value, then by index (stable): the choice never depends on run order.
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::string which = run.get<std::string>();
  if (which == "min") return ranked.front().second;
  if (which == "max") return ranked.back().second;
  return ranked[(ranked.size() - 1) / 2].second;
}

namespace {

// `bars`: the mean of a metric per variant with its CI, beside the paper's (from a table).
void bars_figure(const FigureSpec& f, const FigureInput& input, const std::filesystem::path& png) {
  const auto& trials = input.trials;
  charts::Bars bars;
  bars.title = f.title;
  const std::string metric = f.options.at("metric").get<std::string>();
  bars.ylabel = f.options.value("ylabel", metric + " (mean, 95 % CI)");
  json paper;
  if (f.options.contains("paper")) {
    for (const auto& t : input.results.at("tables")) {
      if (t.at("id") == f.options.at("paper")) {
        for (const auto& row : t.at("rows")) {
          paper[row.at("variant").get<std::string>()] =
              row.at("paper").is_object() ? row.at("paper").value("mean", json()) : row.at("paper");
        }
      }
    }
  }
  for (const auto& v : variants_of(f)) {
    const Summary s = summarize(metric_values(trials, v, metric).value);
    bars.labels.push_back(v);
    bars.mean.push_back(s.mean);
    bars.low.push_back(s.ci_low);
    bars.high.push_back(s.ci_high);
    bars.paper.push_back(paper.contains(v) && paper.at(v).is_number() ? paper.at(v).get<double>() : NAN);
  }
  bars.paper_label = "paper (Yoon & Cho 2012)";
  charts::bar_chart(png, bars);
}

// `heatmap`: the mean of a metric over a 2-D sweep.
void heatmap_figure(const FigureSpec& f, const FigureInput& input, const std::filesystem::path& png) {
  const auto& trials = input.trials;
  const std::string metric = f.options.at("metric").get<std::string>();
  const std::string x = f.options.at("x").get<std::string>(), y = f.options.at("y").get<std::string>();
  const auto selected = variants_of(f);
  std::vector<std::string> xs, ys;
  std::map<std::pair<std::string, std::string>, std::vector<double>> cells;
  for (const auto& e : input.results.at("plan").at("experiments")) {
    for (const auto& v : e.at("variants")) {
      const std::string name = v.at("name").get<std::string>();
      if (std::find(selected.begin(), selected.end(), name) == selected.end() || !v.at("sweep").contains(x) ||
          !v.at("sweep").contains(y) || trials.empty() || trials.front()->at("experiment") != e.at("name")) {
        continue;
      }
      const std::string xl = label_of(v.at("sweep").at(x)), yl = label_of(v.at("sweep").at(y));
      if (std::find(xs.begin(), xs.end(), xl) == xs.end()) xs.push_back(xl);
      if (std::find(ys.begin(), ys.end(), yl) == ys.end()) ys.push_back(yl);
      auto values = metric_values(trials, name, metric).value;
      auto& cell = cells[{xl, yl}];
      cell.insert(cell.end(), values.begin(), values.end());
    }
  }
  charts::Heatmap map{f.title, x, y, "mean " + metric, xs, ys, {}};
  for (const auto& yl : ys) {
    std::vector<double> row;
    for (const auto& xl : xs) row.push_back(summarize(cells[{xl, yl}]).mean);
    map.values.push_back(std::move(row));
  }
  charts::heatmap_chart(png, map);
}

// `trace`: columns of the trial's trace.csv against its x column, module changes as markers.
void trace_figure(const FigureSpec& f, const FigureInput& input, const json* trial, const std::vector<charts::Segment>& segments,
                  const std::filesystem::path& png) {
  const auto csv = input.dir / "runs" / trial->at("run").get<std::string>() / "trace.csv";
  std::istringstream in(read_text(csv));
  std::string line;
  std::getline(in, line);
  const auto header = csv_fields(line);
  const std::string xcol = f.options.value("x", "step");
  auto column = [&](const std::string& name) -> std::size_t {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error(csv.filename().string() + " has no column '" + name + "'");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t xi = column(xcol);
  std::vector<charts::Line> lines;
  std::vector<std::size_t> idx;
  for (const auto& c : f.options.at("columns")) {
    idx.push_back(column(c.get<std::string>()));
    lines.push_back({c.get<std::string>(), {}, {}});
}
while (std::getline(in, line)) {
  const auto fields = csv_fields(line);
  if (fields.size() != header.size()) continue;
  const double xv = std::strtod(fields[xi].c_str(), nullptr);
  for (std::size_t k = 0; k < idx.size(); ++k) {
    char* end = nullptr;
    const double v = std::strtod(fields[idx[k]].c_str(), &end);
    if (end == fields[idx[k]].c_str()) continue;
    lines[k].x.push_back(xv);
    lines[k].y.push_back(v);
  }
}
std::vector<charts::Event> markers;
for (const auto& s : segments) markers.push_back({s.start, s.label});
charts::line_chart(png, f.title + " - " + run_label(*trial), xcol, f.options.value("ylabel", ""), lines, markers);
}

}  // namespace

void draw_figure(const FigureSpec& f, const FigureInput& input, const Registry& registry, const std::filesystem::path& png) {
  const auto& trials = input.trials;
  if (f.type == "bars") {
    bars_figure(f, input, png);
  } else if (f.type == "histogram") {
    const std::string metric = f.options.at("metric").get<std::string>();
    std::vector<charts::Series> series;
    for (const auto& v : variants_of(f)) series.push_back({v, metric_values(trials, v, metric).value});
    charts::histogram_chart(png, f.title, f.options.value("xlabel", metric), series, f.options.value("bins", 10));
  } else if (f.type == "heatmap") {
    heatmap_figure(f, input, png);
  } else if (f.type == "timeline" || f.type == "trace") {
    const json* trial = representative(f, trials);
    if (trial == nullptr) throw std::runtime_error("no trial of variant '" + f.options.value("variant", "") + "' to show");
    const auto segments = timeline_segments(*trial);
    if (f.type == "timeline") {
      if (segments.empty()) throw std::runtime_error("the trial's metrics hold no timeline.segments");
      charts::timeline_chart(png, f.title + " - " + run_label(*trial), "step", segments,
                             timeline_events(*trial, f.options.value("events", json())));
      return;
    }
    trace_figure(f, input, trial, segments, png);
  } else if (const FigureMaker* maker = registry.figure(f.type)) {
    maker->make(input, png);
  } else {
    throw std::runtime_error("no figure maker for type '" + f.type + "' is registered in this program");
  }
}

}  // namespace officebot::lab::detail
