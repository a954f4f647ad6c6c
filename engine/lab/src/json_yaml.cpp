#include "json_yaml.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace officebot::lab::detail {

nlohmann::json to_json(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Sequence: {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& item : node) a.push_back(to_json(item));
      return a;
    }
    case YAML::NodeType::Map: {
      nlohmann::json o = nlohmann::json::object();
      for (const auto& kv : node) o[kv.first.as<std::string>()] = to_json(kv.second);
      return o;
    }
    case YAML::NodeType::Scalar:
      break;
  }
  const std::string s = node.Scalar();
  if (node.Tag() == "!") return s;  // quoted
  if (s == "~" || s == "null" || s == "Null" || s == "NULL") return nullptr;
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  if (!s.empty()) {
    char* end = nullptr;
    errno = 0;
    const long long i = std::strtoll(s.c_str(), &end, 10);
    if (errno == 0 && end == s.c_str() + s.size()) return i;
    errno = 0;
    const double d = std::strtod(s.c_str(), &end);
    if (errno == 0 && end == s.c_str() + s.size() && std::isfinite(d) && s.find_first_of("xXpP") == std::string::npos) {
      return d;
    }
  }
  return s;
}

YAML::Node merge(const YAML::Node& base, const YAML::Node& override_) {
  if (!override_ || override_.IsNull()) return base;
  if (!base || !base.IsMap() || !override_.IsMap()) return override_;
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : base) {
    const auto key = kv.first.as<std::string>();
    if (!override_[key]) out[key] = kv.second;
  }
  for (const auto& kv : override_) {
    const auto key = kv.first.as<std::string>();
    const YAML::Node b = base[key];
    out[key] = b ? merge(b, kv.second) : kv.second;
  }
  return out;
}

void set_path(YAML::Node root, std::string_view path, const YAML::Node& value) {
  const auto dot = path.find('.');
  const std::string head(path.substr(0, dot));
  if (dot == std::string_view::npos) {
    root[head] = value;
    return;
  }
  if (!root[head] || !root[head].IsMap()) root[head] = YAML::Node(YAML::NodeType::Map);
  set_path(root[head], path.substr(dot + 1), value);
}

}  // namespace officebot::lab::detail
