// src/raster/LineSetup.h — aliased lines of any width as the reference's own line setup draws
// them (the diamond-exit quad, its attribute planes, /work/briefs/lines_points_findings.md §1–3),
// and line stipple, which cuts a segment into the "on" pieces drawn as ordinary lines (§4).
#pragma once
#include <cstdint>

#include "raster/Raster.h"

namespace gl_compat {

// The line state a draw uses, validated (Context::validate from state/LinePointState.h).
struct LineParams {
  float width = 1.0f;           // glLineWidth clamped to [1, 255] (ALIASED_LINE_WIDTH_RANGE)
  bool smooth = false;          // GL_LINE_SMOOTH (the aaline stage: LineSetup.cpp smoothLine)
  float smoothWidth = 1.0f;     // the width as given, clamped to [0, 255] (not rounded)
  bool stipple = false;         // GL_LINE_STIPPLE
  int stippleFactor = 1;        // 1..256
  uint16_t stipplePattern = 0xFFFF;
  // The stipple counter lives in the stage, not in the primitive: it persists across draws
  // (measured, findings §4), so it is context state (LinePointState::stippleCounter).
  float* stippleCounter = nullptr;
};

// One segment v1 -> v2 in submission order, in window coordinates (y down with
// key.llvmpipeNumerics, else GL y). flatColor/flatSpec: the provoking (last) vertex's colours,
// used when the key is flat. Never culled.
void rasterLine(const RasterState& rs, const LineParams& lp, const WinVertex& v1, const WinVertex& v2,
                const float* flatColor, const float* flatSpec);

// The segment through line stipple when lp.stipple (else rasterLine): reset zeroes the counter
// first (every GL_LINES segment, the first segment of a strip or loop).
void rasterLineStippled(const RasterState& rs, const LineParams& lp, const WinVertex& a, const WinVertex& b,
                        const float* flatColor, const float* flatSpec, bool reset);

}  // namespace gl_compat
