// The trial kind `tasks`: a task file in one simulated episode, sequenced by the deliberative
// planner (Table 1). Parameters and metrics: docs/experiments.md §2.
#include <algorithm>
#include <fstream>

#include "kind_support.hpp"
#include "officebot/planner/planner.hpp"
#include "officebot/planner/step_cap.hpp"
#include "officebot/sim/planned.hpp"

namespace officebot::trials::detail {
namespace {

class TasksKind final : public lab::TrialKind {
 public:
  TasksKind(std::shared_ptr<OfficeCatalogue> offices, std::shared_ptr<const Media> media)
      : offices_(std::move(offices)), media_(std::move(media)) {}

  std::string_view name() const override { return "tasks"; }
  std::string_view description() const override {
    return "a task file in one simulated episode, sequenced by the deliberative planner (Table 1)";
  }

  void validate(const YamlDoc& doc, const YAML::Node& p, const lab::Experiment& e) const override {
    doc.expect_map(p, {"tasks", "adjustment", "switch_slack_steps", "deadline_unit_steps", "start", "start_area",
                       "start_jitter", "max_steps", "trace", "video", "video_every", "replay", "replay_every", "camera_every",
                       "lighting", "background", "modules", "perception",
                       "activation", "network", "faults", "office"});
    const ParamCheck c{doc, p, e, "tasks", *media_};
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
    c.light();
    (void)doc.boolean_or(p, "trace", false);
    c.video();
    c.replay();
    FaultContext fault_context;
    fault_context.delivery = false;
    fault_context.first_departure = tasks.tasks.empty() ? 0 : tasks.tasks.front().departure;
    c.faults(entry, fault_context);
  }

  std::unique_ptr<lab::WorkerContext> make_worker_context(const lab::Experiment&) const override {
    return std::make_unique<SimContext>(*media_);
  }

  lab::TrialResult run(const lab::Trial& t, lab::WorkerContext* context) const override {
    auto& ctx = dynamic_cast<SimContext&>(*context);
    const json& p = t.params;
    SimContext::Setup& s = ctx.setup(files_of(t.experiment, p, *offices_), camera_light(p));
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
    TrialFaults faults(p, t, l, world, fault_context, max_steps, *media_);
    const robot::Pose2 start = start_pose(p, l, world, rng);
    robot::Robot robot(faults.model(), world, start);
    perception::Perceiver& perceiver = l.fresh_perceiver();
    behaviour::ModuleSet modules = l.modules;
    sim::PlannerSubGoals goals(plan, tasks, world, robot);
    // A removed object stays removed: the planner's parcels are never put out there.
    if (faults.faults() != nullptr && faults.faults()->config().object_removed_room != 0) {
      goals.withhold_parcels(faults.faults()->config().object_removed_room);
    }
    const sim::DeliveryConfig config = episode_config(p, t, max_steps, faults);

    lab::TrialResult out;
    const std::string title =
        tasks.name + (settings.adjustment ? ", adjustment on" : ", adjustment off") + ", seed " + std::to_string(t.seed);
    TrialRecorders recorders(p, t, world, l.model, title, *media_);
    const sim::TasksResult r = sim::run_tasks(
        {world, robot, faults.camera(*s.camera), s.detector, perceiver, modules, *l.primitives, goals}, goals, config,
        recorders.observers());
    recorders.close(out);
    if (p.value("trace", false)) write_planner_log(t, goals, out);

    const sim::DeliveryResult& ep = r.episode;
    out.metrics = metrics(r, config.max_steps, settings.adjustment, recorders.log, faults.on());
    out.metrics["start"] = pose_json(start);
    out.metrics["start_room"] = l.office.room_at({start.x, start.y});
    write_path(t, ep, l.office, *offices_, out);
    return out;
  }

 private:
  // planner.log (with trace: true): the planner's records, one a line.
  static void write_planner_log(const lab::Trial& t, const sim::PlannerSubGoals& goals, lab::TrialResult& out) {
    std::ofstream f(t.run_dir / "planner.log", std::ios::binary | std::ios::trunc);
    for (const auto& line : goals.log()) f << line << "\n";
    if (!f.flush()) throw std::runtime_error("cannot write " + (t.run_dir / "planner.log").string());
    out.artefacts.push_back("planner.log");
  }

  // The trial's metrics but its start (docs/experiments.md §2).
  static json metrics(const sim::TasksResult& r, long max_steps, bool adjustment, const EventLog& log, bool faults_on) {
    json m;
    const sim::DeliveryResult& ep = r.episode;
    m["steps"] = ep.steps;
    m["max_steps"] = max_steps;
    m["adjustment"] = adjustment;
    m["success"] = ep.success;
    m["finished"] = ep.finished;
    m["outcome"] = ep.success ? "done" : !ep.finished ? "timed out" : "failed";
    m["summary"] = ep.outcome;
    m["done"] = r.done;
    m["failed"] = r.failed;
    m["refused"] = r.refused;
    m["pending"] = r.pending;
    task_metrics(r, m);
    m["path_length"] = ep.path_length;
    m["selection_work"] = work_per_step(ep);
    json segments = json::array();
    module_metrics(ep, m, segments);
    long fault_events = 0;
    json events = timeline_events(r, log, m, fault_events);
    // With faults: the outcome's reason without numbers (the first failed or refused task's, else
    // the cap's), beside `outcome`.
    if (faults_on) {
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
    return m;
  }

  // Per task: its rooms, state, reason and steps; the order the tasks were done in.
  static void task_metrics(const sim::TasksResult& r, json& m) {
    json per_task = json::array();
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
  }

  // The timeline's events: the planner's switches and exceptions, user feedback, doors opening
  // and closing, the faults', and each task's end; their counts in `m` (the faults' in
  // `fault_events`).
  static json timeline_events(const sim::TasksResult& r, const EventLog& log, json& m, long& fault_events) {
    json events = json::array();
    long switches = 0, exceptions = 0, feedback = 0;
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
    return events;
  }

  std::shared_ptr<OfficeCatalogue> offices_;
  std::shared_ptr<const Media> media_;
  mutable ValidationCache cache_;
};

}  // namespace

std::unique_ptr<lab::TrialKind> make_tasks_kind(std::shared_ptr<OfficeCatalogue> offices, std::shared_ptr<const Media> media) {
  return std::make_unique<TasksKind>(std::move(offices), std::move(media));
}

}  // namespace officebot::trials::detail
