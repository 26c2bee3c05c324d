// src/state/api_texgen.cpp — texture coordinate generation entry points: glTexGen{i,f,d}[v]
// and glGetTexGen{i,f,d}v on the active texture unit (GL 1.5 §2.10.4 / 2.11.4, Table 6.18;
// state in state/TexGenState.h, per-vertex formulas in texgen/TexGen.h).
//
// As the reference does (Debian 12 Mesa 22.3.6 OSMesa, probed):
// - every form funnels into one float-vector setter: a scalar form sets (param, 0, 0, 0), so
//   glTexGeni(GL_S, GL_EYE_PLANE, 1) is accepted and sets the plane (1, 0, 0, 0);
// - a mode given as a float is truncated (9216.7 reads GL_EYE_LINEAR);
// - SPHERE_MAP on R or Q and REFLECTION_MAP / NORMAL_MAP on Q are INVALID_ENUM, as are an
//   unknown coordinate, pname or mode; nothing changes on error;
// - EYE_PLANE is stored as p · M⁻¹ (M the modelview when specified) and read back so;
// - integer queries of planes truncate toward zero (2.7 reads 2, −3.2 reads −3); the mode
//   reads back as its enum value in every form.
#include <GL/glext.h>

#include <cmath>

#include "state/Context.h"

using namespace gl_compat;

namespace {

// 0..3 for GL_S..GL_Q, else -1.
int coordIndex(GLenum coord) { return coord >= GL_S && coord <= GL_Q ? int(coord - GL_S) : -1; }

bool validMode(int c, GLenum m) {
  switch (m) {
    case GL_OBJECT_LINEAR: case GL_EYE_LINEAR: return true;
    case GL_SPHERE_MAP: return c < 2;
    case GL_REFLECTION_MAP: case GL_NORMAL_MAP: return c < 3;
    default: return false;
  }
}

// A float parameter as the enum the reference reads from it: truncated toward zero.
GLenum enumOf(float v) {
  if (!(v >= -2147483648.0f && v < 2147483648.0f)) return GLenum(0xFFFFFFFFu);
  return GLenum(GLint(v));
}

void setTexGen(GLenum coord, GLenum pname, const float* p) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const int c = coordIndex(coord);
  if (c < 0) return ctx->recordError(GL_INVALID_ENUM);
  TexGenCoordState& cs = ctx->st.tex.units[ctx->st.activeTexture].texGen.coord[c];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: {
      const GLenum m = enumOf(p[0]);
      if (!validMode(c, m)) return ctx->recordError(GL_INVALID_ENUM);
      cs.mode = m;
      break;
    }
    case GL_OBJECT_PLANE: cs.objectPlane = Vec4(p[0], p[1], p[2], p[3]); break;
    case GL_EYE_PLANE: {
      // Baked into eye space now (§2.10.4): p' = p · M⁻¹, M the current modelview; later
      // modelview changes leave it alone. Inverse in double, rounded once (as glClipPlane).
      const glm::dmat4 inv = glm::inverse(glm::dmat4(ctx->st.modelview.top()));
      const glm::dvec4 e = glm::dvec4(p[0], p[1], p[2], p[3]) * inv;  // row vector times matrix
      cs.eyePlane = Vec4(float(e.x), float(e.y), float(e.z), float(e.w));
      break;
    }
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
  ctx->markDirty(kDirtyTexture);
}

// The value of (coord, pname) as up to four floats; false (and INVALID_ENUM) if unknown.
bool getTexGen(GLenum coord, GLenum pname, float* out, int* n) {
  GLC_CONTEXT_OR_RETURN(false);
  GLC_OUTSIDE_BEGIN_END(false);
  const int c = coordIndex(coord);
  if (c < 0) {
    ctx->recordError(GL_INVALID_ENUM);
    return false;
  }
  const TexGenCoordState& cs = ctx->st.tex.units[ctx->st.activeTexture].texGen.coord[c];
  switch (pname) {
    case GL_TEXTURE_GEN_MODE: *n = 1; out[0] = float(cs.mode); return true;
    case GL_OBJECT_PLANE:
    case GL_EYE_PLANE: {
      const Vec4& v = pname == GL_OBJECT_PLANE ? cs.objectPlane : cs.eyePlane;
      *n = 4;
      for (int k = 0; k < 4; ++k) out[k] = v[k];
      return true;
    }
    default: ctx->recordError(GL_INVALID_ENUM); return false;
  }
}

void setScalar(GLenum coord, GLenum pname, float v) {
  const float p[4] = {v, 0, 0, 0};
  setTexGen(coord, pname, p);
}

// Vector forms: MODE reads one value, planes four. A null pointer is ignored.
template <typename T>
void setVector(GLenum coord, GLenum pname, const T* params) {
  if (!params) return;
  float p[4] = {float(params[0]), 0, 0, 0};
  if (pname == GL_OBJECT_PLANE || pname == GL_EYE_PLANE)
    for (int k = 1; k < 4; ++k) p[k] = float(params[k]);
  setTexGen(coord, pname, p);
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glTexGeni(GLenum coord, GLenum pname, GLint param) { setScalar(coord, pname, float(param)); }
GLAPI void GLAPIENTRY glTexGenf(GLenum coord, GLenum pname, GLfloat param) { setScalar(coord, pname, param); }
GLAPI void GLAPIENTRY glTexGend(GLenum coord, GLenum pname, GLdouble param) { setScalar(coord, pname, float(param)); }
GLAPI void GLAPIENTRY glTexGeniv(GLenum coord, GLenum pname, const GLint* params) { setVector(coord, pname, params); }
GLAPI void GLAPIENTRY glTexGenfv(GLenum coord, GLenum pname, const GLfloat* params) { setVector(coord, pname, params); }
GLAPI void GLAPIENTRY glTexGendv(GLenum coord, GLenum pname, const GLdouble* params) { setVector(coord, pname, params); }

GLAPI void GLAPIENTRY glGetTexGeniv(GLenum coord, GLenum pname, GLint* params) {
  float v[4];
  int n = 0;
  if (!getTexGen(coord, pname, v, &n) || !params) return;
  for (int k = 0; k < n; ++k)  // truncated toward zero (probed); out of range saturates
    params[k] = std::isnan(v[k]) ? 0 : v[k] >= 2147483647.0f ? 2147483647 : v[k] <= -2147483648.0f ? GLint(-2147483647 - 1) : GLint(v[k]);
}
GLAPI void GLAPIENTRY glGetTexGenfv(GLenum coord, GLenum pname, GLfloat* params) {
  float v[4];
  int n = 0;
  if (!getTexGen(coord, pname, v, &n) || !params) return;
  for (int k = 0; k < n; ++k) params[k] = v[k];
}
GLAPI void GLAPIENTRY glGetTexGendv(GLenum coord, GLenum pname, GLdouble* params) {
  float v[4];
  int n = 0;
  if (!getTexGen(coord, pname, v, &n) || !params) return;
  for (int k = 0; k < n; ++k) params[k] = double(v[k]);
}

}  // extern "C"
