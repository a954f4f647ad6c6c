// The built-in trial kind `abstract-tasks`: the planner's abstract episode (no simulator) on a task
// file or on random tasks, with optional seeded jitter of the travel costs. Real planner code,
// deterministic, about a millisecond per trial: the lab's own tests and quick planner studies use it.
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "officebot/core/rng.hpp"
#include "officebot/lab/kind.hpp"
#include "officebot/planner/abstract_episode.hpp"
#include "officebot/planner/library.hpp"
#include "officebot/planner/settings.hpp"
#include "officebot/planner/task_file.hpp"

namespace officebot::lab {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace officebot::planner;

// Files loaded once per worker (the per-worker context hook put to use).
class AbstractContext : public WorkerContext {
 public:
  const PlannerSettings& settings(const fs::path& p) { return get(settings_, p, [&] { return PlannerSettings::load(p); }); }
  const BehaviourLibrary& library(const fs::path& p) { return get(libraries_, p, [&] { return BehaviourLibrary::load(p); }); }
  const TaskFile& tasks(const fs::path& p) { return get(tasks_, p, [&] { return TaskFile::load(p); }); }

 private:
  template <class T, class F>
  static const T& get(std::map<fs::path, T>& m, const fs::path& p, F load) {
    auto it = m.find(p);
    if (it == m.end()) it = m.emplace(p, load()).first;
    return it->second;
  }
  std::map<fs::path, PlannerSettings> settings_;
  std::map<fs::path, BehaviourLibrary> libraries_;
  std::map<fs::path, TaskFile> tasks_;
};

// The abstract office's rooms: given, or 1..N for a travel table of N + 1 rows (the corridor's
// and each room's), so a table of any size is an office of that many rooms.
std::vector<int> rooms_of(const json& p) {
  if (p.contains("rooms")) return p.at("rooms").get<std::vector<int>>();
  std::vector<int> rooms;
  const std::size_t rows = p.contains("travel") ? p.at("travel").size() : 0;
  for (std::size_t r = 1; r < rows; ++r) rooms.push_back(static_cast<int>(r));
  return rooms;
}

fs::path asset(const Experiment& e, const char* key) {
  const auto it = e.assets.find(key);
  return it == e.assets.end() ? fs::path() : it->second;
}

std::string csv_quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

class AbstractTasks : public TrialKind {
 public:
  std::string_view name() const override { return "abstract-tasks"; }
  std::string_view description() const override {
    return "the deliberative planner's abstract episode (travel-cost table, no simulator) on a task file or random tasks";
  }

  void validate(const YamlDoc& doc, const YAML::Node& p, const Experiment& e) const override {
    doc.expect_map(p, {"tasks", "rooms", "travel", "fetch_steps", "deliver_steps", "start_room", "jitter", "max_steps",
                       "adjustment", "switch_slack_steps", "deadline_unit_steps", "trace", "order"});
    if (asset(e, "planner").empty()) doc.fail(doc.root(), "abstract-tasks needs 'planner' (a planner settings file)");
    if (asset(e, "library").empty()) doc.fail(doc.root(), "abstract-tasks needs 'library' (a behaviour library file)");
    (void)PlannerSettings::load(asset(e, "planner"));
    (void)BehaviourLibrary::load(asset(e, "library"));
    const YAML::Node tasks = doc.child(p, "tasks");
    if (tasks.IsScalar()) {
      const fs::path f = e.folder / tasks.Scalar();
      if (!fs::is_regular_file(f)) doc.fail(tasks, "task file '" + f.string() + "' does not exist");
      (void)TaskFile::load(f);
    } else {
      doc.expect_map(tasks, {"random"});
      const YAML::Node r = doc.child(tasks, "random");
      doc.expect_map(r, {"count", "min_deadline", "max_deadline"});
      if (doc.integer(r, "count") < 1 || doc.integer(r, "count") > 1000) doc.fail(r["count"], "count must be in 1..1000");
      const long lo = doc.integer_or(r, "min_deadline", 1), hi = doc.integer_or(r, "max_deadline", 3);
      if (lo < 0 || hi < lo) doc.fail(r, "deadlines: expected 0 <= min_deadline <= max_deadline");
    }
    // Without `rooms`, the travel table's size says how many rooms there are (rooms_of).
    const YAML::Node travel = doc.child(p, "travel");
    doc.expect_sequence(travel, "travel: a square table of steps, row = from, column = to, 0 = corridor");
    std::size_t n = travel.size();
    if (n < 2) doc.fail(travel, "travel: expected at least 2 rows (the corridor and one room)");
    if (p["rooms"]) {
      doc.expect_sequence(p["rooms"], "rooms: a list of room ids");
      for (const auto& r : p["rooms"]) {
        const double v = doc.as_number(r, "a room id");
        if (v < 1 || v != std::floor(v)) doc.fail(r, "a room id is an integer >= 1 (0 is the corridor)");
      }
      n = p["rooms"].size() + 1;
      // Compared as doubles: a room id of 1e300 is no size_t (converting it is undefined).
      for (const auto& r : p["rooms"]) {
        if (r.as<double>() >= static_cast<double>(n)) doc.fail(r, "rooms must be 1..N (the travel table's rows)");
      }
    }
    if (travel.size() != n) doc.fail(travel, "travel: expected " + std::to_string(n) + " rows (the corridor and each room)");
    for (const auto& row : travel) {
      for (double v : doc.numbers(row, n, "a travel row")) {
        if (v < 0 || v != std::floor(v)) doc.fail(row, "travel: steps are integers >= 0");
      }
    }
    for (const char* k : {"fetch_steps", "deliver_steps"}) (void)doc.number_in_or(p, k, 0, 1e7, 50);
    if (p["start_room"] && !(p["start_room"].IsScalar() && p["start_room"].Scalar() == "random")) {
      const double s = doc.number_in(p, "start_room", 0, static_cast<double>(n - 1));
      if (s != std::floor(s)) doc.fail(p["start_room"], "start_room: a room id, 0 (corridor) or random");
    }
    (void)doc.number_in_or(p, "jitter", 0, 0.95, 0);
    (void)doc.number_in_or(p, "max_steps", 1, 1e8, 100000);
    (void)doc.boolean_or(p, "adjustment", true);
    (void)doc.number_in_or(p, "switch_slack_steps", 0, 1e9, 0);
    (void)doc.number_in_or(p, "deadline_unit_steps", 1, 1e9, 1);
    (void)doc.boolean_or(p, "trace", true);
    if (p["order"]) {
      const std::string o = doc.string(p, "order");
      if (o != "planner" && o != "optimal") doc.fail(p["order"], "order: expected planner or optimal, not '" + o + "'");
      if (o == "optimal" && p["tasks"].IsMap()) doc.fail(p["order"], "order: optimal needs a task file (at most 10 tasks)");
    }
  }

  std::unique_ptr<WorkerContext> make_worker_context(const Experiment&) const override {
    return std::make_unique<AbstractContext>();
  }

  TrialResult run(const Trial& t, WorkerContext* context) const override {
    auto& ctx = dynamic_cast<AbstractContext&>(*context);
    const json& p = t.params;
    const Rng rng(t.seed);

    PlannerSettings settings = ctx.settings(asset(t.experiment, "planner"));
    if (p.contains("adjustment")) settings.adjustment = p.at("adjustment").get<bool>();
    if (p.contains("switch_slack_steps")) settings.switch_slack_steps = p.at("switch_slack_steps").get<long>();
    if (p.contains("deadline_unit_steps")) settings.deadline_unit_steps = p.at("deadline_unit_steps").get<long>();
    const std::vector<int> rooms = rooms_of(p);

    // The tasks: a file, or `count` random deliveries from stream "tasks".
    TaskFile tasks;
    if (p.at("tasks").is_string()) {
      tasks = ctx.tasks(t.experiment.folder / p.at("tasks").get<std::string>());
    } else {
      const json& r = p.at("tasks").at("random");
      Rng stream = rng.derive("tasks");
      const long lo = r.value("min_deadline", 1L), hi = r.value("max_deadline", 3L);
      tasks.name = "random";
      for (int i = 0; i < r.at("count").get<int>(); ++i) {
        Command c;
        c.id = i + 1;
        c.deadline = lo + static_cast<long>(stream.uniform() * static_cast<double>(hi - lo + 1));
        const auto n = rooms.size();
        const auto a = static_cast<std::size_t>(stream.uniform() * static_cast<double>(n));
        const auto b = (a + 1 + static_cast<std::size_t>(stream.uniform() * static_cast<double>(n - 1))) % n;
        c.departure = rooms[std::min(a, n - 1)];
        c.destination = rooms[std::min(b, n - 1)];
        tasks.tasks.push_back(c);
      }
    }

    // The world: travel costs, jittered by a factor in [1 - j, 1 + j] per entry from stream "travel".
    AbstractWorld world;
    world.travel = p.at("travel").get<std::vector<std::vector<long>>>();
    const double jitter = p.value("jitter", 0.0);
    if (jitter > 0) {
      Rng stream = rng.derive("travel");
      for (std::size_t a = 0; a < world.travel.size(); ++a) {
        for (std::size_t b = 0; b < world.travel[a].size(); ++b) {
          const double f = stream.uniform(1 - jitter, 1 + jitter);
          if (a != b) world.travel[a][b] = std::max(1L, std::lround(static_cast<double>(world.travel[a][b]) * f));
        }
      }
    }
    world.fetch_steps = p.value("fetch_steps", 50L);
    world.deliver_steps = p.value("deliver_steps", 50L);
    world.max_steps = p.value("max_steps", 100000L);
    if (p.contains("start_room") && p.at("start_room").is_string()) {
      Rng stream = rng.derive("start");
      const auto k = static_cast<std::size_t>(stream.uniform() * static_cast<double>(rooms.size() + 1));
      world.start_room = k == 0 ? kCorridor : rooms[std::min(k, rooms.size()) - 1];
    } else {
      world.start_room = p.value("start_room", 0);
    }

    // The optimal baseline: the best order by exhaustive search on the same (jittered) costs.
    if (p.value("order", std::string("planner")) == "optimal") {
      const OptimalOrder best = optimal_order(tasks, world);
      TrialResult out;
      json& m = out.metrics;
      m["steps"] = best.steps;
      m["finished"] = true;
      m["success"] = true;
      m["outcome"] = "done";
      m["tasks"] = tasks.tasks.size();
      m["tasks_done"] = tasks.tasks.size();
      std::string order;
      for (TaskId id : best.order) order += (order.empty() ? "" : " ") + std::to_string(id);
      m["order"] = order;
      m["orders_tried"] = best.orders_tried;
      m["start_room"] = world.start_room;
      return out;
    }

    Planner planner(settings, ctx.library(asset(t.experiment, "library")), rooms);
    const AbstractLog log = run_abstract_episode(planner, tasks, world);

    TrialResult out;
    json& m = out.metrics;
    m["steps"] = log.steps;
    m["finished"] = log.finished;
    m["success"] = log.finished && log.failed.empty() && log.completed.size() == tasks.tasks.size();
    m["outcome"] = !log.finished ? "timeout" : log.failed.empty() ? "done" : "failed-tasks";
    m["tasks"] = tasks.tasks.size();
    m["completed"] = log.completed;
    m["failed"] = log.failed;
    m["tasks_done"] = log.completed.size();
    std::string order;
    for (TaskId id : log.completed) order += (order.empty() ? "" : " ") + std::to_string(id);
    m["order"] = order;
    m["start_room"] = world.start_room;
    m["modules"] = log.activations.size();
    long switches = 0, exceptions = 0;
    json done_at = json::object();
    json events = json::array();
    for (const auto& r : log.records) {
      if (r.kind == RecordKind::Switch) ++switches, events.push_back({r.step, "switch"});
      if (r.kind == RecordKind::Exception) ++exceptions, events.push_back({r.step, "exception t" + std::to_string(r.task)});
      if (r.kind == RecordKind::Done) {
        done_at[std::to_string(r.task)] = r.step;
        events.push_back({r.step, "t" + std::to_string(r.task) + " done"});
      }
    }
    m["switches"] = switches;
    m["exceptions"] = exceptions;
    m["task_done_step"] = done_at;
    // The module timeline: each activation ("150 t1 go-to-room 2") lasts until the next one.
    json segments = json::array();
    for (std::size_t i = 0; i < log.activations.size(); ++i) {
      std::istringstream in(log.activations[i]);
      long start = 0;
      std::string task, module, rest, word;
      in >> start >> task >> module;
      while (in >> word) rest += " " + word;
      long end = log.steps;
      if (i + 1 < log.activations.size()) end = std::stol(log.activations[i + 1]);
      segments.push_back({start, end, module, task + rest});
    }
    m["timeline"] = {{"segments", segments}, {"events", events}};

    if (p.value("trace", true)) {
      std::ofstream csv(t.run_dir / "trace.csv", std::ios::binary);
      csv << "step,kind,task,text\n";
      for (const auto& r : log.records) {
        csv << r.step << "," << to_string(r.kind) << "," << r.task << "," << csv_quote(r.text) << "\n";
      }
      if (!csv.flush()) throw std::runtime_error("cannot write " + (t.run_dir / "trace.csv").string());
      out.artefacts.push_back("trace.csv");
    }
    return out;
  }
};

}  // namespace

void register_builtin_kinds(Registry& registry) { registry.add_kind(std::make_unique<AbstractTasks>()); }

}  // namespace officebot::lab
