// src/state/LinePointState.h — the state of points, lines and polygon rasterization that
// GLState does not hold elsewhere (GL 1.5 §3.3-3.5, tables 6.11-6.13; ARB_point_sprite), and
// which attribute group saves which part of it (§6.1.14). The enables LINE_SMOOTH,
// POINT_SMOOTH, POLYGON_SMOOTH, CULL_FACE and the polygon modes stay in GLState.
#pragma once
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdint>

// GL 2.0 / ARB_point_sprite names the GL headers this project sees may not define.
#ifndef GL_POINT_SPRITE_COORD_ORIGIN
#define GL_POINT_SPRITE_COORD_ORIGIN 0x8CA0
#define GL_LOWER_LEFT 0x8CA1
#define GL_UPPER_LEFT 0x8CA2
#endif
#ifndef GL_POINT_SPRITE
#define GL_POINT_SPRITE 0x8861
#define GL_COORD_REPLACE 0x8862
#endif

namespace gl_compat {

inline constexpr float kMaxLineWidth = 255.0f;  // ALIASED/SMOOTH_LINE_WIDTH_RANGE 1..255 (findings §2)
inline constexpr float kMaxPointSize = 255.0f;  // ALIASED/SMOOTH_POINT_SIZE_RANGE 1..255 (findings §6.1)

struct LinePointState {
  // LINE_BIT (table 6.11)
  float lineWidth = 1.0f;
  GLboolean lineStipple = GL_FALSE;  // also ENABLE_BIT
  GLint stippleRepeat = 1;           // glLineStipple factor, clamped to [1, 256]
  GLushort stipplePattern = 0xFFFF;
  // POINT_BIT (table 6.10, GL 1.4 point parameters, ARB_point_sprite)
  float pointSize = 1.0f;
  float pointSizeMin = 0.0f, pointSizeMax = kMaxPointSize, fadeThreshold = 1.0f;
  float distanceAttenuation[3] = {1.0f, 0.0f, 0.0f};
  GLboolean pointSprite = GL_FALSE;  // also ENABLE_BIT
  uint8_t coordReplace = 0;          // bit u: GL_COORD_REPLACE of unit u
  GLenum spriteOrigin = GL_UPPER_LEFT;
  // POLYGON_BIT (table 6.12)
  float offsetFactor = 0.0f, offsetUnits = 0.0f;
  GLboolean offsetFill = GL_FALSE, offsetLine = GL_FALSE, offsetPoint = GL_FALSE;  // also ENABLE_BIT
  GLboolean polygonStipple = GL_FALSE;                                            // also ENABLE_BIT
  // POLYGON_STIPPLE_BIT: row r (bottom first) of the 32x32 pattern, bit 31 - c = column c.
  uint32_t stipple[32] = {0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu,
                          0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu,
                          0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu,
                          0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu,
                          0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu,
                          0xFFFFFFFFu, 0xFFFFFFFFu};
  // Not GL state: the line stipple counter of the reference's stipple stage, which persists
  // across draws (findings §4). Never saved by glPushAttrib.
  float stippleCounter = 0.0f;
};

// Copies the parts of LinePointState that the groups of `mask` hold, in the direction of mv (the
// Mover of AttribStack.cpp: mv(state, snapshot)).
template <class Mv>
void moveLinePointAttribs(LinePointState& s, LinePointState& snap, GLbitfield mask, Mv mv) {
  if (mask & (GL_LINE_BIT | GL_ENABLE_BIT)) mv(s.lineStipple, snap.lineStipple);
  if (mask & GL_LINE_BIT) {
    mv(s.lineWidth, snap.lineWidth);
    mv(s.stippleRepeat, snap.stippleRepeat);
    mv(s.stipplePattern, snap.stipplePattern);
  }
  if (mask & (GL_POINT_BIT | GL_ENABLE_BIT)) mv(s.pointSprite, snap.pointSprite);
  if (mask & GL_POINT_BIT) {
    mv(s.pointSize, snap.pointSize);
    mv(s.pointSizeMin, snap.pointSizeMin);
    mv(s.pointSizeMax, snap.pointSizeMax);
    mv(s.fadeThreshold, snap.fadeThreshold);
    mv(s.distanceAttenuation, snap.distanceAttenuation);
    mv(s.coordReplace, snap.coordReplace);
    mv(s.spriteOrigin, snap.spriteOrigin);
  }
  if (mask & (GL_POLYGON_BIT | GL_ENABLE_BIT)) {
    mv(s.offsetFill, snap.offsetFill);
    mv(s.offsetLine, snap.offsetLine);
    mv(s.offsetPoint, snap.offsetPoint);
    mv(s.polygonStipple, snap.polygonStipple);
  }
  if (mask & GL_POLYGON_BIT) {
    mv(s.offsetFactor, snap.offsetFactor);
    mv(s.offsetUnits, snap.offsetUnits);
  }
  if (mask & GL_POLYGON_STIPPLE_BIT) mv(s.stipple, snap.stipple);
}

class Context;
struct GLState;
struct VertexState;
struct RasterState;
// The validated line, point and polygon-mode state a draw uses (raster/LineSetup.h,
// raster/PointSetup.h, VertexState::unfilled, RasterState::fillOffset).
void buildLinePointParams(GLState& st, VertexState& vs, RasterState& rs);
// glGet of this state (api_lines_points.cpp): false if pname is not one of it. kind 1 Bool, 2
// Float, else Int; n values in v.
bool linePointQuery(Context& c, GLenum pname, double* v, int* n, int* kind);
// The enable flag of LINE_STIPPLE, POINT_SPRITE, POLYGON_OFFSET_*, POLYGON_STIPPLE, else null.
GLboolean* linePointCapability(Context& c, GLenum cap);

}  // namespace gl_compat
