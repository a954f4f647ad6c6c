#include "officebot/render/context.hpp"

#include <dlfcn.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "context_binding.hpp"
#include "officebot/render/gl_api.hpp"
#include "officebot/render/gl_objects.hpp"

// EGL's types and constants only: its functions come from libEGL.so.1 through dlopen (never
// linked, so that OSMesa users need no EGL and a missing libEGL is an error, not a failed start).
#define EGL_NO_X11 1
#define EGL_EGL_PROTOTYPES 0
#include <EGL/egl.h>
#include <EGL/eglext.h>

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

std::string hex(EGLint code) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04x", static_cast<unsigned>(code));
  return buf;
}

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p != nullptr; p = std::strstr(p + n, name)) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

// --- EGL, loaded at run time ---------------------------------------------------------------------

// The EGL entry points used, from glvnd's libEGL.so.1 (which hands them to Mesa's vendor library,
// libEGL_mesa.so.0). Loaded once per process and never unloaded (Mesa keeps threads and
// thread-local state that must not outlive their code).
struct EglApi {
  std::string error;  // empty when loaded
  PFNEGLQUERYSTRINGPROC QueryString = nullptr;
  PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
  PFNEGLGETPLATFORMDISPLAYPROC GetPlatformDisplay = nullptr;        // EGL 1.5
  PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplayEXT = nullptr;  // EGL_EXT_platform_base
  PFNEGLINITIALIZEPROC Initialize = nullptr;
  PFNEGLTERMINATEPROC Terminate = nullptr;
  PFNEGLBINDAPIPROC BindAPI = nullptr;
  PFNEGLCHOOSECONFIGPROC ChooseConfig = nullptr;
  PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
  PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
  PFNEGLGETCURRENTCONTEXTPROC GetCurrentContext = nullptr;
  PFNEGLGETCURRENTDISPLAYPROC GetCurrentDisplay = nullptr;
  PFNEGLGETERRORPROC GetError = nullptr;
};

std::atomic<const EglApi*> g_egl_loaded{nullptr};  // set once libEGL is loaded and complete

template <class F>
bool bind_symbol(void* library, const char* name, F& f, std::string& error) {
  f = reinterpret_cast<F>(::dlsym(library, name));
  if (f == nullptr && error.empty()) error = std::string("libEGL.so.1 has no ") + name;
  return f != nullptr;
}

const EglApi& egl_api() {
  static const EglApi api = [] {
    EglApi a;
    void* library = ::dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
      const char* why = ::dlerror();
      a.error = std::string("cannot load libEGL.so.1 (") + (why ? why : "unknown reason") +
                "): install libegl1 and libegl-mesa0, or choose --gl osmesa";
      return a;
    }
    bind_symbol(library, "eglQueryString", a.QueryString, a.error);
    bind_symbol(library, "eglGetProcAddress", a.GetProcAddress, a.error);
    bind_symbol(library, "eglInitialize", a.Initialize, a.error);
    bind_symbol(library, "eglTerminate", a.Terminate, a.error);
    bind_symbol(library, "eglBindAPI", a.BindAPI, a.error);
    bind_symbol(library, "eglChooseConfig", a.ChooseConfig, a.error);
    bind_symbol(library, "eglCreateContext", a.CreateContext, a.error);
    bind_symbol(library, "eglDestroyContext", a.DestroyContext, a.error);
    bind_symbol(library, "eglMakeCurrent", a.MakeCurrent, a.error);
    bind_symbol(library, "eglGetCurrentContext", a.GetCurrentContext, a.error);
    bind_symbol(library, "eglGetCurrentDisplay", a.GetCurrentDisplay, a.error);
    bind_symbol(library, "eglGetError", a.GetError, a.error);
    if (!a.error.empty()) return a;
    a.GetPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYPROC>(::dlsym(library, "eglGetPlatformDisplay"));
    a.GetPlatformDisplayEXT =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(a.GetProcAddress("eglGetPlatformDisplayEXT"));
    if (a.GetPlatformDisplay == nullptr && a.GetPlatformDisplayEXT == nullptr)
      a.error = "libEGL.so.1 has neither eglGetPlatformDisplay nor eglGetPlatformDisplayEXT";
    return a;
  }();
  static const bool published = api.error.empty() && (g_egl_loaded.store(&api, std::memory_order_release), true);
  (void)published;
  return api;
}

// The process's surfaceless display: initialised by the first EGL context and kept until the
// process ends, like libEGL itself. (Terminating it with the last context was tried: Mesa then
// unloads its driver, and LeakSanitizer reports LLVM's allocations that the unloaded driver held,
// 112 bytes per display; and every later context paid the driver's load and screen again.)
struct EglDisplay {
  std::string error;  // empty when initialised
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLConfig config = nullptr;  // EGL_NO_CONFIG_KHR when the display makes contexts without one
};

EglDisplay make_egl_display(const EglApi& egl) {
  EglDisplay d;
  const char* client = egl.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_MESA_platform_surfaceless")) {
    d.error = std::string("libEGL.so.1 offers no EGL_MESA_platform_surfaceless (client extensions: ") +
              (client && *client ? client : "none") + "): is Mesa's EGL vendor (libegl-mesa0) installed? Or choose --gl osmesa";
    return d;
  }
  // Before the display exists: llvmpipe even where a GPU's render node is present (the golden
  // images and the determinism rules are llvmpipe's), unless the user chose otherwise.
  if (std::getenv("LIBGL_ALWAYS_SOFTWARE") == nullptr) ::setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
  EGLDisplay display = egl.GetPlatformDisplay
                           ? egl.GetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                           : egl.GetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) {
    d.error = "no surfaceless display (eglGetPlatformDisplay error " + hex(egl.GetError()) + "); or choose --gl osmesa";
    return d;
  }
  EGLint major = 0, minor = 0;
  if (!egl.Initialize(display, &major, &minor)) {
    d.error = "eglInitialize of the surfaceless display failed (error " + hex(egl.GetError()) +
              "): is libgl1-mesa-dri (llvmpipe's swrast_dri.so) installed? Or choose --gl osmesa";
    return d;
  }
  const char* extensions = egl.QueryString(display, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context")) {
    egl.Terminate(display);
    d.error = "the surfaceless display lacks EGL_KHR_surfaceless_context";
    return d;
  }
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(extensions, "EGL_KHR_no_config_context") && !has_extension(extensions, "EGL_MESA_configless_context")) {
    const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint count = 0;
    if (!egl.ChooseConfig(display, wanted, &config, 1, &count) || count < 1) {
      egl.Terminate(display);
      d.error = "the surfaceless display has no desktop OpenGL config";
      return d;
    }
  }
  d.display = display;
  d.config = config;
  return d;
}

// Throws GlError saying what is missing.
const EglDisplay& egl_display() {
  const EglApi& egl = egl_api();
  if (!egl.error.empty()) throw GlError("EGL backend: " + egl.error);
  static const EglDisplay d = make_egl_display(egl);
  if (!d.error.empty()) throw GlError("EGL backend: " + d.error);
  return d;
}

const EglApi* egl_if_loaded() noexcept { return g_egl_loaded.load(std::memory_order_acquire); }

// True when an EGL context is current in this thread. OSMesa's binds release EGL first and EGL's
// release OSMesa first, so at most one of the two is bound in a thread at any time.
bool egl_bound() noexcept {
  const EglApi* egl = egl_if_loaded();
  return egl != nullptr && egl->GetCurrentContext() != EGL_NO_CONTEXT;
}

}  // namespace

// --- binding (context_binding.hpp) ----------------------------------------------------------------

namespace detail {

bool bind_osmesa(osmesa_context* context, void* buffer, int width, int height) noexcept {
  // One set of gl* functions (libOSMesa's) dispatches to whichever Mesa context libglapi holds
  // as current; an EGL context left bound would still look current to EGL after OSMesa took
  // the thread, so it is released first.
  if (const EglApi* egl = egl_if_loaded(); egl != nullptr && egl->GetCurrentContext() != EGL_NO_CONTEXT)
    egl->MakeCurrent(egl->GetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  return OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, width, height) != 0;
}

bool osmesa_is_current(const osmesa_context* context) noexcept {
  // With an EGL context current, OSMesaGetCurrentContext would look into that (foreign) context.
  return context != nullptr && !egl_bound() && OSMesaGetCurrentContext() == context;
}

void unbind_osmesa() noexcept { OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }

}  // namespace detail

// --- GlContext ------------------------------------------------------------------------------------

const char* gl_backend_name(GlBackend backend) noexcept { return backend == GlBackend::Egl ? "egl" : "osmesa"; }

GlBackend parse_gl_backend(std::string_view name) {
  if (name == "osmesa") return GlBackend::OSMesa;
  if (name == "egl") return GlBackend::Egl;
  throw std::invalid_argument("'" + std::string(name) + "' is not a GL backend: expected osmesa or egl");
}

GlBackend gl_backend_from_environment() {
  const char* env = std::getenv("OFFICEBOT_GL");
  if (env == nullptr || *env == '\0') return GlBackend::OSMesa;
  try {
    return parse_gl_backend(env);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("OFFICEBOT_GL: ") + e.what());
  }
}

namespace {

GlBackend backend_from_environment_or_gl_error() {
  try {
    return gl_backend_from_environment();
  } catch (const std::invalid_argument& e) {
    throw GlError(e.what());
  }
}

}  // namespace

GlContext::GlContext() : GlContext(backend_from_environment_or_gl_error()) {}

GlContext::GlContext(GlBackend backend) : backend_(backend) {
  prepare_environment();
  if (backend_ == GlBackend::OSMesa) {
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
    if (!detail::bind_osmesa(context_, buffer_, 1, 1)) {
      destroy();
      throw GlError("OSMesaMakeCurrent failed for a new context");
    }
  } else {
    const EglDisplay& d = egl_display();
    egl_display_ = d.display;
    const EglApi& egl = egl_api();
    // eglBindAPI is per thread: desktop OpenGL, not the default OpenGL ES.
    if (!egl.BindAPI(EGL_OPENGL_API)) {
      destroy();
      throw GlError("EGL backend: eglBindAPI(EGL_OPENGL_API) failed (error " + hex(egl.GetError()) + ")");
    }
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3,
                                 EGL_CONTEXT_MINOR_VERSION, 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    egl_context_ = egl.CreateContext(d.display, d.config, EGL_NO_CONTEXT, attributes);
    if (egl_context_ == EGL_NO_CONTEXT) {
      const EGLint error = egl.GetError();
      destroy();
      throw GlError("EGL backend: eglCreateContext gave no OpenGL 3.3 core context (error " + hex(error) + ")");
    }
    try {
      make_current();
    } catch (...) {
      destroy();
      throw;
    }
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
    : backend_(other.backend_),
      context_(std::exchange(other.context_, nullptr)),
      buffer_(std::exchange(other.buffer_, nullptr)),
      egl_context_(std::exchange(other.egl_context_, nullptr)),
      egl_display_(std::exchange(other.egl_display_, nullptr)),
      renderer_(std::move(other.renderer_)),
      version_(std::move(other.version_)) {}

GlContext& GlContext::operator=(GlContext&& other) noexcept {
  if (this != &other) {
    destroy();
    backend_ = other.backend_;
    context_ = std::exchange(other.context_, nullptr);
    buffer_ = std::exchange(other.buffer_, nullptr);
    egl_context_ = std::exchange(other.egl_context_, nullptr);
    egl_display_ = std::exchange(other.egl_display_, nullptr);
    renderer_ = std::move(other.renderer_);
    version_ = std::move(other.version_);
  }
  return *this;
}

void GlContext::destroy() noexcept {
  if (context_ != nullptr) {
    if (detail::osmesa_is_current(context_)) detail::unbind_osmesa();
    OSMesaDestroyContext(context_);
    context_ = nullptr;
  }
  delete[] buffer_;
  buffer_ = nullptr;
  if (egl_display_ != nullptr) {
    const EglApi& egl = egl_api();
    if (egl_context_ != nullptr) {
      if (egl.GetCurrentContext() == egl_context_)
        egl.MakeCurrent(egl_display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      egl.DestroyContext(egl_display_, egl_context_);
      egl_context_ = nullptr;
    }
    egl_display_ = nullptr;
  }
}

void GlContext::make_current() {
  if (context_ == nullptr && egl_context_ == nullptr) throw GlError("GlContext::make_current on a moved-from context");
  if (is_current()) return;
  if (backend_ == GlBackend::OSMesa) {
    if (!detail::bind_osmesa(context_, buffer_, 1, 1)) throw GlError("OSMesaMakeCurrent failed");
    return;
  }
  const EglApi& egl = egl_api();
  // No EGL context current: any Mesa context libglapi holds is OSMesa's (see bind_osmesa).
  if (egl.GetCurrentContext() == EGL_NO_CONTEXT && OSMesaGetCurrentContext() != nullptr) detail::unbind_osmesa();
  if (!egl.MakeCurrent(egl_display_, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context_))
    throw GlError("EGL backend: eglMakeCurrent (surfaceless) failed (error " + hex(egl.GetError()) + ")");
}

bool GlContext::is_current() const noexcept {
  if (backend_ == GlBackend::OSMesa) return detail::osmesa_is_current(context_);
  return egl_context_ != nullptr && egl_api().GetCurrentContext() == egl_context_;
}

void GlContext::release() noexcept {
  if (!is_current()) return;
  if (backend_ == GlBackend::OSMesa) {
    detail::unbind_osmesa();
  } else {
    egl_api().MakeCurrent(egl_display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

bool GlContext::is_llvmpipe() const noexcept { return renderer_.find("llvmpipe") != std::string::npos; }

void check_gl_backend(GlBackend backend) { GlContext probe(backend); }

}  // namespace officebot::render
