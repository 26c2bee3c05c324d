// src/state/api_multitexcoord.cpp — glMultiTexCoord* (GL 1.3, §2.7): the current texture coordinates
// of unit GL_TEXTUREi. Missing coordinates are t = r = 0, q = 1. Written out one function per entry
// point so each is a real, addressable symbol (the ARB names forward to these: tools/gen_dispatch.py).
#include "state/api_vertex_impl.h"

using namespace gl_compat;

extern "C" {

GLAPI void GLAPIENTRY glMultiTexCoord1s(GLenum target, GLshort s) { multiTexCoord4f(target, float(s), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord1sv(GLenum target, const GLshort* v) { multiTexCoord4f(target, float(v[0]), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord1i(GLenum target, GLint s) { multiTexCoord4f(target, float(s), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord1iv(GLenum target, const GLint* v) { multiTexCoord4f(target, float(v[0]), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord1f(GLenum target, GLfloat s) { multiTexCoord4f(target, float(s), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord1fv(GLenum target, const GLfloat* v) { multiTexCoord4f(target, float(v[0]), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord1d(GLenum target, GLdouble s) { multiTexCoord4f(target, float(s), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord1dv(GLenum target, const GLdouble* v) { multiTexCoord4f(target, float(v[0]), 0.0f, 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord2s(GLenum target, GLshort s, GLshort t) { multiTexCoord4f(target, float(s), float(t), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord2sv(GLenum target, const GLshort* v) { multiTexCoord4f(target, float(v[0]), float(v[1]), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord2i(GLenum target, GLint s, GLint t) { multiTexCoord4f(target, float(s), float(t), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord2iv(GLenum target, const GLint* v) { multiTexCoord4f(target, float(v[0]), float(v[1]), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord2f(GLenum target, GLfloat s, GLfloat t) { multiTexCoord4f(target, float(s), float(t), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord2fv(GLenum target, const GLfloat* v) { multiTexCoord4f(target, float(v[0]), float(v[1]), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord2d(GLenum target, GLdouble s, GLdouble t) { multiTexCoord4f(target, float(s), float(t), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord2dv(GLenum target, const GLdouble* v) { multiTexCoord4f(target, float(v[0]), float(v[1]), 0.0f, 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord3s(GLenum target, GLshort s, GLshort t, GLshort r) { multiTexCoord4f(target, float(s), float(t), float(r), 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord3sv(GLenum target, const GLshort* v) { multiTexCoord4f(target, float(v[0]), float(v[1]), float(v[2]), 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord3i(GLenum target, GLint s, GLint t, GLint r) { multiTexCoord4f(target, float(s), float(t), float(r), 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord3iv(GLenum target, const GLint* v) { multiTexCoord4f(target, float(v[0]), float(v[1]), float(v[2]), 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord3f(GLenum target, GLfloat s, GLfloat t, GLfloat r) { multiTexCoord4f(target, float(s), float(t), float(r), 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord3fv(GLenum target, const GLfloat* v) { multiTexCoord4f(target, float(v[0]), float(v[1]), float(v[2]), 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord3d(GLenum target, GLdouble s, GLdouble t, GLdouble r) { multiTexCoord4f(target, float(s), float(t), float(r), 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord3dv(GLenum target, const GLdouble* v) { multiTexCoord4f(target, float(v[0]), float(v[1]), float(v[2]), 1.0f); }
GLAPI void GLAPIENTRY glMultiTexCoord4s(GLenum target, GLshort s, GLshort t, GLshort r, GLshort q) { multiTexCoord4f(target, float(s), float(t), float(r), float(q)); }
GLAPI void GLAPIENTRY glMultiTexCoord4sv(GLenum target, const GLshort* v) { multiTexCoord4f(target, float(v[0]), float(v[1]), float(v[2]), float(v[3])); }
GLAPI void GLAPIENTRY glMultiTexCoord4i(GLenum target, GLint s, GLint t, GLint r, GLint q) { multiTexCoord4f(target, float(s), float(t), float(r), float(q)); }
GLAPI void GLAPIENTRY glMultiTexCoord4iv(GLenum target, const GLint* v) { multiTexCoord4f(target, float(v[0]), float(v[1]), float(v[2]), float(v[3])); }
GLAPI void GLAPIENTRY glMultiTexCoord4f(GLenum target, GLfloat s, GLfloat t, GLfloat r, GLfloat q) { multiTexCoord4f(target, float(s), float(t), float(r), float(q)); }
GLAPI void GLAPIENTRY glMultiTexCoord4fv(GLenum target, const GLfloat* v) { multiTexCoord4f(target, float(v[0]), float(v[1]), float(v[2]), float(v[3])); }
GLAPI void GLAPIENTRY glMultiTexCoord4d(GLenum target, GLdouble s, GLdouble t, GLdouble r, GLdouble q) { multiTexCoord4f(target, float(s), float(t), float(r), float(q)); }
GLAPI void GLAPIENTRY glMultiTexCoord4dv(GLenum target, const GLdouble* v) { multiTexCoord4f(target, float(v[0]), float(v[1]), float(v[2]), float(v[3])); }

}  // extern "C"
