// The runner and the results store: identical results.json whatever the job count, shards or
// resumption; the expected files; the report's numbers are results.json's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "officebot/core/error.hpp"
#include "officebot/lab/files.hpp"
#include "officebot/lab/report.hpp"
#include "officebot/lab/tables.hpp"
#include "support.hpp"

namespace officebot::lab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using officebot::test::read_file;
using officebot::test::scratch;

std::size_t count_results(const fs::path& dir) {
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "runs")) n += e.path().filename() == "result.json";
  return n;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

bool is_png(const fs::path& p) { return read_file(p).substr(0, 8) == "\x89PNG\r\n\x1a\n"; }

TEST(Runner, TheDiscussionFollowsItsExperimentInBothReports) {
  const auto dir = scratch("runner_discussion");
  const auto file = test::table1_experiment(dir, 2, 0.2,
                                            "discussion: |\n  Our steps are longer.\n\n  - first reason\n"
                                            "    continued\n  - second <reason>\n");
  (void)test::run(file, dir / "out", 1);
  const std::string md = read_file(dir / "out/report.md");
  const auto heading = md.find("**Where ours differ from the paper, and why**\n\nOur steps are longer.\n\n- first reason\n");
  ASSERT_NE(heading, std::string::npos) << md;
  EXPECT_LT(md.find("figures/timeline.png"), heading);  // after the experiment's figures
  EXPECT_LT(heading, md.find("## Provenance"));
  const std::string html = read_file(dir / "out/report.html");
  EXPECT_NE(html.find("<h3>Where ours differ from the paper, and why</h3>\n<p>Our steps are longer.</p>\n"
                      "<ul>\n<li>first reason continued</li>\n<li>second &lt;reason&gt;</li>\n</ul>\n"),
            std::string::npos);
}

TEST(Runner, ARunWritesEveryExpectedFile) {
  const auto dir = scratch("runner_files");
  const auto file = test::table1_experiment(dir, 5);
  const RunSummary s = test::run(file, dir / "out", 2);
  EXPECT_EQ(s.total, 10u);
  EXPECT_EQ(s.ran, 10u);
  EXPECT_TRUE(s.report);
  const fs::path out = dir / "out";
  for (const char* f : {"plan.json", "results.json", "provenance.json", "report.md", "report.html"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  EXPECT_FALSE(fs::exists(out / ".incomplete"));
  for (const char* f : {"bars", "hist", "timeline"}) EXPECT_TRUE(is_png(out / "figures" / (std::string(f) + ".png"))) << f;
  for (const char* v : {"adjustment", "no-adjustment"}) {
    for (int i = 0; i < 5; ++i) {
      const fs::path run = out / "runs/t1" / v / ("000" + std::to_string(i));
      EXPECT_TRUE(fs::is_regular_file(run / "result.json")) << run;
      EXPECT_EQ(read_file(run / "trace.csv").substr(0, 19), "step,kind,task,text") << run;
    }
  }
  const json results = json::parse(read_file(out / "results.json"));
  EXPECT_TRUE(results.at("complete").get<bool>());
  ASSERT_EQ(results.at("trials").size(), 10u);
  // Plan order: variants as listed, then index.
  EXPECT_EQ(results.at("trials")[0].at("variant"), "no-adjustment");
  EXPECT_EQ(results.at("trials")[4].at("index"), 4);
  EXPECT_EQ(results.at("trials")[5].at("variant"), "adjustment");
  EXPECT_EQ(results.at("trials")[5].at("seed"), results.at("trials")[0].at("seed"));  // paired
  EXPECT_EQ(results.at("trials")[5].at("metrics").at("tasks"), 7);
  EXPECT_TRUE(results.at("trials")[5].at("metrics").at("success").get<bool>());
}

// Without jitter every trial is Table 1 in the planner tests' office: 3000 steps in plain priority
// order and 2700 with adjustment (tests/planner/abstract_episode_test.cpp derives both by hand),
// so the table holds exactly those numbers and a 10 % reduction with a zero-width interval.
TEST(Runner, WithoutJitterTheTableHoldsTheHandWorkedTable1) {
  const auto dir = scratch("runner_table1");
  (void)test::run(test::table1_experiment(dir, 3, 0.0), dir / "out", 1);
  const json results = json::parse(read_file(dir / "out/results.json"));
  const json& t = results.at("tables")[0];
  EXPECT_EQ(t.at("id"), "table1");
  EXPECT_DOUBLE_EQ(t.at("rows")[0].at("mean").get<double>(), 3000.0);
  EXPECT_DOUBLE_EQ(t.at("rows")[1].at("mean").get<double>(), 2700.0);
  EXPECT_DOUBLE_EQ(t.at("rows")[0].at("difference").get<double>(), 3000.0 - 3956.0);
  EXPECT_NEAR(t.at("reduction").at("percent").get<double>(), 10.0, 1e-12);
  EXPECT_NEAR(t.at("reduction").at("percent_low").get<double>(), 10.0, 1e-12);
  EXPECT_NEAR(t.at("reduction").at("paper_percent").get<double>(), 100 * (1 - 3264.0 / 3956.0), 1e-12);
  EXPECT_EQ(results.at("trials")[0].at("metrics").at("order"), "1 2 5 7 3 6 4");
  EXPECT_EQ(results.at("trials")[3].at("metrics").at("order"), "1 3 2 5 7 6 4");
  const json& outcomes = results.at("tables")[1];
  EXPECT_EQ(outcomes.at("rows")[0].at("counts").at("done"), 3);
}

TEST(Runner, OneAndTwoJobsGiveByteIdenticalResults) {
  const auto dir = scratch("runner_jobs");
  const auto file = test::table1_experiment(dir, 12);
  (void)test::run(file, dir / "one", 1);
  (void)test::run(file, dir / "two", 2);
  const std::string a = read_file(dir / "one/results.json");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, read_file(dir / "two/results.json"));
  EXPECT_EQ(read_file(dir / "one/report.md").substr(0, 2000), read_file(dir / "two/report.md").substr(0, 2000));
  EXPECT_EQ(read_file(dir / "one/runs/t1/adjustment/0007/trace.csv"), read_file(dir / "two/runs/t1/adjustment/0007/trace.csv"));
  // The seeds matter: the jitter makes trials differ.
  const json r = json::parse(a);
  std::set<long> steps;
  for (const auto& t : r.at("trials")) steps.insert(t.at("metrics").at("steps").get<long>());
  EXPECT_GT(steps.size(), 5u);
}

TEST(Runner, TwoShardsMergedEqualTheWholeRun) {
  const auto dir = scratch("runner_shards");
  const auto file = test::table1_experiment(dir, 7);
  (void)test::run(file, dir / "whole", 2);
  const RunSummary s0 = test::run(file, dir / "s0", 1, false, Shard::parse("0/2"));
  const RunSummary s1 = test::run(file, dir / "s1", 1, false, Shard::parse("1/2"));
  EXPECT_EQ(s0.mine, 7u);  // 14 trials, even global indices
  EXPECT_EQ(s1.mine, 7u);
  EXPECT_FALSE(s0.report);
  // A shard folder is obviously not a report.
  EXPECT_FALSE(fs::exists(dir / "s0/results.json"));
  EXPECT_FALSE(fs::exists(dir / "s0/report.html"));
  EXPECT_TRUE(fs::exists(dir / "s0/.incomplete"));
  EXPECT_TRUE(fs::exists(dir / "s1/shard-1-of-2.json"));
  EXPECT_EQ(count_results(dir / "s0"), 7u);

  // One shard alone cannot be merged into a whole.
  EXPECT_THROW((void)merge_results(dir / "half", {dir / "s0"}, test::registry(), {}), std::runtime_error);
  EXPECT_TRUE(fs::exists(dir / "half/.incomplete"));
  EXPECT_FALSE(fs::exists(dir / "half/results.json"));

  const RunSummary m = merge_results(dir / "merged", {dir / "s0", dir / "s1"}, test::registry(), {});
  EXPECT_TRUE(m.report);
  EXPECT_EQ(read_file(dir / "merged/results.json"), read_file(dir / "whole/results.json"));
  EXPECT_FALSE(fs::exists(dir / "merged/.incomplete"));
  EXPECT_EQ(read_file(dir / "merged/runs/t1/no-adjustment/0003/trace.csv"),
            read_file(dir / "whole/runs/t1/no-adjustment/0003/trace.csv"));
  // Merging into one of the shard folders works too.
  (void)merge_results(dir / "s1", {dir / "s0", dir / "s1"}, test::registry(), {});
  EXPECT_EQ(read_file(dir / "s1/results.json"), read_file(dir / "whole/results.json"));
}

TEST(Runner, AResumedRunEqualsAnUninterruptedOne) {
  const auto dir = scratch("runner_resume");
  const auto file = test::table1_experiment(dir, 10);
  (void)test::run(file, dir / "whole", 2);
  (void)test::run(file, dir / "cut", 2);
  // Simulate a run killed half-way: some results gone (one only half-written), no results.json.
  int removed = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "cut/runs")) {
    if (e.path().filename() == "result.json" && (removed++ % 3) == 0) fs::remove(e.path());
  }
  std::ofstream(dir / "cut/runs/t1/adjustment/0001/result.json") << "{\"experiment\": \"t1\", \"vari";
  fs::remove(dir / "cut/results.json");
  fs::remove(dir / "cut/report.html");
  officebot::test::write_file(dir / "cut/.incomplete", "killed");
  const std::size_t left = count_results(dir / "cut");

  // Without --resume the folder is refused, and nothing in it changes.
  EXPECT_THROW((void)test::run(file, dir / "cut", 1), LoadError);
  EXPECT_EQ(count_results(dir / "cut"), left);

  const RunSummary s = test::run(file, dir / "cut", 1, true);
  EXPECT_EQ(s.kept + s.ran, 20u);
  EXPECT_EQ(s.ran, 20u - (left - 1));  // the half-written one is run again
  EXPECT_EQ(read_file(dir / "cut/results.json"), read_file(dir / "whole/results.json"));
  EXPECT_FALSE(fs::exists(dir / "cut/.incomplete"));
  // Resuming a complete folder runs nothing and rewrites the same results.
  const RunSummary again = test::run(file, dir / "cut", 2, true);
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(read_file(dir / "cut/results.json"), read_file(dir / "whole/results.json"));
}

TEST(Runner, AFolderOfAnotherPlanIsRefused) {
  const auto dir = scratch("runner_other");
  (void)test::run(test::table1_experiment(dir, 2), dir / "out", 1);
  const auto other = test::table1_experiment(dir, 3);  // same name, more repetitions
  try {
    (void)test::run(other, dir / "out", 1, true);
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("holds the results of a different plan"), std::string::npos) << e.what();
  }
  fs::create_directories(dir / "stuff");
  officebot::test::write_file(dir / "stuff/notes.txt", "mine");
  EXPECT_THROW((void)test::run(other, dir / "stuff", 1), LoadError);
  EXPECT_FALSE(fs::exists(dir / "stuff/runs"));
}

// Every number of every table in results.json appears, formatted as the report formats it, in
// report.md and in report.html; every figure is embedded.
TEST(Runner, TheReportShowsTheNumbersOfResultsJson) {
  const auto dir = scratch("runner_report");
  (void)test::run(test::table1_experiment(dir, 6), dir / "out", 2);
  const json results = json::parse(read_file(dir / "out/results.json"));
  const std::string md = read_file(dir / "out/report.md");
  const std::string html = read_file(dir / "out/report.html");
  std::size_t checked = 0;
  for (const auto& t : results.at("tables")) {
    for (const auto& row : t.at("rows")) {
      for (const char* k : {"mean", "sd", "min", "max", "ci_low", "ci_high", "difference"}) {
        if (!row.contains(k) || !row.at(k).is_number()) continue;
        const std::string n = format_number(row.at(k));
        EXPECT_NE(md.find(n), std::string::npos) << t.at("id") << " " << k << " " << n;
        EXPECT_NE(html.find(n), std::string::npos) << t.at("id") << " " << k << " " << n;
        ++checked;
      }
    }
    if (t.contains("reduction")) {
      for (const char* k : {"percent", "percent_low", "percent_high", "paper_percent", "difference_points"}) {
        const std::string n = format_number(t.at("reduction").at(k));
        EXPECT_NE(md.find(n), std::string::npos) << k << " " << n;
        EXPECT_NE(html.find(n), std::string::npos) << k << " " << n;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 20u);
  // The paper's numbers beside ours.
  EXPECT_NE(md.find("| 3956.0 |"), std::string::npos);
  EXPECT_NE(md.find("804.0 / 1930.0 / 5370.0"), std::string::npos);
  // Three figures inlined, one <table> per table part (compare gives two).
  EXPECT_EQ(occurrences(html, "<img src=\"data:image/png;base64,iVBORw0KGgo"), 3u);  // the PNG signature
  EXPECT_EQ(occurrences(html, "<table id="), 4u);
  // Provenance: the hash of the experiment file.
  EXPECT_NE(md.find(sha256_file(dir / "t1.yaml")), std::string::npos);

  // The report rebuilt from results.json alone is the same (figures too).
  const std::string bars = read_file(dir / "out/figures/bars.png");
  fs::remove(dir / "out/report.md");
  fs::remove_all(dir / "out/figures");
  write_report(dir / "out", test::registry());
  EXPECT_EQ(read_file(dir / "out/report.md"), md);
  EXPECT_EQ(read_file(dir / "out/figures/bars.png"), bars);
}

// The same experiment over three seeds: each set's min / mean / max are those of its own trials,
// the spread across the sets is worked from them, and the report prints both.
TEST(Runner, ASpreadTableRepeatsTheTrialsOverSeeds) {
  const auto dir = scratch("runner_spread");
  const auto src = officebot::test::source_dir();
  const std::string text = "format: officebot-experiment/1\nname: spread\nkind: abstract-tasks\nseed: 3\nrepetitions: 6\n"
                           "planner: " + (src / "assets/library/planner.yaml").string() +
                           "\nlibrary: " + (src / "assets/library/library.yaml").string() +
                           "\nparams:\n  tasks: " + (src / "experiments/paper/tasks/table1.yaml").string() +
                           "\n  jitter: 0.3\n" + test::kOfficeParams +
                           "variants:\n  - {name: s3}\n  - {name: s4, seed: 4}\n  - {name: s5, seed: 5}\n"
                           "tables:\n  - {id: sp, type: spread, metric: steps}\n"
                           "paper:\n  sp: {min: 804, mean: 1930, max: 5370}\n";
  const auto file = officebot::test::write_file(dir / "spread.yaml", text);
  (void)test::run(file, dir / "out", 2);
  const json results = json::parse(read_file(dir / "out/results.json"));
  std::map<std::string, std::vector<double>> steps;
  std::map<std::string, std::set<std::uint64_t>> seeds;
  for (const auto& t : results.at("trials")) {
    steps[t.at("variant")].push_back(t.at("metrics").at("steps").get<double>());
    seeds[t.at("variant")].insert(t.at("seed").get<std::uint64_t>());
  }
  ASSERT_EQ(steps.size(), 3u);
  // Other seeds, other draws: no trial seed is shared between the sets.
  for (const auto& [v, s] : seeds) EXPECT_EQ(s.size(), 6u) << v;
  EXPECT_NE(steps["s3"], steps["s4"]);
  const json& table = results.at("tables")[0];
  ASSERT_EQ(table.at("type"), "spread");
  std::vector<double> means;
  double lowest_min = 1e18, highest_max = 0, sum_of_maxes = 0;
  for (const auto& row : table.at("rows")) {
    const auto& x = steps[row.at("variant").get<std::string>()];
    double sum = 0;
    for (double v : x) sum += v;
    EXPECT_NEAR(row.at("mean").get<double>(), sum / x.size(), 1e-9);
    EXPECT_EQ(row.at("min").get<double>(), *std::min_element(x.begin(), x.end()));
    EXPECT_EQ(row.at("max").get<double>(), *std::max_element(x.begin(), x.end()));
    means.push_back(sum / x.size());
    lowest_min = std::min(lowest_min, row.at("min").get<double>());
    highest_max = std::max(highest_max, row.at("max").get<double>());
    sum_of_maxes += row.at("max").get<double>();
  }
  EXPECT_EQ(table.at("rows")[1].at("seed"), 4);
  EXPECT_EQ(table.at("rows")[0].at("seed"), 3);
  const double m = (means[0] + means[1] + means[2]) / 3;
  double ss = 0;
  for (double v : means) ss += (v - m) * (v - m);
  const json& across_mean = table.at("across")[1];
  ASSERT_EQ(across_mean.at("statistic"), "mean");
  EXPECT_EQ(across_mean.at("sets"), 3);
  EXPECT_NEAR(across_mean.at("mean").get<double>(), m, 1e-9);
  EXPECT_NEAR(across_mean.at("sd").get<double>(), std::sqrt(ss / 2), 1e-9);
  EXPECT_EQ(across_mean.at("low").get<double>(), *std::min_element(means.begin(), means.end()));
  EXPECT_EQ(across_mean.at("paper"), 1930);
  EXPECT_EQ(table.at("across")[0].at("low").get<double>(), lowest_min);
  EXPECT_NEAR(table.at("across")[2].at("mean").get<double>(), sum_of_maxes / 3, 1e-9);
  EXPECT_EQ(table.at("pooled").at("n"), 18);
  EXPECT_EQ(table.at("pooled").at("max").get<double>(), highest_max);
  const std::string md = read_file(dir / "out/report.md");
  EXPECT_NE(md.find("| mean | 3 | " + format_number(m) + " | " + format_number(std::sqrt(ss / 2)) + " | "), std::string::npos) << md;
  EXPECT_NE(md.find("| s4 | 4 | 6 | "), std::string::npos) << md;
  EXPECT_NE(md.find("| all, pooled |  | 18 | "), std::string::npos) << md;
}

// A 2-D sweep drawn as a heat map, and a trace figure from the runs' trace.csv.
TEST(Runner, SweepsGiveAHeatMapAndTracesALineChart) {
  const auto dir = scratch("runner_sweep");
  const auto src = officebot::test::source_dir();
  std::string text = "format: officebot-experiment/1\nname: sweep\nkind: abstract-tasks\nseed: 3\nrepetitions: 3\n"
                     "planner: " + (src / "assets/library/planner.yaml").string() +
                     "\nlibrary: " + (src / "assets/library/library.yaml").string() +
                     "\nparams:\n  tasks: " + (src / "experiments/paper/tasks/table1.yaml").string() +
                     "\n  jitter: 0.2\n" + test::kOfficeParams +
                     "sweep:\n  switch_slack_steps: [0, 500, 2000]\n  fetch_steps: [20, 50, 100]\n"
                     "figures:\n  - {id: heat, type: heatmap, metric: steps, x: switch_slack_steps, y: fetch_steps}\n"
                     "  - {id: trace, type: trace, variant: 'default@switch_slack_steps=500,fetch_steps=50', columns: [task], run: 0}\n";
  const auto file = officebot::test::write_file(dir / "sweep.yaml", text);
  const RunSummary s = test::run(file, dir / "out", 2);
  EXPECT_EQ(s.total, 27u);
  EXPECT_TRUE(is_png(dir / "out/figures/heat.png"));
  EXPECT_TRUE(is_png(dir / "out/figures/trace.png"));
  EXPECT_EQ(read_file(dir / "out/report.md").find("could not be drawn"), std::string::npos);
}

// mp4_sample_entry reads the codec of an MP4's first sample entry from its boxes (ISO/IEC
// 14496-12: moov/trak/mdia/minf/stbl/stsd; stsd's version + flags and entry count, then the
// entry's size and type), never from media data that happens to hold the same letters.
TEST(Report, TheMp4SampleEntryIsFoundThroughTheBoxes) {
  const auto dir = scratch("mp4_sample_entry");
  const auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return dir / name;
  };
  const auto box = [](const std::string& type, const std::string& payload) {
    const std::size_t n = 8 + payload.size();
    std::string b{static_cast<char>(n >> 24), static_cast<char>((n >> 16) & 0xff), static_cast<char>((n >> 8) & 0xff),
                  static_cast<char>(n & 0xff)};
    return b + type + payload;
  };
  const auto movie = [&](const std::string& codec) {
    const std::string stsd = box("stsd", std::string(7, '\0') + '\1' + box(codec, std::string(8, '\0')));
    return box("moov", box("mvhd", std::string(12, '\0')) +
                           box("trak", box("mdia", box("minf", box("stbl", stsd)))));
  };
  const std::string ftyp = box("ftyp", "isom");
  // The media data first (as FFmpeg writes it), holding "stsd" and "mp4v" by chance.
  const std::string mdat = box("mdat", std::string("stsd") + std::string(12, '\0') + "mp4v");
  EXPECT_EQ(mp4_sample_entry(write("h264.mp4", ftyp + mdat + movie("avc1"))), "avc1");
  EXPECT_EQ(mp4_sample_entry(write("mp4v.mp4", ftyp + movie("mp4v") + mdat)), "mp4v");
  EXPECT_EQ(mp4_sample_entry(write("no_moov.mp4", ftyp + mdat)), "");
  const std::string whole = ftyp + movie("avc1");
  EXPECT_EQ(mp4_sample_entry(write("cut.mp4", whole.substr(0, whole.size() - 10))), "");  // a box larger than the file
  EXPECT_EQ(mp4_sample_entry(dir / "missing.mp4"), "");
}

}  // namespace
}  // namespace officebot::lab
