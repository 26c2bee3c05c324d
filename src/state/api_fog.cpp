// src/state/api_fog.cpp — fog (GL 1.5 §3.10: glFog{f,i}[v]), the fog coordinate (GL 1.4
// glFogCoord{f,d}[v], §2.7) and the secondary colour (glSecondaryColor3*, §2.7; integer forms by
// table 2.9, as glColor). Current values may be given between glBegin and glEnd; glFog may not.
#include <cmath>

#include "state/api_vertex_impl.h"

using namespace gl_compat;

namespace {

void secondary3f(float r, float g, float b) {
  // Alpha stays 1: glSecondaryColor has no alpha (GL 1.4 §2.7).
  if (Context* ctx = Context::current()) ctx->st.current.secondaryColor = Vec4(r, g, b, 1.0f);
}
void fogCoord1f(float c) {
  if (Context* ctx = Context::current()) ctx->st.current.fogCoord = c;
}

// glFog with n values of params (1, or 4 for FOG_COLOR); isInt: the integer forms, whose
// FOG_COLOR values map [-2^31, 2^31 - 1] to [-1, 1] (table 2.9).
void fog(GLenum pname, const double* v, bool isInt, bool vector) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  FogState& f = ctx->st.fog;
  switch (pname) {
    case GL_FOG_MODE: {
      const GLenum m = GLenum(GLint(v[0]));
      if (m != GL_LINEAR && m != GL_EXP && m != GL_EXP2) return ctx->recordError(GL_INVALID_ENUM);
      f.mode = m;
      break;
    }
    case GL_FOG_DENSITY:
      if (v[0] < 0.0) return ctx->recordError(GL_INVALID_VALUE);  // §3.10
      f.density = float(v[0]);
      break;
    case GL_FOG_START: f.start = float(v[0]); break;
    case GL_FOG_END: f.end = float(v[0]); break;
    case GL_FOG_INDEX: f.index = float(v[0]); break;
    case GL_FOG_COORD_SRC: {
      const GLenum m = GLenum(GLint(v[0]));
      if (m != GL_FOG_COORD && m != GL_FRAGMENT_DEPTH) return ctx->recordError(GL_INVALID_ENUM);
      f.coordSrc = m;
      break;
    }
    case GL_FOG_COLOR:
      if (!vector) return ctx->recordError(GL_INVALID_ENUM);  // a vector parameter (§3.10)
      for (int i = 0; i < 4; ++i) {
        const double c = isInt ? (2.0 * v[i] + 1.0) / 4294967295.0 : v[i];
        f.color[i] = clamp01(float(c));  // clamped when specified
      }
      break;
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
  ctx->markDirty(kDirtyFog);
}

int fogValueCount(GLenum pname) { return pname == GL_FOG_COLOR ? 4 : 1; }

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glFogf(GLenum pname, GLfloat param) {
  const double v[4] = {param, 0, 0, 0};
  fog(pname, v, false, false);
}
GLAPI void GLAPIENTRY glFogi(GLenum pname, GLint param) {
  const double v[4] = {double(param), 0, 0, 0};
  fog(pname, v, true, false);
}
GLAPI void GLAPIENTRY glFogfv(GLenum pname, const GLfloat* params) {
  if (!params) return;
  double v[4] = {0, 0, 0, 0};
  for (int i = 0; i < fogValueCount(pname); ++i) v[i] = params[i];
  fog(pname, v, false, true);
}
GLAPI void GLAPIENTRY glFogiv(GLenum pname, const GLint* params) {
  if (!params) return;
  double v[4] = {0, 0, 0, 0};
  for (int i = 0; i < fogValueCount(pname); ++i) v[i] = double(params[i]);
  fog(pname, v, true, true);
}

GLAPI void GLAPIENTRY glFogCoordf(GLfloat coord) { fogCoord1f(coord); }
GLAPI void GLAPIENTRY glFogCoordfv(const GLfloat* coord) { fogCoord1f(coord[0]); }
GLAPI void GLAPIENTRY glFogCoordd(GLdouble coord) { fogCoord1f(float(coord)); }
GLAPI void GLAPIENTRY glFogCoorddv(const GLdouble* coord) { fogCoord1f(float(coord[0])); }

GLAPI void GLAPIENTRY glSecondaryColor3b(GLbyte red, GLbyte green, GLbyte blue) { secondary3f((2.0f * float(red) + 1.0f) / 255.0f, (2.0f * float(green) + 1.0f) / 255.0f, (2.0f * float(blue) + 1.0f) / 255.0f); }
GLAPI void GLAPIENTRY glSecondaryColor3bv(const GLbyte* v) { secondary3f((2.0f * float(v[0]) + 1.0f) / 255.0f, (2.0f * float(v[1]) + 1.0f) / 255.0f, (2.0f * float(v[2]) + 1.0f) / 255.0f); }
GLAPI void GLAPIENTRY glSecondaryColor3s(GLshort red, GLshort green, GLshort blue) { secondary3f((2.0f * float(red) + 1.0f) / 65535.0f, (2.0f * float(green) + 1.0f) / 65535.0f, (2.0f * float(blue) + 1.0f) / 65535.0f); }
GLAPI void GLAPIENTRY glSecondaryColor3sv(const GLshort* v) { secondary3f((2.0f * float(v[0]) + 1.0f) / 65535.0f, (2.0f * float(v[1]) + 1.0f) / 65535.0f, (2.0f * float(v[2]) + 1.0f) / 65535.0f); }
GLAPI void GLAPIENTRY glSecondaryColor3i(GLint red, GLint green, GLint blue) { secondary3f(float((2.0 * double(red) + 1.0) / 4294967295.0), float((2.0 * double(green) + 1.0) / 4294967295.0), float((2.0 * double(blue) + 1.0) / 4294967295.0)); }
GLAPI void GLAPIENTRY glSecondaryColor3iv(const GLint* v) { secondary3f(float((2.0 * double(v[0]) + 1.0) / 4294967295.0), float((2.0 * double(v[1]) + 1.0) / 4294967295.0), float((2.0 * double(v[2]) + 1.0) / 4294967295.0)); }
GLAPI void GLAPIENTRY glSecondaryColor3f(GLfloat red, GLfloat green, GLfloat blue) { secondary3f(float(red), float(green), float(blue)); }
GLAPI void GLAPIENTRY glSecondaryColor3fv(const GLfloat* v) { secondary3f(float(v[0]), float(v[1]), float(v[2])); }
GLAPI void GLAPIENTRY glSecondaryColor3d(GLdouble red, GLdouble green, GLdouble blue) { secondary3f(float(red), float(green), float(blue)); }
GLAPI void GLAPIENTRY glSecondaryColor3dv(const GLdouble* v) { secondary3f(float(v[0]), float(v[1]), float(v[2])); }
GLAPI void GLAPIENTRY glSecondaryColor3ub(GLubyte red, GLubyte green, GLubyte blue) { secondary3f(float(red) / 255.0f, float(green) / 255.0f, float(blue) / 255.0f); }
GLAPI void GLAPIENTRY glSecondaryColor3ubv(const GLubyte* v) { secondary3f(float(v[0]) / 255.0f, float(v[1]) / 255.0f, float(v[2]) / 255.0f); }
GLAPI void GLAPIENTRY glSecondaryColor3us(GLushort red, GLushort green, GLushort blue) { secondary3f(float(red) / 65535.0f, float(green) / 65535.0f, float(blue) / 65535.0f); }
GLAPI void GLAPIENTRY glSecondaryColor3usv(const GLushort* v) { secondary3f(float(v[0]) / 65535.0f, float(v[1]) / 65535.0f, float(v[2]) / 65535.0f); }
GLAPI void GLAPIENTRY glSecondaryColor3ui(GLuint red, GLuint green, GLuint blue) { secondary3f(float(double(red) / 4294967295.0), float(double(green) / 4294967295.0), float(double(blue) / 4294967295.0)); }
GLAPI void GLAPIENTRY glSecondaryColor3uiv(const GLuint* v) { secondary3f(float(double(v[0]) / 4294967295.0), float(double(v[1]) / 4294967295.0), float(double(v[2]) / 4294967295.0)); }

}  // extern "C"
