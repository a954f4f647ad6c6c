#include "officebot/render/gl_objects.hpp"

#include <cstdio>
#include <string>

namespace officebot::render {
namespace {

Shader compile(const std::string& name, GLenum type, const char* source) {
  Shader shader = Shader::create(type);
  glShaderSource(shader.id(), 1, &source, nullptr);
  glCompileShader(shader.id());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    glGetShaderInfoLog(shader.id(), length, nullptr, log.data());
    throw GlError(name + ": " + (type == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                  " shader does not compile: " + log.c_str());
  }
  return shader;
}

}  // namespace

Program build_program(const std::string& name, const char* vertex_source, const char* fragment_source) {
  const Shader vs = compile(name, GL_VERTEX_SHADER, vertex_source);
  const Shader fs = compile(name, GL_FRAGMENT_SHADER, fragment_source);
  Program program = Program::create();
  glAttachShader(program.id(), vs.id());
  glAttachShader(program.id(), fs.id());
  glLinkProgram(program.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    glGetProgramInfoLog(program.id(), length, nullptr, log.data());
    throw GlError(name + ": program does not link: " + log.c_str());
  }
  glDetachShader(program.id(), vs.id());
  glDetachShader(program.id(), fs.id());
  return program;
}

void check_gl(const char* where) {
  const GLenum error = glGetError();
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
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width > max_size || height > max_size)
    throw GlError("RenderTarget: " + std::to_string(width) + "x" + std::to_string(height) +
                  " exceeds GL_MAX_RENDERBUFFER_SIZE " + std::to_string(max_size));
  auto storage = [&](const Renderbuffer& rb, GLenum format, int s) {
    glBindRenderbuffer(GL_RENDERBUFFER, rb.id());
    if (s > 1)
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, format, width, height);
    else
      glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  };
  auto complete = [&](const char* which) {
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw GlError(std::string("RenderTarget: ") + which + " framebuffer incomplete (status " +
                    std::to_string(status) + ")");
  };
  colour_ = Renderbuffer::create();
  depth_ = Renderbuffer::create();
  storage(colour_, GL_RGBA8, samples_);
  storage(depth_, GL_DEPTH_COMPONENT24, samples_);
  draw_fbo_ = Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  complete("draw");
  if (samples_ > 1) {
    resolve_colour_ = Renderbuffer::create();
    storage(resolve_colour_, GL_RGBA8, 0);
    resolve_fbo_ = Framebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_colour_.id());
    complete("resolve");
  }
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  rgba_.resize(static_cast<std::size_t>(width) * height * 4);
}

void RenderTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_.id());
  glViewport(0, 0, width_, height_);
}

void RenderTarget::read_rgb(std::uint8_t* rgb) const {
  if (samples_ > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_.id());
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_.id());
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_.id());
  }
  // RGBA is llvmpipe's native layout and reads back without conversion (GL_RGB costs ~15 us more
  // at 160x120); dropping alpha here is a few microseconds.
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data());
  const std::size_t n = static_cast<std::size_t>(width_) * height_;
  const std::uint8_t* src = rgba_.data();
  for (std::size_t i = 0; i < n; ++i) {
    rgb[3 * i + 0] = src[4 * i + 0];
    rgb[3 * i + 1] = src[4 * i + 1];
    rgb[3 * i + 2] = src[4 * i + 2];
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

}  // namespace officebot::render
