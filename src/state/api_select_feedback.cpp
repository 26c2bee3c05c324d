// src/state/api_select_feedback.cpp — glRenderMode, selection (glSelectBuffer, glInitNames,
// glPushName, glPopName, glLoadName; GL 1.5 §5.2) and feedback (glFeedbackBuffer,
// glPassThrough; §5.3), with the reference's observable rules (probed on Mesa 22.3.6):
//   - primitives are the ones the rasterizer would draw, after clipping and culling (a clipped
//     polygon as its fan triangles, each a GL_POLYGON_TOKEN of 3 vertices; quads split v1-v3);
//   - a hit record's depths are window z · 2^32 in float, taken to 32 bits (z = 1 gives 0);
//   - feedback colours are each vertex's own, clamped, also under flat shading; texture
//     coordinates are unit 0's after texgen and the texture matrix, undivided; w is w_clip;
//   - glRenderMode(SELECT/FEEDBACK) without a buffer sets GL_INVALID_OPERATION and still
//     switches the mode; the name-stack commands do nothing outside GL_SELECT.
#include "state/SelectFeedback.h"

#include <algorithm>
#include <memory>

#include "raster/Raster.h"
#include "state/Context.h"
#include "state/RasterPos.h"

namespace gl_compat {

namespace {

float clampUnit(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }

// Window z in [0, 1] to a hit-record depth: z · 2^32 in float, then to 32 bits through a
// 64-bit conversion, as the reference's (GLuint) cast of the float does on x86-64.
GLuint hitDepth(float z) {
  const float scaled = z * 4294967296.0f;
  if (!(scaled >= 0.0f)) return 0;  // NaN or negative (not produced by clipped vertices)
  if (scaled >= 9.2e18f) return 0;
  return GLuint(uint64_t(int64_t(scaled)) & 0xFFFFFFFFu);
}

}  // namespace

void SelectFeedback::writeHitRecord() {
  auto write = [&](GLuint v) {
    if (selectBuffer && selectCount < selectSize) selectBuffer[selectCount] = v;
    ++selectCount;
  };
  write(GLuint(nameDepth));
  write(hitDepth(hitMinZ));
  write(hitDepth(hitMaxZ));
  for (int i = 0; i < nameDepth; ++i) write(names[i]);
  ++hits;
  hitFlag = false;
  hitMinZ = 1.0f;
  hitMaxZ = 0.0f;
}

void SelectFeedback::vertex(const float* xyzw, const float* rgba, const float* strq) {
  token(xyzw[0]);
  token(xyzw[1]);
  if (feedbackType == GL_2D) return;
  token(xyzw[2]);
  if (feedbackType == GL_4D_COLOR_TEXTURE) token(xyzw[3]);
  if (feedbackType == GL_3D) return;
  for (int k = 0; k < 4; ++k) token(clampUnit(rgba[k]));
  if (feedbackType == GL_3D_COLOR) return;
  for (int k = 0; k < 4; ++k) token(strq[k]);
}

void SelectFeedback::primitive(int n, const WinVertex* const* v, bool lineReset) {
  if (ctx.renderMode == GL_SELECT) {
    for (int i = 0; i < n; ++i) hit(v[i]->z);
    return;
  }
  token(float(n == 1 ? GL_POINT_TOKEN : n == 2 ? (lineReset ? GL_LINE_RESET_TOKEN : GL_LINE_TOKEN) : GL_POLYGON_TOKEN));
  if (n == 3) token(3.0f);
  const bool yDown = ctx.rasterState.key.llvmpipeNumerics;
  const float H = float(ctx.fb.height);
  static const float kNoTex[4] = {0, 0, 0, 1};
  const bool tex = feedbackType == GL_3D_COLOR_TEXTURE || feedbackType == GL_4D_COLOR_TEXTURE;
  for (int i = 0; i < n; ++i) {
    const float xyzw[4] = {v[i]->x, yDown ? H - v[i]->y : v[i]->y, v[i]->z, 1.0f / v[i]->oow};
    vertex(xyzw, v[i]->color, tex ? v[i]->tex[0] : kNoTex);
  }
}

void SelectFeedback::rasterPosToken(GLenum tok, const RasterPosState& r) {
  token(float(tok));
  vertex(r.position, r.color, r.texCoord[0]);
}

SelectFeedback& selectFeedbackOf(Context& c) {
  if (!c.selectFeedback) c.selectFeedback = std::make_shared<SelectFeedback>(c);
  return *c.selectFeedback;
}

// glGet of the render-mode state (tables 6.30, 6.31, 6.46).
bool selectFeedbackQuery(Context& c, GLenum pname, double* out) {
  switch (pname) {
    case GL_RENDER_MODE: *out = double(c.renderMode); return true;
    case GL_MAX_NAME_STACK_DEPTH: *out = kMaxNameStackDepth; return true;
    case GL_NAME_STACK_DEPTH: *out = c.selectFeedback ? c.selectFeedback->nameDepth : 0; return true;
    case GL_SELECTION_BUFFER_SIZE: *out = c.selectFeedback ? c.selectFeedback->selectSize : 0; return true;
    case GL_FEEDBACK_BUFFER_SIZE: *out = c.selectFeedback ? c.selectFeedback->feedbackSize : 0; return true;
    case GL_FEEDBACK_BUFFER_TYPE: *out = double(c.selectFeedback ? c.selectFeedback->feedbackType : GL_2D); return true;
    default: return false;
  }
}

void* selectFeedbackPointer(Context& c, GLenum pname) {
  if (!c.selectFeedback) return nullptr;
  return pname == GL_FEEDBACK_BUFFER_POINTER ? static_cast<void*>(c.selectFeedback->feedbackBuffer)
                                             : static_cast<void*>(c.selectFeedback->selectBuffer);
}

}  // namespace gl_compat

using namespace gl_compat;

namespace {

// The name-stack commands: outside glBegin/glEnd, and only in GL_SELECT mode (§5.2).
SelectFeedback* nameStack(Context* ctx) {
  if (ctx->renderMode != GL_SELECT) return nullptr;
  return &selectFeedbackOf(*ctx);
}

}  // namespace

extern "C" {

GLAPI GLint GLAPIENTRY glRenderMode(GLenum mode) {
  GLC_CONTEXT_OR_RETURN(0);
  GLC_OUTSIDE_BEGIN_END(0);
  if (mode != GL_RENDER && mode != GL_SELECT && mode != GL_FEEDBACK) {
    ctx->recordError(GL_INVALID_ENUM);
    return 0;
  }
  SelectFeedback& sf = selectFeedbackOf(*ctx);
  GLint result = 0;
  if (ctx->renderMode == GL_SELECT) {
    if (sf.hitFlag) sf.writeHitRecord();
    result = sf.selectCount > sf.selectSize ? -1 : sf.hits;
    sf.selectCount = 0;
    sf.hits = 0;
    sf.nameDepth = 0;
  } else if (ctx->renderMode == GL_FEEDBACK) {
    result = sf.feedbackCount > sf.feedbackSize ? -1 : sf.feedbackCount;
    sf.feedbackCount = 0;
  }
  if ((mode == GL_SELECT && sf.selectSize == 0) || (mode == GL_FEEDBACK && sf.feedbackSize == 0))
    ctx->recordError(GL_INVALID_OPERATION);  // and the mode changes anyway, as the reference's
  ctx->renderMode = mode;
  ctx->feedbackTexCoords =
      mode == GL_FEEDBACK && (sf.feedbackType == GL_3D_COLOR_TEXTURE || sf.feedbackType == GL_4D_COLOR_TEXTURE);
  ctx->markDirty(kDirtyAll);
  return result;
}

GLAPI void GLAPIENTRY glSelectBuffer(GLsizei size, GLuint* buffer) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (ctx->renderMode == GL_SELECT) return ctx->recordError(GL_INVALID_OPERATION);
  if (size < 0) return ctx->recordError(GL_INVALID_VALUE);
  SelectFeedback& sf = selectFeedbackOf(*ctx);
  sf.selectBuffer = buffer;  // a null buffer is accepted (nothing is written to it)
  sf.selectSize = size;
  sf.selectCount = 0;
  sf.hitFlag = false;
  sf.hitMinZ = 1.0f;
  sf.hitMaxZ = 0.0f;
}

GLAPI void GLAPIENTRY glFeedbackBuffer(GLsizei size, GLenum type, GLfloat* buffer) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (ctx->renderMode == GL_FEEDBACK) return ctx->recordError(GL_INVALID_OPERATION);
  if (size < 0 || (!buffer && size > 0)) return ctx->recordError(GL_INVALID_VALUE);
  if (type != GL_2D && type != GL_3D && type != GL_3D_COLOR && type != GL_3D_COLOR_TEXTURE &&
      type != GL_4D_COLOR_TEXTURE)
    return ctx->recordError(GL_INVALID_ENUM);
  SelectFeedback& sf = selectFeedbackOf(*ctx);
  sf.feedbackBuffer = buffer;
  sf.feedbackSize = size;
  sf.feedbackType = type;
  sf.feedbackCount = 0;
  ctx->markDirty(kDirtyAll);  // texture formats make the vertex stage keep unit 0's coordinates
}

GLAPI void GLAPIENTRY glPassThrough(GLfloat token) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (ctx->renderMode != GL_FEEDBACK) return;
  SelectFeedback& sf = selectFeedbackOf(*ctx);
  sf.token(float(GL_PASS_THROUGH_TOKEN));
  sf.token(token);
}

GLAPI void GLAPIENTRY glInitNames(void) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  SelectFeedback* sf = nameStack(ctx);
  if (!sf) return;
  if (sf->hitFlag) sf->writeHitRecord();
  sf->nameDepth = 0;
  sf->hitFlag = false;
  sf->hitMinZ = 1.0f;
  sf->hitMaxZ = 0.0f;
}

GLAPI void GLAPIENTRY glLoadName(GLuint name) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  SelectFeedback* sf = nameStack(ctx);
  if (!sf) return;
  if (sf->nameDepth == 0) return ctx->recordError(GL_INVALID_OPERATION);
  if (sf->hitFlag) sf->writeHitRecord();
  sf->names[sf->nameDepth - 1] = name;
}

GLAPI void GLAPIENTRY glPushName(GLuint name) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  SelectFeedback* sf = nameStack(ctx);
  if (!sf) return;
  if (sf->hitFlag) sf->writeHitRecord();
  if (sf->nameDepth >= kMaxNameStackDepth) return ctx->recordError(GL_STACK_OVERFLOW);
  sf->names[sf->nameDepth++] = name;
}

GLAPI void GLAPIENTRY glPopName(void) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  SelectFeedback* sf = nameStack(ctx);
  if (!sf) return;
  if (sf->hitFlag) sf->writeHitRecord();
  if (sf->nameDepth == 0) return ctx->recordError(GL_STACK_UNDERFLOW);
  --sf->nameDepth;
}

}  // extern "C"
