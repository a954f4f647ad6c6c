// trials.csv: results.json's trials as a flat table (docs/formats.md, "trials.csv").
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "officebot/lab/files.hpp"
#include "officebot/lab/report.hpp"
#include "officebot/lab/trials_csv.hpp"
#include "support.hpp"

namespace officebot::lab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using officebot::test::read_file;
using officebot::test::scratch;

// A CSV line split on commas outside quotes, quotes undone (enough for these tables).
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(TrialsCsv, FlattensParamsAndMetricsIntoNamedColumns) {
  const json trials = json::parse(R"([
    {"experiment": "e", "variant": "people", "run": "e/people/0000", "index": 0, "seed": 13267528759384558437,
     "params": {"faults": {"people": 3}, "to": "random", "budgets": {"go-to-room": 6000}},
     "metrics": {"success": true, "steps": 4828, "path_ratio": 1.25, "start": [0.5, 0.25, -1.5],
                 "summary": "delivered: parcel2 released 0.034 m from place1, \"radius\" 0.05"}},
    {"experiment": "e", "variant": "none", "run": "e/none/0001", "index": 1, "seed": 7,
     "params": {"faults": {}, "to": "random"},
     "metrics": {"success": false, "steps": 6001, "failed_reason": "go-to-room not reached", "object_distance": null}}
  ])");
  const auto rows = lines(trials_csv(trials));
  ASSERT_EQ(rows.size(), 3u);
  const auto head = cells(rows[0]);
  const std::vector<std::string> expected = {
      "experiment", "variant", "run", "index", "seed",
      // params: the first trial's keys (sorted, nested ones flattened), then the second's new one
      "params.budgets.go-to-room", "params.faults.people", "params.to", "params.faults",
      "metrics.path_ratio", "metrics.start", "metrics.steps", "metrics.success", "metrics.summary",
      "metrics.failed_reason", "metrics.object_distance"};
  EXPECT_EQ(head, expected);
  const auto a = cells(rows[1]);
  const auto b = cells(rows[2]);
  ASSERT_EQ(a.size(), head.size());
  ASSERT_EQ(b.size(), head.size());
  EXPECT_EQ(a[4], "13267528759384558437");  // a 64-bit seed exactly
  EXPECT_EQ(a[5], "6000");
  EXPECT_EQ(a[6], "3");
  EXPECT_EQ(a[8], "");  // the first trial has faults.people, not an empty faults map
  EXPECT_EQ(a[9], "1.25");
  EXPECT_EQ(a[10], "[0.5,0.25,-1.5]");
  EXPECT_EQ(a[11], "4828");
  EXPECT_EQ(a[12], "true");
  EXPECT_EQ(a[13], "delivered: parcel2 released 0.034 m from place1, \"radius\" 0.05");
  EXPECT_NE(rows[1].find("\"delivered: parcel2 released 0.034 m from place1, \"\"radius\"\" 0.05\""), std::string::npos);
  EXPECT_EQ(b[6], "");  // no people in the second trial
  EXPECT_EQ(b[8], "{}");
  EXPECT_EQ(b[12], "false");
  EXPECT_EQ(b[14], "go-to-room not reached");
  EXPECT_EQ(b[15], "");  // null
  EXPECT_THROW((void)trials_csv(json::object()), std::invalid_argument);
  EXPECT_THROW((void)trials_csv(json::array({1})), std::invalid_argument);
}

TEST(TrialsCsv, ARunWritesOneRowPerTrialWithResultsJsonsNumbers) {
  const auto dir = scratch("trials_csv_run");
  const auto file = test::table1_experiment(dir, 3);
  const RunSummary s = test::run(file, dir / "out", 2);
  ASSERT_TRUE(s.report);
  const json results = json::parse(read_file(dir / "out/results.json"));
  const auto& trials = results.at("trials");
  const auto rows = lines(read_file(dir / "out/trials.csv"));
  ASSERT_EQ(rows.size(), trials.size() + 1);
  const auto head = cells(rows[0]);
  const auto column = [&](const std::string& name) {
    for (std::size_t c = 0; c < head.size(); ++c) {
      if (head[c] == name) return c;
    }
    ADD_FAILURE() << "no column " << name << " in " << rows[0];
    return head.size();
  };
  const std::size_t variant = column("variant"), steps = column("metrics.steps"), jitter = column("params.jitter");
  ASSERT_LT(steps, head.size());
  for (std::size_t t = 0; t < trials.size(); ++t) {
    const auto row = cells(rows[t + 1]);
    ASSERT_EQ(row.size(), head.size()) << rows[t + 1];
    EXPECT_EQ(row[variant], trials[t].at("variant").get<std::string>());
    EXPECT_EQ(std::stod(row[steps]), trials[t].at("metrics").at("steps").get<double>());
    EXPECT_DOUBLE_EQ(std::stod(row[jitter]), 0.2);
  }
  // `officebot report` rebuilds it from results.json, byte for byte.
  const std::string before = read_file(dir / "out/trials.csv");
  fs::remove(dir / "out/trials.csv");
  write_report(dir / "out", test::registry());
  EXPECT_EQ(read_file(dir / "out/trials.csv"), before);
}

}  // namespace
}  // namespace officebot::lab
