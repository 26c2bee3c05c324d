// src/state/api_fragment_ops.cpp — the per-fragment operation setters of GL 1.5 §4.1: alpha test
// (§4.1.4), stencil test (§4.1.5), blending (§4.1.8, glBlendFuncSeparate 1.4, glBlendColor and
// glBlendEquation of the imaging subset, in core since 1.4) and logic op (§4.1.10). Each one
// checks, records, marks kDirtyFragment; the EXT aliases come from tools/gen_dispatch.py.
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
