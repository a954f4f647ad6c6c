// officebot validate / run / merge / report as a user runs them: exit codes, messages, files.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "cli_support.hpp"
#include "support.hpp"

namespace officebot::lab {
namespace {

namespace fs = std::filesystem;
using officebot::test::read_file;
using officebot::test::scratch;
using test::officebot;

TEST(LabCli, ValidateDescribesTheShippedExample) {
  const auto file = officebot::test::source_dir() / "experiments/examples/abstract-table1.yaml";
  const auto r = officebot("validate " + file.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find(": valid"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 experiment(s), 60 trial(s)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 variant(s) x 30 repetition(s): no-adjustment, adjustment"), std::string::npos) << r.output;
}

// tests/data/bad/: every case is refused with its place and message, exit code 2, and writes
// nothing: an experiment file by validate and by run; another file by the command that reads it.
TEST(LabCli, EveryCatalogueCaseIsRefused) {
  const fs::path bad = officebot::test::source_dir() / "tests/data/bad";
  const YAML::Node catalogue = YAML::LoadFile((bad / "catalogue.yaml").string());
  ASSERT_GE(catalogue["cases"].size(), 21u);
  const auto out = scratch("labcli_catalogue") / "out";
  const auto expand = [&](std::string command, const fs::path& file) {
    for (const auto& [key, value] : {std::pair<std::string, std::string>{"{file}", file.string()}, {"{out}", out.string()}}) {
      for (auto at = command.find(key); at != std::string::npos; at = command.find(key)) command.replace(at, key.size(), value);
    }
    return command;
  };
  for (const auto& c : catalogue["cases"]) {
    const std::string file = c["file"].as<std::string>();
    SCOPED_TRACE(file);
    const std::string want = (bad / c["at"].as<std::string>()).string() + ": " + c["message"].as<std::string>();
    std::vector<std::string> commands;
    if (c["command"]) {
      commands.push_back(expand(c["command"].as<std::string>(), bad / file));
    } else {
      commands.push_back("validate " + (bad / file).string());
      commands.push_back("run " + (bad / file).string() + " --out " + out.string());
    }
    for (const auto& command : commands) {
      // Relative paths in a command are the catalogue folder's.
      const auto r = test::shell("cd '" + bad.string() + "' && " + OFFICEBOT_BIN + " " + command);
      EXPECT_EQ(r.code, 2) << command << "\n" << r.output;
      EXPECT_NE(r.output.find(want), std::string::npos) << command << "\nwant: " << want << "\ngot: " << r.output;
      if (c["then"]) {
        EXPECT_GT(r.output.find(c["then"].as<std::string>()), r.output.find(want)) << r.output;
      }
      EXPECT_FALSE(fs::exists(out)) << command;
    }
  }
}

TEST(LabCli, BadInputIsRefusedWithItsPlaceAndNothingIsWritten) {
  const auto dir = scratch("labcli_bad");
  std::string text = read_file(test::table1_experiment(dir, 2));
  text.replace(text.find("metric: steps, baseline"), 13, "metric: steps, baseline: nope, b");
  const auto file = officebot::test::write_file(dir / "bad.yaml", text);
  const auto v = officebot("validate " + file.string());
  EXPECT_EQ(v.code, 2);
  EXPECT_NE(v.output.find(file.string() + ":"), std::string::npos) << v.output;
  const auto r = officebot("run " + file.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  const auto shard = officebot("run " + (dir / "t1.yaml").string() + " --shard 2/2 --out " + (dir / "out").string());
  EXPECT_EQ(shard.code, 2) << shard.output;
  EXPECT_NE(shard.output.find("expected i/N with 0 <= i < N"), std::string::npos) << shard.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(LabCli, RunThenReportRebuildsTheSameReport) {
  const auto dir = scratch("labcli_run");
  const auto file = test::table1_experiment(dir, 4);
  const auto out = dir / "out";
  const auto r = officebot("run " + file.string() + " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("8 of 8 trial(s) run, 0 kept from before"), std::string::npos) << r.output;
  // stderr is not a terminal here: no progress bar, but plain lines for a Slurm or CI log, every
  // 10 s by default (this run is shorter: the end's line only), every trial with --progress-every 0.
  EXPECT_EQ(r.output.find("trials  "), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find('\r'), std::string::npos) << r.output;
  const auto progress_counts = [](const std::string& output) {
    std::vector<int> counts;
    for (std::size_t at = output.find("progress: "); at != std::string::npos; at = output.find("progress: ", at + 1)) {
      counts.push_back(std::stoi(output.substr(at + 10)));
    }
    return counts;
  };
  EXPECT_EQ(progress_counts(r.output), std::vector<int>{8}) << r.output;
  EXPECT_NE(r.output.find("progress: 8/8 trials (100 %), "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" steps/s, ETA 0:00\n"), std::string::npos) << r.output;
  const auto often = officebot("run " + file.string() + " --progress-every 0 --out " + (dir / "often").string());
  ASSERT_EQ(often.code, 0) << often.output;
  const std::vector<int> counts = progress_counts(often.output);
  ASSERT_FALSE(counts.empty()) << often.output;
  EXPECT_TRUE(std::is_sorted(counts.begin(), counts.end()) &&
              std::adjacent_find(counts.begin(), counts.end()) == counts.end()) << often.output;
  EXPECT_EQ(counts.back(), 8) << often.output;
  const auto quiet = officebot("run " + file.string() + " -q --out " + (dir / "quiet").string());
  ASSERT_EQ(quiet.code, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("progress: "), std::string::npos) << quiet.output;
  const std::string md = read_file(out / "report.md");
  EXPECT_NE(md.find("Bullet "), std::string::npos);  // the app's versions in the provenance
  // A second run into the same folder needs --resume.
  const auto again = officebot("run " + file.string() + " --out " + out.string());
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.output.find("add --resume to continue it"), std::string::npos) << again.output;
  fs::remove(out / "report.md");
  fs::remove(out / "report.html");
  const auto rep = officebot("report " + out.string());
  ASSERT_EQ(rep.code, 0) << rep.output;
  EXPECT_EQ(read_file(out / "report.md"), md);
  EXPECT_TRUE(fs::exists(out / "report.html"));
}

TEST(LabCli, ShardsMergedByTheCommandEqualALocalRun) {
  const auto dir = scratch("labcli_shards");
  const auto file = test::table1_experiment(dir, 5);
  ASSERT_EQ(officebot("run " + file.string() + " -q --out " + (dir / "local").string()).code, 0);
  for (int i = 0; i < 2; ++i) {
    const auto r = officebot("run " + file.string() + " -q --shard " + std::to_string(i) + "/2 --out " +
                             (dir / ("s" + std::to_string(i))).string());
    ASSERT_EQ(r.code, 0) << r.output;
  }
  const auto m = officebot("merge " + (dir / "all").string() + " " + (dir / "s0").string() + " " + (dir / "s1").string());
  ASSERT_EQ(m.code, 0) << m.output;
  EXPECT_EQ(read_file(dir / "all/results.json"), read_file(dir / "local/results.json"));
}

}  // namespace
}  // namespace officebot::lab
