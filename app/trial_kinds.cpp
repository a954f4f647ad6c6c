// The trial kinds `delivery` and `tasks`: real episodes (Bullet, OSMesa, OpenCV, the behaviour
// networks) as lab trials. Parameters and metrics: docs/experiments.md §2.
#include "trial_kinds.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "episode_replay.hpp"
#include "episode_setup.hpp"
#include "episode_video.hpp"
#include "fault_params.hpp"
#include "office_param.hpp"
#include "officebot/core/rng.hpp"
#include "officebot/perception/doors.hpp"
#include "officebot/planner/library.hpp"
#include "officebot/planner/planner.hpp"
#include "officebot/planner/settings.hpp"
#include "officebot/planner/step_cap.hpp"
#include "officebot/planner/task_file.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/sim/delivery.hpp"
#include "officebot/sim/faults.hpp"
#include "officebot/sim/planned.hpp"
#include "officebot/sim/start_pose.hpp"
#include "officebot/sim/step_cap.hpp"
#include "officebot/sim/yardstick.hpp"
#include "officebot/world/oracle.hpp"

namespace officebot::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kStartMargin = 0.01;     // m of clearance around a random or jittered start
constexpr double kMaxJitterXy = 0.10;     // m
constexpr int kJitterDraws = 100;         // jitters tried before the unjittered start is kept

// --- files ------------------------------------------------------------------------------------

fs::path asset(const lab::Experiment& e, const char* key) {
  const auto it = e.assets.find(key);
  return it == e.assets.end() ? fs::path() : it->second;
}

// The four files of an episode: the experiment's office, robot and modules, a `modules` param
// overriding the last, and `perception` (default: perception.yaml beside the module-set file).
EpisodeFiles files_of(const lab::Experiment& e, const std::string& modules, const std::string& perception) {
  EpisodeFiles f;
  f.office = asset(e, "office");
  f.robot = asset(e, "robot");
  f.modules = modules.empty() ? asset(e, "modules") : e.folder / modules;
  f.perception = perception.empty() ? f.modules.parent_path() / "perception.yaml" : e.folder / perception;
  return f;
}

EpisodeFiles files_of(const lab::Experiment& e, const json& p, OfficeCatalogue& offices) {
  EpisodeFiles f = files_of(e, p.value("modules", std::string()), p.value("perception", std::string()));
  // `office: {corridor, rooms, seed}`: a generated office, made once per process (office_param.hpp).
  if (const auto spec = office_param(p)) f.office = offices.generated(*spec);
  // `activation: paper | maes` switches every module's activation form (the ablation of Eq. (1)-(2));
  // `network: {goal: 1.5, threshold: 0.5, ...}` sets every module's weights (the sensitivity study).
  if (p.contains("activation")) {
    f.network.variant = p.at("activation").get<std::string>() == "maes" ? behaviour::Variant::Maes : behaviour::Variant::Paper;
  }
  if (p.contains("network")) {
    for (const auto& k : behaviour::NetworkOverrides::keys()) {
      if (p.at("network").contains(k.name)) f.network.*k.field = p.at("network").at(k.name).get<double>();
    }
  }
  return f;
}

using FilesKey = std::array<std::string, 5>;
FilesKey key_of(const EpisodeFiles& f) {
  const auto& n = f.network;
  std::string v = !n.variant ? "" : *n.variant == behaviour::Variant::Maes ? "maes" : "paper";
  for (const auto& k : behaviour::NetworkOverrides::keys()) {
    if (n.*k.field) v += std::string(" ") + k.name + "=" + json(*(n.*k.field)).dump();
  }
  return {f.office.string(), f.robot.string(), f.modules.string(), f.perception.string(), v};
}

std::string rooms_text(const world::OfficeModel& office) {
  std::string s;
  for (const auto& r : office.rooms) s += (s.empty() ? "" : ", ") + std::to_string(r.id);
  return s;
}

std::string starts_text(const world::OfficeModel& office) {
  std::string s;
  for (const auto& st : office.starts) s += (s.empty() ? "" : ", ") + st.name;
  return s;
}

// --- per-worker resources ---------------------------------------------------------------------

// What one worker thread loads once and reuses: per set of files, the loaded episode parts, a
// camera (an OSMesa context made on this thread) and the door detector; the planner files.
class SimContext final : public lab::WorkerContext {
 public:
  struct Setup {
    Loaded loaded;
    render::OsmesaCamera camera;
    perception::DoorDetector detector;
    explicit Setup(const EpisodeFiles& f)
        : loaded(f), camera(loaded.office), detector(loaded.office, loaded.model.camera, loaded.perception_config.detector) {}
  };

  Setup& setup(const EpisodeFiles& f) {
    auto& slot = setups_[key_of(f)];
    if (!slot) slot = std::make_unique<Setup>(f);
    return *slot;
  }
  const planner::PlannerSettings& settings(const fs::path& p) {
    return get(settings_, p, [&] { return planner::PlannerSettings::load(p); });
  }
  const planner::BehaviourLibrary& library(const fs::path& p) {
    return get(libraries_, p, [&] { return planner::BehaviourLibrary::load(p); });
  }
  const planner::TaskFile& tasks(const fs::path& p) {
    return get(tasks_, p, [&] { return planner::TaskFile::load(p); });
  }
  // The path oracle of an office and robot with these doors open, built once (~0.2 s) and then
  // shared by every trial of this worker that starts with the same doors.
  const world::Oracle& oracle(const EpisodeFiles& f, const Loaded& l, const std::vector<bool>& doors) {
    auto& slot = oracles_[{f.office.string(), f.robot.string(), doors}];
    if (!slot) slot = std::make_unique<world::Oracle>(l.office, sim::oracle_config(l.model, doors));
    return *slot;
  }

 private:
  template <class T, class F>
  static const T& get(std::map<fs::path, T>& m, const fs::path& p, F load) {
    auto it = m.find(p);
    if (it == m.end()) it = m.emplace(p, load()).first;
    return it->second;
  }
  std::map<FilesKey, std::unique_ptr<Setup>> setups_;
  std::map<fs::path, planner::PlannerSettings> settings_;
  std::map<fs::path, planner::BehaviourLibrary> libraries_;
  std::map<fs::path, planner::TaskFile> tasks_;
  std::map<std::tuple<std::string, std::string, std::vector<bool>>, std::unique_ptr<world::Oracle>> oracles_;
};

// --- load-time checks -------------------------------------------------------------------------

// Offices, robots and module sets loaded while validating (each variant is checked, and a sweep
// can make many): loaded once per set of files, with a world for the free-pose checks.
class ValidationCache {
 public:
  struct Entry {
    std::unique_ptr<Loaded> loaded;
    std::unique_ptr<world::World> world;
  };
  const Entry& get(const EpisodeFiles& f) {
    std::lock_guard lock(mutex_);
    auto& e = entries_[key_of(f)];
    if (!e.loaded) {
      e.loaded = std::make_unique<Loaded>(f);
      e.world = std::make_unique<world::World>(e.loaded->office);
    }
    return e;
  }

 private:
  std::mutex mutex_;
  std::map<FilesKey, Entry> entries_;
};

// Checks of one variant's params, failing at the bad node (or, for a missing key, at the
// experiment's params block: a merged map carries no line of its own).
struct ParamCheck {
  const YamlDoc& doc;
  const YAML::Node& p;
  const lab::Experiment& e;
  std::string kind;

  [[noreturn]] void fail_at(const char* key, const std::string& message) const {
    if (p.IsMap() && p[key]) doc.fail(p[key], message);
    fail_here(message);
  }
  [[noreturn]] void fail_here(const std::string& message) const {
    const YAML::Node params = doc.root()["params"];
    doc.fail(params ? params : doc.root(), message);
  }

  // The experiment's asset `key` must be given.
  void need_asset(const char* key, const char* what) const {
    if (asset(e, key).empty()) doc.fail(doc.root(), kind + " needs '" + key + "' (" + what + ")");
  }

  // A file named by a string param, relative to the experiment file; "" when absent.
  std::string file_param(const char* key, const char* what) const {
    if (!p[key]) return "";
    const std::string s = doc.string(p, key);
    const fs::path f = e.folder / s;
    std::error_code ec;
    if (!fs::is_regular_file(f, ec)) doc.fail(p[key], std::string(what) + " '" + f.string() + "' does not exist");
    return s;
  }

  // The episode's files, loaded and checked to fit together.
  const ValidationCache::Entry& episode(ValidationCache& cache, OfficeCatalogue& offices) const {
    const auto generated = office_param(doc, p);
    if (!generated) need_asset("office", "an office file, or params: office: {corridor: L, rooms: 5, seed: 3}");
    need_asset("robot", "a robot file");
    need_asset("modules", "a module-set file, e.g. ../../assets/networks/paper.yaml");
    const std::string modules = file_param("modules", "module-set file");
    const std::string perception = file_param("perception", "perception file");
    EpisodeFiles files = files_of(e, modules, perception);
    if (generated) files.office = offices.generated(*generated);
    if (p["activation"]) {
      const std::string a = doc.string(p, "activation");
      if (a != "paper" && a != "maes") doc.fail(p["activation"], "activation: expected paper or maes, not '" + a + "'");
    }
    if (p["network"]) {
      const YAML::Node n = p["network"];
      doc.expect_map(n, {"environment", "goal", "predecessor", "successor", "conflictor", "threshold"});
      for (const auto& k : behaviour::NetworkOverrides::keys()) {
        if (n[k.name]) (void)doc.number_in(n, k.name, k.lo, k.hi);
      }
    }
    std::error_code ec;
    if (!fs::is_regular_file(files.modules, ec)) {
      const YAML::Node at = p["modules"] ? p["modules"] : doc.root()["modules"];
      doc.fail(at ? at : doc.root(), "modules: '" + files.modules.string() + "' is not a module-set file");
    }
    if (perception.empty() && !fs::is_regular_file(files.perception, ec)) {
      fail_here("no perception file: give 'perception' (default: perception.yaml beside the module set, " +
                files.perception.string() + ")");
    }
    try {
      const auto& entry = cache.get(files);
      offices.add(files.office);
      return entry;
    } catch (const SetupError& ex) {
      const YAML::Node at = p["modules"] ? p["modules"] : doc.root()["modules"];
      doc.fail(at ? at : doc.root(), ex.what());
    }
  }

  // video (bool), video_every (steps per frame).
  void video() const {
    const bool on = doc.boolean_or(p, "video", false);
    if (p["video_every"]) {
      if (!on) doc.fail(p["video_every"], "video_every is for video: true");
      const long k = doc.integer(p, "video_every");
      if (k < 1 || k > 100000) doc.fail(p["video_every"], "video_every: expected an integer in 1..100000");
    }
  }

  // replay (true or false, plain: results.json must hold a boolean, so "yes", 'true' and yes are
  // refused), replay_every (steps per record).
  void replay() const {
    bool on = false;
    if (const YAML::Node n = p["replay"]; n && !n.IsNull()) {
      static const std::vector<std::string> kTrue{"true", "True", "TRUE"}, kFalse{"false", "False", "FALSE"};
      const bool plain = n.IsScalar() && n.Tag() != "!";
      const auto is = [&](const std::vector<std::string>& words) {
        return plain && std::find(words.begin(), words.end(), n.Scalar()) != words.end();
      };
      if (!is(kTrue) && !is(kFalse)) {
        const std::string got = !n.IsScalar() ? std::string(n.IsMap() ? "a map" : "a list")
                                : plain       ? "'" + n.Scalar() + "'"
                                              : "the string \"" + n.Scalar() + "\"";
        doc.fail(n, "replay: expected true or false, got " + got);
      }
      on = is(kTrue);
    }
    if (p["replay_every"]) {
      if (!on) doc.fail(p["replay_every"], "replay_every is for replay: true");
      if (p["replay_every"].Tag() == "!") doc.fail(p["replay_every"], "replay_every: expected an integer, not a quoted string");
      const long k = doc.integer(p, "replay_every");
      if (k < 1 || k > 100000) doc.fail(p["replay_every"], "replay_every: expected an integer in 1..100000");
    }
  }

  long max_steps(long fallback) const {
    if (!p["max_steps"]) return fallback;
    const long v = doc.integer(p, "max_steps");
    if (v < 1 || v > 100000000) doc.fail(p["max_steps"], "max_steps: expected an integer in 1..100000000");
    return v;
  }

  // camera_every: a camera frame every this many steps.
  void camera_every() const {
    if (!p["camera_every"]) return;
    const long v = doc.integer(p, "camera_every");
    if (v < 1 || v > 1000) doc.fail(p["camera_every"], "camera_every: expected an integer in 1..1000");
  }

  // faults (fault_params.hpp), against the office and the start (a box must leave a fixed start free).
  void faults(const ValidationCache::Entry& entry, FaultContext context) const {
    if (!p["faults"]) return;
    const world::OfficeModel& office = entry.loaded->office;
    const YAML::Node s = p["start"];
    if (s && s.IsSequence()) {
      const auto v = doc.numbers(s, 3, "start: [x, y, heading_deg]");
      context.start = Eigen::Vector2d(v[0], v[1]);
    } else if (!s || s.Scalar() != "random") {
      if (const auto* st = office.start(s ? s.Scalar() : "corridor")) context.start = st->pose.head<2>();
    }
    context.start_clearance = entry.loaded->model.radius + kStartMargin;
    check_faults(doc, p["faults"], office, context);
  }

  // budgets: {go-to-room, find-objects}: steps before the fixed list gives up a sub-goal.
  void budgets() const {
    if (!p["budgets"]) return;
    const YAML::Node b = p["budgets"];
    doc.expect_map(b, {"go-to-room", "find-objects"});
    for (const char* key : {"go-to-room", "find-objects"}) {
      if (!b[key]) continue;
      const long v = doc.integer(b, key);
      if (v < 1 || v > 100000000) doc.fail(b[key], std::string("budgets: ") + key + ": expected an integer in 1..100000000");
    }
  }

  // start, start_area, start_jitter.
  void start(const ValidationCache::Entry& entry) const {
    const world::OfficeModel& office = entry.loaded->office;
    bool random = false;
    if (p["start"]) {
      const YAML::Node s = p["start"];
      if (s.IsScalar()) {
        random = s.Scalar() == "random";
        if (!random && office.start(s.Scalar()) == nullptr) {
          doc.fail(s, "unknown start '" + s.Scalar() + "' (expected random, [x, y, heading_deg] or a start pose of the office: " +
                          starts_text(office) + ")");
        }
      } else {
        const auto v = doc.numbers(s, 3, "start: [x, y, heading_deg]");
        if (!world::FloorArea::whole(office).contains(Eigen::Vector2d(v[0], v[1]))) {  // its floor, not its bounding box
          doc.fail(s, "start: (" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + ") lies outside the office");
        }
        sim::FreePoseOptions o;
        o.radius = entry.loaded->model.radius;
        o.margin = 0;
        if (!sim::pose_is_free(*entry.world, {v[0], v[1]}, o)) {
          doc.fail(s, "start: the robot (radius " + std::to_string(o.radius) + " m) at (" + std::to_string(v[0]) + ", " +
                          std::to_string(v[1]) + ") would overlap a wall, a door frame or an object");
        }
      }
    }
    if (p["start_area"]) {
      if (!random) doc.fail(p["start_area"], "start_area is for start: random");
      try {
        (void)sim::area_floor(office, sim::StartArea::parse(doc.string(p, "start_area")));
      } catch (const std::invalid_argument& ex) {
        doc.fail(p["start_area"], std::string(ex.what()) + " (rooms: " + rooms_text(office) + ")");
      }
    }
    if (p["start_jitter"]) {
      const YAML::Node j = p["start_jitter"];
      doc.expect_map(j, {"xy", "heading"});
      (void)doc.number_in_or(j, "xy", 0, kMaxJitterXy, 0);
      (void)doc.number_in_or(j, "heading", 0, 180, 0);
    }
  }
};

// --- trial helpers ----------------------------------------------------------------------------

robot::Pose2 named_or_given_start(const json& p, const world::OfficeModel& office) {
  const json s = p.value("start", json("corridor"));
  if (s.is_array()) return {s.at(0).get<double>(), s.at(1).get<double>(), s.at(2).get<double>() * std::numbers::pi / 180.0};
  const auto* st = office.start(s.get<std::string>());
  if (st == nullptr) throw std::invalid_argument("no start pose '" + s.get<std::string>() + "'");  // validated at load
  return {st->pose.x(), st->pose.y(), st->pose.z()};
}

// The start: named, given, or random free (stream "start"); then the jitter (stream "jitter"),
// redrawn while the jittered pose is not free.
robot::Pose2 start_pose(const json& p, const Loaded& l, const world::World& world, const Rng& trial) {
  sim::FreePoseOptions free;
  free.radius = l.model.radius;
  free.margin = kStartMargin;
  robot::Pose2 pose;
  if (p.value("start", json("corridor")) == "random") {
    Rng stream = trial.derive("start");
    pose = sim::random_free_pose(world, l.office, stream, sim::StartArea::parse(p.value("start_area", "anywhere")), free);
  } else {
    pose = named_or_given_start(p, l.office);
  }
  if (!p.contains("start_jitter")) return pose;
  const double xy = p.at("start_jitter").value("xy", 0.0);
  const double heading = p.at("start_jitter").value("heading", 0.0) * std::numbers::pi / 180.0;
  Rng stream = trial.derive("jitter");
  for (int i = 0; i < kJitterDraws; ++i) {
    const robot::Pose2 j{pose.x + stream.uniform(-xy, xy), pose.y + stream.uniform(-xy, xy),
                         pose.theta + stream.uniform(-heading, heading)};
    if (xy == 0 || sim::pose_is_free(world, {j.x, j.y}, free)) return j;
  }
  return pose;
}

// Records each step's events (sub-goal and planner records, gripper events) with its step.
class EventLog final : public sim::DeliveryObserver {
 public:
  void on_step(const sim::DeliveryRecord& r) override {
    for (const auto& e : r.events) events.emplace_back(r.step, e);
  }
  std::vector<std::pair<long, std::string>> events;
};

// Writes the episode's trace.csv straight into the run folder.
class TraceFile {
 public:
  TraceFile(const fs::path& path, bool on) : path_(path) {
    if (!on) return;
    file_.open(path, std::ios::binary | std::ios::trunc);
    if (!file_) throw std::runtime_error("cannot write " + path.string());
    trace_.emplace(file_);
  }
  void add_to(std::vector<sim::DeliveryObserver*>& observers) {
    if (trace_) observers.push_back(&*trace_);
  }
  void close(lab::TrialResult& out) {
    if (!trace_) return;
    if (!file_.flush()) throw std::runtime_error("cannot write " + path_.string());
    file_.close();
    out.artefacts.push_back(path_.filename().string());
  }

 private:
  fs::path path_;
  std::ofstream file_;
  std::optional<sim::DeliveryCsvTrace> trace_;
};

// The timeline's label of a planner or world record, for the events worth marking: user feedback
// ("feedback: task 2: wait from bob: held until step 900" -> "t2 wait") and doors
// ("world: door of room 4 closes" -> "door 4 closes"); nullopt for the rest.
std::optional<std::string> event_label(const std::string& text) {
  constexpr std::string_view kDoor = "world: door of room ";
  if (text.rfind(kDoor, 0) == 0) return "door " + text.substr(kDoor.size());
  constexpr std::string_view kFeedback = "feedback: task ";
  if (text.rfind(kFeedback, 0) != 0) return std::nullopt;
  const std::size_t colon = text.find(": ", kFeedback.size());
  if (colon == std::string::npos) return std::nullopt;  // "feedback: feedback ... ignored"
  const std::string task = text.substr(kFeedback.size(), colon - kFeedback.size());
  const std::string rest = text.substr(colon + 2);
  if (rest.rfind("wait over", 0) == 0) return "t" + task + " wait over";
  return "t" + task + " " + rest.substr(0, rest.find(' '));
}

// The timeline's label of a fault record ("fault: door 2 closes" -> "door 2 closes (fault)"), or
// nullopt for any other record.
std::optional<std::string> fault_label(const std::string& text) {
  constexpr std::string_view kFault = "fault: ";
  if (text.rfind(kFault, 0) != 0) return std::nullopt;
  const std::string t = text.substr(kFault.size());
  const auto has = [&](std::string_view part) { return t.find(part) != std::string::npos; };
  if (t.rfind("door ", 0) == 0) return t + " (fault)";
  if (t.rfind("light ", 0) == 0) return t;
  if (has("blocks the corridor")) return std::string("corridor blocked");
  if (has(" is taken out of room ")) return t.substr(0, t.find(' ')) + " removed";
  if (t.rfind("the doors of rooms", 0) == 0) return std::string("doors at random");
  if (has(" people walk") || has(" person walks")) return t.substr(0, t.find(" walk"));
  return t;
}

// A failure's reason without its numbers, for counting across trials: "object not found in room 2
// within 1500 steps (attempt 3 of 3)" -> "object not found".
std::string reason_category(const std::string& why) {
  if (why.find("object not found") != std::string::npos) return "object not found";
  if (why.find("door of room") != std::string::npos && why.find("closed") != std::string::npos) return "door closed";
  if (why.find("not reached") != std::string::npos) {
    std::string module = why.substr(0, why.find(':'));
    while (!module.empty() && (std::isdigit(static_cast<unsigned char>(module.back())) != 0 || module.back() == ' ')) module.pop_back();
    return module + " not reached";
  }
  if (why.find("no sequence for command type") != std::string::npos) return "no sequence";
  return why;
}

// "step cap in go-to-room" (the sub-goal the cap interrupted, without its room).
std::string step_cap_reason(const sim::DeliveryResult& r) {
  if (r.modules.empty()) return "step cap";
  std::string label = r.modules.back().label;
  while (!label.empty() && (std::isdigit(static_cast<unsigned char>(label.back())) != 0 || label.back() == ' ')) label.pop_back();
  return "step cap in " + label;
}

// A trial's faults: the world's (sim::Faults, applied each step), the robot model's noise and
// slip, and the camera's noise (a NoisyCamera over the worker's camera). Absent `faults`: nothing.
class TrialFaults {
 public:
  TrialFaults(const json& p, const lab::Trial& t, const Loaded& l, world::World& world, const FaultContext& context,
              long max_steps)
      : model_(l.model) {
    if (!p.contains("faults")) return;
    const json& f = p.at("faults");
    sim::FaultConfig config = fault_config(f, l.office, context);
    config.apply_to(model_);
    faults_.emplace(std::move(config), world, t.seed, max_steps);
    if (f.contains("camera_noise")) effects_ = camera_noise(f.at("camera_noise"));
    seed_ = t.seed;
  }
  /// The robot model with the faults' noise and slip (the loaded one without faults).
  [[nodiscard]] const robot::RobotModel& model() const { return model_; }
  /// The camera port to run with: `camera`, or the noisy one over it.
  robot::CameraPort& camera(robot::CameraPort& camera) {
    if (effects_.is_identity()) return camera;
    noisy_.emplace(camera, effects_, seed_);
    return *noisy_;
  }
  void configure(sim::DeliveryConfig& config) {
    if (faults_) config.faults = &*faults_;
  }
  [[nodiscard]] bool on() const { return faults_.has_value(); }
  [[nodiscard]] const sim::Faults* faults() const { return faults_ ? &*faults_ : nullptr; }

 private:
  robot::RobotModel model_;
  std::optional<sim::Faults> faults_;
  render::CameraEffects effects_;
  std::optional<NoisyCamera> noisy_;
  std::uint64_t seed_ = 0;
};

// Behaviours + links the networks stepped, per step, rounded (results.json stays short).
double work_per_step(const sim::DeliveryResult& r) {
  if (r.steps <= 0) return 0;
  return std::round(static_cast<double>(r.selection_work) / static_cast<double>(r.steps) * 100.0) / 100.0;
}

// With `video: true`: video.mp4 in the run folder (docs/episode.md, "The video"). Its name depends
// only on the params, so the artefact list in results.json stays a function of the trial.
class VideoFile {
 public:
  static constexpr const char* kName = "video.mp4";
  VideoFile(const json& p, const lab::Trial& t, const world::World& world, const robot::RobotModel& model,
            const std::string& title) {
    if (!p.value("video", false)) return;
    VideoOptions o;
    o.every = p.value("video_every", o.every);
    o.title = title;
    video_.emplace(world, model, t.run_dir / kName, o);
  }
  void add_to(std::vector<sim::DeliveryObserver*>& observers) {
    if (video_) observers.push_back(&*video_);
  }
  void close(lab::TrialResult& out) {
    if (!video_) return;
    video_->finish();
    out.artefacts.push_back(kName);
  }

 private:
  std::optional<EpisodeVideo> video_;
};

// With `replay: true`: replay.html in the run folder (docs/episode.md, "The replay"), a record
// every `replay_every` steps at the trial's camera rate.
class ReplayFile {
 public:
  static constexpr const char* kName = "replay.html";
  ReplayFile(const json& p, const lab::Trial& t, const world::World& world, const std::string& title) : path_(t.run_dir / kName) {
    if (!p.value("replay", false)) return;
    ReplayOptions o;
    o.every = p.value("replay_every", o.every);
    o.camera_every = p.value("camera_every", 1);
    o.title = title;
    replay_.emplace(world, o);
  }
  void add_to(std::vector<sim::DeliveryObserver*>& observers) {
    if (replay_) observers.push_back(&*replay_);
  }
  void close(lab::TrialResult& out) {
    if (!replay_) return;
    (void)replay_->write(path_);
    out.artefacts.push_back(kName);
  }

 private:
  fs::path path_;
  std::optional<EpisodeReplay> replay_;
};

// The path oracle's yardstick beside what the robot drove (docs/experiments.md, "The path
// oracle"): null where the oracle found no path (a door closed at the start).
void oracle_metrics(const sim::DeliveryYardstick& y, const sim::DeliveryResult& r, json& m) {
  const auto number = [&](double v) { return y.reachable && std::isfinite(v) ? json(v) : json(nullptr); };
  m["oracle_reachable"] = y.reachable;
  m["oracle_length_m"] = number(y.length_m);
  m["oracle_steps"] = number(y.steps);
  m["path_ratio"] = number(sim::ratio(r.path_length, y.length_m));
  m["steps_ratio"] = number(sim::ratio(static_cast<double>(r.steps), y.steps));
}

std::string module_of(const std::string& label) { return label.substr(0, label.find(' ')); }

// module_sequence [[step, label], ...] and the timeline's segments [[start, end, lane, label], ...]:
// each sub-goal lasts until the next one starts (the last until the episode's end).
void module_metrics(const sim::DeliveryResult& r, json& m, json& segments) {
  json seq = json::array();
  for (std::size_t i = 0; i < r.modules.size(); ++i) {
    const auto& s = r.modules[i];
    seq.push_back({s.step, s.label});
    const long end = i + 1 < r.modules.size() ? r.modules[i + 1].step : r.steps;
    const std::string lane = module_of(s.label);
    segments.push_back({s.step, end, lane, s.label.size() > lane.size() ? s.label.substr(lane.size() + 1) : ""});
  }
  m["module_sequence"] = seq;
}

void write_path(const lab::Trial& t, const sim::DeliveryResult& r, const world::OfficeModel& office,
                OfficeCatalogue& offices, lab::TrialResult& out) {
  RunPath path;
  path.office = office.name;
  path.office_sha256 = offices.sha256(office.source);
  path.points = r.path;
  path.module = r.path_module;
  for (const auto& s : r.modules) {
    path.labels.push_back(s.label);
    path.starts.push_back(s.step);
  }
  std::ofstream f(t.run_dir / "path.json", std::ios::binary | std::ios::trunc);
  f << path.to_json().dump() << "\n";
  if (!f.flush()) throw std::runtime_error("cannot write " + (t.run_dir / "path.json").string());
  out.artefacts.push_back("path.json");
}

json pose_json(const robot::Pose2& p) { return {p.x, p.y, p.theta}; }

// --- delivery ---------------------------------------------------------------------------------

class DeliveryKind final : public lab::TrialKind {
 public:
  explicit DeliveryKind(std::shared_ptr<OfficeCatalogue> offices) : offices_(std::move(offices)) {}

  std::string_view name() const override { return "delivery"; }
  std::string_view description() const override {
    return "one delivery (fetch in room `from`, deliver to room `to`) with the behaviour networks in the simulator";
  }

  void validate(const YamlDoc& doc, const YAML::Node& p, const lab::Experiment& e) const override {
    doc.expect_map(p, {"from", "to", "start", "start_area", "start_jitter", "max_steps", "trace", "video", "video_every",
                       "replay", "replay_every", "camera_every", "modules", "perception", "activation", "network", "faults", "budgets", "office"});
    const ParamCheck c{doc, p, e, "delivery"};
    const auto& entry = c.episode(cache_, *offices_);
    const world::OfficeModel& office = entry.loaded->office;
    int from = 0, to = 0;
    for (const char* key : {"from", "to"}) {
      if (!p[key]) c.fail_here(std::string("delivery needs '") + key + "' (a room id or random)");
      const YAML::Node n = p[key];
      if (n.IsScalar() && n.Scalar() == "random") continue;
      const double v = doc.as_number(n, std::string(key) + " (a room id or random)");
      if (v != std::floor(v) || office.room_index(static_cast<int>(v)) < 0) {
        doc.fail(n, std::string(key) + ": no room " + n.Scalar() + " in " + office.name + " (rooms: " + rooms_text(office) +
                        ", or random)");
      }
      const int room = static_cast<int>(v);
      if (key[0] == 'f' && sim::object_of_room(office, room) < 0) doc.fail(n, "from: room " + n.Scalar() + " has no object to fetch");
      if (key[0] == 't' && sim::place_of_room(office, room) < 0) doc.fail(n, "to: room " + n.Scalar() + " has no place to deliver to");
      (key[0] == 'f' ? from : to) = room;
    }
    if (from != 0 && from == to) doc.fail(p["to"], "to: the destination must differ from the departure room");
    if (from == 0 && random_from(office, to).empty()) c.fail_at("from", "no room other than 'to' has an object to fetch");
    if (from != 0 && to == 0 && to_candidates(office, from).empty()) {
      c.fail_at("to", "no room other than 'from' has a place to deliver to");
    }
    c.start(entry);
    (void)c.max_steps(12000);
    c.camera_every();
    (void)doc.boolean_or(p, "trace", false);
    c.video();
    c.replay();
    c.budgets();
    FaultContext context;
    context.from = from;
    context.to = to;
    c.faults(entry, context);
  }

  std::unique_ptr<lab::WorkerContext> make_worker_context(const lab::Experiment&) const override {
    return std::make_unique<SimContext>();
  }

  lab::TrialResult run(const lab::Trial& t, lab::WorkerContext* context) const override {
    auto& ctx = dynamic_cast<SimContext&>(*context);
    const json& p = t.params;
    const EpisodeFiles files = files_of(t.experiment, p, *offices_);
    SimContext::Setup& s = ctx.setup(files);
    Loaded& l = s.loaded;
    const Rng rng(t.seed);

    // The rooms: given, or drawn (stream "rooms") among those with an object / a place.
    int from = p.at("from").is_number() ? p.at("from").get<int>() : 0;
    int to = p.at("to").is_number() ? p.at("to").get<int>() : 0;
    Rng rooms = rng.derive("rooms");
    if (from == 0) from = pick(random_from(l.office, to), rooms);
    if (to == 0) to = pick(to_candidates(l.office, from), rooms);

    // No max_steps: the cap follows from the office's size (sim/step_cap.hpp, docs/episode.md).
    const long max_steps =
        p.contains("max_steps") ? p.at("max_steps").get<long>() : sim::delivery_step_cap(l.office, l.model, world::PhysicsConfig{}.step);
    world::World world(l.office);
    FaultContext fault_context;
    fault_context.from = from;
    fault_context.to = to;
    // The faults first: a box in the corridor is in place when the start pose is checked.
    TrialFaults faults(p, t, l, world, fault_context, max_steps);
    const robot::Pose2 start = start_pose(p, l, world, rng);
    robot::Robot robot(faults.model(), world, start);
    perception::Perceiver& perceiver = l.fresh_perceiver();
    behaviour::ModuleSet modules = l.modules;  // this trial's own network states
    sim::SubGoalBudgets budgets;
    if (p.contains("budgets")) {
      budgets.go_to_room = p.at("budgets").value("go-to-room", 0L);
      budgets.find_objects = p.at("budgets").value("find-objects", 0L);
    }
    sim::FixedSubGoals goals = sim::FixedSubGoals::delivery(from, to, budgets);
    sim::DeliveryConfig config;
    config.max_steps = max_steps;
    config.seed = t.seed;
    config.camera_every = p.value("camera_every", 1);
    faults.configure(config);

    // The yardstick, from the doors as they stand at the start.
    std::vector<bool> doors;
    for (std::size_t d = 0; d < l.office.doors.size(); ++d) doors.push_back(world.door_open(static_cast<int>(d)));
    const sim::DeliveryYardstick yardstick = sim::delivery_yardstick(
        ctx.oracle(files, l, doors), l.office, {start.x, start.y}, from, to, sim::cruise_speed(l.modules, l.model),
        world.config().step);

    lab::TrialResult out;
    TraceFile trace(t.run_dir / "trace.csv", p.value("trace", false));
    const std::string title =
        "delivery " + std::to_string(from) + " -> " + std::to_string(to) + ", seed " + std::to_string(t.seed);
    VideoFile video(p, t, world, l.model, title);
    ReplayFile replay(p, t, world, title);
    EventLog log;
    std::vector<sim::DeliveryObserver*> observers{&log};
    trace.add_to(observers);
    video.add_to(observers);
    replay.add_to(observers);
    const sim::DeliveryResult r = sim::run_delivery(
        {world, robot, faults.camera(s.camera), s.detector, perceiver, modules, *l.primitives, goals}, {from, to}, config,
        observers);
    trace.close(out);
    video.close(out);
    replay.close(out);

    json& m = out.metrics;
    m["steps"] = r.steps;
    m["max_steps"] = config.max_steps;
    m["success"] = r.success;
    m["finished"] = r.finished;
    m["outcome"] = r.outcome;
    m["from"] = from;
    m["to"] = to;
    m["start"] = pose_json(start);
    m["start_room"] = l.office.room_at({start.x, start.y});
    m["path_length"] = r.path_length;
    oracle_metrics(yardstick, r, m);
    m["selection_work"] = work_per_step(r);
    m["object_distance"] = r.object_distance;
    json segments = json::array();
    module_metrics(r, m, segments);
    // Events: what the segments do not show (gripper, doors found closed, faults, giving up).
    json events = json::array();
    long fault_events = 0;
    for (const auto& [step, text] : log.events) {
      if (text.rfind("activate ", 0) == 0 || text.rfind("achieved ", 0) == 0) continue;
      if (auto label = fault_label(text)) {
        ++fault_events;
        events.push_back({step, *label});
        continue;
      }
      if (text.rfind("gave up: ", 0) == 0) {
        events.push_back({step, "gave up"});
        continue;
      }
      events.push_back({step, text.rfind("gripped ", 0) == 0 ? std::string("gripped") : text});
    }
    m["timeline"] = {{"segments", segments}, {"events", events}};
    // With faults (only then, so that results without them stay as they were): the outcome as
    // done / timed out / failed, its reason without numbers, and the episode's sentence.
    if (faults.on()) {
      m["status"] = r.success ? "done" : !r.finished ? "timed out" : "failed";
      m["failed_reason"] = r.success             ? std::string("none")
                           : !r.failure.empty() ? reason_category(r.failure)
                           : !r.finished        ? step_cap_reason(r)
                           : world.object_carried(r.object) ? std::string("object still held")
                                                            : std::string("released off the place");
      m["summary"] = r.outcome;
      m["fault_events"] = fault_events;
    }
    write_path(t, r, l.office, *offices_, out);
    return out;
  }

 private:
  // Departures a random `from` is drawn among: rooms with an object, other than `to` (0: none
  // fixed), from which some other room has a place to deliver to.
  static std::vector<int> random_from(const world::OfficeModel& office, int to) {
    std::vector<int> out;
    for (const auto& r : office.rooms) {
      if (r.id == to || sim::object_of_room(office, r.id) < 0) continue;
      if (to != 0 || !to_candidates(office, r.id).empty()) out.push_back(r.id);
    }
    return out;
  }
  static std::vector<int> to_candidates(const world::OfficeModel& office, int not_room) {
    std::vector<int> out;
    for (const auto& r : office.rooms) {
      if (r.id != not_room && sim::place_of_room(office, r.id) >= 0) out.push_back(r.id);
    }
    return out;
  }
  static int pick(const std::vector<int>& rooms, Rng& rng) {
    const auto k = static_cast<std::size_t>(rng.uniform() * static_cast<double>(rooms.size()));
    return rooms.at(std::min(k, rooms.size() - 1));
  }

  std::shared_ptr<OfficeCatalogue> offices_;
  mutable ValidationCache cache_;
};

// --- tasks ------------------------------------------------------------------------------------

class TasksKind final : public lab::TrialKind {
 public:
  explicit TasksKind(std::shared_ptr<OfficeCatalogue> offices) : offices_(std::move(offices)) {}

  std::string_view name() const override { return "tasks"; }
  std::string_view description() const override {
    return "a task file in one simulated episode, sequenced by the deliberative planner (Table 1)";
  }

  void validate(const YamlDoc& doc, const YAML::Node& p, const lab::Experiment& e) const override {
    doc.expect_map(p, {"tasks", "adjustment", "switch_slack_steps", "deadline_unit_steps", "start", "start_area",
                       "start_jitter", "max_steps", "trace", "video", "video_every", "replay", "replay_every", "camera_every",
                       "modules", "perception",
                       "activation", "network", "faults", "office"});
    const ParamCheck c{doc, p, e, "tasks"};
    c.need_asset("planner", "a planner settings file");
    c.need_asset("library", "a behaviour library file");
    (void)planner::PlannerSettings::load(asset(e, "planner"));
    (void)planner::BehaviourLibrary::load(asset(e, "library"));
    const auto& entry = c.episode(cache_, *offices_);
    const world::OfficeModel& office = entry.loaded->office;
    if (!p["tasks"]) c.fail_here("tasks needs 'tasks' (a task file, format officebot-tasks/1)");
    const std::string file = c.file_param("tasks", "task file");
    const planner::TaskFile tasks = planner::TaskFile::load(e.folder / file);
    for (const auto& t : tasks.tasks) {
      for (int room : {t.departure, t.destination}) {
        if (office.room_index(room) < 0) {
          doc.fail(p["tasks"], "task " + std::to_string(t.id) + " of " + file + " names room " + std::to_string(room) +
                                   ", which " + office.name + " lacks (rooms: " + rooms_text(office) + ")");
        }
      }
    }
    (void)doc.boolean_or(p, "adjustment", true);
    (void)doc.number_in_or(p, "switch_slack_steps", 0, 1e9, 0);
    (void)doc.number_in_or(p, "deadline_unit_steps", 1, 1e9, 1);
    c.start(entry);
    (void)c.max_steps(30000);
    c.camera_every();
    (void)doc.boolean_or(p, "trace", false);
    c.video();
    c.replay();
    FaultContext fault_context;
    fault_context.delivery = false;
    fault_context.first_departure = tasks.tasks.empty() ? 0 : tasks.tasks.front().departure;
    c.faults(entry, fault_context);
  }

  std::unique_ptr<lab::WorkerContext> make_worker_context(const lab::Experiment&) const override {
    return std::make_unique<SimContext>();
  }

  lab::TrialResult run(const lab::Trial& t, lab::WorkerContext* context) const override {
    auto& ctx = dynamic_cast<SimContext&>(*context);
    const json& p = t.params;
    SimContext::Setup& s = ctx.setup(files_of(t.experiment, p, *offices_));
    Loaded& l = s.loaded;
    const Rng rng(t.seed);

    planner::PlannerSettings settings = ctx.settings(asset(t.experiment, "planner"));
    if (p.contains("adjustment")) settings.adjustment = p.at("adjustment").get<bool>();
    if (p.contains("switch_slack_steps")) settings.switch_slack_steps = p.at("switch_slack_steps").get<long>();
    if (p.contains("deadline_unit_steps")) settings.deadline_unit_steps = p.at("deadline_unit_steps").get<long>();
    const planner::TaskFile& tasks = ctx.tasks(t.experiment.folder / p.at("tasks").get<std::string>());
    std::vector<int> rooms;
    for (const auto& r : l.office.rooms) rooms.push_back(r.id);
    planner::Planner plan(settings, ctx.library(asset(t.experiment, "library")), rooms);

    // No max_steps: the planner's sub-goal budgets summed over the tasks (planner/step_cap.hpp).
    const long max_steps = p.contains("max_steps") ? p.at("max_steps").get<long>()
                                                   : planner::task_file_step_cap(tasks, ctx.library(asset(t.experiment, "library")), settings);
    world::World world(l.office);
    FaultContext fault_context;
    fault_context.delivery = false;
    fault_context.first_departure = tasks.tasks.empty() ? 0 : tasks.tasks.front().departure;
    TrialFaults faults(p, t, l, world, fault_context, max_steps);
    const robot::Pose2 start = start_pose(p, l, world, rng);
    robot::Robot robot(faults.model(), world, start);
    perception::Perceiver& perceiver = l.fresh_perceiver();
    behaviour::ModuleSet modules = l.modules;
    sim::PlannerSubGoals goals(plan, tasks, world, robot);
    // A removed object stays removed: the planner's parcels are never put out there.
    if (faults.faults() != nullptr && faults.faults()->config().object_removed_room != 0) {
      goals.withhold_parcels(faults.faults()->config().object_removed_room);
    }
    sim::DeliveryConfig config;
    config.max_steps = max_steps;
    config.seed = t.seed;
    config.camera_every = p.value("camera_every", 1);
    faults.configure(config);

    lab::TrialResult out;
    const bool traced = p.value("trace", false);
    TraceFile trace(t.run_dir / "trace.csv", traced);
    const std::string title =
        tasks.name + (settings.adjustment ? ", adjustment on" : ", adjustment off") + ", seed " + std::to_string(t.seed);
    VideoFile video(p, t, world, l.model, title);
    ReplayFile replay(p, t, world, title);
    EventLog log;
    std::vector<sim::DeliveryObserver*> observers{&log};
    trace.add_to(observers);
    video.add_to(observers);
    replay.add_to(observers);
    const sim::TasksResult r = sim::run_tasks(
        {world, robot, faults.camera(s.camera), s.detector, perceiver, modules, *l.primitives, goals}, goals, config, observers);
    trace.close(out);
    video.close(out);
    replay.close(out);
    if (traced) {
      std::ofstream f(t.run_dir / "planner.log", std::ios::binary | std::ios::trunc);
      for (const auto& line : goals.log()) f << line << "\n";
      if (!f.flush()) throw std::runtime_error("cannot write " + (t.run_dir / "planner.log").string());
      out.artefacts.push_back("planner.log");
    }

    json& m = out.metrics;
    const sim::DeliveryResult& ep = r.episode;
    m["steps"] = ep.steps;
    m["max_steps"] = config.max_steps;
    m["adjustment"] = settings.adjustment;
    m["success"] = ep.success;
    m["finished"] = ep.finished;
    m["outcome"] = ep.success ? "done" : !ep.finished ? "timed out" : "failed";
    m["summary"] = ep.outcome;
    m["done"] = r.done;
    m["failed"] = r.failed;
    m["refused"] = r.refused;
    m["pending"] = r.pending;
    json per_task = json::array();
    json events = json::array();
    std::vector<std::pair<long, planner::TaskId>> finished_order;
    for (const auto& o : r.tasks) {
      per_task.push_back({{"task", o.task}, {"from", o.from}, {"to", o.to}, {"state", sim::to_string(o.state)}, {"reason", o.reason},
                          {"started", o.started}, {"finished", o.finished}});
      if (o.state == sim::TaskOutcome::State::Done) finished_order.emplace_back(o.finished, o.task);
    }
    m["tasks"] = per_task;
    std::stable_sort(finished_order.begin(), finished_order.end());
    std::string order;
    for (const auto& [step, id] : finished_order) order += (order.empty() ? "" : " ") + std::to_string(id);
    m["order"] = order;
    m["start"] = pose_json(start);
    m["start_room"] = l.office.room_at({start.x, start.y});
    m["path_length"] = ep.path_length;
    m["selection_work"] = work_per_step(ep);
    json segments = json::array();
    module_metrics(ep, m, segments);
    // Events: the planner's switches and exceptions, user feedback, doors opening and closing,
    // and each task's end.
    long switches = 0, exceptions = 0, feedback = 0, fault_events = 0;
    for (const auto& [step, text] : log.events) {
      if (text.rfind("switch: ", 0) == 0) ++switches, events.push_back({step, "switch"});
      if (text.rfind("exception: ", 0) == 0) ++exceptions, events.push_back({step, "exception"});
      if (auto label = event_label(text)) {
        feedback += text.rfind("feedback: ", 0) == 0 ? 1 : 0;
        events.push_back({step, *label});
      }
      if (auto label = fault_label(text)) ++fault_events, events.push_back({step, *label});
    }
    for (const auto& o : r.tasks) {
      if (o.finished > 0) events.push_back({o.finished, "t" + std::to_string(o.task) + " " + std::string(sim::to_string(o.state))});
    }
    m["switches"] = switches;
    m["exceptions"] = exceptions;
    m["feedback"] = feedback;
    // With faults: the outcome's reason without numbers (the first failed or refused task's, else
    // the cap's), beside `outcome`.
    if (faults.on()) {
      std::string reason = ep.success ? "none" : "";
      for (const auto& o : r.tasks) {
        if (reason.empty() && (o.state == sim::TaskOutcome::State::Failed || o.state == sim::TaskOutcome::State::Refused)) reason = reason_category(o.reason);
      }
      if (reason.empty()) reason = !ep.finished ? step_cap_reason(ep) : "unfinished tasks";
      m["status"] = m["outcome"];
      m["failed_reason"] = reason;
      m["fault_events"] = fault_events;
    }
    m["timeline"] = {{"segments", segments}, {"events", events}};
    write_path(t, ep, l.office, *offices_, out);
    return out;
  }

 private:
  std::shared_ptr<OfficeCatalogue> offices_;
  mutable ValidationCache cache_;
};

}  // namespace

void register_trial_kinds(lab::Registry& registry, std::shared_ptr<OfficeCatalogue> offices) {
  registry.add_kind(std::make_unique<DeliveryKind>(offices));
  registry.add_kind(std::make_unique<TasksKind>(std::move(offices)));
}

}  // namespace officebot::app
