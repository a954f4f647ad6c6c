// officebot drive: the reflex wall follower for N steps; writes trace.csv, trajectory.png,
// camera frames every k steps and summary.json.
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/render/png.hpp"
#include "officebot/render/top_down.hpp"
#include "officebot/sim/reflex.hpp"
#include "officebot/sim/trace.hpp"

namespace officebot::app {
namespace {

struct DriveArgs {
  std::string gl;  // --gl (gl_option)
  std::string office, robot, out = "out/drive", start = "corridor";
  long steps = 4000;
  std::uint64_t seed = 1;
  int frames_every = 100;
};

// Writes every k-th camera frame as frames/frame_NNNNNN.png.
class FrameWriter : public sim::StepObserver {
 public:
  explicit FrameWriter(std::filesystem::path dir) : dir_(std::move(dir)) {}
  void on_step(const sim::StepRecord& r) override {
    if (r.senses.frame == nullptr) return;
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06ld.png", r.step);
    render::write_png(*r.senses.frame, dir_ / name);
    ++written;
  }
  int written = 0;

 private:
  std::filesystem::path dir_;
};

void run_drive(const DriveArgs& a) {
  // Everything is loaded and checked before the output folder is touched.
  const world::OfficeModel office = world::load_office(a.office);
  const robot::RobotModel model = robot::load_robot(a.robot);
  const robot::Pose2 start = parse_pose(a.start, office);
  const std::filesystem::path out = a.out;
  prepare_out_dir(out);

  world::World world(office);
  robot::Robot robot(model, world, start);
  render::OsmesaCamera camera(office);
  std::ostringstream trace_text;
  sim::CsvTrace trace(trace_text);
  std::filesystem::remove_all(out / "frames");
  std::filesystem::create_directories(out / "frames");
  FrameWriter frames(out / "frames");
  sim::EpisodeConfig config;
  config.steps = a.steps;
  config.seed = a.seed;
  config.camera_every = a.frames_every;
  const sim::EpisodeResult result = sim::run_episode({world, robot, a.frames_every > 0 ? &camera : nullptr},
                                                     [](const sim::Senses& s) { return sim::follow_left_wall(s); },
                                                     config, {&trace, &frames});
  write_atomically(out / "trace.csv", trace_text.str());

  render::TopDownFigure figure(office);
  render::Trajectory path{"wall following, seed " + std::to_string(a.seed), result.path, {0.1f, 0.1f, 0.1f}, {}};
  render::write_png(figure.render({path}, world.scene(), office.name + ": drive, " + std::to_string(a.steps) + " steps"),
                    out / "trajectory.png");

  nlohmann::ordered_json summary;
  summary["command"] = "drive";
  summary["office"] = office.name;
  summary["robot"] = model.name;
  summary["seed"] = a.seed;
  summary["steps"] = result.steps;
  summary["step_length_s"] = world.config().step;
  summary["simulated_time_s"] = world.time();
  summary["path_length_m"] = result.path_length;
  summary["start"] = {start.x, start.y, start.theta};
  summary["final_pose"] = {result.final_pose.x, result.final_pose.y, result.final_pose.theta};
  summary["frames"] = frames.written;
  write_atomically(out / "summary.json", summary.dump(2) + "\n");
  std::printf("drove %ld steps (%.1f s simulated, %.2f m); wrote %s/{trace.csv,trajectory.png,summary.json} and %d frames\n",
              result.steps, world.time(), result.path_length, out.string().c_str(), frames.written);
}

}  // namespace

void add_drive_command(CLI::App& app) {
  auto args = std::make_shared<DriveArgs>();
  args->office = (assets_dir() / "office/office.yaml").string();
  args->robot = (assets_dir() / "robots/khepera2.yaml").string();
  CLI::App* cmd = app.add_subcommand("drive", "Drive the robot with a reflex wall follower; write a trace, a trajectory figure and camera frames");
  cmd->add_option("--office", args->office, "Office YAML file")->check(CLI::ExistingFile)->default_str(asset_label("office/office.yaml"));
  cmd->add_option("--robot", args->robot, "Robot YAML file")->check(CLI::ExistingFile)->default_str(asset_label("robots/khepera2.yaml"));
  cmd->add_option("--steps", args->steps, "Control steps to run (32 ms each)")->check(CLI::Range(1L, 100000000L))->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of every random stream (sensor noise)")->capture_default_str();
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--start", args->start, "Start pose: x,y,heading (m, m, degrees) or a start pose name")->capture_default_str();
  cmd->add_option("--frames-every", args->frames_every, "Write a camera frame every k steps (0: none)")->check(CLI::Range(0, 100000000))->capture_default_str();
  add_gl_option(*cmd, args->gl);
  cmd->callback([args] {
    (void)gl_option(args->gl);
    run_drive(*args);
  });
}

}  // namespace officebot::app
