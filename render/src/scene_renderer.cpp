#include "officebot/render/scene_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "officebot/render/gl_api.hpp"
#include "officebot/render/gl_objects.hpp"

namespace officebot::render {
namespace {

// Limits of the uniform arrays below; an office beyond them is refused at construction.
constexpr int kMaxDoors = 64;
constexpr int kMaxPointLights = 16;
constexpr int kObjectBatch = 32;  // objects per draw call (one call for the built-in office)

// What a vertex belongs to: decides its colour and whether it is drawn (vertex shader).
enum Kind : std::int16_t { kStatic = 0, kDoorFrame = 1, kDoorPanel = 2, kLamp = 3, kObject = 4 };

// 32 bytes per vertex: position, normal, albedo (RGBA8), kind and owner (two int16).
struct Vertex {
  float position[3];
  float normal[3];
  std::uint8_t albedo[4];
  std::int16_t kind, owner;
};
static_assert(sizeof(Vertex) == 32);

// Per-vertex lighting; colour is interpolated, the fragment stage only writes it.
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_albedo;
layout(location = 3) in ivec2 a_kind_owner;
uniform mat4 u_view_projection;
uniform mat4 u_object[32];
uniform int u_object_base;
uniform int u_door_open[64];
uniform int u_lamp_on[16];
uniform float u_ambient;
uniform float u_overhead;
uniform vec3 u_overhead_direction;
uniform int u_light_count;
uniform vec4 u_light[16];          // xyz: position; w: gain * intensity, 0 when off
uniform float u_inv_radius2;
uniform float u_lamp_emission;
uniform float u_lamp_off;
uniform float u_raised_height;
uniform vec3 u_raised_colour;
out vec3 v_colour;

void main() {
  int kind = a_kind_owner.x;
  int owner = a_kind_owner.y;
  vec3 p = a_position;
  vec3 n = a_normal;
  if (kind == 4) {
    mat4 m = u_object[owner - u_object_base];
    p = (m * vec4(p, 1.0)).xyz;
    n = mat3(m) * n;
  }
  bool closed = (kind == 1 || kind == 2) && u_door_open[owner] == 0;
  if (kind == 2 && !closed) {
    // An open door's panel is not there: collapse it outside the clip volume.
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    v_colour = vec3(0.0);
    return;
  }
  gl_Position = u_view_projection * vec4(p, 1.0);
  vec3 albedo = a_albedo.rgb;
  if (kind == 0 && u_raised_height >= 0.0 && p.z > u_raised_height) albedo = u_raised_colour;
  if (closed) {
    v_colour = vec3(0.0);   // closed doors are black: frame and panel
    return;
  }
  if (kind == 3 && u_lamp_on[owner] != 0) {
    v_colour = albedo * u_lamp_emission;
  } else {
    if (kind == 3) albedo *= u_lamp_off;
    float light = u_ambient + u_overhead * (0.5 + 0.5 * dot(n, u_overhead_direction));
    for (int i = 0; i < u_light_count; ++i) {
      vec3 d = u_light[i].xyz - p;
      float d2 = dot(d, d);
      light += u_light[i].w * max(dot(n, d), 0.0) * inversesqrt(max(d2, 1e-8)) / (1.0 + d2 * u_inv_radius2);
    }
    v_colour = albedo * light;
  }
  // Hue-preserving clamp: scale the whole colour down instead of clipping a channel.
  v_colour /= max(1.0, max(v_colour.r, max(v_colour.g, v_colour.b)));
}
)";

constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 v_colour;
out vec4 o_colour;
void main() { o_colour = vec4(v_colour, 1.0); }
)";

std::uint8_t to_byte(float v) {
  return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
}

Kind kind_of(world::PartRole role) {
  switch (role) {
    case world::PartRole::Static: return kStatic;
    case world::PartRole::DoorFrame: return kDoorFrame;
    case world::PartRole::DoorPanel: return kDoorPanel;
    case world::PartRole::Lamp: return kLamp;
    case world::PartRole::Object: return kObject;
  }
  return kStatic;
}

// Appends a part's triangles; normals are computed (area-weighted, per vertex) when the part
// has none.
void append_part(const world::MeshPart& part, Kind kind, std::vector<Vertex>& vertices,
                 std::vector<std::uint32_t>& indices) {
  const auto base = static_cast<std::uint32_t>(vertices.size());
  std::vector<Eigen::Vector3f> normals = part.normals;
  if (normals.size() != part.positions.size()) {
    normals.assign(part.positions.size(), Eigen::Vector3f::Zero());
    for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
      const auto &a = part.positions[part.indices[t]], &b = part.positions[part.indices[t + 1]],
                 &c = part.positions[part.indices[t + 2]];
      const Eigen::Vector3f n = (b - a).cross(c - a);
      for (int k = 0; k < 3; ++k) normals[part.indices[t + k]] += n;
    }
  }
  const std::uint8_t r = to_byte(part.colour.r), g = to_byte(part.colour.g), b = to_byte(part.colour.b);
  const auto owner = static_cast<std::int16_t>(std::max(part.owner, 0));
  for (std::size_t i = 0; i < part.positions.size(); ++i) {
    Vertex v{};
    const Eigen::Vector3f n = normals[i].normalized();
    for (int k = 0; k < 3; ++k) {
      v.position[k] = part.positions[i][k];
      v.normal[k] = std::isfinite(n[k]) ? n[k] : 0.0f;
    }
    v.albedo[0] = r;
    v.albedo[1] = g;
    v.albedo[2] = b;
    v.albedo[3] = 255;
    v.kind = kind;
    v.owner = owner;
    vertices.push_back(v);
  }
  for (std::uint32_t index : part.indices) indices.push_back(base + index);
}

// One vertex array with its buffers.
struct Mesh {
  VertexArray vao;
  Buffer vertices, indices;
  GLsizei index_count = 0;

  void upload(const std::vector<Vertex>& v, const std::vector<std::uint32_t>& i) {
    index_count = static_cast<GLsizei>(i.size());
    if (i.empty()) return;
    vao = VertexArray::create();
    vertices = Buffer::create();
    indices = Buffer::create();
    glBindVertexArray(vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, vertices.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(i.size() * sizeof(std::uint32_t)), i.data(),
                 GL_STATIC_DRAW);
    const auto stride = static_cast<GLsizei>(sizeof(Vertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(Vertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<const void*>(offsetof(Vertex, albedo)));
    glEnableVertexAttribArray(3);
    glVertexAttribIPointer(3, 2, GL_SHORT, stride, reinterpret_cast<const void*>(offsetof(Vertex, kind)));
    glBindVertexArray(0);
  }
};

}  // namespace

Lighting Lighting::flat() {
  Lighting l;
  l.ambient = 1.0f;
  l.overhead = 0.0f;
  l.lamp_gain = 0.0f;
  return l;
}

struct SceneRenderer::Impl {
  Lighting lighting;
  Program program;
  Mesh fixed;    // static parts, door frames and panels, lamps
  Mesh objects;  // objects, sorted by object index
  std::vector<GLsizei> object_first;  // per object: first index in `objects`
  std::size_t triangles = 0;

  // Model facts kept for drawing (the model itself is not referenced after construction).
  std::vector<bool> door_start_open;
  std::vector<Eigen::Vector4f> lights;  // position, intensity
  std::size_t object_count = 0;

  struct {
    GLint view_projection, object, object_base, door_open, lamp_on, ambient, overhead,
        overhead_direction, light_count, light, inv_radius2, lamp_emission, lamp_off, raised_height,
        raised_colour;
  } u{};

  // Per-frame uniform staging (kept to avoid allocation).
  mutable std::array<GLint, kMaxDoors> door_open{};
  mutable std::array<GLint, kMaxPointLights> lamp_on{};
  mutable std::array<float, 4 * kMaxPointLights> light_uniform{};
  mutable std::array<float, 16 * kObjectBatch> object_uniform{};
};

SceneRenderer::SceneRenderer(const world::OfficeModel& office, const Lighting& lighting)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (office.doors.size() > kMaxDoors)
    throw std::invalid_argument("SceneRenderer: the office has " + std::to_string(office.doors.size()) +
                                " doors; at most " + std::to_string(kMaxDoors) + " are drawn");
  if (office.lights.size() > kMaxPointLights)
    throw std::invalid_argument("SceneRenderer: the office has " + std::to_string(office.lights.size()) +
                                " lights; at most " + std::to_string(kMaxPointLights) + " are lit");
  for (const auto& door : office.doors) m.door_start_open.push_back(door.open);
  for (const auto& light : office.lights)
    m.lights.emplace_back(static_cast<float>(light.position.x()), static_cast<float>(light.position.y()),
                          static_cast<float>(light.position.z()), static_cast<float>(light.intensity));
  m.object_count = office.objects.size();

  std::vector<Vertex> vertices, object_vertices;
  std::vector<std::uint32_t> indices, object_indices;
  std::vector<const world::MeshPart*> object_parts;
  for (const auto& part : office.parts) {
    const Kind kind = kind_of(part.role);
    const bool owned = kind == kDoorFrame || kind == kDoorPanel || kind == kLamp || kind == kObject;
    const std::size_t limit = kind == kObject ? office.objects.size()
                              : kind == kLamp ? office.lights.size()
                                              : office.doors.size();
    if (owned && (part.owner < 0 || static_cast<std::size_t>(part.owner) >= limit)) {
      // A part claiming an owner that does not exist is drawn as plain static geometry.
      append_part(part, kStatic, vertices, indices);
    } else if (kind == kObject) {
      object_parts.push_back(&part);
    } else {
      append_part(part, kind, vertices, indices);
    }
  }
  std::stable_sort(object_parts.begin(), object_parts.end(),
                   [](const auto* a, const auto* b) { return a->owner < b->owner; });
  // object_first[k]: where object k's indices start; object_first[count]: their end.
  m.object_first.assign(m.object_count + 1, 0);
  std::size_t next = 0;
  for (std::size_t k = 0; k < m.object_count; ++k) {
    m.object_first[k] = static_cast<GLsizei>(object_indices.size());
    for (; next < object_parts.size() && static_cast<std::size_t>(object_parts[next]->owner) == k; ++next)
      append_part(*object_parts[next], kObject, object_vertices, object_indices);
  }
  m.object_first[m.object_count] = static_cast<GLsizei>(object_indices.size());
  m.triangles = (indices.size() + object_indices.size()) / 3;

  m.program = build_program("scene", kVertexShader, kFragmentShader);
  const GLuint p = m.program.id();
  m.u.view_projection = glGetUniformLocation(p, "u_view_projection");
  m.u.object = glGetUniformLocation(p, "u_object");
  m.u.object_base = glGetUniformLocation(p, "u_object_base");
  m.u.door_open = glGetUniformLocation(p, "u_door_open");
  m.u.lamp_on = glGetUniformLocation(p, "u_lamp_on");
  m.u.ambient = glGetUniformLocation(p, "u_ambient");
  m.u.overhead = glGetUniformLocation(p, "u_overhead");
  m.u.overhead_direction = glGetUniformLocation(p, "u_overhead_direction");
  m.u.light_count = glGetUniformLocation(p, "u_light_count");
  m.u.light = glGetUniformLocation(p, "u_light");
  m.u.inv_radius2 = glGetUniformLocation(p, "u_inv_radius2");
  m.u.lamp_emission = glGetUniformLocation(p, "u_lamp_emission");
  m.u.lamp_off = glGetUniformLocation(p, "u_lamp_off");
  m.u.raised_height = glGetUniformLocation(p, "u_raised_height");
  m.u.raised_colour = glGetUniformLocation(p, "u_raised_colour");

  m.fixed.upload(vertices, indices);
  m.objects.upload(object_vertices, object_indices);
  set_lighting(lighting);
}

SceneRenderer::~SceneRenderer() = default;
SceneRenderer::SceneRenderer(SceneRenderer&&) noexcept = default;
SceneRenderer& SceneRenderer::operator=(SceneRenderer&&) noexcept = default;

const Lighting& SceneRenderer::lighting() const noexcept { return impl_->lighting; }

void SceneRenderer::set_lighting(const Lighting& lighting) {
  Impl& m = *impl_;
  m.lighting = lighting;
  glUseProgram(m.program.id());
  Eigen::Vector3f d = lighting.overhead_direction;
  d = d.norm() > 0 ? d.normalized() : Eigen::Vector3f::UnitZ();
  glUniform1f(m.u.ambient, lighting.ambient);
  glUniform1f(m.u.overhead, lighting.overhead);
  glUniform3f(m.u.overhead_direction, d.x(), d.y(), d.z());
  glUniform1f(m.u.inv_radius2, 1.0f / (lighting.lamp_radius * lighting.lamp_radius));
  glUniform1f(m.u.lamp_emission, lighting.lamp_emission);
  glUniform1f(m.u.lamp_off, lighting.lamp_off);
  glUniform1f(m.u.raised_height, lighting.raised_height);
  glUniform3f(m.u.raised_colour, lighting.raised_colour.r, lighting.raised_colour.g, lighting.raised_colour.b);
  glUseProgram(0);
}

world::SceneState SceneRenderer::start_state() const {
  world::SceneState s;
  s.door_open = impl_->door_start_open;
  s.object_motion.assign(impl_->object_count, Eigen::Isometry3d::Identity());
  s.light_on.assign(impl_->lights.size(), true);
  return s;
}

std::size_t SceneRenderer::triangle_count() const noexcept { return impl_->triangles; }

void SceneRenderer::draw(const world::SceneState& scene, const Eigen::Matrix4f& view_projection, bool mirrored) const {
  const Impl& m = *impl_;
  const Lighting& l = m.lighting;
  glClearColor(l.background.r, l.background.g, l.background.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  if (l.cull_back_faces) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(mirrored ? GL_CW : GL_CCW);
  } else {
    glDisable(GL_CULL_FACE);
  }

  glUseProgram(m.program.id());
  glUniformMatrix4fv(m.u.view_projection, 1, GL_FALSE, view_projection.data());

  const std::size_t doors = m.door_start_open.size();
  for (std::size_t i = 0; i < doors; ++i)
    m.door_open[i] = (i < scene.door_open.size() ? scene.door_open[i] : m.door_start_open[i]) ? 1 : 0;
  if (doors > 0) glUniform1iv(m.u.door_open, static_cast<GLsizei>(doors), m.door_open.data());

  const std::size_t lights = m.lights.size();
  for (std::size_t i = 0; i < lights; ++i) {
    const bool on = i < scene.light_on.size() ? scene.light_on[i] : true;
    m.lamp_on[i] = on ? 1 : 0;
    for (int k = 0; k < 3; ++k) m.light_uniform[4 * i + k] = m.lights[i][k];
    m.light_uniform[4 * i + 3] = on ? l.lamp_gain * m.lights[i][3] : 0.0f;
  }
  glUniform1i(m.u.light_count, l.lamp_gain > 0 ? static_cast<GLint>(lights) : 0);
  if (lights > 0) {
    glUniform4fv(m.u.light, static_cast<GLsizei>(lights), m.light_uniform.data());
    glUniform1iv(m.u.lamp_on, static_cast<GLsizei>(lights), m.lamp_on.data());
  }

  if (m.fixed.index_count > 0) {
    glBindVertexArray(m.fixed.vao.id());
    glDrawElements(GL_TRIANGLES, m.fixed.index_count, GL_UNSIGNED_INT, nullptr);
  }
  if (m.objects.index_count > 0) {
    glBindVertexArray(m.objects.vao.id());
    for (std::size_t base = 0; base < m.object_count; base += kObjectBatch) {
      const std::size_t end = std::min(m.object_count, base + kObjectBatch);
      for (std::size_t k = base; k < end; ++k) {
        Eigen::Matrix4f t = Eigen::Matrix4f::Identity();
        if (k < scene.object_motion.size()) t = scene.object_motion[k].matrix().cast<float>();
        std::copy(t.data(), t.data() + 16, m.object_uniform.begin() + static_cast<std::ptrdiff_t>(16 * (k - base)));
      }
      glUniform1i(m.u.object_base, static_cast<GLint>(base));
      glUniformMatrix4fv(m.u.object, static_cast<GLsizei>(end - base), GL_FALSE, m.object_uniform.data());
      const GLsizei first = m.object_first[base], last = m.object_first[end];
      if (last > first)
        glDrawElements(GL_TRIANGLES, last - first, GL_UNSIGNED_INT,
                       reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first) * sizeof(std::uint32_t)));
    }
  }
  glBindVertexArray(0);
}

}  // namespace officebot::render
