// src/state/api_state.cpp — enables and the simple state setters: viewport and depth range
// (§2.11.1), clip planes (§2.12), culling and polygon state (§3.5), shade model (§2.14.7),
// scissor/depth/colour-mask/clear values (§4.1–4.2), hints (§5.6), pixel store (§3.6.1). The
// fragment-operation setters: api_fragment_ops.cpp; fog: api_fog.cpp.
#include <algorithm>
#include <cmath>

#include "eval/EvalState.h"
#include "state/Context.h"
#include "state/StateQueries.h"

using namespace gl_compat;

namespace gl_compat {

// The enable bit behind a capability, or nullptr if the capability is unknown.
GLboolean* capabilityFlag(Context& c, GLenum cap, uint32_t* dirty) {
  // The evaluator maps and GL_AUTO_NORMAL (src/eval/EvalState.h): no draw state depends on them.
  if (GLboolean* f = evalCapability(c, cap)) {
    *dirty = 0;
    return f;
  }
  if (GLboolean* f = linePointCapability(c, cap)) {  // state/LinePointState.h
    *dirty = kDirtyRaster;
    return f;
  }
  GLState& s = c.st;
  *dirty = kDirtyFragment;
  switch (cap) {
    case GL_DEPTH_TEST: return &s.depthTest;
    case GL_SCISSOR_TEST: return &s.scissorTest;
    case GL_CULL_FACE: *dirty = kDirtyRaster; return &s.cullFaceEnabled;
    case GL_DITHER: return &s.dither;
    case GL_NORMALIZE: *dirty = kDirtyTransform; return &s.normalize;
    case GL_RESCALE_NORMAL: *dirty = kDirtyTransform; return &s.rescaleNormal;
    case GL_MULTISAMPLE: return &s.multisample;
    case GL_SAMPLE_ALPHA_TO_COVERAGE: return &s.sampleAlphaToCoverage;
    case GL_SAMPLE_ALPHA_TO_ONE: return &s.sampleAlphaToOne;
    case GL_SAMPLE_COVERAGE: return &s.sampleCoverage;
    case GL_POINT_SMOOTH: return &s.pointSmooth;
    case GL_LINE_SMOOTH: return &s.lineSmooth;
    case GL_POLYGON_SMOOTH: return &s.polygonSmooth;
    case GL_LIGHTING: *dirty = kDirtyLighting; return &s.light.lighting;
    case GL_COLOR_MATERIAL: *dirty = kDirtyLighting; return &s.light.colorMaterial;
    case GL_FOG: *dirty = kDirtyFog; return &s.fog.enabled;
    case GL_COLOR_SUM: *dirty = kDirtyFog; return &s.colorSum;
    case GL_ALPHA_TEST: return &s.alphaTest;
    case GL_STENCIL_TEST: return &s.stencil.enabled;
    case GL_BLEND: return &s.blend.enabled;
    case GL_COLOR_LOGIC_OP: return &s.colorLogicOp;
    case GL_INDEX_LOGIC_OP: return &s.indexLogicOp;  // colour-index state: no effect in RGBA
    default: break;
  }
  if (cap >= GL_LIGHT0 && cap < GL_LIGHT0 + kMaxLights) {
    *dirty = kDirtyLighting;
    return &s.light.lightEnabled[cap - GL_LIGHT0];
  }
  return nullptr;
}

// The TexTarget bit of a texture enable (GL_TEXTURE_1D/2D/3D/CUBE_MAP), or -1.
int textureTargetBit(GLenum cap) {
  switch (cap) {
    case GL_TEXTURE_1D: return kTex1D;
    case GL_TEXTURE_2D: return kTex2D;
    case GL_TEXTURE_3D: return kTex3D;
    case GL_TEXTURE_CUBE_MAP: return kTexCube;
    default: return -1;
  }
}

// Capabilities GL 1.5 defines whose feature is not implemented yet: named so that enabling
// one reports it (GL_INVALID_OPERATION + one line on stderr) instead of GL_INVALID_ENUM.
const char* missingCapabilityName(GLenum cap) {
  switch (cap) {
    case GL_COLOR_TABLE: return "GL_COLOR_TABLE";
    case GL_CONVOLUTION_1D: return "GL_CONVOLUTION_1D";
    case GL_CONVOLUTION_2D: return "GL_CONVOLUTION_2D";
    case GL_HISTOGRAM: return "GL_HISTOGRAM";
    case GL_MINMAX: return "GL_MINMAX";
    default: break;
  }
  return nullptr;
}

}  // namespace gl_compat

namespace {

void setCapability(GLenum cap, GLboolean on) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (cap >= GL_CLIP_PLANE0 && cap < GL_CLIP_PLANE0 + kMaxClipPlanes) {
    const uint32_t bit = 1u << (cap - GL_CLIP_PLANE0);
    ctx->st.clipPlaneEnabled = on ? (ctx->st.clipPlaneEnabled | bit) : (ctx->st.clipPlaneEnabled & ~bit);
    return ctx->markDirty(kDirtyTransform);
  }
  if (cap >= GL_TEXTURE_GEN_S && cap <= GL_TEXTURE_GEN_Q) {  // per unit (§2.10.4)
    uint8_t& en = ctx->st.tex.units[ctx->st.activeTexture].texGen.enabled;
    const uint8_t bit = uint8_t(1u << (cap - GL_TEXTURE_GEN_S));
    en = on ? uint8_t(en | bit) : uint8_t(en & ~bit);
    return ctx->markDirty(kDirtyTexture);
  }
  if (const int t = textureTargetBit(cap); t >= 0) {  // per unit (§3.8.15)
    uint8_t& en = ctx->st.tex.units[ctx->st.activeTexture].enabled;
    en = on ? uint8_t(en | (1u << t)) : uint8_t(en & ~(1u << t));
    return ctx->markDirty(kDirtyTexture);
  }
  uint32_t dirty = 0;
  if (GLboolean* flag = capabilityFlag(*ctx, cap, &dirty)) {
    *flag = on;
    // Enabling colour material copies the current colour into the tracked terms at once
    // (§2.14.3; probed on the reference).
    if (cap == GL_COLOR_MATERIAL && on) ctx->st.light.trackColor(ctx->st.current.color);
    return ctx->markDirty(dirty);
  }
  if (const char* name = missingCapabilityName(cap)) {
    if (!on) return;  // disabling a feature that is never on is correct as it is
    reportMissingOnce((std::string("glEnable(") + name + ")").c_str());
    return ctx->recordError(GL_INVALID_OPERATION);
  }
  ctx->recordError(GL_INVALID_ENUM);
}

bool validDepthFunc(GLenum f) { return f >= GL_NEVER && f <= GL_ALWAYS; }

void setClearColor(float r, float g, float b, float a) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  // Clamped when specified (GL 1.5 §4.2.3).
  const float v[4] = {clamp01(r), clamp01(g), clamp01(b), clamp01(a)};
  std::copy(v, v + 4, ctx->st.clearColor);
}

void pixelStore(GLenum pname, double value, bool isInt) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  GLState& s = ctx->st;
  const bool pack = pname >= GL_PACK_SWAP_BYTES && pname <= GL_PACK_ALIGNMENT;
  PixelStoreModes& m = pack ? s.pack : s.unpack;
  // Float values are rounded to integers; booleans are value != 0 (§3.6.1).
  const GLint iv = isInt ? GLint(value) : GLint(std::lround(value));
  switch (pname) {
    case GL_PACK_SWAP_BYTES: case GL_UNPACK_SWAP_BYTES: m.swapBytes = value != 0; return;
    case GL_PACK_LSB_FIRST: case GL_UNPACK_LSB_FIRST: m.lsbFirst = value != 0; return;
    case GL_PACK_ALIGNMENT: case GL_UNPACK_ALIGNMENT:
      if (iv != 1 && iv != 2 && iv != 4 && iv != 8) return ctx->recordError(GL_INVALID_VALUE);
      m.alignment = iv;
      return;
    default: break;
  }
  GLint* field = nullptr;
  switch (pname) {
    case GL_PACK_ROW_LENGTH: field = &s.pack.rowLength; break;
    case GL_UNPACK_ROW_LENGTH: field = &s.unpack.rowLength; break;
    case GL_PACK_SKIP_ROWS: field = &s.pack.skipRows; break;
    case GL_UNPACK_SKIP_ROWS: field = &s.unpack.skipRows; break;
    case GL_PACK_SKIP_PIXELS: field = &s.pack.skipPixels; break;
    case GL_UNPACK_SKIP_PIXELS: field = &s.unpack.skipPixels; break;
    case GL_PACK_IMAGE_HEIGHT: field = &s.pack.imageHeight; break;
    case GL_UNPACK_IMAGE_HEIGHT: field = &s.unpack.imageHeight; break;
    case GL_PACK_SKIP_IMAGES: field = &s.pack.skipImages; break;
    case GL_UNPACK_SKIP_IMAGES: field = &s.unpack.skipImages; break;
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
  if (iv < 0) return ctx->recordError(GL_INVALID_VALUE);
  *field = iv;
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glEnable(GLenum cap) { setCapability(cap, GL_TRUE); }
GLAPI void GLAPIENTRY glDisable(GLenum cap) { setCapability(cap, GL_FALSE); }

GLAPI void GLAPIENTRY glViewport(GLint x, GLint y, GLsizei w, GLsizei h) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (w < 0 || h < 0) return ctx->recordError(GL_INVALID_VALUE);
  // Width and height are silently clamped to MAX_VIEWPORT_DIMS (§2.11.1); the origin to
  // [-16384, 16384], the viewport bounds the reference enforces (it has ARB_viewport_array).
  // Window coordinates then stay within [-16384, 32768], which bounds the rasterizer's
  // fixed-point arithmetic (raster/Rasterizer.cpp).
  ctx->st.viewport[0] = std::clamp(x, -kMaxViewportDim, kMaxViewportDim);
  ctx->st.viewport[1] = std::clamp(y, -kMaxViewportDim, kMaxViewportDim);
  ctx->st.viewport[2] = std::min(w, kMaxViewportDim);
  ctx->st.viewport[3] = std::min(h, kMaxViewportDim);
  ctx->markDirty(kDirtyTransform);
}

GLAPI void GLAPIENTRY glDepthRange(GLdouble n, GLdouble f) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  ctx->st.depthRange[0] = std::clamp(n, 0.0, 1.0);
  ctx->st.depthRange[1] = std::clamp(f, 0.0, 1.0);
  ctx->markDirty(kDirtyTransform);
}

GLAPI void GLAPIENTRY glClipPlane(GLenum plane, const GLdouble* eq) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) return ctx->recordError(GL_INVALID_ENUM);
  if (!eq) return;
  // Stored in eye space: p_eye = p * M^-1, M the modelview when specified (§2.12).
  const glm::dmat4 inv = glm::inverse(glm::dmat4(ctx->st.modelview.top()));
  const glm::dvec4 p(eq[0], eq[1], eq[2], eq[3]);
  const glm::dvec4 e = p * inv;  // row vector times matrix
  ctx->st.clipPlane[plane - GL_CLIP_PLANE0] = Vec4(float(e.x), float(e.y), float(e.z), float(e.w));
  ctx->markDirty(kDirtyTransform);
}

GLAPI void GLAPIENTRY glGetClipPlane(GLenum plane, GLdouble* eq) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (plane < GL_CLIP_PLANE0 || plane >= GL_CLIP_PLANE0 + kMaxClipPlanes) return ctx->recordError(GL_INVALID_ENUM);
  const Vec4& p = ctx->st.clipPlane[plane - GL_CLIP_PLANE0];
  for (int i = 0; i < 4; ++i) eq[i] = p[i];
}

GLAPI void GLAPIENTRY glCullFace(GLenum mode) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (mode != GL_FRONT && mode != GL_BACK && mode != GL_FRONT_AND_BACK) return ctx->recordError(GL_INVALID_ENUM);
  ctx->st.cullFace = mode;
  ctx->markDirty(kDirtyRaster);
}

GLAPI void GLAPIENTRY glFrontFace(GLenum mode) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (mode != GL_CW && mode != GL_CCW) return ctx->recordError(GL_INVALID_ENUM);
  ctx->st.frontFace = mode;
  ctx->markDirty(kDirtyRaster);
}

GLAPI void GLAPIENTRY glPolygonMode(GLenum face, GLenum mode) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return ctx->recordError(GL_INVALID_ENUM);
  if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL) return ctx->recordError(GL_INVALID_ENUM);
  if (face != GL_BACK) ctx->st.polygonMode[0] = mode;
  if (face != GL_FRONT) ctx->st.polygonMode[1] = mode;
  ctx->markDirty(kDirtyRaster);
}

GLAPI void GLAPIENTRY glShadeModel(GLenum mode) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (mode != GL_FLAT && mode != GL_SMOOTH) return ctx->recordError(GL_INVALID_ENUM);
  ctx->st.shadeModel = mode;
  ctx->markDirty(kDirtyRaster);
}

GLAPI void GLAPIENTRY glDepthFunc(GLenum func) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!validDepthFunc(func)) return ctx->recordError(GL_INVALID_ENUM);
  ctx->st.depthFunc = func;
  ctx->markDirty(kDirtyFragment);
}

GLAPI void GLAPIENTRY glDepthMask(GLboolean flag) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  ctx->st.depthMask = flag ? GL_TRUE : GL_FALSE;
  ctx->markDirty(kDirtyFragment);
}

GLAPI void GLAPIENTRY glColorMask(GLboolean r, GLboolean g, GLboolean b, GLboolean a) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const GLboolean m[4] = {GLboolean(r ? 1 : 0), GLboolean(g ? 1 : 0), GLboolean(b ? 1 : 0), GLboolean(a ? 1 : 0)};
  std::copy(m, m + 4, ctx->st.colorMask);
  ctx->markDirty(kDirtyFragment);
}

GLAPI void GLAPIENTRY glScissor(GLint x, GLint y, GLsizei w, GLsizei h) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (w < 0 || h < 0) return ctx->recordError(GL_INVALID_VALUE);
  ctx->st.scissor[0] = x;
  ctx->st.scissor[1] = y;
  ctx->st.scissor[2] = w;
  ctx->st.scissor[3] = h;
  ctx->markDirty(kDirtyFragment);
}

GLAPI void GLAPIENTRY glClearColor(GLclampf r, GLclampf g, GLclampf b, GLclampf a) { setClearColor(r, g, b, a); }

GLAPI void GLAPIENTRY glClearDepth(GLclampd d) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  ctx->st.clearDepth = std::clamp(d, 0.0, 1.0);
}

GLAPI void GLAPIENTRY glClearStencil(GLint s) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  ctx->st.clearStencil = s;
}

GLAPI void GLAPIENTRY glHint(GLenum target, GLenum mode) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (mode != GL_FASTEST && mode != GL_NICEST && mode != GL_DONT_CARE) return ctx->recordError(GL_INVALID_ENUM);
  GLState& s = ctx->st;
  switch (target) {
    case GL_PERSPECTIVE_CORRECTION_HINT: s.hintPerspective = mode; break;
    case GL_POINT_SMOOTH_HINT: s.hintPointSmooth = mode; break;
    case GL_LINE_SMOOTH_HINT: s.hintLineSmooth = mode; break;
    case GL_POLYGON_SMOOTH_HINT: s.hintPolygonSmooth = mode; break;
    case GL_FOG_HINT: s.hintFog = mode; break;
    case GL_GENERATE_MIPMAP_HINT: s.hintGenerateMipmap = mode; break;
    case GL_TEXTURE_COMPRESSION_HINT: s.hintTextureCompression = mode; break;
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
}

GLAPI void GLAPIENTRY glDrawBuffer(GLenum buf) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  // Single-buffered, yet BACK and FRONT_AND_BACK are accepted as on OSMesa (SPEC_NOTES 0).
  switch (buf) {
    case GL_NONE: case GL_FRONT: case GL_BACK: case GL_LEFT: case GL_FRONT_LEFT:
    case GL_BACK_LEFT: case GL_FRONT_AND_BACK: ctx->st.drawBuffer = buf; break;
    case GL_RIGHT: case GL_FRONT_RIGHT: case GL_BACK_RIGHT: case GL_AUX0: case GL_AUX1: case GL_AUX2: case GL_AUX3:
      return ctx->recordError(GL_INVALID_OPERATION);
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
  ctx->markDirty(kDirtyFragment);  // GL_NONE turns colour writes off
}

GLAPI void GLAPIENTRY glReadBuffer(GLenum buf) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  switch (buf) {
    // NONE and FRONT_AND_BACK raise no error on the reference (probed), so they are accepted.
    case GL_NONE: case GL_FRONT: case GL_BACK: case GL_LEFT: case GL_FRONT_LEFT: case GL_BACK_LEFT:
    case GL_FRONT_AND_BACK: ctx->st.readBuffer = buf; break;
    case GL_RIGHT: case GL_FRONT_RIGHT: case GL_BACK_RIGHT: case GL_AUX0: case GL_AUX1: case GL_AUX2: case GL_AUX3:
      return ctx->recordError(GL_INVALID_OPERATION);
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
}

GLAPI void GLAPIENTRY glSampleCoverage(GLclampf value, GLboolean invert) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  ctx->st.sampleCoverageValue = clamp01(value);
  ctx->st.sampleCoverageInvert = invert ? GL_TRUE : GL_FALSE;
}

GLAPI void GLAPIENTRY glPixelStorei(GLenum pname, GLint param) { pixelStore(pname, param, true); }
GLAPI void GLAPIENTRY glPixelStoref(GLenum pname, GLfloat param) { pixelStore(pname, param, false); }

GLAPI void GLAPIENTRY glFinish(void) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  ctx->flushToUser();
}

GLAPI void GLAPIENTRY glFlush(void) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  ctx->flushToUser();
}

}  // extern "C"
