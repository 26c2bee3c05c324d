// src/texture/SamplerView.h — what one texture unit samples during a draw: a validated,
// immutable view of the bound texture object (its complete mip chain, wrap and filter modes
// decided once, LOD parameters folded), built by buildSamplerView() when the draw is
// validated (DESIGN.md: samplers chosen at validation, never per sample). The raster room
// calls view.sample for each 2x2 quad; it never looks at a TextureObject.
//
// Rules: SPEC_NOTES 3 (LOD, wrap, texel selection, mipmaps, completeness) and 0/7 (the
// reference's deviations, reproduced when `llvmpipe` is set).
#pragma once
#include <GL/gl.h>

#include <cstdint>

#include "texture/TextureObject.h"

namespace gl_compat {

enum class Wrap : uint8_t { Repeat, Clamp, ClampToEdge, ClampToBorder, MirroredRepeat };
enum class Filter : uint8_t {
  Nearest, Linear,  // no mipmaps
  NearestMipmapNearest, LinearMipmapNearest, NearestMipmapLinear, LinearMipmapLinear
};

struct LevelView {
  const uint8_t* texels = nullptr;  // colour: RGBA8 as TextureObject.h lays it out
  const float* depth = nullptr;     // depth formats
  int w = 0, h = 1, d = 1;          // interior size (borders are stripped at upload)
};

// What the sampler did for one quad, summed into the per-draw counters (gl_compat.h).
struct SampleCounters {
  uint64_t lodQuads = 0;    // quads whose LOD (λ) was computed
  uint64_t mipQuads = 0;    // quads that read a level other than the base level
};

struct SamplerView;

// Samples the four lanes of a 2x2 quad (lane i = pixel (x + (i & 1), y + (i >> 1)), as
// raster/Lanes.h). coord[c][lane]: c = s, t, r, already divided by q. On return
// out[c][lane], c = R, G, B, A in [0, 1]: the texel as Table 3.23 expands it (Cs, As; see
// TextureObject.h), or for depth textures the comparison result expanded by
// DEPTH_TEXTURE_MODE. Every lane is computed (dead lanes too: the LOD needs their
// coordinates); lanes with non-finite coordinates give some finite colour, never a crash.
//
// Derivatives for the LOD are the quad's finite differences, one λ per quad in both profiles
// (SPEC_NOTES 5.2, 7.5): ddx = lane1 - lane0, ddy = lane2 - lane0. With `yDown` (llvmpipe
// numerics: the reference rasterizes OSMesa's buffer y down) the displayed top row of the quad
// is lanes 2, 3 and llvmpipe's ddx = TR - TL, ddy = BL - TL are lane3 - lane2 and
// lane0 - lane2.
using SampleQuadFn = void (*)(const SamplerView& v, const float (&coord)[3][4], float (&out)[4][4],
                              SampleCounters& counters);

struct SamplerView {
  SampleQuadFn sample = nullptr;  // chosen by buildSamplerView from the fields below
  int dims = 2;                   // 1, 2 or 3 (2 for cube maps)
  bool cube = false;              // a cube map: (s, t, r) is a direction (GL 1.5 §3.8.6)
  GLenum baseFormat = GL_RGBA;    // ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, RGB, RGBA
                                  // (depth textures: the base format DEPTH_TEXTURE_MODE gives)
  Wrap wrap[3] = {Wrap::Repeat, Wrap::Repeat, Wrap::Repeat};
  Filter minFilter = Filter::NearestMipmapLinear, magFilter = Filter::Linear;
  bool mipmapped = false;         // minFilter reads mipmaps
  bool needsLod = false;          // λ decides something: mipmapped, or min and mag differ
  int baseLevel = 0, maxLevel = 0;  // levels base..q of the complete chain (SPEC_NOTES 3.4)
  LevelView level[kMaxTextureLevels];  // cube maps: face 0's chain
  LevelView faceLevel[kCubeFaces][kMaxTextureLevels];  // cube maps only: each face's chain
  float border[4] = {0, 0, 0, 0};   // TEXTURE_BORDER_COLOR, clamped
  // λ = clamp(log2 ρ + bias, minLod, maxLod), bias = clamp(object + unit bias,
  // ±MAX_TEXTURE_LOD_BIAS) (SPEC_NOTES 3.1; the llvmpipe profile quantises it as st/mesa).
  float bias = 0, minLod = -1000, maxLod = 1000;
  bool llvmpipe = false;          // the reference's approximations (SPEC_NOTES 0, 7)
  // llvmpipe profile, *_MIPMAP_NEAREST: ties of λ round up (no bias, MIN_LOD ≤ 0, MAX_LOD ≥ 16:
  // the reference's integer-log2 shortcut) instead of to even (SampleLod.h nearestMipLevel).
  bool nearestTiesUp = false;
  bool yDown = false;
  // Depth textures (GL 1.4 §3.8.14): compare r against the texel when compare is set.
  bool depth = false, compare = false;
  GLenum compareFunc = GL_LEQUAL;
  GLenum depthMode = GL_LUMINANCE;  // LUMINANCE, INTENSITY or ALPHA
};

// Builds the view of `tex` for one unit. Returns false when the texture is incomplete for
// its filters (SPEC_NOTES 3.5): the unit is then disabled for the draw. unitLodBias is the
// unit's TEXTURE_FILTER_CONTROL LOD_BIAS. The view points into tex's images: valid until the
// texture changes (that is, for the draw).
bool buildSamplerView(const TextureObject& tex, float unitLodBias, bool llvmpipe, bool yDown,
                      SamplerView* out);

}  // namespace gl_compat
