// src/state/api_lines_points.cpp — the point, line and polygon rasterization commands whose
// state is state/LinePointState.h (GL 1.5 §3.3-3.5, §6.1.x): glLineWidth, glLineStipple,
// glPointSize, glPointParameter* (GL 1.4; ARB_point_sprite's COORD_ORIGIN), glPolygonOffset,
// glPolygonStipple / glGetPolygonStipple, with the reference's errors and clamps (probed on
// Mesa 22.3.6: widths and sizes are stored unclamped, the stipple repeat is clamped to
// [1, 256]), their glGet values and enables. glPolygonMode lives in api_state.cpp.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "raster/LineSetup.h"
#include "raster/PointSetup.h"
#include "state/Context.h"
#include "state/LinePointState.h"

using namespace gl_compat;

namespace gl_compat {

bool linePointQuery(Context& c, GLenum pname, double* v, int* n, int* kind) {
  const LinePointState& s = c.st.lp;
  *n = 1;
  *kind = 2;
  switch (pname) {
    case GL_LINE_WIDTH: v[0] = s.lineWidth; return true;
    case GL_LINE_WIDTH_GRANULARITY:  // = SMOOTH_LINE_WIDTH_GRANULARITY
    case GL_POINT_SIZE_GRANULARITY: v[0] = double(0.1f); return true;
    case GL_LINE_WIDTH_RANGE:  // = SMOOTH_LINE_WIDTH_RANGE
    case GL_ALIASED_LINE_WIDTH_RANGE:
      *n = 2, v[0] = 1.0, v[1] = kMaxLineWidth;
      return true;
    case GL_POINT_SIZE: v[0] = s.pointSize; return true;
    case GL_POINT_SIZE_RANGE:  // = SMOOTH_POINT_SIZE_RANGE
    case GL_ALIASED_POINT_SIZE_RANGE:
      *n = 2, v[0] = 1.0, v[1] = kMaxPointSize;
      return true;
    case GL_POINT_SIZE_MIN: v[0] = s.pointSizeMin; return true;
    case GL_POINT_SIZE_MAX: v[0] = s.pointSizeMax; return true;
    case GL_POINT_FADE_THRESHOLD_SIZE: v[0] = s.fadeThreshold; return true;
    case GL_POINT_DISTANCE_ATTENUATION:
      *n = 3;
      for (int i = 0; i < 3; ++i) v[i] = s.distanceAttenuation[i];
      return true;
    case GL_POINT_SPRITE_COORD_ORIGIN: *kind = 0, v[0] = s.spriteOrigin; return true;
    case GL_LINE_STIPPLE_PATTERN: *kind = 0, v[0] = s.stipplePattern; return true;
    case GL_LINE_STIPPLE_REPEAT: *kind = 0, v[0] = s.stippleRepeat; return true;
    case GL_POLYGON_OFFSET_FACTOR: v[0] = s.offsetFactor; return true;
    case GL_POLYGON_OFFSET_UNITS: v[0] = s.offsetUnits; return true;
    default: break;
  }
  if (GLboolean* f = linePointCapability(c, pname)) {
    *kind = 1;
    v[0] = *f ? 1.0 : 0.0;
    return true;
  }
  return false;
}

GLboolean* linePointCapability(Context& c, GLenum cap) {
  LinePointState& s = c.st.lp;
  switch (cap) {
    case GL_LINE_STIPPLE: return &s.lineStipple;
    case GL_POINT_SPRITE: return &s.pointSprite;
    case GL_POLYGON_OFFSET_FILL: return &s.offsetFill;
    case GL_POLYGON_OFFSET_LINE: return &s.offsetLine;
    case GL_POLYGON_OFFSET_POINT: return &s.offsetPoint;
    case GL_POLYGON_STIPPLE: return &s.polygonStipple;
    default: return nullptr;
  }
}

void buildLinePointParams(GLState& st, VertexState& vs, RasterState& rs) {
  LinePointState& s = st.lp;
  LineParams& line = vs.line;
  PointParams& point = vs.point;
  line.width = std::min(s.lineWidth, kMaxLineWidth);  // st/mesa clamps to the range (findings §2)
  line.smooth = st.lineSmooth != GL_FALSE;
  line.smoothWidth = std::min(s.lineWidth, kMaxLineWidth);
  line.stipple = s.lineStipple != GL_FALSE;
  line.stippleFactor = s.stippleRepeat;
  line.stipplePattern = s.stipplePattern;
  line.stippleCounter = &s.stippleCounter;
  point.size = s.pointSize;
  point.sizeMin = s.pointSizeMin;
  point.sizeMax = s.pointSizeMax;
  point.attenuate = !(s.distanceAttenuation[0] == 1.0f && s.distanceAttenuation[1] == 0.0f &&
                      s.distanceAttenuation[2] == 0.0f);
  for (int i = 0; i < 3; ++i) point.atten[i] = s.distanceAttenuation[i];
  point.smooth = st.pointSmooth != GL_FALSE;
  point.sprite = s.pointSprite != GL_FALSE;
  point.coordReplace = s.coordReplace;
  point.lowerLeft = s.spriteOrigin == GL_LOWER_LEFT;
  VertexState::Unfilled& u = vs.unfilled;
  u.active = st.polygonMode[0] != GL_FILL || st.polygonMode[1] != GL_FILL;
  u.mode[0] = st.polygonMode[0];
  u.mode[1] = st.polygonMode[1];
  u.offsetLine = s.offsetLine != GL_FALSE;
  u.offsetPoint = s.offsetPoint != GL_FALSE;
  u.factor = s.offsetFactor;
  u.units = s.offsetUnits;
  rs.fillOffset = s.offsetFill != GL_FALSE;
  rs.offsetFactor = s.offsetFactor;
  rs.offsetUnits = s.offsetUnits;
  rs.polygonStipple = s.polygonStipple != GL_FALSE;
  if (rs.polygonStipple) std::memcpy(rs.frag.stipple, s.stipple, sizeof s.stipple);
}

}  // namespace gl_compat

namespace {

// glPointParameter* (GL 1.4 §3.3): one value, or three for DISTANCE_ATTENUATION (vector forms).
void pointParameter(GLenum pname, const float* p, bool vector) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  LinePointState& s = ctx->st.lp;
  switch (pname) {
    case GL_POINT_SIZE_MIN:
    case GL_POINT_SIZE_MAX:
    case GL_POINT_FADE_THRESHOLD_SIZE:
      if (p[0] < 0.0f) return ctx->recordError(GL_INVALID_VALUE);
      (pname == GL_POINT_SIZE_MIN ? s.pointSizeMin : pname == GL_POINT_SIZE_MAX ? s.pointSizeMax : s.fadeThreshold) = p[0];
      break;
    case GL_POINT_DISTANCE_ATTENUATION:
      if (!vector) return ctx->recordError(GL_INVALID_ENUM);
      for (int i = 0; i < 3; ++i) s.distanceAttenuation[i] = p[i];
      break;
    case GL_POINT_SPRITE_COORD_ORIGIN: {
      const GLenum e = GLenum(p[0]);
      if (p[0] != float(e) || (e != GL_UPPER_LEFT && e != GL_LOWER_LEFT)) return ctx->recordError(GL_INVALID_VALUE);
      s.spriteOrigin = e;
      break;
    }
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
  ctx->markDirty(kDirtyRaster);
}

// Bit (i, j) of a 32x32 GL_BITMAP image under the pixel store modes m (§3.6.4, §4.3.2 for packs).
size_t stippleByte(const PixelStoreModes& m, int i, int j, int* shift) {
  const size_t l = size_t(m.rowLength > 0 ? m.rowLength : 32);
  const size_t a = size_t(m.alignment);
  const size_t stride = ((l + 7) / 8 + a - 1) / a * a;
  const size_t bit = size_t(m.skipPixels) + size_t(i);
  *shift = m.lsbFirst ? int(bit & 7) : 7 - int(bit & 7);
  return (size_t(m.skipRows) + size_t(j)) * stride + (bit >> 3);
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glLineWidth(GLfloat width) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!(width > 0.0f)) return ctx->recordError(GL_INVALID_VALUE);
  ctx->st.lp.lineWidth = width;  // stored as given; the draw clamps to the range (findings §2)
  ctx->markDirty(kDirtyRaster);
}

GLAPI void GLAPIENTRY glLineStipple(GLint factor, GLushort pattern) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  ctx->st.lp.stippleRepeat = std::clamp(factor, 1, 256);  // §3.4.2: clamped, no error
  ctx->st.lp.stipplePattern = pattern;
  ctx->markDirty(kDirtyRaster);
}

GLAPI void GLAPIENTRY glPointSize(GLfloat size) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!(size > 0.0f)) return ctx->recordError(GL_INVALID_VALUE);
  ctx->st.lp.pointSize = size;
  ctx->markDirty(kDirtyRaster);
}

GLAPI void GLAPIENTRY glPointParameterf(GLenum pname, GLfloat param) { pointParameter(pname, &param, false); }
GLAPI void GLAPIENTRY glPointParameterfv(GLenum pname, const GLfloat* params) {
  if (params) pointParameter(pname, params, true);
}
GLAPI void GLAPIENTRY glPointParameteri(GLenum pname, GLint param) {
  const float f = float(param);
  pointParameter(pname, &f, false);
}
GLAPI void GLAPIENTRY glPointParameteriv(GLenum pname, const GLint* params) {
  if (!params) return;
  const int n = pname == GL_POINT_DISTANCE_ATTENUATION ? 3 : 1;
  float f[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) f[i] = float(params[i]);
  pointParameter(pname, f, true);
}

GLAPI void GLAPIENTRY glPolygonOffset(GLfloat factor, GLfloat units) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  ctx->st.lp.offsetFactor = factor;
  ctx->st.lp.offsetUnits = units;
  ctx->markDirty(kDirtyRaster);
}

// §3.5.2: the pattern is unpacked as a 32x32 bitmap under the unpack modes, the first row the
// bottom one.
GLAPI void GLAPIENTRY glPolygonStipple(const GLubyte* mask) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!mask) return;
  const PixelStoreModes& u = ctx->st.unpack;
  for (int j = 0; j < 32; ++j) {
    uint32_t row = 0;
    for (int i = 0; i < 32; ++i) {
      int shift;
      const size_t at = stippleByte(u, i, j, &shift);
      if ((mask[at] >> shift) & 1) row |= 0x80000000u >> i;
    }
    ctx->st.lp.stipple[j] = row;
  }
  ctx->markDirty(kDirtyRaster);
}

GLAPI void GLAPIENTRY glGetPolygonStipple(GLubyte* mask) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!mask) return;
  const PixelStoreModes& p = ctx->st.pack;
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) {
      int shift;
      const size_t at = stippleByte(p, i, j, &shift);
      const GLubyte bit = GLubyte(1u << shift);
      if ((ctx->st.lp.stipple[j] >> (31 - i)) & 1u) mask[at] = GLubyte(mask[at] | bit);
      else mask[at] = GLubyte(mask[at] & ~bit);
    }
}

}  // extern "C"
