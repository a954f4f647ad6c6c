// Tests engine/trials/src/trial_kinds.cpp and render/src/trajectory_figure.cpp: the simulator-backed trial kinds run
// through the lab's runner (real episodes: Bullet, OSMesa, OpenCV, the behaviour networks), their
// metrics and artefacts, their independence of the job count, the trajectory figure, and the
// refusal of bad parameters at their file:line:column.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "lab_setup.hpp"
#include "officebot/behaviour/loader.hpp"
#include "officebot/core/error.hpp"
#include "officebot/lab/cluster.hpp"
#include "officebot/lab/runner.hpp"
#include "officebot/lab/spec.hpp"
#include "officebot/render/png.hpp"
#include "officebot/sim/start_pose.hpp"
#include "support/l_office.hpp"
#include "officebot/sim/yardstick.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"
#include "sim/delivery_support.hpp"
#include "officebot/lab/run_path.hpp"
#include "officebot/render/noisy_camera.hpp"
#include "officebot/render/trial_media.hpp"
#include "officebot/render/trajectory_figure.hpp"
#include "officebot/trials/fault_params.hpp"
#include "officebot/sim/faults.hpp"

namespace officebot::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using officebot::test::read_file;

fs::path data(const std::string& name) { return officebot::test::source_dir() / "tests/data/lab" / name; }

lab::RunSummary run(const fs::path& file, const fs::path& out, int jobs) {
  lab::Registry registry;
  register_lab(registry);
  const lab::Plan plan = lab::load_plan(file, registry);
  lab::RunOptions o;
  o.out = out;
  o.jobs = jobs;
  o.progress = false;
  o.experiment_file = file;
  lab::Cluster one;
  return lab::run_plan(plan, registry, o, one);
}

const json& trial(const json& results, const std::string& variant, int index) {
  for (const auto& t : results.at("trials")) {
    if (t.at("variant") == variant && t.at("index") == index) return t;
  }
  throw std::runtime_error("no trial " + variant + "/" + std::to_string(index));
}

const world::OfficeModel& office() {
  static const world::OfficeModel o = world::load_office(officebot::test::asset("office/office.yaml"));
  return o;
}

// tests/data/lab/delivery.yaml, run once with one job and once with two, once per process (ctest
// runs each test in its own process, maybe two at a time: hence a folder per process).
class DeliveryKind : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(officebot::test::scratch("lab_kinds_delivery_" + std::to_string(getpid())));
    try {
      (void)run(data("delivery.yaml"), *dir_ / "one", 1);
      (void)run(data("delivery.yaml"), *dir_ / "two", 2);
      results_ = new json(json::parse(read_file(*dir_ / "one/results.json")));
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(*dir_, ec);
    delete results_;
    delete dir_;
  }
  void SetUp() override { ASSERT_TRUE(error_.empty() && results_ != nullptr) << error_; }
  static const json& results() { return *results_; }
  static const fs::path& dir() { return *dir_; }

 private:
  static inline fs::path* dir_ = nullptr;
  static inline json* results_ = nullptr;
  static inline std::string error_;
};

TEST_F(DeliveryKind, ACappedDeliveryReportsTheCapTheModulesAndThePath) {
  for (int i = 0; i < 2; ++i) {
    const json& t = trial(results(), "corridor", i);
    const json& m = t.at("metrics");
    // 600 steps are not enough to find room 2's door: the cap ends the episode.
    EXPECT_EQ(m.at("steps"), 600);
    EXPECT_FALSE(m.at("success").get<bool>());
    EXPECT_FALSE(m.at("finished").get<bool>());
    EXPECT_EQ(m.at("outcome"), "step cap 600 reached during go-to-room 2");
    EXPECT_EQ(m.at("from"), 2);
    EXPECT_EQ(m.at("to"), 1);
    // The office's corridor start (0.10, 0.60), heading east, unjittered.
    EXPECT_DOUBLE_EQ(m.at("start")[0].get<double>(), 0.10);
    EXPECT_DOUBLE_EQ(m.at("start")[1].get<double>(), 0.60);
    EXPECT_DOUBLE_EQ(m.at("start")[2].get<double>(), 0.0);
    EXPECT_EQ(m.at("start_room"), 0);
    EXPECT_EQ(m.at("module_sequence"), json::parse(R"([[1, "go-to-room 2"]])"));
    EXPECT_EQ(m.at("timeline").at("segments"), json::parse(R"([[1, 600, "go-to-room", "2"]])"));
    // The object was never touched: parcel2 still stands at place2, 1.26 m from place1 (0.18, 1.06).
    const Eigen::Vector2d parcel2 = office().objects[1].position.head<2>();
    EXPECT_NEAR(m.at("object_distance").get<double>(), (parcel2 - Eigen::Vector2d(0.18, 1.06)).norm(), 0.002);
    EXPECT_EQ(t.at("artefacts"), json::parse(R"(["path.json"])"));

    // path.json: the start and one point per step, every step under sub-goal 0.
    const lab::RunPath path = lab::RunPath::from_json(json::parse(read_file(dir() / "one/runs" / t.at("run").get<std::string>() / "path.json")));
    ASSERT_EQ(path.points.size(), 601u);
    ASSERT_EQ(path.module.size(), 600u);
    EXPECT_EQ(std::count(path.module.begin(), path.module.end(), 0), 600);
    EXPECT_EQ(path.labels, std::vector<std::string>{"go-to-room 2"});
    EXPECT_EQ(path.starts, std::vector<long>{1});
    EXPECT_EQ(path.office, office().name);
    // The path starts at the experiment's start, the office's corridor start (0.10, 0.60).
    EXPECT_NEAR(path.points[0].x(), 0.10, 1e-6);
    EXPECT_NEAR(path.points[0].y(), 0.60, 1e-6);
    // The same delivery run here straight through the engine from the experiment's parameters
    // (2 -> 1, the corridor start, the trial's seed, 600 steps, a frame every step): the kind's
    // metric is its path length, and path.json its path rounded to micrometres.
    const sim::test::Run direct = sim::test::deliver(2, 1, t.at("seed").get<std::uint64_t>(), 600);
    EXPECT_EQ(direct.result.steps, 600);
    EXPECT_NEAR(m.at("path_length").get<double>(), direct.result.path_length, 1e-9);
    ASSERT_EQ(direct.result.path.size(), path.points.size());
    double worst = 0;
    for (std::size_t k = 0; k < path.points.size(); ++k) {
      worst = std::max(worst, (path.points[k] - direct.result.path[k]).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(worst, 0.5e-6 + 1e-12);
    // No step is longer than the wheels' top speed allows: 20 rad/s x 7.5 mm = 0.15 m/s for 32 ms
    // = 4.8 mm (2.88 m over 600 steps), plus the micrometre rounding of both ends.
    double longest = 0;
    for (std::size_t k = 1; k < path.points.size(); ++k) {
      longest = std::max(longest, (path.points[k] - path.points[k - 1]).norm());
    }
    EXPECT_LE(longest, 0.0048 + 2e-6);
    EXPECT_LT(m.at("path_length").get<double>(), 2.88);
  }
  // Selection cost: go-to-room was active in every step, beside the three common modules.
  const behaviour::ModuleSet paper = behaviour::load_module_set(officebot::test::asset("networks/paper.yaml"));
  double work = 0;
  for (const char* name : {"go-to-room", "navigate", "avoid-obstacles", "escape"}) {
    const auto& net = paper.module(*paper.find(name)).network;
    work += static_cast<double>(net.size() + net.links());
  }
  EXPECT_DOUBLE_EQ(trial(results(), "corridor", 0).at("metrics").at("selection_work").get<double>(), work);
  // Trial 1 has its own seed (its sensor noise).
  EXPECT_NE(trial(results(), "corridor", 0).at("seed"), trial(results(), "corridor", 1).at("seed"));
}

// The path oracle's yardstick in every delivery's metrics: the same length the engine computes for
// the trial's start and rooms, its steps at 0.045 m/s x 32 ms, and the ratios from the result's own
// driven length and steps (a failed, capped delivery gets them too).
TEST_F(DeliveryKind, EveryDeliveryReportsTheOracleAndItsRatios) {
  const robot::RobotModel khepera = robot::load_robot(officebot::test::asset("robots/khepera2.yaml"));
  const world::Oracle oracle(office(), sim::oracle_config(khepera));
  for (const char* variant : {"corridor", "random", "monolithic"}) {
    for (int i = 0; i < 2; ++i) {
      const json& m = trial(results(), variant, i).at("metrics");
      ASSERT_TRUE(m.at("oracle_reachable").get<bool>()) << variant << " " << i;
      const Eigen::Vector2d start(m.at("start")[0].get<double>(), m.at("start")[1].get<double>());
      const sim::DeliveryYardstick y =
          sim::delivery_yardstick(oracle, office(), start, m.at("from").get<int>(), m.at("to").get<int>(), 0.045, 0.032);
      const double length = m.at("oracle_length_m").get<double>(), steps = m.at("oracle_steps").get<double>();
      EXPECT_NEAR(length, y.length_m, 1e-9) << variant << " " << i;
      EXPECT_NEAR(steps, length / (0.045 * 0.032), 1e-6);
      EXPECT_NEAR(m.at("path_ratio").get<double>(), m.at("path_length").get<double>() / length, 1e-12);
      EXPECT_NEAR(m.at("steps_ratio").get<double>(), m.at("steps").get<double>() / steps, 1e-12);
      EXPECT_GT(length, 0.5);  // every pair's shortest delivery is longer than 1.7 m from the corridor start
    }
  }
  // 2 -> 1 from the corridor start: 3.02 m (tests/sim/yardstick_test.cpp), 2,097 steps; the capped
  // run drove far less than that in its 600 steps.
  const json& m = trial(results(), "corridor", 0).at("metrics");
  EXPECT_NEAR(m.at("oracle_length_m").get<double>(), 3.02, 0.01);
  EXPECT_NEAR(m.at("oracle_steps").get<double>(), 2097, 10);
  EXPECT_LT(m.at("path_ratio").get<double>(), 1.0);
  EXPECT_NEAR(m.at("steps_ratio").get<double>(), 600 / m.at("oracle_steps").get<double>(), 1e-12);
}

TEST_F(DeliveryKind, TheMonolithicNetworkDrivesTheEpisodeWithOneFlatNetwork) {
  const behaviour::ModuleSet mono = behaviour::load_module_set(officebot::test::asset("networks/monolithic.yaml"));
  const auto& flat = mono.module(*mono.find("go-to-room")).network;
  for (int i = 0; i < 2; ++i) {
    const json& m = trial(results(), "monolithic", i).at("metrics");
    EXPECT_EQ(m.at("steps"), 600);
    EXPECT_EQ(m.at("module_sequence"), json::parse(R"([[1, "go-to-room 2"]])"));
    // Only the flat network steps: its 17 behaviours and its links, every step.
    EXPECT_DOUBLE_EQ(m.at("selection_work").get<double>(), static_cast<double>(flat.size() + flat.links()));
    EXPECT_GT(m.at("path_length").get<double>(), 0.2);  // it drives
  }
}

TEST_F(DeliveryKind, OneAndTwoJobsGiveIdenticalTrialsAndArtefacts) {
  const json two = json::parse(read_file(dir() / "two/results.json"));
  ASSERT_EQ(results().at("trials").size(), 6u);
  EXPECT_EQ(results().at("trials"), two.at("trials"));
  EXPECT_EQ(read_file(dir() / "one/results.json"), read_file(dir() / "two/results.json"));
  for (const char* run_dir : {"corridor/0001", "random/0000"}) {
    const fs::path rel = fs::path("runs/delivery-test") / run_dir / "path.json";
    EXPECT_EQ(read_file(dir() / "one" / rel), read_file(dir() / "two" / rel)) << rel;
  }
  EXPECT_EQ(read_file(dir() / "one/runs/delivery-test/random/0001/trace.csv"),
            read_file(dir() / "two/runs/delivery-test/random/0001/trace.csv"));
}

TEST_F(DeliveryKind, RandomRoomsAndStartsAreDrawnFromTheTrialSeed) {
  std::vector<json> starts;
  for (int i = 0; i < 2; ++i) {
    const json& t = trial(results(), "random", i);
    const json& m = t.at("metrics");
    EXPECT_EQ(t.at("seed"), trial(results(), "corridor", i).at("seed"));  // paired with the corridor variant
    const int from = m.at("from").get<int>(), to = m.at("to").get<int>();
    EXPECT_GE(from, 1);
    EXPECT_LE(from, 4);
    EXPECT_GE(to, 1);
    EXPECT_LE(to, 4);
    EXPECT_NE(from, to);
    const Eigen::Vector2d at(m.at("start")[0].get<double>(), m.at("start")[1].get<double>());
    EXPECT_EQ(m.at("start_room"), office().room_at(at));
    // Free by the kind's margin: nothing within the robot's 35 mm + 10 mm at the start.
    const world::World w(office());
    EXPECT_TRUE(sim::pose_is_free(w, at, {}));
    EXPECT_LE(std::abs(m.at("start")[2].get<double>()), std::numbers::pi);
    EXPECT_EQ(m.at("steps"), 600);
    EXPECT_EQ(m.at("module_sequence")[0], json::array({1, "go-to-room " + std::to_string(from)}));
    starts.push_back(m.at("start"));
    // trace: true here: a header and one row per step.
    const std::string csv = read_file(dir() / "one/runs" / t.at("run").get<std::string>() / "trace.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 601);
    EXPECT_EQ(t.at("artefacts"), json::parse(R"(["path.json", "trace.csv"])"));  // the runner sorts them
  }
  EXPECT_NE(starts[0], starts[1]);
}

TEST_F(DeliveryKind, TheTrajectoryFigureHasTheTopDownSizeAndThePathsColours) {
  const Image img = render::read_png(dir() / "one/figures/delivery-test-path.png");
  const render::TopDownOptions options = render::trajectory_figure_options();
  render::TopDownFigure reference(office(), options);
  const render::TopDownView& view = reference.view();
  EXPECT_EQ(img.width, view.width());
  EXPECT_EQ(img.height, view.height());
  EXPECT_EQ(img.width, 2 * options.margin + 810 + options.legend_width);  // the office is 1.62 m wide at 500 px/m
  // Halfway along the path the line is go-to-room's colour (0.12, 0.47, 0.71) of the palette.
  const json& t = trial(results(), "corridor", 0);
  const lab::RunPath path = lab::RunPath::from_json(json::parse(read_file(dir() / "one/runs" / t.at("run").get<std::string>() / "path.json")));
  const Eigen::Vector2d px = view.to_pixel(path.points[300]);
  const std::uint8_t* c = img.at(static_cast<int>(px.x()), static_cast<int>(px.y()));
  EXPECT_NEAR(c[0], 31, 40);
  EXPECT_NEAR(c[1], 120, 40);
  EXPECT_NEAR(c[2], 181, 40);
  // The start marker is the path's dark colour (0.1, 0.1, 0.1).
  const Eigen::Vector2d s = view.to_pixel(path.points[0]);
  const std::uint8_t* d = img.at(static_cast<int>(s.x()), static_cast<int>(s.y()));
  EXPECT_LT(d[0] + d[1] + d[2], 3 * 80);
  const Image both = render::read_png(dir() / "one/figures/delivery-test-runs.png");
  EXPECT_EQ(both.width, view.width());
  EXPECT_EQ(both.height, view.height());
  // The report inlines both figures (none failed to draw).
  const std::string md = read_file(dir() / "one/report.md");
  EXPECT_EQ(md.find("could not be drawn"), std::string::npos) << md;
  EXPECT_NE(md.find("figures/delivery-test-runs.png"), std::string::npos);
}

// --- bad parameters ----------------------------------------------------------------------------

// A delivery experiment with the shipped assets (absolute paths) and `params` as given.
fs::path bad_file(const fs::path& dir, const std::string& params, const std::string& extra = "") {
  const auto a = [](const char* rel) { return officebot::test::asset(rel).string(); };
  const std::string text = std::string("format: officebot-experiment/1\nname: bad\n") + "office: " + a("office/office.yaml") +
                           "\nrobot: " + a("robots/khepera2.yaml") + "\nmodules: " + a("networks/paper.yaml") +
                           "\nkind: delivery\nparams:\n" + params + extra;
  return officebot::test::write_file(dir / "bad.yaml", text);
}

void expect_refused(const std::string& params, int line, const std::string& what, const std::string& extra = "") {
  const auto dir = officebot::test::scratch("lab_kinds_bad");
  const fs::path file = bad_file(dir, params, extra);
  lab::Registry registry;
  register_lab(registry);
  try {
    (void)lab::load_plan(file, registry);
    ADD_FAILURE() << "accepted: " << params;
  } catch (const LoadError& e) {
    EXPECT_EQ(e.mark().file, file.string()) << e.what();
    EXPECT_EQ(e.mark().line, line) << e.what();
    EXPECT_NE(e.message().find(what), std::string::npos) << e.what();
  }
}

// Any office: a delivery experiment on the five-room L-shaped office (tests/support/l_office.hpp)
// validates with room 5 and a random start; room 9 is refused at its line with the office's rooms;
// a module set whose go-to-room caps the room at 4 is refused at the 'modules' line; a fixed start
// in the bounding box's outside square is off the floor.
TEST(DeliveryKindParams, AnyOfficesRoomsAreTheOfficesOwn) {
  const auto dir = officebot::test::scratch("lab_kinds_any_office");
  const std::string office = officebot::test::write_l_office(dir, true).string();
  const auto plan_text = [&](const std::string& modules, const std::string& params) {
    return "format: officebot-experiment/1\nname: l\noffice: " + office + "\nrobot: " +
           officebot::test::asset("robots/khepera2.yaml").string() + "\nmodules: " + modules + "\nkind: delivery\nparams:\n" +
           params;
  };
  const std::string paper = officebot::test::asset("networks/paper.yaml").string();
  lab::Registry registry;
  register_lab(registry);
  const auto refusal = [&](const std::string& modules, const std::string& params) -> std::pair<int, std::string> {
    const fs::path file = officebot::test::write_file(dir / "l.yaml", plan_text(modules, params));
    try {
      (void)lab::load_plan(file, registry);
    } catch (const LoadError& e) {
      return {e.mark().line, e.message()};
    }
    return {0, "accepted"};
  };
  EXPECT_EQ(refusal(paper, "  from: 5\n  to: 3\n  start: random\n  start_area: room-4\n").second, "accepted");
  const auto nine = refusal(paper, "  from: 9\n  to: 1\n");
  EXPECT_EQ(nine.first, 8);
  EXPECT_NE(nine.second.find("no room 9 in L-shaped test office (rooms: 1, 2, 3, 4, 5"), std::string::npos) << nine.second;
  const auto outside = refusal(paper, "  from: 5\n  to: 1\n  start: [1.2, 1.2, 0]\n");
  EXPECT_EQ(outside.first, 10);
  EXPECT_NE(outside.second.find("lies outside the office"), std::string::npos) << outside.second;
  // The shipped networks with go-to-room's room capped at 4, as the file was before.
  const auto nets = dir / "capped";
  fs::copy(officebot::test::asset("networks"), nets);
  std::string go = officebot::test::read_file(nets / "go_to_room.yaml");
  const std::string domain = "{name: room, domain: rooms,";
  ASSERT_NE(go.find(domain), std::string::npos);
  go.replace(go.find(domain), domain.size(), "{name: room, min: 1, max: 4,");
  officebot::test::write_file(nets / "go_to_room.yaml", go);
  const auto capped = refusal((nets / "paper.yaml").string(), "  from: 2\n  to: 1\n");
  EXPECT_EQ(capped.first, 5);
  EXPECT_NE(capped.second.find("go-to-room cannot go to room 5 of L-shaped test office"), std::string::npos) << capped.second;
}

// Line 7 is "params:", so the first parameter is on line 8.
TEST(DeliveryKindParams, BadParametersAreRefusedAtTheirLine) {
  expect_refused("  from: 9\n  to: 1\n", 8, "from: no room 9 in built-in office (rooms: 1, 2, 3, 4, or random)");
  expect_refused("  from: 2\n  to: 2\n", 9, "the destination must differ from the departure room");
  expect_refused("  from: 2\n  to: 1\n  start: balcony\n", 10, "unknown start 'balcony'");
  expect_refused("  from: 2\n  to: 1\n  start: [0.20, 0.75, 0]\n", 10, "would overlap a wall");
  expect_refused("  from: 2\n  to: 1\n  start: [3.0, 0.6, 0]\n", 10, "lies outside the office");
  expect_refused("  from: 2\n  to: 1\n  start: corridor\n  start_area: corridor\n", 11, "start_area is for start: random");
  expect_refused("  from: 2\n  to: 1\n  start: random\n  start_area: room-7\n", 11, "the office has no room 7");
  expect_refused("  from: 2\n  to: 1\n  start_jitter: {xy: 0.5}\n", 10, "expected a number in [0, 0.1]");
  expect_refused("  from: 2\n  to: 1\n  max_steps: 0\n", 10, "max_steps: expected an integer in 1..100000000");
  expect_refused("  from: 2\n  to: 1\n  wheels: 3\n", 10, "unknown key 'wheels'");
  expect_refused("  from: 2\n  to: 1\n  activation: hebbian\n", 10, "activation: expected paper or maes, not 'hebbian'");
  expect_refused("  from: 2\n  to: 1\n  network: {goal: 200}\n", 10, "expected a number in [0, 100]");
  expect_refused("  from: 2\n  to: 1\n  network: {conflictor: -0.5}\n", 10, "expected a number in [0, 1]");
  expect_refused("  from: 2\n  to: 1\n  network: {gain: 1}\n", 10, "unknown key 'gain'");
  // A missing key: the params block (its first line) is named.
  expect_refused("  to: 1\n", 8, "delivery needs 'from'");
  // A variant's override is checked where it is written.
  expect_refused("  from: 2\n  to: 1\n", 13, "to: no room 5",
                 "variants:\n  - name: ok\n  - name: wrong\n    params: {to: 5}\n");
}

TEST(DeliveryKindParams, LightingAndBackgroundAreCheckedAtTheirLine) {
  expect_refused("  from: 2\n  to: 1\n  lighting: sunset\n", 10,
                 "lighting: unknown lighting preset 'sunset' (expected one of default, flat, lambert, headlight, shadows, specular, dim)");
  expect_refused("  from: 2\n  to: 1\n  background: purple\n", 10,
                 "background: background 'purple': expected black, white, default or R,G,B with channels in [0, 1]");
  expect_refused("  from: 2\n  to: 1\n  lighting: 3\n", 10, "lighting");
}

// Mean of one channel-averaged row band [y0, y1) of a frame, in 8-bit levels.
double band_mean(const Image& f, int y0, int y1) {
  double sum = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < f.width; ++x) {
      for (int c = 0; c < 3; ++c) sum += f.rgb[static_cast<std::size_t>((y * f.width + x) * 3 + c)];
    }
  }
  return sum / (3.0 * f.width * (y1 - y0));
}

// The trial kinds' light (params lighting, background) reaches their camera: render's media makes
// the camera under the preset asked for, and the office's own light when none is.
TEST(TrialMedia, TheCameraSeesTheTrialsLight) {
  const world::OfficeModel office = world::load_office(officebot::test::asset("office/office.yaml"));
  const world::World world(office);
  const auto media = render::trial_media();
  const auto* start = office.start("corridor");
  const Eigen::Isometry3d pose = Eigen::Translation3d(start->pose.x(), start->pose.y(), 0.03) *
                                 Eigen::AngleAxisd(start->pose.z(), Eigen::Vector3d::UnitZ());
  const auto frame = [&](const trials::CameraLight& light) {
    return media->camera(office, light)->capture(world.scene(), pose, robot::CameraIntrinsics{});
  };
  const Image today = frame({}), named = frame({"default", ""}), dim = frame({"dim", ""}), black = frame({"", "black"});
  ASSERT_EQ(today.rgb.size(), static_cast<std::size_t>(160 * 120 * 3));
  EXPECT_EQ(today.rgb, named.rgb);  // the office names no preset: the default's bytes
  // dim: a quarter of every light, so about a quarter of the floor's brightness (8-bit rounding
  // aside; the background above the walls is no light and keeps its colour).
  const double floor = band_mean(today, 100, 120), quarter = band_mean(dim, 100, 120);
  EXPECT_GT(floor, 40.0);
  EXPECT_NEAR(quarter / floor, 0.25, 0.03) << quarter << " of " << floor;
  // background: black: the rows above the walls go black; the floor below the horizon keeps its light.
  EXPECT_GT(band_mean(today, 0, 4), 40.0);
  EXPECT_LT(band_mean(black, 0, 4), 1.0);
  EXPECT_NEAR(band_mean(black, 100, 120), band_mean(today, 100, 120), 0.5);
  EXPECT_THROW(media->check_light({"sunset", ""}), std::invalid_argument);
  EXPECT_THROW(media->check_light({"", "2,0,0"}), std::invalid_argument);
  EXPECT_NO_THROW(media->check_light({"headlight", "black"}));
}

TEST(DeliveryKindParams, ValidateExitsWithTwoAndFileLineColumn) {
  const auto dir = officebot::test::scratch("lab_kinds_cli");
  const fs::path file = bad_file(dir, "  from: 3\n  to: 3\n");
  const auto [code, output] = officebot::test::officebot("validate " + file.string());
  EXPECT_EQ(code, 2) << output;
  EXPECT_NE(output.find(file.string() + ":9:7: to: the destination must differ from the departure room"), std::string::npos)
      << output;
}

// --- faults --------------------------------------------------------------------------------------

// tests/data/lab/faults.yaml: every fault of the delivery kind in short episodes, the same
// results with one job and two, the reasons in the metrics and the faults on the timeline.
TEST(DeliveryKindFaults, FaultsAreInTheMetricsTheTimelineAndTheSameForAnyJobCount) {
  const auto dir = officebot::test::scratch("lab_kinds_faults_" + std::to_string(getpid()));
  (void)run(data("faults.yaml"), dir / "one", 1);
  (void)run(data("faults.yaml"), dir / "two", 2);
  EXPECT_EQ(read_file(dir / "one/results.json"), read_file(dir / "two/results.json"));
  const json results = json::parse(read_file(dir / "one/results.json"));
  for (int i = 0; i < 2; ++i) {
    const json& none = trial(results, "none", i).at("metrics");
    const json& all = trial(results, "all", i).at("metrics");
    // An empty faults map changes nothing but adds the fault metrics: no fault event.
    EXPECT_EQ(none.at("fault_events"), 0);
    EXPECT_EQ(none.at("summary"), none.at("outcome"));
    // Room 2's parcel is gone: find-objects fetch 2 gives up after its 150 steps, before the cap.
    EXPECT_EQ(all.at("status"), "failed") << all.at("summary");
    EXPECT_EQ(all.at("failed_reason"), "object not found");
    EXPECT_EQ(all.at("summary"), "gave up: object not found in room 2 within 150 steps");
    EXPECT_FALSE(all.at("success").get<bool>());
    EXPECT_LT(all.at("steps").get<long>(), 700);
    const json& events = all.at("timeline").at("events");
    const auto at = [&](const std::string& label) {
      for (const auto& e : events) {
        if (e.at(1) == label) return e.at(0).get<long>();
      }
      return -1L;
    };
    EXPECT_EQ(at("parcel2 removed"), 1) << events;
    EXPECT_EQ(at("doors at random"), 1) << events;
    EXPECT_EQ(at("1 person"), 1) << events;
    EXPECT_EQ(at("IR noise 0.03"), 1) << events;
    EXPECT_EQ(at("wheel slip 0.05"), 1) << events;
    EXPECT_EQ(at("camera noise gaussian_sigma=4"), 1) << events;
    EXPECT_EQ(at("light 1 fails"), 30) << events;
    EXPECT_EQ(at("gave up"), all.at("steps").get<long>()) << events;
    // The first door change is the one drawn from the trial's seed (stream "faults-doors"),
    // since the robot is in room 2 then, away from every doorway.
    const auto schedule = sim::door_schedule({100, 50, {}}, office(), trial(results, "all", i).at("seed").get<std::uint64_t>(), 700);
    ASSERT_FALSE(schedule.empty());
    const std::string first = "door " + std::to_string(office().doors[schedule[0].door].room) + " closes (fault)";
    EXPECT_EQ(at(first), schedule[0].step) << events;
    EXPECT_GE(all.at("fault_events").get<long>(), 8);
  }
  // The reasons table counts the reason of each trial per variant.
  const std::string md = read_file(dir / "one/report.md");
  EXPECT_NE(md.find("object not found"), std::string::npos);
}

// The camera noise: the same seed and frame give the same noise, another frame another; its
// spread is the read noise's sigma (768 values of a flat grey frame: sd within 1 level of 8).
TEST(NoisyCamera, AddsSeededReadNoiseToEveryFrame) {
  class Grey final : public robot::CameraPort {
   public:
    Image capture(const world::SceneState&, const Eigen::Isometry3d&, const robot::CameraIntrinsics& in) override {
      Image image;
      image.width = in.width;
      image.height = in.height;
      image.rgb.assign(static_cast<std::size_t>(in.width * in.height * 3), 128);
      return image;
    }
  } grey;
  render::CameraEffects e;
  e.gaussian_sigma = 8;
  render::NoisyCamera a(grey, e, 5), b(grey, e, 5), c(grey, e, 6);
  const robot::CameraIntrinsics in{16, 16};
  const Image a0 = a.capture({}, Eigen::Isometry3d::Identity(), in), a1 = a.capture({}, Eigen::Isometry3d::Identity(), in);
  EXPECT_EQ(a0.rgb, b.capture({}, Eigen::Isometry3d::Identity(), in).rgb);
  EXPECT_NE(a0.rgb, a1.rgb);
  EXPECT_NE(a0.rgb, c.capture({}, Eigen::Isometry3d::Identity(), in).rgb);
  double sum = 0, sq = 0;
  for (std::uint8_t v : a0.rgb) {
    sum += v - 128.0;
    sq += (v - 128.0) * (v - 128.0);
  }
  const double n = static_cast<double>(a0.rgb.size());
  EXPECT_NEAR(std::sqrt(sq / n - (sum / n) * (sum / n)), 8.0, 1.0);
}

// Lines: 7 "params:", 8 "from: 2", 9 "to: 1", 10 the first line under test.
TEST(DeliveryKindParams, BadFaultsAreRefusedAtTheirLine) {
  const std::string head = "  from: 2\n  to: 1\n";
  expect_refused(head + "  faults: {teleport: 1}\n", 10, "unknown key 'teleport'");
  expect_refused(head + "  faults: [doors]\n", 10, "faults: expected a map");
  expect_refused(head + "  faults:\n    doors:\n      mean_open_steps: 0\n      mean_closed_steps: 5\n", 12,
                 "expected a number in [1, 1e+09]");
  expect_refused(head + "  faults:\n    doors: {mean_open_steps: 100}\n", 11, "mean_closed_steps");
  expect_refused(head + "  faults:\n    doors: {mean_open_steps: 100, mean_closed_steps: 50, rooms: [2, 9]}\n", 11,
                 "doors: rooms: expected a room of built-in office (1, 2, 3, 4), got '9'");
  expect_refused(head + "  faults: {blocked_corridor: maybe}\n", 10, "blocked_corridor: expected true, false or");
  expect_refused(head + "  faults:\n    blocked_corridor: {size: [0.04, 5]}\n", 11, "size: expected two numbers in [0.005, 2]");
  expect_refused(head + "  faults:\n    blocked_corridor: {position: [4, 0.6]}\n", 11, "the position lies outside the office");
  expect_refused(head + "  start: corridor-centre\n  faults:\n    blocked_corridor: true\n", 12,
                 "would overlap the robot at its start (0.80, 0.60)");
  expect_refused(head + "  faults: {people: -1}\n", 10, "people: expected a count in 0..20");
  expect_refused(head + "  faults:\n    people: {speed: 0.1}\n", 11, "people: needs 'count'");
  expect_refused(head + "  faults:\n    people: {count: 2, speed: 3}\n", 11, "expected a number in [0, 0.5]");
  expect_refused(head + "  faults: {object_removed: 9}\n", 10, "object_removed (true, false or a room id): expected a room");
  expect_refused(head + "  faults: {ir_noise: 2}\n", 10, "expected a number in [0, 1]");
  expect_refused(head + "  faults: {wheel_slip: 1.5}\n", 10, "expected a number in [0, 0.9]");
  expect_refused(head + "  faults: {camera_noise: 100}\n", 10, "camera_noise: expected a read-noise sigma in [0, 64]");
  expect_refused(head + "  faults: {camera_noise: 'fog=3'}\n", 10, "camera_noise:");
  expect_refused(head + "  faults:\n    light_fails: {light: 7}\n", 11, "light_fails: light (a room id, from or to)");
  expect_refused(head + "  faults:\n    light_fails: {light: to, at_step: 0}\n", 11, "at_step: expected an integer in 1..1000000000");
  expect_refused(head + "  faults:\n    light_fails: {at_step: 5}\n", 11, "light_fails: needs 'light'");
  expect_refused(head + "  budgets: {find-objects: 0}\n", 10, "budgets: find-objects: expected an integer in 1..100000000");
  expect_refused(head + "  budgets: {search: 10}\n", 10, "unknown key 'search'");
}

// --- tasks -------------------------------------------------------------------------------------

TEST(TasksKind, APlannerEpisodeReportsEachTaskAndItsPath) {
  const auto dir = officebot::test::scratch("lab_kinds_tasks");
  (void)run(data("tasks.yaml"), dir / "out", 1);
  const json results = json::parse(read_file(dir / "out/results.json"));
  const json& t = trial(results, "default", 0);
  const json& m = t.at("metrics");
  EXPECT_EQ(m.at("steps"), 1500);
  EXPECT_EQ(m.at("outcome"), "timed out");
  EXPECT_FALSE(m.at("finished").get<bool>());
  EXPECT_TRUE(m.at("adjustment").get<bool>());
  EXPECT_NE(m.at("summary").get<std::string>().find("(step cap reached)"), std::string::npos) << m.at("summary");
  EXPECT_EQ(m.at("done").get<int>() + m.at("failed").get<int>() + m.at("refused").get<int>() + m.at("pending").get<int>(), 2);
  EXPECT_EQ(m.at("done"), 0);  // a delivery takes longer than 1,500 steps
  ASSERT_EQ(m.at("tasks").size(), 2u);
  // Task 1 (deadline 1) goes first: go-to-room 2 from step 1; task 2 has not started.
  EXPECT_EQ(m.at("tasks")[0].at("task"), 1);
  EXPECT_EQ(m.at("tasks")[0].at("from"), 2);
  EXPECT_EQ(m.at("tasks")[0].at("to"), 1);
  EXPECT_EQ(m.at("tasks")[0].at("started"), 1);
  EXPECT_EQ(m.at("tasks")[1].at("task"), 2);
  EXPECT_EQ(m.at("tasks")[1].at("state"), "pending");
  EXPECT_EQ(m.at("tasks")[1].at("started"), 0);
  EXPECT_EQ(m.at("module_sequence")[0], json::parse(R"([1, "go-to-room 2"])"));
  const json& segments = m.at("timeline").at("segments");
  ASSERT_FALSE(segments.empty());
  EXPECT_EQ(segments.back().at(1), 1500);
  // The corridor start, jittered by at most 10 mm and 5 degrees (stream "jitter").
  EXPECT_NEAR(m.at("start")[0].get<double>(), 0.10, 0.01 + 1e-12);
  EXPECT_NEAR(m.at("start")[1].get<double>(), 0.60, 0.01 + 1e-12);
  EXPECT_NEAR(m.at("start")[2].get<double>(), 0.0, 5 * std::numbers::pi / 180 + 1e-12);
  EXPECT_NE(m.at("start")[0].get<double>(), 0.10);
  EXPECT_EQ(t.at("artefacts"), json::parse(R"(["path.json", "planner.log", "trace.csv"])"));
  const fs::path run_dir = dir / "out/runs" / t.at("run").get<std::string>();
  const std::string csv = read_file(run_dir / "trace.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1501);
  EXPECT_NE(read_file(run_dir / "planner.log").find("activate"), std::string::npos);
  const lab::RunPath path = lab::RunPath::from_json(json::parse(read_file(run_dir / "path.json")));
  EXPECT_EQ(path.points.size(), 1501u);
  for (const char* f : {"tasks-test-timeline", "tasks-test-path"}) {
    EXPECT_GT(render::read_png(dir / "out/figures" / (std::string(f) + ".png")).width, 800) << f;
  }
}

TEST(TasksKind, TheTimelineMarksDoorsAndFeedback) {
  const auto dir = officebot::test::scratch("lab_kinds_events");
  (void)run(data("events.yaml"), dir / "out", 1);
  const json results = json::parse(read_file(dir / "out/results.json"));
  const json& m = trial(results, "default", 0).at("metrics");
  EXPECT_EQ(m.at("steps"), 150);
  const json& events = m.at("timeline").at("events");
  const auto at = [&](const std::string& label) {
    for (const auto& e : events) {
      if (e.at(1) == label) return e.at(0).get<long>();
    }
    return -1L;
  };
  // Scripted events are applied at the first check at or after their step (every step checks).
  EXPECT_EQ(at("door 3 closes"), 5) << events;
  EXPECT_EQ(at("t1 wait"), 10) << events;
  EXPECT_EQ(at("door 3 opens"), 20) << events;
  EXPECT_EQ(at("t2 critical"), 30) << events;
  EXPECT_EQ(at("t2 minor"), 40) << events;
  // The wait of 50 steps from step 10 ends at step 60.
  EXPECT_EQ(at("t1 wait over"), 60) << events;
  EXPECT_EQ(m.at("feedback"), 4);
}

TEST(TasksKindParams, ATaskFileNamingAMissingRoomIsRefused) {
  const auto dir = officebot::test::scratch("lab_kinds_tasks_bad");
  (void)officebot::test::write_file(dir / "tasks.yaml",
                                    "format: officebot-tasks/1\nname: far\ntasks:\n"
                                    "  - {id: 1, user: user, type: deliver, deadline: 1, departure: 2, destination: 8}\n");
  const auto a = [](const char* rel) { return officebot::test::asset(rel).string(); };
  const std::string head = std::string("format: officebot-experiment/1\nname: bad\n") + "office: " + a("office/office.yaml") +
                           "\nrobot: " + a("robots/khepera2.yaml") + "\nmodules: " + a("networks/paper.yaml") + "\n";
  lab::Registry registry;
  register_lab(registry);
  const std::string planner = "planner: " + a("library/planner.yaml") + "\nlibrary: " + a("library/library.yaml") + "\n";
  const auto file = officebot::test::write_file(dir / "bad.yaml", head + planner + "kind: tasks\nparams:\n  tasks: tasks.yaml\n");
  try {
    (void)lab::load_plan(file, registry);
    ADD_FAILURE() << "accepted a task to room 8";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.mark().line, 10) << e.what();
    EXPECT_NE(e.message().find("task 1 of tasks.yaml names room 8, which built-in office lacks"), std::string::npos) << e.what();
  }
  // The tasks kind has no single from / to: a light is named by its room.
  (void)officebot::test::write_file(dir / "ok.yaml", "format: officebot-tasks/1\nname: ok\ntasks:\n"
                                    "  - {id: 1, user: user, type: deliver, deadline: 1, departure: 2, destination: 1}\n");
  const auto from_light = officebot::test::write_file(
      dir / "bad3.yaml", head + planner + "kind: tasks\nparams:\n  tasks: ok.yaml\n  faults:\n    light_fails: {light: from}\n");
  try {
    (void)lab::load_plan(from_light, registry);
    ADD_FAILURE() << "accepted light: from in the tasks kind";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.mark().line, 12) << e.what();
    EXPECT_NE(e.message().find("light: from and to are for the delivery kind"), std::string::npos) << e.what();
  }
  const auto no_planner = officebot::test::write_file(dir / "bad2.yaml", head + "kind: tasks\nparams:\n  tasks: tasks.yaml\n");
  try {
    (void)lab::load_plan(no_planner, registry);
    ADD_FAILURE() << "accepted an experiment without a planner file";
  } catch (const LoadError& e) {
    EXPECT_NE(e.message().find("tasks needs 'planner'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace officebot::app
