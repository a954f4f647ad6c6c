#include "officebot/render/gl_objects.hpp"

#include <cstdio>
#include <string>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define OFFICEBOT_RENDER_X86 1
#endif

namespace officebot::render {
namespace {

Shader compile(const std::string& name, GLenum type, const char* source) {
  Shader shader = Shader::create(type);
  gl->ShaderSource(shader.id(), 1, &source, nullptr);
  gl->CompileShader(shader.id());
  GLint ok = GL_FALSE;
  gl->GetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl->GetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    gl->GetShaderInfoLog(shader.id(), length, nullptr, log.data());
    throw GlError(name + ": " + (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                  " shader does not compile: " + log.c_str());
  }
  return shader;
}

// RGBA -> RGB, n pixels.
void drop_alpha_scalar(const std::uint8_t* src, std::uint8_t* dst, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    dst[3 * i + 0] = src[4 * i + 0];
    dst[3 * i + 1] = src[4 * i + 1];
    dst[3 * i + 2] = src[4 * i + 2];
  }
}

#ifdef OFFICEBOT_RENDER_X86
// Four pixels per shuffle: 1.5 us instead of 8 us for a 160x120 frame (a tenth of the frame).
__attribute__((target("ssse3"))) void drop_alpha_ssse3(const std::uint8_t* src, std::uint8_t* dst, std::size_t n) {
  const __m128i keep_rgb = _mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
  std::size_t i = 0;
  // Each store writes 16 bytes of which 12 are pixels: stop 2 pixels early to stay inside dst.
  for (; i + 6 <= n; i += 4) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + 4 * i));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + 3 * i), _mm_shuffle_epi8(v, keep_rgb));
  }
  drop_alpha_scalar(src + 4 * i, dst + 3 * i, n - i);
}
#endif

void drop_alpha(const std::uint8_t* src, std::uint8_t* dst, std::size_t n) {
#ifdef OFFICEBOT_RENDER_X86
  static const bool ssse3 = __builtin_cpu_supports("ssse3");
  if (ssse3) return drop_alpha_ssse3(src, dst, n);
#endif
  drop_alpha_scalar(src, dst, n);
}

}  // namespace

Program build_program(const std::string& name, const char* vertex_source, const char* fragment_source) {
  const Shader vs = compile(name, GL_VERTEX_SHADER, vertex_source);
  const Shader fs = compile(name, GL_FRAGMENT_SHADER, fragment_source);
  Program program = Program::create();
  gl->AttachShader(program.id(), vs.id());
  gl->AttachShader(program.id(), fs.id());
  gl->LinkProgram(program.id());
  GLint ok = GL_FALSE;
  gl->GetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    gl->GetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    gl->GetProgramInfoLog(program.id(), length, nullptr, log.data());
    throw GlError(name + ": program does not link: " + log.c_str());
  }
  gl->DetachShader(program.id(), vs.id());
  gl->DetachShader(program.id(), fs.id());
  return program;
}

void check_gl(const char* where) {
  const GLenum error = gl->GetError();
  if (error != GL_NO_ERROR) throw GlError(std::string("GL error 0x") + [&] {
    char hex[16];
    std::snprintf(hex, sizeof hex, "%04x", static_cast<unsigned>(error));
    return std::string(hex);
  }() + " at " + where);
}

RenderTarget::RenderTarget(int width, int height, int samples)
    : width_(width), height_(height), samples_(samples > 1 ? samples : 0) {
  if (width <= 0 || height <= 0) throw GlError("RenderTarget: size must be positive");
  GLint max_size = 0;
  gl->GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width > max_size || height > max_size)
    throw GlError("RenderTarget: " + std::to_string(width) + "x" + std::to_string(height) +
                  " exceeds GL_MAX_RENDERBUFFER_SIZE " + std::to_string(max_size));
  auto storage = [&](const Renderbuffer& rb, GLenum format, int s) {
    gl->BindRenderbuffer(GL_RENDERBUFFER, rb.id());
    if (s > 1)
      gl->RenderbufferStorageMultisample(GL_RENDERBUFFER, s, format, width, height);
    else
      gl->RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  };
  auto complete = [&](const char* which) {
    const GLenum status = gl->CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw GlError(std::string("RenderTarget: ") + which + " framebuffer incomplete (status " +
                    std::to_string(status) + ")");
  };
  colour_ = Renderbuffer::create();
  depth_ = Renderbuffer::create();
  storage(colour_, GL_RGBA8, samples_);
  storage(depth_, GL_DEPTH_COMPONENT24, samples_);
  draw_fbo_ = Framebuffer::create();
  gl->BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.id());
  gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_.id());
  gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  complete("draw");
  if (samples_ > 1) {
    resolve_colour_ = Renderbuffer::create();
    storage(resolve_colour_, GL_RGBA8, 0);
    resolve_fbo_ = Framebuffer::create();
    gl->BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_.id());
    gl->FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_colour_.id());
    complete("resolve");
  }
  gl->BindRenderbuffer(GL_RENDERBUFFER, 0);
  rgba_.resize(static_cast<std::size_t>(width) * height * 4);
}

void RenderTarget::bind() const {
  gl->BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.id());
  gl->Viewport(0, 0, width_, height_);
}

void RenderTarget::read_rgb(std::uint8_t* rgb) const {
  if (samples_ > 1) {
    gl->BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.id());
    gl->BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.id());
    gl->BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl->BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_.id());
  } else {
    gl->BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.id());
  }
  // RGBA is llvmpipe's native layout and reads back as a copy (GL_RGB costs ~15 us more at
  // 160x120); dropping alpha here costs ~1.5 us.
  gl->PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl->ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data());
  drop_alpha(rgba_.data(), rgb, static_cast<std::size_t>(width_) * height_);
  gl->BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

void RenderTarget::read_rgba(std::uint8_t* rgba) const {
  if (samples_ > 1) throw GlError("RenderTarget::read_rgba: multisampled target");
  gl->BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.id());
  gl->PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl->ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  gl->BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

void RenderTarget::read_depth(float* depth) const {
  if (samples_ > 1) throw GlError("RenderTarget::read_depth: multisampled target");
  gl->BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.id());
  gl->PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl->ReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
  gl->BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

}  // namespace officebot::render
