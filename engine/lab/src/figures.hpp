#pragma once
// Drawing a figure spec: the lab's own types through charts.hpp, others through a FigureMaker.
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "officebot/lab/kind.hpp"
#include "officebot/lab/spec.hpp"

namespace officebot::lab::detail {

/// The trial a timeline / trace figure shows: options.run = index | min | median | max (by
/// options.metric, default steps; default median). nullptr when the variant has no trials.
const nlohmann::json* representative(const FigureSpec& f, const std::vector<const nlohmann::json*>& trials);

/// Writes the figure's PNG at `png`; throws std::runtime_error with a message for the report.
void draw_figure(const FigureSpec& f, const FigureInput& input, const Registry& registry,
                 const std::filesystem::path& png);

}  // namespace officebot::lab::detail
