#pragma once
// Inside render/ only: binding an OSMesa context the way GlContext does (an EGL context of the
// thread is released first), for BareFrame, which draws into an OSMesa buffer of its own size.
struct osmesa_context;

namespace officebot::render::detail {

/// OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, width, height) after releasing the
/// thread's EGL context, if any. False if OSMesa refused.
bool bind_osmesa(osmesa_context* context, void* buffer, int width, int height) noexcept;
/// True if `context` is the thread's current OSMesa context (and no EGL context is current).
bool osmesa_is_current(const osmesa_context* context) noexcept;
/// Unbinds the thread's OSMesa context.
void unbind_osmesa() noexcept;

}  // namespace officebot::render::detail
