#include "officebot/render/lighting.hpp"

#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace officebot::render {
namespace {

// The per-pixel base every per-pixel preset starts from: little ambient, true Lambert from the
// ceiling (falling off below it) and stronger lamps, so that the lamps' pools and the shaded
// faces show (and, with shadows, the walls' shadows of them on the corridor's floor).
Lighting pixel_base(const char* name) {
  Lighting l;
  l.preset = name;
  l.model = ShadingModel::Pixel;
  l.ambient = 0.2f;
  l.overhead = 0.6f;
  l.lamp_gain = 1.0f;
  l.lamp_radius = 0.25f;
  return l;
}

}  // namespace

std::vector<std::string> lighting_preset_names() {
  std::vector<std::string> names;
  for (const char* n : world::kLightingPresets) names.emplace_back(n);
  return names;
}

Lighting lighting_preset(const std::string& name) {
  if (name == "default") return Lighting{};
  if (name == "flat") return Lighting::flat();
  if (name == "lambert") return pixel_base("lambert");
  if (name == "headlight") {
    // Light that falls mostly along the view, as many renderers' default: the spot on the
    // camera, the room lamps still on, little else.
    Lighting l = pixel_base("headlight");
    l.ambient = 0.08f;
    l.overhead = 0.0f;
    l.lamp_gain = 0.35f;
    l.headlight = 1.6f;
    return l;
  }
  if (name == "shadows") {
    Lighting l = pixel_base("shadows");
    l.shadows = true;
    return l;
  }
  if (name == "specular") {
    Lighting l = pixel_base("specular");
    l.specular = 0.6f;
    l.shininess = 8.0f;
    return l;
  }
  if (name == "dim") {
    // A quarter of every light of today's model; the background (not a light) is unchanged.
    Lighting l;
    l.preset = "dim";
    l.ambient *= 0.25f;
    l.overhead *= 0.25f;
    l.lamp_gain *= 0.25f;
    l.lamp_emission *= 0.25f;
    return l;
  }
  std::string names;
  for (const auto& n : lighting_preset_names()) names += (names.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown lighting preset '" + name + "' (expected one of " + names + ")");
}

std::optional<world::Rgb> parse_background(const std::string& text) {
  if (text == "default") return std::nullopt;
  if (text == "black") return world::Rgb{0, 0, 0};
  if (text == "white") return world::Rgb{1, 1, 1};
  std::stringstream in(text);
  float c[3];
  std::string cell;
  int n = 0;
  while (std::getline(in, cell, ',')) {
    char* end = nullptr;
    const float v = n < 3 ? std::strtof(cell.c_str(), &end) : 0.0f;
    if (n >= 3 || cell.empty() || end == nullptr || *end != '\0' || !(v >= 0.0f && v <= 1.0f))
      throw std::invalid_argument("background '" + text + "': expected black, white, default or R,G,B with channels in [0, 1]");
    c[n++] = v;
  }
  if (n != 3) throw std::invalid_argument("background '" + text + "': expected black, white, default or R,G,B with channels in [0, 1]");
  return world::Rgb{c[0], c[1], c[2]};
}

Lighting lighting_of(const world::LightingChoice& choice) {
  Lighting l = lighting_preset(choice.preset);
  if (choice.background) l.background = *choice.background;
  return l;
}

Lighting office_lighting(const world::OfficeModel& office) { return lighting_of(office.lighting); }

Lighting choose_lighting(const world::OfficeModel& office, const std::string& preset, const std::string& background) {
  world::LightingChoice choice = office.lighting;
  if (!preset.empty()) choice.preset = preset;  // the office's background stays unless given
  if (!background.empty()) choice.background = parse_background(background);
  return lighting_of(choice);
}

}  // namespace officebot::render
