// src/raster/PixelRect.h — fragments that carry their own colour (and depth): the rectangles of
// glDrawPixels and glCopyPixels (GL 1.5 §3.6.5, §4.3.3). Each window pixel of the rectangle
// shows one image pixel, chosen per column and per row (the pixel zoom decides which), and runs
// through the same fragment pipeline as a triangle's (raster/FragmentPipeline.h: texturing,
// colour sum, fog, alpha, stencil, depth, blending or logic op, masks) with everything else —
// texture coordinates, secondary colour, fog coordinate — constant over the rectangle, as the
// raster position gives them.
#pragma once
#include "raster/Raster.h"

namespace gl_compat {

struct PixelRect {
  // Window pixels (GL, y up) the rectangle covers, exclusive upper bounds; pixels outside
  // RasterState::rect (framebuffer ∩ scissor) are dropped.
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  // Image column of window column x0 + i is srcCol[i], image row of window row y0 + j is
  // srcRow[j]; both lie in [0, imageWidth) and [0, imageHeight).
  const int* srcCol = nullptr;
  const int* srcRow = nullptr;
  int imageWidth = 0;
  // When set, overrides srcCol/srcRow: the image pixel (row · imageWidth + column) of window pixel
  // (x0 + i, y0 + j) is srcIndex[j · (x1 − x0) + i] — for a mapping that is not separable (the
  // llvmpipe profile's zoomed images, state/PixelDraw.cpp).
  const uint32_t* srcIndex = nullptr;
  // Per image pixel (row-major, row 0 at the bottom): RGBA floats as the fragment's primary
  // colour (null: `color` for every fragment), window z in [0, 1] (null: `z`).
  const float* rgba = nullptr;
  const float* depth = nullptr;
  float color[4] = {0, 0, 0, 1};
  float z = 0;
  float spec[3] = {0, 0, 0};        // secondary colour (FragOp::kColorSum)
  float tex[8][4] = {};             // texture coordinates of the units in key.texUnits
  float fogCoord = 0;               // FragOp::kFog
};

// Shades the rectangle through the generic fragment core with rs's key and uniforms (smooth
// shading and perspective are irrelevant: every attribute is constant per fragment). Pending
// triangles of the binner are shaded first; the framebuffer is up to date on return.
void shadePixelRect(const RasterState& rs, const PixelRect& r);

}  // namespace gl_compat
