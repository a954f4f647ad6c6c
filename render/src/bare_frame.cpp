#include "officebot/render/bare_frame.hpp"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "officebot/render/camera.hpp"
#include "officebot/render/gl_api.hpp"
#include "officebot/render/gl_objects.hpp"
#include "osmesa_backend.hpp"

namespace officebot::render {

struct BareFrame::Impl {
  int width = 0, height = 0;
  // OSMesa: its own context bound to a buffer of the frame's size. EGL: a GlContext drawing into
  // a framebuffer object of that size (EGL surfaceless has no window buffer).
  osmesa_context* context = nullptr;
  std::vector<std::uint8_t> buffer, pixels;
  std::optional<GlContext> egl;
  RenderTarget target;
  Program program;
  VertexArray vao;
  Buffer vbo;
  GLsizei vertex_count = 0;

  void make_current() {
    if (egl) {
      egl->make_current();
      return;
    }
    if constexpr (detail::kWithOsmesa) {
      if (!detail::bind_osmesa(context, buffer.data(), width, height))
        throw std::runtime_error("OSMesaMakeCurrent failed for the bare frame");
    }
  }
};

BareFrame::BareFrame(const world::OfficeModel& office, const robot::CameraIntrinsics& intrinsics,
                     const Eigen::Isometry3d& camera_to_world)
    : BareFrame(office, intrinsics, camera_to_world, gl_backend_from_environment()) {}

BareFrame::BareFrame(const world::OfficeModel& office, const robot::CameraIntrinsics& intrinsics,
                     const Eigen::Isometry3d& camera_to_world, GlBackend backend)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (std::getenv("LP_NUM_THREADS") == nullptr) ::setenv("LP_NUM_THREADS", "0", 0);
  m.width = intrinsics.width;
  m.height = intrinsics.height;
  m.pixels.resize(static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height) * 4);
  if (backend == GlBackend::Egl) {
    m.egl.emplace(GlBackend::Egl);
    m.target = RenderTarget(m.width, m.height);
    m.target.bind();  // stays bound: this context draws nothing else
  } else if constexpr (detail::kWithOsmesa) {
    m.context = detail::create_osmesa(24);
    if (m.context == nullptr) throw std::runtime_error("OSMesaCreateContextAttribs failed for the bare frame");
    m.buffer.resize(m.pixels.size());
  } else {
    throw GlError(detail::kNoOsmesa);
  }
  m.make_current();
  std::vector<float> positions;
  for (const auto& part : office.parts) {
    for (std::uint32_t i : part.indices) {
      for (int k = 0; k < 3; ++k) positions.push_back(part.positions[i][k]);
    }
  }
  m.vertex_count = static_cast<GLsizei>(positions.size() / 3);
  m.program = build_program("bare", R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_view_projection;
void main() { gl_Position = u_view_projection * vec4(a_position, 1.0); })",
                            R"(#version 330 core
out vec4 o_colour;
void main() { o_colour = vec4(0.8, 0.3, 0.2, 1.0); })");
  m.vao = VertexArray::create();
  m.vbo = Buffer::create();
  gl->BindVertexArray(m.vao.id());
  gl->BindBuffer(GL_ARRAY_BUFFER, m.vbo.id());
  gl->BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size() * sizeof(float)), positions.data(), GL_STATIC_DRAW);
  gl->EnableVertexAttribArray(0);
  gl->VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  gl->UseProgram(m.program.id());
  // The camera's projection is mirrored (top row first): front faces are clockwise.
  const Eigen::Matrix4f vp = camera_view_projection(camera_to_world, intrinsics);
  gl->UniformMatrix4fv(gl->GetUniformLocation(m.program.id(), "u_view_projection"), 1, GL_FALSE, vp.data());
  gl->Enable(GL_DEPTH_TEST);
  gl->Enable(GL_CULL_FACE);
  gl->FrontFace(GL_CW);
  gl->Viewport(0, 0, m.width, m.height);
}

BareFrame::~BareFrame() {
  Impl& m = *impl_;
  if (m.context == nullptr && !m.egl) return;
  try {
    m.make_current();
  } catch (...) {
    return;  // GL objects die with their context
  }
  m.program.reset();
  m.vao.reset();
  m.vbo.reset();
  m.target = RenderTarget();
  if constexpr (detail::kWithOsmesa) {
    if (m.context != nullptr) {
      detail::unbind_osmesa();
      detail::destroy_osmesa(m.context);
    }
  }
}

void BareFrame::frame() {
  Impl& m = *impl_;
  m.make_current();
  gl->ClearColor(0.3f, 0.3f, 0.32f, 1.0f);
  gl->Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl->DrawArrays(GL_TRIANGLES, 0, m.vertex_count);
  gl->ReadPixels(0, 0, m.width, m.height, GL_RGBA, GL_UNSIGNED_BYTE, m.pixels.data());
}

const std::vector<std::uint8_t>& BareFrame::pixels() const { return impl_->pixels; }

Eigen::Isometry3d benchmark_view() {
  const double heading = 8.0 * M_PI / 180.0;
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
  r.col(2) = Eigen::Vector3d::UnitZ();
  r.col(1) = r.col(2).cross(r.col(0));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = r;
  pose.translation() = Eigen::Vector3d(0.35, 0.58, 0.03);
  return pose;
}

}  // namespace officebot::render
