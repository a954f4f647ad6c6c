#pragma once
/// \file The OpenGL API as OSMesa provides it: include this, never <GL/gl.h> directly.
///
/// GL_GLEXT_PROTOTYPES must be defined before the first GL header so that the 3.x+ entry points
/// (buffers, vertex arrays, shaders, framebuffers) are declared; libOSMesa exports them all.
/// Link only OSMesa for GL (pkg-config `osmesa`): with libGL earlier on the link line GL calls
/// silently do nothing.
///
/// The same functions serve both backends (GlBackend): libOSMesa's gl* are stubs that jump
/// through Mesa's shared dispatch (libglapi.so.0), which holds the thread's current Mesa context
/// whether OSMesa or Mesa's EGL made it current (measured on Debian 12's Mesa 22.3.6:
/// docs/rendering.md, "Two backends"; tests/render/egl_test.cpp checks it).
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/osmesa.h>  // includes <GL/gl.h>, which includes <GL/glext.h>
#include <GL/glext.h>
