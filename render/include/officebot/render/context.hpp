#pragma once
/// \file An off-screen GL context (RAII, move-only): the only way this project gets OpenGL.
/// Two backends render through Mesa's llvmpipe on the CPU: OSMesa (the default where the build
/// has it) and EGL surfaceless (EGL_MESA_platform_surfaceless, for Mesa 25.1 and later, which
/// dropped OSMesa). A build configured with OFFICEBOT_WITH_OSMESA=OFF has only EGL.
#include <string>
#include <string_view>

struct osmesa_context;  // OSMesaContext, from <GL/osmesa.h>

namespace officebot::render {

class GlApi;  // gl_api.hpp

/// Which library makes the context. Both give the same 4.5 core llvmpipe context and the same
/// bytes for the same scene (docs/rendering.md, "Two backends").
enum class GlBackend {
  OSMesa,  ///< libOSMesa (libosmesa6): the default, where the build has it
  Egl,     ///< libEGL.so.1 (glvnd, libegl1 + libegl-mesa0), loaded at run time, surfaceless platform
};

/// "osmesa" or "egl".
[[nodiscard]] const char* gl_backend_name(GlBackend backend) noexcept;
/// False for OSMesa in a build configured with OFFICEBOT_WITH_OSMESA=OFF; true otherwise.
[[nodiscard]] bool gl_backend_built(GlBackend backend) noexcept;
/// OSMesa where the build has it, else EGL.
[[nodiscard]] GlBackend default_gl_backend() noexcept;
/// "osmesa" or "egl"; anything else throws std::invalid_argument naming the allowed values, and
/// so does "osmesa" in a build without OSMesa (saying so).
[[nodiscard]] GlBackend parse_gl_backend(std::string_view name);
/// The backend named by $OFFICEBOT_GL (unset or empty: default_gl_backend()); a name
/// parse_gl_backend refuses throws std::invalid_argument naming the variable. Read at every call.
[[nodiscard]] GlBackend gl_backend_from_environment();

/// An OpenGL 3.3+ core-profile context rendered by Mesa's llvmpipe off-screen (Mesa 22 returns
/// 4.5 core on both backends). Creating it makes it current in the calling thread. It has no
/// window buffer to draw into: drawing goes to framebuffer objects (RenderTarget).
///
/// One context per thread: a context is current in at most one thread at a time, and GL objects
/// made in it belong to it. Owners (SceneRenderer, OsmesaCamera, TopDownFigure) call
/// make_current() before drawing, so several contexts — of either backend — can take turns in one
/// thread. Make contexts current only through this class: making an EGL context current first
/// releases any OSMesa context of the thread and the other way round, and makes its backend's GL
/// table the thread's (`gl`, gl_api.hpp), so that GL calls always reach the context this class
/// says is current.
///
/// Before the first context of the process is made, LP_NUM_THREADS is set to 0 (rasterise in the
/// calling thread: fastest for camera-sized frames, and one worker per core scales cleanly) unless
/// the user has set it; before the first EGL display, LIBGL_ALWAYS_SOFTWARE=1 likewise (llvmpipe
/// even where a GPU's render node exists). If the renderer is not llvmpipe (e.g.
/// GALLIUM_DRIVER=softpipe, 10-18x slower) a warning goes to stderr once.
///
/// Errors (no context from the backend, libEGL.so.1 missing, no surfaceless platform, a GL
/// function the backend does not give, OSMesa asked of a build without it) throw GlError saying
/// what is missing and what to install or choose instead.
class GlContext {
 public:
  /// The backend of $OFFICEBOT_GL (gl_backend_from_environment(); its std::invalid_argument
  /// comes out of here as GlError).
  GlContext();
  explicit GlContext(GlBackend backend);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  GlContext(GlContext&& other) noexcept;
  GlContext& operator=(GlContext&& other) noexcept;

  /// Makes this context current in the calling thread (cheap when it already is).
  void make_current();
  /// True if this context is current in the calling thread.
  [[nodiscard]] bool is_current() const noexcept;
  /// Unbinds it from the calling thread (so that another thread may take it).
  void release() noexcept;

  [[nodiscard]] GlBackend backend() const noexcept { return backend_; }
  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  [[nodiscard]] const std::string& renderer() const noexcept { return renderer_; }
  /// GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6".
  [[nodiscard]] const std::string& version() const noexcept { return version_; }
  [[nodiscard]] bool is_llvmpipe() const noexcept;
  /// The GL table GL calls go through while this context is current (its backend's: loaded with
  /// OSMesaGetProcAddress or eglGetProcAddress, GlApi::source()). Not on a moved-from context.
  [[nodiscard]] const GlApi& gl_api() const noexcept { return *gl_; }

 private:
  void destroy() noexcept;
  GlBackend backend_ = GlBackend::OSMesa;
  osmesa_context* context_ = nullptr;  // OSMesa
  // OSMesa needs a colour buffer to bind the context to; drawing goes to framebuffer objects,
  // so this one is 1x1. Heap-held so that it does not move with the GlContext.
  unsigned char* buffer_ = nullptr;
  // EGL: the context and the process's one surfaceless display (initialised by the first EGL
  // context and kept until the process ends).
  void* egl_context_ = nullptr;  // EGLContext
  void* egl_display_ = nullptr;  // EGLDisplay
  const GlApi* gl_ = nullptr;    // the backend's GL table (process-wide, never freed)
  std::string renderer_, version_;
};

/// Makes and drops a context of `backend` in the calling thread: throws GlError (what is
/// missing, what to install) when that backend cannot give one. Commands call it once before
/// any work, so that a missing EGL is one clear error rather than a failure in every trial.
void check_gl_backend(GlBackend backend);

}  // namespace officebot::render
