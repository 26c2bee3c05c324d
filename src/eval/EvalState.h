// src/eval/EvalState.h — evaluator state (GL 1.5 §5.1, tables 6.31–6.32): the nine one- and
// nine two-dimensional maps, their enables, GL_AUTO_NORMAL and the two grids; plus the hooks
// the shared state code calls (enables, glGet, glPushAttrib(EVAL_BIT)). Lives in
// Context::eval, created on first use (evalState()).
#pragma once
#include <GL/gl.h>

#include <vector>

#include "eval/Bezier.h"

namespace gl_compat {

class Context;

// The map targets in enum order: GL_MAP1_COLOR_4 + i (0x0D90..0x0D98) and GL_MAP2_COLOR_4 + i.
enum EvalMapIndex { kMapColor4, kMapIndex, kMapNormal, kMapTex1, kMapTex2, kMapTex3, kMapTex4, kMapVertex3, kMapVertex4, kMapCount };
// Components per control point of each map.
constexpr int kMapDim[kMapCount] = {4, 1, 3, 1, 2, 3, 4, 3, 4};

// Index of a GL_MAP1_* (dims 1) or GL_MAP2_* (dims 2) target, or -1.
inline int evalMapIndex(GLenum target, int dims) {
  const GLenum first = dims == 1 ? GL_MAP1_COLOR_4 : GL_MAP2_COLOR_4;
  return target >= first && target < first + kMapCount ? int(target - first) : -1;
}

struct EvalMap1 {
  int order = 1;
  float u1 = 0, u2 = 1;
  float du = 1;               // 1 / (u2 - u1), in float: the reference's parameter mapping
  std::vector<float> points;  // order x dim
};

struct EvalMap2 {
  int uorder = 1, vorder = 1;
  float u1 = 0, u2 = 1, v1 = 0, v2 = 1;
  float du = 1, dv = 1;
  std::vector<float> points;  // uorder x vorder x dim, u major
};

// What glPushAttrib(GL_EVAL_BIT) saves (§6.1.14): the enables and the grids, not the maps.
struct EvalAttribs {
  GLboolean map1Enabled[kMapCount] = {}, map2Enabled[kMapCount] = {};
  GLboolean autoNormal = GL_FALSE;
  int grid1n = 1, grid2un = 1, grid2vn = 1;
  float grid1u1 = 0, grid1u2 = 1, grid2u1 = 0, grid2u2 = 1, grid2v1 = 0, grid2v2 = 1;
};

struct EvalState {
  EvalState();
  EvalMap1 map1[kMapCount];
  EvalMap2 map2[kMapCount];
  EvalAttribs a;  // enables and grids
};

// The context's evaluator state, created with the spec's initial values on first use.
EvalState& evalState(Context& c);

// Hook for glEnable/glDisable/glIsEnabled (src/state/api_state.cpp, capabilityFlag): the flag
// of GL_MAP1_*/GL_MAP2_* and GL_AUTO_NORMAL, or nullptr for any other capability. Changing one
// needs no revalidation.
GLboolean* evalCapability(Context& c, GLenum cap);

// Hook for glGet* (src/state/api_get.cpp): GL_MAP1/2_* enables and GL_AUTO_NORMAL (kind 1,
// booleans), GL_MAP1_GRID_DOMAIN, GL_MAP2_GRID_DOMAIN (kind 2, floats), GL_MAP1_GRID_SEGMENTS,
// GL_MAP2_GRID_SEGMENTS, GL_MAX_EVAL_ORDER (kind 0, integers). Writes *n values to v; false if
// pname is none of these.
bool evalQuery(Context& c, GLenum pname, double* v, int* n, int* kind);

// Hooks for glPushAttrib/glPopAttrib(GL_EVAL_BIT) (src/state/AttribStack.cpp).
EvalAttribs saveEvalAttribs(Context& c);
void restoreEvalAttribs(Context& c, const EvalAttribs& saved);

}  // namespace gl_compat
