#include "officebot/lab/tables.hpp"

#include <cmath>
#include <cstdio>
#include <map>

#include "officebot/lab/stats.hpp"

namespace officebot::lab {
namespace {

using nlohmann::json;

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::vector<const json*> trials_of(const std::vector<json>& trials, const std::string& experiment) {
  std::vector<const json*> out;
  for (const auto& t : trials) {
    if (t.at("experiment") == experiment) out.push_back(&t);
  }
  return out;
}

json summary_row(const std::string& variant, const Summary& s) {
  return {{"variant", variant},       {"n", s.n},
          {"mean", num(s.mean)},       {"sd", num(s.sd)},
          {"ci_low", num(s.ci_low)},   {"ci_high", num(s.ci_high)},
          {"min", num(s.min)},         {"median", num(s.median)},
          {"p90", num(s.p90)},         {"max", num(s.max)}};
}

json compare_table(const TableSpec& t, const std::vector<const json*>& trials) {
  json out = json::object();
  out["rows"] = json::array();
  for (const auto& v : t.variants) {
    const MetricValues m = metric_values(trials, v, t.metric);
    json row = summary_row(v, summarize(m.value, t.confidence));
    const json paper = t.paper.is_object() && t.paper.contains(v) ? t.paper.at(v) : json(nullptr);
    row["paper"] = paper;
    if (paper.is_number() && row["mean"].is_number()) {
      const double ours = row["mean"].get<double>(), theirs = paper.get<double>();
      row["difference"] = num(ours - theirs);
      row["difference_percent"] = num(theirs != 0 ? 100 * (ours - theirs) / theirs : NAN);
    } else {
      row["difference"] = nullptr;
      row["difference_percent"] = nullptr;
    }
    out["rows"].push_back(std::move(row));
  }
  // The reduction from baseline to treatment; paired on the trial index (shared seeds).
  const MetricValues b = metric_values(trials, t.baseline, t.metric);
  const MetricValues x = metric_values(trials, t.treatment, t.metric);
  std::vector<double> bv, xv;
  if (t.paired) {
    std::map<int, double> by_index;
    for (std::size_t i = 0; i < x.index.size(); ++i) by_index[x.index[i]] = x.value[i];
    for (std::size_t i = 0; i < b.index.size(); ++i) {
      if (auto it = by_index.find(b.index[i]); it != by_index.end()) {
        bv.push_back(b.value[i]);
        xv.push_back(it->second);
      }
    }
  } else {
    bv = b.value;
    xv = x.value;
  }
  const Reduction r = reduction(bv, xv, t.paired, t.confidence);
  json red = {{"baseline", t.baseline},
              {"treatment", t.treatment},
              {"paired", t.paired},
              {"n_baseline", r.n_baseline},
              {"n_treatment", r.n_treatment},
              {"df", num(r.df)},
              {"difference", num(r.difference)},
              {"difference_low", num(r.difference_low)},
              {"difference_high", num(r.difference_high)},
              {"percent", num(100 * r.relative)},
              {"percent_low", num(100 * r.relative_low)},
              {"percent_high", num(100 * r.relative_high)}};
  // The paper's reduction: as given, or from its two means.
  double paper_percent = NAN;
  if (t.paper.is_object()) {
    if (t.paper.contains("reduction_percent")) {
      paper_percent = t.paper.at("reduction_percent").get<double>();
    } else if (t.paper.contains(t.baseline) && t.paper.contains(t.treatment)) {
      const double pb = t.paper.at(t.baseline).get<double>(), pt = t.paper.at(t.treatment).get<double>();
      if (pb != 0) paper_percent = 100 * (1 - pt / pb);
    }
  }
  red["paper_percent"] = num(paper_percent);
  red["difference_points"] = num(100 * r.relative - paper_percent);
  out["reduction"] = std::move(red);
  return out;
}

json summary_table(const TableSpec& t, const std::vector<const json*>& trials) {
  json out = json::object();
  out["rows"] = json::array();
  for (const auto& v : t.variants) {
    const MetricValues m = metric_values(trials, v, t.metric);
    json row = summary_row(v, summarize(m.value, t.confidence));
    json paper = t.paper.is_object() && t.paper.contains(v) ? t.paper.at(v) : json(nullptr);
    row["paper"] = paper;
    for (const char* k : {"min", "mean", "max"}) {
      const std::string key = std::string("difference_") + k;
      row[key] = paper.is_object() && paper.contains(k) && row[k].is_number()
                     ? num(row[k].get<double>() - paper.at(k).get<double>())
                     : json(nullptr);
    }
    out["rows"].push_back(std::move(row));
  }
  return out;
}

// How a set of trials repeated over several seeds varies: each variant (one seed each) gives its
// min / mean / max; across the variants, the mean, sd, lowest and highest of each of those three;
// and all the trials pooled.
json spread_table(const TableSpec& t, const Experiment& e, const std::vector<const json*>& trials) {
  json out = json::object();
  out["rows"] = json::array();
  std::map<std::string, std::vector<double>> per_stat;
  std::vector<double> pooled;
  for (const auto& v : t.variants) {
    const MetricValues m = metric_values(trials, v, t.metric);
    const Summary s = summarize(m.value, t.confidence);
    json row = summary_row(v, s);
    const Variant* var = e.variant(v);
    row["seed"] = var != nullptr ? var->seed.value_or(e.seed) : e.seed;
    out["rows"].push_back(std::move(row));
    if (s.n == 0) continue;
    per_stat["min"].push_back(s.min);
    per_stat["mean"].push_back(s.mean);
    per_stat["max"].push_back(s.max);
    pooled.insert(pooled.end(), m.value.begin(), m.value.end());
  }
  out["across"] = json::array();
  for (const char* k : {"min", "mean", "max"}) {
    const Summary a = summarize(per_stat[k], t.confidence);
    const json paper = t.paper.is_object() && t.paper.contains(k) ? t.paper.at(k) : json(nullptr);
    out["across"].push_back({{"statistic", k},
                             {"sets", a.n},
                             {"mean", num(a.mean)},
                             {"sd", num(a.sd)},
                             {"low", num(a.min)},
                             {"high", num(a.max)},
                             {"paper", paper}});
  }
  out["pooled"] = summary_row("all", summarize(pooled, t.confidence));
  return out;
}

std::string category(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

json outcomes_table(const TableSpec& t, const std::vector<const json*>& trials) {
  json out = json::object();
  out["rows"] = json::array();
  json values = json::array();
  std::map<std::string, int> all;
  for (const auto& v : t.variants) {
    json counts = json::object();
    std::size_t n = 0;
    for (const json* trial : trials) {
      if (trial->at("variant") != v) continue;
      const json* m = metric_at(trial->at("metrics"), t.metric);
      if (m == nullptr) continue;
      const std::string c = category(*m);
      counts[c] = counts.value(c, 0) + 1;
      all[c] = 1;
      ++n;
    }
    json paper = t.paper.is_object() && t.paper.contains(v) ? t.paper.at(v) : json(nullptr);
    out["rows"].push_back({{"variant", v}, {"n", n}, {"counts", counts}, {"paper", paper}});
  }
  for (const auto& [c, unused] : all) values.push_back(c);
  out["values"] = values;
  return out;
}

}  // namespace

MetricValues metric_values(const std::vector<const json*>& trials, const std::string& variant,
                           const std::string& metric) {
  MetricValues out;
  for (const json* t : trials) {
    if (t->at("variant") != variant) continue;
    const json* m = metric_at(t->at("metrics"), metric);
    if (m == nullptr) continue;
    double v = 0;
    if (m->is_boolean()) {
      v = m->get<bool>() ? 1 : 0;
    } else if (m->is_number()) {
      v = m->get<double>();
    } else {
      continue;
    }
    out.index.push_back(t->at("index").get<int>());
    out.value.push_back(v);
  }
  return out;
}

json compute_tables(const Plan& plan, const std::vector<json>& trials) {
  json out = json::array();
  for (const auto& e : plan.experiments) {
    const auto mine = trials_of(trials, e.name);
    for (const auto& t : e.tables) {
      json table = t.type == "compare"   ? compare_table(t, mine)
                   : t.type == "summary" ? summary_table(t, mine)
                   : t.type == "spread"  ? spread_table(t, e, mine)
                                         : outcomes_table(t, mine);
      table["id"] = t.id;
      table["title"] = t.title;
      table["type"] = t.type;
      table["experiment"] = e.name;
      table["metric"] = t.metric;
      table["confidence"] = t.confidence;
      if (t.decimals != 1) table["decimals"] = t.decimals;
      out.push_back(std::move(table));
    }
  }
  return out;
}

std::string format_number(double value, int decimals) {
  if (!std::isfinite(value)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos && s.front() == '-') s.erase(0, 1);  // no "-0.0"
  return s;
}

std::string format_number(const json& value, int decimals) {
  if (!value.is_number()) return "n/a";
  return format_number(value.get<double>(), decimals);
}

}  // namespace officebot::lab
