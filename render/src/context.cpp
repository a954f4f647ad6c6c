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

#include "officebot/render/gl_api.hpp"
#include "officebot/render/gl_objects.hpp"
#include "osmesa_backend.hpp"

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
  const auto* s = reinterpret_cast<const char*>(gl->GetString(name));
  return s ? std::string(s) : std::string();
}

std::string hex(EGLint code) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04x", static_cast<unsigned>(code));
  return buf;
}

// The end of an EGL error: the other backend, where this build has it.
std::string or_osmesa(const char* how) { return detail::kWithOsmesa ? how : ""; }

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
                "): install libegl1 and libegl-mesa0" + or_osmesa(", or choose --gl osmesa");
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
              (client && *client ? client : "none") + "): is Mesa's EGL vendor (libegl-mesa0) installed?" +
              or_osmesa(" Or choose --gl osmesa");
    return d;
  }
  // Before the display exists: llvmpipe even where a GPU's render node is present (the golden
  // images and the determinism rules are llvmpipe's), unless the user chose otherwise.
  if (std::getenv("LIBGL_ALWAYS_SOFTWARE") == nullptr) ::setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
  EGLDisplay display = egl.GetPlatformDisplay
                           ? egl.GetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)
                           : egl.GetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) {
    d.error = "no surfaceless display (eglGetPlatformDisplay error " + hex(egl.GetError()) + ")" + or_osmesa("; or choose --gl osmesa");
    return d;
  }
  EGLint major = 0, minor = 0;
  if (!egl.Initialize(display, &major, &minor)) {
    d.error = "eglInitialize of the surfaceless display failed (error " + hex(egl.GetError()) +
              "): is libgl1-mesa-dri (llvmpipe's swrast_dri.so) installed?" + or_osmesa(" Or choose --gl osmesa");
    return d;
  }
  const char* extensions = egl.QueryString(display, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context")) {
    egl.Terminate(display);
    d.error = "the surfaceless display lacks EGL_KHR_surfaceless_context";
    return d;
  }
  // The GL table (egl_gl) takes core GL 1.x functions such as glClear from eglGetProcAddress too,
  // which EGL promises only with one of these (glvnd's libEGL offers the client one, Mesa's
  // display the other).
  if (!has_extension(client, "EGL_KHR_client_get_all_proc_addresses") &&
      !has_extension(extensions, "EGL_KHR_get_all_proc_addresses")) {
    egl.Terminate(display);
    d.error = std::string("eglGetProcAddress does not give core GL functions here (neither "
                          "EGL_KHR_client_get_all_proc_addresses nor EGL_KHR_get_all_proc_addresses)") +
              or_osmesa("; or choose --gl osmesa");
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

// EGL's GL table: glvnd's libGLdispatch stubs, which reach the context glvnd made current (an
// EGL one), never an OSMesa context. Loaded once per process, by the first EGL context.
const GlApi& egl_gl() {
  static const GlApi api("eglGetProcAddress", [](const char* name) -> GlProc { return egl_api().GetProcAddress(name); });
  return api;
}

}  // namespace

// --- between the backends (osmesa_backend.hpp) ----------------------------------------------------

namespace detail {

const char* const kNoOsmesa =
    "this build of officebot has no OSMesa backend (configured with OFFICEBOT_WITH_OSMESA=OFF): choose --gl egl";

// OSMesa's binds release EGL first and EGL's release OSMesa first, so at most one of the two is
// bound in a thread at any time.
bool egl_bound() noexcept {
  const EglApi* egl = egl_if_loaded();
  return egl != nullptr && egl->GetCurrentContext() != EGL_NO_CONTEXT;
}

void release_egl() noexcept {
  if (const EglApi* egl = egl_if_loaded(); egl != nullptr && egl->GetCurrentContext() != EGL_NO_CONTEXT)
    egl->MakeCurrent(egl->GetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

}  // namespace detail

// --- GlContext ------------------------------------------------------------------------------------

const char* gl_backend_name(GlBackend backend) noexcept { return backend == GlBackend::Egl ? "egl" : "osmesa"; }

bool gl_backend_built(GlBackend backend) noexcept { return backend == GlBackend::Egl || detail::kWithOsmesa; }

GlBackend default_gl_backend() noexcept { return detail::kWithOsmesa ? GlBackend::OSMesa : GlBackend::Egl; }

GlBackend parse_gl_backend(std::string_view name) {
  if (name == "osmesa") {
    if (!gl_backend_built(GlBackend::OSMesa)) throw std::invalid_argument("'osmesa': " + std::string(detail::kNoOsmesa));
    return GlBackend::OSMesa;
  }
  if (name == "egl") return GlBackend::Egl;
  throw std::invalid_argument("'" + std::string(name) + "' is not a GL backend: expected " +
                              (gl_backend_built(GlBackend::OSMesa) ? "osmesa or egl" : "egl (this build has no OSMesa)"));
}

GlBackend gl_backend_from_environment() {
  const char* env = std::getenv("OFFICEBOT_GL");
  if (env == nullptr || *env == '\0') return default_gl_backend();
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
    if constexpr (detail::kWithOsmesa) {
      gl_ = &detail::osmesa_gl();
      context_ = detail::create_osmesa(0);  // no depth buffer: drawing goes to framebuffer objects
      if (context_ == nullptr)
        throw GlError("OSMesaCreateContextAttribs failed: no OpenGL 3.3 core context from OSMesa "
                      "(is libosmesa6 Mesa >= 20 installed?)");
      buffer_ = new unsigned char[4]{};
      if (!detail::bind_osmesa(context_, buffer_, 1, 1)) {
        destroy();
        throw GlError("OSMesaMakeCurrent failed for a new context");
      }
    } else {
      throw GlError(detail::kNoOsmesa);
    }
  } else {
    const EglDisplay& d = egl_display();
    egl_display_ = d.display;
    gl_ = &egl_gl();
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
  // Every function of the GL table is core in 3.3: the version is what makes them present (the
  // lookups give a stub for any name).
  GLint major = 0, minor = 0;
  gl->GetIntegerv(GL_MAJOR_VERSION, &major);
  gl->GetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) {
    const std::string version = version_;
    destroy();
    throw GlError(std::string("the ") + gl_backend_name(backend_) + " backend gave OpenGL " + version + ", not 3.3 core or later");
  }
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
      gl_(std::exchange(other.gl_, nullptr)),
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
    gl_ = std::exchange(other.gl_, nullptr);
    renderer_ = std::move(other.renderer_);
    version_ = std::move(other.version_);
  }
  return *this;
}

void GlContext::destroy() noexcept {
  if constexpr (detail::kWithOsmesa) {
    if (context_ != nullptr) {
      if (detail::osmesa_is_current(context_)) detail::unbind_osmesa();
      detail::destroy_osmesa(context_);
      context_ = nullptr;
    }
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
  if (is_current()) {
    detail::thread_gl = gl_;
    return;
  }
  if (backend_ == GlBackend::OSMesa) {
    if constexpr (detail::kWithOsmesa) {
      if (!detail::bind_osmesa(context_, buffer_, 1, 1)) throw GlError("OSMesaMakeCurrent failed");
    }
    return;
  }
  const EglApi& egl = egl_api();
  // No EGL context current: any Mesa context bound in this thread is OSMesa's (see bind_osmesa).
  if constexpr (detail::kWithOsmesa) {
    if (egl.GetCurrentContext() == EGL_NO_CONTEXT && detail::osmesa_bound()) detail::unbind_osmesa();
  }
  if (!egl.MakeCurrent(egl_display_, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_context_))
    throw GlError("EGL backend: eglMakeCurrent (surfaceless) failed (error " + hex(egl.GetError()) + ")");
  detail::thread_gl = gl_;
}

bool GlContext::is_current() const noexcept {
  if (backend_ == GlBackend::OSMesa) {
    if constexpr (detail::kWithOsmesa) return detail::osmesa_is_current(context_);
    return false;
  }
  return egl_context_ != nullptr && egl_api().GetCurrentContext() == egl_context_;
}

void GlContext::release() noexcept {
  if (!is_current()) return;
  if (backend_ == GlBackend::OSMesa) {
    if constexpr (detail::kWithOsmesa) detail::unbind_osmesa();
  } else {
    egl_api().MakeCurrent(egl_display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

bool GlContext::is_llvmpipe() const noexcept { return renderer_.find("llvmpipe") != std::string::npos; }

void check_gl_backend(GlBackend backend) { GlContext probe(backend); }

}  // namespace officebot::render
