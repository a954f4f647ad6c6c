#include "officebot/render/scene_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "officebot/render/gl_api.hpp"
#include "officebot/render/gl_objects.hpp"
#include "officebot/render/ground_truth.hpp"

namespace officebot::render {
namespace {

// Why the shading is done here on the CPU and not in a shader: under llvmpipe a vertex shader
// that lights, indexes uniform arrays by door/object and branches per kind made a 160x120 frame
// 1.45x a bare draw of the same meshes. What the shading depends on (doors, lights, object
// poses, lighting) changes rarely, so each vertex's colour is computed when it changes and the
// GPU side is exactly a bare draw plus one colour attribute: one call, a two-line shader.

// What a vertex belongs to: decides its colour and whether it is drawn.
enum class Kind : std::uint8_t { Static, DoorFrame, DoorPanel, Lamp, Object, Obstacle };

// 16 bytes per vertex on the GL side: final position and final colour.
struct GpuVertex {
  float position[3];
  std::uint8_t colour[4];
};
static_assert(sizeof(GpuVertex) == 16);

// Attributes 0 (position) and 1 (normalised RGBA colour) of GpuVertex, read from the array buffer
// bound now, into the vertex array bound now: the office mesh and the run-time obstacles alike.
void point_attributes_at_gpu_vertices() {
  const auto stride = static_cast<GLsizei>(sizeof(GpuVertex));
  gl->EnableVertexAttribArray(0);
  gl->VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(GpuVertex, position)));
  gl->EnableVertexAttribArray(1);
  gl->VertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<const void*>(offsetof(GpuVertex, colour)));
}

constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_colour;
uniform mat4 u_view_projection;
out vec3 v_colour;
void main() {
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  v_colour = a_colour.rgb;
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 v_colour;
out vec4 o_colour;
void main() { o_colour = vec4(v_colour, 1.0); }
)";

// The per-pixel path (ShadingModel::Pixel, docs/rendering.md): the colour attribute carries the
// surface's albedo as the scene state makes it (closed doors black, a dark lamp dimmed; alpha 0 for
// a lit lamp's body, drawn as is), a second attribute its normal; the fragment shader lights it.
constexpr const char* kPixelVertexShader = R"(#version 400 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_albedo;
layout(location = 2) in vec3 a_normal;
uniform mat4 u_view_projection;
out vec3 v_position;
out vec3 v_normal;
out vec4 v_albedo;
void main() {
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  v_position = a_position;
  v_normal = a_normal;
  v_albedo = a_albedo;
}
)";

constexpr int kMaxPixelLamps = 32;

// Compiled with "#define SHADOWS" for shadow-mapped lamps (the sampler exists only then) and
// "#define LAMP_COUNT n", the office's number of lights.
constexpr const char* kPixelFragmentShader = R"(
in vec3 v_position;
in vec3 v_normal;
in vec4 v_albedo;
uniform float u_ambient, u_overhead, u_ceiling_height, u_ceiling_radius;
uniform vec3 u_overhead_direction;
uniform vec4 u_lamps[LAMP_COUNT > 0 ? LAMP_COUNT : 1];  // position, lamp_gain * intensity (0 while off)
uniform float u_lamp_radius;
uniform vec4 u_eye;        // w = 1: the eye's position; w = 0: no eye (orthographic), xyz towards the viewer
uniform vec3 u_forward;    // the optical axis
uniform float u_headlight, u_headlight_radius, u_spot_inner, u_spot_outer;  // spot: cosines
uniform float u_specular, u_shininess;
#ifdef SHADOWS
uniform samplerCubeArrayShadow u_shadow_map;
uniform float u_shadow_far, u_shadow_texel;
#endif
out vec4 o_colour;
void main() {
  if (v_albedo.a < 0.5) {  // a lit lamp's body: emissive
    o_colour = vec4(v_albedo.rgb, 1.0);
    return;
  }
  vec3 n = normalize(v_normal);
  vec3 view = u_eye.w > 0.5 ? normalize(u_eye.xyz - v_position) : normalize(u_eye.xyz);
  float diffuse = u_ambient;
  float highlight = 0.0;
  // The ceiling: Lambert from overhead_direction, falling off below the ceiling.
  float below = max(u_ceiling_height - v_position.z, 0.0) / u_ceiling_radius;
  float ceiling = u_overhead / (1.0 + below * below);
  float nd = max(dot(n, u_overhead_direction), 0.0);
  diffuse += ceiling * nd;
  bool shiny = u_specular > 0.0;  // uniform: highlights cost nothing in the matte presets
  if (shiny) highlight += ceiling * float(nd > 0.0) * pow(max(dot(n, normalize(u_overhead_direction + view)), 0.0), u_shininess);
  float inv_r2 = 1.0 / (u_lamp_radius * u_lamp_radius);
  for (int i = 0; i < LAMP_COUNT; ++i) {  // a constant: the loop unrolls
    vec3 d = u_lamps[i].xyz - v_position;
    float d2 = max(dot(d, d), 1e-8);
    vec3 l = d * inversesqrt(d2);
    float nl = max(dot(n, l), 0.0);
    float e = u_lamps[i].w / (1.0 + d2 * inv_r2);
#ifdef SHADOWS
    // Normal offset (1.5 texels at this distance) against acne; 2x2 PCF from the linear filter.
    vec3 q = v_position + n * (1.5 * u_shadow_texel * sqrt(d2)) - u_lamps[i].xyz;
    e *= texture(u_shadow_map, vec4(q, float(i)), length(q) / u_shadow_far - 0.0005);
#endif
    diffuse += e * nl;
    if (shiny) highlight += e * float(nl > 0.0) * pow(max(dot(n, normalize(l + view)), 0.0), u_shininess);
  }
  if (u_headlight > 0.0 && u_eye.w > 0.5) {
    vec3 d = u_eye.xyz - v_position;
    float d2 = max(dot(d, d), 1e-8);
    vec3 l = d * inversesqrt(d2);
    float spot = smoothstep(u_spot_outer, u_spot_inner, dot(-l, u_forward));
    float e = u_headlight * spot / (1.0 + d2 / (u_headlight_radius * u_headlight_radius));
    float nl = max(dot(n, l), 0.0);
    diffuse += e * nl;
    if (shiny) highlight += e * float(nl > 0.0) * pow(nl, u_shininess);
  }
  vec3 c = v_albedo.rgb * diffuse + vec3(u_specular * highlight);
  float peak = max(max(c.r, c.g), max(c.b, 1.0));
  o_colour = vec4(c / peak, 1.0);
}
)";

// The shadow pass: each lamp's distance to the nearest caster into six faces of a depth cube map.
constexpr const char* kShadowVertexShader = R"(#version 400 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_light_view_projection;
out vec3 v_position;
void main() {
  gl_Position = u_light_view_projection * vec4(a_position, 1.0);
  v_position = a_position;
}
)";

constexpr const char* kShadowFragmentShader = R"(#version 400 core
in vec3 v_position;
uniform vec3 u_light;
uniform float u_far;
void main() { gl_FragDepth = length(v_position - u_light) / u_far; }
)";

// A GL-convention look-at (eye at `eye`, looking at `eye + forward`).
Eigen::Matrix4f look_at(const Eigen::Vector3f& eye, const Eigen::Vector3f& forward, const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = forward.normalized();
  const Eigen::Vector3f side = f.cross(up).normalized();
  const Eigen::Vector3f u = side.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = side.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -side.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

// The label pass: position from the scene's vertex buffer, a 16-bit label per vertex (flat),
// written as bytes (r = low, g = high) so that an RGBA8 target and its read-back carry it.
constexpr const char* kLabelVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in uint a_label;
uniform mat4 u_view_projection;
flat out uint v_label;
void main() {
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  v_label = a_label;
}
)";

constexpr const char* kLabelFragmentShader = R"(#version 330 core
flat in uint v_label;
out vec4 o_colour;
void main() { o_colour = vec4(float(v_label & 255u), float(v_label >> 8u), 0.0, 255.0) / 255.0; }
)";

std::uint8_t to_byte(float v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }

Kind kind_of(world::PartRole role) {
  switch (role) {
    case world::PartRole::Static: return Kind::Static;
    case world::PartRole::DoorFrame: return Kind::DoorFrame;
    case world::PartRole::DoorPanel: return Kind::DoorPanel;
    case world::PartRole::Lamp: return Kind::Lamp;
    case world::PartRole::Object: return Kind::Object;
  }
  return Kind::Static;
}

// One mesh part's vertices and indices in the shared buffers.
struct Range {
  Kind kind = Kind::Static;
  int owner = -1;
  world::Rgb albedo;
  std::uint32_t first_vertex = 0, vertex_count = 0;
  std::vector<std::uint32_t> indices;  // into the shared vertex buffer
};

// Triangles of a body added at run time (world::SceneObstacle), counter-clockwise seen from
// outside like the office's meshes: positions and normals in the office frame, three per triangle.
void tessellate(const world::SceneObstacle& o, std::vector<Eigen::Vector3f>& p, std::vector<Eigen::Vector3f>& n) {
  const Eigen::Matrix3d rot = o.pose.linear();
  const Eigen::Vector3d c = o.pose.translation();
  const Eigen::Vector3d& e = o.half_extents;
  const auto put = [&](const Eigen::Vector3d& local, const Eigen::Vector3d& normal) {
    p.emplace_back((rot * local + c).cast<float>());
    n.emplace_back((rot * normal).cast<float>());
  };
  if (o.shape == world::SceneObstacle::Shape::Box) {
    // Each face: outward normal and two tangents u, v with u x v = normal.
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX() * e.x(), y = Eigen::Vector3d::UnitY() * e.y(),
                          z = Eigen::Vector3d::UnitZ() * e.z();
    const std::array<std::array<Eigen::Vector3d, 3>, 6> faces{{{x, y, z}, {-x, z, y}, {y, z, x}, {-y, x, z}, {z, x, y}, {-z, y, x}}};
    for (const auto& [f, u, v] : faces) {
      const Eigen::Vector3d normal = f.normalized();
      for (const Eigen::Vector3d& corner : {Eigen::Vector3d(f - u - v), Eigen::Vector3d(f + u - v), Eigen::Vector3d(f + u + v),
                                            Eigen::Vector3d(f - u - v), Eigen::Vector3d(f + u + v), Eigen::Vector3d(f - u + v)}) {
        put(corner, normal);
      }
    }
    return;
  }
  // An upright cylinder: 24 side quads with radial normals, and the two caps.
  constexpr int kSegments = 24;
  const double r = e.x(), h = e.z();
  for (int i = 0; i < kSegments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / kSegments, a1 = 2.0 * std::numbers::pi * (i + 1) / kSegments;
    const Eigen::Vector3d d0(std::cos(a0), std::sin(a0), 0), d1(std::cos(a1), std::sin(a1), 0);
    const Eigen::Vector3d b0 = r * d0 - Eigen::Vector3d(0, 0, h), b1 = r * d1 - Eigen::Vector3d(0, 0, h);
    const Eigen::Vector3d t0 = r * d0 + Eigen::Vector3d(0, 0, h), t1 = r * d1 + Eigen::Vector3d(0, 0, h);
    put(b0, d0), put(b1, d1), put(t1, d1);
    put(b0, d0), put(t1, d1), put(t0, d0);
    put(Eigen::Vector3d(0, 0, h), Eigen::Vector3d::UnitZ()), put(t0, Eigen::Vector3d::UnitZ()), put(t1, Eigen::Vector3d::UnitZ());
    put(Eigen::Vector3d(0, 0, -h), -Eigen::Vector3d::UnitZ()), put(b1, -Eigen::Vector3d::UnitZ()), put(b0, -Eigen::Vector3d::UnitZ());
  }
}

// The effective state of the scene as last drawn (SceneState with its gaps filled in).
struct DrawnState {
  std::vector<char> door_open;
  std::vector<char> light_on;
  std::vector<Eigen::Matrix4d> object_motion;
};

}  // namespace

Lighting Lighting::flat() {
  Lighting l;
  l.preset = "flat";
  l.ambient = 1.0f;
  l.overhead = 0.0f;
  l.lamp_gain = 0.0f;
  return l;
}

struct SceneRenderer::Impl {
  Lighting lighting;
  Eigen::Vector3f overhead_direction = Eigen::Vector3f::UnitZ();

  // The model's geometry at rest (office frame), one entry per vertex.
  std::vector<Eigen::Vector3f> rest_position, rest_normal;
  std::vector<Range> ranges;
  std::vector<std::vector<std::size_t>> object_ranges;  // per object: its ranges
  std::vector<std::vector<std::size_t>> door_ranges;    // per door: its frame and panel ranges

  std::vector<char> door_start_open;
  std::vector<Eigen::Vector4f> lights;  // position, intensity

  // CPU copies of what GL holds.
  std::vector<GpuVertex> vertices;
  std::vector<std::uint32_t> indices;  // always-drawn parts first, then closed doors' panels
  std::size_t fixed_index_count = 0;
  std::size_t triangles = 0;

  DrawnState drawn;
  bool all_dirty = true;

  // Label pass (made at the first draw_labels): a label per vertex, its own VAO over the shared
  // position buffer and index buffer, and a second VAO with a small index buffer for one door.
  std::vector<std::uint16_t> vertex_label;
  Program label_program;
  GLint u_label_view_projection = -1;
  VertexArray label_vao, alone_vao;
  Buffer label_buffer, alone_index_buffer;
  std::vector<std::uint32_t> alone_indices;

  // Bodies added at run time (SceneState::obstacles): tessellated and shaded at every draw that
  // has any (a few hundred vertices), drawn by a second call from their own buffer, made at the
  // first such draw. The label pass leaves them out.
  VertexArray obstacle_vao;
  Buffer obstacle_buffer;
  std::vector<GpuVertex> obstacle_vertices;
  std::vector<Eigen::Vector3f> obstacle_p, obstacle_n;

  Program program;
  GLint u_view_projection = -1;
  VertexArray vao;
  Buffer vertex_buffer, index_buffer;
  GLsizei draw_count = 0;

  // The per-pixel path (made when a Pixel lighting is first set): the same vertex buffer (its
  // colour then the surface's albedo), a normal per vertex, the program of the lighting's variant.
  bool pixel = false;
  std::vector<Eigen::Vector3f> normal_now;  // per vertex, objects' turned with them
  std::vector<Eigen::Vector3f> obstacle_normals;
  Program pixel_program;
  bool pixel_program_shadows = false;
  struct {
    GLint view_projection, ambient, overhead, ceiling_height, ceiling_radius, overhead_direction, lamps,
        lamp_radius, eye, forward, headlight, headlight_radius, spot_inner, spot_outer, specular, shininess, shadow_map,
        shadow_far, shadow_texel;
  } pu{};
  VertexArray pixel_vao, obstacle_pixel_vao;
  Buffer normal_buffer, obstacle_normal_buffer;

  // Shadow maps (Lighting::shadows): a depth cube map per lamp in one cube-map array, redrawn
  // only when what casts shadows changed (doors, objects, lights, run-time bodies).
  Program shadow_program;
  GLint su_view_projection = -1, su_light = -1, su_far = -1;
  VertexArray shadow_vao;
  Buffer shadow_index_buffer;
  std::vector<std::uint32_t> caster_fixed, shadow_indices;  // every part but lamps and panels; + closed panels
  Texture shadow_map;
  Framebuffer shadow_fbo;
  int shadow_size = 0;
  float shadow_far = 1.0f;
  bool shadows_dirty = true;

  // Eq.: albedo * (ambient + overhead (0.5 + 0.5 n.d) + sum lamp_gain I max(n.l, 0) / (1 + d^2/r^2)),
  // hue-preserving clamp (docs/rendering.md).
  [[nodiscard]] world::Rgb shade(const Range& r, const Eigen::Vector3f& p, const Eigen::Vector3f& n) const {
    world::Rgb albedo = r.albedo;
    if (r.kind == Kind::Static && lighting.raised_height >= 0.0f && p.z() > lighting.raised_height)
      albedo = lighting.raised_colour;
    if (r.kind == Kind::DoorFrame || r.kind == Kind::DoorPanel) {
      if (!drawn.door_open[static_cast<std::size_t>(r.owner)]) return {0, 0, 0};  // closed doors are black
    }
    float gain = 0;
    if (r.kind == Kind::Lamp && drawn.light_on[static_cast<std::size_t>(r.owner)]) {
      gain = lighting.lamp_emission;  // emissive, unshaded
    } else {
      if (r.kind == Kind::Lamp) albedo = {albedo.r * lighting.lamp_off, albedo.g * lighting.lamp_off, albedo.b * lighting.lamp_off};
      gain = lighting.ambient + lighting.overhead * (0.5f + 0.5f * n.dot(overhead_direction));
      if (lighting.lamp_gain > 0) {
        const float inv_r2 = 1.0f / (lighting.lamp_radius * lighting.lamp_radius);
        for (std::size_t i = 0; i < lights.size(); ++i) {
          if (!drawn.light_on[i]) continue;
          const Eigen::Vector3f d = lights[i].head<3>() - p;
          const float d2 = std::max(d.squaredNorm(), 1e-8f);
          gain += lighting.lamp_gain * lights[i].w() * std::max(n.dot(d), 0.0f) / std::sqrt(d2) / (1.0f + d2 * inv_r2);
        }
      }
    }
    world::Rgb c{albedo.r * gain, albedo.g * gain, albedo.b * gain};
    const float peak = std::max({c.r, c.g, c.b, 1.0f});
    return {c.r / peak, c.g / peak, c.b / peak};
  }

  // The per-pixel path's vertex colour: the surface's albedo as the scene state makes it, alpha 0
  // for a lit lamp's body (emissive: drawn as is).
  [[nodiscard]] std::array<std::uint8_t, 4> surface(const Range& r, const Eigen::Vector3f& p) const {
    world::Rgb albedo = r.albedo;
    if (r.kind == Kind::Static && lighting.raised_height >= 0.0f && p.z() > lighting.raised_height)
      albedo = lighting.raised_colour;
    if ((r.kind == Kind::DoorFrame || r.kind == Kind::DoorPanel) && !drawn.door_open[static_cast<std::size_t>(r.owner)])
      return {0, 0, 0, 255};  // closed doors are black
    if (r.kind == Kind::Lamp) {
      const bool on = drawn.light_on[static_cast<std::size_t>(r.owner)] != 0;
      const float k = on ? lighting.lamp_emission : lighting.lamp_off;
      world::Rgb c{albedo.r * k, albedo.g * k, albedo.b * k};
      const float peak = std::max({c.r, c.g, c.b, 1.0f});
      return {to_byte(c.r / peak), to_byte(c.g / peak), to_byte(c.b / peak), static_cast<std::uint8_t>(on ? 0 : 255)};
    }
    return {to_byte(albedo.r), to_byte(albedo.g), to_byte(albedo.b), 255};
  }

  // Colour of one vertex for the current model.
  void colour_vertex(const Range& r, const Eigen::Vector3f& p, const Eigen::Vector3f& n, GpuVertex& g) const {
    if (pixel) {
      const auto c = surface(r, p);
      for (int k = 0; k < 4; ++k) g.colour[k] = c[static_cast<std::size_t>(k)];
      return;
    }
    const world::Rgb c = shade(r, p, n);
    g.colour[0] = to_byte(c.r);
    g.colour[1] = to_byte(c.g);
    g.colour[2] = to_byte(c.b);
    g.colour[3] = 255;
  }

  // The obstacles' vertices, shaded like static geometry (after sync: the lights as drawn).
  void build_obstacles(const std::vector<world::SceneObstacle>& obstacles) {
    obstacle_vertices.clear();
    obstacle_normals.clear();
    for (const auto& o : obstacles) {
      obstacle_p.clear();
      obstacle_n.clear();
      tessellate(o, obstacle_p, obstacle_n);
      Range r;
      r.kind = Kind::Obstacle;
      r.albedo = o.colour;
      for (std::size_t v = 0; v < obstacle_p.size(); ++v) {
        GpuVertex g{};
        for (int k = 0; k < 3; ++k) g.position[k] = obstacle_p[v][k];
        colour_vertex(r, obstacle_p[v], obstacle_n[v], g);
        obstacle_vertices.push_back(g);
      }
      if (pixel) obstacle_normals.insert(obstacle_normals.end(), obstacle_n.begin(), obstacle_n.end());
    }
    if (!obstacle_vao) {
      obstacle_vao = VertexArray::create();
      obstacle_buffer = Buffer::create();
      gl->BindVertexArray(obstacle_vao.id());
      gl->BindBuffer(GL_ARRAY_BUFFER, obstacle_buffer.id());
      point_attributes_at_gpu_vertices();
      gl->BindVertexArray(0);
    }
    gl->BindBuffer(GL_ARRAY_BUFFER, obstacle_buffer.id());
    gl->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(obstacle_vertices.size() * sizeof(GpuVertex)),
                 obstacle_vertices.data(), GL_STREAM_DRAW);
    if (pixel) {
      if (!obstacle_pixel_vao) {
        obstacle_pixel_vao = VertexArray::create();
        obstacle_normal_buffer = Buffer::create();
        gl->BindVertexArray(obstacle_pixel_vao.id());
        gl->BindBuffer(GL_ARRAY_BUFFER, obstacle_buffer.id());
        point_attributes_at_gpu_vertices();
        gl->BindBuffer(GL_ARRAY_BUFFER, obstacle_normal_buffer.id());
        gl->EnableVertexAttribArray(2);
        gl->VertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
        gl->BindVertexArray(0);
      }
      gl->BindBuffer(GL_ARRAY_BUFFER, obstacle_normal_buffer.id());
      gl->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(obstacle_normals.size() * sizeof(Eigen::Vector3f)),
                   obstacle_normals.data(), GL_STREAM_DRAW);
    }
  }

  // Recomputes one range's GL vertices (position moved by `motion`, colour shaded).
  void update_range(const Range& r, const Eigen::Matrix4d* motion) {
    const Eigen::Matrix3f rot = motion ? Eigen::Matrix3f(motion->topLeftCorner<3, 3>().cast<float>())
                                       : Eigen::Matrix3f::Identity();
    const Eigen::Vector3f shift = motion ? Eigen::Vector3f(motion->topRightCorner<3, 1>().cast<float>())
                                         : Eigen::Vector3f::Zero();
    for (std::uint32_t v = r.first_vertex; v < r.first_vertex + r.vertex_count; ++v) {
      const Eigen::Vector3f p = motion ? Eigen::Vector3f(rot * rest_position[v] + shift) : rest_position[v];
      const Eigen::Vector3f n = motion ? Eigen::Vector3f(rot * rest_normal[v]) : rest_normal[v];
      GpuVertex& g = vertices[v];
      g.position[0] = p.x();
      g.position[1] = p.y();
      g.position[2] = p.z();
      colour_vertex(r, p, n, g);
      if (pixel) normal_now[v] = n;
    }
  }

  void upload_vertices(std::uint32_t first, std::uint32_t count) const {
    gl->BindBuffer(GL_ARRAY_BUFFER, vertex_buffer.id());
    gl->BufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(first * sizeof(GpuVertex)),
                    static_cast<GLsizeiptr>(count * sizeof(GpuVertex)), vertices.data() + first);
    if (pixel) {
      gl->BindBuffer(GL_ARRAY_BUFFER, normal_buffer.id());
      gl->BufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(first * sizeof(Eigen::Vector3f)),
                      static_cast<GLsizeiptr>(count * sizeof(Eigen::Vector3f)), normal_now.data() + first);
    }
  }

  // Closed doors' panels after the always-drawn indices.
  void rebuild_panels() {
    indices.resize(fixed_index_count);
    for (std::size_t d = 0; d < door_ranges.size(); ++d) {
      if (drawn.door_open[d]) continue;
      for (std::size_t r : door_ranges[d])
        if (ranges[r].kind == Kind::DoorPanel) indices.insert(indices.end(), ranges[r].indices.begin(), ranges[r].indices.end());
    }
    const std::size_t tail = indices.size() - fixed_index_count;
    if (tail > 0) {
      gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer.id());
      gl->BufferSubData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLintptr>(fixed_index_count * sizeof(std::uint32_t)),
                      static_cast<GLsizeiptr>(tail * sizeof(std::uint32_t)), indices.data() + fixed_index_count);
    }
    draw_count = static_cast<GLsizei>(indices.size());
    if (pixel && lighting.shadows) {
      shadow_indices = caster_fixed;
      shadow_indices.insert(shadow_indices.end(), indices.begin() + static_cast<std::ptrdiff_t>(fixed_index_count), indices.end());
      gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, shadow_index_buffer.id());
      gl->BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(shadow_indices.size() * sizeof(std::uint32_t)),
                   shadow_indices.data(), GL_DYNAMIC_DRAW);
    }
    shadows_dirty = true;
  }

  // The per-pixel path's GL objects and the program of the lighting's variant (shadows or not).
  void prepare_pixel() {
    if (lights.size() > static_cast<std::size_t>(kMaxPixelLamps))
      throw std::invalid_argument("lighting '" + lighting.preset + "': per-pixel lighting takes at most " +
                                  std::to_string(kMaxPixelLamps) + " lights, the office has " + std::to_string(lights.size()));
    if (!pixel_vao) {
      normal_now.assign(vertices.size(), Eigen::Vector3f::UnitZ());
      normal_buffer = Buffer::create();
      gl->BindBuffer(GL_ARRAY_BUFFER, normal_buffer.id());
      gl->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(normal_now.size() * sizeof(Eigen::Vector3f)), nullptr, GL_DYNAMIC_DRAW);
      pixel_vao = VertexArray::create();
      gl->BindVertexArray(pixel_vao.id());
      gl->BindBuffer(GL_ARRAY_BUFFER, vertex_buffer.id());
      point_attributes_at_gpu_vertices();
      gl->BindBuffer(GL_ARRAY_BUFFER, normal_buffer.id());
      gl->EnableVertexAttribArray(2);
      gl->VertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
      gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer.id());
      gl->BindVertexArray(0);
    }
    if (!pixel_program || pixel_program_shadows != lighting.shadows) {
      const std::string source = std::string("#version 400 core\n") + (lighting.shadows ? "#define SHADOWS 1\n" : "") +
                                 "#define LAMP_COUNT " + std::to_string(lights.size()) + "\n" + kPixelFragmentShader;
      pixel_program = build_program(lighting.shadows ? "scene per pixel, shadows" : "scene per pixel", kPixelVertexShader,
                                    source.c_str());
      pixel_program_shadows = lighting.shadows;
      const GLuint id = pixel_program.id();
      const auto at = [id](const char* name) { return gl->GetUniformLocation(id, name); };
      pu = {at("u_view_projection"), at("u_ambient"), at("u_overhead"), at("u_ceiling_height"), at("u_ceiling_radius"),
            at("u_overhead_direction"), at("u_lamps"), at("u_lamp_radius"), at("u_eye"),
            at("u_forward"), at("u_headlight"), at("u_headlight_radius"), at("u_spot_inner"), at("u_spot_outer"),
            at("u_specular"), at("u_shininess"), at("u_shadow_map"), at("u_shadow_far"), at("u_shadow_texel")};
    }
    if (lighting.shadows && !shadow_program) {
      shadow_program = build_program("shadow map", kShadowVertexShader, kShadowFragmentShader);
      su_view_projection = gl->GetUniformLocation(shadow_program.id(), "u_light_view_projection");
      su_light = gl->GetUniformLocation(shadow_program.id(), "u_light");
      su_far = gl->GetUniformLocation(shadow_program.id(), "u_far");
      shadow_index_buffer = Buffer::create();
      shadow_vao = VertexArray::create();
      gl->BindVertexArray(shadow_vao.id());
      gl->BindBuffer(GL_ARRAY_BUFFER, vertex_buffer.id());
      point_attributes_at_gpu_vertices();
      gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, shadow_index_buffer.id());
      gl->BindVertexArray(0);
      shadow_fbo = Framebuffer::create();
    }
    if (lighting.shadows && !lights.empty() && shadow_size != std::clamp(lighting.shadow_map_size, 16, 4096)) {
      shadow_size = std::clamp(lighting.shadow_map_size, 16, 4096);
      shadow_map = Texture::create();
      gl->BindTexture(GL_TEXTURE_CUBE_MAP_ARRAY, shadow_map.id());
      gl->TexImage3D(GL_TEXTURE_CUBE_MAP_ARRAY, 0, GL_DEPTH_COMPONENT24, shadow_size, shadow_size,
                   static_cast<GLsizei>(6 * lights.size()), 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
      gl->TexParameteri(GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      gl->TexParameteri(GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      gl->TexParameteri(GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      gl->TexParameteri(GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      gl->TexParameteri(GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
      gl->TexParameteri(GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
      gl->TexParameteri(GL_TEXTURE_CUBE_MAP_ARRAY, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
      gl->BindTexture(GL_TEXTURE_CUBE_MAP_ARRAY, 0);
      gl->Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
      shadows_dirty = true;
    }
  }

  // Each lamp's six cube faces: distance to the nearest caster / shadow_far, as depth. Restores
  // the caller's framebuffer and viewport.
  void draw_shadow_maps(std::size_t obstacle_vertex_count) {
    GLint previous_fbo = 0;
    GLint viewport[4] = {0, 0, 0, 0};
    gl->GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous_fbo);
    gl->GetIntegerv(GL_VIEWPORT, viewport);
    gl->BindFramebuffer(GL_FRAMEBUFFER, shadow_fbo.id());
    gl->DrawBuffer(GL_NONE);
    gl->ReadBuffer(GL_NONE);
    gl->Viewport(0, 0, shadow_size, shadow_size);
    gl->Enable(GL_DEPTH_TEST);
    gl->DepthFunc(GL_LESS);
    gl->Disable(GL_CULL_FACE);  // thin parts cast from either side
    gl->UseProgram(shadow_program.id());
    gl->Uniform1f(su_far, shadow_far);
    // GL's cube-map faces: +x, -x, +y, -y, +z, -z, each with its conventional up vector.
    const std::array<std::pair<Eigen::Vector3f, Eigen::Vector3f>, 6> faces{{{{1, 0, 0}, {0, -1, 0}},
                                                                             {{-1, 0, 0}, {0, -1, 0}},
                                                                             {{0, 1, 0}, {0, 0, 1}},
                                                                             {{0, -1, 0}, {0, 0, -1}},
                                                                             {{0, 0, 1}, {0, -1, 0}},
                                                                             {{0, 0, -1}, {0, -1, 0}}}};
    const float near = 0.002f, far = shadow_far;
    Eigen::Matrix4f projection = Eigen::Matrix4f::Zero();
    projection(0, 0) = 1.0f;
    projection(1, 1) = 1.0f;
    projection(2, 2) = (far + near) / (near - far);
    projection(2, 3) = 2.0f * far * near / (near - far);
    projection(3, 2) = -1.0f;
    for (std::size_t i = 0; i < lights.size(); ++i) {
      const Eigen::Vector3f at = lights[i].head<3>();
      gl->Uniform3f(su_light, at.x(), at.y(), at.z());
      for (std::size_t f = 0; f < faces.size(); ++f) {
        gl->FramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, shadow_map.id(), 0, static_cast<GLint>(6 * i + f));
        gl->ClearDepth(1.0);
        gl->Clear(GL_DEPTH_BUFFER_BIT);
        const Eigen::Matrix4f vp = projection * look_at(at, faces[f].first, faces[f].second);
        gl->UniformMatrix4fv(su_view_projection, 1, GL_FALSE, vp.data());
        if (!shadow_indices.empty()) {
          gl->BindVertexArray(shadow_vao.id());
          gl->DrawElements(GL_TRIANGLES, static_cast<GLsizei>(shadow_indices.size()), GL_UNSIGNED_INT, nullptr);
        }
        if (obstacle_vertex_count > 0) {
          gl->BindVertexArray(obstacle_vao.id());
          gl->DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(obstacle_vertex_count));
        }
      }
    }
    gl->BindVertexArray(0);
    gl->BindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous_fbo));
    gl->Viewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    shadows_dirty = false;
  }

  // The per-pixel program's uniforms for this frame: the eye and the optical axis from the
  // view-projection's inverse (the point mapped to clip w = 0; the image centre's ray).
  void set_pixel_uniforms(const Eigen::Matrix4f& view_projection) const {
    const Lighting& l = lighting;
    const Eigen::Matrix4f inv = view_projection.inverse();
    const Eigen::Vector4f eye = inv * Eigen::Vector4f(0, 0, 1, 0);
    const Eigen::Vector4f near_h = inv * Eigen::Vector4f(0, 0, -1, 1), far_h = inv * Eigen::Vector4f(0, 0, 1, 1);
    const Eigen::Vector3f forward = (far_h.head<3>() / far_h.w() - near_h.head<3>() / near_h.w()).normalized();
    gl->UniformMatrix4fv(pu.view_projection, 1, GL_FALSE, view_projection.data());
    if (std::fabs(eye.w()) > 1e-9f) {
      const Eigen::Vector3f e = eye.head<3>() / eye.w();
      gl->Uniform4f(pu.eye, e.x(), e.y(), e.z(), 1.0f);
    } else {
      gl->Uniform4f(pu.eye, -forward.x(), -forward.y(), -forward.z(), 0.0f);
    }
    gl->Uniform3f(pu.forward, forward.x(), forward.y(), forward.z());
    gl->Uniform1f(pu.ambient, l.ambient);
    gl->Uniform1f(pu.overhead, l.overhead);
    gl->Uniform1f(pu.ceiling_height, l.ceiling_height);
    gl->Uniform1f(pu.ceiling_radius, std::max(l.ceiling_radius, 1e-4f));
    gl->Uniform3f(pu.overhead_direction, overhead_direction.x(), overhead_direction.y(), overhead_direction.z());
    std::array<float, 4 * kMaxPixelLamps> lamps{};
    for (std::size_t i = 0; i < lights.size(); ++i) {
      for (int k = 0; k < 3; ++k) lamps[4 * i + static_cast<std::size_t>(k)] = lights[i][k];
      lamps[4 * i + 3] = drawn.light_on[i] ? l.lamp_gain * lights[i].w() : 0.0f;
    }
    gl->Uniform4fv(pu.lamps, static_cast<GLsizei>(lights.size()), lamps.data());
    gl->Uniform1f(pu.lamp_radius, std::max(l.lamp_radius, 1e-4f));
    constexpr float kDeg = std::numbers::pi_v<float> / 180.0f;
    gl->Uniform1f(pu.headlight, l.headlight);
    gl->Uniform1f(pu.headlight_radius, std::max(l.headlight_radius, 1e-4f));
    gl->Uniform1f(pu.spot_inner, std::cos(l.spot_inner_deg * kDeg));
    gl->Uniform1f(pu.spot_outer, std::cos(std::max(l.spot_outer_deg, l.spot_inner_deg + 0.01f) * kDeg));
    gl->Uniform1f(pu.specular, l.specular);
    gl->Uniform1f(pu.shininess, l.shininess);
    if (l.shadows) {
      gl->Uniform1i(pu.shadow_map, 1);
      gl->Uniform1f(pu.shadow_far, shadow_far);
      gl->Uniform1f(pu.shadow_texel, 2.0f / static_cast<float>(std::max(shadow_size, 1)));
    }
  }

  // Brings the GL buffers to `scene`, touching only what changed since the last draw.
  void sync(const world::SceneState& scene) {
    const std::size_t doors = door_start_open.size(), nlights = lights.size(), objects = object_ranges.size();
    DrawnState want;
    want.door_open.resize(doors);
    for (std::size_t i = 0; i < doors; ++i)
      want.door_open[i] = (i < scene.door_open.size() ? scene.door_open[i] : static_cast<bool>(door_start_open[i])) ? 1 : 0;
    want.light_on.resize(nlights);
    for (std::size_t i = 0; i < nlights; ++i) want.light_on[i] = (i < scene.light_on.size() ? scene.light_on[i] : true) ? 1 : 0;
    want.object_motion.resize(objects);
    for (std::size_t i = 0; i < objects; ++i)
      want.object_motion[i] = i < scene.object_motion.size() ? scene.object_motion[i].matrix() : Eigen::Matrix4d::Identity();

    if (all_dirty || want.light_on != drawn.light_on) {
      // Lights shade everything: recompute every vertex.
      drawn = std::move(want);
      for (std::size_t r = 0; r < ranges.size(); ++r)
        update_range(ranges[r], ranges[r].kind == Kind::Object ? &drawn.object_motion[static_cast<std::size_t>(ranges[r].owner)] : nullptr);
      if (!vertices.empty()) upload_vertices(0, static_cast<std::uint32_t>(vertices.size()));
      rebuild_panels();
      all_dirty = false;
      shadows_dirty = true;
      return;
    }
    bool panels_changed = false;
    for (std::size_t d = 0; d < doors; ++d) {
      if (want.door_open[d] == drawn.door_open[d]) continue;
      drawn.door_open[d] = want.door_open[d];
      panels_changed = true;
      for (std::size_t r : door_ranges[d]) {
        update_range(ranges[r], nullptr);
        upload_vertices(ranges[r].first_vertex, ranges[r].vertex_count);
      }
    }
    if (panels_changed) rebuild_panels();
    for (std::size_t o = 0; o < objects; ++o) {
      if (want.object_motion[o] == drawn.object_motion[o]) continue;
      drawn.object_motion[o] = want.object_motion[o];
      shadows_dirty = true;
      for (std::size_t r : object_ranges[o]) {
        update_range(ranges[r], &drawn.object_motion[o]);
        upload_vertices(ranges[r].first_vertex, ranges[r].vertex_count);
      }
    }
  }
};

SceneRenderer::SceneRenderer(const world::OfficeModel& office, const Lighting& lighting)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  for (const auto& door : office.doors) m.door_start_open.push_back(door.open ? 1 : 0);
  for (const auto& light : office.lights)
    m.lights.emplace_back(static_cast<float>(light.position.x()), static_cast<float>(light.position.y()),
                          static_cast<float>(light.position.z()), static_cast<float>(light.intensity));
  m.door_ranges.resize(office.doors.size());
  m.object_ranges.resize(office.objects.size());

  const std::vector<std::uint16_t> labels = part_labels(office);
  for (std::size_t pi = 0; pi < office.parts.size(); ++pi) {
    const auto& part = office.parts[pi];
    m.vertex_label.insert(m.vertex_label.end(), part.positions.size(), labels[pi]);
    Range r;
    r.kind = kind_of(part.role);
    r.owner = part.owner;
    r.albedo = part.colour;
    const std::size_t owners = r.kind == Kind::Object ? office.objects.size()
                               : r.kind == Kind::Lamp ? office.lights.size()
                                                      : office.doors.size();
    // A part claiming an owner that does not exist is drawn as plain static geometry.
    if (r.kind != Kind::Static && (r.owner < 0 || static_cast<std::size_t>(r.owner) >= owners)) r.kind = Kind::Static;
    r.first_vertex = static_cast<std::uint32_t>(m.rest_position.size());
    r.vertex_count = static_cast<std::uint32_t>(part.positions.size());
    m.rest_position.insert(m.rest_position.end(), part.positions.begin(), part.positions.end());
    std::vector<Eigen::Vector3f> normals = part.normals;
    if (normals.size() != part.positions.size()) {
      // No normals in the mesh: area-weighted vertex normals from the faces.
      normals.assign(part.positions.size(), Eigen::Vector3f::Zero());
      for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
        const auto &a = part.positions[part.indices[t]], &b = part.positions[part.indices[t + 1]],
                   &c = part.positions[part.indices[t + 2]];
        const Eigen::Vector3f n = (b - a).cross(c - a);
        for (int k = 0; k < 3; ++k) normals[part.indices[t + k]] += n;
      }
    }
    for (auto& n : normals) {
      const float len = n.norm();
      m.rest_normal.push_back(len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f::UnitZ());
    }
    for (std::uint32_t i : part.indices) {
      if (i >= r.vertex_count)
        throw std::invalid_argument("SceneRenderer: part '" + part.node + "' has an index out of range");
      r.indices.push_back(r.first_vertex + i);
    }
    const std::size_t index = m.ranges.size();
    if (r.kind == Kind::DoorFrame || r.kind == Kind::DoorPanel) m.door_ranges[static_cast<std::size_t>(r.owner)].push_back(index);
    if (r.kind == Kind::Object) m.object_ranges[static_cast<std::size_t>(r.owner)].push_back(index);
    m.ranges.push_back(std::move(r));
  }
  std::size_t all_indices = 0;
  for (const auto& r : m.ranges) {
    all_indices += r.indices.size();
    if (r.kind != Kind::DoorPanel) m.indices.insert(m.indices.end(), r.indices.begin(), r.indices.end());
  }
  m.fixed_index_count = m.indices.size();
  for (const auto& r : m.ranges)
    if (r.kind != Kind::DoorPanel && r.kind != Kind::Lamp) m.caster_fixed.insert(m.caster_fixed.end(), r.indices.begin(), r.indices.end());
  if (!office.parts.empty() && !office.bounds.isEmpty()) m.shadow_far = 1.5f * office.bounds.diagonal().norm() + 0.1f;
  m.triangles = all_indices / 3;
  m.vertices.resize(m.rest_position.size());

  m.program = build_program("scene", kVertexShader, kFragmentShader);
  m.u_view_projection = gl->GetUniformLocation(m.program.id(), "u_view_projection");
  m.vao = VertexArray::create();
  m.vertex_buffer = Buffer::create();
  m.index_buffer = Buffer::create();
  gl->BindVertexArray(m.vao.id());
  gl->BindBuffer(GL_ARRAY_BUFFER, m.vertex_buffer.id());
  gl->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(GpuVertex)), nullptr, GL_DYNAMIC_DRAW);
  gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.index_buffer.id());
  std::vector<std::uint32_t> room(all_indices);
  std::copy(m.indices.begin(), m.indices.end(), room.begin());
  gl->BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(room.size() * sizeof(std::uint32_t)), room.data(),
               GL_DYNAMIC_DRAW);
  point_attributes_at_gpu_vertices();
  gl->BindVertexArray(0);
  set_lighting(lighting);
}

SceneRenderer::~SceneRenderer() = default;
SceneRenderer::SceneRenderer(SceneRenderer&&) noexcept = default;
SceneRenderer& SceneRenderer::operator=(SceneRenderer&&) noexcept = default;

const Lighting& SceneRenderer::lighting() const noexcept { return impl_->lighting; }

void SceneRenderer::set_lighting(const Lighting& lighting) {
  Impl& m = *impl_;
  m.lighting = lighting;
  const Eigen::Vector3f d = lighting.overhead_direction;
  m.overhead_direction = d.norm() > 0 ? Eigen::Vector3f(d.normalized()) : Eigen::Vector3f::UnitZ();
  m.pixel = lighting.model == ShadingModel::Pixel;
  if (m.pixel) m.prepare_pixel();
  m.all_dirty = true;
}

void SceneRenderer::draw_labels(const world::SceneState& scene, const Eigen::Matrix4f& view_projection, bool mirrored,
                                int only_door) {
  Impl& m = *impl_;
  if (!m.label_program) {
    m.label_program = build_program("scene labels", kLabelVertexShader, kLabelFragmentShader);
    m.u_label_view_projection = gl->GetUniformLocation(m.label_program.id(), "u_view_projection");
    m.label_buffer = Buffer::create();
    gl->BindBuffer(GL_ARRAY_BUFFER, m.label_buffer.id());
    gl->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertex_label.size() * sizeof(std::uint16_t)),
                 m.vertex_label.data(), GL_STATIC_DRAW);
    m.alone_index_buffer = Buffer::create();
    const auto stride = static_cast<GLsizei>(sizeof(GpuVertex));
    for (VertexArray* vao : {&m.label_vao, &m.alone_vao}) {
      *vao = VertexArray::create();
      gl->BindVertexArray(vao->id());
      gl->BindBuffer(GL_ARRAY_BUFFER, m.vertex_buffer.id());
      gl->EnableVertexAttribArray(0);
      gl->VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(GpuVertex, position)));
      gl->BindBuffer(GL_ARRAY_BUFFER, m.label_buffer.id());
      gl->EnableVertexAttribArray(1);
      gl->VertexAttribIPointer(1, 1, GL_UNSIGNED_SHORT, 0, nullptr);
      gl->BindBuffer(GL_ELEMENT_ARRAY_BUFFER, vao == &m.label_vao ? m.index_buffer.id() : m.alone_index_buffer.id());
    }
    gl->BindVertexArray(0);
  }
  m.sync(scene);
  gl->ClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  gl->ClearDepth(1.0);
  gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl->Enable(GL_DEPTH_TEST);
  gl->DepthFunc(GL_LESS);
  gl->Disable(GL_BLEND);
  if (m.lighting.cull_back_faces) {
    gl->Enable(GL_CULL_FACE);
    gl->CullFace(GL_BACK);
    gl->FrontFace(mirrored ? GL_CW : GL_CCW);
  } else {
    gl->Disable(GL_CULL_FACE);
  }
  gl->UseProgram(m.label_program.id());
  gl->UniformMatrix4fv(m.u_label_view_projection, 1, GL_FALSE, view_projection.data());
  if (only_door < 0) {
    if (m.draw_count > 0) {
      gl->BindVertexArray(m.label_vao.id());
      gl->DrawElements(GL_TRIANGLES, m.draw_count, GL_UNSIGNED_INT, nullptr);
    }
  } else {
    m.alone_indices.clear();
    if (static_cast<std::size_t>(only_door) < m.door_ranges.size()) {
      for (std::size_t r : m.door_ranges[static_cast<std::size_t>(only_door)]) {
        const Range& range = m.ranges[r];
        if (range.kind == Kind::DoorPanel && m.drawn.door_open[static_cast<std::size_t>(only_door)]) continue;
        m.alone_indices.insert(m.alone_indices.end(), range.indices.begin(), range.indices.end());
      }
    }
    if (!m.alone_indices.empty()) {
      gl->BindVertexArray(m.alone_vao.id());
      gl->BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.alone_indices.size() * sizeof(std::uint32_t)),
                   m.alone_indices.data(), GL_STREAM_DRAW);
      gl->DrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.alone_indices.size()), GL_UNSIGNED_INT, nullptr);
    }
  }
  gl->BindVertexArray(0);
}

world::SceneState SceneRenderer::start_state() const {
  world::SceneState s;
  for (char open : impl_->door_start_open) s.door_open.push_back(open != 0);
  s.object_motion.assign(impl_->object_ranges.size(), Eigen::Isometry3d::Identity());
  s.light_on.assign(impl_->lights.size(), true);
  return s;
}

std::size_t SceneRenderer::triangle_count() const noexcept { return impl_->triangles; }

void SceneRenderer::draw(const world::SceneState& scene, const Eigen::Matrix4f& view_projection, bool mirrored) {
  Impl& m = *impl_;
  m.sync(scene);
  const Lighting& l = m.lighting;
  // Per pixel: the run-time bodies first (they cast shadows too), then the shadow maps if what
  // casts them changed; both before the caller's framebuffer is cleared.
  if (m.pixel) {
    if (!scene.obstacles.empty()) m.build_obstacles(scene.obstacles);
    if (l.shadows && !m.lights.empty() && (m.shadows_dirty || !scene.obstacles.empty()))
      m.draw_shadow_maps(scene.obstacles.empty() ? 0 : m.obstacle_vertices.size());
  }
  gl->ClearColor(l.background.r, l.background.g, l.background.b, 1.0f);
  gl->ClearDepth(1.0);
  gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl->Enable(GL_DEPTH_TEST);
  gl->DepthFunc(GL_LESS);
  gl->Disable(GL_BLEND);
  if (l.cull_back_faces) {
    gl->Enable(GL_CULL_FACE);
    gl->CullFace(GL_BACK);
    gl->FrontFace(mirrored ? GL_CW : GL_CCW);
  } else {
    gl->Disable(GL_CULL_FACE);
  }
  if (m.pixel) {
    gl->UseProgram(m.pixel_program.id());
    m.set_pixel_uniforms(view_projection);
    if (l.shadows && m.shadow_map) {
      gl->ActiveTexture(GL_TEXTURE1);
      gl->BindTexture(GL_TEXTURE_CUBE_MAP_ARRAY, m.shadow_map.id());
      gl->ActiveTexture(GL_TEXTURE0);
    }
    if (m.draw_count > 0) {
      gl->BindVertexArray(m.pixel_vao.id());
      gl->DrawElements(GL_TRIANGLES, m.draw_count, GL_UNSIGNED_INT, nullptr);
    }
    if (!scene.obstacles.empty()) {
      gl->BindVertexArray(m.obstacle_pixel_vao.id());
      gl->DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.obstacle_vertices.size()));
    }
    gl->BindVertexArray(0);
    return;
  }
  gl->UseProgram(m.program.id());
  gl->UniformMatrix4fv(m.u_view_projection, 1, GL_FALSE, view_projection.data());
  if (m.draw_count > 0) {
    gl->BindVertexArray(m.vao.id());
    gl->DrawElements(GL_TRIANGLES, m.draw_count, GL_UNSIGNED_INT, nullptr);
    gl->BindVertexArray(0);
  }
  if (!scene.obstacles.empty()) {
    m.build_obstacles(scene.obstacles);
    gl->BindVertexArray(m.obstacle_vao.id());
    gl->DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.obstacle_vertices.size()));
    gl->BindVertexArray(0);
  }
}

}  // namespace officebot::render
