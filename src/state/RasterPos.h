// src/state/RasterPos.h — the current raster position (GL 1.5 §2.13, table 6.6): where glBitmap,
// glDrawPixels and glCopyPixels put their pixels, with the colour, texture coordinates and
// distance their fragments take. Set by glRasterPos* and glWindowPos* (api_raster_pos.cpp).
#pragma once
#include <GL/gl.h>

#include "state/Math.h"

namespace gl_compat {

struct RasterPosState {
  float position[4] = {0, 0, 0, 1};  // window x, y (up, fractions kept), z, and the clip w
  bool valid = true;
  float color[4] = {1, 1, 1, 1};
  float secondaryColor[4] = {0, 0, 0, 1};
  float texCoord[8][4] = {{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1},
                          {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}};
  float distance = 0;
};

class Context;
// glRasterPos4f(obj): transforms and tests the point as the reference does (on the CPU, not
// through the vertex pipeline; /work/briefs/pixels_findings.md §1) and, when it is inside the
// view volume and every user clip plane, stores the new position; else only `valid` drops.
void setRasterPos(Context& c, const Vec4& obj);
// glWindowPos3f (GL 1.4 §2.13): always valid; colours clamped; texture coordinates as they are.
void setWindowPos(Context& c, float x, float y, float z);

}  // namespace gl_compat
