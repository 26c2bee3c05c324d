// src/state/api_eval.cpp — the evaluator entry points (GL 1.5 §5.1, §6.1.8): glMap1/2{f,d},
// glGetMap{f,d,i}v, glEvalCoord1/2{f,d}[v], glMapGrid1/2{f,d}, glEvalMesh1/2, glEvalPoint1/2.
// Errors in the reference's order of checks (probed): u1 == u2 and orders outside
// [1, GL_MAX_EVAL_ORDER] are INVALID_VALUE before an unknown target is INVALID_ENUM; strides
// below the map's components are INVALID_VALUE; glMap* with an active texture unit other than
// 0 is INVALID_OPERATION (ARB_multitexture: evaluators feed unit 0 only). The state and the
// evaluation itself live in src/eval/.
#include <cmath>

#include "eval/EvalState.h"
#include "eval/Evaluate.h"
#include "state/Context.h"

using namespace gl_compat;

namespace {

template <class T>
void map1(GLenum target, T u1d, T u2d, GLint stride, GLint order, const T* points) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const float u1 = float(u1d), u2 = float(u2d);
  if (u1 == u2) return ctx->recordError(GL_INVALID_VALUE);
  if (order < 1 || order > eval::kMaxEvalOrder) return ctx->recordError(GL_INVALID_VALUE);
  if (!points) return ctx->recordError(GL_INVALID_VALUE);
  const int m = evalMapIndex(target, 1);
  if (m < 0) return ctx->recordError(GL_INVALID_ENUM);
  const int dim = kMapDim[m];
  if (stride < dim) return ctx->recordError(GL_INVALID_VALUE);
  if (ctx->st.activeTexture != 0) return ctx->recordError(GL_INVALID_OPERATION);
  EvalMap1& map = evalState(*ctx).map1[m];
  map.order = order;
  map.u1 = u1;
  map.u2 = u2;
  map.du = 1.0f / (u2 - u1);
  map.points.resize(size_t(order) * dim);
  for (int i = 0; i < order; ++i)
    for (int k = 0; k < dim; ++k) map.points[size_t(i) * dim + k] = float(points[size_t(i) * stride + k]);
}

template <class T>
void map2(GLenum target, T u1d, T u2d, GLint ustride, GLint uorder, T v1d, T v2d, GLint vstride, GLint vorder,
          const T* points) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const float u1 = float(u1d), u2 = float(u2d), v1 = float(v1d), v2 = float(v2d);
  if (u1 == u2 || uorder < 1 || uorder > eval::kMaxEvalOrder) return ctx->recordError(GL_INVALID_VALUE);
  if (v1 == v2 || vorder < 1 || vorder > eval::kMaxEvalOrder) return ctx->recordError(GL_INVALID_VALUE);
  if (!points) return ctx->recordError(GL_INVALID_VALUE);
  const int m = evalMapIndex(target, 2);
  if (m < 0) return ctx->recordError(GL_INVALID_ENUM);
  const int dim = kMapDim[m];
  if (ustride < dim || vstride < dim) return ctx->recordError(GL_INVALID_VALUE);
  if (ctx->st.activeTexture != 0) return ctx->recordError(GL_INVALID_OPERATION);
  EvalMap2& map = evalState(*ctx).map2[m];
  map.uorder = uorder;
  map.vorder = vorder;
  map.u1 = u1;
  map.u2 = u2;
  map.v1 = v1;
  map.v2 = v2;
  map.du = 1.0f / (u2 - u1);
  map.dv = 1.0f / (v2 - v1);
  map.points.resize(size_t(uorder) * vorder * dim);
  float* out = map.points.data();
  for (int i = 0; i < uorder; ++i)
    for (int j = 0; j < vorder; ++j)
      for (int k = 0; k < dim; ++k) *out++ = float(points[size_t(i) * ustride + size_t(j) * vstride + k]);
}

// glGetMap*: the values of `query` for `target` as doubles; false after recording an error.
// n is the count written (at most kMaxEvalOrder² × 4 for COEFF).
bool getMap(GLenum target, GLenum query, std::vector<double>& out) {
  GLC_CONTEXT_OR_RETURN(false);
  GLC_OUTSIDE_BEGIN_END(false);
  const int m1 = evalMapIndex(target, 1), m2 = evalMapIndex(target, 2);
  if (m1 < 0 && m2 < 0) return ctx->recordError(GL_INVALID_ENUM), false;
  EvalState& e = evalState(*ctx);
  out.clear();
  switch (query) {
    case GL_COEFF:
      if (m1 >= 0) out.assign(e.map1[m1].points.begin(), e.map1[m1].points.end());
      else out.assign(e.map2[m2].points.begin(), e.map2[m2].points.end());
      return true;
    case GL_ORDER:
      if (m1 >= 0) out = {double(e.map1[m1].order)};
      else out = {double(e.map2[m2].uorder), double(e.map2[m2].vorder)};
      return true;
    case GL_DOMAIN:
      if (m1 >= 0) out = {e.map1[m1].u1, e.map1[m1].u2};
      else out = {e.map2[m2].u1, e.map2[m2].u2, e.map2[m2].v1, e.map2[m2].v2};
      return true;
    default: return ctx->recordError(GL_INVALID_ENUM), false;
  }
}

template <class T>
void mapGrid1(GLint un, T u1, T u2) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (un < 1) return ctx->recordError(GL_INVALID_VALUE);
  EvalAttribs& a = evalState(*ctx).a;
  a.grid1n = un;
  a.grid1u1 = float(u1);
  a.grid1u2 = float(u2);
}

template <class T>
void mapGrid2(GLint un, T u1, T u2, GLint vn, T v1, T v2) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (un < 1 || vn < 1) return ctx->recordError(GL_INVALID_VALUE);
  EvalAttribs& a = evalState(*ctx).a;
  a.grid2un = un;
  a.grid2u1 = float(u1);
  a.grid2u2 = float(u2);
  a.grid2vn = vn;
  a.grid2v1 = float(v1);
  a.grid2v2 = float(v2);
}

void coord1(float u) {
  GLC_CONTEXT_OR_RETURN();
  evalCoord1(*ctx, u);
}
void coord2(float u, float v) {
  GLC_CONTEXT_OR_RETURN();
  evalCoord2(*ctx, u, v);
}

// IROUND: to nearest, halves away from zero (probed: 0.5 → 1, -2.5 → -3, 2.6 → 3).
GLint roundAway(double x) { return GLint(x >= 0 ? std::floor(x + 0.5) : -std::floor(-x + 0.5)); }

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glMap1f(GLenum target, GLfloat u1, GLfloat u2, GLint stride, GLint order, const GLfloat* points) {
  map1(target, u1, u2, stride, order, points);
}
GLAPI void GLAPIENTRY glMap1d(GLenum target, GLdouble u1, GLdouble u2, GLint stride, GLint order, const GLdouble* points) {
  map1(target, u1, u2, stride, order, points);
}
GLAPI void GLAPIENTRY glMap2f(GLenum target, GLfloat u1, GLfloat u2, GLint ustride, GLint uorder, GLfloat v1, GLfloat v2,
                              GLint vstride, GLint vorder, const GLfloat* points) {
  map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}
GLAPI void GLAPIENTRY glMap2d(GLenum target, GLdouble u1, GLdouble u2, GLint ustride, GLint uorder, GLdouble v1,
                              GLdouble v2, GLint vstride, GLint vorder, const GLdouble* points) {
  map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
}

GLAPI void GLAPIENTRY glGetMapfv(GLenum target, GLenum query, GLfloat* v) {
  std::vector<double> out;
  if (!v || !getMap(target, query, out)) return;
  for (size_t i = 0; i < out.size(); ++i) v[i] = float(out[i]);
}
GLAPI void GLAPIENTRY glGetMapdv(GLenum target, GLenum query, GLdouble* v) {
  std::vector<double> out;
  if (!v || !getMap(target, query, out)) return;
  for (size_t i = 0; i < out.size(); ++i) v[i] = out[i];
}
GLAPI void GLAPIENTRY glGetMapiv(GLenum target, GLenum query, GLint* v) {
  std::vector<double> out;
  if (!v || !getMap(target, query, out)) return;
  for (size_t i = 0; i < out.size(); ++i) v[i] = roundAway(out[i]);
}

GLAPI void GLAPIENTRY glEvalCoord1f(GLfloat u) { coord1(u); }
GLAPI void GLAPIENTRY glEvalCoord1d(GLdouble u) { coord1(float(u)); }
GLAPI void GLAPIENTRY glEvalCoord1fv(const GLfloat* u) {
  if (u) coord1(u[0]);
}
GLAPI void GLAPIENTRY glEvalCoord1dv(const GLdouble* u) {
  if (u) coord1(float(u[0]));
}
GLAPI void GLAPIENTRY glEvalCoord2f(GLfloat u, GLfloat v) { coord2(u, v); }
GLAPI void GLAPIENTRY glEvalCoord2d(GLdouble u, GLdouble v) { coord2(float(u), float(v)); }
GLAPI void GLAPIENTRY glEvalCoord2fv(const GLfloat* u) {
  if (u) coord2(u[0], u[1]);
}
GLAPI void GLAPIENTRY glEvalCoord2dv(const GLdouble* u) {
  if (u) coord2(float(u[0]), float(u[1]));
}

GLAPI void GLAPIENTRY glMapGrid1f(GLint un, GLfloat u1, GLfloat u2) { mapGrid1(un, u1, u2); }
GLAPI void GLAPIENTRY glMapGrid1d(GLint un, GLdouble u1, GLdouble u2) { mapGrid1(un, u1, u2); }
GLAPI void GLAPIENTRY glMapGrid2f(GLint un, GLfloat u1, GLfloat u2, GLint vn, GLfloat v1, GLfloat v2) {
  mapGrid2(un, u1, u2, vn, v1, v2);
}
GLAPI void GLAPIENTRY glMapGrid2d(GLint un, GLdouble u1, GLdouble u2, GLint vn, GLdouble v1, GLdouble v2) {
  mapGrid2(un, u1, u2, vn, v1, v2);
}

GLAPI void GLAPIENTRY glEvalMesh1(GLenum mode, GLint i1, GLint i2) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (mode != GL_POINT && mode != GL_LINE) return ctx->recordError(GL_INVALID_ENUM);
  evalMesh1(*ctx, mode, i1, i2);
}
GLAPI void GLAPIENTRY glEvalMesh2(GLenum mode, GLint i1, GLint i2, GLint j1, GLint j2) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return ctx->recordError(GL_INVALID_ENUM);
  evalMesh2(*ctx, mode, i1, i2, j1, j2);
}
GLAPI void GLAPIENTRY glEvalPoint1(GLint i) {
  GLC_CONTEXT_OR_RETURN();
  evalPoint1(*ctx, i);
}
GLAPI void GLAPIENTRY glEvalPoint2(GLint i, GLint j) {
  GLC_CONTEXT_OR_RETURN();
  evalPoint2(*ctx, i, j);
}

}  // extern "C"
