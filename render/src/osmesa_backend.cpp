// The OSMesa backend (osmesa_backend.hpp); compiled only when the build has OSMesa
// (OFFICEBOT_WITH_OSMESA). The only file of the project that includes <GL/osmesa.h>.
#include "osmesa_backend.hpp"

#include "officebot/render/gl_api.hpp"  // before <GL/osmesa.h>: glcorearb.h's types
#include <GL/osmesa.h>

namespace officebot::render::detail {

const GlApi& osmesa_gl() {
  // OSMesaGetProcAddress gives libglapi's dispatch stubs, which reach whichever Mesa context
  // libglapi holds as current (OSMesa's here).
  static const GlApi api("OSMesaGetProcAddress", [](const char* name) -> GlProc { return OSMesaGetProcAddress(name); });
  return api;
}

osmesa_context* create_osmesa(int depth_bits) {
  (void)osmesa_gl();
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                            OSMESA_DEPTH_BITS, depth_bits,
                            OSMESA_STENCIL_BITS, 0,
                            OSMESA_ACCUM_BITS, 0,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3,
                            0};
  return OSMesaCreateContextAttribs(attributes, nullptr);
}

void destroy_osmesa(osmesa_context* context) noexcept { OSMesaDestroyContext(context); }

bool bind_osmesa(osmesa_context* context, void* buffer, int width, int height) noexcept {
  // An EGL context left bound would still look current to EGL (glvnd) after OSMesa took the
  // thread, so it is released first.
  release_egl();
  if (OSMesaMakeCurrent(context, buffer, GL_UNSIGNED_BYTE, width, height) == 0) return false;
  thread_gl = &osmesa_gl();  // loaded by create_osmesa already: no throw here
  return true;
}

bool osmesa_is_current(const osmesa_context* context) noexcept {
  // With an EGL context current, OSMesaGetCurrentContext would look into that (foreign) context.
  return context != nullptr && !egl_bound() && OSMesaGetCurrentContext() == context;
}

bool osmesa_bound() noexcept { return OSMesaGetCurrentContext() != nullptr; }

void unbind_osmesa() noexcept { OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }

}  // namespace officebot::render::detail
