// officebot episode: one delivery from room --from to room --to, driven by the behaviour networks
// (the fixed sub-goal list of a delivery sequences the task modules); writes trace.csv,
// trajectory.png and summary.json.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "officebot/behaviour/loader.hpp"
#include "officebot/perception/doors.hpp"
#include "officebot/perception/propositions.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/render/png.hpp"
#include "officebot/render/top_down.hpp"
#include "officebot/sim/delivery.hpp"
#include "officebot/sim/primitives.hpp"

namespace officebot::app {
namespace {

struct EpisodeArgs {
  std::string office, robot, modules, perception, out = "out/episode", start = "corridor";
  int from = 0, to = 0;
  long max_steps = 12000;
  std::uint64_t seed = 1;
};

// One colour per sub-goal of the sequence (the legend names them).
const world::Rgb kModuleColours[] = {
    {0.12f, 0.47f, 0.71f}, {1.00f, 0.50f, 0.05f}, {0.58f, 0.40f, 0.74f}, {0.84f, 0.15f, 0.16f},
    {0.17f, 0.63f, 0.17f}, {0.55f, 0.34f, 0.29f}, {0.89f, 0.47f, 0.76f}, {0.50f, 0.50f, 0.50f},
};

void run_episode_command(const EpisodeArgs& a) {
  // Everything is loaded and checked before the output folder is touched.
  const world::OfficeModel office = world::load_office(a.office);
  const robot::RobotModel model = robot::load_robot(a.robot);
  behaviour::ModuleSet modules = behaviour::load_module_set(a.modules);
  const perception::PerceptionConfig perception_config = perception::load_perception_config(a.perception);
  const robot::Pose2 start = parse_pose(a.start, office);
  if (office.room_index(a.from) < 0) throw CLI::ValidationError("--from", "no room " + std::to_string(a.from) + " in " + a.office);
  if (office.room_index(a.to) < 0) throw CLI::ValidationError("--to", "no room " + std::to_string(a.to) + " in " + a.office);
  if (a.from == a.to) throw CLI::ValidationError("--to", "the destination must differ from the departure room");
  if (sim::object_of_room(office, a.from) < 0) {
    throw CLI::ValidationError("--from", "room " + std::to_string(a.from) + " has no object to fetch");
  }
  if (sim::place_of_room(office, a.to) < 0) {
    throw CLI::ValidationError("--to", "room " + std::to_string(a.to) + " has no place to deliver to");
  }
  if (!modules.find("go-to-room") || !modules.find("find-objects")) {
    throw CLI::ValidationError("--modules", a.modules + " lacks the task modules go-to-room and find-objects");
  }
  // Vocabulary mismatches (a proposition perception does not compute, an unknown primitive).
  std::optional<perception::Perceiver> perceiver;
  std::optional<sim::MotorPrimitives> primitives;
  try {
    perceiver.emplace(modules.vocabulary(), model, perception_config);
    primitives.emplace(modules.vocabulary().primitives, model);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--modules", e.what());
  }
  const std::filesystem::path out = a.out;
  prepare_out_dir(out);

  world::World world(office);
  robot::Robot robot(model, world, start);
  render::OsmesaCamera camera(office);
  const perception::DoorDetector detector(office, model.camera, perception_config.detector);
  sim::FixedSubGoals goals = sim::FixedSubGoals::delivery(a.from, a.to);
  std::ostringstream trace_text;
  sim::DeliveryCsvTrace trace(trace_text);
  sim::DeliveryConfig config;
  config.max_steps = a.max_steps;
  config.seed = a.seed;
  const sim::DeliveryResult result = sim::run_delivery(
      {world, robot, camera, detector, *perceiver, modules, *primitives, goals}, {a.from, a.to}, config, {&trace});
  write_atomically(out / "trace.csv", trace_text.str());

  // The path coloured by the sub-goal active on each segment, one legend entry per sub-goal.
  render::TopDownOptions figure_options;
  figure_options.legend_width = 340;  // room for "find-objects deliver 4 (step 12345)"
  render::TopDownFigure figure(office, figure_options);
  const std::string task = std::to_string(a.from) + " -> " + std::to_string(a.to);
  std::vector<render::Trajectory> paths;
  render::Trajectory path{"delivery " + task + ", seed " + std::to_string(a.seed), result.path, {0.1f, 0.1f, 0.1f}, {}};
  for (int m : result.path_module) {
    path.segment_colours.push_back(m < 0 ? world::Rgb{0.1f, 0.1f, 0.1f} : kModuleColours[m % std::size(kModuleColours)]);
  }
  paths.push_back(path);
  for (std::size_t m = 0; m < result.modules.size(); ++m) {
    paths.push_back({result.modules[m].label + " (step " + std::to_string(result.modules[m].step) + ")", {},
                     kModuleColours[m % std::size(kModuleColours)], {}});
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
  summary["max_steps"] = a.max_steps;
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
  summary["final_pose"] = {result.final_pose.x, result.final_pose.y, result.final_pose.theta};
  write_atomically(out / "summary.json", summary.dump(2) + "\n");
  std::printf("delivery %s: %s in %ld steps (%.1f s simulated, %.2f m); wrote %s/{trace.csv,trajectory.png,summary.json}\n",
              task.c_str(), result.success ? "success" : "failure", result.steps, world.time(), result.path_length,
              out.string().c_str());
  std::printf("%s\n", result.outcome.c_str());
}

}  // namespace

void add_episode_command(CLI::App& app) {
  auto args = std::make_shared<EpisodeArgs>();
  args->office = (assets_dir() / "office/office.yaml").string();
  args->robot = (assets_dir() / "robots/khepera2.yaml").string();
  args->modules = (assets_dir() / "networks/paper.yaml").string();
  args->perception = (assets_dir() / "networks/perception.yaml").string();
  CLI::App* cmd = app.add_subcommand("episode", "Run one delivery (fetch in room --from, deliver to room --to) with the behaviour networks; write a trace, a trajectory figure and a summary");
  cmd->add_option("--from", args->from, "Departure room: its object is fetched")->required();
  cmd->add_option("--to", args->to, "Destination room: the object is delivered under its light")->required();
  cmd->add_option("--start", args->start, "Start pose: x,y,heading (m, m, degrees) or a start pose name (corridor, room-k, ...)")->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of every random stream (sensor noise)")->capture_default_str();
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--max-steps", args->max_steps, "Step cap (32 ms each)")->check(CLI::Range(1L, 100000000L))->capture_default_str();
  cmd->add_option("--office", args->office, "Office YAML file")->check(CLI::ExistingFile)->capture_default_str();
  cmd->add_option("--robot", args->robot, "Robot YAML file")->check(CLI::ExistingFile)->capture_default_str();
  cmd->add_option("--modules", args->modules, "Module-set file (behaviour networks)")->check(CLI::ExistingFile)->capture_default_str();
  cmd->add_option("--perception", args->perception, "Perception thresholds file")->check(CLI::ExistingFile)->capture_default_str();
  cmd->callback([args] { run_episode_command(*args); });
}

}  // namespace officebot::app
