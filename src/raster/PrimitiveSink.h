// src/raster/PrimitiveSink.h — where primitives go in the GL_SELECT and GL_FEEDBACK render
// modes (GL 1.5 §5.2, §5.3): after clipping and culling, instead of being rasterized. The
// state side (state/SelectFeedback.h) implements it; the raster room only hands vertices on.
#pragma once

namespace gl_compat {

struct WinVertex;
struct RasterState;

struct PrimitiveSink {
  virtual ~PrimitiveSink() = default;
  // n = 1 (point), 2 (line) or 3 (triangle): window vertices as the rasterizer receives them
  // (y down with RasterKey::llvmpipeNumerics). lineReset: the first segment after a stipple
  // reset (GL_LINE_RESET_TOKEN).
  virtual void primitive(int n, const WinVertex* const* v, bool lineReset) = 0;
};

// A triangle in a non-RENDER mode: culled as the reference's draw module culls (the sign of
// the window-space area; a zero area counts as back-facing, probed), then handed to rs.sink.
void sinkTriangle(const RasterState& rs, const WinVertex& v0, const WinVertex& v1, const WinVertex& v2);

}  // namespace gl_compat
