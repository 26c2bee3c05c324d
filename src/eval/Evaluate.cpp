// src/eval/Evaluate.cpp — evaluators feeding immediate mode (GL 1.5 §5.1). An evaluation sets
// the evaluated colour, normal and texture coordinate as glColor/glNormal/glTexCoord would, emits
// the vertex, then puts the current values back: evaluated values never become current (§5.1;
// the reference does the same, probed). Texture coordinates go to unit 0 (glTexCoord); of several
// enabled texture maps the highest-dimensional one is used, as of VERTEX_3/VERTEX_4; an INDEX map
// has no effect in RGBA. With AUTO_NORMAL, a two-dimensional vertex map's point and normal come
// from de Casteljau (cross product of the partials, scaled by 1/sqrtf of its squared length),
// overriding a MAP2_NORMAL (probed).
#include "eval/Evaluate.h"

#include "eval/EvalState.h"
#include "state/api_vertex_impl.h"

namespace gl_compat {
namespace {

// The current values an evaluation may change, saved to be put back.
struct SavedCurrent {
  Vec4 color, tex0;
  float normal[3];
};

SavedCurrent saveCurrent(const Context& c) {
  SavedCurrent s{c.st.current.color, c.st.current.texCoord[0], {}};
  for (int k = 0; k < 3; ++k) s.normal[k] = c.st.current.normal[k];
  return s;
}

void restoreCurrent(Context& c, const SavedCurrent& s, bool colorChanged) {
  if (colorChanged) color4f(s.color.x, s.color.y, s.color.z, s.color.w);  // re-tracks COLOR_MATERIAL
  c.st.current.texCoord[0] = s.tex0;
  for (int k = 0; k < 3; ++k) c.st.current.normal[k] = s.normal[k];
}

// The highest enabled texture-coordinate map, or -1.
int texMap(const GLboolean* enabled) {
  for (int m = kMapTex4; m >= kMapTex1; --m)
    if (enabled[m]) return m;
  return -1;
}

// Sends one evaluated attribute as its immediate-mode command would (missing components
// take the command's defaults: glTexCoord1/2/3 give t = 0, r = 0, q = 1).
void sendAttribute(int m, const float* r) {
  switch (m) {
    case kMapColor4: color4f(r[0], r[1], r[2], r[3]); break;
    case kMapNormal: normal3f(r[0], r[1], r[2]); break;
    case kMapTex1: texCoord4f(0, r[0], 0, 0, 1); break;
    case kMapTex2: texCoord4f(0, r[0], r[1], 0, 1); break;
    case kMapTex3: texCoord4f(0, r[0], r[1], r[2], 1); break;
    case kMapTex4: texCoord4f(0, r[0], r[1], r[2], r[3]); break;
    default: break;  // INDEX: no colour-index mode
  }
}

float mapParam(float x, float x1, float scale) { return (x - x1) * scale; }

}  // namespace

void evalCoord1(Context& c, float u) {
  EvalState& e = evalState(c);
  const GLboolean* on = e.a.map1Enabled;
  const SavedCurrent saved = saveCurrent(c);
  const int tex = texMap(on);
  for (int m : {int(kMapColor4), int(kMapNormal), tex}) {
    if (m < 0 || !on[m]) continue;
    const EvalMap1& map = e.map1[m];
    float r[4] = {0, 0, 0, 1};
    eval::hornerCurve(map.points.data(), kMapDim[m], kMapDim[m], map.order, mapParam(u, map.u1, map.du), r);
    sendAttribute(m, r);
  }
  const int vm = on[kMapVertex4] ? kMapVertex4 : on[kMapVertex3] ? kMapVertex3 : -1;
  if (vm >= 0) {
    const EvalMap1& map = e.map1[vm];
    float p[4] = {0, 0, 0, 1};
    eval::hornerCurve(map.points.data(), kMapDim[vm], kMapDim[vm], map.order, mapParam(u, map.u1, map.du), p);
    vertex4f(p[0], p[1], p[2], p[3]);
  }
  restoreCurrent(c, saved, on[kMapColor4]);
}

void evalCoord2(Context& c, float u, float v) {
  EvalState& e = evalState(c);
  const GLboolean* on = e.a.map2Enabled;
  const SavedCurrent saved = saveCurrent(c);
  const int tex = texMap(on);
  for (int m : {int(kMapColor4), int(kMapNormal), tex}) {
    if (m < 0 || !on[m]) continue;
    const EvalMap2& map = e.map2[m];
    float r[4] = {0, 0, 0, 1};
    eval::hornerSurface(map.points.data(), kMapDim[m], map.uorder, map.vorder, mapParam(u, map.u1, map.du),
                        mapParam(v, map.v1, map.dv), r);
    sendAttribute(m, r);
  }
  const int vm = on[kMapVertex4] ? kMapVertex4 : on[kMapVertex3] ? kMapVertex3 : -1;
  if (vm >= 0) {
    const EvalMap2& map = e.map2[vm];
    const int dim = kMapDim[vm];
    const float uu = mapParam(u, map.u1, map.du), vv = mapParam(v, map.v1, map.dv);
    float p[4] = {0, 0, 0, 1};
    if (e.a.autoNormal) {
      float du[4] = {}, dv[4] = {}, n[3];
      eval::casteljauSurface(map.points.data(), dim, map.uorder, map.vorder, uu, vv, p, du, dv);
      eval::surfaceNormal(p, du, dv, dim, n);
      normal3f(n[0], n[1], n[2]);
    } else {
      eval::hornerSurface(map.points.data(), dim, map.uorder, map.vorder, uu, vv, p);
    }
    vertex4f(p[0], p[1], p[2], p[3]);
  }
  restoreCurrent(c, saved, on[kMapColor4]);
}

void evalPoint1(Context& c, int i) {
  const EvalAttribs& a = evalState(c).a;
  const float du = (a.grid1u2 - a.grid1u1) / float(a.grid1n);
  evalCoord1(c, float(i) * du + a.grid1u1);
}

void evalPoint2(Context& c, int i, int j) {
  const EvalAttribs& a = evalState(c).a;
  const float du = (a.grid2u2 - a.grid2u1) / float(a.grid2un);
  const float dv = (a.grid2v2 - a.grid2v1) / float(a.grid2vn);
  evalCoord2(c, float(i) * du + a.grid2u1, float(j) * dv + a.grid2v1);
}

void evalMesh1(Context& c, GLenum mode, int i1, int i2) {
  const EvalAttribs a = evalState(c).a;
  const float du = (a.grid1u2 - a.grid1u1) / float(a.grid1n);
  float u = a.grid1u1 + float(i1) * du;
  glBegin(mode == GL_POINT ? GL_POINTS : GL_LINE_STRIP);
  for (int i = i1; i <= i2; ++i, u += du) evalCoord1(c, u);
  glEnd();
}

void evalMesh2(Context& c, GLenum mode, int i1, int i2, int j1, int j2) {
  const EvalAttribs a = evalState(c).a;
  const float du = (a.grid2u2 - a.grid2u1) / float(a.grid2un);
  const float dv = (a.grid2v2 - a.grid2v1) / float(a.grid2vn);
  const float u1 = a.grid2u1 + float(i1) * du, v1 = a.grid2v1 + float(j1) * dv;
  switch (mode) {
    case GL_POINT: {
      glBegin(GL_POINTS);
      float v = v1;
      for (int j = j1; j <= j2; ++j, v += dv) {
        float u = u1;
        for (int i = i1; i <= i2; ++i, u += du) evalCoord2(c, u, v);
      }
      glEnd();
      break;
    }
    case GL_LINE: {
      // Rows of constant v, then columns of constant u.
      float v = v1;
      for (int j = j1; j <= j2; ++j, v += dv) {
        glBegin(GL_LINE_STRIP);
        float u = u1;
        for (int i = i1; i <= i2; ++i, u += du) evalCoord2(c, u, v);
        glEnd();
      }
      float u = u1;
      for (int i = i1; i <= i2; ++i, u += du) {
        glBegin(GL_LINE_STRIP);
        float vv = v1;
        for (int j = j1; j <= j2; ++j, vv += dv) evalCoord2(c, u, vv);
        glEnd();
      }
      break;
    }
    case GL_FILL: {
      // One triangle strip per row of cells: (u, v), (u, v + dv) along u.
      float v = v1;
      for (int j = j1; j < j2; ++j, v += dv) {
        glBegin(GL_TRIANGLE_STRIP);
        float u = u1;
        for (int i = i1; i <= i2; ++i, u += du) {
          evalCoord2(c, u, v);
          evalCoord2(c, u, v + dv);
        }
        glEnd();
      }
      break;
    }
    default: break;
  }
}

}  // namespace gl_compat
