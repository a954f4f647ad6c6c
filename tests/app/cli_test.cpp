// Tests app/: the officebot command line, run as a process.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "officebot/render/png.hpp"
#include "support/l_office.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace officebot::app {
namespace {

using officebot::test::officebot;
using officebot::test::Outcome;

// The number a bench note starts with after `prefix` ("phases add up to 205.1 us" -> 205.1), and
// half the last printed digit (app/cmd_bench.cpp's number(): 2 decimals below 10, 1 below 1,000).
std::pair<double, double> noted(const std::string& note, const std::string& prefix) {
  if (note.rfind(prefix, 0) != 0) return {-1, 0};
  const double v = std::stod(note.substr(prefix.size()));
  return {v, v >= 1000 ? 0.5 : v >= 10 ? 0.05 : 0.005};
}

// officebot bench --quick: the rows are the ones asked for and every figure that follows from the
// runs' inputs or from other rows holds; the times themselves are not asserted (speed is the
// bench's business, never a test's).
// - Both control-step episodes stop at --quick's cap of 2,000 steps: the delivery 2 -> 1 takes
//   about 3,700 (docs/experiments.md, Fig. 4), and each has the nine phases of StepProfile.
// - steps/s x us per step = 10^6; the real-time factor is steps/s x 32 ms (the simulated time of
//   a step); the phases' sum in the note is the sum of the nine phase rows.
// - The video: 200 steps filmed every 4th step are 50 frames (steps 1, 5, ..., 197), one round.
// - A ratio is value / limit; the EGL rows' limits are their OSMesa twins.
TEST(Cli, BenchReportsItsRowsAndTheFiguresThatFollowFromItsRuns) {
  const auto dir = test::scratch("bench_cli");
  const auto json_file = dir / "bench.json";
  const Outcome r = officebot("bench --quick --no-throughput --json " + json_file.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(test::read_file(json_file));
  EXPECT_EQ(j.at("format"), "officebot-bench/1");
  std::map<std::string, nlohmann::json> rows;
  std::map<std::string, int> per_section;
  for (const auto& row : j.at("rows")) {
    rows[row.at("what").get<std::string>()] = row;
    ++per_section[row.at("section").get<std::string>()];
  }
  const auto value = [&](const std::string& what) { return rows.at(what).at("value").get<double>(); };
  const std::vector<std::string> phases{"sensors", "camera", "detect", "perceive", "check",
                                        "networks", "act", "physics", "record"};
  // Every step: nine phases, Bullet's share, the whole step and steps/s; every 4th: nine, two.
  const std::string every = "control step (delivery 2 -> 1, 160x120 every step, 2000 steps)";
  const std::string fourth = "control step (delivery 2 -> 1, 160x120 every 4th step, 2000 steps)";
  EXPECT_EQ(per_section[every], 9 + 3);
  EXPECT_EQ(per_section[fourth], 9 + 2);
  double sum = 0;
  for (const std::string& p : phases) {
    ASSERT_TRUE(rows.count("phase " + p)) << p;
    EXPECT_EQ(rows.at("phase " + p).at("section"), every) << p;
    EXPECT_EQ(rows.at("phase " + p + ", camera every 4th step").at("section"), fourth) << p;
    sum += value("phase " + p);
  }
  const auto [noted_sum, sum_digit] = noted(rows.at("whole step (wall / steps)").at("note"), "phases add up to ");
  EXPECT_NEAR(noted_sum, sum, sum_digit + 1e-9);
  EXPECT_NEAR(value("control steps/s (one core)") * value("whole step (wall / steps)"), 1e6, 1e-3);
  EXPECT_NEAR(value("control steps/s, camera every 4th step (one core)") *
                  value("whole step, camera every 4th step (wall / steps)"),
              1e6, 1e-3);
  // The camera-every-4th row's limit is the every-step whole step of the same run.
  EXPECT_DOUBLE_EQ(rows.at("whole step, camera every 4th step (wall / steps)").at("limit_value").get<double>(),
                   value("whole step (wall / steps)"));
  // Four camera sizes and rates, each at steps/s x 0.032 s times real time.
  EXPECT_EQ(per_section["throughput (one core)"], 4);
  for (const char* rate : {"camera 80x60 every step", "camera 160x120 every step", "camera 320x240 every step",
                           "camera 160x120 every 4th step"}) {
    ASSERT_TRUE(rows.count(rate)) << rate;
    const std::string note = rows.at(rate).at("note");
    const auto [factor, digit] = noted(note, "");
    EXPECT_TRUE(note.ends_with("x real time")) << rate << ": " << note;
    EXPECT_NEAR(factor, value(rate) * 0.032, digit + 1e-9) << rate;
  }
  // Three camera frame sizes (width x 3/4), each against the bare frame of its size.
  for (const char* size : {"80x60", "160x120", "320x240"}) {
    EXPECT_TRUE(rows.count(std::string("camera frame ") + size + " (draw + read-back)")) << size;
  }
  EXPECT_EQ(per_section["camera"], 3);
  for (const char* limited : {"phase camera", "phase detect", "sensors + physics (Bullet: 16 rays, 4 sub-steps)",
                              "whole step (wall / steps)", "whole step, camera every 4th step (wall / steps)"}) {
    EXPECT_NEAR(rows.at(limited).at("ratio").get<double>(),
                value(limited) / rows.at(limited).at("limit_value").get<double>(), 1e-9) << limited;
  }
  // Every lighting preset's frame, and two with a door toggled, each beside the one bare frame
  // of the same rounds.
  const std::string presets = "lighting presets (160x120 frame, draw + read-back; thread CPU time, interleaved rounds)";
  EXPECT_EQ(per_section[presets], 7 + 2);
  const double bare = rows.at("preset default").at("limit_value").get<double>();
  for (const char* preset : {"default", "flat", "lambert", "headlight", "shadows", "specular", "dim",
                             "default, a door opened or closed every frame", "shadows, a door opened or closed every frame"}) {
    const auto it = rows.find(std::string("preset ") + preset);
    ASSERT_NE(it, rows.end()) << preset;
    EXPECT_EQ(it->second.at("section"), presets) << preset;
    EXPECT_DOUBLE_EQ(it->second.at("limit_value").get<double>(), bare) << preset;
    EXPECT_NEAR(it->second.at("ratio").get<double>(), it->second.at("value").get<double>() / bare, 1e-9) << preset;
  }
  // The two GL backends side by side: each EGL row's limit is its OSMesa twin of the same rounds
  // (ratio = EGL / OSMesa, and the median of the per-round ratios in the note).
  for (const char* what : {"context, camera and its first frame (wall)", "camera frame, default preset",
                           "camera frame, shadows preset"}) {
    const auto& osmesa = rows.at(std::string("OSMesa: ") + what);
    const auto& egl = rows.at(std::string("EGL: ") + what);
    EXPECT_DOUBLE_EQ(egl.at("limit_value").get<double>(), osmesa.at("value").get<double>()) << what;
    EXPECT_NEAR(egl.at("ratio").get<double>(), egl.at("value").get<double>() / osmesa.at("value").get<double>(), 1e-9)
        << what;
  }
  EXPECT_EQ(rows.at("EGL: camera frame, default preset").at("note").get<std::string>().rfind("median per-round ratio ", 0),
            0u);
  EXPECT_DOUBLE_EQ(rows.at("EGL: bare frame (framebuffer object)").at("limit_value").get<double>(),
                   value("OSMesa: bare frame (OSMesa buffer)"));
  // Four synthetic networks of 10 to 10,000 behaviours; the note is the time per behaviour + link.
  int networks = 0;
  for (const auto& [what, row] : rows) {
    if (what.rfind("flat network of ", 0) != 0) continue;
    ++networks;
    const double size = std::stod(what.substr(16));
    const double links = std::stod(what.substr(what.find("behaviours, ") + 12));
    const auto [ns, digit] = noted(row.at("note"), "");
    // The name's link count is a whole number, printed exactly.
    EXPECT_NEAR(ns, row.at("value").get<double>() * 1000 / (size + links), digit + 1e-9) << what;
  }
  EXPECT_EQ(networks, 4);
  // The video: 200 steps, a frame every 4th step: 50 frames, in one round under --quick. H.264
  // opened (the note is the per-round ratio, not a fallback), its ratio value / mp4v's.
  const std::string video = "video (delivery 2 -> 1, 200 steps, 50 frames of 992x528; process CPU time, 1 interleaved round(s))";
  EXPECT_EQ(per_section[video], 4);
  const auto& h264 = rows.at("H.264 ('avc1') per frame (compose + encode)");
  EXPECT_EQ(h264.at("section"), video);
  EXPECT_NEAR(h264.at("ratio").get<double>(), h264.at("value").get<double>() / h264.at("limit_value").get<double>(), 1e-9);
  EXPECT_EQ(h264.at("note").get<std::string>().rfind("median per-round ratio ", 0), 0u) << h264.at("note");
  // Bytes, not time: H.264's file is less than half mp4v's of the same 50 frames (measured 65 KB
  // against 428 KB).
  const auto& size = rows.at("H.264 file size");
  EXPECT_LT(size.at("value").get<double>(), 0.5 * size.at("limit_value").get<double>());
  EXPECT_NE(r.output.find("[video (delivery 2 -> 1, 200 steps, 50 frames of 992x528"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[control step (delivery 2 -> 1, 160x120 every step, 2000 steps)]"), std::string::npos) << r.output;
}

TEST(Cli, TwoDrivesWithTheSameSeedWriteByteIdenticalTraces) {
  const auto a = test::scratch("drive_a"), b = test::scratch("drive_b");
  ASSERT_EQ(officebot("drive --steps 300 --seed 5 --frames-every 100 --out " + a.string()).code, 0);
  ASSERT_EQ(officebot("drive --steps 300 --seed 5 --frames-every 100 --out " + b.string()).code, 0);
  const std::string ta = test::read_file(a / "trace.csv");
  EXPECT_EQ(std::count(ta.begin(), ta.end(), '\n'), 301);
  EXPECT_EQ(ta, test::read_file(b / "trace.csv"));
  EXPECT_EQ(test::read_file(a / "frames/frame_000201.png"), test::read_file(b / "frames/frame_000201.png"));
  // Three frames (steps 1, 101, 201) of the robot camera's 160 x 120.
  const Image f = render::read_png(a / "frames/frame_000101.png");
  EXPECT_EQ(f.width, 160);
  EXPECT_EQ(f.height, 120);
  EXPECT_FALSE(std::filesystem::exists(a / "frames/frame_000301.png"));
  const Image t = render::read_png(a / "trajectory.png");
  EXPECT_GT(t.width, 800);
  EXPECT_NE(test::read_file(a / "summary.json").find("\"steps\": 300"), std::string::npos);
}

TEST(Cli, BadOfficeIsRefusedWithFileAndLineAndNothingIsWritten) {
  const auto dir = test::scratch("bad_office");
  std::string text = test::read_file(test::asset("office/office.yaml"));
  text.replace(text.find("file: office.obj"), 16, "file: " + test::asset("office/office.obj").string());
  text.replace(text.find("frame: door2_frame"), 18, "frame: door9_frame");
  const auto file = test::write_file(dir / "office.yaml", text);
  const auto out = dir / "out";
  const Outcome r = officebot("drive --office " + file.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 2);
  const long line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find("door9_frame")), '\n');
  EXPECT_NE(r.output.find(file.string() + ":" + std::to_string(line) + ":19: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unknown mesh node 'door9_frame'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, BadPoseAndUnknownOptionExitTwo) {
  Outcome r = officebot("render --pose 1,2 --out x.png");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("expected x,y,heading"), std::string::npos) << r.output;
  r = officebot("drive --stepz 3");
  EXPECT_EQ(r.code, 2);
  r = officebot("render --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("--top-down"), std::string::npos);
}

// officebot networks: the shipped set's modules and links listed; --dot writes the Graphviz graph
// (one cluster per module, one box per behaviour: 20); an unknown module is refused.
TEST(Cli, NetworksListsTheSetAndWritesItsDotGraph) {
  Outcome r = officebot("networks");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("paper: 5 modules, 27 propositions"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("go-to-room       task    5 behaviours,  6 successor,  6 predecessor,  1 conflictor links"),
            std::string::npos)
      << r.output;
  const auto dir = test::scratch("networks_cli");
  const auto file = dir / "paper.dot";
  r = officebot("networks --dot " + file.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string dot = test::read_file(file);
  EXPECT_NE(dot.find("digraph \"paper\" {"), std::string::npos);
  std::size_t boxes = 0, clusters = 0;
  for (std::size_t at = dot.find("shape=box"); at != std::string::npos; at = dot.find("shape=box", at + 1)) ++boxes;
  for (std::size_t at = dot.find("subgraph \"cluster_"); at != std::string::npos; at = dot.find("subgraph \"cluster_", at + 1)) ++clusters;
  EXPECT_EQ(boxes, 20u);
  EXPECT_EQ(clusters, 5u);
  for (const char* args : {"networks --dot - --module fly", "networks --module fly"}) {
    r = officebot(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.output.find("no module 'fly' in paper (its modules: go-to-room,"), std::string::npos) << r.output;
  }
}

// --camera-every K: a frame every K-th step, as the paper's experiments take them (K = 4). The
// run is reproducible, differs from one with a frame every step, says its rate in summary.json,
// and K outside 1..1000 is refused with exit 2.
TEST(Cli, EpisodeCameraEveryTakesAFrameEveryKthStep) {
  const auto dir = test::scratch("episode_camera_every");
  const auto run = [&](const std::string& name, int every) {
    const Outcome r = officebot("episode --from 2 --to 1 --max-steps 400 --camera-every " + std::to_string(every) +
                                " --out " + (dir / name).string());
    EXPECT_EQ(r.code, 0) << r.output;
    // Progress on stderr for a long episode's log: every 10 s (this one is shorter) and at the cap.
    EXPECT_NE(r.output.find("progress: 400/400 steps (100 %), "), std::string::npos) << r.output;
    return test::read_file(dir / name / "trace.csv");
  };
  const std::string a = run("a", 4), b = run("b", 4), every = run("every", 1);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, every);
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 401);
  const nlohmann::json summary = nlohmann::json::parse(test::read_file(dir / "a/summary.json"));
  EXPECT_EQ(summary.at("camera_every").get<int>(), 4);
  const Outcome bad = officebot("episode --from 2 --to 1 --camera-every 0 --out " + (dir / "bad").string());
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("--camera-every"), std::string::npos) << bad.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
}

// Any office, not one office: a five-room L-shaped office (tests/support/l_office.hpp). Room 5
// is accepted (go-to-room's room takes the office's ids); room 9 is refused with the office's
// rooms; a module file that still caps the room at 4 is refused at assembly, before any step.
TEST(Cli, EpisodeTakesEveryRoomOfTheOfficeLoaded) {
  const auto dir = test::scratch("episode_any_office");
  const std::string office = test::write_l_office(dir, true).string();
  Outcome r = officebot("episode --office " + office + " --from 5 --to 1 --max-steps 40 --out " + (dir / "five").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json five = nlohmann::json::parse(test::read_file(dir / "five/summary.json"));
  EXPECT_EQ(five.at("from").get<int>(), 5);
  EXPECT_EQ(five.at("steps").get<long>(), 40);
  EXPECT_EQ(five.at("max_steps").get<long>(), 40);
  EXPECT_FALSE(five.at("max_steps_derived").get<bool>());

  r = officebot("episode --office " + office + " --from 9 --to 1 --out " + (dir / "nine").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("no room 9 in " + office + " (its rooms: 1, 2, 3, 4, 5)"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "nine"));

  // The shipped networks with go-to-room's room capped at 4, as the files were before.
  const auto nets = dir / "capped";
  std::filesystem::copy(test::asset("networks"), nets);
  std::string go = test::read_file(nets / "go_to_room.yaml");
  const std::string domain = "{name: room, domain: rooms,";
  ASSERT_NE(go.find(domain), std::string::npos);
  go.replace(go.find(domain), domain.size(), "{name: room, min: 1, max: 4,");
  test::write_file(nets / "go_to_room.yaml", go);
  r = officebot("episode --office " + office + " --from 5 --to 1 --modules " + (nets / "paper.yaml").string() + " --out " +
                (dir / "capped-run").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("go-to-room cannot go to room 5 of L-shaped test office: parameter 'room' of 'go-to-room' must "
                          "be an integer in [1, 4], got '5'"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "capped-run"));
}

// --max-steps' default is derived, and the help says so; a delivery run without it records the
// built-in office's derived cap, 11,500 (docs/episode.md, "The step cap").
TEST(Cli, EpisodeStepCapIsDerivedByDefault) {
  Outcome r = officebot("episode --help");
  ASSERT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("Default: derived"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("12000"), std::string::npos) << r.output;
  const auto dir = test::scratch("episode_derived_cap");
  r = officebot("episode --from 2 --to 1 --camera-every 4 --out " + (dir / "run").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json s = nlohmann::json::parse(test::read_file(dir / "run/summary.json"));
  EXPECT_EQ(s.at("max_steps").get<long>(), 11500);
  EXPECT_TRUE(s.at("max_steps_derived").get<bool>());
  EXPECT_LE(s.at("steps").get<long>(), 11500);
}

TEST(Cli, RenderWritesAFrameOfTheAskedSize) {
  const auto dir = test::scratch("render_cli");
  ASSERT_EQ(officebot("render --pose 0.55,0.55,90 --width 80 --height 60 --out " + (dir / "f.png").string()).code, 0);
  const Image f = render::read_png(dir / "f.png");
  ASSERT_EQ(f.width, 80);
  ASSERT_EQ(f.height, 60);
  // Facing door 1 (red) from 0.2 m: the left post fills the image's left edge.
  const auto* px = f.at(2, 25);
  EXPECT_GT(px[0], 120);
  EXPECT_LT(px[1], 40);
  EXPECT_LT(px[2], 40);
}

}  // namespace
}  // namespace officebot::app
