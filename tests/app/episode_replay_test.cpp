// Tests render/src/episode_replay.cpp: replay.html of real episodes (Bullet, OSMesa, OpenCV) — its JSON
// blob's records against what the episode's observers saw at those steps (counts, steps, poses,
// propositions, activations, frames decoded against the robot's frames), that the page fetches
// nothing, the command line's --replay / --replay-every and the lab's replay: true, the report's
// links, and the bad values each refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "officebot/render/episode_replay.hpp"
#include "officebot/trials/episode_setup.hpp"
#include "lab_setup.hpp"
#include "officebot/core/error.hpp"
#include "officebot/lab/spec.hpp"
#include "officebot/perception/doors.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/sim/delivery.hpp"
#include "lab_support.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace officebot::render {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using officebot::test::officebot;
using officebot::test::Outcome;

// Standard base64 back to bytes (the frames in the blob).
std::string unbase64(const std::string& s) {
  static const std::string k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned v = 0;
  int bits = 0;
  for (char c : s) {
    if (c == '=') break;
    const auto at = k.find(c);
    if (at == std::string::npos) continue;
    v = (v << 6) | static_cast<unsigned>(at);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((v >> bits) & 0xff);
    }
  }
  return out;
}

cv::Mat decode_jpeg(const std::string& base64) {
  const std::string bytes = unbase64(base64);
  return cv::imdecode(std::vector<std::uint8_t>(bytes.begin(), bytes.end()), cv::IMREAD_COLOR);
}

// Mean absolute difference (levels, all channels) between a decoded BGR frame and an RGB image.
double mad(const cv::Mat& bgr, const Image& seen) {
  double sum = 0;
  for (int y = 0; y < seen.height; ++y) {
    for (int x = 0; x < seen.width; ++x) {
      const auto& v = bgr.at<cv::Vec3b>(y, x);
      const std::uint8_t* s = seen.at(x, y);
      sum += std::abs(v[2] - s[0]) + std::abs(v[1] - s[1]) + std::abs(v[0] - s[2]);
    }
  }
  return sum / (3.0 * seen.width * seen.height);
}

// What the page should hold at the steps it records (N, 2N, ..., and the last).
class Seen final : public sim::DeliveryObserver {
 public:
  explicit Seen(int every) : every_(every) {}
  void on_step(const sim::DeliveryRecord& r) override {
    ++steps;
    if (r.step % every_ != 0 && !r.last) return;
    at.push_back(r.step);
    poses.push_back(r.pose);
    frames.push_back(*r.frame);
    modules.push_back(r.module);
    behaviours.push_back(r.behaviour);
    std::vector<std::size_t> truth;
    const auto values = r.modules->propositions().values();
    for (std::size_t p = 0; p < values.size(); ++p) {
      if (values[p] != 0) truth.push_back(p);
    }
    truths.push_back(truth);
    const auto navigate = *r.modules->find("navigate");
    std::vector<double> a;
    for (const auto& b : r.modules->report(navigate).behaviours) a.push_back(b.activation);
    navigate_activations.push_back(a);
  }
  long steps = 0;
  std::vector<long> at;
  std::vector<robot::Pose2> poses;
  std::vector<Image> frames;
  std::vector<std::string> modules, behaviours;
  std::vector<std::vector<std::size_t>> truths;
  std::vector<std::vector<double>> navigate_activations;

 private:
  int every_;
};

struct Episode {
  std::string html;
  json data;
  Seen seen;
  long records = 0, frames = 0;
  std::size_t propositions = 0;
};

// A delivery 2 -> 1 from the corridor, capped at `steps`, recorded every `every` steps.
Episode run_episode(long steps, int every, int camera_every) {
  trials::Loaded l(trials::EpisodeFiles{test::asset("office/office.yaml"), test::asset("robots/khepera2.yaml"),
                        test::asset("networks/paper.yaml"), test::asset("networks/perception.yaml"), std::nullopt});
  const auto* start = l.office.start("corridor");
  world::World world(l.office);
  robot::Robot robot(l.model, world, {start->pose.x(), start->pose.y(), start->pose.z()});
  render::OsmesaCamera camera(l.office);
  const perception::DoorDetector detector(l.office, l.model, l.perception_config.detector);
  sim::FixedSubGoals goals = sim::FixedSubGoals::delivery(2, 1);
  ReplayOptions o;
  o.every = every;
  o.camera_every = camera_every;
  o.title = "test";
  EpisodeReplay replay(world, o);
  Episode e{"", json(), Seen(every), 0, 0, l.modules.vocabulary().propositions.size()};
  sim::DeliveryConfig config;
  config.max_steps = steps;
  config.camera_every = camera_every;
  (void)sim::run_delivery({world, robot, camera, detector, *l.perceiver, l.modules, *l.primitives, goals}, {2, 1}, config,
                          {&replay, &e.seen});
  e.html = replay.html();
  e.data = replay_data(e.html);
  e.records = replay.records();
  e.frames = replay.frames();
  return e;
}

TEST(EpisodeReplay, A200StepEpisodeEvery7StepsHas29RecordsMatchingTheStepsTheyRecord) {
  const Episode e = run_episode(200, 7, 1);
  ASSERT_EQ(e.seen.steps, 200);
  const json& d = e.data;
  EXPECT_EQ(d.at("format"), "officebot-replay/1");
  EXPECT_EQ(d.at("steps"), 200);
  EXPECT_EQ(d.at("every"), 7);
  EXPECT_DOUBLE_EQ(d.at("step_length_s").get<double>(), 0.032);
  // Steps 7, 14, ..., 196 and the last, 200: ceil(200 / 7) = 29 records; a frame each (the camera
  // looks every step, so no two records share one).
  const json& records = d.at("records");
  ASSERT_EQ(records.size(), 29u);
  EXPECT_EQ(e.records, 29);
  EXPECT_EQ(e.frames, 29);
  EXPECT_EQ(d.at("frames").size(), 29u);
  ASSERT_EQ(e.seen.at.size(), 29u);
  EXPECT_EQ(records.front().at("step"), 7);
  EXPECT_EQ(records.at(27).at("step"), 196);
  EXPECT_EQ(records.back().at("step"), 200);
  EXPECT_EQ(d.at("propositions").size(), e.propositions);
  const int width = d.at("office").at("width"), height = d.at("office").at("height");
  long previous = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const json& r = records[i];
    EXPECT_GT(r.at("step").get<long>(), previous) << i;  // strictly increasing
    previous = r.at("step");
    EXPECT_EQ(r.at("step"), e.seen.at[i]);
    EXPECT_EQ(r.at("frame"), i);
    EXPECT_EQ(r.at("frame_step"), e.seen.at[i]);
    EXPECT_NEAR(r.at("pose")[0].get<double>(), e.seen.poses[i].x, 0.0005) << i;
    EXPECT_NEAR(r.at("pose")[1].get<double>(), e.seen.poses[i].y, 0.0005) << i;
    EXPECT_EQ(r.at("module"), e.seen.modules[i]);
    EXPECT_EQ(r.at("behaviour"), e.seen.behaviours[i]);
    EXPECT_EQ(r.at("true").get<std::vector<std::size_t>>(), e.seen.truths[i]) << i;
    const json& nav = r.at("activations").at("navigate").at("values");
    ASSERT_EQ(nav.size(), e.seen.navigate_activations[i].size());
    for (std::size_t b = 0; b < nav.size(); ++b) EXPECT_NEAR(nav[b].get<double>(), e.seen.navigate_activations[i][b], 0.0005);
    // The marker lies on the office image.
    EXPECT_GT(r.at("marker")[0].get<double>(), 0);
    EXPECT_LT(r.at("marker")[0].get<double>(), width);
    EXPECT_GT(r.at("marker")[1].get<double>(), 0);
    EXPECT_LT(r.at("marker")[1].get<double>(), height);
    // The frame: a 160 x 120 JPEG within a few levels of the robot's frame of that step.
    const cv::Mat f = decode_jpeg(d.at("frames")[i].get<std::string>());
    ASSERT_EQ(f.cols, 160) << i;
    ASSERT_EQ(f.rows, 120) << i;
    EXPECT_LT(mad(f, e.seen.frames[i]), 4.0) << i;
  }
  // Events land in the record that follows them: "activate go-to-room 2" at step 1, in record 0.
  ASSERT_FALSE(records[0].at("events").empty());
  EXPECT_EQ(records[0].at("events")[0][0], 1);
  EXPECT_EQ(records[0].at("events")[0][1], "activate go-to-room 2");
}

// Self-contained: nothing is fetched, one inline script for the page beside the data.
TEST(EpisodeReplay, ThePageFetchesNothing) {
  const Episode e = run_episode(60, 10, 1);
  const std::string& h = e.html;
  for (const char* s : {"http://", "https://", "<script src", "<link", "@import", "url(", "//cdn"}) {
    EXPECT_EQ(h.find(s), std::string::npos) << s;
  }
  // Images only as data: URIs: the office (PNG) in the page, the frames (JPEG) in the data.
  std::size_t n = 0;
  for (auto at = h.find("<img"); at != std::string::npos; at = h.find("<img", at + 1)) ++n;
  EXPECT_EQ(n, 2u);
  EXPECT_NE(h.find("<img id=\"office\" alt=\"the office from above with the path\" src=\"data:image/png;base64,iVBOR"),
            std::string::npos);
  EXPECT_EQ(h.find("src=\"http"), std::string::npos);
  std::size_t scripts = 0;
  for (auto at = h.find("<script"); at != std::string::npos; at = h.find("<script", at + 1)) ++scripts;
  EXPECT_EQ(scripts, 2u);  // the JSON blob and the page's script
  EXPECT_EQ(e.data.at("records").size(), 6u);  // steps 10, 20, ..., 60
  // The first JPEG begins as JPEGs do (FF D8 FF: "/9j/" in base64).
  EXPECT_EQ(e.data.at("frames")[0].get<std::string>().substr(0, 4), "/9j/");
}

// The camera every 4th step, a record every 2nd: records at steps 2, 4, ..., 100 show the frames
// of steps 1, 1, 5, 5, ...: 50 records, 25 frames, each stored once.
TEST(EpisodeReplay, RecordsBetweenCameraFramesShareTheLastFrame) {
  const Episode e = run_episode(100, 2, 4);
  const json& records = e.data.at("records");
  ASSERT_EQ(records.size(), 50u);
  EXPECT_EQ(e.frames, 25);
  EXPECT_EQ(e.data.at("frames").size(), 25u);
  for (std::size_t i = 0; i < records.size(); ++i) {
    const long step = records[i].at("step");
    EXPECT_EQ(step, 2 * static_cast<long>(i + 1));
    EXPECT_EQ(records[i].at("frame_step"), step - (step - 1) % 4) << i;
    EXPECT_EQ(records[i].at("frame"), i / 2) << i;
  }
  EXPECT_EQ(e.data.at("camera_every"), 4);
}

TEST(EpisodeReplay, BadOptionsAreRefused) {
  const world::OfficeModel office = world::load_office(test::asset("office/office.yaml"));
  const world::World world(office);
  for (int every : {0, -3}) {
    ReplayOptions o;
    o.every = every;
    EXPECT_THROW(EpisodeReplay(world, o), std::invalid_argument) << every;
  }
  ReplayOptions o;
  o.camera_every = 0;
  EXPECT_THROW(EpisodeReplay(world, o), std::invalid_argument);
  o = {};
  o.jpeg_quality = 101;
  EXPECT_THROW(EpisodeReplay(world, o), std::invalid_argument);
  EXPECT_THROW((void)replay_data("<html></html>"), std::runtime_error);
}

// --- the command line -------------------------------------------------------------------------

TEST(EpisodeReplayCli, ReplayWritesReplayHtmlBesideTheOtherOutputs) {
  const auto dir = test::scratch("replay_cli");
  const Outcome r = officebot("episode --from 2 --to 1 --max-steps 120 --quiet --replay --replay-every 25 --out " +
                              (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("replay: " + (dir / "out/replay.html").string() + " (5 records, 5 frames, "), std::string::npos)
      << r.output;
  const std::string html = test::read_file(dir / "out/replay.html");
  const json d = replay_data(html);
  std::vector<long> steps;
  for (const auto& rec : d.at("records")) steps.push_back(rec.at("step"));
  EXPECT_EQ(steps, (std::vector<long>{25, 50, 75, 100, 120}));  // ceil(120 / 25) = 5
  EXPECT_EQ(d.at("title"), "delivery 2 -> 1, seed 1");
  const json summary = json::parse(test::read_file(dir / "out/summary.json"));
  EXPECT_EQ(summary.at("replay").at("file"), "replay.html");
  EXPECT_EQ(summary.at("replay").at("every"), 25);
  EXPECT_EQ(summary.at("replay").at("records"), 5);
  EXPECT_EQ(summary.at("replay").at("bytes"), html.size());
  for (const char* f : {"trace.csv", "trajectory.png", "summary.json", "replay.html"}) {
    EXPECT_TRUE(fs::is_regular_file(dir / "out" / f)) << f;
  }
  EXPECT_FALSE(fs::exists(dir / "out/.replay.html.tmp"));
}

// --tasks with the camera every 4th step: records every 10th show the frame of the camera step
// before (9, 17, 29, 37, ...).
TEST(EpisodeReplayCli, APlannerEpisodeRecordsAtTheCameraRate) {
  const auto dir = test::scratch("replay_cli_tasks");
  const std::string tasks = (test::source_dir() / "experiments/paper/tasks/table1.yaml").string();
  const Outcome r = officebot("episode --tasks " + tasks + " --max-steps 90 --camera-every 4 --quiet --replay " +
                              "--replay-every 10 --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const json d = replay_data(test::read_file(dir / "out/replay.html"));
  std::vector<long> frame_steps;
  for (const auto& rec : d.at("records")) frame_steps.push_back(rec.at("frame_step"));
  EXPECT_EQ(frame_steps, (std::vector<long>{9, 17, 29, 37, 49, 57, 69, 77, 89}));
  EXPECT_EQ(d.at("frames").size(), 9u);
  EXPECT_EQ(d.at("camera_every"), 4);
  const json summary = json::parse(test::read_file(dir / "out/summary.json"));
  EXPECT_EQ(summary.at("replay").at("records"), 9);
}

TEST(EpisodeReplayCli, BadReplayValuesExitTwoAndWriteNothing) {
  const auto dir = test::scratch("replay_cli_bad");
  const std::string base = "episode --from 2 --to 1 --max-steps 20 --out " + (dir / "out").string() + " ";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--replay --replay-every 0", "--replay-every: Value 0 not in range 1 to 100000"},
      {"--replay --replay-every -3", "--replay-every: Value -3 not in range 1 to 100000"},
      {"--replay --replay-every many", "--replay-every: Value many not in range 1 to 100000"},
      {"--replay-every 5", "--replay-every requires --replay"},
      {"--replay=maybe", "Could not convert: --replay = maybe"},
  };
  for (const auto& [args, what] : cases) {
    const Outcome r = officebot(base + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  const Outcome help = officebot("episode --help");
  EXPECT_NE(help.output.find("--replay-every"), std::string::npos);
}

// --- the lab's kinds --------------------------------------------------------------------------

fs::path experiment(const fs::path& dir, const std::string& kind, const std::string& params) {
  return app::test_support::lab_experiment(dir, "replay", kind, params);
}

using app::test_support::run_lab;

TEST(EpisodeReplayLab, ReplayTrueWritesReplayHtmlForBothKindsAndTheReportLinksIt) {
  const auto dir = test::scratch("replay_lab");
  const std::map<std::string, std::pair<std::string, std::size_t>> kinds{
      {"delivery", {"  from: 2\n  to: 1\n  max_steps: 120\n  replay: true\n", 6}},  // 120 / 20 (the default)
      {"tasks", {"  tasks: " + (test::source_dir() / "tests/data/lab/two_tasks.yaml").string() +
                     "\n  max_steps: 90\n  camera_every: 4\n  replay: true\n  replay_every: 9\n",
                 10}},  // 90 / 9
  };
  for (const auto& [kind, spec] : kinds) {
    const json results = app::test_support::run_lab(experiment(dir / kind, kind, spec.first), dir / kind / "out");
    const json& t = results.at("trials").at(0);
    const json& artefacts = t.at("artefacts");
    EXPECT_NE(std::find(artefacts.begin(), artefacts.end(), "replay.html"), artefacts.end()) << kind << artefacts.dump();
    const fs::path run_dir = dir / kind / "out/runs" / t.at("run").get<std::string>();
    const json d = replay_data(test::read_file(run_dir / "replay.html"));
    EXPECT_EQ(d.at("records").size(), spec.second) << kind;
    EXPECT_EQ(d.at("steps"), t.at("metrics").at("steps")) << kind;
    const std::string src = "runs/" + t.at("run").get<std::string>() + "/replay.html";
    const std::string html = test::read_file(dir / kind / "out/report.html");
    EXPECT_NE(html.find("<h3>Replays</h3>"), std::string::npos) << kind;
    EXPECT_NE(html.find("<a href=\"" + src + "\">" + src + "</a> (a page to scrub through the run)"), std::string::npos)
        << kind;
    const std::string md = test::read_file(dir / kind / "out/report.md");
    EXPECT_NE(md.find("[" + src + "](" + src + ")"), std::string::npos) << md;
  }
  // No replay asked: no replay artefact, no Replays section.
  const json results = app::test_support::run_lab(experiment(dir / "none", "delivery", "  from: 2\n  to: 1\n  max_steps: 20\n"), dir / "none/out");
  EXPECT_EQ(results.at("trials").at(0).at("artefacts"), json::parse(R"(["path.json"])"));
  EXPECT_EQ(test::read_file(dir / "none/out/report.html").find("Replays"), std::string::npos);
}

TEST(EpisodeReplayLab, BadReplayParamsAreRefusedAtTheirLine) {
  const auto dir = test::scratch("replay_lab_bad");
  lab::Registry registry;
  app::register_lab(registry);
  // Line 9 is "params:", so the third parameter is on line 12.
  const std::vector<std::tuple<std::string, std::string, int, std::string>> cases{
      {"delivery", "  from: 2\n  to: 1\n  replay: \"yes\"\n", 12, "replay: expected true or false, got the string \"yes\""},
      {"delivery", "  from: 2\n  to: 1\n  replay: yes\n", 12, "replay: expected true or false, got 'yes'"},
      {"delivery", "  from: 2\n  to: 1\n  replay: 'true'\n", 12, "replay: expected true or false, got the string \"true\""},
      {"delivery", "  from: 2\n  to: 1\n  replay: [1]\n", 12, "replay: expected true or false, got a list"},
      {"delivery", "  from: 2\n  to: 1\n  replay_every: 8\n", 12, "replay_every is for replay: true"},
      {"delivery", "  from: 2\n  to: 1\n  replay: false\n  replay_every: 8\n", 13, "replay_every is for replay: true"},
      {"delivery", "  from: 2\n  to: 1\n  replay: true\n  replay_every: 0\n", 13, "replay_every: expected an integer in 1..100000"},
      {"delivery", "  from: 2\n  to: 1\n  replay: true\n  replay_every: -5\n", 13, "replay_every: expected an integer in 1..100000"},
      {"delivery", "  from: 2\n  to: 1\n  replay: true\n  replay_every: 2.5\n", 13, "expected an integer for replay_every, got '2.5'"},
      {"delivery", "  from: 2\n  to: 1\n  replay: true\n  replay_every: \"20\"\n", 13, "replay_every: expected an integer, not a quoted string"},
      {"tasks", "  tasks: " + (test::source_dir() / "tests/data/lab/two_tasks.yaml").string() + "\n  max_steps: 9\n  replay: on\n",
       12, "replay: expected true or false, got 'on'"},
  };
  for (const auto& [kind, params, line, what] : cases) {
    const fs::path file = experiment(dir, kind, params);
    try {
      (void)lab::load_plan(file, registry);
      ADD_FAILURE() << "accepted: " << params;
    } catch (const LoadError& e) {
      EXPECT_EQ(e.mark().line, line) << e.what();
      EXPECT_NE(e.message().find(what), std::string::npos) << e.what();
    }
  }
  // ... and `officebot validate` says so with the file and line, exit 2.
  const fs::path file = experiment(dir, "delivery", "  from: 2\n  to: 1\n  replay: \"yes\"\n");
  const Outcome r = officebot("validate " + file.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("replay.yaml:12:"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace officebot::render
