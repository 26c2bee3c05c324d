// src/texture/SampleFilter.h — one level of a texture filtered at the four lanes of a quad:
// NEAREST and LINEAR (bilinear / trilinear within the level) for 1D, 2D and 3D images
// (SPEC_NOTES 3.3; GL 1.5 §3.8.8), in two arithmetics:
// - float (both profiles): lerps a + α·(b − a) in float, x first, then y, then z, on the raw
//   byte values 0..255 (the border colour scaled by 255 for indices outside the image); the
//   caller divides by 255 once at the end (exactly x/255 for a texel read unfiltered);
// - 8-bit (llvmpipe profile, "AoS": unorm8 storage, REPEAT/CLAMP_TO_EDGE, no compare): the
//   rounding lerps of SampleWrap.h on bytes, x first, then y, then z (SPEC_NOTES 0, 7.6).
// Depth textures (GL 1.4 §3.8.14) compare r against each texel before filtering, as the
// reference does (it filters the 0/1 results: percentage-closer filtering).
#pragma once
#include <cstdint>
#include <cstring>

#include "texture/SampleKinds.h"
#include "texture/SampleWrap.h"
#include "texture/SamplerView.h"

namespace gl_compat::sample {


// x/255 rounded once, for every byte (the spec's and the reference's unorm8 → float).
struct Unorm8Table {
  float v[256];
  constexpr Unorm8Table() : v() {
    for (int i = 0; i < 256; ++i) v[i] = float(i) / 255.0f;
  }
};
inline constexpr Unorm8Table kUnorm8{};

// x/255 for a byte x without a divide (the SIMD unpack of SampleSimd8.h): 1/255 = 2^-8 + 2^-16
// + …; x·(2^-8 + 2^-16) is exact (17 bits) and adding x·kInv255Lo rounds once to the float of
// the quotient, for every x in 0..255 (checked exhaustively by SamplerTest).
inline constexpr float kInv255Hi = 0x1.01p-8f, kInv255Lo = 0x1.010102p-24f;
inline float unorm8ByMul(float x) { return x * kInv255Hi + x * kInv255Lo; }

template <WrapClass WC>
inline int nearestIndex(const SamplerView& v, int axis, float s, int n) {
  if constexpr (WC == WrapClass::Repeat) return wrapNearest<Wrap::Repeat>(s, n);
  else if constexpr (WC == WrapClass::Edge) return wrapNearest<Wrap::ClampToEdge>(s, n);
  else return wrapNearestRuntime(v.wrap[axis], s, n);
}

template <WrapClass WC>
inline LinearTap linearIndex(const SamplerView& v, int axis, float s, int n) {
  if constexpr (WC == WrapClass::Repeat) return wrapLinear<Wrap::Repeat>(s, n);
  else if constexpr (WC == WrapClass::Edge) return wrapLinear<Wrap::ClampToEdge>(s, n);
  else return wrapLinearRuntime(v.wrap[axis], s, n);
}

template <WrapClass WC>
inline LinearTap8 linearIndex8(const SamplerView& v, int axis, float s, int n) {
  if constexpr (WC == WrapClass::Repeat) return wrapLinear8<Wrap::Repeat>(s, n);
  else if constexpr (WC == WrapClass::Edge) return wrapLinear8<Wrap::ClampToEdge>(s, n);
  else return wrapLinear8Runtime(v.wrap[axis], s, n);
}

inline const uint8_t* texelPtr(const LevelView& L, int x, int y, int z) {
  return L.texels + ((size_t(z) * size_t(L.h) + size_t(y)) * size_t(L.w) + size_t(x)) * 4;
}

inline bool inside(const LevelView& L, int x, int y, int z) {
  return unsigned(x) < unsigned(L.w) && unsigned(y) < unsigned(L.h) && unsigned(z) < unsigned(L.d);
}

// One texel as floats 0..255; outside the image the (format-expanded) border colour · 255.
template <bool MayBorder>
inline void fetchF(const SamplerView& v, const LevelView& L, int x, int y, int z, float (&o)[4]) {
  if constexpr (MayBorder) {
    if (!inside(L, x, y, z)) {
      for (int c = 0; c < 4; ++c) o[c] = v.border[c] * 255.0f;
      return;
    }
  }
  const uint8_t* p = texelPtr(L, x, y, z);
  for (int c = 0; c < 4; ++c) o[c] = float(p[c]);
}

inline float lerpF(float a, float b, float w) { return a + w * (b - a); }

// ---- float path, colour ----
// out[c][lane] · 255 for the lanes of the quad, from level L.
template <int D, bool Linear, WrapClass WC>
inline void levelFloat(const SamplerView& v, const LevelView& L, const float (&crd)[3][4], float (&out)[4][4]) {
  constexpr bool kBorder = WC == WrapClass::Generic;
  for (int lane = 0; lane < 4; ++lane) {
    float r[4];
    if constexpr (!Linear) {
      const int x = nearestIndex<WC>(v, 0, crd[0][lane], L.w);
      const int y = D >= 2 ? nearestIndex<WC>(v, 1, crd[1][lane], L.h) : 0;
      const int z = D >= 3 ? nearestIndex<WC>(v, 2, crd[2][lane], L.d) : 0;
      fetchF<kBorder>(v, L, x, y, z, r);
    } else {
      const LinearTap tx = linearIndex<WC>(v, 0, crd[0][lane], L.w);
      if constexpr (D == 1) {
        float a[4], b[4];
        fetchF<kBorder>(v, L, tx.i0, 0, 0, a);
        fetchF<kBorder>(v, L, tx.i1, 0, 0, b);
        for (int c = 0; c < 4; ++c) r[c] = lerpF(a[c], b[c], tx.a);
      } else {
        const LinearTap ty = linearIndex<WC>(v, 1, crd[1][lane], L.h);
        const int nz = D == 3 ? 2 : 1;
        LinearTap tz{0, 0, 0.0f};
        if constexpr (D == 3) tz = linearIndex<WC>(v, 2, crd[2][lane], L.d);
        float plane[2][4];
        for (int k = 0; k < nz; ++k) {
          const int z = k == 0 ? tz.i0 : tz.i1;
          float t00[4], t10[4], t01[4], t11[4];
          fetchF<kBorder>(v, L, tx.i0, ty.i0, z, t00);
          fetchF<kBorder>(v, L, tx.i1, ty.i0, z, t10);
          fetchF<kBorder>(v, L, tx.i0, ty.i1, z, t01);
          fetchF<kBorder>(v, L, tx.i1, ty.i1, z, t11);
          for (int c = 0; c < 4; ++c)
            plane[k][c] = lerpF(lerpF(t00[c], t10[c], tx.a), lerpF(t01[c], t11[c], tx.a), ty.a);
        }
        for (int c = 0; c < 4; ++c) r[c] = D == 3 ? lerpF(plane[0][c], plane[1][c], tz.a) : plane[0][c];
      }
    }
    for (int c = 0; c < 4; ++c) out[c][lane] = r[c];
  }
}

// ---- 8-bit path (llvmpipe AoS), colour; never reaches a border ----
template <int D, bool Linear, WrapClass WC>
inline void level8(const SamplerView& v, const LevelView& L, const float (&crd)[3][4], int (&out)[4][4]) {
  for (int lane = 0; lane < 4; ++lane) {
    int r[4];
    if constexpr (!Linear) {
      // NEAREST in AoS is floor(s·N) with no snapping: the float path's index (SPEC_NOTES 7.6).
      const int x = nearestIndex<WC>(v, 0, crd[0][lane], L.w);
      const int y = D >= 2 ? nearestIndex<WC>(v, 1, crd[1][lane], L.h) : 0;
      const int z = D >= 3 ? nearestIndex<WC>(v, 2, crd[2][lane], L.d) : 0;
      const uint8_t* p = texelPtr(L, x, y, z);
      for (int c = 0; c < 4; ++c) r[c] = p[c];
    } else {
      const LinearTap8 tx = linearIndex8<WC>(v, 0, crd[0][lane], L.w);
      if constexpr (D == 1) {
        const uint8_t* a = texelPtr(L, tx.i0, 0, 0);
        const uint8_t* b = texelPtr(L, tx.i1, 0, 0);
        for (int c = 0; c < 4; ++c) r[c] = lerp8(a[c], b[c], tx.w);
      } else {
        const LinearTap8 ty = linearIndex8<WC>(v, 1, crd[1][lane], L.h);
        LinearTap8 tz{0, 0, 0};
        if constexpr (D == 3) tz = linearIndex8<WC>(v, 2, crd[2][lane], L.d);
        int plane[2][4];
        const int nz = D == 3 ? 2 : 1;
        for (int k = 0; k < nz; ++k) {
          const int z = k == 0 ? tz.i0 : tz.i1;
          const uint8_t* t00 = texelPtr(L, tx.i0, ty.i0, z);
          const uint8_t* t10 = texelPtr(L, tx.i1, ty.i0, z);
          const uint8_t* t01 = texelPtr(L, tx.i0, ty.i1, z);
          const uint8_t* t11 = texelPtr(L, tx.i1, ty.i1, z);
          for (int c = 0; c < 4; ++c)
            plane[k][c] = lerp8(lerp8(t00[c], t10[c], tx.w), lerp8(t01[c], t11[c], tx.w), ty.w);
        }
        for (int c = 0; c < 4; ++c) r[c] = D == 3 ? lerp8(plane[0][c], plane[1][c], tz.w) : plane[0][c];
      }
    }
    for (int c = 0; c < 4; ++c) out[c][lane] = r[c];
  }
}

// ---- depth textures ----
// The texel's value as the filter sees it: the stored depth, or with compare mode the 0/1 result
// of comparing r (clamped to [0, 1], as for fixed-point depth formats) with it. Outside the
// image the border colour's first component stands for the depth.
inline float compareDepth(GLenum func, float r, float d) {
  switch (func) {
    case GL_LEQUAL: return r <= d ? 1.0f : 0.0f;
    case GL_GEQUAL: return r >= d ? 1.0f : 0.0f;
    case GL_LESS: return r < d ? 1.0f : 0.0f;
    case GL_GREATER: return r > d ? 1.0f : 0.0f;
    case GL_EQUAL: return r == d ? 1.0f : 0.0f;
    case GL_NOTEQUAL: return r != d ? 1.0f : 0.0f;
    case GL_ALWAYS: return 1.0f;
    default: return 0.0f;  // GL_NEVER
  }
}

inline float depthTexel(const SamplerView& v, const LevelView& L, int x, int y, int z, float r) {
  float d = v.border[0];
  if (inside(L, x, y, z)) d = L.depth[(size_t(z) * size_t(L.h) + size_t(y)) * size_t(L.w) + size_t(x)];
  return v.compare ? compareDepth(v.compareFunc, r, d) : d;
}

// One value per lane (the filtered depth or the filtered comparison results).
template <int D>
inline void levelDepth(const SamplerView& v, const LevelView& L, bool linear, const float (&crd)[3][4], float (&out)[4]) {
  for (int lane = 0; lane < 4; ++lane) {
    float r = finiteOr0(crd[2][lane]);  // GL 1.4: r is compared (1D/2D depth textures)
    r = r < 0.0f ? 0.0f : (r > 1.0f ? 1.0f : r);
    if (!linear) {
      const int x = wrapNearestRuntime(v.wrap[0], crd[0][lane], L.w);
      const int y = D >= 2 ? wrapNearestRuntime(v.wrap[1], crd[1][lane], L.h) : 0;
      const int z = D >= 3 ? wrapNearestRuntime(v.wrap[2], crd[2][lane], L.d) : 0;
      out[lane] = depthTexel(v, L, x, y, z, r);
      continue;
    }
    const LinearTap tx = wrapLinearRuntime(v.wrap[0], crd[0][lane], L.w);
    LinearTap ty{0, 0, 0.0f}, tz{0, 0, 0.0f};
    if (D >= 2) ty = wrapLinearRuntime(v.wrap[1], crd[1][lane], L.h);
    if (D >= 3) tz = wrapLinearRuntime(v.wrap[2], crd[2][lane], L.d);
    float plane[2];
    for (int k = 0; k < (D == 3 ? 2 : 1); ++k) {
      const int z = k == 0 ? tz.i0 : tz.i1;
      const float a = lerpF(depthTexel(v, L, tx.i0, ty.i0, z, r), depthTexel(v, L, tx.i1, ty.i0, z, r), tx.a);
      if (D == 1) {
        plane[k] = a;
      } else {
        const float b = lerpF(depthTexel(v, L, tx.i0, ty.i1, z, r), depthTexel(v, L, tx.i1, ty.i1, z, r), tx.a);
        plane[k] = lerpF(a, b, ty.a);
      }
    }
    out[lane] = D == 3 ? lerpF(plane[0], plane[1], tz.a) : plane[0];
  }
}

}  // namespace gl_compat::sample
