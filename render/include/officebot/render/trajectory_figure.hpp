#pragma once
// The lab's `trajectory` figure (the paper's Figs. 4 and 5): the true paths of one or more runs
// over a top-down render of the office, coloured by the module active on each segment or by run.
// The sim-backed trial kinds write each run's path as path.json (lab::RunPath); the figure reads it.
// Part of officebot::render_trials (render/CMakeLists.txt).
#include <memory>

#include "officebot/lab/kind.hpp"
#include "officebot/render/top_down.hpp"
#include "officebot/trials/offices.hpp"

namespace officebot::render {

/// The top-down figure's options (a legend wide enough for "trial 29 (max): 2 -> 1, 12000 steps, failed").
[[nodiscard]] TopDownOptions trajectory_figure_options();

/// The `trajectory` figure maker (docs/experiments.md §2): keys variant, run | runs, colour_by,
/// metric, title.
[[nodiscard]] std::unique_ptr<lab::FigureMaker> make_trajectory_figure(std::shared_ptr<trials::OfficeCatalogue> offices);

}  // namespace officebot::render
