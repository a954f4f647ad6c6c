// A downstream project that extends the engine without editing it (issue 16, item 3;
// docs/extending.md): it registers a motor primitive of its own, `spin` (turn on the spot, with a
// declared parameter `speed`), and an observed proposition of its own, `front-near` (in the
// corridor, a front IR sensor reads at least its declared parameter `reading`), loads its module
// caution.yaml, which uses both, into the paper's module set, and runs a delivery (room 2 ->
// room 1 from the corridor, to its end) through the engine's public API. It checks with numbers that the
// proposition was computed by its rule with the value the vocabulary gave, that the primitive
// drove the robot whenever it held, and that the robot turned on the spot while it did; and that
// an unregistered name is refused at its line, naming the registered ones.
// Usage: extend ASSETS_DIR MODULE_DIR STEPS. Exit 0 when every check holds, 1 when one fails, 2 on bad input.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>

#include "officebot/behaviour/loader.hpp"
#include "officebot/core/error.hpp"
#include "officebot/perception/doors.hpp"
#include "officebot/perception/propositions.hpp"
#include "officebot/perception/registry.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/sim/delivery.hpp"
#include "officebot/sim/registry.hpp"
#include "officebot/world/office.hpp"
#include "officebot/world/world.hpp"

namespace ob = officebot;

namespace {

constexpr double kSpinSpeed = 3.0;   // rad/s: caution.yaml's `speed`
constexpr double kReading = 80.0;    // the vocabulary's `reading` for front-near (the default is 300)

// The project's registrations: declarations (name, doc, parameters) with their implementations.
void register_own(ob::sim::Registry& registry) {
  using ob::behaviour::Parameter;
  registry.primitives.add(
      {"spin", "Turn on the spot: the left wheel at -speed, the right at +speed (counter-clockwise).",
       {Parameter::number("speed", "rad/s", 0, 5, 2, "wheel speed")}},
      [](const ob::sim::PrimitiveCall& c) -> ob::sim::MotorCommand {
        return {-c.parameters[0], c.parameters[0], {}, {}};
      });
  registry.propositions.add(
      {"front-near", "ir", "in the corridor, a front IR sensor (2 or 3) reads at least `reading`",
       {Parameter::number("reading", "1", 0, 1023, 300, "10-bit IR reading (300: about 30 mm)")}},
      [](const ob::perception::PropositionCall& c) {
        return c.facts[ob::perception::Fact::InCorridor] && std::max(c.in.ir[2], c.in.ir[3]) >= c.parameters[0];
      });
}

// The paper's module set (assets/networks/paper.yaml) with caution.yaml added, its vocabulary
// inline: the engine's observed propositions and primitives by name, and the project's.
std::string module_set(const std::filesystem::path& networks, const std::filesystem::path& caution,
                       const std::string& spin_name) {
  const std::string n = networks.string() + "/";
  return "format: officebot-network/1\n"
         "kind: module-set\n"
         "name: cautious\n"
         "doc: The paper's modules and a downstream project's caution module.\n"
         "propositions:\n"
         "  - door-seen\n  - door-centred\n  - door-near\n  - door-closed\n  - door-passed\n"
         "  - in-corridor\n  - in-room\n  - at-goal-room\n  - light-seen\n  - light-ahead\n  - under-light\n"
         "  - object-near\n  - object-held\n  - arm-down\n  - object-handled\n  - obstacle-front\n"
         "  - obstacle-left\n  - obstacle-right\n  - wall-left\n  - wall-right\n  - corridor-ahead\n"
         "  - person-ahead\n  - stuck\n"
         "  - {name: front-near, reading: 80}\n"
         "  - {name: path-clear, derived: {none_of: [obstacle-front, obstacle-left, obstacle-right]}}\n"
         "  - {name: hand-empty, derived: {not: object-held}}\n"
         "  - {name: in-other-room, derived: {none_of: [in-corridor, in-room]}}\n"
         "  - {name: moving, derived: {not: stuck}}\n"
         "  - {name: front-clear, derived: {not: front-near}}\n"
         "primitives: [stop, forward, turn, follow_wall, approach_bearing, follow_light, arm_down, arm_up, grip, release, " +
         spin_name + "]\n"
         "modules:\n"
         "  - {module: " + n + "go_to_room.yaml, role: task}\n"
         "  - {module: " + n + "find_objects.yaml, role: task}\n"
         "  - {module: " + n + "navigate.yaml, role: common}\n"
         "  - {module: " + n + "avoid_obstacles.yaml, role: common}\n"
         "  - {module: " + n + "escape.yaml, role: common}\n"
         "  - {module: " + caution.string() + ", role: common}\n"
         "arbitration:\n"
         "  - {module: escape, when: above-threshold, why: \"stuck: escape preempts\"}\n"
         "  - {module: caution, when: selects, why: \"something close ahead: spin\"}\n"
         "  - {module: avoid-obstacles, when: above-threshold, why: \"an obstacle is near\"}\n"
         "  - {module: task, when: selects, why: \"the active task module acts\"}\n"
         "  - {module: navigate, when: delegated, why: \"the task module delegates to navigate\"}\n"
         "  - {module: navigate, when: task-idle, why: \"navigate serves\"}\n"
         "  - {module: avoid-obstacles, when: selects, why: \"only avoid-obstacles has something to do\"}\n";
}

// Watches the steps: front-near against the rule worked out again from the record, and what the
// robot did while caution drove it.
struct Watch final : ob::sim::DeliveryObserver {
  ob::behaviour::PropositionId front_near = 0;
  long near_steps = 0;            // front-near held
  double front_max = 0;           // the largest front reading in the corridor
  long rule_mismatches = 0;       // front-near differs from in-corridor && max(ir2, ir3) >= 250
  long spin_steps = 0;            // caution's spin-away drove the robot
  long law_mismatches = 0;        // ... with wheels other than (-3, +3)
  long spin_without_near = 0;     // ... while front-near did not hold
  long near_without_spin = 0;     // front-near held, escape did not preempt, and caution did not drive
  long turn_steps = 0;            // spin steps after a spin step (the wheels already at speed)
  double turned = 0;              // rad, their true heading change
  double moved = 0;               // m, their true displacement
  double seconds = 0;             // s, their simulated time
  std::optional<ob::robot::Pose2> last_pose;
  double last_time = 0;
  bool last_spin = false;

  void on_step(const ob::sim::DeliveryRecord& r) override {
    const bool near = r.modules->propositions()[front_near];
    const bool expected = r.believed_room == 0 && std::max(r.ir[2], r.ir[3]) >= kReading;
    if (r.believed_room == 0) front_max = std::max({front_max, r.ir[2], r.ir[3]});
    if (near != expected) ++rule_mismatches;
    if (near) ++near_steps;
    const bool spin = r.module == "caution";
    if (spin) {
      ++spin_steps;
      if (!r.last && !(r.command.left == -kSpinSpeed && r.command.right == kSpinSpeed)) ++law_mismatches;
      if (!near) ++spin_without_near;
    } else if (near && r.module != "escape" && !r.last) {
      ++near_without_spin;
    }
    if (spin && last_spin && last_pose) {
      ++turn_steps;
      turned += std::remainder(r.pose.theta - last_pose->theta, 2 * std::numbers::pi);
      moved += std::hypot(r.pose.x - last_pose->x, r.pose.y - last_pose->y);
      seconds += r.time - last_time;
    }
    last_pose = r.pose;
    last_time = r.time;
    last_spin = spin;
  }
};

bool check(bool ok, const char* what) {
  if (!ok) std::fprintf(stderr, "extend: %s\n", what);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: extend ASSETS_DIR MODULE_DIR STEPS\n");
    return 2;
  }
  const std::filesystem::path assets = argv[1], own = argv[2];
  const long steps = std::strtol(argv[3], nullptr, 10);
  if (steps <= 0) {
    std::fprintf(stderr, "extend: STEPS must be a positive number, not '%s'\n", argv[3]);
    return 2;
  }
  try {
    ob::sim::Registry registry = ob::sim::Registry::builtin();
    register_own(registry);
    const ob::behaviour::Catalog catalog = registry.catalog();
    const std::filesystem::path networks = assets / "networks", caution = own / "caution.yaml";
    bool ok = true;

    // An unregistered name is refused at its line, with the registered names; so is the set
    // with the engine's registry alone, which lacks the project's.
    const auto refusal = [&](const std::string& spin_name, const ob::behaviour::Catalog& c) -> std::string {
      try {
        (void)ob::behaviour::parse_module_set(module_set(networks, caution, spin_name), "cautious.yaml", {}, {}, c);
        return "";
      } catch (const ob::LoadError& e) {
        return e.what();
      }
    };
    const std::string typo = refusal("spinn", catalog), unregistered = refusal("spin", ob::behaviour::Catalog::builtin());
    std::printf("typo_error %s\nunregistered_error %s\n", typo.c_str(), unregistered.c_str());
    // The line of `primitives:` in the text, worked out from the text.
    const std::string text = module_set(networks, caution, "spin");
    const std::string at = "cautious.yaml:" +
                           std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find("primitives:")), '\n')) +
                           ":";
    ok &= check(typo.starts_with(at) && typo.find("unknown motor primitive 'spinn'") != std::string::npos &&
                    typo.find("registered: approach_bearing, arm_down, arm_up, follow_light, follow_wall, forward, grip, "
                              "release, spin, stop, turn") != std::string::npos,
                "a misspelt primitive is not refused at its line with the registered names");
    const std::string near_at = "cautious.yaml:" +
        std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(text.find("{name: front-near")), '\n')) +
        ":";
    ok &= check(unregistered.starts_with(near_at) &&
                    unregistered.find("unknown proposition 'front-near'") != std::string::npos &&
                    unregistered.find("(registered: arm-down, at-goal-room, corridor-ahead,") != std::string::npos,
                "the engine's catalog alone does not refuse the project's proposition at its line");

    const ob::world::OfficeModel office = ob::world::load_office(assets / "office/office.yaml");
    const ob::robot::RobotModel khepera = ob::robot::load_robot(assets / "robots/khepera2.yaml");
    ob::behaviour::ModuleSet modules =
        ob::behaviour::parse_module_set(module_set(networks, caution, "spin"), "cautious.yaml", {}, {}, catalog);
    const ob::perception::PerceptionConfig perception =
        ob::perception::load_perception_config(assets / "networks/perception.yaml");
    const auto& vocabulary = modules.vocabulary();
    const ob::behaviour::PropositionId front_near = vocabulary.propositions.id("front-near");
    ok &= check(vocabulary.propositions.parameters(front_near).size() == 1 &&
                    vocabulary.propositions.parameters(front_near)[0] == kReading,
                "front-near's reading is not the vocabulary's 80");

    const auto* start = office.start("corridor");
    ob::world::World world(office);
    ob::robot::Robot robot(khepera, world, {start->pose.x(), start->pose.y(), start->pose.z()});
    ob::render::OsmesaCamera camera(office);
    ob::perception::DoorDetector detector(office, khepera, perception.detector);
    ob::perception::Perceiver perceiver(vocabulary, khepera, perception, registry.propositions);
    ob::sim::MotorPrimitives primitives(vocabulary.primitives, khepera, registry.primitives);
    ob::sim::FixedSubGoals goals = ob::sim::FixedSubGoals::delivery(2, 1);
    ob::sim::DeliveryConfig config;
    config.max_steps = steps;
    config.camera_every = 4;
    Watch watch;
    watch.front_near = front_near;
    const ob::sim::DeliveryResult r = ob::sim::run_delivery(
        {world, robot, camera, detector, perceiver, modules, primitives, goals}, {2, 1}, config, {&watch});

    // Turning on the spot at ±3 rad/s: heading rate 2 · 3 · r / axle (rad/s), no translation.
    const double rate = watch.seconds > 0 ? watch.turned / watch.seconds : 0;
    const double expected_rate = 2 * kSpinSpeed * khepera.wheel_radius / khepera.axle_track;
    const double drift = watch.turn_steps > 0 ? watch.moved / static_cast<double>(watch.turn_steps) : 0;
    std::printf("success %d\noutcome %s\n", r.success ? 1 : 0, r.outcome.c_str());
    ok &= check(r.success, "the delivery with the caution module failed");
    std::printf("steps %ld\nfront_max %.1f\nnear_steps %ld\nspin_steps %ld\nturn_steps %ld\nturn_rate %.4f\nexpected_turn_rate %.4f\n"
                "drift_mm_per_step %.4f\nrule_mismatches %ld\nlaw_mismatches %ld\nspin_without_near %ld\n"
                "near_without_spin %ld\n",
                r.steps, watch.front_max, watch.near_steps, watch.spin_steps, watch.turn_steps, rate, expected_rate, 1000 * drift,
                watch.rule_mismatches, watch.law_mismatches, watch.spin_without_near, watch.near_without_spin);
    ok &= check(watch.near_steps > 0, "front-near never held");
    ok &= check(watch.rule_mismatches == 0, "front-near differs from its rule on some steps");
    ok &= check(watch.spin_steps > 0, "the spin primitive never drove the robot");
    ok &= check(watch.law_mismatches == 0, "spin's wheels were not (-3, +3) rad/s");
    ok &= check(watch.spin_without_near == 0 && watch.near_without_spin == 0,
                "caution did not drive exactly while front-near held (escape aside)");
    ok &= check(watch.turn_steps > 0 && std::abs(rate - expected_rate) <= 0.01 * expected_rate,
                "the robot did not turn left at 2 speed r / axle while spinning (1 %)");
    ok &= check(drift < 0.5e-3, "the robot moved 0.5 mm or more per step while spinning on the spot");
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "extend: error: %s\n", e.what());
    return 2;
  }
}
