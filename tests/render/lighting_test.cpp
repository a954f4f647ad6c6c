// Lighting presets (render/lighting.hpp, docs/rendering.md): every preset renders through OSMesa
// and differs from the default the way it should, measured on real frames of the built-in office.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "officebot/core/error.hpp"
#include "officebot/render/camera.hpp"
#include "officebot/render/lighting.hpp"
#include "render/render_support.hpp"

namespace officebot::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 160x120, 60 degrees: the robot's camera.
robot::CameraIntrinsics intrinsics() { return {}; }

// The golden frame's view: the corridor's west part looking east, 8 degrees left; door 4 closed.
Eigen::Isometry3d corridor_view() {
  const double heading = 8.0 * kPi / 180.0;
  return test::camera_pose({0.35, 0.58, 0.03}, {std::cos(heading), std::sin(heading)});
}

world::SceneState door4_closed(OsmesaCamera& camera) {
  world::SceneState scene = camera.renderer().start_state();
  for (std::size_t i = 0; i < test::builtin_office().doors.size(); ++i)
    if (test::builtin_office().doors[i].room == 4) scene.door_open[i] = false;
  return scene;
}

LabelledFrame render(const Lighting& lighting, const Eigen::Isometry3d& pose = corridor_view()) {
  OsmesaCamera camera(test::builtin_office(), lighting);
  LabelledFrame frame;
  camera.capture_labelled(door4_closed(camera), pose, intrinsics(), frame);
  return frame;
}

double brightness(const std::uint8_t* p) { return std::max({p[0], p[1], p[2]}) / 255.0; }

// Mean HSV value over the pixels that show geometry (label not None).
double mean_value_of_geometry(const LabelledFrame& f) {
  double sum = 0;
  long n = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x)
      if (label_class(f.label(x, y)) != LabelClass::None) sum += brightness(f.colour.at(x, y)), ++n;
  return n ? sum / n : 0;
}

double mean_abs_difference(const Image& a, const Image& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) sum += std::abs(int(a.rgb[i]) - int(b.rgb[i]));
  return sum / static_cast<double>(a.rgb.size());
}

TEST(LightingPresets, EveryNameTheLoaderAcceptsIsAPreset) {
  const std::vector<std::string> names = lighting_preset_names();
  ASSERT_EQ(names.size(), 7u);
  for (const auto& n : names) EXPECT_EQ(lighting_preset(n).preset, n);
  EXPECT_THROW((void)lighting_preset("sunny"), std::invalid_argument);
  try {
    (void)lighting_preset("sunny");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expected one of default, flat, lambert"), std::string::npos) << e.what();
  }
  EXPECT_EQ(parse_background("black")->r, 0.0f);
  EXPECT_FLOAT_EQ(parse_background("0.1,0.2,0.3")->b, 0.3f);
  EXPECT_FALSE(parse_background("default").has_value());
  EXPECT_THROW((void)parse_background("0.1,0.2"), std::invalid_argument);
  EXPECT_THROW((void)parse_background("0.1,0.2,1.5"), std::invalid_argument);
}

// The default preset is today's model exactly: the same bytes as a camera with Lighting{}.
TEST(LightingPresets, DefaultIsTodaysModelByteForByte) {
  const LabelledFrame a = render(Lighting{});
  const LabelledFrame b = render(lighting_preset("default"));
  EXPECT_EQ(a.colour.rgb, b.colour.rgb);
}

// Every other preset changes the frame (mean |difference| over channels, 0..255).
TEST(LightingPresets, EveryPresetRendersAndDiffersFromTheDefault) {
  const LabelledFrame base = render(Lighting{});
  for (const auto& name : lighting_preset_names()) {
    if (name == "default") continue;
    const LabelledFrame f = render(lighting_preset(name));
    ASSERT_EQ(f.colour.rgb.size(), base.colour.rgb.size());
    EXPECT_EQ(f.labels, base.labels) << name << ": the geometry must not change with the light";
    EXPECT_GT(mean_abs_difference(f.colour, base.colour), 3.0) << name;
  }
}

// dim: a quarter of every light of today's model, so the geometry's mean brightness is a
// quarter of the default's. Measured 0.25x; the tolerance covers byte rounding and the default's
// few hue-clamped (over-bright) pixels.
TEST(LightingPresets, DimIsAQuarterOfTheDefault) {
  const double full = mean_value_of_geometry(render(Lighting{}));
  const double dim = mean_value_of_geometry(render(lighting_preset("dim")));
  ASSERT_GT(full, 0.2);
  RecordProperty("dim_over_default_x1000", static_cast<int>(std::lround(1000 * dim / full)));
  EXPECT_NEAR(dim / full, 0.25, 0.01);
}

// A black background: every pixel above the walls (nothing drawn) is exactly 0, and there are
// many of them in this view.
TEST(LightingPresets, BlackBackgroundLeavesNothingAboveTheWalls) {
  Lighting l = lighting_preset("lambert");
  l.background = *parse_background("black");
  const LabelledFrame f = render(l);
  long above = 0, nonzero = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x)
      if (label_class(f.label(x, y)) == LabelClass::None) {
        ++above;
        const auto* p = f.colour.at(x, y);
        nonzero += (p[0] | p[1] | p[2]) != 0;
      }
  RecordProperty("above", static_cast<int>(above));
  EXPECT_GT(above, 1000);
  EXPECT_EQ(nonzero, 0);
}

// lambert, per pixel: every corridor floor pixel equals the model worked on the CPU at its world
// point (from the depth buffer): albedo x (ambient + overhead max(n.d, 0) C(0) + the lamps'
// Lambert terms with distance falloff), hue-preserving clamp. At most 2 levels off (floats).
TEST(LightingPresets, LambertMatchesTheModelAtEveryFloorPixel) {
  const Lighting l = lighting_preset("lambert");
  const LabelledFrame f = render(l);
  const auto& office = test::builtin_office();
  const world::Rgb albedo = office.corridor_colour;
  const Eigen::Isometry3d pose = corridor_view();
  const robot::CameraIntrinsics in = intrinsics();
  const double focal = 0.5 * in.width / std::tan(0.5 * in.horizontal_fov);
  const Eigen::Vector3d d = l.overhead_direction.cast<double>().normalized();
  const double below = l.ceiling_height / l.ceiling_radius;
  int checked = 0, worst = 0;
  for (int y = 0; y < f.height(); ++y)
    for (int x = 0; x < f.width(); ++x) {
      if (f.label(x, y) != make_label(LabelClass::Floor, 0)) continue;
      const double X = f.depth_at(x, y);
      const Eigen::Vector3d cam(X, -(x + 0.5 - 0.5 * in.width) * X / focal, -(y + 0.5 - 0.5 * in.height) * X / focal);
      const Eigen::Vector3d p = pose * cam;
      double gain = l.ambient + l.overhead * std::max(d.z(), 0.0) / (1.0 + below * below);
      for (const auto& light : office.lights) {
        const Eigen::Vector3d to = light.position - p;
        gain += l.lamp_gain * light.intensity * std::max(to.normalized().z(), 0.0) /
                (1.0 + to.squaredNorm() / (l.lamp_radius * l.lamp_radius));
      }
      const double c[3] = {albedo.r * gain, albedo.g * gain, albedo.b * gain};
      const double peak = std::max({c[0], c[1], c[2], 1.0});
      const auto* px = f.colour.at(x, y);
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(int(std::lround(c[k] / peak * 255.0)) - int(px[k])));
      ++checked;
    }
  RecordProperty("checked", checked);
  RecordProperty("worst", worst);
  EXPECT_GT(checked, 3000);
  EXPECT_LE(worst, 2);
}

// headlight: a spot on the camera lights what is ahead; a wall seen head-on is brighter at the
// image's centre than at its sides. From the corridor's middle facing south (rooms 3 and 4's wall,
// 15 cm away): mean brightness of wall pixels in the centre fifth of the columns against the
// outer fifths. Measured 2.58; the default model is flat across the wall (1.000).
TEST(LightingPresets, HeadlightIsBrighterAtTheCentreThanAtTheEdges) {
  const Eigen::Isometry3d pose = test::camera_pose({0.62, 0.60, 0.045}, {0.0, -1.0});
  auto centre_over_edges = [&](const LabelledFrame& f) {
    double centre = 0, edges = 0;
    long nc = 0, ne = 0;
    for (int y = 0; y < f.height(); ++y)
      for (int x = 0; x < f.width(); ++x) {
        if (label_class(f.label(x, y)) != LabelClass::Static) continue;
        const double v = brightness(f.colour.at(x, y));
        if (x >= 2 * f.width() / 5 && x < 3 * f.width() / 5) centre += v, ++nc;
        if (x < f.width() / 5 || x >= 4 * f.width() / 5) edges += v, ++ne;
      }
    EXPECT_GT(nc, 200);
    EXPECT_GT(ne, 200);
    return (centre / std::max(nc, 1L)) / std::max(edges / std::max(ne, 1L), 1e-9);
  };
  const double flat_ratio = centre_over_edges(render(Lighting{}, pose));
  const double head_ratio = centre_over_edges(render(lighting_preset("headlight"), pose));
  RecordProperty("default_x1000", static_cast<int>(std::lround(1000 * flat_ratio)));
  RecordProperty("headlight_x1000", static_cast<int>(std::lround(1000 * head_ratio)));
  EXPECT_NEAR(flat_ratio, 1.0, 0.05);
  EXPECT_GT(head_ratio, 2.0);
}

// shadows: the same light with each lamp's light stopped by what stands between it and the
// surface. Against the same preset with shadows off: no pixel gets brighter (at most 1 level of
// filtering), and in the corridor many pixels get darker (the rooms' lamps no longer shine
// through the walls; their light reaches the corridor only through the doorways). Measured:
// 7,544 of 8,298 floor pixels 5 levels or more darker.
TEST(LightingPresets, ShadowsOnlyTakeLightAway) {
  Lighting unshadowed = lighting_preset("shadows");
  unshadowed.shadows = false;
  const LabelledFrame lit = render(unshadowed);
  const LabelledFrame shaded = render(lighting_preset("shadows"));
  long brighter = 0, darker_floor = 0, floor = 0;
  for (int y = 0; y < lit.height(); ++y)
    for (int x = 0; x < lit.width(); ++x) {
      const int diff = int(brightness(shaded.colour.at(x, y)) * 255) - int(brightness(lit.colour.at(x, y)) * 255);
      brighter += diff > 1;
      if (label_class(lit.label(x, y)) != LabelClass::Floor) continue;
      ++floor;
      darker_floor += diff <= -5;
    }
  RecordProperty("darker_floor", static_cast<int>(darker_floor));
  RecordProperty("floor", static_cast<int>(floor));
  EXPECT_EQ(brighter, 0);
  EXPECT_GT(darker_floor, floor / 2) << "of " << floor << " floor pixels";
}

// specular: white highlights only add light (never darker than the same light matte, by the
// clamp's algebra), and in room 1 looking towards its lamp the wall and floor gain a lot
// (measured: 16,954 channel values 30 levels or more brighter).
TEST(LightingPresets, SpecularAddsHighlights) {
  const Eigen::Isometry3d pose = test::camera_pose({0.42, 0.98, 0.045}, {-1.0, 0.1});
  Lighting matte_light = lighting_preset("specular");
  matte_light.specular = 0;
  const LabelledFrame matte = render(matte_light, pose);
  const LabelledFrame shiny = render(lighting_preset("specular"), pose);
  long darker = 0, highlights = 0;
  for (std::size_t i = 0; i < matte.colour.rgb.size(); ++i) {
    const int diff = int(shiny.colour.rgb[i]) - int(matte.colour.rgb[i]);
    darker += diff < -1;
    highlights += diff >= 30;
  }
  RecordProperty("highlights", static_cast<int>(highlights));
  EXPECT_EQ(darker, 0);
  EXPECT_GT(highlights, 5000);
}

// The office's `lighting:` key: a camera made from the office alone uses it; an unknown preset
// is refused with the file, the line and the names expected.
TEST(LightingPresets, OfficeKeySelectsThePresetAndTheLoaderRefusesAnUnknownOne) {
  const std::string base = test::read_file(test::asset("office/office.yaml"));
  const auto folder = test::asset("office");
  const world::OfficeModel shadows =
      world::parse_office(base + "lighting: {preset: shadows, background: [0, 0, 0]}\n", "lit.yaml", folder);
  EXPECT_EQ(shadows.lighting.preset, "shadows");
  const Lighting l = office_lighting(shadows);
  EXPECT_TRUE(l.shadows);
  EXPECT_EQ(l.background.r + l.background.g + l.background.b, 0.0f);
  OsmesaCamera camera(shadows);
  EXPECT_EQ(camera.renderer().lighting().preset, "shadows");
  EXPECT_EQ(world::parse_office(base + "lighting: dim\n", "dim.yaml", folder).lighting.preset, "dim");
  EXPECT_EQ(world::parse_office(base, "plain.yaml", folder).lighting.preset, "default");
  const int line = static_cast<int>(std::count(base.begin(), base.end(), '\n')) + 1;
  try {
    (void)world::parse_office(base + "lighting: sunny\n", "bad.yaml", folder);
    ADD_FAILURE() << "an unknown preset was accepted";
  } catch (const LoadError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.yaml:" + std::to_string(line)), std::string::npos) << what;
    EXPECT_NE(what.find("unknown lighting preset 'sunny' (expected one of default, flat, lambert, headlight, shadows, "
                        "specular, dim)"),
              std::string::npos)
        << what;
  }
  EXPECT_THROW((void)world::parse_office(base + "lighting: {preset: dim, colour: [0, 0, 0]}\n", "bad.yaml", folder), LoadError);
}

}  // namespace
}  // namespace officebot::render
