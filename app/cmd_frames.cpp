// officebot frames: a labelled dataset of camera frames (docs/perception-datasets.md).
#include <cstdio>
#include <numbers>

#include "cli_common.hpp"
#include "officebot/core/progress.hpp"
#include "officebot/render/dataset.hpp"
#include "officebot/render/lighting.hpp"

namespace officebot::app {
namespace {

struct FramesArgs {
  std::string gl;  // --gl (gl_option)
  std::string office, robot, out, poses = "random";
  int count = 100;
  std::uint64_t seed = 1;
  int width = 0, height = 0;
  double fov = 0;
  double closed_probability = 0.25;
  std::vector<std::string> effects;
  std::string lighting, background;
  bool previews = false;
  bool quiet = false;
  double progress_every = 10;
};

void run_frames(const FramesArgs& a) {
  // Everything is loaded and checked before the output folder is touched.
  const world::OfficeModel office = world::load_office(a.office);
  const robot::RobotModel model = robot::load_robot(a.robot);
  render::PoseSpec poses;
  try {
    render::parse_pose_mode(a.poses, poses);
  } catch (const std::invalid_argument& e) {
    throw CLI::ValidationError("--poses", e.what());
  }
  if (poses.mode == render::PoseMode::Trajectory && !std::filesystem::is_regular_file(poses.trace))
    throw CLI::ValidationError("--poses", "trace file '" + poses.trace.string() + "' does not exist");
  poses.count = a.count;
  poses.seed = a.seed;
  poses.closed_probability = a.closed_probability;
  render::DatasetSpec spec;
  spec.out = a.out;
  // The default office is recorded as <assets>/office/office.yaml, not as this machine's path.
  spec.office_file = a.office == (assets_dir() / "office/office.yaml").string() ? asset_label("office/office.yaml") : a.office;
  spec.poses = a.poses;
  spec.intrinsics = model.camera;
  if (a.width > 0) spec.intrinsics.width = a.width;
  if (a.height > 0) spec.intrinsics.height = a.height;
  if (a.fov > 0) spec.intrinsics.horizontal_fov = a.fov * std::numbers::pi / 180.0;
  spec.camera_mount = model.camera_mount;
  spec.seed = a.seed;
  spec.closed_probability = a.closed_probability;
  spec.previews = a.previews;
  spec.lighting = lighting_option(office, a.lighting, a.background);
  if (!a.effects.empty()) {
    spec.levels.clear();
    for (const auto& text : a.effects) {
      try {
        spec.levels.push_back(render::parse_effect_level(text));
      } catch (const std::invalid_argument& e) {
        throw CLI::ValidationError("--effects", e.what());
      }
      for (std::size_t j = 0; j + 1 < spec.levels.size(); ++j)
        if (spec.levels[j].name == spec.levels.back().name)
          throw CLI::ValidationError("--effects", "level '" + spec.levels.back().name + "' given twice");
    }
  }
  const std::vector<render::DatasetPose> list = render::make_poses(office, poses);
  prepare_out_dir(spec.out);
  // A line on stderr every few seconds and at the end, so that a long dataset's log shows how far it got.
  ProgressLines lines(list.size(), "frames", a.progress_every);
  if (!a.quiet) spec.progress = [&lines](std::size_t done) { lines.update(done, done); };
  const render::DatasetSummary s = render::write_dataset(office, list, spec);
  std::printf("wrote %d frames x %zu levels (%d images, %d door annotations, lighting %s) to %s in %.2f s: %.0f frames/s, %.0f images/s\n",
              s.frames, spec.levels.size(), s.images, s.annotations, spec.lighting->preset.c_str(), a.out.c_str(), s.seconds,
              s.frames / std::max(s.seconds, 1e-9), s.images / std::max(s.seconds, 1e-9));
}

}  // namespace

void add_frames_command(CLI::App& app) {
  auto args = std::make_shared<FramesArgs>();
  args->office = (assets_dir() / "office/office.yaml").string();
  args->robot = (assets_dir() / "robots/khepera2.yaml").string();
  CLI::App* cmd = app.add_subcommand(
      "frames", "Write a labelled dataset of camera frames: PNG frames per camera-effect level, label and depth PNGs, COCO-style annotations");
  cmd->add_option("--office", args->office, "Office YAML file")->check(CLI::ExistingFile)->default_str(asset_label("office/office.yaml"));
  cmd->add_option("--robot", args->robot, "Robot YAML file (camera mount and intrinsics)")->check(CLI::ExistingFile)->default_str(asset_label("robots/khepera2.yaml"));
  cmd->add_option("--poses", args->poses, "random | grid | trajectory:TRACE.csv (a trace of officebot drive)")->capture_default_str();
  cmd->add_option("--count", args->count, "Frames (poses)")->check(CLI::Range(1, 10000000))->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the poses, door states and camera noise")->capture_default_str();
  cmd->add_option("--out", args->out, "Dataset folder")->required();
  cmd->add_option("--width", args->width, "Image width, pixels (default: the robot's camera)")->check(CLI::Range(8, 4096));
  cmd->add_option("--height", args->height, "Image height, pixels (default: the robot's camera)")->check(CLI::Range(8, 4096));
  cmd->add_option("--fov", args->fov, "Horizontal field of view, degrees (default: the robot's camera)")->check(CLI::Range(1.0, 170.0));
  cmd->add_option("--closed-probability", args->closed_probability, "Chance that each door is closed in a frame")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--effects", args->effects,
                  "A camera-effect level NAME[:key=value,...] (repeatable; keys gaussian_sigma, shot_gain, blur_sigma, "
                  "exposure, vignetting, colour_cast=R/G/B); default: one level 'clean'");
  cmd->add_option("--lighting", args->lighting,
                  "Lighting preset: default, flat, lambert, headlight, shadows, specular, dim (default: the office's "
                  "'lighting:', else default; docs/rendering.md)");
  cmd->add_option("--background", args->background,
                  "Colour seen above the walls: black, white, default (the preset's) or R,G,B in [0, 1] (default: the office's)");
  cmd->add_flag("--previews", args->previews, "Also write previews/: false-colour label images to look at");
  cmd->add_flag("--quiet,-q", args->quiet, "No progress lines on stderr");
  cmd->add_option("--progress-every", args->progress_every, "Seconds between progress lines on stderr; one more at the end")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  add_gl_option(*cmd, args->gl);
  cmd->callback([args] {
    (void)gl_option(args->gl);
    run_frames(*args);
  });
}

}  // namespace officebot::app
