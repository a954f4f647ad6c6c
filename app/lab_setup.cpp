// Registers the lab's trial kinds and figure makers; the app's dependency versions.
#include "lab_setup.hpp"

#include <CLI/Version.hpp>

namespace officebot::app {

void register_lab(lab::Registry& registry) {
  lab::register_builtin_kinds(registry);
  // Kinds that need the simulator or the renderer are added here as they are written, e.g.
  //   registry.add_kind(std::make_unique<DeliveryEpisodeKind>());
  //   registry.add_figure(std::make_unique<TrajectoryFigure>());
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
