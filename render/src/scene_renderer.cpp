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
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(GpuVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<const void*>(offsetof(GpuVertex, colour)));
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

  // The obstacles' vertices, shaded like static geometry (after sync: the lights as drawn).
  void build_obstacles(const std::vector<world::SceneObstacle>& obstacles) {
    obstacle_vertices.clear();
    for (const auto& o : obstacles) {
      obstacle_p.clear();
      obstacle_n.clear();
      tessellate(o, obstacle_p, obstacle_n);
      Range r;
      r.kind = Kind::Obstacle;
      r.albedo = o.colour;
      for (std::size_t v = 0; v < obstacle_p.size(); ++v) {
        const world::Rgb c = shade(r, obstacle_p[v], obstacle_n[v]);
        GpuVertex g{};
        for (int k = 0; k < 3; ++k) g.position[k] = obstacle_p[v][k];
        g.colour[0] = to_byte(c.r);
        g.colour[1] = to_byte(c.g);
        g.colour[2] = to_byte(c.b);
        g.colour[3] = 255;
        obstacle_vertices.push_back(g);
      }
    }
    if (!obstacle_vao) {
      obstacle_vao = VertexArray::create();
      obstacle_buffer = Buffer::create();
      glBindVertexArray(obstacle_vao.id());
      glBindBuffer(GL_ARRAY_BUFFER, obstacle_buffer.id());
      point_attributes_at_gpu_vertices();
      glBindVertexArray(0);
    }
    glBindBuffer(GL_ARRAY_BUFFER, obstacle_buffer.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(obstacle_vertices.size() * sizeof(GpuVertex)),
                 obstacle_vertices.data(), GL_STREAM_DRAW);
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
      const world::Rgb c = shade(r, p, n);
      GpuVertex& g = vertices[v];
      g.position[0] = p.x();
      g.position[1] = p.y();
      g.position[2] = p.z();
      g.colour[0] = to_byte(c.r);
      g.colour[1] = to_byte(c.g);
      g.colour[2] = to_byte(c.b);
      g.colour[3] = 255;
    }
  }

  void upload_vertices(std::uint32_t first, std::uint32_t count) const {
    glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer.id());
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(first * sizeof(GpuVertex)),
                    static_cast<GLsizeiptr>(count * sizeof(GpuVertex)), vertices.data() + first);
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
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer.id());
      glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLintptr>(fixed_index_count * sizeof(std::uint32_t)),
                      static_cast<GLsizeiptr>(tail * sizeof(std::uint32_t)), indices.data() + fixed_index_count);
    }
    draw_count = static_cast<GLsizei>(indices.size());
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
  m.triangles = all_indices / 3;
  m.vertices.resize(m.rest_position.size());

  m.program = build_program("scene", kVertexShader, kFragmentShader);
  m.u_view_projection = glGetUniformLocation(m.program.id(), "u_view_projection");
  m.vao = VertexArray::create();
  m.vertex_buffer = Buffer::create();
  m.index_buffer = Buffer::create();
  glBindVertexArray(m.vao.id());
  glBindBuffer(GL_ARRAY_BUFFER, m.vertex_buffer.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(GpuVertex)), nullptr, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.index_buffer.id());
  std::vector<std::uint32_t> room(all_indices);
  std::copy(m.indices.begin(), m.indices.end(), room.begin());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(room.size() * sizeof(std::uint32_t)), room.data(),
               GL_DYNAMIC_DRAW);
  point_attributes_at_gpu_vertices();
  glBindVertexArray(0);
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
  m.all_dirty = true;
}

void SceneRenderer::draw_labels(const world::SceneState& scene, const Eigen::Matrix4f& view_projection, bool mirrored,
                                int only_door) {
  Impl& m = *impl_;
  if (!m.label_program) {
    m.label_program = build_program("scene labels", kLabelVertexShader, kLabelFragmentShader);
    m.u_label_view_projection = glGetUniformLocation(m.label_program.id(), "u_view_projection");
    m.label_buffer = Buffer::create();
    glBindBuffer(GL_ARRAY_BUFFER, m.label_buffer.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertex_label.size() * sizeof(std::uint16_t)),
                 m.vertex_label.data(), GL_STATIC_DRAW);
    m.alone_index_buffer = Buffer::create();
    const auto stride = static_cast<GLsizei>(sizeof(GpuVertex));
    for (VertexArray* vao : {&m.label_vao, &m.alone_vao}) {
      *vao = VertexArray::create();
      glBindVertexArray(vao->id());
      glBindBuffer(GL_ARRAY_BUFFER, m.vertex_buffer.id());
      glEnableVertexAttribArray(0);
      glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(GpuVertex, position)));
      glBindBuffer(GL_ARRAY_BUFFER, m.label_buffer.id());
      glEnableVertexAttribArray(1);
      glVertexAttribIPointer(1, 1, GL_UNSIGNED_SHORT, 0, nullptr);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, vao == &m.label_vao ? m.index_buffer.id() : m.alone_index_buffer.id());
    }
    glBindVertexArray(0);
  }
  m.sync(scene);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  if (m.lighting.cull_back_faces) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(mirrored ? GL_CW : GL_CCW);
  } else {
    glDisable(GL_CULL_FACE);
  }
  glUseProgram(m.label_program.id());
  glUniformMatrix4fv(m.u_label_view_projection, 1, GL_FALSE, view_projection.data());
  if (only_door < 0) {
    if (m.draw_count > 0) {
      glBindVertexArray(m.label_vao.id());
      glDrawElements(GL_TRIANGLES, m.draw_count, GL_UNSIGNED_INT, nullptr);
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
      glBindVertexArray(m.alone_vao.id());
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.alone_indices.size() * sizeof(std::uint32_t)),
                   m.alone_indices.data(), GL_STREAM_DRAW);
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(m.alone_indices.size()), GL_UNSIGNED_INT, nullptr);
    }
  }
  glBindVertexArray(0);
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
  glUniformMatrix4fv(m.u_view_projection, 1, GL_FALSE, view_projection.data());
  if (m.draw_count > 0) {
    glBindVertexArray(m.vao.id());
    glDrawElements(GL_TRIANGLES, m.draw_count, GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
  }
  if (!scene.obstacles.empty()) {
    m.build_obstacles(scene.obstacles);
    glBindVertexArray(m.obstacle_vao.id());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.obstacle_vertices.size()));
    glBindVertexArray(0);
  }
}

}  // namespace officebot::render
