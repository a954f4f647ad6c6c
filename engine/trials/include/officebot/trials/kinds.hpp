#pragma once
/// \file The lab's simulator-backed trial kinds (docs/experiments.md §2):
///   delivery  one delivery (FixedSubGoals::delivery) with the behaviour networks, sim::run_delivery
///   tasks     a task file in one episode, sequenced by the planner (sim::PlannerSubGoals, run_tasks)
/// Each worker thread loads the office, robot, module set and perception once (episode_setup.hpp)
/// and owns a camera from the media; every trial builds a fresh world, robot, perceiver and
/// module state.
#include <memory>

#include "officebot/lab/kind.hpp"
#include "officebot/trials/media.hpp"
#include "officebot/trials/offices.hpp"

namespace officebot::trials {

/// Adds `delivery` and `tasks` to the registry. Each kind records the offices it validates in
/// `offices`, where the trajectory figure finds them again; `media` gives the camera, its noise
/// and the video and replay files (render::trial_media(), or a test's own).
void register_trial_kinds(lab::Registry& registry, std::shared_ptr<OfficeCatalogue> offices, std::shared_ptr<const Media> media);

}  // namespace officebot::trials
