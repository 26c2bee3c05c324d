// src/raster/QuadSetup.h — what the line and point setups (LineSetup.cpp, PointSetup.cpp) hand the
// raster core: a convex quad already in fixed point, and attribute planes they built themselves
// (lines: the gradient along the major axis only, points: constant values), instead of the three
// vertices triangle setup derives everything from. rasterQuad (Rasterizer.cpp) covers it with the
// triangle fill rule and shades it through the same fragment pipeline; it never culls.
#pragma once
#include <cstdint>

#include "raster/Raster.h"
#include "raster/Setup.h"

namespace gl_compat {

struct QuadSetup {
  // Corners on the 1/256-pixel lattice with pixel (px, row)'s centre at (256 px, 256 row), rows
  // counted y down (row 0 at the top: the reference's window space, /work/briefs/
  // lines_points_findings.md §0), in either winding. Coverage is the triangle rule (SPEC_NOTES
  // 5.1): a centre on a left edge or on a bottom edge as displayed is inside.
  int64_t X[4], Y[4];
  // Planes over (px, row), row y down as above, evaluated like triangle planes (llvmpipe:
  // fma(dy, row, fma(dx, px, c)); rasterQuad turns them to GL rows for the exact profile).
  // With perspective, colour, texture, secondary colour and fog planes hold value·(1/w).
  Plane z, oow, col[4], tex[8][4], spec[3], fog;
  bool perspective = false;
  uint8_t texQ1 = 0;     // bit u: q is exactly 1 everywhere (no divide), as Setup::texQ1
  float flat[4] = {0, 0, 0, 0};      // the provoking colour (flat shading: key.smooth false)
  float flatSpec[3] = {0, 0, 0};
};

// Rasterizes a quad through rs's fragment pipeline (rs.key, scissor rectangle, binner).
void rasterQuad(const RasterState& rs, const QuadSetup& q);

}  // namespace gl_compat
