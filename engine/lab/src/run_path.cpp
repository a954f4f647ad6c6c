#include "officebot/lab/run_path.hpp"

#include <cmath>
#include <stdexcept>

namespace officebot::lab {
namespace {

using nlohmann::json;

double rounded(double v) { return std::round(v * 1e6) / 1e6; }

}  // namespace

json RunPath::to_json() const {
  json pts = json::array();
  for (const auto& p : points) pts.push_back({rounded(p.x()), rounded(p.y())});
  json seq = json::array();
  for (std::size_t i = 0; i < labels.size(); ++i) seq.push_back({{"step", i < starts.size() ? starts[i] : 0}, {"label", labels[i]}});
  return {{"format", "officebot-path/1"},
          {"office", {{"name", office}, {"sha256", office_sha256}}},
          {"modules", seq},
          {"module", module},
          {"points", pts}};
}

RunPath RunPath::from_json(const json& j) {
  try {
    if (j.at("format") != "officebot-path/1") throw std::runtime_error("format is not officebot-path/1");
    RunPath p;
    p.office = j.at("office").at("name").get<std::string>();
    p.office_sha256 = j.at("office").at("sha256").get<std::string>();
    for (const auto& m : j.at("modules")) {
      p.labels.push_back(m.at("label").get<std::string>());
      p.starts.push_back(m.at("step").get<long>());
    }
    p.module = j.at("module").get<std::vector<int>>();
    for (const auto& pt : j.at("points")) p.points.emplace_back(pt.at(0).get<double>(), pt.at(1).get<double>());
    if (p.points.empty() || p.module.size() + 1 != p.points.size()) {
      throw std::runtime_error("expected one more point than module entries (the start, then one per step)");
    }
    return p;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("path.json: ") + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("path.json: ") + e.what());
  }
}

}  // namespace officebot::lab
