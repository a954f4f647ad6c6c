// The slow ones: a run killed at a random moment then resumed, mpirun -np 2, the report in headless
// Chromium. Labelled `long`.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <map>
#include <random>
#include <set>
#include <thread>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "support.hpp"

namespace officebot::lab {
namespace {

namespace fs = std::filesystem;
using officebot::test::read_file;
using officebot::test::scratch;
using test::officebot;

// Under the asan preset, OpenMPI 4.1's own allocations outlive MPI_Finalize (in its dlclosed
// components, so LeakSanitizer cannot name them): the ranks run without leak detection, address
// and undefined-behaviour checks stay on. Other builds ignore the variable.
constexpr const char* kMpiEnv = "ASAN_OPTIONS=detect_leaks=0 ";

std::size_t count_results(const fs::path& dir) {
  std::size_t n = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir / "runs", ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    n += it->path().filename() == "result.json";
  }
  return n;
}

// SIGKILL at a random moment (after a random number of trials are stored), then --resume: the
// results equal an uninterrupted run's, and the killed folder never looked like a report.
TEST(LabLong, ARunKilledAtARandomMomentAndResumedEqualsAnUninterruptedOne) {
  const auto dir = scratch("lablong_kill");
  const auto file = test::table1_experiment(dir, 300);  // 600 trials, a few seconds
  ASSERT_EQ(officebot("run " + file.string() + " -q --jobs 2 --out " + (dir / "whole").string()).code, 0);
  std::mt19937 pick(static_cast<unsigned>(std::random_device{}()));
  const std::size_t kill_after = std::uniform_int_distribution<std::size_t>(5, 400)(pick);
  const fs::path out = dir / "killed";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::freopen("/dev/null", "w", stdout);
    execl(OFFICEBOT_BIN, OFFICEBOT_BIN, "run", file.c_str(), "-q", "--jobs", "2", "--out", out.c_str(), nullptr);
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (count_results(out) < kill_after && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed (after " << kill_after << " trials)";
  EXPECT_TRUE(fs::exists(out / ".incomplete"));
  EXPECT_FALSE(fs::exists(out / "results.json"));
  EXPECT_FALSE(fs::exists(out / "report.html"));
  const std::size_t stored = count_results(out);
  EXPECT_GE(stored, kill_after);
  EXPECT_LT(stored, 600u);

  const auto r = officebot("run " + file.string() + " --resume --jobs 2 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("kept from before"), std::string::npos);
  EXPECT_EQ(read_file(out / "results.json"), read_file(dir / "whole/results.json")) << "killed after " << stored;
  EXPECT_FALSE(fs::exists(out / ".incomplete"));
}

// SIGKILL in a loop: a run is killed after a random number of stored trials, resumed and killed
// again, several times; after every kill each stored result.json parses and the folder never
// looks like a report; the last resume completes and equals an uninterrupted run.
TEST(LabLong, ARunKilledAgainAndAgainAndResumedEqualsAnUninterruptedOne) {
  const auto dir = scratch("lablong_kill_loop");
  const auto file = test::table1_experiment(dir, 300);  // 600 trials
  ASSERT_EQ(officebot("run " + file.string() + " -q --jobs 2 --out " + (dir / "whole").string()).code, 0);
  const unsigned seed = static_cast<unsigned>(std::random_device{}());
  std::mt19937 pick(seed);
  const fs::path out = dir / "killed";
  std::size_t stored = 0;
  int kills = 0;
  for (int round = 0; round < 6; ++round) {
    const std::size_t kill_after = stored + std::uniform_int_distribution<std::size_t>(5, 80)(pick);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      std::freopen("/dev/null", "w", stdout);
      std::freopen("/dev/null", "w", stderr);
      if (round == 0) {
        execl(OFFICEBOT_BIN, OFFICEBOT_BIN, "run", file.c_str(), "-q", "--jobs", "2", "--out", out.c_str(), nullptr);
      } else {
        execl(OFFICEBOT_BIN, OFFICEBOT_BIN, "run", file.c_str(), "-q", "--resume", "--jobs", "2", "--out", out.c_str(),
              nullptr);
      }
      _exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (count_results(out) < kill_after && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    if (!WIFSIGNALED(status)) break;  // it finished first: nothing left to kill
    ++kills;
    EXPECT_FALSE(fs::exists(out / "results.json")) << "seed " << seed << ", round " << round;
    EXPECT_FALSE(fs::exists(out / "report.html")) << "seed " << seed << ", round " << round;
    std::error_code ec;
    std::size_t parsed = 0;
    for (auto it = fs::recursive_directory_iterator(out / "runs", ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      if (it->path().filename() != "result.json") continue;
      EXPECT_TRUE(nlohmann::json::accept(read_file(it->path()))) << it->path() << ", seed " << seed;
      ++parsed;
    }
    EXPECT_GE(parsed, stored) << "a stored trial was lost (seed " << seed << ")";
    stored = parsed;
  }
  EXPECT_GE(kills, 3) << "seed " << seed;
  const auto r = officebot("run " + file.string() + " --resume --jobs 2 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(read_file(out / "results.json"), read_file(dir / "whole/results.json")) << "seed " << seed << ", " << kills << " kills";
  EXPECT_FALSE(fs::exists(out / ".incomplete"));
}

TEST(LabLong, MpirunWithTwoRanksEqualsALocalRun) {
  const std::string mpiexec = OFFICEBOT_MPIEXEC;
  if (mpiexec.empty() || !fs::exists(mpiexec)) GTEST_SKIP() << "mpirun is not installed";
  const auto dir = scratch("lablong_mpi");
  const auto file = test::table1_experiment(dir, 9);
  ASSERT_EQ(officebot("run " + file.string() + " -q --jobs 1 --out " + (dir / "local").string()).code, 0);
  const auto r = test::shell(std::string(kMpiEnv) + "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 " +
                             mpiexec + " --allow-run-as-root --oversubscribe -np 2 " + OFFICEBOT_BIN + " run " +
                             file.string() + " --jobs 1 --out " + (dir / "mpi").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("on 2 MPI ranks"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(dir / "mpi/results.json"), read_file(dir / "local/results.json"));
  EXPECT_EQ(read_file(dir / "mpi/runs/t1/adjustment/0005/trace.csv"), read_file(dir / "local/runs/t1/adjustment/0005/trace.csv"));
  const auto prov = nlohmann::json::parse(read_file(dir / "mpi/provenance.json"));
  EXPECT_EQ(prov.at("ranks"), 2);
}

// Every file of a results folder that must not depend on how the run was spread: results.json,
// plan.json, the figures and every run's result.json and artefacts (traces, paths), by path
// relative to the folder. (report.* and provenance.json hold wall times and the command.)
std::map<std::string, std::string> outputs(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const char* f : {"results.json", "plan.json"}) out[f] = read_file(dir / f);
  for (const char* sub : {"runs", "figures"}) {
    for (const auto& e : fs::recursive_directory_iterator(dir / sub)) {
      if (e.is_regular_file()) out[fs::relative(e.path(), dir).generic_string()] = read_file(e.path());
    }
  }
  return out;
}

void expect_same_outputs(const fs::path& a, const fs::path& b) {
  const auto x = outputs(a), y = outputs(b);
  std::vector<std::string> names_x, names_y;
  for (const auto& [k, v] : x) names_x.push_back(k);
  for (const auto& [k, v] : y) names_y.push_back(k);
  ASSERT_EQ(names_x, names_y) << a << " vs " << b;
  for (const auto& [k, v] : x) EXPECT_TRUE(v == y.at(k)) << k << " differs between " << a.filename() << " and " << b.filename();
}

// The larger identity check: real simulated trials of both simulator kinds (camera on, random
// rooms and starts, traces, a variant with its own seed, planner episodes), run with --jobs 1,
// --jobs 2, three shards merged, mpirun -np 2 and a resume after losing half the stored trials:
// every results.json, trace, path and figure is byte-identical.
TEST(LabLong, TheSimulatedPlanGivesTheSameBytesWhateverJobsShardsRanksOrResume) {
  const auto dir = scratch("lablong_identity");
  const fs::path file = officebot::test::source_dir() / "tests/data/lab/identity.yaml";
  auto run = [&](const std::string& args, const fs::path& out) {
    const auto r = officebot("run " + file.string() + " -q " + args + " --out " + out.string());
    EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
  };
  run("--jobs 1", dir / "jobs1");
  const auto results = nlohmann::json::parse(read_file(dir / "jobs1/results.json"));
  ASSERT_EQ(results.at("trials").size(), 38u);
  // The trials differ from each other (they mostly run to their cap, so by the path they drove).
  std::set<double> paths;
  for (const auto& t : results.at("trials")) paths.insert(t.at("metrics").at("path_length").get<double>());
  EXPECT_GE(paths.size(), 30u);

  run("--jobs 2", dir / "jobs2");
  expect_same_outputs(dir / "jobs1", dir / "jobs2");

  for (int i = 0; i < 3; ++i) run("--jobs 2 --shard " + std::to_string(i) + "/3", dir / ("s" + std::to_string(i)));
  const auto m = officebot("merge " + (dir / "merged").string() + " " + (dir / "s0").string() + " " + (dir / "s1").string() +
                           " " + (dir / "s2").string());
  ASSERT_EQ(m.code, 0) << m.output;
  expect_same_outputs(dir / "jobs1", dir / "merged");

  // Resume: half of the stored trials (every other run folder) are lost, then --resume.
  fs::copy(dir / "jobs2", dir / "resumed", fs::copy_options::recursive);
  fs::remove(dir / "resumed/results.json");
  int lost = 0, k = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "resumed/runs")) {
    if (e.path().filename() == "result.json" && k++ % 2 == 0) {
      fs::remove(e.path());
      ++lost;
    }
  }
  ASSERT_EQ(lost, 19);
  run("--jobs 2 --resume", dir / "resumed");
  expect_same_outputs(dir / "jobs1", dir / "resumed");

  const std::string mpiexec = OFFICEBOT_MPIEXEC;
  if (mpiexec.empty() || !fs::exists(mpiexec)) GTEST_SKIP() << "mpirun is not installed";
  const auto r = test::shell(std::string(kMpiEnv) + "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 " +
                             mpiexec + " --allow-run-as-root --oversubscribe -np 2 " + OFFICEBOT_BIN + " run " +
                             file.string() + " -q --jobs 1 --out " + (dir / "mpi").string());
  ASSERT_EQ(r.code, 0) << r.output;
  expect_same_outputs(dir / "jobs1", dir / "mpi");
}

// report.html in Debian's headless Chromium: every image decodes, every table is there.
TEST(LabLong, TheHtmlReportOpensInHeadlessChromium) {
  std::string chromium;
  for (const char* c : {"/usr/bin/chromium", "/usr/bin/chromium-browser"}) {
    if (fs::exists(c)) chromium = c;
  }
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed";
  const auto dir = scratch("lablong_chromium");
  const auto file = test::table1_experiment(dir, 4);
  ASSERT_EQ(officebot("run " + file.string() + " -q --out " + (dir / "out").string()).code, 0);
  // A copy of the report with a check that writes what the browser decoded into the DOM.
  std::string html = read_file(dir / "out/report.html");
  const std::string check =
      "<script>window.addEventListener('load',()=>{const i=[...document.images];const d=document.createElement('pre');"
      "d.textContent='CHECK'+'[images='+i.length+';decoded='+i.filter(x=>x.complete&&x.naturalWidth>0).length+"
      "';tables='+document.querySelectorAll('table').length+';ids='+[...document.querySelectorAll('table')].map(t=>t.id)"
      ".join(',')+']';document.body.appendChild(d);});</script>";
  html.insert(html.rfind("</body>"), check);
  const auto page = officebot::test::write_file(dir / "check.html", html);
  const auto r = test::shell(chromium + " --headless --no-sandbox --disable-gpu --disable-background-networking "
                             "--disable-component-update --disable-sync --no-first-run --user-data-dir=" +
                             (dir / "profile").string() + " --virtual-time-budget=10000 --dump-dom file://" +
                             page.string() + " 2>/dev/null");
  const auto at = r.output.find("CHECK[images=");
  ASSERT_NE(at, std::string::npos) << r.output.substr(0, 2000);
  const std::string line = r.output.substr(at, r.output.find(']', at) - at + 1);
  EXPECT_EQ(line, "CHECK[images=3;decoded=3;tables=4;ids=table1,table1-1,outcomes,spread]");
}

}  // namespace
}  // namespace officebot::lab
