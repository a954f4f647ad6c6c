// A downstream program: loads the installed built-in office, robot and networks, runs a short
// delivery (room 2 -> room 1 from the corridor) with the OSMesa camera and checks its numbers;
// links officebot::lab too (its private dependencies: PLplot, Threads, MPI when built with it).
// Usage: deliver ASSETS_DIR STEPS. Exit 0 when every check holds, 1 when one fails, 2 on bad input.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "officebot/behaviour/loader.hpp"
#include "officebot/lab/stats.hpp"
#include "officebot/perception/doors.hpp"
#include "officebot/perception/propositions.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/sim/delivery.hpp"
#include "officebot/sim/primitives.hpp"
#include "officebot/world/office.hpp"
#include "officebot/world/world.hpp"

namespace ob = officebot;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: deliver ASSETS_DIR STEPS\n");
    return 2;
  }
  const std::filesystem::path assets = argv[1];
  const long steps = std::strtol(argv[2], nullptr, 10);
  if (steps <= 0) {
    std::fprintf(stderr, "deliver: STEPS must be a positive number, not '%s'\n", argv[2]);
    return 2;
  }
  try {
    const ob::world::OfficeModel office = ob::world::load_office(assets / "office/office.yaml");
    const ob::robot::RobotModel khepera = ob::robot::load_robot(assets / "robots/khepera2.yaml");
    ob::behaviour::ModuleSet modules = ob::behaviour::load_module_set(assets / "networks/paper.yaml");
    const ob::perception::PerceptionConfig perception =
        ob::perception::load_perception_config(assets / "networks/perception.yaml");

    const auto* start = office.start("corridor");
    ob::world::World world(office);
    ob::robot::Robot robot(khepera, world, {start->pose.x(), start->pose.y(), start->pose.z()});
    ob::render::OsmesaCamera camera(office);
    ob::perception::DoorDetector detector(office, khepera, perception.detector);
    ob::perception::Perceiver perceiver(modules.vocabulary(), khepera, perception);
    ob::sim::MotorPrimitives primitives(modules.vocabulary().primitives, khepera);
    ob::sim::FixedSubGoals goals = ob::sim::FixedSubGoals::delivery(2, 1);

    ob::sim::DeliveryConfig config;
    config.max_steps = steps;
    config.camera_every = 4;
    const ob::sim::DeliveryResult r = ob::sim::run_delivery(
        {world, robot, camera, detector, perceiver, modules, primitives, goals}, {2, 1}, config);

    std::printf("rooms %zu\nsteps %ld\npath_length_m %.3f\nmodules %zu\nfirst_module %s\n", office.rooms.size(), r.steps,
                r.path_length, r.modules.size(), r.modules.empty() ? "-" : r.modules.front().label.c_str());
    // The built-in office has four rooms; a capped run takes every step; in STEPS of 32 ms the
    // robot drives off (cruise speed is a quarter of 0.5 m/s: at least 5 cm in 300 steps).
    bool ok = true;
    if (office.rooms.size() != 4) ok = false, std::fprintf(stderr, "deliver: expected 4 rooms\n");
    if (r.steps != steps && !r.finished) ok = false, std::fprintf(stderr, "deliver: expected %ld steps\n", steps);
    if (!(r.path_length > 0.05)) ok = false, std::fprintf(stderr, "deliver: the robot drove less than 5 cm\n");
    if (r.modules.empty()) ok = false, std::fprintf(stderr, "deliver: no module ran\n");
    // The lab's statistics: t_{0.975, 9} = 2.2622 (its header's example).
    const double t = ob::lab::student_t_quantile(0.975, 9);
    std::printf("t_0.975_9 %.4f\n", t);
    if (!(std::abs(t - 2.2622) < 1e-4)) ok = false, std::fprintf(stderr, "deliver: officebot::lab's t quantile is off\n");
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "deliver: error: %s\n", e.what());
    return 2;
  }
}
