#pragma once
// Inside render/ only: the OSMesa backend (osmesa_backend.cpp, compiled only when the build has
// OSMesa: CMake option OFFICEBOT_WITH_OSMESA), and what it and context.cpp's EGL side need of each
// other. GlContext and BareFrame (which draws into an OSMesa buffer of its own size) make, bind and
// destroy OSMesa contexts only through these, so that an EGL context of the thread is released
// first and the thread's GL table (gl_api.hpp) follows the bind.
struct osmesa_context;

namespace officebot::render {
class GlApi;
}

namespace officebot::render::detail {

/// True when this build has the OSMesa backend. Without it the OSMesa functions below are
/// declared but not defined: call them only inside `if constexpr (kWithOsmesa)`.
inline constexpr bool kWithOsmesa = OFFICEBOT_WITH_OSMESA != 0;

/// What `--gl osmesa`, OFFICEBOT_GL=osmesa and GlBackend::OSMesa meet in a build without OSMesa.
extern const char* const kNoOsmesa;

/// OSMesa's GL table (OSMesaGetProcAddress), loaded once per process; throws GlError if a
/// function is missing.
const GlApi& osmesa_gl();
/// A new OSMesa context: RGBA, `depth_bits` of depth, no stencil or accumulation buffer,
/// OpenGL 3.3 core. nullptr if OSMesa refused. Loads osmesa_gl() first (its GlError comes out).
osmesa_context* create_osmesa(int depth_bits);
void destroy_osmesa(osmesa_context* context) noexcept;
/// OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, width, height) after releasing the
/// thread's EGL context, if any; the thread's GL table becomes OSMesa's. False if OSMesa refused.
/// For contexts from create_osmesa only.
bool bind_osmesa(osmesa_context* context, void* buffer, int width, int height) noexcept;
/// True if `context` is the thread's current OSMesa context (and no EGL context is current).
bool osmesa_is_current(const osmesa_context* context) noexcept;
/// True if some OSMesa context is bound in this thread. Meaningful only when no EGL context is
/// current (OSMesaGetCurrentContext looks into an EGL context otherwise).
bool osmesa_bound() noexcept;
/// Unbinds the thread's OSMesa context.
void unbind_osmesa() noexcept;

// context.cpp's EGL side, for the OSMesa bind.
/// True when an EGL context is current in this thread.
bool egl_bound() noexcept;
/// Releases the thread's EGL context, if any.
void release_egl() noexcept;

}  // namespace officebot::render::detail
