// src/raster/Raster.h — what the vertex stage hands the rasterizer: window-space triangles and
// one validated, immutable description of the draw (RasterState). The raster room never
// looks at GL state.
#pragma once
#include <gl_compat.h>

#include <memory>

#include "raster/Framebuffer.h"
#include "raster/PipelineKey.h"
#include "raster/TextureUniforms.h"
#include "raster/TileBinner.h"

namespace gl_compat {

struct WinVertex {
  // Window coordinates (z in [0,1] after the depth-range transform). With
  // key.llvmpipeNumerics, y runs down as in gallium: y = H - y_GL for a framebuffer H rows
  // high, computed by the viewport transform itself as the reference computes it.
  float x, y, z;
  float oow;       // 1 / w_clip
  float color[4];  // clamped to [0,1]
  float tex[8][4]; // (s, t, r, q) after the texture matrix, units of RasterKey::texUnits only
  float spec[3];   // secondary colour, clamped (FragOp::kColorSum only)
  float fogc;      // fog coordinate (FragOp::kFog only)
};

struct RasterState {
  RasterKey key;            // per draw; perspective is decided per triangle
  Framebuffer* fb = nullptr;
  int rect[4] = {0, 0, 0, 0};  // x0, y0, x1, y1 (exclusive): framebuffer ∩ scissor
  bool cullFront = false, cullBack = false;
  bool frontIsCCW = true;
  bool forceGeneric = false;   // GL_COMPAT_GENERIC=1
  GLCompatStats* stats = nullptr;
  TextureUniforms tex;         // samplers and env programs of the units in key.texUnits
  FragmentUniforms frag;       // values of the stages in key.fragOps
  // Totals of the raster counters, including the fragment-stage ones GLCompatStats has no
  // field for (Setup.h LocalStats), for tests: summed when a triangle is shaded at once (one
  // raster thread); triangles kept by the binner are not counted here.
  mutable LocalStats totals;
  // An occlusion query is active (GL 1.5 §4.1.7): every triangle of the draw is shaded at once
  // through a core that counts LocalStats::samplesPassed into `totals` (no binning, no fused
  // core), so the count is exact whatever the thread count.
  bool countSamples = false;
  // GL_POLYGON_OFFSET_FILL (GL 1.5 §3.5.5) for the filled triangles of a draw: the depth plane
  // moves by factor·max(|dz/dx|, |dz/dy|) + units·2/(2^24 − 1) (probed on the reference: two
  // steps of z24 per unit), clamped per fragment. Lines and points are not offset by it.
  bool fillOffset = false;
  // GL_POLYGON_STIPPLE (§3.5.2) for the filled triangles of a draw, the pattern in
  // frag.stipple: rasterTriangle adds FragOp::kStipple to their key.
  bool polygonStipple = false;
  float offsetFactor = 0.0f, offsetUnits = 0.0f;
  GLCompatTriangleHook hook = nullptr;
  void* hookUser = nullptr;
  // GL_SELECT / GL_FEEDBACK render mode: primitives go here instead of being rasterized
  // (raster/PrimitiveSink.h). Null in GL_RENDER mode.
  struct PrimitiveSink* sink = nullptr;
  // Set when the context rasterizes with more than one thread (GL_COMPAT_THREADS): triangles
  // are kept there until finishRaster(). Null: each triangle is shaded as it is set up.
  std::unique_ptr<TileBinner> binner;
  // The binner may keep triangles (set by the first one kept, cleared by finishRaster): until
  // then small triangles are shaded at once (Rasterizer.cpp shadeOrKeep).
  mutable bool binnerHolds = false;
};

// GL_COMPAT_THREADS=N (N >= 1), else std::thread::hardware_concurrency(); read by a context
// when it is created.
unsigned rasterThreadsFromEnv();

// Rasterizes one triangle. flatColor is the provoking vertex's colour when the shade model is
// flat (key.smooth false), else ignored. Culling and degenerate rejection happen here, on the
// snapped coordinates, as the reference does (SPEC_NOTES 5.1).
// flatSpec: the provoking vertex's secondary colour (flat shading with FragOp::kColorSum).
void rasterTriangle(const RasterState& rs, const WinVertex& v0, const WinVertex& v1,
                    const WinVertex& v2, const float* flatColor, const float* flatSpec = nullptr);

// Shades every triangle still kept by rs.binner. Called at the end of every draw, so nothing
// outside the raster room (glClear, glReadPixels, flushToUser, stats queries) ever sees a
// framebuffer with pending triangles.
void finishRaster(const RasterState& rs);

// Whether draws with this key run the generic (unspecialised) raster core.
bool rasterRunsGeneric(const RasterKey& key, bool forceGeneric);

// The process-wide triangle hook (gl_compat.h).
void currentTriangleHook(GLCompatTriangleHook* hook, void** user);

}  // namespace gl_compat
