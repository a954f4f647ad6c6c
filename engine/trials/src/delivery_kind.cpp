// The trial kind `delivery`: one delivery with the behaviour networks in the simulator (Bullet,
// the media's camera, OpenCV, the behaviour networks). Parameters and metrics: docs/experiments.md §2.
#include <algorithm>
#include <cmath>

#include "kind_support.hpp"
#include "officebot/sim/step_cap.hpp"

namespace officebot::trials::detail {
namespace {

class DeliveryKind final : public lab::TrialKind {
 public:
  DeliveryKind(std::shared_ptr<OfficeCatalogue> offices, std::shared_ptr<const Media> media)
      : offices_(std::move(offices)), media_(std::move(media)) {}

  std::string_view name() const override { return "delivery"; }
  std::string_view description() const override {
    return "one delivery (fetch in room `from`, deliver to room `to`) with the behaviour networks in the simulator";
  }

  void validate(const YamlDoc& doc, const YAML::Node& p, const lab::Experiment& e) const override {
    doc.expect_map(p, {"from", "to", "start", "start_area", "start_jitter", "max_steps", "trace", "video", "video_every",
                       "replay", "replay_every", "camera_every", "lighting", "background", "modules", "perception", "activation", "network", "faults", "budgets", "office"});
    const ParamCheck c{doc, p, e, "delivery", *media_};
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
    c.light();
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
    return std::make_unique<SimContext>(*media_);
  }

  lab::TrialResult run(const lab::Trial& t, lab::WorkerContext* context) const override {
    auto& ctx = dynamic_cast<SimContext&>(*context);
    const json& p = t.params;
    const EpisodeFiles files = files_of(t.experiment, p, *offices_);
    SimContext::Setup& s = ctx.setup(files, camera_light(p));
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
    TrialFaults faults(p, t, l, world, fault_context, max_steps, *media_);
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
    const sim::DeliveryConfig config = episode_config(p, t, max_steps, faults);

    // The yardstick, from the doors as they stand at the start.
    std::vector<bool> doors;
    for (std::size_t d = 0; d < l.office.doors.size(); ++d) doors.push_back(world.door_open(static_cast<int>(d)));
    const sim::DeliveryYardstick yardstick = sim::delivery_yardstick(
        ctx.oracle(files, l, doors), l.office, {start.x, start.y}, from, to, sim::cruise_speed(l.modules, l.model),
        world.config().step);

    lab::TrialResult out;
    const std::string title =
        "delivery " + std::to_string(from) + " -> " + std::to_string(to) + ", seed " + std::to_string(t.seed);
    TrialRecorders recorders(p, t, world, l.model, title, *media_);
    const sim::DeliveryResult r = sim::run_delivery(
        {world, robot, faults.camera(*s.camera), s.detector, perceiver, modules, *l.primitives, goals}, {from, to}, config,
        recorders.observers());
    recorders.close(out);
    out.metrics = metrics(r, {config.max_steps, from, to, start, l.office, yardstick}, recorders.log, world, faults.on());
    write_path(t, r, l.office, *offices_, out);
    return out;
  }

 private:
  // What the metrics are read against besides the result.
  struct Context {
    long max_steps;
    int from, to;
    robot::Pose2 start;
    const world::OfficeModel& office;
    const sim::DeliveryYardstick& yardstick;
  };

  // The trial's metrics (docs/experiments.md §2).
  static json metrics(const sim::DeliveryResult& r, const Context& c, const EventLog& log, const world::World& world,
                      bool faults_on) {
    json m;
    m["steps"] = r.steps;
    m["max_steps"] = c.max_steps;
    m["success"] = r.success;
    m["finished"] = r.finished;
    m["outcome"] = r.outcome;
    m["from"] = c.from;
    m["to"] = c.to;
    m["start"] = pose_json(c.start);
    m["start_room"] = c.office.room_at({c.start.x, c.start.y});
    m["path_length"] = r.path_length;
    oracle_metrics(c.yardstick, r, m);
    m["selection_work"] = work_per_step(r);
    m["object_distance"] = r.object_distance;
    json segments = json::array();
    module_metrics(r, m, segments);
    long fault_events = 0;
    m["timeline"] = {{"segments", segments}, {"events", timeline_events(log, fault_events)}};
    // With faults (only then, so that results without them stay as they were): the outcome as
    // done / timed out / failed, its reason without numbers, and the episode's sentence.
    if (faults_on) {
      m["status"] = r.success ? "done" : !r.finished ? "timed out" : "failed";
      m["failed_reason"] = r.success             ? std::string("none")
                           : !r.failure.empty() ? reason_category(r.failure)
                           : !r.finished        ? step_cap_reason(r)
                           : world.object_carried(r.object) ? std::string("object still held")
                                                            : std::string("released off the place");
      m["summary"] = r.outcome;
      m["fault_events"] = fault_events;
    }
    return m;
  }

  // The timeline's events: what the segments do not show (gripper, doors found closed, faults,
  // giving up); counts the faults' in `fault_events`.
  static json timeline_events(const EventLog& log, long& fault_events) {
    json events = json::array();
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
    return events;
  }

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
  std::shared_ptr<const Media> media_;
  mutable ValidationCache cache_;
};

}  // namespace

std::unique_ptr<lab::TrialKind> make_delivery_kind(std::shared_ptr<OfficeCatalogue> offices, std::shared_ptr<const Media> media) {
  return std::make_unique<DeliveryKind>(std::move(offices), std::move(media));
}

}  // namespace officebot::trials::detail
