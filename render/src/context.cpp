#include "officebot/render/context.hpp"

#include <cstdlib>
#include <iostream>
#include <mutex>
#include <utility>

#include "officebot/render/gl_api.hpp"
#include "officebot/render/gl_objects.hpp"

namespace officebot::render {
namespace {

std::once_flag g_environment_once;
std::once_flag g_warning_once;

// LP_NUM_THREADS is read by llvmpipe when its screen is made (the first context), so it must
// be set before then; setenv is not thread-safe, hence once, before any context exists.
void prepare_environment() {
  std::call_once(g_environment_once, [] {
    if (std::getenv("LP_NUM_THREADS") == nullptr) ::setenv("LP_NUM_THREADS", "0", 0);
  });
}

std::string gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? std::string(s) : std::string();
}

}  // namespace

GlContext::GlContext() {
  prepare_environment();
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                            OSMESA_DEPTH_BITS, 0,  // drawing goes to framebuffer objects
                            OSMESA_STENCIL_BITS, 0,
                            OSMESA_ACCUM_BITS, 0,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr)
    throw GlError("OSMesaCreateContextAttribs failed: no OpenGL 3.3 core context from OSMesa "
                  "(is libosmesa6 Mesa >= 20 installed?)");
  buffer_ = new unsigned char[4]{};
  if (!OSMesaMakeCurrent(context_, buffer_, GL_UNSIGNED_BYTE, 1, 1)) {
    destroy();
    throw GlError("OSMesaMakeCurrent failed for a new context");
  }
  renderer_ = gl_string(GL_RENDERER);
  version_ = gl_string(GL_VERSION);
  if (!is_llvmpipe()) {
    std::call_once(g_warning_once, [this] {
      std::cerr << "officebot render: warning: GL renderer is '" << renderer_
                << "', not llvmpipe; frames will be 10-18x slower (is GALLIUM_DRIVER set?)\n";
    });
  }
}

GlContext::~GlContext() { destroy(); }

GlContext::GlContext(GlContext&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      buffer_(std::exchange(other.buffer_, nullptr)),
      renderer_(std::move(other.renderer_)),
      version_(std::move(other.version_)) {}

GlContext& GlContext::operator=(GlContext&& other) noexcept {
  if (this != &other) {
    destroy();
    context_ = std::exchange(other.context_, nullptr);
    buffer_ = std::exchange(other.buffer_, nullptr);
    renderer_ = std::move(other.renderer_);
    version_ = std::move(other.version_);
  }
  return *this;
}

void GlContext::destroy() noexcept {
  if (context_ != nullptr) {
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context_);
    context_ = nullptr;
  }
  delete[] buffer_;
  buffer_ = nullptr;
}

void GlContext::make_current() {
  if (context_ == nullptr) throw GlError("GlContext::make_current on a moved-from context");
  if (OSMesaGetCurrentContext() == context_) return;
  if (!OSMesaMakeCurrent(context_, buffer_, GL_UNSIGNED_BYTE, 1, 1))
    throw GlError("OSMesaMakeCurrent failed");
}

bool GlContext::is_current() const noexcept {
  return context_ != nullptr && OSMesaGetCurrentContext() == context_;
}

void GlContext::release() noexcept {
  if (is_current()) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
}

bool GlContext::is_llvmpipe() const noexcept { return renderer_.find("llvmpipe") != std::string::npos; }

}  // namespace officebot::render
