// The trial kinds' shared parts (kind_support.hpp).
#include "kind_support.hpp"

#include <cctype>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "officebot/lab/run_path.hpp"

namespace officebot::trials::detail {

fs::path asset(const lab::Experiment& e, const char* key) {
  const auto it = e.assets.find(key);
  return it == e.assets.end() ? fs::path() : it->second;
}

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

namespace {

// A named or given start pose (validated at load).
robot::Pose2 named_or_given_start(const json& p, const world::OfficeModel& office) {
  const json s = p.value("start", json("corridor"));
  if (s.is_array()) return {s.at(0).get<double>(), s.at(1).get<double>(), s.at(2).get<double>() * std::numbers::pi / 180.0};
  const auto* st = office.start(s.get<std::string>());
  if (st == nullptr) throw std::invalid_argument("no start pose '" + s.get<std::string>() + "'");  // validated at load
  return {st->pose.x(), st->pose.y(), st->pose.z()};
}

}  // namespace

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

std::string step_cap_reason(const sim::DeliveryResult& r) {
  if (r.modules.empty()) return "step cap";
  std::string label = r.modules.back().label;
  while (!label.empty() && (std::isdigit(static_cast<unsigned char>(label.back())) != 0 || label.back() == ' ')) label.pop_back();
  return "step cap in " + label;
}

double work_per_step(const sim::DeliveryResult& r) {
  if (r.steps <= 0) return 0;
  return std::round(static_cast<double>(r.selection_work) / static_cast<double>(r.steps) * 100.0) / 100.0;
}

void oracle_metrics(const sim::DeliveryYardstick& y, const sim::DeliveryResult& r, json& m) {
  const auto number = [&](double v) { return y.reachable && std::isfinite(v) ? json(v) : json(nullptr); };
  m["oracle_reachable"] = y.reachable;
  m["oracle_length_m"] = number(y.length_m);
  m["oracle_steps"] = number(y.steps);
  m["path_ratio"] = number(sim::ratio(r.path_length, y.length_m));
  m["steps_ratio"] = number(sim::ratio(static_cast<double>(r.steps), y.steps));
}

namespace {

// "go-to-room 2" -> "go-to-room".
std::string module_of(const std::string& label) { return label.substr(0, label.find(' ')); }

}  // namespace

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
  lab::RunPath path;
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

CameraLight camera_light(const json& p) {
  return {p.value("lighting", std::string()), p.value("background", std::string())};
}

sim::DeliveryConfig episode_config(const json& p, const lab::Trial& t, long max_steps, TrialFaults& faults) {
  sim::DeliveryConfig config;
  config.max_steps = max_steps;
  config.seed = t.seed;
  config.camera_every = p.value("camera_every", 1);
  faults.configure(config);
  return config;
}

}  // namespace officebot::trials::detail
