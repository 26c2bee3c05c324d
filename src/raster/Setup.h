// src/raster/Setup.h — what triangle setup hands the raster core: fixed-point edge functions,
// the candidate pixel rectangle and the attribute planes of one triangle, plus the core's
// counters. Shared by Rasterizer.cpp (which makes set-ups and owns the cores) and TileBinner.cpp
// (which keeps set-ups until the workers shade them). A Setup is a value: once made it is only
// read, so several workers may shade disjoint tiles of the same triangle at once.
#pragma once
#include <gl_compat.h>

#include <cstdint>
#include <type_traits>

#include "raster/Framebuffer.h"
#include "raster/PipelineKey.h"

namespace gl_compat {

struct Plane {  // a(px, py) = c + dx*px + dy*py, at the centre of pixel (px, py)
  float c = 0, dx = 0, dy = 0;
  float at(int px, int py) const { return c + dx * float(px) + dy * float(py); }
};

// The values of the fragment stages of RasterKey::fragOps (DESIGN.md "uniforms"): built by
// validate(), constant for a draw, read through Setup::fragU.
struct FragmentUniforms {
  // Fog (§3.10): mode 0 LINEAR, 1 EXP, 2 EXP2. The reference's parameters (Mesa's
  // STATE_FOG_PARAMS_OPTIMIZED): linear f = c·linScale + linBias, linScale = -1/(end - start)
  // (1 when end = start), linBias = end·(-linScale); exp 2^-(c·expScale), expScale =
  // density·log2(e); exp2 2^-((c·exp2Scale)²), exp2Scale = density/sqrt(ln 2). The exact profile
  // uses start, end, density as the spec writes the formulas.
  uint8_t fogMode = 0;
  float fogStart = 0, fogEnd = 1, fogDensity = 1;
  float linScale = -1, linBias = 1, expScale = 0, exp2Scale = 0;
  float fogColor[4] = {0, 0, 0, 0};
  // Alpha test (§4.1.4): the function as a DepthFunc, against the clamped reference; alphaRef8
  // is round-half-even(alphaRef·255), which the llvmpipe profile compares (SPEC_NOTES 6 below).
  DepthFunc alphaFunc = DepthFunc::Always;
  float alphaRef = 0, alphaRef8 = 0;
  // Stencil (§4.1.5), 8 bits: the reference clamped to [0, 255], the masks cut to 8 bits, the ops
  // as GLenums.
  DepthFunc stencilFunc = DepthFunc::Always;
  uint8_t stencilRef = 0, stencilValueMask = 0xff, stencilWriteMask = 0xff;
  uint32_t stencilFail = 0, stencilZFail = 0, stencilZPass = 0;
  // Blending (§4.1.8): factors and equation as GLenums, the constant colour in float and unorm8.
  uint32_t srcRGB = 0, dstRGB = 0, srcA = 0, dstA = 0, equation = 0;
  float blendColor[4] = {0, 0, 0, 0};
  uint8_t blendColor8[4] = {0, 0, 0, 0};
  // Logic op (§4.1.10) as its GLenum.
  uint32_t logicOp = 0;
  // Polygon stipple (§3.5.2, FragOp::kStipple): row r of window rows y ≡ r (mod 32), counted
  // from the bottom as glPolygonStipple gives them; bit 31 − c is column x ≡ c (mod 32).
  uint32_t stipple[32] = {};
};

struct Setup {
  int64_t A[3], B[3], C[3];  // E_i(px,py) = A*px + B*py + C >= 0 inside (tie bias folded into C)
  int x0, y0, x1, y1;        // candidate pixels: bounding box ∩ rect, exclusive upper bounds
  Plane z, oow, col[4];      // col is col*oow when perspective
  // llvmpipe profile: the polygon offset, added to each fragment's evaluated z before the clamp
  // (Rasterizer.cpp llvmpipeFillOffset); 0 otherwise, which the add leaves exact.
  float zOffset = 0;
  Plane tex[8][4];           // (s, t, r, q) of the units in key.texUnits, *oow when perspective
  Plane spec[3];             // secondary colour (FragOp::kColorSum, smooth), *oow when perspective
  Plane fog;                 // fog coordinate (FragOp::kFog), *oow when perspective
  float flatSpec[3] = {0, 0, 0};  // the provoking vertex's secondary colour (flat shading)
  const FragmentUniforms* fragU = nullptr;  // the draw's stage values (RasterState::frag)
  const struct TextureUniforms* texU = nullptr;  // the draw's samplers (RasterState::tex)
  uint8_t texQ1 = 0;         // exact profile: bit u set when q = 1 at all three vertices (no divide)
  float flat[4];
  // The primary colour is exactly (1, 1, 1, 1) at every pixel: flat white, or smooth planes that
  // are (1, 0, 0) in an affine triangle (both profiles evaluate those to exactly 1). The fused
  // cores then skip the colour and, for 8-bit texels, the float environment (FusedBlock.h).
  bool white = false;
  // Perspective, smooth: every colour plane is bit for bit the 1/w plane (white vertices: col·oow
  // = oow), so each channel is oow(x, y)·w, one product for all four (FusedBlock.h).
  bool colourIsOow = false;
  int yFlip = 0;             // llvmpipe numerics: planes take y-down rows yFlip - py
  // The parity of the first row of each 2x2 quad: quads are rows (qy, qy + 1) with qy ≡ rowParity
  // (mod 2). 1 in the llvmpipe profile on a framebuffer of odd height: the reference pairs its
  // y-down rows from the top (GL rows H-1/H-2, ..., 0/-1), and its per-quad LOD follows that
  // pairing. A quad with a row outside [y0, y1) then never reads that row (row -1 does not
  // exist; in tiles, the row is another worker's).
  uint8_t rowParity = 0;
};
static_assert(std::is_trivially_copyable_v<Setup>);

// Counters kept in registers while a triangle rasterizes. Every pixel belongs to exactly one
// quad and every quad to exactly one tile, so per-worker sums add up to the single-threaded
// totals.
struct LocalStats {
  uint64_t quads = 0, fragments = 0, written = 0, depthTests = 0, perspectiveQuads = 0;
  uint64_t texCoordQuads = 0, lodQuads = 0, mipQuads = 0;
  // Fragment stages (FragOp): not in GLCompatStats yet (gl_compat.h is not this room's file);
  // unit tests read them through RasterState::fragCounters.
  uint64_t blendedFragments = 0, stencilFragments = 0, foggedQuads = 0, alphaTestedQuads = 0;
  uint64_t samplesPassed = 0;  // fragments past the stencil and depth tests (occlusion queries)
  void addTo(GLCompatStats& out) const {
    out.quadsShaded += quads;
    out.fragmentsShaded += fragments;
    out.fragmentsWritten += written;
    out.depthTests += depthTests;
    out.perspectiveQuads += perspectiveQuads;
    out.texCoordQuads += texCoordQuads;
    out.lodQuads += lodQuads;
    out.mipQuads += mipQuads;
  }
  // Adds the counters RasterState::totals keeps (the shaded-at-once ones) to t.
  void addToTotals(LocalStats& t) const {
    t.quads += quads;
    t.fragments += fragments;
    t.written += written;
    t.blendedFragments += blendedFragments;
    t.stencilFragments += stencilFragments;
    t.foggedQuads += foggedQuads;
    t.alphaTestedQuads += alphaTestedQuads;
    t.samplesPassed += samplesPassed;
  }
};

// A raster core: shades the pixels of s's candidate rectangle that the triangle covers. Pixel
// results depend only on the pixel's absolute coordinates, never on which part of the
// rectangle is visited or in what order, so a caller may narrow the rectangle to a tile.
using CoreFn = void (*)(const Setup& s, Framebuffer& fb, const RasterKey& key, LocalStats& st);

}  // namespace gl_compat
