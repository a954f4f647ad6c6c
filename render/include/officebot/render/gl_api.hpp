#pragma once
/// \file The OpenGL API as OSMesa provides it: include this, never <GL/gl.h> directly.
///
/// GL_GLEXT_PROTOTYPES must be defined before the first GL header so that the 3.x+ entry points
/// (buffers, vertex arrays, shaders, framebuffers) are declared; libOSMesa exports them all.
/// Link only OSMesa for GL (pkg-config `osmesa`): with libGL earlier on the link line GL calls
/// silently do nothing.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/osmesa.h>  // includes <GL/gl.h>, which includes <GL/glext.h>
#include <GL/glext.h>
