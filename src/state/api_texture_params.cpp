// src/state/api_texture_params.cpp — texture object parameters: glTexParameter{i,f}[v] and
// glGetTexParameter{i,f}v (GL 1.5 §3.8.4, Table 3.19; defaults Table 6.19). Values the
// sampling session reads later; changing one only marks the texture state dirty.
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

#include "state/Context.h"
#include "state/TextureApi.h"

using namespace gl_compat;

namespace {

bool validMinFilter(GLenum f) {
  return f == GL_NEAREST || f == GL_LINEAR || f == GL_NEAREST_MIPMAP_NEAREST || f == GL_LINEAR_MIPMAP_NEAREST ||
         f == GL_NEAREST_MIPMAP_LINEAR || f == GL_LINEAR_MIPMAP_LINEAR;
}
bool validWrap(GLenum w) {
  return w == GL_REPEAT || w == GL_CLAMP || w == GL_CLAMP_TO_EDGE || w == GL_CLAMP_TO_BORDER || w == GL_MIRRORED_REPEAT;
}
bool validCompareFunc(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }  // GL 1.5 (EXT_shadow_funcs)

// One parameter change. `f` holds the values as floats, `i` as integers (for the integer
// entry points the float is the integer, for the float ones the integer is lround(float) —
// the reference rounds: MAG_FILTER 9728.6 reads LINEAR). intForm: the integer entry points
// (BORDER_COLOR then maps [-2^31, 2^31-1] to [-1, 1], §2.14? as (2c+1)/(2^32-1)).
void setParameter(GLenum target, GLenum pname, const float* f, const GLint* i, bool vector, bool intForm) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const int slot = bindSlot(target);
  if (slot < 0) return ctx->recordError(GL_INVALID_ENUM);
  TextureObject* obj = ctx->st.tex.units[ctx->st.activeTexture].bound[slot];
  SamplerParams& s = obj->sampler;
  const GLenum e = GLenum(i[0]);
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER:
      if (!validMinFilter(e)) return ctx->recordError(GL_INVALID_ENUM);
      s.minFilter = e;
      break;
    case GL_TEXTURE_MAG_FILTER:
      if (e != GL_NEAREST && e != GL_LINEAR) return ctx->recordError(GL_INVALID_ENUM);
      s.magFilter = e;
      break;
    case GL_TEXTURE_WRAP_S: case GL_TEXTURE_WRAP_T: case GL_TEXTURE_WRAP_R:
      if (!validWrap(e)) return ctx->recordError(GL_INVALID_ENUM);
      (pname == GL_TEXTURE_WRAP_S ? s.wrapS : pname == GL_TEXTURE_WRAP_T ? s.wrapT : s.wrapR) = e;
      break;
    case GL_TEXTURE_BORDER_COLOR:
      if (!vector) return ctx->recordError(GL_INVALID_ENUM);
      for (int k = 0; k < 4; ++k) {
        const float v = intForm ? float((2.0 * double(i[k]) + 1.0) / 4294967295.0) : f[k];
        s.borderColor[k] = std::clamp(v, 0.0f, 1.0f);  // clamped when specified (§3.8.4)
      }
      break;
    case GL_TEXTURE_MIN_LOD: s.minLod = f[0]; break;
    case GL_TEXTURE_MAX_LOD: s.maxLod = f[0]; break;
    case GL_TEXTURE_LOD_BIAS: s.lodBias = f[0]; break;  // stored as given; clamped at use (§3.8.8)
    case GL_TEXTURE_BASE_LEVEL:
      if (i[0] < 0) return ctx->recordError(GL_INVALID_VALUE);
      s.baseLevel = i[0];
      break;
    case GL_TEXTURE_MAX_LEVEL:
      if (i[0] < 0) return ctx->recordError(GL_INVALID_VALUE);
      s.maxLevel = i[0];
      break;
    case GL_GENERATE_MIPMAP: s.generateMipmap = i[0] != 0 || f[0] != 0.0f ? GL_TRUE : GL_FALSE; break;
    case GL_TEXTURE_PRIORITY: obj->priority = std::clamp(f[0], 0.0f, 1.0f); break;
    case GL_TEXTURE_COMPARE_MODE:
      if (e != GL_NONE && e != GL_COMPARE_R_TO_TEXTURE) return ctx->recordError(GL_INVALID_ENUM);
      s.compareMode = e;
      break;
    case GL_TEXTURE_COMPARE_FUNC:
      if (!validCompareFunc(e)) return ctx->recordError(GL_INVALID_ENUM);
      s.compareFunc = e;
      break;
    case GL_DEPTH_TEXTURE_MODE:
      if (e != GL_LUMINANCE && e != GL_INTENSITY && e != GL_ALPHA) return ctx->recordError(GL_INVALID_ENUM);
      s.depthTextureMode = e;
      break;
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
  ctx->markDirty(kDirtyTexture);
}

GLint roundParam(float v) {
  if (!(v == v)) return 0;
  return GLint(std::clamp(std::lround(double(v)), -2147483648l, 2147483647l));
}

// Fills out[0..n) as doubles; `normalized` marks values the integer query maps as §6.1.2 does
// (truncating 2147483647 * v, as the reference). False with the error recorded otherwise.
bool getParameter(GLenum target, GLenum pname, double out[4], int* n, bool* normalized) {
  Context* ctx = Context::current();
  if (!ctx) return false;
  if (ctx->insideBeginEnd()) return ctx->recordError(GL_INVALID_OPERATION), false;
  const int slot = bindSlot(target);
  if (slot < 0) return ctx->recordError(GL_INVALID_ENUM), false;
  const TextureObject* obj = ctx->st.tex.units[ctx->st.activeTexture].bound[slot];
  const SamplerParams& s = obj->sampler;
  *n = 1;
  *normalized = false;
  switch (pname) {
    case GL_TEXTURE_MIN_FILTER: out[0] = s.minFilter; return true;
    case GL_TEXTURE_MAG_FILTER: out[0] = s.magFilter; return true;
    case GL_TEXTURE_WRAP_S: out[0] = s.wrapS; return true;
    case GL_TEXTURE_WRAP_T: out[0] = s.wrapT; return true;
    case GL_TEXTURE_WRAP_R: out[0] = s.wrapR; return true;
    case GL_TEXTURE_BORDER_COLOR:
      *n = 4;
      *normalized = true;
      for (int k = 0; k < 4; ++k) out[k] = s.borderColor[k];
      return true;
    case GL_TEXTURE_MIN_LOD: out[0] = s.minLod; return true;
    case GL_TEXTURE_MAX_LOD: out[0] = s.maxLod; return true;
    case GL_TEXTURE_LOD_BIAS: out[0] = s.lodBias; return true;
    case GL_TEXTURE_BASE_LEVEL: out[0] = s.baseLevel; return true;
    case GL_TEXTURE_MAX_LEVEL: out[0] = s.maxLevel; return true;
    case GL_GENERATE_MIPMAP: out[0] = s.generateMipmap; return true;
    case GL_TEXTURE_PRIORITY: out[0] = obj->priority; *normalized = true; return true;
    case GL_TEXTURE_RESIDENT: out[0] = GL_TRUE; return true;  // every texture is resident
    case GL_TEXTURE_COMPARE_MODE: out[0] = s.compareMode; return true;
    case GL_TEXTURE_COMPARE_FUNC: out[0] = s.compareFunc; return true;
    case GL_DEPTH_TEXTURE_MODE: out[0] = s.depthTextureMode; return true;
    default: return ctx->recordError(GL_INVALID_ENUM), false;
  }
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glTexParameterf(GLenum target, GLenum pname, GLfloat param) {
  const GLint i[4] = {roundParam(param), 0, 0, 0};
  const float f[4] = {param, 0, 0, 0};
  setParameter(target, pname, f, i, false, false);
}
GLAPI void GLAPIENTRY glTexParameteri(GLenum target, GLenum pname, GLint param) {
  const GLint i[4] = {param, 0, 0, 0};
  const float f[4] = {float(param), 0, 0, 0};
  setParameter(target, pname, f, i, false, true);
}
GLAPI void GLAPIENTRY glTexParameterfv(GLenum target, GLenum pname, const GLfloat* params) {
  if (!params) return;
  const int n = pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1;
  GLint i[4] = {0, 0, 0, 0};
  float f[4] = {0, 0, 0, 0};
  for (int k = 0; k < n; ++k) {
    f[k] = params[k];
    i[k] = roundParam(params[k]);
  }
  setParameter(target, pname, f, i, true, false);
}
GLAPI void GLAPIENTRY glTexParameteriv(GLenum target, GLenum pname, const GLint* params) {
  if (!params) return;
  const int n = pname == GL_TEXTURE_BORDER_COLOR ? 4 : 1;
  GLint i[4] = {0, 0, 0, 0};
  float f[4] = {0, 0, 0, 0};
  for (int k = 0; k < n; ++k) {
    i[k] = params[k];
    f[k] = float(params[k]);
  }
  setParameter(target, pname, f, i, true, true);
}

GLAPI void GLAPIENTRY glGetTexParameterfv(GLenum target, GLenum pname, GLfloat* params) {
  double v[4];
  int n;
  bool normalized;
  if (!params || !getParameter(target, pname, v, &n, &normalized)) return;
  for (int k = 0; k < n; ++k) params[k] = float(v[k]);
}
GLAPI void GLAPIENTRY glGetTexParameteriv(GLenum target, GLenum pname, GLint* params) {
  double v[4];
  int n;
  bool normalized;
  if (!params || !getParameter(target, pname, v, &n, &normalized)) return;
  for (int k = 0; k < n; ++k)
    params[k] = normalized ? GLint(std::trunc(2147483647.0 * double(float(v[k]))))
                           : GLint(std::clamp(std::llround(v[k]), -2147483648ll, 2147483647ll));
}

}  // extern "C"
