// officebot bench: where a control step's time goes, each phase beside its bare limit measured in
// the same run (docs/performance.md). Its own harness: every figure is the median over batches of
// repeated calls (or the mean over a whole episode for the phases), on the calling thread.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <btBulletDynamicsCommon.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "cli_common.hpp"
#include "officebot/trials/episode_setup.hpp"
#include "officebot/render/episode_video.hpp"
#include "lab_setup.hpp"
#include "officebot/behaviour/loader.hpp"
#include "officebot/core/rng.hpp"
#include "officebot/lab/charts.hpp"
#include "officebot/lab/cluster.hpp"
#include "officebot/lab/runner.hpp"
#include "officebot/lab/spec.hpp"
#include "officebot/perception/doors.hpp"
#include "officebot/render/bare_frame.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/render/lighting.hpp"
#include "officebot/render/top_down.hpp"
#include "officebot/sim/delivery.hpp"

namespace officebot::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using nlohmann::ordered_json;

struct BenchArgs {
  std::string gl;  // --gl (gl_option)
  std::string office = (assets_dir() / "office/office.yaml").string();
  std::string robot = (assets_dir() / "robots/khepera2.yaml").string();
  std::string modules = (assets_dir() / "networks/paper.yaml").string();
  std::string perception = (assets_dir() / "networks/perception.yaml").string();
  std::string json;
  std::string out;
  bool quick = false;
  bool no_throughput = false;
  int soak = 0;
};

// One line of the table: a measured figure and, when it has one, the bare limit it is held to.
struct Row {
  std::string section, what;
  double value = 0;
  std::string unit;
  std::string limit;       // what the bare limit is ("" none)
  double limit_value = 0;  // in `unit`
  std::string note;
  [[nodiscard]] double ratio() const { return limit_value > 0 ? value / limit_value : 0; }
};

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Median over `batches` batches of the time per call of f (µs), after one warm-up batch.
double median_us(const std::function<void()>& f, int batches, int per_batch) {
  for (int i = 0; i < per_batch; ++i) f();
  std::vector<double> t;
  for (int b = 0; b < batches; ++b) {
    const auto t0 = Clock::now();
    for (int i = 0; i < per_batch; ++i) f();
    t.push_back(seconds_since(t0) * 1e6 / per_batch);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

robot::CameraIntrinsics sized(robot::CameraIntrinsics c, int width) {
  c.width = width;
  c.height = width * 3 / 4;
  return c;
}

// --- episodes -----------------------------------------------------------------------------------

struct EpisodeFigures {
  sim::StepProfile profile;
  double wall = 0;  // seconds
  long steps = 0;
};

// The delivery 2 -> 1 from the corridor (seed 1) with the camera at `width` every `every` steps,
// for at most `max_steps` steps, profiled.
EpisodeFigures run_episode(trials::Loaded& l, int width, int every, long max_steps) {
  robot::RobotModel model = l.model;
  model.camera = sized(model.camera, width);
  world::World world(l.office);
  const robot::Pose2 start = parse_pose("corridor", l.office);
  robot::Robot robot(model, world, start);
  perception::Perceiver perceiver(l.modules.vocabulary(), model, l.perception_config);
  const perception::DoorDetector detector(l.office, model, l.perception_config.detector);
  render::OsmesaCamera camera(l.office);
  behaviour::ModuleSet modules = l.modules;
  sim::FixedSubGoals goals = sim::FixedSubGoals::delivery(2, 1);
  EpisodeFigures f;
  sim::DeliveryConfig config;
  config.max_steps = max_steps;
  config.seed = 1;
  config.camera_every = every;
  config.profile = &f.profile;
  const auto t0 = Clock::now();
  const sim::DeliveryResult r =
      sim::run_delivery({world, robot, camera, detector, perceiver, modules, *l.primitives, goals}, {2, 1}, config);
  f.wall = seconds_since(t0);
  f.steps = r.steps;
  return f;
}

// --- bare limits --------------------------------------------------------------------------------

// A bare Bullet world: the office's triangles as one static mesh, a ground plane, the robot as a
// dynamic cylinder and the office's objects; one 32 ms step (one sub-step) and 16 ray tests of
// the sensors' lengths from the robot. In decimetres, like engine/world.
// --- the video's encode cost ----------------------------------------------------------------------

struct FilmedFigures {
  double cpu = 0, wall = 0;  // seconds: process CPU time (all threads: x264 encodes on its own) and wall
  long frames = 0;
  std::uintmax_t bytes = 0;
  std::string codec;         // fourcc written ("" not filmed)
};

// The delivery 2 -> 1 from the corridor (seed 1, camera every 4th step) for `steps` steps, filmed
// every 4th step into `file` with the first codec not in `forbid`, or not filmed when `file` is
// empty. Timed from before the video opens to after it is finished.
FilmedFigures run_filmed(trials::Loaded& l, long steps, const fs::path& file, const std::vector<std::string>& forbid) {
  world::World world(l.office);
  robot::Robot robot(l.model, world, parse_pose("corridor", l.office));
  perception::Perceiver perceiver(l.modules.vocabulary(), l.model, l.perception_config);
  const perception::DoorDetector detector(l.office, l.model, l.perception_config.detector);
  render::OsmesaCamera camera(l.office);
  behaviour::ModuleSet modules = l.modules;
  sim::FixedSubGoals goals = sim::FixedSubGoals::delivery(2, 1);
  sim::DeliveryConfig config;
  config.max_steps = steps;
  config.seed = 1;
  config.camera_every = 4;
  FilmedFigures f;
  const double cpu0 = process_cpu_seconds();
  const auto t0 = Clock::now();
  std::optional<render::EpisodeVideo> video;
  std::vector<sim::DeliveryObserver*> observers;
  if (!file.empty()) {
    render::VideoOptions o;
    o.every = 4;
    o.forbid = forbid;
    o.quiet = true;
    video.emplace(world, l.model, file, o);
    observers.push_back(&*video);
  }
  (void)sim::run_delivery({world, robot, camera, detector, perceiver, modules, *l.primitives, goals}, {2, 1}, config,
                          observers);
  if (video) {
    video->finish();
    f.frames = video->frames();
    f.codec = video->codec().fourcc;
    f.bytes = fs::file_size(file);
  }
  f.cpu = process_cpu_seconds() - cpu0;
  f.wall = seconds_since(t0);
  return f;
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

class BareBullet {
 public:
  explicit BareBullet(const world::OfficeModel& office)
      : dispatcher_(&collision_), world_(&dispatcher_, &broadphase_, &solver_, &collision_) {
    constexpr double dm = 10.0;
    world_.setGravity(btVector3(0, 0, -9.81 * dm));
    for (const auto& part : office.parts) {
      for (std::size_t i = 0; i + 2 < part.indices.size(); i += 3) {
        btVector3 v[3];
        for (int k = 0; k < 3; ++k) {
          const auto& p = part.positions[part.indices[i + static_cast<std::size_t>(k)]];
          v[k] = btVector3(static_cast<btScalar>(p[0] * dm), static_cast<btScalar>(p[1] * dm), static_cast<btScalar>(p[2] * dm));
        }
        mesh_.addTriangle(v[0], v[1], v[2]);
      }
    }
    walls_ = std::make_unique<btBvhTriangleMeshShape>(&mesh_, true);
    add(walls_.get(), 0, btVector3(0, 0, 0));
    ground_ = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
    add(ground_.get(), 0, btVector3(0, 0, 0));
    robot_shape_ = std::make_unique<btCylinderShapeZ>(btVector3(0.35f, 0.35f, 0.15f));
    robot_ = add(robot_shape_.get(), 0.08, btVector3(1.0, 6.0, 0.16f));
    object_shape_ = std::make_unique<btCylinderShapeZ>(btVector3(0.04f, 0.04f, 0.1f));
    for (const auto& o : office.objects) {
      add(object_shape_.get(), 0.005, btVector3(static_cast<btScalar>(o.position.x() * dm),
                                                static_cast<btScalar>(o.position.y() * dm), 0.1f));
    }
  }
  ~BareBullet() {
    for (auto& b : bodies_) world_.removeRigidBody(b.get());
  }
  void step() {
    robot_->setLinearVelocity(btVector3(0.4f, 0, 0));
    robot_->activate(true);
    world_.stepSimulation(0.032f, 1, 0.032f);
    const btVector3 at = robot_->getWorldTransform().getOrigin();
    for (int k = 0; k < 16; ++k) {
      const double a = k * M_PI / 8.0;
      const btScalar len = k < 8 ? 1.0f : 12.0f;  // 8 IR rays of 100 mm, 8 light rays across a room
      const btVector3 to = at + btVector3(static_cast<btScalar>(std::cos(a)), static_cast<btScalar>(std::sin(a)), 0) * len;
      btCollisionWorld::ClosestRayResultCallback hit(at, to);
      world_.rayTest(at, to, hit);
      hits_ += hit.hasHit() ? 1 : 0;
    }
  }
  [[nodiscard]] long hits() const { return hits_; }

 private:
  btRigidBody* add(btCollisionShape* shape, double mass, const btVector3& at) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(static_cast<btScalar>(mass), inertia);
    states_.push_back(std::make_unique<btDefaultMotionState>(btTransform(btQuaternion::getIdentity(), at)));
    btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(mass), states_.back().get(), shape, inertia);
    bodies_.push_back(std::make_unique<btRigidBody>(info));
    world_.addRigidBody(bodies_.back().get());
    return bodies_.back().get();
  }
  btDefaultCollisionConfiguration collision_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  btTriangleMesh mesh_;
  std::unique_ptr<btCollisionShape> walls_, ground_, robot_shape_, object_shape_;
  std::vector<std::unique_ptr<btDefaultMotionState>> states_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  btRigidBody* robot_ = nullptr;
  long hits_ = 0;
};

// Bare OpenCV colour segmentation of a frame into `hues` bands: HSV conversion and, per band, an
// inRange and a pixel count (the plain way), or one look-up table pass and a histogram (the way
// with a precomputed table). Both without blobs, buffers reused.
struct BareOpenCv {
  std::vector<double> hues;
  cv::Mat hsv, mask, looked_up, channels[3], bits, hist;
  cv::Mat lut = cv::Mat::zeros(1, 256, CV_8UC3);
  long pixels = 0;

  void plain(const Image& frame) {
    const cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
    cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
    for (double h : hues) {
      cv::inRange(hsv, cv::Scalar(std::max(0.0, h / 2 - 10), 140, 51), cv::Scalar(std::min(180.0, h / 2 + 10), 255, 255), mask);
      pixels += cv::countNonZero(mask);
    }
    cv::inRange(hsv, cv::Scalar(0, 0, 0), cv::Scalar(180, 255, 20), mask);
    pixels += cv::countNonZero(mask);
  }
  void table(const Image& frame) {
    const cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
    cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
    cv::LUT(hsv, lut, looked_up);
    cv::split(looked_up, channels);
    cv::bitwise_and(channels[0], channels[1], bits);
    cv::bitwise_and(bits, channels[2], bits);
    const int size = 256;
    const float range[] = {0, 256};
    const float* ranges[] = {range};
    const int channel = 0;
    cv::calcHist(&bits, 1, &channel, cv::Mat(), hist, 1, &size, ranges);
    pixels += static_cast<long>(hist.at<float>(1));
  }
};

// --- behaviour networks -------------------------------------------------------------------------

// A synthetic flat network of n behaviours over n propositions: each behaviour has 2 random
// preconditions, 2 add-list and 1 delete-list propositions, so each proposition is in about 2
// precondition lists and links grow with n (about 10 per behaviour), as in a large hand-written
// network; 3 random goals. Its step on 64 random truth tables, in turn.
struct SyntheticNetwork {
  std::shared_ptr<behaviour::Vocabulary> vocabulary = std::make_shared<behaviour::Vocabulary>();
  std::optional<behaviour::Network> network;
  std::vector<behaviour::PropositionTable> tables;

  explicit SyntheticNetwork(int n) {
    Rng rng(static_cast<std::uint64_t>(n));
    const int props = std::max(8, n);
    for (int p = 0; p < props; ++p) vocabulary->propositions.add({"p" + std::to_string(p), "", "", {}, {}});
    vocabulary->primitives.add({"act", "", {}});
    const auto pick = [&] {
      return static_cast<behaviour::PropositionId>(std::min(props - 1, static_cast<int>(rng.uniform() * props)));
    };
    std::vector<behaviour::Behaviour> behaviours;
    for (int i = 0; i < n; ++i) {
      behaviour::Behaviour b;
      b.name = "b" + std::to_string(i);
      for (int k = 0; k < 2; ++k) {
        const auto p = pick();
        if (std::find(b.preconditions.begin(), b.preconditions.end(), p) == b.preconditions.end()) b.preconditions.push_back(p);
        const auto a = pick();
        if (std::find(b.add_list.begin(), b.add_list.end(), a) == b.add_list.end()) b.add_list.push_back(a);
      }
      b.delete_list.push_back(pick());
      b.action.primitive = 0;
      behaviours.push_back(std::move(b));
    }
    behaviour::Goal goal;
    for (int k = 0; k < 3 && k < n; ++k) {
      for (auto p : behaviours[static_cast<std::size_t>(k)].add_list) {
        if (std::find(goal.begin(), goal.end(), p) == goal.end()) goal.push_back(p);
      }
    }
    network.emplace(vocabulary, "synthetic", std::move(behaviours), std::move(goal));
    for (int t = 0; t < 64; ++t) {
      behaviour::PropositionTable table(vocabulary->propositions.size());
      for (int p = 0; p < props; ++p) table.set(static_cast<behaviour::PropositionId>(p), rng.uniform(0.0, 1.0) < 0.5);
      tables.push_back(std::move(table));
    }
  }
};

// --- experiment throughput ----------------------------------------------------------------------

// A plan of `trials` short deliveries (1,500 steps each), written beside `dir`.
fs::path throughput_plan(const fs::path& dir, const BenchArgs& a, int trials) {
  fs::create_directories(dir);
  const fs::path file = dir / "throughput.yaml";
  std::ofstream f(file);
  f << "format: officebot-experiment/1\nname: bench-throughput\noffice: " << fs::absolute(a.office).string()
    << "\nrobot: " << fs::absolute(a.robot).string() << "\nmodules: " << fs::absolute(a.modules).string()
    << "\nkind: delivery\nseed: 1\nrepetitions: " << trials << "\nparams:\n  perception: "
    << fs::absolute(a.perception).string() << "\n  from: 2\n  to: 1\n  start: corridor\n  max_steps: 1500\n";
  return file;
}

double run_plan_seconds(const fs::path& file, const fs::path& out, int jobs) {
  lab::Registry registry;
  register_lab(registry);
  const lab::Plan plan = lab::load_plan(file, registry);
  lab::RunOptions o;
  o.out = out;
  o.jobs = jobs;
  o.progress = false;
  o.experiment_file = file;
  lab::Cluster one;
  const auto t0 = Clock::now();
  (void)lab::run_plan(plan, registry, o, one);
  return seconds_since(t0);
}

// mpirun -np 2 of this program on the plan; -1 when mpirun is missing or the run fails.
double mpirun_seconds(const fs::path& file, const fs::path& out) {
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) return -1;
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const std::string cmd = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 '" + self +
                          "' run '" + file.string() + "' --out '" + out.string() + "' --jobs 1 -q >/dev/null 2>&1";
  const auto t0 = Clock::now();
  if (std::system(cmd.c_str()) != 0) return -1;
  return seconds_since(t0);
}

// --- memory -------------------------------------------------------------------------------------

// The resident set now (not the peak), MB, from /proc/self/statm.
double resident_mb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// `episodes` deliveries of 300 steps in turn, as one lab worker runs its trials: one camera and
// detector for all, a fresh world, robot, perceiver and module state each. The resident set
// after 1, 10, 100, 1,000 ... episodes.
std::vector<std::pair<int, double>> soak(trials::Loaded& l, int episodes) {
  render::OsmesaCamera camera(l.office);
  const perception::DoorDetector detector(l.office, l.model, l.perception_config.detector);
  std::vector<std::pair<int, double>> out;
  for (int i = 1; i <= episodes; ++i) {
    world::World world(l.office);
    robot::Robot robot(l.model, world, parse_pose("corridor", l.office));
    perception::Perceiver& perceiver = l.fresh_perceiver();
    behaviour::ModuleSet modules = l.modules;
    sim::FixedSubGoals goals = sim::FixedSubGoals::delivery(2, 1);
    sim::DeliveryConfig config;
    config.max_steps = 300;
    config.seed = static_cast<std::uint64_t>(i);
    (void)sim::run_delivery({world, robot, camera, detector, perceiver, modules, *l.primitives, goals}, {2, 1}, config);
    if (i == 1 || i == 10 || i == 100 || i == 1000 || i == 10000 || i == episodes) out.emplace_back(i, resident_mb());
  }
  return out;
}

// --- the table ----------------------------------------------------------------------------------

std::string number(double v) {
  char buf[64];
  if (v >= 1000) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else if (v >= 10) {
    std::snprintf(buf, sizeof buf, "%.1f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.2f", v);
  }
  return buf;
}

void print_table(const std::vector<Row>& rows) {
  std::string section;
  std::printf("%-58s %12s %-9s %-44s %12s %7s\n", "what", "value", "unit", "bare limit (same run)", "limit", "ratio");
  for (const Row& r : rows) {
    if (r.section != section) {
      section = r.section;
      std::printf("\n[%s]\n", section.c_str());
    }
    std::printf("%-58s %12s %-9s %-44s %12s %7s", r.what.c_str(), number(r.value).c_str(), r.unit.c_str(), r.limit.c_str(),
                r.limit_value > 0 ? number(r.limit_value).c_str() : "", r.limit_value > 0 ? number(r.ratio()).c_str() : "");
    if (!r.note.empty()) std::printf("  %s", r.note.c_str());
    std::printf("\n");
  }
}

// The two GL backends side by side (docs/rendering.md, "Two backends"): the process's first EGL
// context (libEGL, Mesa's driver and the display, once per process), start-up (a context, a
// camera and its first frame, wall time, each backend's screen made already), then a 160x120 camera frame under the default and the
// shadows presets and the bare frame, each on OSMesa and on EGL, timed in interleaved rounds in
// thread CPU time like the presets above; each EGL row's limit is its OSMesa twin of the same
// rounds, so its ratio is EGL / OSMesa. Contexts of both backends take turns in this thread.
void backend_rows(const trials::Loaded& loaded, const world::World& world, bool quick, const std::function<void(Row)>& add) {
  const std::string section = "GL backends (160x120 frame, draw + read-back; thread CPU time, interleaved rounds)";
  if (!render::gl_backend_built(render::GlBackend::OSMesa)) {
    add({section, "OSMesa backend", 0, "", "", 0, "not measured: this build has no OSMesa (OFFICEBOT_WITH_OSMESA=OFF)"});
    return;
  }
  double first_egl_ms = 0;
  try {
    const auto t0 = Clock::now();
    render::check_gl_backend(render::GlBackend::Egl);
    first_egl_ms = seconds_since(t0) * 1e3;
  } catch (const std::exception& e) {
    add({section, "EGL backend", 0, "", "", 0, std::string("not measured: ") + e.what()});
    return;
  }
  const robot::CameraIntrinsics in = sized(loaded.model.camera, 160);
  struct Side {
    std::unique_ptr<render::OsmesaCamera> camera, shadows;
    std::unique_ptr<render::BareFrame> bare;
    double startup_ms = 0;
    std::vector<double> camera_us, shadows_us, bare_us;
  };
  std::array<Side, 2> sides;  // 0: OSMesa, 1: EGL
  Image f;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto backend = k == 0 ? render::GlBackend::OSMesa : render::GlBackend::Egl;
    Side& s = sides[k];
    const auto t0 = Clock::now();
    s.camera = std::make_unique<render::OsmesaCamera>(loaded.office, render::office_lighting(loaded.office), backend);
    s.camera->capture_into(world.scene(), render::benchmark_view(), in, f);
    s.startup_ms = seconds_since(t0) * 1e3;
    s.shadows = std::make_unique<render::OsmesaCamera>(loaded.office, render::lighting_preset("shadows"), backend);
    s.bare = std::make_unique<render::BareFrame>(loaded.office, in, render::benchmark_view(), backend);
    for (int i = 0; i < 10; ++i) {  // shader variants compile on first use
      s.camera->capture_into(world.scene(), render::benchmark_view(), in, f);
      s.shadows->capture_into(world.scene(), render::benchmark_view(), in, f);
      s.bare->frame();
    }
  }
  const auto cpu_s = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  const int rounds = quick ? 5 : 15, per = 20;
  const auto time_us = [&](const std::function<void()>& fn) {
    const double t = cpu_s();
    for (int i = 0; i < per; ++i) fn();
    return (cpu_s() - t) * 1e6 / per;
  };
  std::vector<double> camera_ratio, shadows_ratio, bare_ratio;
  for (int r = 0; r < rounds; ++r) {
    for (Side& s : sides) {
      s.camera_us.push_back(time_us([&] { s.camera->capture_into(world.scene(), render::benchmark_view(), in, f); }));
      s.shadows_us.push_back(time_us([&] { s.shadows->capture_into(world.scene(), render::benchmark_view(), in, f); }));
      s.bare_us.push_back(time_us([&] { s.bare->frame(); }));
    }
    camera_ratio.push_back(sides[1].camera_us.back() / sides[0].camera_us.back());
    shadows_ratio.push_back(sides[1].shadows_us.back() / sides[0].shadows_us.back());
    bare_ratio.push_back(sides[1].bare_us.back() / sides[0].bare_us.back());
  }
  const auto note = [](const std::vector<double>& ratios) { return "median per-round ratio " + number(median_of(ratios)); };
  add({section, "EGL: the process's first context (libEGL, the driver, the display; wall)", first_egl_ms, "ms", "", 0,
       "once per process"});
  add({section, "OSMesa: context, camera and its first frame (wall)", sides[0].startup_ms, "ms", "", 0, ""});
  add({section, "EGL: context, camera and its first frame (wall)", sides[1].startup_ms, "ms", "OSMesa, the same",
       sides[0].startup_ms, ""});
  add({section, "OSMesa: camera frame, default preset", median_of(sides[0].camera_us), "us", "", 0, ""});
  add({section, "EGL: camera frame, default preset", median_of(sides[1].camera_us), "us", "OSMesa, same rounds",
       median_of(sides[0].camera_us), note(camera_ratio)});
  add({section, "OSMesa: camera frame, shadows preset", median_of(sides[0].shadows_us), "us", "", 0, ""});
  add({section, "EGL: camera frame, shadows preset", median_of(sides[1].shadows_us), "us", "OSMesa, same rounds",
       median_of(sides[0].shadows_us), note(shadows_ratio)});
  add({section, "OSMesa: bare frame (OSMesa buffer)", median_of(sides[0].bare_us), "us", "", 0, ""});
  add({section, "EGL: bare frame (framebuffer object)", median_of(sides[1].bare_us), "us", "OSMesa, same rounds",
       median_of(sides[0].bare_us), note(bare_ratio)});
}

void run_bench(const BenchArgs& a) {
  const int batches = a.quick ? 5 : 15;
  std::vector<Row> rows;
  const auto add = [&](Row r) { rows.push_back(std::move(r)); };

  // Start-up: assets, then an OSMesa context and its first frame.
  auto t0 = Clock::now();
  trials::Loaded loaded(trials::EpisodeFiles{a.office, a.robot, a.modules, a.perception, {}});
  const double load_ms = seconds_since(t0) * 1e3;
  t0 = Clock::now();
  auto camera = std::make_unique<render::OsmesaCamera>(loaded.office);
  world::World world(loaded.office);
  Image frame;
  camera->capture_into(world.scene(), render::benchmark_view(), loaded.model.camera, frame);
  const double context_ms = seconds_since(t0) * 1e3;
  add({"start-up", "load office, robot, module set, perception files", load_ms, "ms", "", 0, ""});
  // The backend every frame of this run goes through (--gl, OFFICEBOT_GL): the bare frames too.
  const std::string gl_name = camera->context().backend() == render::GlBackend::Egl ? "EGL" : "OSMesa";
  add({"start-up", gl_name + " context, camera and its first frame",
       context_ms, "ms", "", 0, ""});

  // The bare limits.
  BareBullet bullet(loaded.office);
  const double bare_bullet = median_us([&] { bullet.step(); }, batches, 200);
  std::array<double, 3> bare_gl{};
  const std::array<int, 3> widths{80, 160, 320};
  for (std::size_t k = 0; k < widths.size(); ++k) {
    render::BareFrame bare(loaded.office, sized(loaded.model.camera, widths[k]), render::benchmark_view());
    for (int i = 0; i < 20; ++i) bare.frame();  // shader variants compile on first use
    bare_gl[k] = median_us([&] { bare.frame(); }, batches, 100);
  }
  BareOpenCv cv_bare;
  cv_bare.hues = perception::DoorDetector(loaded.office, loaded.model.camera, loaded.perception_config.detector).room_hues();
  for (int v = 0; v < 256; ++v) cv_bare.lut.at<cv::Vec3b>(0, v) = cv::Vec3b(static_cast<std::uint8_t>(v & 31), 31, 31);
  const double bare_cv_plain = median_us([&] { cv_bare.plain(frame); }, batches, 200);
  const double bare_cv_table = median_us([&] { cv_bare.table(frame); }, batches, 200);

  // Camera frames against the bare frames.
  for (std::size_t k = 0; k < widths.size(); ++k) {
    const robot::CameraIntrinsics in = sized(loaded.model.camera, widths[k]);
    Image f;
    const double us = median_us([&] { camera->capture_into(world.scene(), render::benchmark_view(), in, f); }, batches, 100);
    add({"camera", "camera frame " + std::to_string(in.width) + "x" + std::to_string(in.height) + " (draw + read-back)", us,
         "us", "bare " + gl_name + " clear+draw+read-back, same meshes", bare_gl[k], ""});
  }
  // Lighting presets (docs/rendering.md): a 160x120 frame under each against a bare frame, and
  // default/shadows with a door opened or closed every frame (shadow maps are redrawn only when
  // what casts shadows changes: this is the shadows preset's worst case). Interleaved: each round
  // times the bare frame and then every case, so that a ratio compares times taken moments apart
  // (other load on a shared machine moves absolute times); rows give the median thread CPU times
  // and the median of the per-round ratios.
  {
    const robot::CameraIntrinsics in = sized(loaded.model.camera, 160);
    const std::string section = "lighting presets (160x120 frame, draw + read-back; thread CPU time, interleaved rounds)";
    struct Case {
      std::string what;
      std::unique_ptr<render::OsmesaCamera> camera;
      bool toggle = false;
      world::SceneState scene;
      std::size_t k = 0;
      std::vector<double> us, ratio;
    };
    std::vector<Case> cases;
    for (const std::string& name : render::lighting_preset_names())
      cases.push_back({"preset " + name, std::make_unique<render::OsmesaCamera>(loaded.office, render::lighting_preset(name)),
                       false, world.scene(), 0, {}, {}});
    for (const char* name : {"default", "shadows"})
      cases.push_back({std::string("preset ") + name + ", a door opened or closed every frame",
                       std::make_unique<render::OsmesaCamera>(loaded.office, render::lighting_preset(name)), true,
                       world.scene(), 0, {}, {}});
    render::BareFrame bare(loaded.office, in, render::benchmark_view());
    Image f;
    const auto draw = [&](Case& c) {
      if (c.toggle && !c.scene.door_open.empty()) c.scene.door_open[0] = (c.k++ % 2) == 0;
      c.camera->capture_into(c.scene, render::benchmark_view(), in, f);
    };
    for (auto& c : cases)
      for (int i = 0; i < 10; ++i) draw(c);  // shader variants compile on first use
    for (int i = 0; i < 20; ++i) bare.frame();
    const int rounds = a.quick ? 5 : 15, per = 20;
    std::vector<double> bare_us;
    // Thread CPU time: llvmpipe rasterises in this thread (LP_NUM_THREADS=0), so it holds all of
    // a frame's work and, unlike wall time, does not grow with other processes' load.
    const auto cpu_s = [] {
      timespec ts{};
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
      return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
    };
    const auto time_us = [&](const std::function<void()>& fn) {
      const double t = cpu_s();
      for (int i = 0; i < per; ++i) fn();
      return (cpu_s() - t) * 1e6 / per;
    };
    for (int r = 0; r < rounds; ++r) {
      const double b = time_us([&] { bare.frame(); });
      bare_us.push_back(b);
      for (auto& c : cases) {
        const double us = time_us([&] { draw(c); });
        c.us.push_back(us);
        c.ratio.push_back(us / b);
      }
    }
    const auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    const double bare_median = median(bare_us);
    for (auto& c : cases) {
      std::string note = "median per-round ratio " + number(median(c.ratio));
      if (c.toggle && c.what.find("shadows") != std::string::npos) note += "; shadow maps (a cube per lamp, 256x256) redrawn every frame";
      add({section, c.what, median(c.us), "us", "bare " + gl_name + " frame, same meshes, same rounds", bare_median, note});
    }
  }
  backend_rows(loaded, world, a.quick, add);
  const perception::DoorDetector detector(loaded.office, loaded.model.camera, loaded.perception_config.detector);
  t0 = Clock::now();
  detector.prepare();  // every colour's classes now; later detectors with the same tables share them
  add({"start-up", "door detector: classes of all 2^24 colours (256 slabs; else as frames show them)",
       seconds_since(t0) * 1e3, "ms", "", 0, ""});
  const double detect_us = median_us([&] { (void)detector.detect(frame); }, batches, 200);
  add({"perception", "DoorDetector::detect, 160x120 corridor frame", detect_us, "us",
       "bare OpenCV: HSV + look-up table + histogram", bare_cv_table, ""});
  add({"perception", "bare OpenCV: HSV + 5 inRange + countNonZero", bare_cv_plain, "us", "", 0, "(the plain way)"});
  // With the scene's geometry (camera mount, door frames: the full closed-door test, issue 18).
  const perception::DoorDetector placed(loaded.office, loaded.model, loaded.perception_config.detector);
  const double placed_us = median_us([&] { (void)placed.detect(frame); }, batches, 200);
  add({"perception", "DoorDetector::detect with the scene's geometry, 160x120 corridor frame", placed_us, "us",
       "DoorDetector::detect without it (above)", detect_us, ""});

  // The control step, phase by phase, over a whole delivery (2 -> 1, seed 1, camera every step).
  const EpisodeFigures ep = run_episode(loaded, 160, 1, a.quick ? 2000 : 12000);
  const double per_step = ep.wall / static_cast<double>(ep.steps) * 1e6;
  double phases_sum = 0;
  for (std::size_t p = 0; p < sim::StepProfile::kPhases; ++p) {
    const double us = ep.profile.seconds[p] / static_cast<double>(ep.steps) * 1e6;
    phases_sum += us;
    Row r{"control step (delivery 2 -> 1, 160x120 every step, " + std::to_string(ep.steps) + " steps)",
          std::string("phase ") + sim::StepProfile::kNames[p], us, "us", "", 0, ""};
    if (p == sim::StepProfile::Camera) r.limit = "bare " + gl_name + " 160x120", r.limit_value = bare_gl[1];
    if (p == sim::StepProfile::Detect) r.limit = "bare OpenCV (table)", r.limit_value = bare_cv_table;
    add(r);
  }
  const std::string step_section = rows.back().section;
  // Our Bullet work is the sensors' 16 rays and the physics' 4 sub-steps: together against the bare
  // step (one sub-step) with the same 16 rays.
  const double bullet_us = (ep.profile.seconds[sim::StepProfile::Sensors] + ep.profile.seconds[sim::StepProfile::Physics]) /
                           static_cast<double>(ep.steps) * 1e6;
  add({step_section, "sensors + physics (Bullet: 16 rays, 4 sub-steps)", bullet_us, "us",
       "bare Bullet 32 ms step + 16 rays", bare_bullet, ""});
  const double bare_sum = bare_bullet + bare_gl[1] + bare_cv_table;
  add({step_section, "whole step (wall / steps)", per_step, "us", "sum of bare Bullet + OSMesa + OpenCV", bare_sum,
       "phases add up to " + number(phases_sum) + " us"});
  add({step_section, "control steps/s (one core)", 1e6 / per_step, "steps/s", "", 0, ""});

  // The same delivery with the camera every 4th step, as the paper's experiments run it: phases
  // per step (camera and detect are a frame's cost over four steps).
  {
    const EpisodeFigures e4 = run_episode(loaded, 160, 4, a.quick ? 2000 : 12000);
    const std::string section = "control step (delivery 2 -> 1, 160x120 every 4th step, " + std::to_string(e4.steps) + " steps)";
    for (std::size_t p = 0; p < sim::StepProfile::kPhases; ++p) {
      add({section, std::string("phase ") + sim::StepProfile::kNames[p] + ", camera every 4th step",
           e4.profile.seconds[p] / static_cast<double>(e4.steps) * 1e6, "us", "", 0, ""});
    }
    const double us = e4.wall / static_cast<double>(e4.steps) * 1e6;
    add({section, "whole step, camera every 4th step (wall / steps)", us, "us", "the same with the camera every step",
         per_step, ""});
    add({section, "control steps/s, camera every 4th step (one core)", 1e6 / us, "steps/s", "", 0, ""});
  }

  // Steps per second by camera size and rate (the first 2,000 steps of the same delivery).
  const long n = a.quick ? 1000 : 2000;
  for (const auto& [width, every] : std::vector<std::pair<int, int>>{{80, 1}, {160, 1}, {320, 1}, {160, 4}}) {
    const EpisodeFigures e = run_episode(loaded, width, every, n);
    const std::string what = "camera " + std::to_string(width) + "x" + std::to_string(width * 3 / 4) +
                             (every == 1 ? " every step" : " every " + std::to_string(every) + "th step");
    add({"throughput (one core)", what, static_cast<double>(e.steps) / e.wall, "steps/s", "", 0,
         number(static_cast<double>(e.steps) * 0.032 / e.wall) + "x real time"});
  }

  // The video (docs/performance.md, "The video"): the same delivery unfilmed, filmed with H.264
  // and filmed with mp4v (H.264 forbidden), in interleaved rounds; a video's cost per frame is its
  // run's process CPU time less the unfilmed run's, over its frames (composing the frame is in both).
  {
    const long steps = a.quick ? 200 : 400;
    const int rounds = a.quick ? 1 : 3;
    const fs::path dir = fs::temp_directory_path() / ("officebot-bench-video-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::vector<double> h264_us, mp4v_us, ratios, h264_wall_us, mp4v_wall_us;
    FilmedFigures h264, mp4v;
    for (int r = 0; r < rounds; ++r) {
      const FilmedFigures bare = run_filmed(loaded, steps, {}, {});
      h264 = run_filmed(loaded, steps, dir / "h264.mp4", {});
      mp4v = run_filmed(loaded, steps, dir / "mp4v.mp4", {"avc1"});
      const double frames = static_cast<double>(h264.frames);
      h264_us.push_back((h264.cpu - bare.cpu) / frames * 1e6);
      mp4v_us.push_back((mp4v.cpu - bare.cpu) / frames * 1e6);
      h264_wall_us.push_back((h264.wall - bare.wall) / frames * 1e6);
      mp4v_wall_us.push_back((mp4v.wall - bare.wall) / frames * 1e6);
      ratios.push_back(mp4v_us.back() > 0 ? h264_us.back() / mp4v_us.back() : 0);
    }
    const std::string section = "video (delivery 2 -> 1, " + std::to_string(steps) + " steps, " +
                                std::to_string(h264.frames) + " frames of 992x528; process CPU time, " +
                                std::to_string(rounds) + " interleaved round(s))";
    const std::string used = h264.codec == "avc1" ? "" : "H.264 did not open: written with '" + h264.codec + "'";
    add({section, "H.264 ('avc1') per frame (compose + encode)", median_of(h264_us), "us", "mp4v, same rounds",
         median_of(mp4v_us), used.empty() ? "median per-round ratio " + number(median_of(ratios)) + "x" : used});
    add({section, "MPEG-4 Part 2 ('mp4v') per frame (compose + encode)", median_of(mp4v_us), "us", "", 0, ""});
    add({section, "H.264 per frame, wall time", median_of(h264_wall_us), "us", "mp4v, wall", median_of(mp4v_wall_us), ""});
    add({section, "H.264 file size", static_cast<double>(h264.bytes) / 1024.0, "KB", "mp4v file",
         static_cast<double>(mp4v.bytes) / 1024.0, ""});
    std::error_code ec;
    fs::remove_all(dir, ec);
  }

  // The top-down figure.
  {
    render::TopDownFigure figure(loaded.office);
    std::vector<Eigen::Vector2d> path;
    for (int i = 0; i < 2000; ++i) path.emplace_back(0.1 + 1.4 * i / 2000.0, 0.6 + 0.05 * std::sin(i / 100.0));
    const std::vector<render::Trajectory> paths{{"run", path, {0.1f, 0.2f, 0.8f}, {}}};
    const double us = median_us([&] { (void)figure.render(paths, world.scene(), "bench"); }, a.quick ? 3 : 7, 2);
    add({"figures", "top-down figure with a 2,000-point path", us / 1000, "ms", "", 0, ""});
  }

  // Behaviour networks: the paper's set (its phase above) and synthetic flat networks.
  std::vector<double> ns, us_per_step;
  {
    const double paper_us = ep.profile.seconds[sim::StepProfile::Networks] / static_cast<double>(ep.steps) * 1e6;
    add({"behaviour networks", "paper's modules (4 running), per step", paper_us, "us", "", 0, ""});
    for (int size : {10, 100, 1000, 10000}) {
      SyntheticNetwork net(size);
      behaviour::NetworkState state = net.network->make_state();
      std::size_t t = 0;
      const int per = std::max(1, 20000 / size);
      const double us = median_us([&] { (void)net.network->step(net.tables[t++ % net.tables.size()], state); },
                                  a.quick ? 3 : 7, per);
      const double links = static_cast<double>(net.network->links());
      ns.push_back(size);
      us_per_step.push_back(us);
      add({"behaviour networks", "flat network of " + std::to_string(size) + " behaviours, " + number(links) + " links", us,
           "us", "", 0, number(us * 1000 / (size + links)) + " ns per behaviour+link"});
    }
  }

  // Experiment throughput: trials/s of a plan of short deliveries.
  const fs::path scratch = fs::temp_directory_path() / ("officebot-bench-" + std::to_string(::getpid()));
  if (!a.no_throughput) {
    // Enough trials that the run's own fixed costs (a context per worker, the report) stay small.
    const int trials = a.quick ? 8 : 16;
    const fs::path plan = throughput_plan(scratch, a, trials);
    const double one = run_plan_seconds(plan, scratch / "jobs1", 1);
    const double two = run_plan_seconds(plan, scratch / "jobs2", 2);
    add({"experiments", "trials/s, --jobs 1 (" + std::to_string(trials) + " deliveries of 1,500 steps)", trials / one, "trials/s",
         "", 0, ""});
    add({"experiments", "trials/s, --jobs 2", trials / two, "trials/s", "--jobs 1", trials / one, ""});
    const double mpi = mpirun_seconds(plan, scratch / "mpi");
    if (mpi > 0) {
      add({"experiments", "trials/s, mpirun -np 2 --jobs 1 (with start-up)", trials / mpi, "trials/s", "--jobs 1", trials / one, ""});
    }
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);

  if (a.soak > 0) {
    const double before = resident_mb();
    for (const auto& [done, mb] : soak(loaded, a.soak)) {
      add({"memory", "resident set after " + std::to_string(done) + " episode(s) of 300 steps, one worker", mb, "MB", "", 0,
           "before the soak: " + number(before) + " MB"});
    }
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  add({"memory", "peak resident set of this process", static_cast<double>(usage.ru_maxrss) / 1024.0, "MB", "", 0, ""});

  print_table(rows);

  ordered_json out;
  out["format"] = "officebot-bench/1";
  out["machine"] = {{"hardware_threads", std::thread::hardware_concurrency()}};
  ordered_json list = ordered_json::array();
  for (const Row& r : rows) {
    ordered_json j{{"section", r.section}, {"what", r.what}, {"value", r.value}, {"unit", r.unit}};
    if (r.limit_value > 0) j["limit"] = r.limit, j["limit_value"] = r.limit_value, j["ratio"] = r.ratio();
    if (!r.note.empty()) j["note"] = r.note;
    list.push_back(j);
  }
  out["rows"] = list;
  if (!a.json.empty()) write_atomically(a.json, out.dump(2) + "\n");
  if (!a.out.empty()) {
    const fs::path dir = a.out;
    fs::create_directories(dir);
    write_atomically(dir / "bench.json", out.dump(2) + "\n");
    std::vector<double> lx, ly;
    for (std::size_t i = 0; i < ns.size(); ++i) lx.push_back(std::log10(ns[i])), ly.push_back(std::log10(us_per_step[i]));
    std::vector<double> ideal;
    for (std::size_t i = 0; i < ns.size(); ++i) ideal.push_back(ly.front() + (lx[i] - lx.front()));
    lab::charts::line_chart(dir / "network-scaling.png", "Selection cost of flat behaviour networks",
                            "log10 behaviours", "log10 us per step",
                            {{"measured", lx, ly}, {"linear in size (slope 1)", lx, ideal}}, {});
    std::printf("\nwrote %s/{bench.json,network-scaling.png}\n", dir.string().c_str());
  }
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "Measure every phase of the control step beside its bare limit (Bullet, OSMesa, OpenCV) in one run");
  cmd->add_flag("--quick", args->quick, "Fewer repetitions and shorter episodes (a smoke run)");
  cmd->add_flag("--no-throughput", args->no_throughput, "Skip the experiment throughput (--jobs 1/2, mpirun)");
  cmd->add_option("--soak", args->soak, "Also run N short episodes as one worker and report the resident set after 1, 10, 100, 1000, N")
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--json", args->json, "Also write the table as JSON to this file");
  cmd->add_option("--out", args->out, "Folder for bench.json and the network-scaling chart");
  cmd->add_option("--office", args->office, "Office YAML file")->check(CLI::ExistingFile)->default_str(asset_label("office/office.yaml"));
  cmd->add_option("--robot", args->robot, "Robot YAML file")->check(CLI::ExistingFile)->default_str(asset_label("robots/khepera2.yaml"));
  cmd->add_option("--modules", args->modules, "Module-set file")->check(CLI::ExistingFile)->default_str(asset_label("networks/paper.yaml"));
  cmd->add_option("--perception", args->perception, "Perception thresholds file")->check(CLI::ExistingFile)->default_str(asset_label("networks/perception.yaml"));
  add_gl_option(*cmd, args->gl);
  cmd->callback([args] {
    (void)gl_option(args->gl);
    run_bench(*args);
  });
}

}  // namespace officebot::app
