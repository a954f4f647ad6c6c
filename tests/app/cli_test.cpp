// Tests app/: the officebot command line, run as a process.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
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

// officebot bench --quick: every phase of the control step is measured and the bare limits sit
// beside the camera, detection and physics phases (the figures themselves are not asserted:
// speed is the bench's business, never a test's).
TEST(Cli, BenchMeasuresEveryPhaseBesideItsBareLimit) {
  const auto dir = test::scratch("bench_cli");
  const auto json_file = dir / "bench.json";
  const Outcome r = officebot("bench --quick --no-throughput --json " + json_file.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(test::read_file(json_file));
  EXPECT_EQ(j.at("format"), "officebot-bench/1");
  std::map<std::string, nlohmann::json> rows;
  for (const auto& row : j.at("rows")) rows[row.at("what").get<std::string>()] = row;
  for (const char* phase : {"sensors", "camera", "detect", "perceive", "check", "networks", "act", "physics", "record"}) {
    const auto it = rows.find(std::string("phase ") + phase);
    ASSERT_NE(it, rows.end()) << phase;
    EXPECT_GT(it->second.at("value").get<double>(), 0.0) << phase;
  }
  // The same phases with the camera every 4th step (the paper's experiments' rate): a frame's
  // camera and detect cost spread over four steps, so the whole step is cheaper than every step.
  for (const char* phase : {"sensors", "camera", "detect", "perceive", "check", "networks", "act", "physics", "record"}) {
    const auto it = rows.find(std::string("phase ") + phase + ", camera every 4th step");
    ASSERT_NE(it, rows.end()) << phase;
    EXPECT_GT(it->second.at("value").get<double>(), 0.0) << phase;
  }
  EXPECT_LT(rows.at("whole step, camera every 4th step (wall / steps)").at("ratio").get<double>(), 1.0);
  EXPECT_LT(rows.at("phase camera, camera every 4th step").at("value").get<double>(),
            rows.at("phase camera").at("value").get<double>());
  for (const char* limited : {"phase camera", "phase detect", "sensors + physics (Bullet: 16 rays, 4 sub-steps)",
                              "whole step (wall / steps)", "whole step, camera every 4th step (wall / steps)"}) {
    EXPECT_GT(rows.at(limited).at("limit_value").get<double>(), 0.0) << limited;
    EXPECT_NEAR(rows.at(limited).at("ratio").get<double>(),
                rows.at(limited).at("value").get<double>() / rows.at(limited).at("limit_value").get<double>(), 1e-9);
  }
  for (const char* rate : {"camera 80x60 every step", "camera 160x120 every step", "camera 320x240 every step",
                           "camera 160x120 every 4th step"}) {
    ASSERT_TRUE(rows.count(rate)) << rate;
    EXPECT_GT(rows.at(rate).at("value").get<double>(), 0.0) << rate;
  }
  // Every lighting preset's frame, beside the bare frame of the same run.
  for (const char* preset : {"default", "flat", "lambert", "headlight", "shadows", "specular", "dim"}) {
    const auto it = rows.find(std::string("preset ") + preset);
    ASSERT_NE(it, rows.end()) << preset;
    EXPECT_NEAR(it->second.at("ratio").get<double>(),
                it->second.at("value").get<double>() / it->second.at("limit_value").get<double>(), 1e-9) << preset;
  }
  // The two GL backends side by side: each EGL row beside its OSMesa twin of the same rounds
  // (ratio = EGL / OSMesa, and the median of the per-round ratios in the note), the OSMesa rows
  // measured too.
  for (const char* what : {"context, camera and its first frame (wall)", "camera frame, default preset",
                           "camera frame, shadows preset"}) {
    const auto& osmesa = rows.at(std::string("OSMesa: ") + what);
    const auto& egl = rows.at(std::string("EGL: ") + what);
    EXPECT_GT(osmesa.at("value").get<double>(), 0.0) << what;
    EXPECT_GT(egl.at("value").get<double>(), 0.0) << what;
    EXPECT_DOUBLE_EQ(egl.at("limit_value").get<double>(), osmesa.at("value").get<double>()) << what;
    EXPECT_NEAR(egl.at("ratio").get<double>(), egl.at("value").get<double>() / osmesa.at("value").get<double>(), 1e-9)
        << what;
  }
  EXPECT_EQ(rows.at("EGL: camera frame, default preset").at("note").get<std::string>().rfind("median per-round ratio ", 0),
            0u);
  const auto& egl_bare = rows.at("EGL: bare frame (framebuffer object)");
  EXPECT_DOUBLE_EQ(egl_bare.at("limit_value").get<double>(),
                   rows.at("OSMesa: bare frame (OSMesa buffer)").at("value").get<double>());
  EXPECT_GT(egl_bare.at("value").get<double>(), 0.0);
  // Four synthetic networks of 10 to 10,000 behaviours, each measured.
  int networks = 0;
  for (const auto& [what, row] : rows) {
    if (what.rfind("flat network of ", 0) == 0) networks += row.at("value").get<double>() > 0 ? 1 : 0;
  }
  EXPECT_EQ(networks, 4);
  // The video's encode cost: H.264 against mp4v in the same rounds (a ratio beside its limit),
  // H.264 having opened (the note is the per-round ratio, not a fallback), and its file smaller
  // (measured 65 KB against 428 KB for 50 frames).
  const auto& h264 = rows.at("H.264 ('avc1') per frame (compose + encode)");
  EXPECT_GT(h264.at("value").get<double>(), 0.0);
  EXPECT_GT(h264.at("limit_value").get<double>(), 0.0);
  EXPECT_NEAR(h264.at("ratio").get<double>(), h264.at("value").get<double>() / h264.at("limit_value").get<double>(), 1e-9);
  EXPECT_EQ(h264.at("note").get<std::string>().rfind("median per-round ratio ", 0), 0u) << h264.at("note");
  const auto& size = rows.at("H.264 file size");
  EXPECT_GT(size.at("value").get<double>(), 0.0);
  EXPECT_LT(size.at("value").get<double>(), 0.5 * size.at("limit_value").get<double>());
  EXPECT_NE(r.output.find("[video (delivery 2 -> 1, 200 steps, 50 frames of 992x528"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[control step"), std::string::npos) << r.output;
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
