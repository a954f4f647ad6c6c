#include "officebot/core/yaml.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

namespace officebot {
namespace {

SourceMark mark_of(const std::string& file, const YAML::Mark& m) {
  if (m.is_null()) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

std::string key_list(std::initializer_list<std::string_view> keys) {
  std::string out;
  for (auto k : keys) {
    if (!out.empty()) out += ", ";
    out += k;
  }
  return out;
}

}  // namespace

YamlDoc YamlDoc::load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError({path.string(), 0, 0}, "cannot read the file (missing or not readable)");
  if (std::filesystem::is_directory(path)) throw LoadError({path.string(), 0, 0}, "is a folder, expected a YAML file");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string(), path.parent_path());
}

namespace {

// Every loader walks its document, and YAML aliases make a walk revisit the node they name: nine
// aliases of nine aliases ... ("billion laughs") make a few hundred bytes a walk of 10^9 nodes.
// A document is refused when its walk, aliases expanded, passes kMaxNodes nodes or kMaxDepth
// levels: officebot's files have a few thousand.
constexpr std::size_t kMaxNodes = 1'000'000;
constexpr std::size_t kMaxDepth = 64;

// Every key of officebot's files is a name: a list or a map as a key (`[a]: 1`, `? {a: 1}`) is
// refused here, once, so that no loader reads one as a string (yaml-cpp would throw its own
// exception, without the file).
void check_key(const YAML::Node& key, const std::string& name) {
  if (key.IsSequence() || key.IsMap()) {
    throw LoadError(mark_of(name, key.Mark()),
                    std::string("expected a name as the key, got a ") + (key.IsMap() ? "map" : "list"));
  }
}

void check_size(const YAML::Node& root, const std::string& name) {
  std::vector<std::pair<YAML::Node, std::size_t>> stack{{root, 0}};
  std::size_t visited = 0;
  while (!stack.empty()) {
    auto [node, depth] = std::move(stack.back());
    stack.pop_back();
    if (++visited > kMaxNodes) {
      throw LoadError(mark_of(name, node.Mark()), "the document expands to more than " + std::to_string(kMaxNodes) +
                                                      " nodes (YAML aliases that repeat aliases?)");
    }
    if (depth > kMaxDepth) {
      throw LoadError(mark_of(name, node.Mark()), "nested more than " + std::to_string(kMaxDepth) + " levels deep");
    }
    if (node.IsMap()) {
      for (const auto& kv : node) {
        check_key(kv.first, name);
        stack.emplace_back(kv.first, depth + 1);
        stack.emplace_back(kv.second, depth + 1);
      }
    } else if (node.IsSequence()) {
      for (const auto& item : node) stack.emplace_back(item, depth + 1);
    }
  }
}

}  // namespace

YamlDoc YamlDoc::parse(const std::string& text, std::string name, std::filesystem::path folder) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) {
      throw LoadError(mark_of(name, root.Mark()), "expected a YAML map at the top of the file");
    }
    check_size(root, name);
    return YamlDoc(root, std::move(name), std::move(folder));
  } catch (const YAML::Exception& e) {
    throw LoadError(mark_of(name, e.mark), "malformed YAML: " + e.msg);
  }
}

SourceMark YamlDoc::mark(const YAML::Node& node) const { return mark_of(file_, node.Mark()); }

void YamlDoc::fail(const YAML::Node& node, const std::string& message) const { throw LoadError(mark(node), message); }

void YamlDoc::expect_map(const YAML::Node& node, std::initializer_list<std::string_view> allowed) const {
  if (!node.IsMap()) fail(node, "expected a map with keys: " + key_list(allowed));
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    bool known = false;
    for (auto a : allowed) known = known || key == a;
    if (!known) fail(kv.first, "unknown key '" + key + "' (expected one of: " + key_list(allowed) + ")");
  }
}

void YamlDoc::expect_sequence(const YAML::Node& node, std::string_view what) const {
  if (!node.IsSequence()) fail(node, "expected a list of " + std::string(what));
}

YAML::Node YamlDoc::child(const YAML::Node& map, std::string_view key) const {
  if (!map.IsMap()) fail(map, "expected a map holding '" + std::string(key) + "'");
  YAML::Node v = map[std::string(key)];
  if (!v.IsDefined() || v.IsNull()) fail(map, "missing required key '" + std::string(key) + "'");
  return v;
}

double YamlDoc::as_number(const YAML::Node& node, std::string_view what) const {
  if (!node.IsScalar()) fail(node, "expected a number for " + std::string(what));
  double v = 0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(node, "expected a number for " + std::string(what) + ", got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail(node, "expected a finite number for " + std::string(what) + ", got '" + node.Scalar() + "'");
  return v;
}

std::string YamlDoc::as_string(const YAML::Node& node, std::string_view what) const {
  if (!node.IsScalar()) fail(node, "expected a string for " + std::string(what));
  return node.Scalar();
}

double YamlDoc::number(const YAML::Node& map, std::string_view key) const { return as_number(child(map, key), key); }

double YamlDoc::number_in(const YAML::Node& map, std::string_view key, double lo, double hi) const {
  const double v = number(map, key);
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "'" << key << "' = " << v << " is out of range: expected a number in [" << lo << ", " << hi << "]";
    fail(child(map, key), os.str());
  }
  return v;
}

double YamlDoc::number_in_or(const YAML::Node& map, std::string_view key, double lo, double hi, double fallback) const {
  YAML::Node v = map[std::string(key)];
  return (v.IsDefined() && !v.IsNull()) ? number_in(map, key, lo, hi) : fallback;
}

long YamlDoc::integer(const YAML::Node& map, std::string_view key) const {
  YAML::Node v = child(map, key);
  if (!v.IsScalar()) fail(v, "expected an integer for " + std::string(key));
  try {
    return v.as<long>();
  } catch (const YAML::Exception&) {
    fail(v, "expected an integer for " + std::string(key) + ", got '" + v.Scalar() + "'");
  }
}

long YamlDoc::integer_or(const YAML::Node& map, std::string_view key, long fallback) const {
  YAML::Node v = map[std::string(key)];
  return (v.IsDefined() && !v.IsNull()) ? integer(map, key) : fallback;
}

std::string YamlDoc::string(const YAML::Node& map, std::string_view key) const { return as_string(child(map, key), key); }

std::string YamlDoc::string_or(const YAML::Node& map, std::string_view key, std::string fallback) const {
  YAML::Node v = map[std::string(key)];
  return (v.IsDefined() && !v.IsNull()) ? as_string(v, key) : fallback;
}

bool YamlDoc::boolean(const YAML::Node& map, std::string_view key) const {
  YAML::Node v = child(map, key);
  if (!v.IsScalar()) fail(v, "expected true or false for " + std::string(key));
  // YAML 1.2's core spellings only, unquoted: yaml-cpp would also take yes/no/on/off (YAML 1.1),
  // which the experiment files' JSON (lab/json_yaml.cpp) keeps as strings, so a file that
  // validated then failed to run.
  const std::string& s = v.Scalar();
  if (v.Tag() != "!") {
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail(v, "expected true or false for " + std::string(key) + ", got '" + s + "'");
}

bool YamlDoc::boolean_or(const YAML::Node& map, std::string_view key, bool fallback) const {
  YAML::Node v = map[std::string(key)];
  return (v.IsDefined() && !v.IsNull()) ? boolean(map, key) : fallback;
}

std::vector<double> YamlDoc::numbers(const YAML::Node& node, std::size_t n, std::string_view what) const {
  if (!node.IsSequence() || (n != 0 && node.size() != n)) {
    fail(node, "expected a list of " + (n ? std::to_string(n) + " " : std::string()) + "numbers for " + std::string(what));
  }
  std::vector<double> out;
  out.reserve(node.size());
  for (const auto& v : node) out.push_back(as_number(v, what));
  return out;
}

std::vector<double> YamlDoc::numbers(const YAML::Node& map, std::string_view key, std::size_t n) const {
  return numbers(child(map, key), n, key);
}

void YamlDoc::expect_format(std::string_view expected, int major) const {
  const YAML::Node f = child(root_, "format");
  const std::string s = as_string(f, "format");
  const std::string want = std::string(expected) + "/";
  if (s.rfind(want, 0) != 0) fail(f, "expected 'format: " + want + std::to_string(major) + "', got '" + s + "'");
  int v = 0;
  try {
    v = std::stoi(s.substr(want.size()));
  } catch (const std::exception&) {
    fail(f, "expected a version number after '" + want + "', got '" + s + "'");
  }
  if (v != major) {
    fail(f, "format version " + std::to_string(v) + " is not supported (this build reads version " + std::to_string(major) + ")");
  }
}

}  // namespace officebot
