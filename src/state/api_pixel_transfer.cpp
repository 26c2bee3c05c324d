// src/state/api_pixel_transfer.cpp — glPixelTransfer{i,f} (GL 1.5 §3.6.3, Table 3.2): the
// colour and depth scale/bias that texture uploads, glDrawPixels, glCopyPixels and glReadPixels
// apply, and MAP_COLOR, MAP_STENCIL, INDEX_SHIFT and INDEX_OFFSET (state/PixelMapState.h, read by
// glDrawPixels and glCopyPixels). The imaging subset's post-convolution/colour-matrix scales are
// not implemented: setting one to its default is accepted silently, anything else is reported.
#include <GL/glext.h>

#include <algorithm>

#include "state/Context.h"

using namespace gl_compat;

namespace {

// A float parameter as the integer it sets (truncated, as the reference casts it), bounded.
GLint toInt(float v) { return v != v ? 0 : GLint(std::clamp(v, -2147483520.0f, 2147483520.0f)); }

void pixelTransfer(GLenum pname, float v) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  PixelTransfer& t = ctx->st.tex.transfer;
  switch (pname) {
    case GL_RED_SCALE: t.scale[0] = v; break;
    case GL_GREEN_SCALE: t.scale[1] = v; break;
    case GL_BLUE_SCALE: t.scale[2] = v; break;
    case GL_ALPHA_SCALE: t.scale[3] = v; break;
    case GL_RED_BIAS: t.bias[0] = v; break;
    case GL_GREEN_BIAS: t.bias[1] = v; break;
    case GL_BLUE_BIAS: t.bias[2] = v; break;
    case GL_ALPHA_BIAS: t.bias[3] = v; break;
    case GL_DEPTH_SCALE: t.depthScale = v; break;
    case GL_DEPTH_BIAS: t.depthBias = v; break;
    // The pixel-mode values glDrawPixels and glCopyPixels read (state/PixelMapState.h).
    case GL_MAP_COLOR: ctx->st.pixelMode.mapColor = v != 0.0f ? GL_TRUE : GL_FALSE; return;
    case GL_MAP_STENCIL: ctx->st.pixelMode.mapStencil = v != 0.0f ? GL_TRUE : GL_FALSE; return;
    case GL_INDEX_SHIFT: ctx->st.pixelMode.indexShift = toInt(v); return;
    case GL_INDEX_OFFSET: ctx->st.pixelMode.indexOffset = toInt(v); return;
    case GL_POST_CONVOLUTION_RED_SCALE: case GL_POST_CONVOLUTION_GREEN_SCALE: case GL_POST_CONVOLUTION_BLUE_SCALE:
    case GL_POST_CONVOLUTION_ALPHA_SCALE: case GL_POST_COLOR_MATRIX_RED_SCALE:
    case GL_POST_COLOR_MATRIX_GREEN_SCALE: case GL_POST_COLOR_MATRIX_BLUE_SCALE:
    case GL_POST_COLOR_MATRIX_ALPHA_SCALE:
      if (v == 1.0f) return;
      reportMissingOnce("glPixelTransfer of the imaging subset's scales and biases");
      return ctx->recordError(GL_INVALID_OPERATION);
    case GL_POST_CONVOLUTION_RED_BIAS: case GL_POST_CONVOLUTION_GREEN_BIAS: case GL_POST_CONVOLUTION_BLUE_BIAS:
    case GL_POST_CONVOLUTION_ALPHA_BIAS: case GL_POST_COLOR_MATRIX_RED_BIAS: case GL_POST_COLOR_MATRIX_GREEN_BIAS:
    case GL_POST_COLOR_MATRIX_BLUE_BIAS: case GL_POST_COLOR_MATRIX_ALPHA_BIAS:
      if (v == 0.0f) return;
      reportMissingOnce("glPixelTransfer of the imaging subset's scales and biases");
      return ctx->recordError(GL_INVALID_OPERATION);
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
  ctx->markDirty(kDirtyTexture);
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glPixelTransferf(GLenum pname, GLfloat param) { pixelTransfer(pname, param); }
GLAPI void GLAPIENTRY glPixelTransferi(GLenum pname, GLint param) { pixelTransfer(pname, float(param)); }

}  // extern "C"
