#pragma once
/// \file The OpenGL functions officebot calls, as a table of function pointers loaded through the
/// backend's GetProcAddress: include this, never <GL/gl.h>.
///
/// A call is `gl->Clear(GL_COLOR_BUFFER_BIT)`: `gl` is the calling thread's table, the one of the
/// GlContext last made current in this thread (GlContext::make_current sets it), and its members
/// are named after the GL functions without the `gl` prefix (glClear -> Clear; the style of
/// glad's multi-context mode). Types and GL_* constants come from Khronos's <GL/glcorearb.h>
/// (Debian: libgl-dev, headers only; nothing is linked for GL): it declares no gl* prototypes
/// here, so a direct glClear(...) does not compile, and no GL library needs to be on the link
/// line.
///
/// Two tables per process at most, each loaded once (thread-safe) when the first context of its
/// backend is made: OSMesa's from OSMesaGetProcAddress (libglapi's dispatch stubs) and EGL's from
/// eglGetProcAddress (glvnd's libGLdispatch stubs). They are not interchangeable: glvnd's stubs
/// reach only contexts made current through glvnd, so a GL call made with EGL's table while an
/// OSMesa context is current does nothing (measured on Debian 12's Mesa 22.3.6,
/// docs/rendering.md "Two backends"). Hence a table per backend and the thread's pointer to
/// the current one.
#if defined(__gl_h_) && !defined(__gl_glcorearb_h_)
#error "include officebot/render/gl_api.hpp before <GL/gl.h> (or <GL/osmesa.h>)"
#endif
#include <GL/glcorearb.h>

namespace officebot::render {

/// What a backend's GetProcAddress returns for a name (nullptr: it has no such function).
using GlProc = void (*)();
using GlProcLookup = GlProc (*)(const char* name);

/// The GL entry points render/ uses (and the tests), all core in OpenGL 3.3 or earlier (the
/// contexts are 3.3+ core), loaded from one backend. To call a new GL function, add a line here.
///
/// Loading checks only that the lookup gives a pointer for every name: Mesa's OSMesaGetProcAddress
/// and glvnd's eglGetProcAddress return a dispatch stub even for a name no GL has, so the
/// functions' presence rests on the context's version (3.3 core, checked when it is made).
class GlApi {
 public:
  /// Loads every function through `lookup`; throws GlError naming `source` (e.g.
  /// "eglGetProcAddress") and the first function it did not give. `source` must outlive the table
  /// (a string literal).
  GlApi(const char* source, GlProcLookup lookup);
  GlApi(const GlApi&) = delete;
  GlApi& operator=(const GlApi&) = delete;
  /// Where the functions came from, e.g. "OSMesaGetProcAddress".
  [[nodiscard]] const char* source() const noexcept { return source_; }

 private:
  // A looked-up address that converts to the member's function pointer type, so that each line
  // below names its type once.
  struct Proc {
    GlProc address;
    template <class F>
    operator F() const noexcept {  // implicit: the point of it
      return reinterpret_cast<F>(address);
    }
  };
  [[nodiscard]] Proc load(const char* name) const;  // throws GlError when the lookup gives nullptr
  // Initialised first (declaration order), then every entry below with load().
  const char* source_;
  GlProcLookup lookup_;

 public:
  // State, clearing, drawing.
  PFNGLGETERRORPROC GetError = load("glGetError");
  PFNGLGETSTRINGPROC GetString = load("glGetString");
  PFNGLGETINTEGERVPROC GetIntegerv = load("glGetIntegerv");
  PFNGLENABLEPROC Enable = load("glEnable");
  PFNGLDISABLEPROC Disable = load("glDisable");
  PFNGLVIEWPORTPROC Viewport = load("glViewport");
  PFNGLCLEARCOLORPROC ClearColor = load("glClearColor");
  PFNGLCLEARDEPTHPROC ClearDepth = load("glClearDepth");
  PFNGLCLEARPROC Clear = load("glClear");
  PFNGLDEPTHFUNCPROC DepthFunc = load("glDepthFunc");
  PFNGLCULLFACEPROC CullFace = load("glCullFace");
  PFNGLFRONTFACEPROC FrontFace = load("glFrontFace");
  PFNGLBLENDFUNCSEPARATEPROC BlendFuncSeparate = load("glBlendFuncSeparate");
  PFNGLDRAWARRAYSPROC DrawArrays = load("glDrawArrays");
  PFNGLDRAWELEMENTSPROC DrawElements = load("glDrawElements");
  PFNGLPIXELSTOREIPROC PixelStorei = load("glPixelStorei");
  PFNGLREADPIXELSPROC ReadPixels = load("glReadPixels");
  PFNGLDRAWBUFFERPROC DrawBuffer = load("glDrawBuffer");
  PFNGLREADBUFFERPROC ReadBuffer = load("glReadBuffer");
  // Buffers and vertex arrays.
  PFNGLGENBUFFERSPROC GenBuffers = load("glGenBuffers");
  PFNGLDELETEBUFFERSPROC DeleteBuffers = load("glDeleteBuffers");
  PFNGLBINDBUFFERPROC BindBuffer = load("glBindBuffer");
  PFNGLBUFFERDATAPROC BufferData = load("glBufferData");
  PFNGLBUFFERSUBDATAPROC BufferSubData = load("glBufferSubData");
  PFNGLGENVERTEXARRAYSPROC GenVertexArrays = load("glGenVertexArrays");
  PFNGLDELETEVERTEXARRAYSPROC DeleteVertexArrays = load("glDeleteVertexArrays");
  PFNGLBINDVERTEXARRAYPROC BindVertexArray = load("glBindVertexArray");
  PFNGLENABLEVERTEXATTRIBARRAYPROC EnableVertexAttribArray = load("glEnableVertexAttribArray");
  PFNGLVERTEXATTRIBPOINTERPROC VertexAttribPointer = load("glVertexAttribPointer");
  PFNGLVERTEXATTRIBIPOINTERPROC VertexAttribIPointer = load("glVertexAttribIPointer");
  // Textures.
  PFNGLGENTEXTURESPROC GenTextures = load("glGenTextures");
  PFNGLDELETETEXTURESPROC DeleteTextures = load("glDeleteTextures");
  PFNGLBINDTEXTUREPROC BindTexture = load("glBindTexture");
  PFNGLACTIVETEXTUREPROC ActiveTexture = load("glActiveTexture");
  PFNGLTEXIMAGE2DPROC TexImage2D = load("glTexImage2D");
  PFNGLTEXIMAGE3DPROC TexImage3D = load("glTexImage3D");
  PFNGLTEXPARAMETERIPROC TexParameteri = load("glTexParameteri");
  // Framebuffers and renderbuffers.
  PFNGLGENFRAMEBUFFERSPROC GenFramebuffers = load("glGenFramebuffers");
  PFNGLDELETEFRAMEBUFFERSPROC DeleteFramebuffers = load("glDeleteFramebuffers");
  PFNGLBINDFRAMEBUFFERPROC BindFramebuffer = load("glBindFramebuffer");
  PFNGLCHECKFRAMEBUFFERSTATUSPROC CheckFramebufferStatus = load("glCheckFramebufferStatus");
  PFNGLFRAMEBUFFERRENDERBUFFERPROC FramebufferRenderbuffer = load("glFramebufferRenderbuffer");
  PFNGLFRAMEBUFFERTEXTURELAYERPROC FramebufferTextureLayer = load("glFramebufferTextureLayer");
  PFNGLBLITFRAMEBUFFERPROC BlitFramebuffer = load("glBlitFramebuffer");
  PFNGLGENRENDERBUFFERSPROC GenRenderbuffers = load("glGenRenderbuffers");
  PFNGLDELETERENDERBUFFERSPROC DeleteRenderbuffers = load("glDeleteRenderbuffers");
  PFNGLBINDRENDERBUFFERPROC BindRenderbuffer = load("glBindRenderbuffer");
  PFNGLRENDERBUFFERSTORAGEPROC RenderbufferStorage = load("glRenderbufferStorage");
  PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC RenderbufferStorageMultisample = load("glRenderbufferStorageMultisample");
  // Shaders and programs.
  PFNGLCREATESHADERPROC CreateShader = load("glCreateShader");
  PFNGLDELETESHADERPROC DeleteShader = load("glDeleteShader");
  PFNGLSHADERSOURCEPROC ShaderSource = load("glShaderSource");
  PFNGLCOMPILESHADERPROC CompileShader = load("glCompileShader");
  PFNGLGETSHADERIVPROC GetShaderiv = load("glGetShaderiv");
  PFNGLGETSHADERINFOLOGPROC GetShaderInfoLog = load("glGetShaderInfoLog");
  PFNGLCREATEPROGRAMPROC CreateProgram = load("glCreateProgram");
  PFNGLDELETEPROGRAMPROC DeleteProgram = load("glDeleteProgram");
  PFNGLATTACHSHADERPROC AttachShader = load("glAttachShader");
  PFNGLDETACHSHADERPROC DetachShader = load("glDetachShader");
  PFNGLLINKPROGRAMPROC LinkProgram = load("glLinkProgram");
  PFNGLGETPROGRAMIVPROC GetProgramiv = load("glGetProgramiv");
  PFNGLGETPROGRAMINFOLOGPROC GetProgramInfoLog = load("glGetProgramInfoLog");
  PFNGLUSEPROGRAMPROC UseProgram = load("glUseProgram");
  PFNGLGETUNIFORMLOCATIONPROC GetUniformLocation = load("glGetUniformLocation");
  PFNGLUNIFORM1IPROC Uniform1i = load("glUniform1i");
  PFNGLUNIFORM1FPROC Uniform1f = load("glUniform1f");
  PFNGLUNIFORM2FPROC Uniform2f = load("glUniform2f");
  PFNGLUNIFORM3FPROC Uniform3f = load("glUniform3f");
  PFNGLUNIFORM4FPROC Uniform4f = load("glUniform4f");
  PFNGLUNIFORM4FVPROC Uniform4fv = load("glUniform4fv");
  PFNGLUNIFORMMATRIX4FVPROC UniformMatrix4fv = load("glUniformMatrix4fv");
};

namespace detail {
// The table of the GlContext last made current in this thread (nullptr before the first).
// Set only by the binds in render/src (GlContext::make_current and the OSMesa bind); releasing a
// context leaves it, so that GL calls after a release go, as before, to the library's
// no-context dispatch, which ignores them.
inline constinit thread_local const GlApi* thread_gl = nullptr;
[[noreturn]] void throw_no_gl_in_thread();
}  // namespace detail

/// `gl->Name(...)`: the calling thread's GL table (see the file comment). Throws GlError when no
/// GlContext was ever made current in this thread.
struct ThreadGl {
  const GlApi* operator->() const {
    const GlApi* api = detail::thread_gl;
    if (api == nullptr) [[unlikely]]
      detail::throw_no_gl_in_thread();
    return api;
  }
};
inline constexpr ThreadGl gl{};

}  // namespace officebot::render
