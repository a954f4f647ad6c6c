#pragma once
// What the trial kinds `delivery` and `tasks` share (private to engine/trials): the episode's
// files from the params, the per-worker resources, the load-time checks of the params, the start
// pose, the trial's faults, its artefact files (trace, video, replay, path) and the metrics both
// kinds write. Parameters and metrics: docs/experiments.md §2.
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "officebot/core/rng.hpp"
#include "officebot/core/yaml.hpp"
#include "officebot/lab/kind.hpp"
#include "officebot/perception/doors.hpp"
#include "officebot/planner/library.hpp"
#include "officebot/planner/settings.hpp"
#include "officebot/planner/task_file.hpp"
#include "officebot/sim/delivery.hpp"
#include "officebot/sim/faults.hpp"
#include "officebot/sim/start_pose.hpp"
#include "officebot/sim/yardstick.hpp"
#include "officebot/trials/episode_setup.hpp"
#include "officebot/trials/fault_params.hpp"
#include "officebot/trials/media.hpp"
#include "officebot/trials/office_param.hpp"
#include "officebot/trials/offices.hpp"
#include "officebot/world/oracle.hpp"

namespace officebot::trials::detail {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kStartMargin = 0.01;     // m of clearance around a random or jittered start
constexpr double kMaxJitterXy = 0.10;     // m
constexpr int kJitterDraws = 100;         // jitters tried before the unjittered start is kept

// --- files ------------------------------------------------------------------------------------

fs::path asset(const lab::Experiment& e, const char* key);

// The four files of an episode: the experiment's office, robot and modules, a `modules` param
// overriding the last, and `perception` (default: perception.yaml beside the module-set file).
EpisodeFiles files_of(const lab::Experiment& e, const std::string& modules, const std::string& perception);

EpisodeFiles files_of(const lab::Experiment& e, const json& p, OfficeCatalogue& offices);

using FilesKey = std::array<std::string, 5>;
FilesKey key_of(const EpisodeFiles& f);

std::string rooms_text(const world::OfficeModel& office);

std::string starts_text(const world::OfficeModel& office);

// --- per-worker resources ---------------------------------------------------------------------

// What one worker thread loads once and reuses: per set of files, the loaded episode parts, a
// camera (the media's, made on this thread: an OSMesa context) and the door detector; the
// planner files.
class SimContext final : public lab::WorkerContext {
 public:
  struct Setup {
    Loaded loaded;
    std::unique_ptr<robot::CameraPort> camera;
    perception::DoorDetector detector;
    Setup(const EpisodeFiles& f, const CameraLight& light, const Media& media)
        : loaded(f), camera(media.camera(loaded.office, light)),
          detector(loaded.office, loaded.model, loaded.perception_config.detector) {}
  };

  explicit SimContext(const Media& media) : media_(media) {}

  Setup& setup(const EpisodeFiles& f, const CameraLight& light) {
    auto& slot = setups_[{key_of(f), light}];
    if (!slot) slot = std::make_unique<Setup>(f, light, media_);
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
  const Media& media_;
  std::map<std::pair<FilesKey, CameraLight>, std::unique_ptr<Setup>> setups_;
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
  const Media& media;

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

  // lighting (a preset) and background (black, white, default or R,G,B): the camera's light.
  void light() const {
    CameraLight l;
    if (p["lighting"]) l.preset = doc.string(p, "lighting");
    if (p["background"]) l.background = doc.string(p, "background");
    try {
      media.check_light({l.preset, ""});
    } catch (const std::invalid_argument& ex) {
      doc.fail(p["lighting"], std::string("lighting: ") + ex.what());
    }
    try {
      media.check_light({"", l.background});
    } catch (const std::invalid_argument& ex) {
      doc.fail(p["background"], std::string("background: ") + ex.what());
    }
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
    check_faults(doc, p["faults"], office, context, media);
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

// The start: named, given, or random free (stream "start"); then the jitter (stream "jitter"),
// redrawn while the jittered pose is not free.
robot::Pose2 start_pose(const json& p, const Loaded& l, const world::World& world, const Rng& trial);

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
std::optional<std::string> event_label(const std::string& text);

// The timeline's label of a fault record ("fault: door 2 closes" -> "door 2 closes (fault)"), or
// nullopt for any other record.
std::optional<std::string> fault_label(const std::string& text);

// A failure's reason without its numbers, for counting across trials: "object not found in room 2
// within 1500 steps (attempt 3 of 3)" -> "object not found".
std::string reason_category(const std::string& why);

// "step cap in go-to-room" (the sub-goal the cap interrupted, without its room).
std::string step_cap_reason(const sim::DeliveryResult& r);

// A trial's faults: the world's (sim::Faults, applied each step), the robot model's noise and
// slip, and the camera's noise (the media's noisy camera over the worker's camera). Absent
// `faults`: nothing.
class TrialFaults {
 public:
  TrialFaults(const json& p, const lab::Trial& t, const Loaded& l, world::World& world, const FaultContext& context,
              long max_steps, const Media& media)
      : model_(l.model), media_(media) {
    if (!p.contains("faults")) return;
    const json& f = p.at("faults");
    sim::FaultConfig config = fault_config(f, l.office, context, &media);
    config.apply_to(model_);
    faults_.emplace(std::move(config), world, t.seed, max_steps);
    if (f.contains("camera_noise")) camera_noise_ = f.at("camera_noise");
    seed_ = t.seed;
  }
  /// The robot model with the faults' noise and slip (the loaded one without faults).
  [[nodiscard]] const robot::RobotModel& model() const { return model_; }
  /// The camera port to run with: `camera`, or the noisy one over it.
  robot::CameraPort& camera(robot::CameraPort& camera) {
    if (camera_noise_.is_null()) return camera;
    noisy_ = media_.noisy_camera(camera, camera_noise_, seed_);
    return noisy_ ? *noisy_ : camera;
  }
  void configure(sim::DeliveryConfig& config) {
    if (faults_) config.faults = &*faults_;
  }
  [[nodiscard]] bool on() const { return faults_.has_value(); }
  [[nodiscard]] const sim::Faults* faults() const { return faults_ ? &*faults_ : nullptr; }

 private:
  robot::RobotModel model_;
  const Media& media_;
  std::optional<sim::Faults> faults_;
  json camera_noise_;
  std::unique_ptr<robot::CameraPort> noisy_;
  std::uint64_t seed_ = 0;
};

// Behaviours + links the networks stepped, per step, rounded (results.json stays short).
double work_per_step(const sim::DeliveryResult& r);

// With `video: true`: video.mp4 in the run folder (docs/episode.md, "The video"). Its name depends
// only on the params, so the artefact list in results.json stays a function of the trial.
class VideoFile {
 public:
  static constexpr const char* kName = "video.mp4";
  VideoFile(const json& p, const lab::Trial& t, const world::World& world, const robot::RobotModel& model,
            const std::string& title, const Media& media) {
    if (!p.value("video", false)) return;
    VideoRequest r;
    r.file = t.run_dir / kName;
    r.every = p.value("video_every", r.every);
    r.title = title;
    video_ = media.video(world, model, r);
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
  std::unique_ptr<Recorder> video_;
};

// With `replay: true`: replay.html in the run folder (docs/episode.md, "The replay"), a record
// every `replay_every` steps at the trial's camera rate.
class ReplayFile {
 public:
  static constexpr const char* kName = "replay.html";
  ReplayFile(const json& p, const lab::Trial& t, const world::World& world, const std::string& title, const Media& media) {
    if (!p.value("replay", false)) return;
    ReplayRequest r;
    r.file = t.run_dir / kName;
    r.every = p.value("replay_every", r.every);
    r.camera_every = p.value("camera_every", 1);
    r.title = title;
    replay_ = media.replay(world, r);
  }
  void add_to(std::vector<sim::DeliveryObserver*>& observers) {
    if (replay_) observers.push_back(&*replay_);
  }
  void close(lab::TrialResult& out) {
    if (!replay_) return;
    replay_->finish();
    out.artefacts.push_back(kName);
  }

 private:
  std::unique_ptr<Recorder> replay_;
};

// The observers of a trial: its event log, and the files params ask for (trace.csv, video.mp4,
// replay.html), in that order.
class TrialRecorders {
 public:
  TrialRecorders(const json& p, const lab::Trial& t, const world::World& world, const robot::RobotModel& model,
                 const std::string& title, const Media& media)
      : trace_(t.run_dir / "trace.csv", p.value("trace", false)), video_(p, t, world, model, title, media),
        replay_(p, t, world, title, media) {}
  [[nodiscard]] std::vector<sim::DeliveryObserver*> observers() {
    std::vector<sim::DeliveryObserver*> o{&log};
    trace_.add_to(o);
    video_.add_to(o);
    replay_.add_to(o);
    return o;
  }
  /// Completes the files and lists them in `out`.
  void close(lab::TrialResult& out) {
    trace_.close(out);
    video_.close(out);
    replay_.close(out);
  }
  EventLog log;

 private:
  TraceFile trace_;
  VideoFile video_;
  ReplayFile replay_;
};

// The camera's light from params (lighting, background; absent: the office's).
CameraLight camera_light(const json& p);

// The episode's settings from params: the cap, the seed, the camera rate and the faults.
sim::DeliveryConfig episode_config(const json& p, const lab::Trial& t, long max_steps, TrialFaults& faults);

// The path oracle's yardstick beside what the robot drove (docs/experiments.md, "The path
// oracle"): null where the oracle found no path (a door closed at the start).
void oracle_metrics(const sim::DeliveryYardstick& y, const sim::DeliveryResult& r, json& m);

// module_sequence [[step, label], ...] and the timeline's segments [[start, end, lane, label], ...]:
// each sub-goal lasts until the next one starts (the last until the episode's end).
void module_metrics(const sim::DeliveryResult& r, json& m, json& segments);

void write_path(const lab::Trial& t, const sim::DeliveryResult& r, const world::OfficeModel& office,
                OfficeCatalogue& offices, lab::TrialResult& out);

json pose_json(const robot::Pose2& p);

/// The kinds (delivery_kind.cpp, tasks_kind.cpp).
[[nodiscard]] std::unique_ptr<lab::TrialKind> make_delivery_kind(std::shared_ptr<OfficeCatalogue> offices,
                                                                std::shared_ptr<const Media> media);
[[nodiscard]] std::unique_ptr<lab::TrialKind> make_tasks_kind(std::shared_ptr<OfficeCatalogue> offices,
                                                             std::shared_ptr<const Media> media);

}  // namespace officebot::trials::detail
