// Registers the lab's trial kinds and figure makers; the app's dependency versions.
#include "lab_setup.hpp"

#include <memory>

#include <CLI/Version.hpp>

#include "cli_common.hpp"
#include "officebot/render/trajectory_figure.hpp"
#include "officebot/render/trial_media.hpp"
#include "officebot/trials/kinds.hpp"

namespace officebot::app {

void register_lab(lab::Registry& registry) {
  lab::register_builtin_kinds(registry);
  // The simulator-backed kinds and the figure drawn from their runs' paths; the kinds tell the
  // figure which office files they ran in.
  // The shipped offices are where `officebot report` and `merge` find an office again.
  auto offices = std::make_shared<trials::OfficeCatalogue>(assets_dir() / "office");
  trials::register_trial_kinds(registry, offices, render::trial_media());
  registry.add_figure(render::make_trajectory_figure(offices));
}

lab::AppInfo lab_app_info(const std::string& command) {
  lab::AppInfo info;
  info.command = command;
  // Versions as built against (CMake reads them from the libraries' pkg-config / config files).
  info.versions = {{"Bullet", OFFICEBOT_BULLET_VERSION}, {"OpenCV", OFFICEBOT_OPENCV_VERSION},
                   {"assimp", OFFICEBOT_ASSIMP_VERSION}, {"Eigen", OFFICEBOT_EIGEN_VERSION},
                   {"OSMesa (Mesa)", OFFICEBOT_OSMESA_VERSION}, {"CLI11", CLI11_VERSION}};
  return info;
}

}  // namespace officebot::app
