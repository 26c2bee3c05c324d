// src/state/DrawPixels.h — what glDrawPixels (api_draw_pixels.cpp) and glCopyPixels
// (api_copy_pixels.cpp) share: an image source read pixel by pixel (client memory or the
// framebuffer), and the drawing of such an image at the raster position with the pixel zoom,
// the pixel transfer and the fragment pipeline (GL 1.5 §3.6.4–3.6.5, §4.3.3).
#pragma once
#include <GL/gl.h>

#include <cstdint>

namespace gl_compat {

class Context;

// What the pixels of an image are (§3.6.4's groups): colour (RGBA after the format's
// expansion, or colour indices), depth or stencil.
enum class PixelKind : uint8_t { Color, ColorIndex, Depth, Stencil };

// An image of w x h pixels, row 0 at the bottom, read one pixel at a time so that only the
// pixels a draw can reach are ever read (a huge image mostly outside the window costs nothing).
struct PixelSource {
  int w = 0, h = 0;
  PixelKind kind = PixelKind::Color;
  // The reference holds the image upside down (a copy of its y-down framebuffer): visible
  // through its MAP_COLOR bug (PixelDraw.cpp), which samples the image at a computed row, and
  // in which row a centre on a zoomed row boundary shows (lpQuadMap, PixelDraw.cpp).
  bool rowsFlipped = false;
  // Colour as the reference holds it before pixel transfer: floats for GL_FLOAT images,
  // normalised integers otherwise (findings §3.4); RGBA after the format's expansion.
  virtual void color(int i, int j, float out[4]) const = 0;
  virtual float depth(int i, int j) const = 0;        // window z, before DEPTH_SCALE/BIAS
  virtual int64_t index(int i, int j) const = 0;      // stencil value or colour index
  virtual ~PixelSource() = default;
};

// Draws `src` with its lower-left corner at (xw, yw) = the raster position rounded half away
// from zero (findings §3.1), through the pixel zoom (§3.3), the pixel transfer and the fragment
// pipeline. The caller has checked the raster position's validity and the buffers.
void drawPixelSource(Context& c, const PixelSource& src);

// glDrawPixels' format/type error (INVALID_ENUM, INVALID_OPERATION) or GL_NO_ERROR
// (api_draw_pixels.cpp; also checked by the display-list compiler).
GLenum drawPixelsFormatError(const Context& c, GLenum format, GLenum type);

}  // namespace gl_compat
