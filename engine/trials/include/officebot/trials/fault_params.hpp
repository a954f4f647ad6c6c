#pragma once
// The `faults` parameter of the trial kinds `delivery` and `tasks` (docs/experiments.md §2,
// docs/reliability.md "Faults in the world"): its load-time checks (file:line:column), its
// reading into sim::FaultConfig for a trial. The camera noise is checked and added by the
// renderer's media (media.hpp).
#include <optional>

#include <nlohmann/json.hpp>

#include "officebot/core/yaml.hpp"
#include "officebot/sim/faults.hpp"
#include "officebot/trials/media.hpp"
#include "officebot/world/office.hpp"

namespace officebot::trials {

/// What the faults are checked and read against. Which rooms `true` and `from` / `to` stand for:
/// the delivery's rooms (0 when drawn at random per trial), or for the tasks kind the first
/// task's departure (`from`, `to` refused). A fixed start must stay clear of a box.
struct FaultContext {
  bool delivery = true;
  int from = 0, to = 0;                ///< delivery: the fixed rooms, 0 when random
  int first_departure = 0;             ///< tasks: the task file's first departure (0: no task)
  std::optional<Eigen::Vector2d> start;  ///< a fixed start position (none: random)
  double start_clearance = 0;          ///< the robot's radius and a margin, m
};

/// Checks `faults` (a map) against the office (and a camera_noise spec with `media`); throws
/// LoadError at the bad node.
void check_faults(const YamlDoc& doc, const YAML::Node& faults, const world::OfficeModel& office, const FaultContext& rooms,
                  const Media& media);

/// The trial's faults from the validated params (`rooms` with this trial's from / to). Without
/// `media`, camera_noise is not read (FaultConfig::camera_noise stays "").
[[nodiscard]] sim::FaultConfig fault_config(const nlohmann::json& faults, const world::OfficeModel& office,
                                            const FaultContext& rooms, const Media* media = nullptr);

}  // namespace officebot::trials
