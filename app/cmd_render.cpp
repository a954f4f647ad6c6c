// officebot render: one camera frame at a pose, or the top-down view, to PNG.
#include <numbers>

#include "cli_common.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/render/lighting.hpp"
#include "officebot/render/png.hpp"
#include "officebot/render/top_down.hpp"
#include "officebot/world/world.hpp"

namespace officebot::app {
namespace {

struct RenderArgs {
  std::string gl;  // --gl (gl_option)
  std::string office;
  std::string out;
  std::string pose = "corridor";
  bool top_down = false;
  int width = 160, height = 120;
  double fov = 60;
  std::vector<int> closed;
  std::string lighting, background;
};

void run_render(const RenderArgs& a) {
  const world::OfficeModel office = world::load_office(a.office);
  world::World world(office);
  for (int room : a.closed) {
    const int r = office.room_index(room);
    if (r < 0) throw CLI::ValidationError("--closed", "no room " + std::to_string(room) + " in " + a.office);
    world.set_door_open(r, false);
  }
  Image image;
  if (a.top_down) {
    render::TopDownFigure figure(office);
    image = figure.render({}, world.scene(), office.name);
  } else {
    const robot::Pose2 p = parse_pose(a.pose, office);
    const robot::RobotModel khepera = robot::load_robot(assets_dir() / "robots/khepera2.yaml");
    robot::CameraIntrinsics intr = khepera.camera;
    intr.width = a.width;
    intr.height = a.height;
    intr.horizontal_fov = a.fov * std::numbers::pi / 180.0;
    const Eigen::Isometry3d base =
        Eigen::Translation3d(p.x, p.y, 0.0) * Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ());
    render::OsmesaCamera camera(office, lighting_option(office, a.lighting, a.background));
    image = camera.capture(world.scene(), base * khepera.camera_mount, intr);
  }
  render::write_png(image, a.out);
  std::printf("wrote %s (%dx%d)\n", a.out.c_str(), image.width, image.height);
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  args->office = (assets_dir() / "office/office.yaml").string();
  CLI::App* cmd = app.add_subcommand("render", "Render the robot camera's view at a pose, or the top-down view, to PNG");
  cmd->add_option("--office", args->office, "Office YAML file")->check(CLI::ExistingFile)->default_str(asset_label("office/office.yaml"));
  cmd->add_option("--out", args->out, "PNG file to write")->required();
  cmd->add_option("--pose", args->pose, "Robot pose: x,y,heading (m, m, degrees) or a start pose name")->capture_default_str();
  cmd->add_flag("--top-down", args->top_down, "Render the top-down view of the whole office instead");
  cmd->add_option("--width", args->width, "Camera image width, pixels")->check(CLI::Range(8, 4096))->capture_default_str();
  cmd->add_option("--height", args->height, "Camera image height, pixels")->check(CLI::Range(8, 4096))->capture_default_str();
  cmd->add_option("--fov", args->fov, "Horizontal field of view, degrees")->check(CLI::Range(1.0, 170.0))->capture_default_str();
  cmd->add_option("--closed", args->closed, "Close the doors of these rooms (ids)");
  cmd->add_option("--lighting", args->lighting,
                  "Lighting preset (default, flat, lambert, headlight, shadows, specular, dim; default: the office's)");
  cmd->add_option("--background", args->background, "Colour above the walls: black, white, default or R,G,B in [0, 1]");
  add_gl_option(*cmd, args->gl);
  cmd->callback([args] {
    (void)gl_option(args->gl);
    run_render(*args);
  });
}

}  // namespace officebot::app
