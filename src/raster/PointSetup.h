// src/raster/PointSetup.h — aliased points as the reference draws them
// (/work/briefs/lines_points_findings.md §6): GL's legacy whole-pixel squares (llvmpipe
// legacy_points), or with GL_POINT_SPRITE enabled a square of the real size with the triangle
// tie rule and, per unit with COORD_REPLACE, generated texture coordinates (§6.2b).
#pragma once
#include <cstdint>

#include "raster/Raster.h"

namespace gl_compat {

// The point state a draw uses, validated (Context::validate from state/LinePointState.h).
struct PointParams {
  float size = 1.0f;             // glPointSize
  float sizeMin = 0.0f, sizeMax = 255.0f;  // POINT_SIZE_MIN/MAX: clamp even without attenuation
  bool attenuate = false;        // POINT_DISTANCE_ATTENUATION is not (1, 0, 0)
  float atten[3] = {1, 0, 0};
  bool smooth = false;           // GL_POINT_SMOOTH (drawn by smoothPoint, PointSetup.cpp)
  bool sprite = false;           // GL_POINT_SPRITE
  uint8_t coordReplace = 0;      // bit u: unit u's COORD_REPLACE
  bool lowerLeft = false;        // POINT_SPRITE_COORD_ORIGIN LOWER_LEFT
};

// The size one vertex is drawn with: size · 1/sqrt(a + b·d + c·d²) with attenuation (d = |z_eye|,
// evaluated as d·(c·d + b) + a), then clamped to [sizeMin, sizeMax] (findings §6.3).
float pointSizeFor(const PointParams& pp, float eyeDistance);

// One point of the given size at v (window coordinates, y down with key.llvmpipeNumerics); its
// colour, depth and texture coordinates are constant over it.
void rasterPoint(const RasterState& rs, const PointParams& pp, const WinVertex& v, float size);

// One pixel (px, row y down) with v's constant attributes and the given alpha, through the
// fragment pipeline (the smooth point and line stages, whose coverage scales alpha per pixel).
void pixelQuad(const RasterState& rs, const WinVertex& v, int px, int row, float alpha);

}  // namespace gl_compat
