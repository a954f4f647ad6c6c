#include "officebot/behaviour/loader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "officebot/core/yaml.hpp"

namespace officebot::behaviour {
namespace {

namespace fs = std::filesystem;

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) {
    if (!out.empty()) out += ", ";
    out += w;
  }
  return out.empty() ? "none" : out;
}

std::string line_of(const YamlDoc& doc, const YAML::Node& node) { return std::to_string(doc.mark(node).line); }

/// A name: a non-empty word (letters, digits, '-', '_', '.').
std::string read_name(const YamlDoc& doc, const YAML::Node& node, std::string_view what) {
  const std::string s = doc.as_string(node, what);
  const bool ok = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' || c == '.';
  });
  if (!ok) doc.fail(node, "'" + s + "' is not a valid " + std::string(what) + " (letters, digits, '-', '_', '.')");
  return s;
}

void expect_kind(const YamlDoc& doc, const std::string& kind) {
  doc.expect_format(kNetworkFormat, kNetworkFormatVersion);
  const YAML::Node k = doc.child(doc.root(), "kind");
  const std::string got = doc.as_string(k, "kind");
  if (got != kind) doc.fail(k, "expected 'kind: " + kind + "', got 'kind: " + got + "'");
}

long integer_in_or(const YamlDoc& doc, const YAML::Node& map, std::string_view key, long lo, long hi, long fallback) {
  const YAML::Node v = map[std::string(key)];
  if (!v.IsDefined() || v.IsNull()) return fallback;
  const long x = doc.integer(map, key);
  if (x < lo || x > hi) {
    doc.fail(v, "'" + std::string(key) + "' = " + std::to_string(x) + " is out of range: expected an integer in [" +
                    std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return x;
}

/// An optional list of names (absent or null: empty).
std::vector<YAML::Node> optional_list(const YamlDoc& doc, const YAML::Node& map, std::string_view key,
                                      std::string_view what) {
  const YAML::Node v = map[std::string(key)];
  std::vector<YAML::Node> out;
  if (!v.IsDefined() || v.IsNull()) return out;
  doc.expect_sequence(v, what);
  for (const auto& item : v) out.push_back(item);
  return out;
}

// ---- parameter values ------------------------------------------------------------------------

/// The value `node` gives declared parameter `param` of `owner` (a label's index, a number in its range).
double parameter_value(const YamlDoc& doc, const YAML::Node& map, const std::string& key, const Parameter& param,
                       const std::string& owner) {
  const YAML::Node v = map[key];
  if (param.type == ParameterType::Label) {
    const std::string label = doc.as_string(v, key);
    const auto it = std::find(param.labels.begin(), param.labels.end(), label);
    if (it == param.labels.end()) {
      doc.fail(v, "'" + key + "' of " + owner + " cannot be '" + label + "' (one of: " + join(param.labels) + ")");
    }
    return static_cast<double>(it - param.labels.begin());
  }
  const double x = doc.number_in(map, key, param.min, param.max);
  if (param.type == ParameterType::Integer && x != std::round(x)) {
    doc.fail(v, "'" + key + "' of " + owner + " must be a whole number");
  }
  return x;
}

/// The values of `params` that `map`'s keys give (the other keys of `map` are skipped: `skip`),
/// declared defaults for the rest; an unknown key or a missing value without a default fails.
std::vector<double> parameter_values(const YamlDoc& doc, const YAML::Node& map, const std::vector<Parameter>& params,
                                     std::initializer_list<std::string_view> skip, const std::string& owner,
                                     const std::string& missing) {
  std::vector<double> out(params.size(), 0.0);
  std::vector<bool> given(params.size(), false);
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(skip.begin(), skip.end(), key) != skip.end()) continue;
    std::size_t k = 0;
    while (k < params.size() && params[k].name != key) ++k;
    if (k == params.size()) {
      std::vector<std::string> names;
      for (const auto& p : params) names.push_back(p.name);
      doc.fail(kv.first, "unknown parameter '" + key + "' of " + owner + " (its parameters: " + join(names) + ")");
    }
    out[k] = parameter_value(doc, map, key, params[k], owner);
    given[k] = true;
  }
  for (std::size_t k = 0; k < params.size(); ++k) {
    if (given[k]) continue;
    if (!params[k].fallback) {
      doc.fail(map, missing + " must give parameter '" + params[k].name + "' of " + owner + " (it has no default)");
    }
    out[k] = *params[k].fallback;
  }
  return out;
}

// ---- vocabulary ------------------------------------------------------------------------------

// A vocabulary entry either names a registered thing (a scalar, `- door-seen`, or for a
// proposition with parameters a map of its name and their values) or declares one the catalog
// lacks (a map with `doc`, `source`, `parameters`, `derived`: a network test's abstract
// vocabulary, or a derived proposition). Registered things are declared once, in their
// registration: a vocabulary file does not declare them again.

std::string registered_note(const std::vector<std::string>& names) { return "registered: " + join(names); }

void read_propositions(const YamlDoc& doc, const YAML::Node& list, Propositions& out, const Catalog& catalog) {
  doc.expect_sequence(list, "propositions");
  std::vector<int> lines;
  for (const auto& entry : list) {
    const YAML::Node name_node = entry.IsMap() ? doc.child(entry, "name") : YAML::Node(entry);
    Proposition p;
    p.name = read_name(doc, name_node, "proposition name");
    if (auto first = out.find(p.name)) {
      doc.fail(name_node, "duplicate proposition '" + p.name + "' (first declared at line " +
                              std::to_string(lines[*first]) + ")");
    }
    const PropositionDeclaration* registered = catalog.proposition(p.name);
    const bool declares = entry.IsMap() && (entry["doc"].IsDefined() || entry["source"].IsDefined() ||
                                            entry["derived"].IsDefined());
    if (registered != nullptr) {
      if (declares) {
        doc.fail(name_node, "'" + p.name + "' is a registered observed proposition: its source and doc come from its "
                            "registration; list it by name (- " + p.name + ")");
      }
      p.source = registered->source;
      p.doc = registered->doc;
      const std::string owner = "proposition '" + p.name + "'";
      std::vector<double> values =
          parameter_values(doc, entry, registered->parameters,
                           {"name"}, owner, "the entry of '" + p.name + "'");
      out.add(std::move(p), std::move(values));
      lines.push_back(doc.mark(name_node).line);
      continue;
    }
    if (!entry.IsMap() || (!declares && entry.size() > 1)) {
      doc.fail(name_node, "unknown proposition '" + p.name + "': no observed proposition of that name is registered (" +
                              registered_note(catalog.proposition_names()) +
                              "; a proposition no engine computes is declared with a doc: {name: " + p.name +
                              ", doc: ...})");
    }
    doc.expect_map(entry, {"name", "source", "doc", "derived"});
    p.doc = doc.string_or(entry, "doc", "");
    const YAML::Node derived = entry["derived"];
    if (derived.IsDefined() && !derived.IsNull()) {
      doc.expect_map(derived, {"not", "all_of", "any_of", "none_of"});
      if (derived.size() != 1) doc.fail(derived, "'derived' takes exactly one of: not, all_of, any_of, none_of");
      const auto kv = *derived.begin();
      const std::string rule = kv.first.as<std::string>();
      std::vector<YAML::Node> operands;
      if (rule == "not") {
        p.derivation = Derivation::Not;
        operands.push_back(kv.second);
      } else {
        p.derivation = rule == "all_of" ? Derivation::AllOf : rule == "any_of" ? Derivation::AnyOf : Derivation::NoneOf;
        doc.expect_sequence(kv.second, "propositions for '" + rule + "'");
        if (kv.second.size() == 0) doc.fail(kv.second, "'" + rule + "' needs at least one proposition");
        for (const auto& o : kv.second) operands.push_back(o);
      }
      for (const auto& o : operands) {
        const std::string op = doc.as_string(o, "proposition");
        const auto id = out.find(op);
        if (!id) doc.fail(o, "unknown proposition '" + op + "' in 'derived' (declare it above '" + p.name + "')");
        p.operands.push_back(*id);
      }
      p.source = doc.string_or(entry, "source", "derived");
    } else {
      p.source = doc.string_or(entry, "source", "perception");
    }
    out.add(std::move(p));
    lines.push_back(doc.mark(name_node).line);
  }
}

void read_primitives(const YamlDoc& doc, const YAML::Node& list, Primitives& out, const Catalog& catalog) {
  doc.expect_sequence(list, "primitives");
  std::vector<int> lines;
  for (const auto& entry : list) {
    const YAML::Node name_node = entry.IsMap() ? doc.child(entry, "name") : YAML::Node(entry);
    Primitive prim;
    prim.name = read_name(doc, name_node, "primitive name");
    if (auto first = out.find(prim.name)) {
      doc.fail(name_node, "duplicate primitive '" + prim.name + "' (first declared at line " +
                              std::to_string(lines[*first]) + ")");
    }
    if (const Primitive* registered = catalog.primitive(prim.name)) {
      if (entry.IsMap()) {
        doc.fail(name_node, "'" + prim.name + "' is a registered motor primitive: its parameters and doc come from its "
                            "registration; list it by name (- " + prim.name + ")");
      }
      out.add(*registered);
      lines.push_back(doc.mark(name_node).line);
      continue;
    }
    if (!entry.IsMap()) {
      doc.fail(name_node, "unknown motor primitive '" + prim.name + "': none of that name is registered (" +
                              registered_note(catalog.primitive_names()) +
                              "; a primitive no engine implements is declared with its parameters: {name: " +
                              prim.name + ", doc: ..., parameters: [...]})");
    }
    doc.expect_map(entry, {"name", "doc", "parameters"});
    prim.doc = doc.string_or(entry, "doc", "");
    for (const auto& pn : optional_list(doc, entry, "parameters", "primitive parameters")) {
      doc.expect_map(pn, {"name", "unit", "doc", "min", "max", "default", "values", "type"});
      const YAML::Node pname = doc.child(pn, "name");
      PrimitiveParameter param;
      param.name = read_name(doc, pname, "parameter name");
      if (prim.parameter(param.name)) doc.fail(pname, "duplicate parameter '" + param.name + "' of '" + prim.name + "'");
      param.unit = doc.string_or(pn, "unit", "");
      param.doc = doc.string_or(pn, "doc", "");
      const YAML::Node values = pn["values"];
      if (values.IsDefined() && !values.IsNull()) {
        doc.expect_sequence(values, "labels");
        if (pn["min"].IsDefined() || pn["max"].IsDefined()) doc.fail(pn, "a parameter has either 'values' or 'min'/'max'");
        for (const auto& v : values) param.labels.push_back(read_name(doc, v, "label"));
        if (param.labels.empty()) doc.fail(values, "'values' needs at least one label");
        param.type = ParameterType::Label;
        param.min = 0;
        param.max = static_cast<double>(param.labels.size() - 1);
        const YAML::Node dflt = pn["default"];
        if (dflt.IsDefined() && !dflt.IsNull()) {
          const std::string label = doc.as_string(dflt, "default");
          const auto it = std::find(param.labels.begin(), param.labels.end(), label);
          if (it == param.labels.end()) doc.fail(dflt, "default '" + label + "' is not one of: " + join(param.labels));
          param.fallback = static_cast<double>(it - param.labels.begin());
        }
      } else {
        const std::string type = doc.string_or(pn, "type", "number");
        if (type != "number" && type != "integer") doc.fail(pn["type"], "unknown type '" + type + "' (number or integer)");
        param.type = type == "integer" ? ParameterType::Integer : ParameterType::Number;
        param.min = doc.number(pn, "min");
        param.max = doc.number(pn, "max");
        if (param.min > param.max) doc.fail(pn, "'min' is larger than 'max'");
        if (pn["default"].IsDefined() && !pn["default"].IsNull()) {
          param.fallback = doc.number_in(pn, "default", param.min, param.max);
        }
      }
      prim.parameters.push_back(std::move(param));
    }
    out.add(std::move(prim));
    lines.push_back(doc.mark(name_node).line);
  }
}

Propositions propositions_from(const YamlDoc& doc, const Catalog& catalog) {
  expect_kind(doc, "propositions");
  doc.expect_map(doc.root(), {"format", "kind", "doc", "propositions"});
  Propositions out;
  out.origin = fs::path(doc.file()).filename().string();
  read_propositions(doc, doc.child(doc.root(), "propositions"), out, catalog);
  return out;
}

Primitives primitives_from(const YamlDoc& doc, const Catalog& catalog) {
  expect_kind(doc, "primitives");
  doc.expect_map(doc.root(), {"format", "kind", "doc", "primitives"});
  Primitives out;
  out.origin = fs::path(doc.file()).filename().string();
  read_primitives(doc, doc.child(doc.root(), "primitives"), out, catalog);
  return out;
}

// ---- modules ---------------------------------------------------------------------------------

struct ModuleReader {
  const YamlDoc& doc;
  const std::shared_ptr<const Vocabulary>& vocabulary;
  fs::path folder;
  NetworkOverrides overrides;
  int depth = 0;
  /// The set's catalog (a module-set file's modules): messages say what is registered.
  const Catalog* catalog = nullptr;

  /// For a name the vocabulary lacks: whether the catalog has it, or what it has.
  [[nodiscard]] std::string registered_hint(bool registered, const std::vector<std::string>& names) const {
    if (catalog == nullptr) return "";
    if (registered) return "; it is registered: list it there";
    return "; registered: " + join(names);
  }

  [[nodiscard]] const Propositions& props() const { return vocabulary->propositions; }

  PropositionList proposition_list(const YAML::Node& map, std::string_view key, const std::string& owner) const {
    PropositionList out;
    std::vector<YAML::Node> nodes;
    for (const auto& item : optional_list(doc, map, key, "propositions")) {
      const std::string name = doc.as_string(item, "proposition");
      const auto id = props().find(name);
      if (!id) {
        doc.fail(item, "unknown proposition '" + name + "' in '" + std::string(key) + "' of '" + owner +
                           "' (not declared in " + (props().origin.empty() ? "the vocabulary" : props().origin) +
                           (catalog != nullptr ? registered_hint(catalog->proposition(name) != nullptr,
                                                                 catalog->proposition_names())
                                               : "") +
                           ")");
      }
      const auto dup = std::find(out.begin(), out.end(), *id);
      if (dup != out.end()) {
        doc.fail(item, "proposition '" + name + "' is listed twice in '" + std::string(key) + "' of '" + owner +
                           "' (first at line " + line_of(doc, nodes[static_cast<std::size_t>(dup - out.begin())]) + ")");
      }
      out.push_back(*id);
      nodes.push_back(item);
    }
    return out;
  }

  Action action(const YAML::Node& behaviour_node, const std::string& owner) const {
    const YAML::Node a = behaviour_node["action"];
    if (!a.IsDefined() || a.IsNull()) {
      doc.fail(behaviour_node, "behaviour '" + owner +
                                   "' has no action (give 'action: {primitive: NAME, ...}' or 'action: {delegate: MODULE}')");
    }
    if (!a.IsMap()) doc.fail(a, "the action of '" + owner + "' must be a map");
    Action out;
    if (a["delegate"].IsDefined()) {
      doc.expect_map(a, {"delegate"});
      out.delegate = read_name(doc, a["delegate"], "module name");
      return out;
    }
    const YAML::Node pn = a["primitive"];
    if (!pn.IsDefined() || pn.IsNull()) {
      doc.fail(a, "the action of '" + owner + "' names no primitive (give 'primitive: NAME' or 'delegate: MODULE')");
    }
    const std::string pname = doc.as_string(pn, "primitive");
    const Primitives& prims = vocabulary->primitives;
    const auto index = prims.find(pname);
    if (!index) {
      std::vector<std::string> names;
      for (const auto& p : prims.all()) names.push_back(p.name);
      doc.fail(pn, "unknown primitive '" + pname + "' in the action of '" + owner + "' (" +
                       (prims.origin.empty() ? "the vocabulary" : prims.origin) + " declares: " + join(names) +
                       (catalog != nullptr ? registered_hint(catalog->primitive(pname) != nullptr, catalog->primitive_names())
                                           : "") +
                       ")");
    }
    const Primitive& prim = prims[*index];
    out.primitive = *index;
    out.parameters = parameter_values(doc, a, prim.parameters, {"primitive"}, "primitive '" + prim.name + "'",
                                      "the action of '" + owner + "'");
    return out;
  }

  std::vector<ModuleParameter> parameters(const YAML::Node& map) const {
    std::vector<ModuleParameter> out;
    for (const auto& pn : optional_list(doc, map, "parameters", "module parameters")) {
      doc.expect_map(pn, {"name", "doc", "min", "max", "values", "domain"});
      ModuleParameter p;
      const YAML::Node name_node = doc.child(pn, "name");
      p.name = read_name(doc, name_node, "parameter name");
      for (const auto& q : out) {
        if (q.name == p.name) doc.fail(name_node, "duplicate module parameter '" + p.name + "'");
      }
      p.doc = doc.string_or(pn, "doc", "");
      const int forms = static_cast<int>(pn["values"].IsDefined()) + static_cast<int>(pn["domain"].IsDefined()) +
                        static_cast<int>(pn["min"].IsDefined() || pn["max"].IsDefined());
      if (forms > 1) doc.fail(pn, "a module parameter has one of 'min'/'max', 'values' or 'domain'");
      if (pn["domain"].IsDefined()) {
        // Filled when an episode is assembled (ModuleSet::set_domain): e.g. the office's room ids.
        p.domain = doc.as_string(pn["domain"], "domain");
        const bool known = std::any_of(std::begin(kParameterDomains), std::end(kParameterDomains),
                                       [&](const ParameterDomainInfo& d) { return p.domain == d.name; });
        if (!known) doc.fail(pn["domain"], "unknown parameter domain '" + p.domain + "' (expected rooms)");
      } else if (pn["values"].IsDefined()) {
        doc.expect_sequence(pn["values"], "labels");
        for (const auto& v : pn["values"]) p.labels.push_back(read_name(doc, v, "label"));
        if (p.labels.empty()) doc.fail(pn["values"], "'values' needs at least one label");
      } else {
        p.min = doc.integer(pn, "min");
        p.max = doc.integer(pn, "max");
        if (p.min > p.max) doc.fail(pn, "'min' is larger than 'max'");
      }
      out.push_back(std::move(p));
    }
    return out;
  }

  NetworkParams network_params(const YAML::Node& map) const {
    NetworkParams np;
    const YAML::Node v = map["variant"];
    if (v.IsDefined() && !v.IsNull()) {
      const std::string s = doc.as_string(v, "variant");
      if (s != "paper" && s != "maes") doc.fail(v, "unknown variant '" + s + "' (expected paper or maes)");
      np.variant = s == "maes" ? Variant::Maes : Variant::Paper;
    }
    if (overrides.variant) np.variant = *overrides.variant;
    const YAML::Node paper = map["paper"];
    if (paper.IsDefined() && !paper.IsNull()) {
      doc.expect_map(paper,
                     {"environment", "goal", "predecessor", "successor", "conflictor", "rounds", "carry_over", "gate_by_state"});
      PaperParams& w = np.paper;
      w.environment = doc.number_in_or(paper, "environment", 0, 100, w.environment);
      w.goal = doc.number_in_or(paper, "goal", 0, 100, w.goal);
      w.predecessor = doc.number_in_or(paper, "predecessor", 0, 1, w.predecessor);
      w.successor = doc.number_in_or(paper, "successor", 0, 1, w.successor);
      w.conflictor = doc.number_in_or(paper, "conflictor", 0, 1, w.conflictor);
      w.rounds = static_cast<int>(integer_in_or(doc, paper, "rounds", 1, 100, w.rounds));
      w.carry_over = doc.number_in_or(paper, "carry_over", 0, 1, w.carry_over);
      w.gate_by_state = doc.boolean_or(paper, "gate_by_state", w.gate_by_state);
    }
    const YAML::Node maes = map["maes"];
    if (maes.IsDefined() && !maes.IsNull()) {
      doc.expect_map(maes, {"pi", "phi", "gamma", "delta", "protect_goals", "reset_selected"});
      MaesParams& m = np.maes;
      m.pi = doc.number_in_or(maes, "pi", 1e-9, 1e6, m.pi);
      m.phi = doc.number_in_or(maes, "phi", 0, 1e6, m.phi);
      m.gamma = doc.number_in_or(maes, "gamma", 1e-9, 1e6, m.gamma);
      m.delta = doc.number_in_or(maes, "delta", 0, 1e6, m.delta);
      m.protect_goals = doc.boolean_or(maes, "protect_goals", m.protect_goals);
      m.reset_selected = doc.boolean_or(maes, "reset_selected", m.reset_selected);
    }
    // Selection defaults follow the variant in force (Maes: θ = 45, one lowering per step).
    np.selection = default_selection(np.variant);
    const YAML::Node sel = map["selection"];
    if (sel.IsDefined() && !sel.IsNull()) {
      doc.expect_map(sel, {"threshold", "reduction", "max_reductions", "paper", "maes"});
      read_selection(sel, np.selection);
      const YAML::Node own = sel[np.variant == Variant::Maes ? "maes" : "paper"];
      if (own.IsDefined() && !own.IsNull()) {
        doc.expect_map(own, {"threshold", "reduction", "max_reductions"});
        read_selection(own, np.selection);
      }
    }
    overrides.apply(np);
    return np;
  }

  void read_selection(const YAML::Node& sel, SelectionParams& s) const {
    s.threshold = doc.number_in_or(sel, "threshold", 1e-9, 1e6, s.threshold);
    s.reduction = doc.number_in_or(sel, "reduction", 0.001, 0.999, s.reduction);
    s.max_reductions = static_cast<int>(integer_in_or(doc, sel, "max_reductions", 0, 10000, s.max_reductions));
  }

  Module module(const YAML::Node& map, bool is_file) const {
    if (is_file) {
      expect_kind(doc, "module");
      doc.expect_map(map, {"format", "kind", "name", "doc", "parameters", "variant", "paper", "maes", "selection", "goal",
                           "done_when", "behaviours", "merge"});
    } else {
      doc.expect_map(map, {"name", "doc", "parameters", "variant", "paper", "maes", "selection", "goal", "done_when",
                           "behaviours", "merge"});
    }
    const std::string name = read_name(doc, doc.child(map, "name"), "module name");
    std::vector<ModuleParameter> params = parameters(map);
    // Parameters given here are the module's whole list: merged files' parameters of the same
    // name must agree, the others are left out (a monolithic go-to-room binds only the room).
    const bool own_parameters = map["parameters"].IsDefined() && !map["parameters"].IsNull();
    std::vector<Behaviour> behaviours;
    std::vector<SourceMark> marks;

    // merge: the behaviours of other module files (without their delegations) come first.
    for (const auto& item : optional_list(doc, map, "merge", "module files")) {
      if (depth >= 8) doc.fail(item, "'merge' nests too deeply (a cycle?)");
      const fs::path path = folder / doc.as_string(item, "module file");
      const YamlDoc sub = YamlDoc::load(path);
      ModuleReader reader{sub, vocabulary, sub.folder(), overrides, depth + 1, catalog};
      const Module merged = reader.module(sub.root(), true);
      for (std::size_t b = 0; b < merged.network.size(); ++b) {
        const Behaviour& beh = merged.network.behaviour(static_cast<BehaviourId>(b));
        if (beh.action.delegates()) continue;
        for (std::size_t k = 0; k < behaviours.size(); ++k) {
          if (behaviours[k].name == beh.name) {
            doc.fail(item, "merging '" + merged.name() + "' repeats behaviour '" + beh.name + "' (first at " +
                               marks[k].str() + ")");
          }
        }
        behaviours.push_back(beh);
        marks.push_back(merged.behaviour_marks[b]);
      }
      for (const auto& p : merged.parameters) {
        const auto same = std::find_if(params.begin(), params.end(), [&](const ModuleParameter& q) { return q.name == p.name; });
        if (same == params.end()) {
          if (!own_parameters) params.push_back(p);
        } else if (same->min != p.min || same->max != p.max || same->labels != p.labels || same->domain != p.domain) {
          doc.fail(item, "merging '" + merged.name() + "' redeclares parameter '" + p.name + "' differently");
        }
      }
    }

    const YAML::Node list = map["behaviours"];
    if (list.IsDefined() && !list.IsNull()) {
      doc.expect_sequence(list, "behaviours");
      for (const auto& bn : list) {
        doc.expect_map(bn, {"name", "doc", "preconditions", "add", "delete", "activation", "action"});
        const YAML::Node name_node = doc.child(bn, "name");
        Behaviour b;
        b.name = read_name(doc, name_node, "behaviour name");
        for (std::size_t k = 0; k < behaviours.size(); ++k) {
          if (behaviours[k].name == b.name) {
            doc.fail(name_node, "duplicate behaviour name '" + b.name + "' (first at " + marks[k].str() + ")");
          }
        }
        b.doc = doc.string_or(bn, "doc", "");
        b.preconditions = proposition_list(bn, "preconditions", b.name);
        b.add_list = proposition_list(bn, "add", b.name);
        b.delete_list = proposition_list(bn, "delete", b.name);
        b.activation = doc.number_in_or(bn, "activation", 0, 1e6, 0.0);
        b.action = action(bn, b.name);
        behaviours.push_back(std::move(b));
        marks.push_back(doc.mark(name_node));
      }
    }
    if (behaviours.empty()) doc.fail(map, "module '" + name + "' has no behaviours (give 'behaviours:' or 'merge:')");

    const YAML::Node goal_node = doc.child(map, "goal");
    doc.expect_sequence(goal_node, "goal propositions");
    if (goal_node.size() == 0) doc.fail(goal_node, "module '" + name + "' needs a goal (at least one proposition)");
    Goal goal = proposition_list(map, "goal", name);
    for (std::size_t g = 0; g < goal.size(); ++g) {
      const bool achievable = std::any_of(behaviours.begin(), behaviours.end(), [&](const Behaviour& b) {
        return std::find(b.add_list.begin(), b.add_list.end(), goal[g]) != b.add_list.end();
      });
      if (!achievable) {
        doc.fail(goal_node[g], "goal '" + props().name(goal[g]) + "' of module '" + name +
                                   "' cannot be achieved: no behaviour's add list contains it");
      }
    }

    // done_when: what ends the module's sub-goal (default: the goal).
    PropositionList done_when = goal;
    if (map["done_when"].IsDefined() && !map["done_when"].IsNull()) {
      doc.expect_sequence(map["done_when"], "propositions");
      if (map["done_when"].size() == 0) doc.fail(map["done_when"], "'done_when' needs at least one proposition");
      done_when = proposition_list(map, "done_when", name);
    }

    NetworkParams params_in_force = network_params(map);  // an override out of range throws here, not as the file's fault
    try {
      Network net(vocabulary, name, std::move(behaviours), std::move(goal), std::move(params_in_force));
      return Module{std::move(net), ModuleRole::Task, doc.string_or(map, "doc", ""), is_file ? doc.file() : std::string(),
                    std::move(params), std::move(marks), std::move(done_when)};
    } catch (const std::invalid_argument& e) {
      doc.fail(map, e.what());
    }
  }
};

RuleCondition read_condition(const YamlDoc& doc, const YAML::Node& rule) {
  const YAML::Node w = rule["when"];
  if (!w.IsDefined() || w.IsNull()) return RuleCondition::Selects;
  const std::string s = doc.as_string(w, "when");
  for (auto c : {RuleCondition::Selects, RuleCondition::AboveThreshold, RuleCondition::Delegated, RuleCondition::TaskIdle}) {
    if (s == to_string(c)) return c;
  }
  doc.fail(w, "unknown condition '" + s + "' (expected selects, above-threshold, delegated or task-idle)");
}

std::shared_ptr<const Vocabulary> set_vocabulary(const YamlDoc& doc, const fs::path& folder, const Catalog& catalog) {
  auto vocab = std::make_shared<Vocabulary>();
  const YAML::Node p = doc.child(doc.root(), "propositions");
  if (p.IsSequence()) {
    read_propositions(doc, p, vocab->propositions, catalog);
    vocab->propositions.origin = fs::path(doc.file()).filename().string();
  } else {
    vocab->propositions = propositions_from(YamlDoc::load(folder / doc.as_string(p, "propositions file")), catalog);
  }
  const YAML::Node q = doc.child(doc.root(), "primitives");
  if (q.IsSequence()) {
    read_primitives(doc, q, vocab->primitives, catalog);
    vocab->primitives.origin = fs::path(doc.file()).filename().string();
  } else {
    vocab->primitives = primitives_from(YamlDoc::load(folder / doc.as_string(q, "primitives file")), catalog);
  }
  return vocab;
}

ModuleSet module_set_from(const YamlDoc& doc, const fs::path& folder, NetworkOverrides overrides, const Catalog& catalog) {
  expect_kind(doc, "module-set");
  const YAML::Node& root = doc.root();
  doc.expect_map(root, {"format", "kind", "name", "doc", "variant", "propositions", "primitives", "modules", "arbitration"});
  const std::string name = read_name(doc, doc.child(root, "name"), "module set name");
  const YAML::Node v = root["variant"];
  if (!overrides.variant && v.IsDefined() && !v.IsNull()) {
    const std::string s = doc.as_string(v, "variant");
    if (s != "paper" && s != "maes") doc.fail(v, "unknown variant '" + s + "' (expected paper or maes)");
    overrides.variant = s == "maes" ? Variant::Maes : Variant::Paper;
  }
  const auto vocab = set_vocabulary(doc, folder, catalog);

  std::vector<Module> modules;
  std::vector<YAML::Node> entries;
  const YAML::Node list = doc.child(root, "modules");
  doc.expect_sequence(list, "modules");
  if (list.size() == 0) doc.fail(list, "a module set needs at least one module");
  for (const auto& entry : list) {
    doc.expect_map(entry, {"module", "role"});
    const YAML::Node m = doc.child(entry, "module");
    Module mod = [&] {
      if (m.IsMap()) return ModuleReader{doc, vocab, folder, overrides, 0, &catalog}.module(m, false);
      const YamlDoc sub = YamlDoc::load(folder / doc.as_string(m, "module file"));
      return ModuleReader{sub, vocab, sub.folder(), overrides, 0, &catalog}.module(sub.root(), true);
    }();
    const YAML::Node role = doc.child(entry, "role");
    const std::string r = doc.as_string(role, "role");
    if (r != "task" && r != "common") doc.fail(role, "unknown role '" + r + "' (expected task or common)");
    mod.role = r == "task" ? ModuleRole::Task : ModuleRole::Common;
    for (std::size_t k = 0; k < modules.size(); ++k) {
      if (modules[k].name() == mod.name()) {
        doc.fail(entry, "duplicate module name '" + mod.name() + "' (first at line " + line_of(doc, entries[k]) + ")");
      }
    }
    modules.push_back(std::move(mod));
    entries.push_back(entry);
  }

  // Delegations must reach a common module of this set; only task modules delegate.
  for (const Module& mod : modules) {
    for (std::size_t b = 0; b < mod.network.size(); ++b) {
      const Behaviour& beh = mod.network.behaviour(static_cast<BehaviourId>(b));
      if (!beh.action.delegates()) continue;
      const auto target = std::find_if(modules.begin(), modules.end(),
                                       [&](const Module& x) { return x.name() == beh.action.delegate; });
      std::string problem;
      if (mod.role != ModuleRole::Task) {
        problem = "behaviour '" + beh.name + "' delegates, but '" + mod.name() + "' is a common module";
      } else if (target == modules.end()) {
        problem = "behaviour '" + beh.name + "' delegates to '" + beh.action.delegate + "', which is not in module set '" +
                  name + "'";
      } else if (target->role != ModuleRole::Common) {
        problem = "behaviour '" + beh.name + "' delegates to '" + beh.action.delegate + "', which is not a common module";
      }
      if (!problem.empty()) throw LoadError(mod.behaviour_marks[b], problem);
    }
  }

  std::vector<ArbitrationRule> rules;
  const YAML::Node arb = doc.child(root, "arbitration");
  doc.expect_sequence(arb, "arbitration rules");
  if (arb.size() == 0) doc.fail(arb, "'arbitration' needs at least one rule");
  for (const auto& rn : arb) {
    doc.expect_map(rn, {"module", "when", "why"});
    ArbitrationRule rule;
    const YAML::Node mn = doc.child(rn, "module");
    const std::string target = doc.as_string(mn, "module");
    if (target != "task") {
      const auto it = std::find_if(modules.begin(), modules.end(), [&](const Module& x) { return x.name() == target; });
      if (it == modules.end()) doc.fail(mn, "arbitration names unknown module '" + target + "'");
      rule.module = static_cast<std::size_t>(it - modules.begin());
    }
    rule.when = read_condition(doc, rn);
    if (rule.when == RuleCondition::Delegated &&
        (rule.module == ArbitrationRule::kActiveTask || modules[rule.module].role != ModuleRole::Common)) {
      doc.fail(rn, "'when: delegated' applies to a common module");
    }
    rule.why = doc.string_or(rn, "why", target + " " + to_string(rule.when));
    rules.push_back(std::move(rule));
  }

  try {
    return ModuleSet(vocab, name, std::move(modules), std::move(rules));
  } catch (const std::invalid_argument& e) {
    doc.fail(root, e.what());
  }
}

std::shared_ptr<const Vocabulary> vocabulary_from(const YamlDoc& propositions, const YamlDoc& primitives,
                                                  const Catalog& catalog) {
  auto vocab = std::make_shared<Vocabulary>();
  vocab->propositions = propositions_from(propositions, catalog);
  vocab->primitives = primitives_from(primitives, catalog);
  return vocab;
}

}  // namespace

std::shared_ptr<const Vocabulary> load_vocabulary(const fs::path& propositions, const fs::path& primitives,
                                                  const Catalog& catalog) {
  return vocabulary_from(YamlDoc::load(propositions), YamlDoc::load(primitives), catalog);
}

std::shared_ptr<const Vocabulary> parse_vocabulary(const std::string& propositions_text, const std::string& primitives_text,
                                                   const std::string& propositions_name, const std::string& primitives_name,
                                                   const Catalog& catalog) {
  return vocabulary_from(YamlDoc::parse(propositions_text, propositions_name),
                         YamlDoc::parse(primitives_text, primitives_name), catalog);
}

const std::array<NetworkOverrides::Key, 6>& NetworkOverrides::keys() {
  static const std::array<Key, 6> all{{
      {"environment", "paper", &NetworkOverrides::environment, 0, 100, [](NetworkParams& p) -> double& { return p.paper.environment; }},
      {"goal", "paper", &NetworkOverrides::goal, 0, 100, [](NetworkParams& p) -> double& { return p.paper.goal; }},
      {"predecessor", "paper", &NetworkOverrides::predecessor, 0, 1, [](NetworkParams& p) -> double& { return p.paper.predecessor; }},
      {"successor", "paper", &NetworkOverrides::successor, 0, 1, [](NetworkParams& p) -> double& { return p.paper.successor; }},
      {"conflictor", "paper", &NetworkOverrides::conflictor, 0, 1, [](NetworkParams& p) -> double& { return p.paper.conflictor; }},
      {"threshold", "selection", &NetworkOverrides::threshold, 1e-9, 1e6, [](NetworkParams& p) -> double& { return p.selection.threshold; }},
  }};
  return all;
}

void NetworkOverrides::apply(NetworkParams& params) const {
  const auto text = [](double x) {
    std::ostringstream o;
    o << x;
    return o.str();
  };
  for (const Key& k : keys()) {
    const std::optional<double>& v = this->*k.field;
    if (!v) continue;
    if (!(*v >= k.lo && *v <= k.hi)) {
      throw std::invalid_argument(std::string(k.block) + "." + k.name + " must be in [" + text(k.lo) + ", " +
                                  text(k.hi) + "], got " + text(*v));
    }
    k.target(params) = *v;
  }
}

Module load_module(const fs::path& file, std::shared_ptr<const Vocabulary> vocabulary, const NetworkOverrides& overrides) {
  const YamlDoc doc = YamlDoc::load(file);
  return ModuleReader{doc, vocabulary, doc.folder(), overrides}.module(doc.root(), true);
}

Module parse_module(const std::string& text, const std::string& name, std::shared_ptr<const Vocabulary> vocabulary,
                    const fs::path& folder, const NetworkOverrides& overrides) {
  const YamlDoc doc = YamlDoc::parse(text, name);
  return ModuleReader{doc, vocabulary, folder, overrides}.module(doc.root(), true);
}

ModuleSet load_module_set(const fs::path& file, const NetworkOverrides& overrides, const Catalog& catalog) {
  const YamlDoc doc = YamlDoc::load(file);
  return module_set_from(doc, doc.folder(), overrides, catalog);
}

ModuleSet parse_module_set(const std::string& text, const std::string& name, const fs::path& folder,
                           const NetworkOverrides& overrides, const Catalog& catalog) {
  return module_set_from(YamlDoc::parse(text, name), folder, overrides, catalog);
}

}  // namespace officebot::behaviour
