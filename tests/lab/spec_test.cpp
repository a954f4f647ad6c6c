// Experiment files: loading, every error with its place, variants, sweeps, includes and seeds.
#include <gtest/gtest.h>

#include <optional>
#include <set>

#include "officebot/core/error.hpp"
#include "officebot/core/rng.hpp"
#include "support.hpp"

namespace officebot::lab {
namespace {

namespace fs = std::filesystem;
using officebot::test::scratch;
using officebot::test::write_file;

// The message of the LoadError that loading `text` (as file x.yaml in a scratch folder) throws.
std::string error_of(const std::string& name, const std::string& text) {
  const auto dir = scratch("spec_" + name);
  const auto file = write_file(dir / "x.yaml", text);
  try {
    (void)load_plan(file, test::registry());
  } catch (const LoadError& e) {
    const std::string what = e.what();
    return what.substr(what.find("x.yaml"));
  }
  return "(no error)";
}

std::string good_head() {
  const auto src = officebot::test::source_dir();
  return "format: officebot-experiment/1\nname: e\nkind: abstract-tasks\nplanner: " +
         (src / "assets/library/planner.yaml").string() + "\nlibrary: " + (src / "assets/library/library.yaml").string() +
         "\nparams:\n  tasks: " + (src / "experiments/paper/tasks/table1.yaml").string() + std::string(test::kOfficeParams);
}

// Lines of good_head(): 1 format, 2 name, 3 kind, 4 planner, 5 library, 6 params, 7 tasks, 8 rooms,
// 9 travel, 10-14 rows, 15 max_steps; what a test appends starts at line 16.

TEST(Spec, TheShippedExampleLoads) {
  const Plan plan = load_plan(officebot::test::source_dir() / "experiments/examples/abstract-table1.yaml", test::registry());
  ASSERT_EQ(plan.experiments.size(), 1u);
  const Experiment& e = plan.experiments[0];
  EXPECT_EQ(e.name, "abstract-table1");
  EXPECT_EQ(e.kind, "abstract-tasks");
  EXPECT_EQ(e.repetitions, 30);
  ASSERT_EQ(e.variants.size(), 2u);
  EXPECT_EQ(e.variants[0].name, "no-adjustment");
  EXPECT_EQ(e.variants[0].params.at("adjustment"), false);
  EXPECT_EQ(e.variants[1].params.at("adjustment"), true);
  // The variant overrides merge into the experiment's params.
  EXPECT_EQ(e.variants[1].params.at("jitter"), 0.2);
  EXPECT_EQ(e.variants[1].params.at("travel").size(), 5u);
  EXPECT_EQ(plan.trials().size(), 60u);
  ASSERT_EQ(e.tables.size(), 2u);
  EXPECT_EQ(e.tables[0].paper.at("no-adjustment"), 3956);
  // Files hashed: the experiment, planner, library and the task file it names.
  ASSERT_EQ(plan.files.size(), 4u);
  EXPECT_EQ(plan.files[0].path, "abstract-table1.yaml");
  EXPECT_EQ(plan.files[3].path, "../paper/tasks/table1.yaml");
  EXPECT_EQ(plan.files[0].sha256.size(), 64u);
}

TEST(Spec, TheShippedSweepIsAFourByFiveGrid) {
  const Plan plan = load_plan(officebot::test::source_dir() / "experiments/examples/abstract-sweep.yaml", test::registry());
  const auto& vs = plan.experiments.at(0).variants;
  ASSERT_EQ(vs.size(), 20u);
  EXPECT_EQ(vs[0].name, "default@switch_slack_steps=0,deadline_unit_steps=250");
  EXPECT_EQ(vs[19].params.at("deadline_unit_steps"), 2000);
  EXPECT_EQ(vs[19].params.at("switch_slack_steps"), 2000);
  EXPECT_EQ(plan.trials().size(), 200u);
}

TEST(Spec, EveryErrorNamesItsPlace) {
  EXPECT_EQ(error_of("format", "format: officebot-experiment/2\nkind: abstract-tasks\n"),
            "x.yaml:1:9: format version 2 is not supported (this build reads version 1)");
  EXPECT_EQ(error_of("kind", "format: officebot-experiment/1\nkind: nope\n"),
            "x.yaml:2:7: unknown trial kind 'nope' (registered: abstract-tasks)");
  EXPECT_EQ(error_of("none", "format: officebot-experiment/1\nname: x\n"),
            "x.yaml:1:1: an experiment file needs a 'kind' (what each trial runs) or an 'include' list");
  EXPECT_EQ(error_of("key", good_head() + "repetition: 3\n"),
            "x.yaml:16:1: unknown key 'repetition' (expected one of: format, name, description, include, office, robot, "
            "modules, planner, library, kind, params, variants, sweep, seed, repetitions, paper, tables, figures, discussion)");
  EXPECT_EQ(error_of("param", good_head() + "  jiter: 0.1\n"),
            "x.yaml:16:3: unknown key 'jiter' (expected one of: tasks, rooms, travel, fetch_steps, deliver_steps, "
            "start_room, jitter, max_steps, adjustment, switch_slack_steps, deadline_unit_steps, trace, order)");
  EXPECT_EQ(error_of("order", good_head() + "variants:\n  - {name: a, params: {order: greedy}}\n"),
            "x.yaml:17:31: order: expected planner or optimal, not 'greedy'");
  EXPECT_EQ(error_of("variant", good_head() + "variants:\n  - {name: a, params: {jitter: 2}}\n"),
            "x.yaml:17:32: 'jitter' = 2 is out of range: expected a number in [0, 0.95]");
  EXPECT_EQ(error_of("baseline", good_head() + "tables:\n  - {id: t, type: compare, metric: steps, baseline: off, treatment: default}\n"),
            "x.yaml:17:53: unknown variant 'off' (variants: default)");
  EXPECT_EQ(error_of("table", good_head() + "tables:\n  - {id: t, type: pie, metric: steps}\n"),
            "x.yaml:17:19: unknown table type 'pie' (expected compare, summary, outcomes or spread)");
  EXPECT_EQ(error_of("paper", good_head() + "paper:\n  table9: {default: 1}\n"), "x.yaml:17:3: paper: no table 'table9' in this file");
  EXPECT_EQ(error_of("figure", good_head() + "figures:\n  - {id: f, type: pie}\n"),
            "x.yaml:17:19: unknown figure type 'pie' (expected one of: bars, histogram, heatmap, timeline, trace)");
  EXPECT_EQ(error_of("heatmap", good_head() + "figures:\n  - {id: f, type: heatmap, metric: steps, x: jitter, y: fetch_steps}\n"),
            "x.yaml:17:46: x: 'jitter' is not a swept parameter of variant 'default' (a heat map needs a 2-D sweep)");
  EXPECT_EQ(error_of("run", good_head() + "figures:\n  - {id: f, type: timeline, variant: default, run: 5}\n"),
            "x.yaml:17:52: run: expected min, median, max or a trial index 0..0");
  EXPECT_EQ(error_of("name", good_head() + "variants:\n  - {name: ../up}\n"),
            "x.yaml:17:12: variant name '../up': names are 1-100 characters of letters, digits and . _ @ = , + - and do "
            "not start with '.'");
  EXPECT_EQ(error_of("travel", good_head() + "variants:\n  - {name: a, params: {travel: [[0, 1], [1, 0]]}}\n"),
            "x.yaml:17:32: travel: expected 5 rows (the corridor and each room)");
}

TEST(Spec, MissingTaskFileIsAnErrorAtItsKey) {
  const auto src = officebot::test::source_dir();
  std::string text = good_head();
  text.replace(text.find("experiments/paper/tasks/table1.yaml"), 35, "experiments/paper/tasks/nope.yaml");
  const std::string e = error_of("tasks", text);
  EXPECT_EQ(e.substr(0, 12), "x.yaml:7:10:") << e;
  EXPECT_NE(e.find("nope.yaml' does not exist"), std::string::npos) << e;
}

TEST(Spec, IncludesJoinExperimentsAndRefuseCycles) {
  const auto dir = scratch("spec_include");
  fs::create_directories(dir / "sub");
  test::table1_experiment(dir / "sub", 2, 0.1, "", "first");
  test::table1_experiment(dir / "sub", 3, 0.1, "", "second");
  // The second file's table and figure ids clash with the first's: rename them.
  std::string second = officebot::test::read_file(dir / "sub/second.yaml");
  for (const std::string id : {"table1", "outcomes", "spread", "bars", "hist", "timeline"}) {
    for (std::size_t at = 0; (at = second.find("id: " + id, at)) != std::string::npos; at += 4) second.insert(at + 4, "s-");
    for (std::size_t at = 0; (at = second.find("  " + id + ": {", at)) != std::string::npos; at += 4) second.insert(at + 2, "s-");
  }
  for (std::size_t at = 0; (at = second.find("paper: table1}", at)) != std::string::npos; at += 4) second.insert(at + 7, "s-");
  write_file(dir / "sub/second.yaml", second);
  const auto top = write_file(dir / "all.yaml",
                              "format: officebot-experiment/1\nname: all\ndescription: both\ninclude: [sub/first.yaml, sub/second.yaml]\n");
  const Plan plan = load_plan(top, test::registry());
  ASSERT_EQ(plan.experiments.size(), 2u);
  EXPECT_EQ(plan.name, "all");
  EXPECT_EQ(plan.experiments[1].file, "sub/second.yaml");
  EXPECT_EQ(plan.trials().size(), 2u * 2 + 3u * 2);

  write_file(dir / "a.yaml", "format: officebot-experiment/1\ninclude: [b.yaml]\n");
  write_file(dir / "b.yaml", "format: officebot-experiment/1\ninclude: [a.yaml]\n");
  try {
    (void)load_plan(dir / "a.yaml", test::registry());
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("include cycle: a.yaml -> b.yaml -> a.yaml"), std::string::npos) << e.what();
  }
  // The same table id in two included files.
  write_file(dir / "dup.yaml", "format: officebot-experiment/1\ninclude: [sub/first.yaml, sub/first.yaml]\n");
  EXPECT_THROW((void)load_plan(dir / "dup.yaml", test::registry()), LoadError);
}

TEST(Spec, SweepsCrossTheVariantsWithAGrid) {
  const auto dir = scratch("spec_sweep");
  const auto file = write_file(dir / "s.yaml", good_head() + "variants:\n  - {name: off, params: {adjustment: false}}\n"
                                                             "  - {name: on}\nsweep:\n  jitter: [0, 0.1]\n"
                                                             "  switch_slack_steps: [0, 500, 1000]\n");
  const Plan plan = load_plan(file, test::registry());
  const auto& vs = plan.experiments[0].variants;
  ASSERT_EQ(vs.size(), 12u);
  EXPECT_EQ(vs[0].name, "off@jitter=0,switch_slack_steps=0");
  EXPECT_EQ(vs[5].name, "off@jitter=0.1,switch_slack_steps=1000");
  EXPECT_EQ(vs[5].params.at("jitter"), 0.1);
  EXPECT_EQ(vs[5].params.at("switch_slack_steps"), 1000);
  EXPECT_EQ(vs[5].params.at("adjustment"), false);
  EXPECT_EQ(vs[6].name, "on@jitter=0,switch_slack_steps=0");
  EXPECT_FALSE(vs[6].params.contains("adjustment"));
  EXPECT_EQ(vs[6].sweep, (nlohmann::json{{"jitter", 0}, {"switch_slack_steps", 0}}));
}

// A trial's seed is a function of the experiment seed and its index only: the same for every
// variant (paired comparisons), different between indices, whatever the order trials are asked in.
TEST(Spec, TrialSeedsDependOnlyOnTheExperimentSeedAndTheIndex) {
  Experiment e;
  e.seed = 2012;
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 1000; ++i) seen.insert(e.trial_seed(i));
  EXPECT_EQ(seen.size(), 1000u);
  EXPECT_EQ(e.trial_seed(17), Rng(2012).derive(std::uint64_t{17}).seed());
  std::vector<std::uint64_t> backwards;
  for (int i = 999; i >= 0; --i) backwards.push_back(e.trial_seed(i));
  EXPECT_EQ(backwards.back(), e.trial_seed(0));
  EXPECT_EQ(backwards.front(), e.trial_seed(999));
  Experiment other = e;
  other.name = "other";
  EXPECT_EQ(other.trial_seed(5), e.trial_seed(5));
  other.seed = 2013;
  EXPECT_NE(other.trial_seed(5), e.trial_seed(5));
}

// A variant's own seed (listed, or a sweep over `seed`) re-draws its trials; the others keep the
// experiment's seed and stay paired. Bad seeds and a one-variant spread are refused at their place.
TEST(Spec, AVariantsOwnSeedRedrawsItsTrials) {
  const auto dir = scratch("spec_variant_seed");
  const auto file = write_file(dir / "s.yaml", good_head() + "seed: 2012\nvariants:\n  - {name: a}\n  - {name: b, seed: 2013}\n"
                                                             "sweep:\n  seed: [5, 6]\n");
  const Plan plan = load_plan(file, test::registry());
  const Experiment& e = plan.experiments[0];
  ASSERT_EQ(e.variants.size(), 4u);
  EXPECT_EQ(e.variants[0].name, "a@seed=5");
  EXPECT_EQ(e.variants[3].name, "b@seed=6");
  EXPECT_EQ(e.variants[3].seed, std::optional<std::uint64_t>(6));  // the sweep's value wins over the listed one
  EXPECT_FALSE(e.variants[3].params.contains("seed"));             // not a parameter of the kind
  EXPECT_EQ(e.trial_seed(e.variants[0], 3), Rng(5).derive(std::uint64_t{3}).seed());
  EXPECT_EQ(e.trial_seed(e.variants[3], 3), Rng(6).derive(std::uint64_t{3}).seed());
  EXPECT_EQ(Plan::from_json(plan.to_json()).experiments[0].variants[1].seed, std::optional<std::uint64_t>(6));

  const auto listed = write_file(dir / "l.yaml", good_head() + "seed: 2012\nvariants:\n  - {name: a}\n  - {name: b, seed: 2013}\n");
  const Plan p2 = load_plan(listed, test::registry());
  const auto& v = p2.experiments[0].variants;
  EXPECT_FALSE(v[0].seed.has_value());
  EXPECT_EQ(p2.experiments[0].trial_seed(v[0], 4), p2.experiments[0].trial_seed(4));
  EXPECT_EQ(p2.experiments[0].trial_seed(v[1], 4), Rng(2013).derive(std::uint64_t{4}).seed());

  EXPECT_EQ(error_of("seed_neg", good_head() + "variants:\n  - {name: a, seed: -1}\n"),
            "x.yaml:17:21: a seed must be an integer in [0, 2^53]");
  EXPECT_EQ(error_of("seed_frac", good_head() + "sweep:\n  seed: [1, 2.5]\n"), "x.yaml:17:13: a seed must be an integer in [0, 2^53]");
  EXPECT_EQ(error_of("seed_text", good_head() + "seed: lots\n"),
            "x.yaml:16:7: expected a number for a seed (an integer >= 0), got 'lots'");
  EXPECT_EQ(error_of("spread_one", good_head() + "tables:\n  - {id: t, type: spread, metric: steps}\n"),
            "x.yaml:17:19: a spread table needs at least two variants (the same trials under other seeds)");
  EXPECT_EQ(error_of("spread_paper", good_head() + "variants:\n  - {name: a}\n  - {name: b, seed: 3}\n"
                                                   "tables:\n  - {id: t, type: spread, metric: steps}\npaper:\n  t: {a: 3}\n"),
            "x.yaml:22:7: paper.t: expected min, mean, max (and source, note)");
}

TEST(Spec, ThePlanSurvivesItsJsonForm) {
  const auto dir = scratch("spec_json");
  const Plan plan = load_plan(test::table1_experiment(dir, 4), test::registry());
  const nlohmann::json j = plan.to_json();
  EXPECT_EQ(Plan::from_json(j).to_json(), j);
  EXPECT_EQ(j.at("experiments")[0].at("tables")[0].at("paper").at("adjustment"), 3264);
  EXPECT_EQ(run_id(plan.experiments[0], plan.experiments[0].variants[1], 3), "t1/adjustment/0003");
}

}  // namespace
}  // namespace officebot::lab
