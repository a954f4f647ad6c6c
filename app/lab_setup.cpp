// Registers the lab's trial kinds and figure makers; the app's dependency versions.
#include "lab_setup.hpp"

#include <memory>

#include <CLI/Version.hpp>

#include "trajectory_figure.hpp"
#include "trial_kinds.hpp"

namespace officebot::app {

void register_lab(lab::Registry& registry) {
  lab::register_builtin_kinds(registry);
  // The simulator-backed kinds and the figure drawn from their runs' paths; the kinds tell the
  // figure which office files they ran in.
  auto offices = std::make_shared<OfficeCatalogue>();
  register_trial_kinds(registry, offices);
  registry.add_figure(make_trajectory_figure(offices));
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
