#pragma once
/// \file An OSMesa GL context (RAII, move-only): the only way this project gets OpenGL.
#include <string>

struct osmesa_context;  // OSMesaContext, from <GL/osmesa.h>

namespace officebot::render {

/// An OpenGL 3.3+ core-profile context rendered by Mesa's llvmpipe into memory (OSMesa; Mesa
/// 22 returns 4.5 core). Creating it makes it current in the calling thread.
///
/// One context per thread: a context is current in at most one thread at a time, and GL objects
/// made in it belong to it. Owners (SceneRenderer, OsmesaCamera, TopDownFigure) call
/// make_current() before drawing, so several contexts can take turns in one thread.
///
/// Before the first context of the process is made, LP_NUM_THREADS is set to 0 (rasterise in the
/// calling thread: fastest for camera-sized frames, and one worker per core scales cleanly) unless
/// the user has set it. If the renderer is not llvmpipe (e.g. GALLIUM_DRIVER=softpipe, 10-18x
/// slower) a warning goes to stderr once.
class GlContext {
 public:
  GlContext();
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

  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  [[nodiscard]] const std::string& renderer() const noexcept { return renderer_; }
  /// GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6".
  [[nodiscard]] const std::string& version() const noexcept { return version_; }
  [[nodiscard]] bool is_llvmpipe() const noexcept;

 private:
  void destroy() noexcept;
  osmesa_context* context_ = nullptr;
  // OSMesa needs a colour buffer to bind the context to; drawing goes to framebuffer objects,
  // so this one is 1x1. Heap-held so that it does not move with the GlContext.
  unsigned char* buffer_ = nullptr;
  std::string renderer_, version_;
};

}  // namespace officebot::render
