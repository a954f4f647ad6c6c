#include "officebot/render/gl_api.hpp"

#include <string>

#include "officebot/render/gl_objects.hpp"

namespace officebot::render {

GlApi::GlApi(const char* source, GlProcLookup lookup) : source_(source), lookup_(lookup) {}

GlApi::Proc GlApi::load(const char* name) const {
  const GlProc address = lookup_(name);
  if (address == nullptr) throw GlError(std::string(source_) + " gives no " + name + " (an OpenGL 3.3 core function)");
  return Proc{address};
}

namespace detail {

void throw_no_gl_in_thread() {
  throw GlError("a GL call in a thread where no GlContext was made current (make a GlContext, or call make_current, first)");
}

}  // namespace detail
}  // namespace officebot::render
