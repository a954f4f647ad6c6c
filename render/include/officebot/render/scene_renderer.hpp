#pragma once
/// \file Draws an office (OfficeModel + SceneState) with GL: the one renderer behind the camera
/// and the top-down figure.
#include <cstddef>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "officebot/world/office.hpp"
#include "officebot/world/scene.hpp"

namespace officebot::render {

/// How a frame is shaded (docs/rendering.md, "Lighting presets").
enum class ShadingModel {
  /// Today's model, evaluated per vertex on the CPU when the scene changes (the default; the
  /// golden images are of it). Its terms: ambient, overhead, lamp_*.
  Vertex,
  /// Evaluated per pixel in a fragment shader every frame: every term below, true Lambert.
  Pixel,
};

/// The lighting model (docs/rendering.md). Every diffuse term multiplies the material colour by a
/// grey factor, so a surface keeps its hue; a colour brighter than 1 is scaled down as a whole
/// (hue-preserving clamp) rather than clipped per channel.
///
/// ShadingModel::Vertex (today's model, per vertex on the CPU):
///   colour = albedo * (ambient + overhead * (0.5 + 0.5 n.d)
///                      + sum_lights lamp_gain * intensity * max(n.l, 0) / (1 + (dist / lamp_radius)^2))
///
/// Surfaces are faceted (one normal per face, as the mesh gives it); everything is evaluated per
/// vertex, on the CPU when the scene state changes, and interpolated (per-fragment point lights
/// cost 3x a frame under llvmpipe, and even per-vertex shading in a shader costs 1.4x).
///
/// ShadingModel::Pixel (per fragment, in a GLSL 4.00 shader):
///   colour = albedo * (ambient + overhead * max(n.d, 0) * C(z)
///                      + sum_lights E_i * S_i * max(n.l_i, 0) + H * max(n.v, 0))
///            + specular * (overhead C(z) (n.h_d)^k + sum_lights E_i S_i (n.h_i)^k + H (n.v)^k)
///   C(z) = 1 / (1 + ((ceiling_height - z) / ceiling_radius)^2)   the ceiling's falloff
///   E_i  = lamp_gain * intensity / (1 + (dist / lamp_radius)^2)  a lamp's
///   S_i  = 1, or the lamp's shadow-map test when `shadows`        (0 in shadow, 1 lit, PCF between)
///   H    = headlight * spot(angle off the optical axis) / (1 + (eye distance / headlight_radius)^2)
///   k = shininess; h = the half vector between the light and the eye; white highlights.
struct Lighting {
  float ambient = 0.55f;   ///< light on every surface, whatever its facing
  float overhead = 0.45f;  ///< soft (half-Lambert) light from overhead_direction: floors get all
                           ///< of it, walls about half
  Eigen::Vector3f overhead_direction{0.25f, 0.15f, 1.0f};  ///< towards the light; normalised on use
  float lamp_gain = 0.35f;    ///< an office light of intensity 1, at zero distance, facing it
  float lamp_radius = 0.12f;  ///< metres; at this distance a lamp gives half its gain
  float lamp_emission = 1.0f; ///< a lit lamp's body: its colour times this, unshaded
  float lamp_off = 0.35f;     ///< a dark lamp's body: shaded like a surface, albedo times this
  world::Rgb background{0.30f, 0.30f, 0.32f};  ///< seen above the walls (the office has no ceiling)
  bool cull_back_faces = true;  ///< meshes are closed, counter-clockwise seen from outside
  /// For figures: Static geometry higher than this (walls, furniture) is drawn in raised_colour,
  /// so that walls read as dark outlines from above. Negative: off (the camera's default).
  float raised_height = -1.0f;
  world::Rgb raised_colour{0.30f, 0.30f, 0.30f};

  /// The preset this lighting was made from (lighting_preset(), recorded in datasets).
  std::string preset = "default";
  ShadingModel model = ShadingModel::Vertex;
  // Per-pixel terms (ShadingModel::Pixel only).
  float ceiling_height = 0.10f;  ///< metres: where the overhead light comes from (the walls' top)
  float ceiling_radius = 0.10f;  ///< metres below the ceiling at which its light is halved
  float headlight = 0.0f;        ///< gain of a spot light at the camera along its optical axis (0: none)
  float headlight_radius = 0.30f;///< metres from the camera at which the headlight is halved
  float spot_inner_deg = 12.0f;  ///< full headlight inside this angle off the axis
  float spot_outer_deg = 32.0f;  ///< none outside this angle (smooth between)
  bool shadows = false;          ///< lamps cast shadows (a depth cube map per lamp)
  int shadow_map_size = 256;     ///< texels per cube face edge
  float specular = 0.0f;         ///< white Blinn-Phong highlight gain (0: matte)
  float shininess = 24.0f;       ///< Blinn-Phong exponent

  /// Unshaded material colours (ambient 1, nothing else): what figures use, so that a floor
  /// shows exactly its room colour.
  [[nodiscard]] static Lighting flat();
};

/// Holds an office's meshes in GL buffers (uploaded once) and draws a SceneState:
///  - Static parts in their material colour;
///  - a door's frame in its colour while the door is open, black while it is closed;
///  - a door's panel (black) only while the door is closed;
///  - lamps emissive while their light is on;
///  - objects moved by SceneState::object_motion;
///  - bodies added at run time (SceneState::obstacles: boxes, upright cylinders), shaded like
///    static geometry (never recoloured by Lighting::raised_height), by a second draw call made
///    only when there are any. The label pass (draw_labels) leaves them out.
/// One draw call per frame (two with obstacles). Needs a current GL context at construction, for every call and at
/// destruction: the owner keeps both together.
class SceneRenderer {
 public:
  explicit SceneRenderer(const world::OfficeModel& office, const Lighting& lighting = {});
  ~SceneRenderer();
  SceneRenderer(SceneRenderer&&) noexcept;
  SceneRenderer& operator=(SceneRenderer&&) noexcept;

  /// Clears the bound framebuffer (background colour, depth) and draws `scene` through
  /// `view_projection` (world -> GL clip coordinates). States missing from `scene` (shorter
  /// vectors) take the model's start state: door as loaded, object unmoved, light on.
  /// Projections here put the image's top row at GL row 0, so faces front-facing in the image
  /// are clockwise in GL: `mirrored` = true for those (all of this project's), false for a
  /// conventional GL projection.
  /// Only what changed since the last draw is recomputed and re-uploaded (a door's frame, an
  /// object's vertices; every vertex when a light switches or the lighting changes).
  void draw(const world::SceneState& scene, const Eigen::Matrix4f& view_projection, bool mirrored = true);

  /// Ground truth (render/ground_truth.hpp): clears the bound framebuffer to label 0 and draws
  /// the same geometry as draw() would for `scene` (same positions, panels, culling and depth),
  /// each part as its label id in RGBA bytes (r = low byte, g = high byte), unshaded.
  /// only_door >= 0: only that door's frame (and its panel while closed), for visibility counts.
  /// Its GL objects are made at the first call: a renderer that never draws labels pays nothing.
  void draw_labels(const world::SceneState& scene, const Eigen::Matrix4f& view_projection, bool mirrored = true,
                   int only_door = -1);

  [[nodiscard]] const Lighting& lighting() const noexcept;
  void set_lighting(const Lighting& lighting);
  /// The model's start state: doors as loaded, objects unmoved, lights on.
  [[nodiscard]] world::SceneState start_state() const;
  [[nodiscard]] std::size_t triangle_count() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace officebot::render
