// Loading experiment files (format officebot-experiment/1) into a Plan.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "json_yaml.hpp"
#include "officebot/core/rng.hpp"
#include "officebot/lab/files.hpp"
#include "officebot/lab/kind.hpp"
#include "officebot/lab/spec.hpp"

namespace officebot::lab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "officebot-experiment";
// A plan larger than this is a mistake (a sweep of long lists, a stray zero), not a study: it is
// refused at load rather than enumerated.
constexpr std::size_t kMaxVariants = 10'000;     // per experiment, after crossing with the sweep
constexpr std::size_t kMaxTrials = 1'000'000;    // in the whole plan
const std::vector<std::string> kAssetKeys = {"office", "robot", "modules", "planner", "library"};
const std::vector<std::string> kLabFigures = {"bars", "histogram", "heatmap", "timeline", "trace"};

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// A seed (the experiment's, a variant's or a sweep's value): an integer in [0, 2^53], which a
// YAML number and results.json both hold exactly.
std::uint64_t seed_value(const YamlDoc& doc, const YAML::Node& node) {
  const double v = doc.as_number(node, "a seed (an integer >= 0)");
  if (v < 0 || v != std::floor(v) || v > 9007199254740992.0) {
    doc.fail(node, "a seed must be an integer in [0, 2^53]");
  }
  return static_cast<std::uint64_t>(v);
}

struct Loader {
  const Registry& registry;
  fs::path top_folder;
  Plan plan;
  std::vector<fs::path> stack;  // include chain, for cycles
  std::set<std::string> hashed;
  std::map<std::string, std::string> table_owner, figure_owner, experiment_owner;

  std::string relative(const fs::path& p) const {
    const auto rel = fs::weakly_canonical(p).lexically_relative(fs::weakly_canonical(top_folder));
    return rel.empty() ? p.generic_string() : rel.generic_string();
  }

  void hash(const fs::path& p) {
    const std::string rel = relative(p);
    if (!hashed.insert(rel).second) return;
    plan.files.push_back({rel, sha256_file(p)});
  }

  // Every string parameter that names an existing file is hashed into the provenance.
  void hash_param_files(const json& j, const fs::path& folder) {
    if (j.is_object() || j.is_array()) {
      for (const auto& v : j) hash_param_files(v, folder);
    } else if (j.is_string()) {
      const std::string s = j.get<std::string>();
      if (s.empty() || s.size() > 4096) return;
      std::error_code ec;
      const fs::path p = folder / s;
      if (fs::is_regular_file(p, ec)) hash(p);
    }
  }

  void load(const fs::path& file) {
    const auto canon = fs::weakly_canonical(file);
    if (std::find(stack.begin(), stack.end(), canon) != stack.end()) {
      std::string chain;
      for (const auto& s : stack) chain += s.filename().string() + " -> ";
      throw LoadError({file.string(), 0, 0}, "include cycle: " + chain + file.filename().string());
    }
    stack.push_back(canon);
    const YamlDoc doc = YamlDoc::load(file);
    hash(file);
    const YAML::Node& root = doc.root();
    doc.expect_map(root, {"format", "name", "description", "include", "office", "robot", "modules", "planner",
                          "library", "kind", "params", "variants", "sweep", "seed", "repetitions", "paper", "tables",
                          "figures", "discussion"});
    doc.expect_format(kFormat, 1);
    const bool top = stack.size() == 1;
    const std::string name = doc.string_or(root, "name", file.stem().string());
    if (top) {
      plan.name = name;
      plan.description = doc.string_or(root, "description", "");
      if (!is_safe_name(plan.name)) doc.fail(root["name"] ? root["name"] : root, "name '" + plan.name + "': " + kNameRule);
    }
    if (root["include"]) {
      const YAML::Node inc = root["include"];
      doc.expect_sequence(inc, "include: a list of experiment files");
      for (const auto& item : inc) {
        const fs::path p = doc.folder() / doc.as_string(item, "an experiment file path");
        std::error_code ec;
        if (!fs::is_regular_file(p, ec)) doc.fail(item, "included file '" + p.string() + "' does not exist");
        if (std::find(stack.begin(), stack.end(), fs::weakly_canonical(p)) != stack.end()) {
          std::string chain;
          for (const auto& f : stack) chain += f.filename().string() + " -> ";
          doc.fail(item, "include cycle: " + chain + p.filename().string());
        }
        load(p);
      }
    }
    if (root["kind"]) {
      load_experiment(doc, file, name);
    } else {
      for (const char* k : {"params", "variants", "sweep", "seed", "repetitions", "tables", "figures", "paper"}) {
        if (root[k]) doc.fail(root[k], std::string("'") + k + "' needs a 'kind' (this file only includes others)");
      }
      if (!root["include"]) doc.fail(root, "an experiment file needs a 'kind' (what each trial runs) or an 'include' list");
    }
    stack.pop_back();
  }

  static constexpr const char* kNameRule =
      "names are 1-100 characters of letters, digits and . _ @ = , + - and do not start with '.'";

  void load_experiment(const YamlDoc& doc, const fs::path& file, const std::string& name) {
    const YAML::Node& root = doc.root();
    Experiment e;
    e.name = name;
    if (!is_safe_name(e.name)) doc.fail(root["name"] ? root["name"] : root, "experiment name '" + e.name + "': " + kNameRule);
    if (auto it = experiment_owner.find(e.name); it != experiment_owner.end()) {
      doc.fail(root["name"] ? root["name"] : root, "experiment name '" + e.name + "' is already used by " + it->second);
    }
    experiment_owner[e.name] = doc.file();
    e.description = doc.string_or(root, "description", "");
    e.discussion = doc.string_or(root, "discussion", "");
    e.file = relative(file);
    e.folder = doc.folder();
    for (const auto& key : kAssetKeys) {
      if (!root[key]) continue;
      const fs::path p = doc.folder() / doc.string(root, key);
      std::error_code ec;
      if (!fs::exists(p, ec)) doc.fail(root[key], key + " file '" + p.string() + "' does not exist");
      if (fs::is_regular_file(p, ec)) hash(p);
      e.assets[key] = p;
    }
    e.kind = doc.string(root, "kind");
    const TrialKind* kind = registry.kind(e.kind);
    if (kind == nullptr) {
      doc.fail(root["kind"], "unknown trial kind '" + e.kind + "' (registered: " + join(registry.kind_names()) + ")");
    }
    e.seed = root["seed"] ? seed_value(doc, root["seed"]) : 1;
    e.repetitions = static_cast<int>(doc.number_in_or(root, "repetitions", 1, 1000000, 1));
    if (root["repetitions"] && doc.integer(root, "repetitions") != e.repetitions) {
      doc.fail(root["repetitions"], "repetitions must be an integer");
    }

    YAML::Node params = root["params"] ? root["params"] : YAML::Node(YAML::NodeType::Map);
    if (!params.IsMap()) doc.fail(params, "params: expected a map of the kind's parameters");
    e.params = detail::to_json(params);

    // Listed variants (default: one, "default"), each possibly crossed with the sweep's grid.
    struct Raw {
      std::string name, description;
      YAML::Node overrides, mark;
      json sweep = json::object();
      std::optional<std::uint64_t> seed;
    };
    std::vector<Raw> raws;
    if (root["variants"]) {
      const YAML::Node vs = root["variants"];
      doc.expect_sequence(vs, "variants: a list of {name, description, params}");
      if (vs.size() == 0) doc.fail(vs, "variants: the list is empty");
      for (const auto& v : vs) {
        doc.expect_map(v, {"name", "description", "params", "seed"});
        // A fresh node (not the invalid one a missing key gives), so that it can be assigned later.
        YAML::Node overrides;
        if (v["params"]) overrides.reset(v["params"]);
        Raw r{doc.string(v, "name"), doc.string_or(v, "description", ""), overrides, static_cast<const YAML::Node&>(v),
              json::object(), std::nullopt};
        if (v["seed"]) r.seed = seed_value(doc, v["seed"]);
        if (!is_safe_name(r.name)) doc.fail(v["name"], "variant name '" + r.name + "': " + kNameRule);
        if (!r.overrides.IsNull() && !r.overrides.IsMap()) doc.fail(r.overrides, "params: expected a map of overrides");
        raws.push_back(std::move(r));
      }
    } else {
      raws.push_back({"default", "", YAML::Node(), root, json::object(), std::nullopt});
    }
    if (root["sweep"]) {
      const YAML::Node sweep = root["sweep"];
      if (!sweep.IsMap() || sweep.size() == 0) doc.fail(sweep, "sweep: expected a map of parameter path -> list of values");
      std::size_t cells = raws.size();
      for (const auto& kv : sweep) {
        doc.expect_sequence(kv.second, "a sweep's values: a non-empty list");
        if (kv.second.size() == 0) doc.fail(kv.second, "a sweep's values: the list is empty");
        cells *= kv.second.size();
        if (cells > kMaxVariants) {
          doc.fail(kv.second, "the sweep makes more than " + std::to_string(kMaxVariants) +
                                  " variants (variants x the product of the lists' lengths)");
        }
      }
      std::vector<Raw> crossed;
      for (const auto& base : raws) {
        std::vector<Raw> grid{base};
        for (const auto& kv : sweep) {
          const std::string path = kv.first.as<std::string>();
          std::vector<Raw> next;
          for (const auto& g : grid) {
            for (const auto& value : kv.second) {
              Raw r = g;
              if (path == "seed") {
                // Not a parameter: the variant's own experiment seed (the same trials, other draws).
                r.seed = seed_value(doc, value);
              } else {
                YAML::Node ov(YAML::NodeType::Map);
                detail::set_path(ov, path, value);
                // reset() rebinds the handle; operator= would write through it into the shared node.
                r.overrides.reset(detail::merge(g.overrides ? g.overrides : YAML::Node(YAML::NodeType::Map), ov));
              }
              const std::string text = value.IsScalar() ? value.Scalar() : std::to_string(next.size());
              r.name += (r.sweep.empty() ? "@" : ",") + path + "=" + text;
              r.sweep[path] = detail::to_json(value);
              r.mark.reset(static_cast<const YAML::Node&>(value));
              next.push_back(std::move(r));
            }
          }
          grid = std::move(next);
        }
        for (auto& g : grid) crossed.push_back(std::move(g));
      }
      raws = std::move(crossed);
    }
    std::set<std::string> seen;
    for (const auto& r : raws) {
      if (!seen.insert(r.name).second) doc.fail(r.mark, "variant '" + r.name + "' is defined twice");
      if (!is_safe_name(r.name)) doc.fail(r.mark, "variant name '" + r.name + "': " + kNameRule);
      const YAML::Node merged = detail::merge(params, r.overrides);
      kind->validate(doc, merged, e);
      Variant v{r.name, r.description, detail::to_json(merged), r.sweep, r.seed};
      if (v.params.is_null()) v.params = json::object();
      hash_param_files(v.params, e.folder);
      e.variants.push_back(std::move(v));
    }
    std::size_t trials = e.variants.size() * static_cast<std::size_t>(e.repetitions);
    for (const auto& other : plan.experiments) trials += other.variants.size() * static_cast<std::size_t>(other.repetitions);
    if (trials > kMaxTrials) {
      doc.fail(root["repetitions"] ? root["repetitions"] : root,
               "the plan would have " + std::to_string(trials) + " trials; at most " + std::to_string(kMaxTrials) +
                   " (variants x repetitions, summed over the experiments)");
    }

    load_tables(doc, e);
    load_figures(doc, e);
    plan.experiments.push_back(std::move(e));
  }

  void need_variant(const YamlDoc& doc, const YAML::Node& node, const Experiment& e, const std::string& v) const {
    if (e.variant(v) == nullptr) {
      std::vector<std::string> names;
      for (const auto& x : e.variants) names.push_back(x.name);
      doc.fail(node, "unknown variant '" + v + "' (variants: " + join(names) + ")");
    }
  }

  std::vector<std::string> variant_list(const YamlDoc& doc, const YAML::Node& map, const Experiment& e) const {
    std::vector<std::string> out;
    if (!map["variants"]) {
      for (const auto& v : e.variants) out.push_back(v.name);
      return out;
    }
    doc.expect_sequence(map["variants"], "variants: a list of variant names");
    for (const auto& item : map["variants"]) {
      out.push_back(doc.as_string(item, "a variant name"));
      need_variant(doc, item, e, out.back());
    }
    return out;
  }

  void load_tables(const YamlDoc& doc, Experiment& e) {
    const YAML::Node& root = doc.root();
    std::set<std::string> ids;
    if (root["tables"]) {
      doc.expect_sequence(root["tables"], "tables: a list of tables");
      for (const auto& t : root["tables"]) {
        doc.expect_map(t, {"id", "title", "type", "metric", "variants", "baseline", "treatment", "paired", "confidence",
                           "decimals"});
        TableSpec s;
        s.id = doc.string(t, "id");
        if (!is_safe_name(s.id)) doc.fail(t["id"], "table id '" + s.id + "': " + kNameRule);
        if (auto it = table_owner.find(s.id); it != table_owner.end()) {
          doc.fail(t["id"], "table id '" + s.id + "' is already used in " + it->second);
        }
        table_owner[s.id] = doc.file();
        ids.insert(s.id);
        s.title = doc.string_or(t, "title", s.id);
        s.type = doc.string(t, "type");
        if (s.type != "compare" && s.type != "summary" && s.type != "outcomes" && s.type != "spread") {
          doc.fail(t["type"], "unknown table type '" + s.type + "' (expected compare, summary, outcomes or spread)");
        }
        s.metric = doc.string(t, "metric");
        s.variants = variant_list(doc, t, e);
        if (s.type == "compare") {
          s.baseline = doc.string(t, "baseline");
          need_variant(doc, t["baseline"], e, s.baseline);
          s.treatment = doc.string(t, "treatment");
          need_variant(doc, t["treatment"], e, s.treatment);
          if (s.baseline == s.treatment) doc.fail(t["treatment"], "treatment and baseline are the same variant");
          if (!t["variants"]) s.variants = {s.baseline, s.treatment};
        } else if (s.type == "spread" && s.variants.size() < 2) {
          doc.fail(t["variants"] ? t["variants"] : t["type"],
                   "a spread table needs at least two variants (the same trials under other seeds)");
        }
        if (s.type != "compare") {
          for (const char* k : {"baseline", "treatment", "paired"}) {
            if (t[k]) doc.fail(t[k], std::string("'") + k + "' is for compare tables only");
          }
        }
        s.paired = doc.boolean_or(t, "paired", true);
        s.confidence = doc.number_in_or(t, "confidence", 0.5, 0.999, 0.95);
        const double decimals = doc.number_in_or(t, "decimals", 0, 6, 1);
        if (decimals != std::floor(decimals)) doc.fail(t["decimals"], "decimals: expected an integer in 0..6");
        if (t["decimals"] && s.type != "summary") doc.fail(t["decimals"], "'decimals' is for summary tables only");
        s.decimals = static_cast<int>(decimals);
        e.tables.push_back(std::move(s));
      }
    }
    // paper: the paper's numbers, keyed by table id.
    if (root["paper"]) {
      const YAML::Node paper = root["paper"];
      if (!paper.IsMap()) doc.fail(paper, "paper: expected a map of table id -> the paper's numbers");
      for (const auto& kv : paper) {
        const auto id = kv.first.as<std::string>();
        auto it = std::find_if(e.tables.begin(), e.tables.end(), [&](const TableSpec& s) { return s.id == id; });
        if (it == e.tables.end()) doc.fail(kv.first, "paper: no table '" + id + "' in this file");
        check_paper(doc, kv.second, *it, e);
        it->paper = detail::to_json(kv.second);
      }
    }
  }

  void check_paper(const YamlDoc& doc, const YAML::Node& node, const TableSpec& t, const Experiment& e) const {
    if (!node.IsMap()) doc.fail(node, "paper." + t.id + ": expected a map");
    for (const auto& kv : node) {
      const auto key = kv.first.as<std::string>();
      if (key == "source" || key == "note") {
        (void)doc.as_string(kv.second, "text");
        continue;
      }
      if (t.type == "compare" && key == "reduction_percent") {
        (void)doc.as_number(kv.second, "a percentage");
        continue;
      }
      if (t.type == "spread") {
        // The paper's one set: its min / mean / max, beside the spread of ours over the sets.
        if (key != "min" && key != "mean" && key != "max") {
          doc.fail(kv.first, "paper." + t.id + ": expected min, mean, max (and source, note)");
        }
        (void)doc.as_number(kv.second, "the paper's " + key + " of " + t.metric);
        continue;
      }
      need_variant(doc, kv.first, e, key);
      if (t.type == "compare") {
        (void)doc.as_number(kv.second, "the paper's mean of " + t.metric);
      } else if (t.type == "summary") {
        doc.expect_map(kv.second, {"min", "mean", "max"});
        for (const auto& s : kv.second) (void)doc.as_number(s.second, "a number");
      } else {
        if (!kv.second.IsMap()) doc.fail(kv.second, "expected a map of value -> count");
        for (const auto& s : kv.second) (void)doc.as_number(s.second, "a count");
      }
    }
  }

  void load_figures(const YamlDoc& doc, Experiment& e) {
    const YAML::Node& root = doc.root();
    if (!root["figures"]) return;
    doc.expect_sequence(root["figures"], "figures: a list of figures");
    for (const auto& f : root["figures"]) {
      if (!f.IsMap()) doc.fail(f, "a figure: expected a map with id, type, title, ...");
      FigureSpec s;
      s.id = doc.string(f, "id");
      if (!is_safe_name(s.id)) doc.fail(f["id"], "figure id '" + s.id + "': " + kNameRule);
      if (auto it = figure_owner.find(s.id); it != figure_owner.end()) {
        doc.fail(f["id"], "figure id '" + s.id + "' is already used in " + it->second);
      }
      figure_owner[s.id] = doc.file();
      s.type = doc.string(f, "type");
      s.title = doc.string_or(f, "title", s.id);
      const bool ours = std::find(kLabFigures.begin(), kLabFigures.end(), s.type) != kLabFigures.end();
      if (ours) {
        check_lab_figure(doc, f, s, e);
      } else if (const FigureMaker* maker = registry.figure(s.type)) {
        maker->validate(doc, f);
      } else {
        std::vector<std::string> all = kLabFigures;
        for (const auto& t : registry.figure_types()) all.push_back(t);
        doc.fail(f["type"], "unknown figure type '" + s.type + "' (expected one of: " + join(all) + ")");
      }
      s.options = detail::to_json(f);
      if (!s.options.contains("variants") && (s.type == "bars" || s.type == "histogram" || s.type == "heatmap")) {
        json names = json::array();
        for (const auto& v : e.variants) names.push_back(v.name);
        s.options["variants"] = names;
      }
      e.figures.push_back(std::move(s));
    }
  }

  void check_lab_figure(const YamlDoc& doc, const YAML::Node& f, const FigureSpec& s, const Experiment& e) const {
    if (s.type == "bars") {
      doc.expect_map(f, {"id", "type", "title", "metric", "variants", "paper", "ylabel"});
      (void)doc.string(f, "metric");
      (void)variant_list(doc, f, e);
      if (f["paper"]) {
        const auto id = doc.string(f, "paper");
        if (std::none_of(e.tables.begin(), e.tables.end(), [&](const TableSpec& t) { return t.id == id; })) {
          doc.fail(f["paper"], "paper: no table '" + id + "' in this file (the bars show that table's paper numbers)");
        }
      }
    } else if (s.type == "histogram") {
      doc.expect_map(f, {"id", "type", "title", "metric", "variants", "bins", "xlabel"});
      (void)doc.string(f, "metric");
      (void)variant_list(doc, f, e);
      if (f["bins"] && doc.integer(f, "bins") != static_cast<long>(doc.number_in(f, "bins", 1, 200))) {
        doc.fail(f["bins"], "bins must be an integer");
      }
    } else if (s.type == "heatmap") {
      doc.expect_map(f, {"id", "type", "title", "metric", "variants", "x", "y"});
      (void)doc.string(f, "metric");
      (void)variant_list(doc, f, e);
      for (const char* axis : {"x", "y"}) {
        const std::string path = doc.string(f, axis);
        for (const auto& v : e.variants) {
          if (!v.sweep.contains(path)) {
            doc.fail(f[axis], std::string(axis) + ": '" + path + "' is not a swept parameter of variant '" + v.name +
                                  "' (a heat map needs a 2-D sweep)");
          }
        }
      }
    } else {  // timeline, trace: one representative run
      if (s.type == "timeline") {
        doc.expect_map(f, {"id", "type", "title", "variant", "run", "metric", "events"});
        if (f["events"]) {
          doc.expect_sequence(f["events"], "events: a list of texts an event's label must contain to be marked");
          for (const auto& item : f["events"]) (void)doc.as_string(item, "events");
        }
      } else {
        doc.expect_map(f, {"id", "type", "title", "variant", "run", "metric", "columns", "x", "ylabel"});
        doc.expect_sequence(doc.child(f, "columns"), "columns: a list of trace.csv column names");
        if (f["columns"].size() == 0) doc.fail(f["columns"], "columns: the list is empty");
      }
      need_variant(doc, doc.child(f, "variant"), e, doc.string(f, "variant"));
      if (f["run"]) {
        const YAML::Node run = f["run"];
        const std::string r = run.IsScalar() ? run.Scalar() : "";
        if (r != "min" && r != "median" && r != "max") {
          const long i = doc.integer(f, "run");
          if (i < 0 || i >= e.repetitions) {
            doc.fail(run, "run: expected min, median, max or a trial index 0.." + std::to_string(e.repetitions - 1));
          }
        }
      }
    }
  }
};

}  // namespace

std::uint64_t Experiment::trial_seed(int index) const {
  return Rng(seed).derive(static_cast<std::uint64_t>(index)).seed();
}

std::uint64_t Experiment::trial_seed(const Variant& v, int index) const {
  return Rng(v.seed.value_or(seed)).derive(static_cast<std::uint64_t>(index)).seed();
}

const Variant* Experiment::variant(std::string_view n) const {
  for (const auto& v : variants) {
    if (v.name == n) return &v;
  }
  return nullptr;
}

std::vector<TrialRef> Plan::trials() const {
  std::vector<TrialRef> out;
  for (std::size_t e = 0; e < experiments.size(); ++e) {
    for (std::size_t v = 0; v < experiments[e].variants.size(); ++v) {
      for (int i = 0; i < experiments[e].repetitions; ++i) out.push_back({e, v, i});
    }
  }
  return out;
}

json Plan::to_json() const {
  json j;
  j["name"] = name;
  j["description"] = description;
  j["files"] = json::array();
  for (const auto& f : files) j["files"].push_back({{"path", f.path}, {"sha256", f.sha256}});
  j["experiments"] = json::array();
  for (const auto& e : experiments) {
    json x;
    x["name"] = e.name;
    x["description"] = e.description;
    if (!e.discussion.empty()) x["discussion"] = e.discussion;
    x["file"] = e.file;
    x["kind"] = e.kind;
    x["seed"] = e.seed;
    x["repetitions"] = e.repetitions;
    x["params"] = e.params;
    x["variants"] = json::array();
    for (const auto& v : e.variants) {
      json vj = {{"name", v.name}, {"description", v.description}, {"params", v.params}, {"sweep", v.sweep}};
      if (v.seed) vj["seed"] = *v.seed;
      x["variants"].push_back(std::move(vj));
    }
    x["tables"] = json::array();
    for (const auto& t : e.tables) {
      x["tables"].push_back({{"id", t.id}, {"title", t.title}, {"type", t.type}, {"metric", t.metric},
                             {"variants", t.variants}, {"baseline", t.baseline}, {"treatment", t.treatment},
                             {"paired", t.paired}, {"confidence", t.confidence}, {"paper", t.paper}});
      if (t.decimals != 1) x["tables"].back()["decimals"] = t.decimals;  // absent: plans as they were
    }
    x["figures"] = json::array();
    for (const auto& f : e.figures) {
      x["figures"].push_back({{"id", f.id}, {"title", f.title}, {"type", f.type}, {"options", f.options}});
    }
    j["experiments"].push_back(std::move(x));
  }
  return j;
}

Plan Plan::from_json(const json& j) {
  Plan p;
  p.name = j.at("name").get<std::string>();
  p.description = j.value("description", "");
  for (const auto& f : j.at("files")) p.files.push_back({f.at("path").get<std::string>(), f.at("sha256").get<std::string>()});
  for (const auto& x : j.at("experiments")) {
    Experiment e;
    e.name = x.at("name").get<std::string>();
    e.description = x.value("description", "");
    e.discussion = x.value("discussion", "");
    e.file = x.value("file", "");
    e.kind = x.at("kind").get<std::string>();
    e.seed = x.at("seed").get<std::uint64_t>();
    e.repetitions = x.at("repetitions").get<int>();
    e.params = x.at("params");
    for (const auto& v : x.at("variants")) {
      Variant var{v.at("name").get<std::string>(), v.value("description", ""), v.at("params"),
                  v.value("sweep", json::object()), std::nullopt};
      if (v.contains("seed")) var.seed = v.at("seed").get<std::uint64_t>();
      e.variants.push_back(std::move(var));
    }
    for (const auto& t : x.at("tables")) {
      TableSpec s;
      s.id = t.at("id").get<std::string>();
      s.title = t.value("title", s.id);
      s.type = t.at("type").get<std::string>();
      s.metric = t.at("metric").get<std::string>();
      s.variants = t.at("variants").get<std::vector<std::string>>();
      s.baseline = t.value("baseline", "");
      s.treatment = t.value("treatment", "");
      s.paired = t.value("paired", true);
      s.confidence = t.value("confidence", 0.95);
      s.decimals = t.value("decimals", 1);
      s.paper = t.value("paper", json());
      e.tables.push_back(std::move(s));
    }
    for (const auto& f : x.at("figures")) {
      e.figures.push_back({f.at("id").get<std::string>(), f.value("title", ""), f.at("type").get<std::string>(),
                           f.value("options", json::object())});
    }
    p.experiments.push_back(std::move(e));
  }
  return p;
}

Plan load_plan(const std::filesystem::path& file, const Registry& registry) {
  Loader loader{registry, file.parent_path().empty() ? fs::path(".") : file.parent_path(), {}, {}, {}, {}, {}, {}};
  loader.load(file);
  if (loader.plan.experiments.empty()) {
    throw LoadError({file.string(), 0, 0}, "the plan holds no experiment (no file with a 'kind')");
  }
  return std::move(loader.plan);
}

std::string run_id(const Experiment& e, const Variant& v, int index) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d", index);
  return e.name + "/" + v.name + "/" + buf;
}

const json* metric_at(const json& metrics, std::string_view path) {
  const json* node = &metrics;
  while (true) {
    const auto dot = path.find('.');
    const std::string head(path.substr(0, dot));
    if (!node->is_object()) return nullptr;
    const auto it = node->find(head);
    if (it == node->end()) return nullptr;
    node = &*it;
    if (dot == std::string_view::npos) return node;
    path = path.substr(dot + 1);
  }
}

}  // namespace officebot::lab
