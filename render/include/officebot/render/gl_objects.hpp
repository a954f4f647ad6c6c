#pragma once
/// \file RAII owners of GL objects (move-only), and shader-program building.
///
/// An owner deletes its object in the context that is current when it dies: keep it inside the
/// object that also owns (or outlives) the GlContext, and use both from one thread at a time.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "officebot/render/gl_api.hpp"

namespace officebot::render {

/// A GL or OSMesa failure: context creation, shader compile/link, incomplete framebuffer.
class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Owns one GL object name; Traits says how to make and delete it.
template <class Traits>
class GlObject {
 public:
  GlObject() = default;
  /// Makes a new object (needs a current context).
  template <class... Args>
  [[nodiscard]] static GlObject create(Args... args) { return GlObject(Traits::create(args...)); }
  ~GlObject() { reset(); }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  GlObject(GlObject&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  [[nodiscard]] GLuint id() const noexcept { return id_; }
  explicit operator bool() const noexcept { return id_ != 0; }
  void reset() noexcept {
    if (id_ != 0) Traits::destroy(id_);
    id_ = 0;
  }

 private:
  explicit GlObject(GLuint id) : id_(id) {}
  GLuint id_ = 0;
};

namespace gl_traits {
struct Buffer {
  static GLuint create() { GLuint id = 0; gl->GenBuffers(1, &id); return id; }
  static void destroy(GLuint id) { gl->DeleteBuffers(1, &id); }
};
struct VertexArray {
  static GLuint create() { GLuint id = 0; gl->GenVertexArrays(1, &id); return id; }
  static void destroy(GLuint id) { gl->DeleteVertexArrays(1, &id); }
};
struct Framebuffer {
  static GLuint create() { GLuint id = 0; gl->GenFramebuffers(1, &id); return id; }
  static void destroy(GLuint id) { gl->DeleteFramebuffers(1, &id); }
};
struct Renderbuffer {
  static GLuint create() { GLuint id = 0; gl->GenRenderbuffers(1, &id); return id; }
  static void destroy(GLuint id) { gl->DeleteRenderbuffers(1, &id); }
};
struct Texture {
  static GLuint create() { GLuint id = 0; gl->GenTextures(1, &id); return id; }
  static void destroy(GLuint id) { gl->DeleteTextures(1, &id); }
};
struct Shader {
  static GLuint create(GLenum type) { return gl->CreateShader(type); }
  static void destroy(GLuint id) { gl->DeleteShader(id); }
};
struct Program {
  static GLuint create() { return gl->CreateProgram(); }
  static void destroy(GLuint id) { gl->DeleteProgram(id); }
};
}  // namespace gl_traits

using Buffer = GlObject<gl_traits::Buffer>;
using VertexArray = GlObject<gl_traits::VertexArray>;
using Framebuffer = GlObject<gl_traits::Framebuffer>;
using Renderbuffer = GlObject<gl_traits::Renderbuffer>;
using Texture = GlObject<gl_traits::Texture>;
using Shader = GlObject<gl_traits::Shader>;
using Program = GlObject<gl_traits::Program>;

/// Compiles and links a vertex + fragment program; throws GlError with the info log
/// (prefixed by `name`) on failure.
[[nodiscard]] Program build_program(const std::string& name, const char* vertex_source,
                                    const char* fragment_source);

/// Throws GlError naming `where` if glGetError reports an error (a debugging aid; costs a sync).
void check_gl(const char* where);

/// An off-screen colour (RGBA8) + depth (24-bit) framebuffer of one size, optionally multisampled
/// (then resolved into a single-sample framebuffer before read-back).
class RenderTarget {
 public:
  RenderTarget() = default;
  /// Needs a current context. samples = 0 or 1: no multisampling.
  RenderTarget(int width, int height, int samples = 0);
  [[nodiscard]] int width() const noexcept { return width_; }
  [[nodiscard]] int height() const noexcept { return height_; }
  [[nodiscard]] int samples() const noexcept { return samples_; }
  [[nodiscard]] bool empty() const noexcept { return !draw_fbo_; }
  /// Binds it for drawing and sets the viewport to the whole target.
  void bind() const;
  /// Reads the image as 8-bit RGB, GL row 0 first (resolves multisampling first).
  /// Renderers here flip their projection so that GL row 0 is the image's top row.
  void read_rgb(std::uint8_t* rgb) const;
  /// Reads the colour attachment as 8-bit RGBA, GL row 0 first (single-sample targets only:
  /// label passes, where a resolve would mix ids).
  void read_rgba(std::uint8_t* rgba) const;
  /// Reads the depth attachment as window depth in [0, 1] (1 = far plane / nothing drawn),
  /// GL row 0 first (single-sample targets only).
  void read_depth(float* depth) const;

 private:
  int width_ = 0, height_ = 0, samples_ = 0;
  Framebuffer draw_fbo_, resolve_fbo_;
  Renderbuffer colour_, depth_, resolve_colour_;
  mutable std::vector<std::uint8_t> rgba_;  // read-back scratch
};

}  // namespace officebot::render
