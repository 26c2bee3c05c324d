// src/state/api_fragment_ops.cpp — the per-fragment operation setters of GL 1.5 §4.1: alpha test
// (§4.1.4), stencil test (§4.1.5), blending (§4.1.8, glBlendFuncSeparate 1.4, glBlendColor and
// glBlendEquation of the imaging subset, in core since 1.4), logic op (§4.1.10) and occlusion
// queries (§4.1.7). Each one checks, records, marks kDirtyFragment; the EXT/ARB aliases come
// from tools/gen_dispatch.py.
#include <algorithm>

#include "state/Context.h"

using namespace gl_compat;

namespace {

bool validFunc(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

bool validStencilOp(GLenum op) {
  switch (op) {
    case GL_KEEP: case GL_ZERO: case GL_REPLACE: case GL_INCR: case GL_DECR: case GL_INVERT:
    case GL_INCR_WRAP: case GL_DECR_WRAP: return true;
    default: return false;
  }
}

// Source and destination factors of GL 1.5 Table 4.2: every factor is valid on both sides
// (SRC_COLOR as a source and DST_COLOR as a destination since 1.4). SRC_ALPHA_SATURATE is a
// source factor in GL 1.5, but the reference accepts it as a destination too (probed: no error,
// GL_BLEND_DST_RGB reads it back), as later GL versions do, so it is accepted on both sides.
bool validBlendFactor(GLenum f, bool) {
  switch (f) {
    case GL_ZERO: case GL_ONE: case GL_SRC_COLOR: case GL_ONE_MINUS_SRC_COLOR: case GL_DST_COLOR:
    case GL_ONE_MINUS_DST_COLOR: case GL_SRC_ALPHA: case GL_ONE_MINUS_SRC_ALPHA: case GL_DST_ALPHA:
    case GL_ONE_MINUS_DST_ALPHA: case GL_CONSTANT_COLOR: case GL_ONE_MINUS_CONSTANT_COLOR:
    case GL_CONSTANT_ALPHA: case GL_ONE_MINUS_CONSTANT_ALPHA: return true;
    case GL_SRC_ALPHA_SATURATE: return true;
    default: return false;
  }
}

void blendFuncSeparate(GLenum sRGB, GLenum dRGB, GLenum sA, GLenum dA) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!validBlendFactor(sRGB, true) || !validBlendFactor(dRGB, false) || !validBlendFactor(sA, true) ||
      !validBlendFactor(dA, false))
    return ctx->recordError(GL_INVALID_ENUM);
  BlendState& b = ctx->st.blend;
  b.srcRGB = sRGB;
  b.dstRGB = dRGB;
  b.srcA = sA;
  b.dstA = dA;
  ctx->markDirty(kDirtyFragment);
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glAlphaFunc(GLenum func, GLclampf ref) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!validFunc(func)) return ctx->recordError(GL_INVALID_ENUM);
  ctx->st.alphaFunc = func;
  ctx->st.alphaRef = clamp01(ref);  // clamped when specified (§4.1.4)
  ctx->markDirty(kDirtyFragment);
}

GLAPI void GLAPIENTRY glStencilFunc(GLenum func, GLint ref, GLuint mask) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!validFunc(func)) return ctx->recordError(GL_INVALID_ENUM);
  StencilState& s = ctx->st.stencil;
  s.func = func;
  s.ref = ref;  // stored as given; clamped to [0, 2^s - 1] where it is used (§4.1.5)
  s.valueMask = mask;
  ctx->markDirty(kDirtyFragment);
}

GLAPI void GLAPIENTRY glStencilOp(GLenum fail, GLenum zfail, GLenum zpass) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!validStencilOp(fail) || !validStencilOp(zfail) || !validStencilOp(zpass)) return ctx->recordError(GL_INVALID_ENUM);
  StencilState& s = ctx->st.stencil;
  s.fail = fail;
  s.zfail = zfail;
  s.zpass = zpass;
  ctx->markDirty(kDirtyFragment);
}

GLAPI void GLAPIENTRY glStencilMask(GLuint mask) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  ctx->st.stencil.writeMask = mask;
  ctx->markDirty(kDirtyFragment);
}

GLAPI void GLAPIENTRY glBlendFunc(GLenum sfactor, GLenum dfactor) { blendFuncSeparate(sfactor, dfactor, sfactor, dfactor); }

GLAPI void GLAPIENTRY glBlendFuncSeparate(GLenum sRGB, GLenum dRGB, GLenum sA, GLenum dA) {
  blendFuncSeparate(sRGB, dRGB, sA, dA);
}

GLAPI void GLAPIENTRY glBlendColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  float* c = ctx->st.blend.color;
  c[0] = clamp01(r);
  c[1] = clamp01(g);
  c[2] = clamp01(b);
  c[3] = clamp01(a);
  ctx->markDirty(kDirtyFragment);
}

GLAPI void GLAPIENTRY glBlendEquation(GLenum mode) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  switch (mode) {
    case GL_FUNC_ADD: case GL_FUNC_SUBTRACT: case GL_FUNC_REVERSE_SUBTRACT: case GL_MIN: case GL_MAX: break;
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
  ctx->st.blend.equation = mode;
  ctx->markDirty(kDirtyFragment);
}

GLAPI void GLAPIENTRY glLogicOp(GLenum opcode) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (opcode < GL_CLEAR || opcode > GL_SET) return ctx->recordError(GL_INVALID_ENUM);
  ctx->st.logicOp = opcode;
  ctx->markDirty(kDirtyFragment);
}

}  // extern "C"

// --- occlusion queries (GL 1.5 §4.1.7): SAMPLES_PASSED counts the fragments that pass the
// stencil and depth tests between glBeginQuery and glEndQuery (RasterState::countSamples).
extern "C" {

GLAPI void GLAPIENTRY glGenQueries(GLsizei n, GLuint* ids) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (n < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!ids) return;
  GLState& s = ctx->st;
  for (GLsizei i = 0; i < n; ++i) {
    ids[i] = ++s.queryMaxName;
    s.queries[ids[i]] = GLState::QueryObject{};
  }
}

GLAPI void GLAPIENTRY glDeleteQueries(GLsizei n, const GLuint* ids) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (n < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!ids) return;
  GLState& s = ctx->st;
  for (GLsizei i = 0; i < n; ++i) {
    if (ids[i] == s.activeQuery && ids[i] != 0) {  // deleting the active query ends it
      s.activeQuery = 0;
      ctx->markDirty(kDirtyFragment);
    }
    s.queries.erase(ids[i]);
  }
}

GLAPI GLboolean GLAPIENTRY glIsQuery(GLuint id) {
  GLC_CONTEXT_OR_RETURN(GL_FALSE);
  GLC_OUTSIDE_BEGIN_END(GL_FALSE);
  auto it = ctx->st.queries.find(id);
  return it != ctx->st.queries.end() && it->second.everBegun ? GL_TRUE : GL_FALSE;
}

GLAPI void GLAPIENTRY glBeginQuery(GLenum target, GLuint id) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (target != GL_SAMPLES_PASSED) return ctx->recordError(GL_INVALID_ENUM);
  GLState& s = ctx->st;
  if (id == 0 || s.activeQuery != 0) return ctx->recordError(GL_INVALID_OPERATION);
  s.queries[id].everBegun = true;  // a name not from glGenQueries is taken, as GL 1.5 allows
  s.queryMaxName = std::max(s.queryMaxName, id);
  s.activeQuery = id;
  s.activeStart = ctx->rasterState.totals.samplesPassed;
  ctx->markDirty(kDirtyFragment);
}

GLAPI void GLAPIENTRY glEndQuery(GLenum target) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (target != GL_SAMPLES_PASSED) return ctx->recordError(GL_INVALID_ENUM);
  GLState& s = ctx->st;
  if (s.activeQuery == 0) return ctx->recordError(GL_INVALID_OPERATION);
  const uint64_t n = ctx->rasterState.totals.samplesPassed - s.activeStart;
  s.queries[s.activeQuery].result = GLuint(std::min<uint64_t>(n, 0xffffffffu));
  s.activeQuery = 0;
  ctx->markDirty(kDirtyFragment);
}

GLAPI void GLAPIENTRY glGetQueryiv(GLenum target, GLenum pname, GLint* params) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (target != GL_SAMPLES_PASSED) return ctx->recordError(GL_INVALID_ENUM);
  if (!params) return;
  switch (pname) {
    case GL_CURRENT_QUERY: *params = GLint(ctx->st.activeQuery); break;
    case GL_QUERY_COUNTER_BITS: *params = 64; break;  // the reference's count
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
}

static void queryObject(GLuint id, GLenum pname, GLuint* out) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  GLState& s = ctx->st;
  auto it = s.queries.find(id);
  if (it == s.queries.end() || !it->second.everBegun || id == s.activeQuery)
    return ctx->recordError(GL_INVALID_OPERATION);
  switch (pname) {
    case GL_QUERY_RESULT: *out = it->second.result; break;
    case GL_QUERY_RESULT_AVAILABLE: *out = GL_TRUE; break;  // every draw is complete when it returns
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
}

GLAPI void GLAPIENTRY glGetQueryObjectuiv(GLuint id, GLenum pname, GLuint* params) {
  if (params) queryObject(id, pname, params);
}

GLAPI void GLAPIENTRY glGetQueryObjectiv(GLuint id, GLenum pname, GLint* params) {
  if (!params) return;
  GLuint v = GLuint(*params);
  queryObject(id, pname, &v);
  *params = GLint(std::min<GLuint>(v, 0x7fffffffu));
}

}  // extern "C"
