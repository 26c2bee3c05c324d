// src/state/api_texture_env.cpp — the texture environment entry points: glTexEnv{f,i}[v] and
// glGetTexEnv{f,i}v (GL 1.5 §3.8.13, state in Table 6.23) for GL_TEXTURE_ENV (mode, colour,
// COMBINE functions, sources, operands and scales) and GL_TEXTURE_FILTER_CONTROL (the unit's
// LOD bias, §3.8.8). State lives in the active unit's TexEnvState (texture/TexEnv.h); the
// fragment pipeline reads it through buildEnvProgram at validation.
//
// Where the spec is silent the reference decides (Debian 12 Mesa 22.3.6 OSMesa, probed):
// - every form funnels into the float vector form: glTexEnvf/i with TEXTURE_ENV_COLOR set the
//   colour to (param, 0, 0, 0) (the integer scalar unnormalised); only glTexEnviv maps the
//   colour's integers onto [-1, 1] as (2c + 1) / (2^32 − 1); enum values given as floats are
//   truncated (7681.7 reads GL_REPLACE);
// - RGB_SCALE / ALPHA_SCALE must be exactly 1, 2 or 4, else INVALID_VALUE (2.5 and 4.0000005
//   are rejected);
// - the colour is clamped to [0, 1] when set; integer queries of it truncate 2147483647·c (as
//   glGetIntegerv does for normalised values, api_get.cpp); integer queries of the LOD bias
//   truncate toward zero (1.6 reads 1, −1.5 reads −1); the bias itself is stored unclamped;
// - ATI_texture_env_combine3 (GL_ZERO / GL_ONE sources, MODULATE_{ADD,SIGNED_ADD,SUBTRACT}_ATI)
//   and EXT_texture_env_dot3 (DOT3_RGB(A)_EXT) are accepted; NV_texture_env_combine4 and point
//   sprites (GL 2.0) are not part of this implementation and are INVALID_ENUM here.
#include <GL/glext.h>

#include <cmath>
#include <cstdint>

#include "state/Context.h"
#include "texture/TexEnv.h"

using namespace gl_compat;

namespace {

// A float parameter as the enum the reference reads from it: truncated toward zero. NaN and
// values out of GLint range give an enum nothing accepts.
GLenum enumOf(float v) {
  if (!(v >= -2147483648.0f && v < 2147483648.0f)) return GLenum(0xFFFFFFFFu);
  return GLenum(GLint(v));
}

bool validMode(GLenum m) {
  return m == GL_REPLACE || m == GL_MODULATE || m == GL_DECAL || m == GL_BLEND || m == GL_ADD ||
         m == GL_COMBINE;
}
bool validAlphaFunc(GLenum f) {
  switch (f) {
    case GL_REPLACE: case GL_MODULATE: case GL_ADD: case GL_ADD_SIGNED: case GL_INTERPOLATE:
    case GL_SUBTRACT: case GL_MODULATE_ADD_ATI: case GL_MODULATE_SIGNED_ADD_ATI:
    case GL_MODULATE_SUBTRACT_ATI:
      return true;
    default: return false;
  }
}
bool validRgbFunc(GLenum f) {
  return validAlphaFunc(f) || f == GL_DOT3_RGB || f == GL_DOT3_RGBA || f == GL_DOT3_RGB_EXT ||
         f == GL_DOT3_RGBA_EXT;
}
bool validSource(GLenum s) {
  return s == GL_TEXTURE || s == GL_CONSTANT || s == GL_PRIMARY_COLOR || s == GL_PREVIOUS || s == GL_ZERO ||
         s == GL_ONE || (s >= GL_TEXTURE0 && s < GL_TEXTURE0 + unsigned(kEnvUnits));
}
bool validRgbOperand(GLenum o) {
  return o == GL_SRC_COLOR || o == GL_ONE_MINUS_SRC_COLOR || o == GL_SRC_ALPHA || o == GL_ONE_MINUS_SRC_ALPHA;
}
bool validAlphaOperand(GLenum o) { return o == GL_SRC_ALPHA || o == GL_ONE_MINUS_SRC_ALPHA; }

float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }  // NaN -> 0

// Index 0..2 of SOURCEn_RGB / SOURCEn_ALPHA / OPERANDn_RGB / OPERANDn_ALPHA, or -1.
int argIndex(GLenum pname, GLenum first) {
  return pname >= first && pname < first + 3 ? int(pname - first) : -1;
}

// The one setter: p[0..3] as floats (the reference's TexEnvfv). Checks, records, changes,
// marks dirty; nothing changes on error.
void setEnv(GLenum target, GLenum pname, const float* p) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  TexEnvState& env = ctx->st.tex.units[ctx->st.activeTexture].env;
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname != GL_TEXTURE_LOD_BIAS) return ctx->recordError(GL_INVALID_ENUM);
    env.lodBias = p[0];  // clamped at use to ±MAX_TEXTURE_LOD_BIAS (§3.8.8), stored as given
    ctx->markDirty(kDirtyTexture);
    return;
  }
  if (target == GL_POINT_SPRITE) {  // ARB_point_sprite: GL_COORD_REPLACE of the active unit
    if (pname != GL_COORD_REPLACE) return ctx->recordError(GL_INVALID_ENUM);
    if (p[0] != 0.0f && p[0] != 1.0f) return ctx->recordError(GL_INVALID_VALUE);  // GL_TRUE/FALSE
    const uint8_t bit = uint8_t(1u << ctx->st.activeTexture);
    uint8_t& cr = ctx->st.lp.coordReplace;
    cr = p[0] != 0.0f ? uint8_t(cr | bit) : uint8_t(cr & ~bit);
    ctx->markDirty(kDirtyRaster);
    return;
  }
  if (target != GL_TEXTURE_ENV) return ctx->recordError(GL_INVALID_ENUM);
  CombineState& cs = env.combine;
  const GLenum e = enumOf(p[0]);
  int k;
  switch (pname) {
    case GL_TEXTURE_ENV_MODE:
      if (!validMode(e)) return ctx->recordError(GL_INVALID_ENUM);
      env.mode = e;
      break;
    case GL_TEXTURE_ENV_COLOR:
      for (int c = 0; c < 4; ++c) env.color[c] = clamp01(p[c]);  // clamped when set (SPEC_NOTES 2)
      break;
    case GL_COMBINE_RGB:
      if (!validRgbFunc(e)) return ctx->recordError(GL_INVALID_ENUM);
      cs.rgbFunc = e;
      break;
    case GL_COMBINE_ALPHA:
      if (!validAlphaFunc(e)) return ctx->recordError(GL_INVALID_ENUM);
      cs.alphaFunc = e;
      break;
    case GL_RGB_SCALE:
    case GL_ALPHA_SCALE:
      if (!(p[0] == 1.0f || p[0] == 2.0f || p[0] == 4.0f)) return ctx->recordError(GL_INVALID_VALUE);
      (pname == GL_RGB_SCALE ? cs.rgbScale : cs.alphaScale) = p[0];
      break;
    default:
      if ((k = argIndex(pname, GL_SOURCE0_RGB)) >= 0) {
        if (!validSource(e)) return ctx->recordError(GL_INVALID_ENUM);
        cs.srcRgb[k] = e;
      } else if ((k = argIndex(pname, GL_SOURCE0_ALPHA)) >= 0) {
        if (!validSource(e)) return ctx->recordError(GL_INVALID_ENUM);
        cs.srcAlpha[k] = e;
      } else if ((k = argIndex(pname, GL_OPERAND0_RGB)) >= 0) {
        if (!validRgbOperand(e)) return ctx->recordError(GL_INVALID_ENUM);
        cs.opRgb[k] = e;
      } else if ((k = argIndex(pname, GL_OPERAND0_ALPHA)) >= 0) {
        if (!validAlphaOperand(e)) return ctx->recordError(GL_INVALID_ENUM);
        cs.opAlpha[k] = e;
      } else {
        return ctx->recordError(GL_INVALID_ENUM);
      }
      break;
  }
  ctx->markDirty(kDirtyTexture);
}

enum class Kind { Enum, Float, Color, Bias };

// One query: out[0..n) as doubles and how the integer form converts them. False with the
// error recorded otherwise.
bool getEnv(GLenum target, GLenum pname, double out[4], int* n, Kind* kind) {
  Context* ctx = Context::current();
  if (!ctx) return false;
  if (ctx->insideBeginEnd()) return ctx->recordError(GL_INVALID_OPERATION), false;
  const TexEnvState& env = ctx->st.tex.units[ctx->st.activeTexture].env;
  *n = 1;
  *kind = Kind::Enum;
  if (target == GL_TEXTURE_FILTER_CONTROL) {
    if (pname != GL_TEXTURE_LOD_BIAS) return ctx->recordError(GL_INVALID_ENUM), false;
    out[0] = env.lodBias;
    *kind = Kind::Bias;
    return true;
  }
  if (target == GL_POINT_SPRITE) {
    if (pname != GL_COORD_REPLACE) return ctx->recordError(GL_INVALID_ENUM), false;
    out[0] = (ctx->st.lp.coordReplace >> ctx->st.activeTexture) & 1u;
    return true;
  }
  if (target != GL_TEXTURE_ENV) return ctx->recordError(GL_INVALID_ENUM), false;
  const CombineState& cs = env.combine;
  int k;
  switch (pname) {
    case GL_TEXTURE_ENV_MODE: out[0] = env.mode; return true;
    case GL_TEXTURE_ENV_COLOR:
      *n = 4;
      *kind = Kind::Color;
      for (int c = 0; c < 4; ++c) out[c] = env.color[c];
      return true;
    case GL_COMBINE_RGB: out[0] = cs.rgbFunc; return true;
    case GL_COMBINE_ALPHA: out[0] = cs.alphaFunc; return true;
    case GL_RGB_SCALE: out[0] = cs.rgbScale; *kind = Kind::Float; return true;
    case GL_ALPHA_SCALE: out[0] = cs.alphaScale; *kind = Kind::Float; return true;
    default:
      if ((k = argIndex(pname, GL_SOURCE0_RGB)) >= 0) out[0] = cs.srcRgb[k];
      else if ((k = argIndex(pname, GL_SOURCE0_ALPHA)) >= 0) out[0] = cs.srcAlpha[k];
      else if ((k = argIndex(pname, GL_OPERAND0_RGB)) >= 0) out[0] = cs.opRgb[k];
      else if ((k = argIndex(pname, GL_OPERAND0_ALPHA)) >= 0) out[0] = cs.opAlpha[k];
      else return ctx->recordError(GL_INVALID_ENUM), false;
      return true;
  }
}

GLint toInt(double v, Kind kind) {
  double r;
  switch (kind) {
    case Kind::Color: r = std::trunc(2147483647.0 * v); break;  // §6.1.2, truncated as the reference
    case Kind::Bias: r = std::trunc(v); break;                  // probed: 1.6 -> 1, -1.5 -> -1
    default: r = std::round(v); break;
  }
  if (!(r == r)) return 0;
  if (r > 2147483647.0) return 2147483647;
  if (r < -2147483648.0) return GLint(-2147483647 - 1);
  return GLint(r);
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glTexEnvf(GLenum target, GLenum pname, GLfloat param) {
  const float p[4] = {param, 0, 0, 0};
  setEnv(target, pname, p);
}
GLAPI void GLAPIENTRY glTexEnvi(GLenum target, GLenum pname, GLint param) {
  const float p[4] = {float(param), 0, 0, 0};
  setEnv(target, pname, p);
}
GLAPI void GLAPIENTRY glTexEnvfv(GLenum target, GLenum pname, const GLfloat* params) {
  if (!params) return;
  float p[4] = {params[0], 0, 0, 0};
  if (pname == GL_TEXTURE_ENV_COLOR && target == GL_TEXTURE_ENV)
    for (int c = 1; c < 4; ++c) p[c] = params[c];
  setEnv(target, pname, p);
}
GLAPI void GLAPIENTRY glTexEnviv(GLenum target, GLenum pname, const GLint* params) {
  if (!params) return;
  float p[4] = {float(params[0]), 0, 0, 0};
  if (pname == GL_TEXTURE_ENV_COLOR && target == GL_TEXTURE_ENV)
    for (int c = 0; c < 4; ++c) p[c] = float((2.0 * double(params[c]) + 1.0) / 4294967295.0);
  setEnv(target, pname, p);
}

GLAPI void GLAPIENTRY glGetTexEnvfv(GLenum target, GLenum pname, GLfloat* params) {
  double v[4];
  int n;
  Kind kind;
  if (!params || !getEnv(target, pname, v, &n, &kind)) return;
  for (int c = 0; c < n; ++c) params[c] = float(v[c]);
}
GLAPI void GLAPIENTRY glGetTexEnviv(GLenum target, GLenum pname, GLint* params) {
  double v[4];
  int n;
  Kind kind;
  if (!params || !getEnv(target, pname, v, &n, &kind)) return;
  for (int c = 0; c < n; ++c) params[c] = toInt(double(float(v[c])), kind);
}

}  // extern "C"
