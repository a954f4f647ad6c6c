#pragma once
/// \file Lighting presets by name (docs/rendering.md, "Lighting presets"): the renderer's meaning
/// of the names an office's `lighting:` key, an experiment or `officebot frames --lighting` gives.
#include <optional>
#include <string>
#include <vector>

#include "officebot/render/scene_renderer.hpp"
#include "officebot/world/office.hpp"

namespace officebot::render {

/// The preset names, in the order docs/rendering.md shows them (world::kLightingPresets).
[[nodiscard]] std::vector<std::string> lighting_preset_names();

/// The preset called `name`; throws std::invalid_argument naming the presets there are.
///  - default:   today's model (per vertex; the golden images);
///  - flat:      unshaded material colours (ambient 1);
///  - lambert:   per pixel, true Lambert from the ceiling and the room lamps, with distance falloff;
///  - headlight: per pixel, a spot light on the camera along the view, the lamps dim, little ambient;
///  - shadows:   lambert with shadow-mapped lamps;
///  - specular:  lambert with white Blinn-Phong highlights (shiny materials);
///  - dim:       today's model with a quarter of every light (ambient, overhead, lamps, lamp bodies).
[[nodiscard]] Lighting lighting_preset(const std::string& name);

/// "black", "white", "default" (nullopt: the preset's own) or "R,G,B" with channels in [0, 1];
/// throws std::invalid_argument saying what was expected.
[[nodiscard]] std::optional<world::Rgb> parse_background(const std::string& text);

/// The office's lighting: its `lighting:` key's preset and background, or the default preset.
[[nodiscard]] Lighting office_lighting(const world::OfficeModel& office);

/// Applies a choice (preset, optional background) the way office_lighting() does.
[[nodiscard]] Lighting lighting_of(const world::LightingChoice& choice);

/// A command line's choice over the office's: `preset` ("" = the office's) and `background`
/// ("" = the office's, else as parse_background). Throws std::invalid_argument for a bad one.
[[nodiscard]] Lighting choose_lighting(const world::OfficeModel& office, const std::string& preset,
                                       const std::string& background);

}  // namespace officebot::render
