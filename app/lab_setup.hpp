#pragma once
// The app's side of the lab: which trial kinds and figure makers exist, and the provenance only the
// app can give (the versions of the libraries it links).
#include <string>

#include "officebot/lab/kind.hpp"
#include "officebot/lab/report.hpp"

namespace officebot::app {

/// Every trial kind and figure maker of this program. The built-in `abstract-tasks`; the delivery
/// and planner episodes (sim + render) and the trajectory figure are registered here too.
void register_lab(lab::Registry& registry);

/// The command line (for the provenance) and the versions of Bullet, OpenCV, assimp, Eigen, OSMesa.
lab::AppInfo lab_app_info(const std::string& command);

}  // namespace officebot::app
