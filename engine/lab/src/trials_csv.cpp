#include "officebot/lab/trials_csv.hpp"

#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace officebot::lab {
namespace {

using nlohmann::json;

// Every leaf of `node` under `prefix` (objects flattened with dots), in the node's key order.
void leaves(const json& node, const std::string& prefix, std::vector<std::pair<std::string, const json*>>& out) {
  if (node.is_object() && !node.empty()) {
    for (const auto& [key, value] : node.items()) leaves(value, prefix + "." + key, out);
    return;
  }
  out.emplace_back(prefix, &node);
}

std::string field(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return v.dump();  // numbers as results.json holds them; arrays (and {}) as compact JSON
}

std::string csv_quoted(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

}  // namespace

std::string trials_csv(const json& trials) {
  if (!trials.is_array()) throw std::invalid_argument("trials.csv: the trials are not an array");
  static const char* const kIdentity[] = {"experiment", "variant", "run", "index", "seed"};
  std::vector<std::string> columns(std::begin(kIdentity), std::end(kIdentity));
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < columns.size(); ++i) index[columns[i]] = i;
  // A row's cells by column name: the trial's own keys, then its params' and metrics' leaves.
  std::vector<std::vector<std::pair<std::string, const json*>>> rows(trials.size());
  for (std::size_t t = 0; t < trials.size(); ++t) {
    const json& trial = trials[t];
    if (!trial.is_object()) throw std::invalid_argument("trials.csv: trial " + std::to_string(t) + " is not an object");
    for (const char* key : kIdentity) {
      if (trial.contains(key)) rows[t].emplace_back(key, &trial.at(key));
    }
  }
  // Params first, then metrics: the columns of each block in the order first met.
  for (const char* block : {"params", "metrics"}) {
    for (std::size_t t = 0; t < trials.size(); ++t) {
      if (!trials[t].contains(block)) continue;
      const std::size_t first = rows[t].size();
      leaves(trials[t].at(block), block, rows[t]);
      for (std::size_t k = first; k < rows[t].size(); ++k) {
        if (index.emplace(rows[t][k].first, columns.size()).second) columns.push_back(rows[t][k].first);
      }
    }
  }
  std::string out;
  for (std::size_t c = 0; c < columns.size(); ++c) out += (c ? "," : "") + csv_quoted(columns[c]);
  out += "\n";
  for (const auto& row : rows) {
    std::vector<std::string> cells(columns.size());
    for (const auto& [name, value] : row) cells[index.at(name)] = csv_quoted(field(*value));
    for (std::size_t c = 0; c < cells.size(); ++c) out += (c ? "," : "") + cells[c];
    out += "\n";
  }
  return out;
}

}  // namespace officebot::lab
