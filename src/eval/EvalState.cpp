// src/eval/EvalState.cpp — evaluator state: initial maps (GL 1.5 table 5.1's defaults, as the
// reference reports them through glGetMap) and the hooks the shared state code calls.
#include "eval/EvalState.h"

#include <memory>

#include "state/Context.h"

namespace gl_compat {

namespace {
// The initial value of each map's single control point (§5.1: order 1, domain [0, 1]).
constexpr float kDefaultPoint[kMapCount][4] = {
    {1, 1, 1, 1}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 0}, {0, 0, 0, 0},
    {0, 0, 0, 0}, {0, 0, 0, 1}, {0, 0, 0, 0}, {0, 0, 0, 1}};
}  // namespace

EvalState::EvalState() {
  for (int m = 0; m < kMapCount; ++m) {
    map1[m].points.assign(kDefaultPoint[m], kDefaultPoint[m] + kMapDim[m]);
    map2[m].points.assign(kDefaultPoint[m], kDefaultPoint[m] + kMapDim[m]);
  }
}

EvalState& evalState(Context& c) {
  if (!c.eval) c.eval = std::make_shared<EvalState>();
  return *c.eval;
}

GLboolean* evalCapability(Context& c, GLenum cap) {
  if (cap == GL_AUTO_NORMAL) return &evalState(c).a.autoNormal;
  if (const int m = evalMapIndex(cap, 1); m >= 0) return &evalState(c).a.map1Enabled[m];
  if (const int m = evalMapIndex(cap, 2); m >= 0) return &evalState(c).a.map2Enabled[m];
  return nullptr;
}

bool evalQuery(Context& c, GLenum pname, double* v, int* n, int* kind) {
  if (GLboolean* flag = evalCapability(c, pname)) {
    *kind = 1;
    *n = 1;
    v[0] = *flag ? 1 : 0;
    return true;
  }
  const EvalAttribs& a = evalState(c).a;
  *kind = 0;
  switch (pname) {
    case GL_MAX_EVAL_ORDER: *n = 1; v[0] = eval::kMaxEvalOrder; return true;
    case GL_MAP1_GRID_SEGMENTS: *n = 1; v[0] = a.grid1n; return true;
    case GL_MAP2_GRID_SEGMENTS: *n = 2; v[0] = a.grid2un; v[1] = a.grid2vn; return true;
    case GL_MAP1_GRID_DOMAIN: *kind = 2; *n = 2; v[0] = a.grid1u1; v[1] = a.grid1u2; return true;
    case GL_MAP2_GRID_DOMAIN:
      *kind = 2;
      *n = 4;
      v[0] = a.grid2u1;
      v[1] = a.grid2u2;
      v[2] = a.grid2v1;
      v[3] = a.grid2v2;
      return true;
    default: return false;
  }
}

EvalAttribs saveEvalAttribs(Context& c) { return evalState(c).a; }

void restoreEvalAttribs(Context& c, const EvalAttribs& saved) { evalState(c).a = saved; }

}  // namespace gl_compat
