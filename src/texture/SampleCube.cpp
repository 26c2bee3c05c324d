// src/texture/SampleCube.cpp — the cube map sampler instances (one per arithmetic): per pixel
// the face and face coordinates (SampleCube.h), λ per pixel when a mip filter is set, and the
// 2D filters of SampleFilter.h inside each pixel's face level. Filters are read from the view,
// as for depth textures: cube maps are a per-pixel affair and not on the bench's hot path.
//
// The reference (Mesa 22.3.6 llvmpipe, probed) clamps to the edge of the face whatever the wrap
// modes say and never filters across faces (GL_TEXTURE_CUBE_MAP_SEAMLESS is off in a GL 1.x
// context); buildSamplerView sets the llvmpipe profile's wraps so. The exact profile applies the
// object's wrap modes to the face coordinates, as GL 1.5 §3.8.6 says ("the new (s, t) is used
// to find a texture value in the determined face's image as described in the remainder of
// §3.8"), borders included.
#include "texture/SampleCube.h"

#include "texture/SampleQuad.h"
#include "texture/SampleTable.h"

namespace gl_compat::sample {

namespace {

// What one pixel reads: the filter inside the level(s), level d1 and, when d2 != d1, the
// weight of d2.
struct LanePlan {
  bool linear;
  int d1, d2;
  float frac;
};

template <bool Llvm>
LanePlan planLane(const SamplerView& v, float lambda) {
  const bool magLinear = v.magFilter == Filter::Linear, minLinear = innerLinear(v.minFilter);
  if (lambda <= switchPoint(Llvm, v.minFilter, v.magFilter)) return LanePlan{magLinear, v.baseLevel, v.baseLevel, 0.0f};
  if (!v.mipmapped) return LanePlan{minLinear, v.baseLevel, v.baseLevel, 0.0f};
  if (!mipLinear(v.minFilter)) {
    // Per-pixel λ rounds half to even (probed on cube maps: no integer-log2 shortcut here).
    const int d = nearestMipLevel(Llvm, lambda, v.baseLevel, v.maxLevel, false);
    return LanePlan{minLinear, d, d, 0.0f};
  }
  const MipPair p = linearMipLevels(lambda, v.baseLevel, v.maxLevel);
  return LanePlan{minLinear, p.d1, p.d2, p.frac};
}

// One level of the lanes' faces: the 2D filter of SampleFilter.h on the face image, with each
// axis's wrap from the view.
template <Arith A>
void levelLanes(const SamplerView& v, const LevelView& L, bool linear, const float (&c)[3][4], Acc<A> (&o)[4][4]) {
  if constexpr (A == Arith::LlvmAos) {
    if (linear) level8<2, true, WrapClass::Generic>(v, L, c, o);
    else level8<2, false, WrapClass::Generic>(v, L, c, o);
  } else {
    if (linear) levelFloat<2, true, WrapClass::Generic>(v, L, c, o);
    else levelFloat<2, false, WrapClass::Generic>(v, L, c, o);
  }
}

// acc[.][l] for every lane l with want[l]: level level[l] of face face[l], each distinct
// (face, level, filter) filtered once over the quad (usually one for all four lanes).
template <Arith A>
void fetchLanes(const SamplerView& v, const CubeFace (&f)[4], const int (&level)[4], const LanePlan (&p)[4],
                const bool (&want)[4], const float (&fc)[3][4], Acc<A> (&acc)[4][4]) {
  bool done[4] = {!want[0], !want[1], !want[2], !want[3]};
  for (int l = 0; l < 4; ++l) {
    if (done[l]) continue;
    Acc<A> tmp[4][4];
    levelLanes<A>(v, v.faceLevel[f[l].face][level[l]], p[l].linear, fc, tmp);
    for (int m = l; m < 4; ++m) {
      if (done[m] || f[m].face != f[l].face || level[m] != level[l] || p[m].linear != p[l].linear) continue;
      for (int ch = 0; ch < 4; ++ch) acc[ch][m] = tmp[ch][m];
      done[m] = true;
    }
  }
}

template <Arith A>
void sampleQuadCube(const SamplerView& v, const float (&c)[3][4], float (&out)[4][4], SampleCounters& k) {
  constexpr bool kLlvm = A != Arith::Exact;
  CubeFace f[4];
  float fc[3][4] = {};
  const bool guardZero = !kLlvm || !v.needsLod;
  for (int l = 0; l < 4; ++l) {
    f[l] = selectCubeFace(c[0][l], c[1][l], c[2][l]);
    cubeFaceCoords(f[l], guardZero, &fc[0][l], &fc[1][l]);
  }
  LanePlan p[4];
  if (!v.needsLod) {
    for (auto& q : p) q = LanePlan{v.magFilter == Filter::Linear, v.baseLevel, v.baseLevel, 0.0f};
  } else {
    ++k.lodQuads;
    // The differences of the direction per row and per column of the quad, as the reference's
    // ddx / ddy: a pixel's x difference is its row's right minus left pixel, its y difference
    // its column's lower minus upper pixel in the buffer's row order (SamplerView.h: lanes 2, 3
    // are the upper row when yDown). Each pixel then carries them through its own face.
    const int o = v.yDown ? 2 : 0;  // the quad's first pixel (top left when yDown)
    float lambda[4];
    const float n = float(v.level[v.baseLevel].w);
    for (int l = 0; l < 4; ++l) {
      const int left = l & 2, right = left + 1;          // this lane's row
      const int col = l & 1, up = v.yDown ? 2 + col : col, down = v.yDown ? col : 2 + col;
      float ddx[3], ddy[3];
      for (int a = 0; a < 3; ++a) ddx[a] = c[a][right] - c[a][left], ddy[a] = c[a][down] - c[a][up];
      lambda[l] = lambdaFinal(v, cubeLambdaBase<kLlvm>(faceDerivative(f[l], ddx), faceDerivative(f[l], ddy), n));
    }
    if (v.mipmapped) {
      for (int l = 0; l < 4; ++l) p[l] = planLane<kLlvm>(v, lambda[l]);
    } else {
      // min ≠ mag without mipmaps: one decision for the quad, from its first pixel's λ (the
      // reference packs per-pixel ρ to the quad by its top-left element).
      const LanePlan q = planLane<kLlvm>(v, lambda[o]);
      for (auto& x : p) x = q;
    }
  }
  bool anyMip = false, anySecond = false;
  int d1[4], d2[4];
  bool all[4] = {true, true, true, true}, second[4];
  for (int l = 0; l < 4; ++l) {
    d1[l] = p[l].d1, d2[l] = p[l].d2;
    second[l] = p[l].d2 != p[l].d1;
    anySecond = anySecond || second[l];
    anyMip = anyMip || p[l].d1 != v.baseLevel || p[l].d2 != v.baseLevel;
  }
  if (anyMip) ++k.mipQuads;
  Acc<A> acc[4][4];
  fetchLanes<A>(v, f, d1, p, all, fc, acc);
  if (anySecond) {
    Acc<A> b[4][4];
    fetchLanes<A>(v, f, d2, p, second, fc, b);
    for (int l = 0; l < 4; ++l) {
      if (!second[l]) continue;
      if constexpr (A == Arith::LlvmAos) {
        const int w = aosMipWeight(p[l].frac);
        for (int ch = 0; ch < 4; ++ch) acc[ch][l] = lerp8(acc[ch][l], b[ch][l], w);
      } else {
        for (int ch = 0; ch < 4; ++ch) acc[ch][l] = lerpF(acc[ch][l], b[ch][l], p[l].frac);
      }
    }
  }
  finish<A>(acc, out);
}

}  // namespace

SampleQuadFn sampleFnCube(Arith a) {
  switch (a) {
    case Arith::Exact: return &sampleQuadCube<Arith::Exact>;
    case Arith::LlvmFloat: return &sampleQuadCube<Arith::LlvmFloat>;
    default: return &sampleQuadCube<Arith::LlvmAos>;
  }
}

}  // namespace gl_compat::sample
