// src/texture/SampleWrap.h — texel indices and weights from one coordinate, per wrap mode
// (SPEC_NOTES 3.2, 3.3 and 7.6; GL 1.5 §3.8.7–3.8.8):
// - the float path (both profiles; llvmpipe's SoA path is exact like the spec's) for every mode;
// - llvmpipe's 8-bit "AoS" path for REPEAT and CLAMP_TO_EDGE: U = roundeven(s·N·256) − 128,
//   weight U & 255, index U >> 8.
// An index outside [0, N−1] is a border texel (only CLAMP and CLAMP_TO_BORDER produce one).
// Every function gives an index in [−1, N] for any input, NaN, ±Inf and 1e30 included: REPEAT
// and MIRRORED_REPEAT reduce s to its fraction first (exact for the power-of-two sizes where the
// reference multiplies first, since s·N and floor(s)·N are exact), the clamping modes clamp s
// to a small range first (which changes no index), and NaN is read as 0.
#pragma once
#include <cmath>

#include "texture/SamplerView.h"

namespace gl_compat::sample {

inline float finiteOr0(float s) { return (s == s) ? s : 0.0f; }

// s − floor(s) in [0, 1); non-finite → 0.
inline float fracRepeat(float s) {
  const float f = s - std::floor(s);
  if (f == 1.0f) return 0x1.fffffep-1f;  // a tiny negative s: stay in the last texel, as s·N does
  return (f >= 0.0f && f < 1.0f) ? f : 0.0f;
}

// MIRRORED_REPEAT's s' in [0, 1]: 2·frac(s/2) folded as 1 − |x − 1| (lp_build_coord_mirror; the
// spec's frac(s) or 1 − frac(s) by parity of floor(s)).
inline float mirror(float s) {
  const float h = s * 0.5f;
  float f = h - std::floor(h);
  if (!(f >= 0.0f && f <= 1.0f)) f = 0.0f;
  f = f + f;
  return 1.0f - std::fabs(f - 1.0f);
}

inline int clampInt(int i, int lo, int hi) { return i < lo ? lo : (i > hi ? hi : i); }

// ---- NEAREST (i = floor(u), u = N·s') ----
template <Wrap W>
inline int wrapNearest(float s, int n) {
  const float fn = float(n);
  if constexpr (W == Wrap::Repeat) {
    int i = int(std::floor(fracRepeat(s) * fn));
    return i >= n ? i - n : i;  // s' = 1 (or rounding up to it) → index 0 = N mod N
  } else if constexpr (W == Wrap::ClampToEdge || W == Wrap::Clamp) {
    // GL_CLAMP with NEAREST never reaches the border (SPEC_NOTES 3.3).
    float x = s < -1.0f ? -1.0f : (s > 2.0f ? 2.0f : finiteOr0(s));
    return clampInt(int(std::floor(x * fn)), 0, n - 1);
  } else if constexpr (W == Wrap::ClampToBorder) {
    float x = s < -1.0f ? -1.0f : (s > 2.0f ? 2.0f : finiteOr0(s));
    return clampInt(int(std::floor(x * fn)), -1, n);
  } else {  // MirroredRepeat
    return clampInt(int(std::floor(mirror(s) * fn)), 0, n - 1);
  }
}

inline int wrapNearestRuntime(Wrap w, float s, int n) {
  switch (w) {
    case Wrap::Repeat: return wrapNearest<Wrap::Repeat>(s, n);
    case Wrap::Clamp: return wrapNearest<Wrap::Clamp>(s, n);
    case Wrap::ClampToEdge: return wrapNearest<Wrap::ClampToEdge>(s, n);
    case Wrap::ClampToBorder: return wrapNearest<Wrap::ClampToBorder>(s, n);
    case Wrap::MirroredRepeat: return wrapNearest<Wrap::MirroredRepeat>(s, n);
  }
  return 0;
}

// ---- LINEAR, float path: i0 = floor(u − ½), i1 = i0 + 1, a = frac(u − ½) ----
struct LinearTap {
  int i0, i1;
  float a;  // weight of i1
};

template <Wrap W>
inline LinearTap wrapLinear(float s, int n) {
  const float fn = float(n);
  LinearTap t;
  if constexpr (W == Wrap::Repeat) {
    const float u = fracRepeat(s) * fn - 0.5f;
    const float f = std::floor(u);
    t.a = u - f;
    int i = int(f);                 // −1 .. N
    if (i < 0) i += n;
    if (i >= n) i -= n;
    t.i0 = i;
    t.i1 = i + 1 >= n ? 0 : i + 1;  // (i0 + 1) mod N
  } else if constexpr (W == Wrap::ClampToEdge) {
    float x = s < -1.0f ? -1.0f : (s > 2.0f ? 2.0f : finiteOr0(s));
    float u = x * fn - 0.5f;
    u = u < 0.0f ? 0.0f : (u > fn - 1.0f ? fn - 1.0f : u);
    const float f = std::floor(u);
    t.a = u - f;
    t.i0 = int(f);
    t.i1 = t.i0 + 1 > n - 1 ? n - 1 : t.i0 + 1;
  } else if constexpr (W == Wrap::Clamp) {
    // u = clamp(N·s, 0, N) − ½: texels −1 and N are border texels, so s ≤ 0 or s ≥ 1 is a 50 %
    // blend with the border colour (SPEC_NOTES 0, 7.6).
    float x = s < -1.0f ? -1.0f : (s > 2.0f ? 2.0f : finiteOr0(s));
    float u = x * fn;
    u = (u < 0.0f ? 0.0f : (u > fn ? fn : u)) - 0.5f;
    const float f = std::floor(u);
    t.a = u - f;
    t.i0 = int(f);
    t.i1 = t.i0 + 1;
  } else if constexpr (W == Wrap::ClampToBorder) {
    float x = s < -1.0f ? -1.0f : (s > 2.0f ? 2.0f : finiteOr0(s));
    float u = x * fn;
    u = (u < -0.5f ? -0.5f : (u > fn + 0.5f ? fn + 0.5f : u)) - 0.5f;
    const float f = std::floor(u);
    t.a = u - f;
    t.i0 = int(f);       // −1 .. N
    t.i1 = t.i0 + 1;     // 0 .. N + 1 (N + 1 only with weight 0; still a border texel)
  } else {  // MirroredRepeat: mirror, then as CLAMP_TO_EDGE (GL 1.4 §3.8.7)
    const float u = mirror(s) * fn - 0.5f;
    const float f = std::floor(u);
    t.a = u - f;
    const int i = int(f);
    t.i0 = i < 0 ? 0 : i;
    t.i1 = i + 1 > n - 1 ? n - 1 : i + 1;
  }
  return t;
}

inline LinearTap wrapLinearRuntime(Wrap w, float s, int n) {
  switch (w) {
    case Wrap::Repeat: return wrapLinear<Wrap::Repeat>(s, n);
    case Wrap::Clamp: return wrapLinear<Wrap::Clamp>(s, n);
    case Wrap::ClampToEdge: return wrapLinear<Wrap::ClampToEdge>(s, n);
    case Wrap::ClampToBorder: return wrapLinear<Wrap::ClampToBorder>(s, n);
    case Wrap::MirroredRepeat: return wrapLinear<Wrap::MirroredRepeat>(s, n);
  }
  return LinearTap{0, 0, 0.0f};
}

// ---- LINEAR, llvmpipe's 8-bit AoS path (REPEAT / CLAMP_TO_EDGE only) ----
struct LinearTap8 {
  int i0, i1;
  int w;  // weight of i1 in 1/256 steps, 0..255
};

// U = roundeven(s·N·256) − 128, index U >> 8 (floor), weight U & 255 (SPEC_NOTES 0, 7.6).
// Probed on Mesa 22.3.6 with a 2-texel ramp: s·512 = k + 0.7 at every pixel matches roundeven on
// 64/64 pixels, truncation on 0/64. REPEAT: both indices mod N, the fraction of s taken first
// (identical for power-of-two N, and it keeps U in range; for a 3-texel NPOT ramp it matched the
// reference on 64/64 pixels). CLAMP_TO_EDGE: both indices clamped to [0, N−1], the weight kept.
template <Wrap W>
inline LinearTap8 wrapLinear8(float s, int n) {
  const float fn = float(n);
  LinearTap8 t;
  float x;
  if constexpr (W == Wrap::Repeat) {
    x = fracRepeat(s);
  } else {
    x = s < -1.0f ? -1.0f : (s > 2.0f ? 2.0f : finiteOr0(s));
  }
  const int u = int(std::nearbyint(x * fn * 256.0f)) - 128;
  const int i = u >> 8;  // arithmetic: floor
  t.w = u & 255;
  if constexpr (W == Wrap::Repeat) {
    int i0 = i < 0 ? i + n : (i >= n ? i - n : i);
    t.i0 = i0;
    t.i1 = i0 + 1 >= n ? 0 : i0 + 1;
  } else {
    t.i0 = clampInt(i, 0, n - 1);
    t.i1 = clampInt(i + 1, 0, n - 1);
  }
  return t;
}

inline LinearTap8 wrapLinear8Runtime(Wrap w, float s, int n) {
  return w == Wrap::Repeat ? wrapLinear8<Wrap::Repeat>(s, n) : wrapLinear8<Wrap::ClampToEdge>(s, n);
}

// The rounding 8-bit lerp of llvmpipe's AoS filter, measured on Mesa 22.3.6 (SPEC_NOTES 0):
// a + (((b − a)·w + 128) >> 8), w in 1/256 steps. The shift is arithmetic (floor), which equals
// the reference's 16-bit wrap-around arithmetic taken mod 256.
inline int lerp8(int a, int b, int w) { return a + (((b - a) * w + 128) >> 8); }

}  // namespace gl_compat::sample
