// officebot episode: one delivery from room --from to room --to, driven by the behaviour networks
// (the fixed sub-goal list of a delivery sequences the task modules); writes trace.csv,
// trajectory.png and summary.json, with --video FILE a video of the run (episode_video.hpp) and
// with --replay replay.html, a page to scrub through it (episode_replay.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "officebot/render/episode_replay.hpp"
#include "officebot/trials/episode_setup.hpp"
#include "officebot/render/episode_video.hpp"
#include "officebot/behaviour/loader.hpp"
#include "officebot/core/progress.hpp"
#include "officebot/perception/doors.hpp"
#include "officebot/perception/propositions.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/render/png.hpp"
#include "officebot/render/top_down.hpp"
#include "officebot/planner/library.hpp"
#include "officebot/planner/settings.hpp"
#include "officebot/planner/step_cap.hpp"
#include "officebot/sim/delivery.hpp"
#include "officebot/sim/planned.hpp"
#include "officebot/sim/primitives.hpp"
#include "officebot/sim/step_cap.hpp"
#include "officebot/sim/yardstick.hpp"
#include "officebot/world/oracle.hpp"

namespace officebot::app {
namespace {

struct EpisodeArgs {
  std::string gl;  // --gl (gl_option)
  std::string office, robot, modules, perception, out = "out/episode", start = "corridor";
  std::string tasks, planner, library;
  bool no_adjustment = false;
  int from = 0, to = 0;
  long max_steps = 0;  // 0: derived (delivery: from the office's size; --tasks: from the tasks' budgets)
  int camera_every = 1;
  std::uint64_t seed = 1;
  std::string video;
  int video_every = 4;
  double video_fps = 30.0;
  bool replay = false;
  int replay_every = render::ReplayOptions{}.every;
  bool quiet = false;
  double progress_every = 10;
};

// A line on stderr every few seconds of the run, so that a long episode's log shows how far it
// got (out of its step cap), and one at its last step (short of 100 % when it finished early).
class ProgressObserver final : public sim::DeliveryObserver {
 public:
  ProgressObserver(long max_steps, double every)
      : lines_(static_cast<std::size_t>(std::max(0L, max_steps)), "steps", every) {}
  void on_step(const sim::DeliveryRecord& record) override {
    const auto step = static_cast<std::size_t>(record.step);
    lines_.update(step, step, -1, record.last);
  }

 private:
  ProgressLines lines_;
};

// --video: the path is checked with the other input (exit 2, nothing written).
void check_video_arg(const EpisodeArgs& a) {
  if (a.video.empty()) return;
  if (const std::string problem = render::video_path_problem(a.video); !problem.empty()) throw CLI::ValidationError("--video", problem);
}

// Opens the video (before the output folder is touched: a writer that does not open is bad input).
std::optional<render::EpisodeVideo> open_video(const EpisodeArgs& a, const world::World& world, const robot::RobotModel& model,
                                       const std::string& title) try {
  std::optional<render::EpisodeVideo> video;
  if (a.video.empty()) return video;
  render::VideoOptions o;
  o.every = a.video_every;
  o.fps = a.video_fps;
  o.title = title;
  video.emplace(world, model, a.video, o);
  return video;
} catch (const render::VideoError& e) {
  throw CLI::ValidationError("--video", e.what());
} catch (const std::invalid_argument& e) {  // a bad OFFICEBOT_VIDEO_FORBID
  throw CLI::ValidationError("--video", e.what());
}

// summary.json's "video": the file, the codec it was written with (H.264 unless it fell back),
// and the fallback's warning ("" none).
nlohmann::ordered_json video_summary(const EpisodeArgs& a, const render::EpisodeVideo& v) {
  return {{"file", a.video},
          {"codec", v.codec().fourcc},
          {"codec_description", v.codec().description},
          {"plays_in_browsers", v.codec().plays_in_browsers},
          {"frames", v.frames()},
          {"fallback_warning", v.fallback_warning()}};
}

// --replay: the recorder, at the episode's camera rate.
std::optional<render::EpisodeReplay> open_replay(const EpisodeArgs& a, const world::World& world, const std::string& title) {
  std::optional<render::EpisodeReplay> replay;
  if (!a.replay) return replay;
  render::ReplayOptions o;
  o.every = a.replay_every;
  o.camera_every = a.camera_every;
  o.title = title;
  replay.emplace(world, o);
  return replay;
}

// replay.html in the output folder; summary.json's "replay" block.
nlohmann::ordered_json write_replay(render::EpisodeReplay& replay, const std::filesystem::path& out) {
  const std::uintmax_t bytes = replay.write(out / "replay.html");
  return {{"file", "replay.html"}, {"every", replay.options().every}, {"records", replay.records()},
          {"frames", replay.frames()}, {"bytes", bytes}};
}

// The line on stdout for replay.html.
void print_replay(const std::filesystem::path& out, const nlohmann::ordered_json& r) {
  std::printf("replay: %s (%ld records, %ld frames, %.2f MB)\n", (out / "replay.html").string().c_str(),
              r.at("records").get<long>(), r.at("frames").get<long>(), static_cast<double>(r.at("bytes").get<std::uintmax_t>()) / 1e6);
}

// What both forms of the command load and check before the output folder is touched
// (episode_setup.hpp); a module set that does not fit is the --modules option's fault.
trials::Loaded load_checked(const EpisodeArgs& a) try {
  return trials::Loaded(trials::EpisodeFiles{a.office, a.robot, a.modules, a.perception, std::nullopt});
} catch (const trials::SetupError& e) {
  throw CLI::ValidationError("--modules", e.what());
}

// summary.json's "oracle": the shortest collision-free path's length and steps, and the driven
// length and steps over them (null where the oracle found no path).
nlohmann::ordered_json oracle_summary(const sim::DeliveryYardstick& y, const world::OracleConfig& c,
                                      const sim::DeliveryResult& r) {
  const auto number = [&](double v) { return y.reachable && std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; };
  nlohmann::ordered_json o;
  o["reachable"] = y.reachable;
  if (!y.reachable) o["why"] = y.why;
  o["length_m"] = number(y.length_m);
  o["fetch_m"] = number(y.fetch_m);
  o["deliver_m"] = number(y.deliver_m);
  o["steps"] = number(y.steps);
  o["cruise_speed_m_s"] = y.cruise_speed;
  o["path_ratio"] = number(sim::ratio(r.path_length, y.length_m));
  o["steps_ratio"] = number(sim::ratio(static_cast<double>(r.steps), y.steps));
  o["snapped_m"] = y.snapped_m;
  o["cell_m"] = c.cell;
  o["clearance_m"] = c.radius + c.margin;
  return o;
}

void run_episode_command(const EpisodeArgs& a) {
  trials::Loaded loaded = load_checked(a);
  auto& [office, model, modules, perception_config, perceiver, primitives] = loaded;
  const robot::Pose2 start = parse_pose(a.start, office);
  std::string rooms;  // the office's room ids, for the messages
  for (const auto& r : office.rooms) rooms += (rooms.empty() ? "" : ", ") + std::to_string(r.id);
  if (office.room_index(a.from) < 0) {
    throw CLI::ValidationError("--from", "no room " + std::to_string(a.from) + " in " + a.office + " (its rooms: " + rooms + ")");
  }
  if (office.room_index(a.to) < 0) {
    throw CLI::ValidationError("--to", "no room " + std::to_string(a.to) + " in " + a.office + " (its rooms: " + rooms + ")");
  }
  if (a.from == a.to) throw CLI::ValidationError("--to", "the destination must differ from the departure room");
  if (sim::object_of_room(office, a.from) < 0) {
    throw CLI::ValidationError("--from", "room " + std::to_string(a.from) + " has no object to fetch");
  }
  if (sim::place_of_room(office, a.to) < 0) {
    throw CLI::ValidationError("--to", "room " + std::to_string(a.to) + " has no place to deliver to");
  }
  check_video_arg(a);
  const std::string task = std::to_string(a.from) + " -> " + std::to_string(a.to);

  world::World world(office);
  robot::Robot robot(model, world, start);
  // The yardstick (docs/experiments.md, "The path oracle"), from the doors as they stand at the start.
  std::vector<bool> doors;
  for (std::size_t d = 0; d < office.doors.size(); ++d) doors.push_back(world.door_open(static_cast<int>(d)));
  const world::Oracle oracle(office, sim::oracle_config(model, doors));
  const sim::DeliveryYardstick yardstick = sim::delivery_yardstick(
      oracle, office, {start.x, start.y}, a.from, a.to, sim::cruise_speed(modules, model), world.config().step);
  std::optional<render::EpisodeVideo> video = open_video(a, world, model, "delivery " + task + ", seed " + std::to_string(a.seed));
  const std::filesystem::path out = a.out;
  prepare_out_dir(out);
  render::OsmesaCamera camera(office);
  const perception::DoorDetector detector(office, model, perception_config.detector);
  sim::FixedSubGoals goals = sim::FixedSubGoals::delivery(a.from, a.to);
  std::ostringstream trace_text;
  sim::DeliveryCsvTrace trace(trace_text);
  std::vector<sim::DeliveryObserver*> observers{&trace};
  if (video) observers.push_back(&*video);
  std::optional<render::EpisodeReplay> replay = open_replay(a, world, "delivery " + task + ", seed " + std::to_string(a.seed));
  if (replay) observers.push_back(&*replay);
  sim::DeliveryConfig config;
  config.max_steps = a.max_steps > 0 ? a.max_steps : sim::delivery_step_cap(office, model, world.config().step);
  ProgressObserver progress(config.max_steps, a.progress_every);
  if (!a.quiet) observers.push_back(&progress);
  config.seed = a.seed;
  config.camera_every = a.camera_every;
  const sim::DeliveryResult result = sim::run_delivery(
      {world, robot, camera, detector, *perceiver, modules, *primitives, goals}, {a.from, a.to}, config, observers);
  write_atomically(out / "trace.csv", trace_text.str());
  if (video) video->finish();

  // The path coloured by the sub-goal active on each segment, one legend entry per sub-goal.
  render::TopDownOptions figure_options;
  figure_options.legend_width = 340;  // room for "find-objects deliver 4 (step 12345)"
  render::TopDownFigure figure(office, figure_options);
  std::vector<render::Trajectory> paths;
  render::Trajectory path{"delivery " + task + ", seed " + std::to_string(a.seed), result.path, {0.1f, 0.1f, 0.1f}, {}};
  for (int m : result.path_module) {
    path.segment_colours.push_back(m < 0 ? world::Rgb{0.1f, 0.1f, 0.1f} : render::subgoal_colour(static_cast<std::size_t>(m)));
  }
  paths.push_back(path);
  for (std::size_t m = 0; m < result.modules.size(); ++m) {
    paths.push_back({result.modules[m].label + " (step " + std::to_string(result.modules[m].step) + ")", {},
                     render::subgoal_colour(m), {}});
  }
  const std::string title = office.name + ": delivery " + task + ", " + std::to_string(result.steps) + " steps, " +
                            (result.success ? "delivered" : "failed");
  render::write_png(figure.render(paths, world.scene(), title), out / "trajectory.png");

  nlohmann::ordered_json summary;
  summary["command"] = "episode";
  summary["office"] = office.name;
  summary["robot"] = model.name;
  summary["modules_file"] = modules.name();
  summary["seed"] = a.seed;
  summary["from"] = a.from;
  summary["to"] = a.to;
  summary["start"] = {start.x, start.y, start.theta};
  summary["steps"] = result.steps;
  summary["max_steps"] = config.max_steps;
  summary["max_steps_derived"] = a.max_steps == 0;
  summary["camera_every"] = a.camera_every;
  summary["success"] = result.success;
  summary["finished"] = result.finished;
  summary["outcome"] = result.outcome;
  nlohmann::ordered_json seq = nlohmann::ordered_json::array();
  for (const auto& m : result.modules) seq.push_back({{"step", m.step}, {"module", m.label}});
  summary["module_sequence"] = seq;
  summary["object"] = {{"id", office.objects[result.object].id},
                       {"position", {result.object_position.x(), result.object_position.y()}},
                       {"distance_to_place_m", result.object_distance},
                       {"place_radius_m", result.place_radius}};
  summary["step_length_s"] = world.config().step;
  summary["simulated_time_s"] = world.time();
  summary["path_length_m"] = result.path_length;
  summary["oracle"] = oracle_summary(yardstick, oracle.config(), result);
  summary["final_pose"] = {result.final_pose.x, result.final_pose.y, result.final_pose.theta};
  if (video) summary["video"] = video_summary(a, *video);
  if (replay) summary["replay"] = write_replay(*replay, out);
  write_atomically(out / "summary.json", summary.dump(2) + "\n");
  std::printf("delivery %s: %s in %ld steps (%.1f s simulated, %.2f m); wrote %s/{trace.csv,trajectory.png,summary.json}\n",
              task.c_str(), result.success ? "success" : "failure", result.steps, world.time(), result.path_length,
              out.string().c_str());
  std::printf("%s\n", result.outcome.c_str());
  if (video) std::printf("video: %s (%ld frames, %s)\n", a.video.c_str(), video->frames(), video->codec().description.c_str());
  if (replay) print_replay(out, summary["replay"]);
}

// officebot episode --tasks FILE: every task of a task file in one episode, sequenced by the
// deliberative planner (Eq. (3)-(5), feedback, scripted events).
void run_tasks_command(const EpisodeArgs& a) {
  trials::Loaded loaded = load_checked(a);
  auto& [office, model, modules, perception_config, perceiver, primitives] = loaded;
  const robot::Pose2 start = parse_pose(a.start, office);
  planner::PlannerSettings settings = planner::PlannerSettings::load(a.planner);
  if (a.no_adjustment) settings.adjustment = false;
  planner::BehaviourLibrary library = planner::BehaviourLibrary::load(a.library);
  const planner::TaskFile tasks = planner::TaskFile::load(a.tasks);
  check_video_arg(a);

  std::vector<int> rooms;
  for (const auto& r : office.rooms) rooms.push_back(r.id);
  planner::Planner plan(settings, library, rooms);
  world::World world(office);
  robot::Robot robot(model, world, start);
  std::optional<render::EpisodeVideo> video =
      open_video(a, world, model, tasks.name + (settings.adjustment ? ", adjustment on" : ", adjustment off") + ", seed " +
                                      std::to_string(a.seed));
  const std::filesystem::path out = a.out;
  prepare_out_dir(out);
  render::OsmesaCamera camera(office);
  const perception::DoorDetector detector(office, model, perception_config.detector);
  sim::PlannerSubGoals goals(plan, tasks, world, robot);
  std::ostringstream trace_text;
  sim::DeliveryCsvTrace trace(trace_text);
  std::vector<sim::DeliveryObserver*> observers{&trace};
  if (video) observers.push_back(&*video);
  std::optional<render::EpisodeReplay> replay =
      open_replay(a, world, tasks.name + (settings.adjustment ? ", adjustment on" : ", adjustment off") + ", seed " +
                                std::to_string(a.seed));
  if (replay) observers.push_back(&*replay);
  sim::DeliveryConfig config;
  config.max_steps = a.max_steps > 0 ? a.max_steps : planner::task_file_step_cap(tasks, library, settings);
  ProgressObserver progress(config.max_steps, a.progress_every);
  if (!a.quiet) observers.push_back(&progress);
  config.seed = a.seed;
  config.camera_every = a.camera_every;
  const sim::TasksResult result =
      sim::run_tasks({world, robot, camera, detector, *perceiver, modules, *primitives, goals}, goals, config, observers);
  write_atomically(out / "trace.csv", trace_text.str());
  if (video) video->finish();
  std::string log;
  for (const auto& line : goals.log()) log += line + "\n";
  write_atomically(out / "planner.log", log);

  render::TopDownOptions figure_options;
  figure_options.legend_width = 340;
  render::TopDownFigure figure(office, figure_options);
  render::Trajectory path{tasks.name + (settings.adjustment ? ", adjustment on" : ", adjustment off") + ", seed " +
                              std::to_string(a.seed),
                          result.episode.path, {0.1f, 0.1f, 0.1f}, {}};
  for (int m : result.episode.path_module) {
    path.segment_colours.push_back(m < 0 ? world::Rgb{0.1f, 0.1f, 0.1f} : render::subgoal_colour(static_cast<std::size_t>(m)));
  }
  const std::string title = office.name + ": " + tasks.name + ", " + std::to_string(result.episode.steps) + " steps, " +
                            result.episode.outcome;
  render::write_png(figure.render({path}, world.scene(), title), out / "trajectory.png");

  nlohmann::ordered_json summary;
  summary["command"] = "episode";
  summary["tasks_file"] = tasks.name;
  summary["adjustment"] = settings.adjustment;
  summary["seed"] = a.seed;
  summary["start"] = {start.x, start.y, start.theta};
  summary["steps"] = result.episode.steps;
  summary["max_steps"] = config.max_steps;
  summary["max_steps_derived"] = a.max_steps == 0;
  summary["camera_every"] = a.camera_every;
  summary["success"] = result.episode.success;
  summary["finished"] = result.episode.finished;
  summary["outcome"] = result.episode.outcome;
  nlohmann::ordered_json per_task = nlohmann::ordered_json::array();
  for (const auto& t : result.tasks) {
    per_task.push_back({{"task", t.task}, {"from", t.from}, {"to", t.to}, {"outcome", sim::to_string(t.state)}, {"reason", t.reason},
                        {"started", t.started}, {"finished", t.finished},
                        {"steps", t.finished > 0 && t.started > 0 ? t.finished - t.started : 0},
                        {"object_distance_to_place_m", t.object_distance}});
  }
  summary["tasks"] = per_task;
  nlohmann::ordered_json seq = nlohmann::ordered_json::array();
  for (const auto& m : result.episode.modules) seq.push_back({{"step", m.step}, {"module", m.label}});
  summary["module_sequence"] = seq;
  summary["simulated_time_s"] = world.time();
  summary["path_length_m"] = result.episode.path_length;
  if (video) summary["video"] = video_summary(a, *video);
  if (replay) summary["replay"] = write_replay(*replay, out);
  write_atomically(out / "summary.json", summary.dump(2) + "\n");
  std::printf("%s (%s): %s in %ld steps; wrote %s/{trace.csv,planner.log,trajectory.png,summary.json}\n", tasks.name.c_str(),
              settings.adjustment ? "adjustment on" : "adjustment off", result.episode.outcome.c_str(), result.episode.steps,
              out.string().c_str());
  if (video) std::printf("video: %s (%ld frames, %s)\n", a.video.c_str(), video->frames(), video->codec().description.c_str());
  if (replay) print_replay(out, summary["replay"]);
}

}  // namespace

void add_episode_command(CLI::App& app) {
  auto args = std::make_shared<EpisodeArgs>();
  args->office = (assets_dir() / "office/office.yaml").string();
  args->robot = (assets_dir() / "robots/khepera2.yaml").string();
  args->modules = (assets_dir() / "networks/paper.yaml").string();
  args->perception = (assets_dir() / "networks/perception.yaml").string();
  CLI::App* cmd = app.add_subcommand("episode", "Run one delivery (fetch in room --from, deliver to room --to) with the behaviour networks; write a trace, a trajectory figure and a summary (with --video a video, with --replay replay.html)");
  args->planner = (assets_dir() / "library/planner.yaml").string();
  args->library = (assets_dir() / "library/library.yaml").string();
  auto* from = cmd->add_option("--from", args->from, "Departure room: its object is fetched");
  auto* to = cmd->add_option("--to", args->to, "Destination room: the object is delivered under its light");
  auto* tasks = cmd->add_option("--tasks", args->tasks, "Task file: run all its tasks in one episode, sequenced by the planner")
                    ->check(CLI::ExistingFile);
  tasks->excludes(from)->excludes(to);
  cmd->add_flag("--no-adjustment", args->no_adjustment, "With --tasks: plain priority order (the paper's baseline)");
  cmd->add_option("--planner", args->planner, "Planner settings file")->check(CLI::ExistingFile)->default_str(asset_label("library/planner.yaml"));
  cmd->add_option("--library", args->library, "Behaviour library file")->check(CLI::ExistingFile)->default_str(asset_label("library/library.yaml"));
  cmd->add_option("--start", args->start, "Start pose: x,y,heading (m, m, degrees) or a start pose name (corridor, room-k, ...)")->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of every random stream (sensor noise)")->capture_default_str();
  cmd->add_flag("--quiet,-q", args->quiet, "No progress lines on stderr");
  cmd->add_option("--progress-every", args->progress_every, "Seconds between progress lines on stderr; one more at the step cap")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--max-steps", args->max_steps,
                  "Step cap (32 ms each). Default: derived. One delivery: 5 crossings of the office's floor (its width + "
                  "height) at cruise speed, a quarter of the robot's top speed (11,500 for the built-in office); --tasks: "
                  "the planner's sub-goal budgets summed over the sub-goals of every task (docs/episode.md, \"The step cap\")")
      ->check(CLI::Range(1L, 100000000L));
  cmd->add_option("--camera-every", args->camera_every,
                  "A camera frame (and door detection) every K-th step; between frames perception reads the last frame's "
                  "findings (the paper's experiments use 4: docs/performance.md, \"The camera rate\")")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--office", args->office, "Office YAML file")->check(CLI::ExistingFile)->default_str(asset_label("office/office.yaml"));
  cmd->add_option("--robot", args->robot, "Robot YAML file")->check(CLI::ExistingFile)->default_str(asset_label("robots/khepera2.yaml"));
  cmd->add_option("--modules", args->modules, "Module-set file (behaviour networks)")->check(CLI::ExistingFile)->default_str(asset_label("networks/paper.yaml"));
  cmd->add_option("--perception", args->perception, "Perception thresholds file")->check(CLI::ExistingFile)->default_str(asset_label("networks/perception.yaml"));
  std::string formats;
  for (const auto& f : render::video_formats()) formats += (formats.empty() ? "" : ", ") + f.extension + ": " + f.description;
  auto* video = cmd->add_option("--video", args->video,
                  "Also write a video of the run: the camera frame (x3) beside the office from above with the path and the "
                  "robot, and the step, sub-goal, module, behaviour, arbitration reason and events under them. The "
                  "extension picks the container and codec (" + formats + "; a fallback is said on stderr and in summary.json; "
                  "OFFICEBOT_VIDEO_FORBID=avc1 asks for mp4v); missing folders are made");
  cmd->add_option("--video-every", args->video_every, "With --video: a frame at every K-th step (and at the last step)")
      ->check(CLI::Range(1, 100000))
      ->needs(video)
      ->capture_default_str();
  cmd->add_option("--video-fps", args->video_fps, "With --video: frames per second of the file")
      ->check(CLI::Range(1.0, 240.0))
      ->needs(video)
      ->capture_default_str();
  auto* replay = cmd->add_flag("--replay", args->replay,
                               "Also write replay.html into --out: one self-contained page (no network) with the office "
                               "from above and the path, the camera frames, sub-goal, module, behaviour, propositions and "
                               "activations every --replay-every steps, and a slider and a play button to scrub through "
                               "them (docs/episode.md, \"The replay\")");
  cmd->add_option("--replay-every", args->replay_every,
                  "With --replay: a record (and its camera frame) at every N-th step and at the last: ceil(steps / N) records")
      ->check(CLI::Range(1, 100000))
      ->needs(replay)
      ->capture_default_str();
  add_gl_option(*cmd, args->gl);
  cmd->callback([args, from, to] {
    (void)gl_option(args->gl);
    if (!args->tasks.empty()) {
      run_tasks_command(*args);
      return;
    }
    if (from->count() == 0 || to->count() == 0) {
      throw CLI::ValidationError("episode", "give --from and --to (one delivery), or --tasks FILE");
    }
    run_episode_command(*args);
  });
}

}  // namespace officebot::app
