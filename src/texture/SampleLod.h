// src/texture/SampleLod.h — the level of detail of one 2x2 quad and the mip levels it selects
// (SPEC_NOTES 3.1, 3.4), in the two profiles:
// - exact: ρ = max(|∂(u,v,w)/∂x|, |∂(u,v,w)/∂y|) and a true log2, the spec's min/mag switch
//   (c = 0.5 for MAG = LINEAR with MIN = NEAREST_MIPMAP_*), nearest-mip level ceil(λ + ½) − 1;
// - llvmpipe: ρ² = max(ux² + vx², uy² + vy²) and λ = ½·fast_log2(ρ²) with the piecewise-linear
//   fast_log2(x) = e + m − 1 (x = 2^e·m), switch at λ ≤ 0, nearest-mip ties rounded half to
//   even (SPEC_NOTES 0 and 7.1–7.4, measured on Mesa 22.3.6: λ = 0.5/1.5/2.5 pick 0/2/2).
// Everything here runs once per quad, never per sample.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>

#include "texture/SamplerView.h"

namespace gl_compat::sample {

// lp_build_fast_log2: (exponent − 1) + mantissa in [1, 2), summed in float. Exact at powers of
// two, up to ≈ 0.086 low between them. Any input gives a finite value (0 → −127, Inf/NaN → 128+).
inline float fastLog2(float x) {
  uint32_t b;
  std::memcpy(&b, &x, 4);
  const int e = int((b >> 23) & 0xFFu) - 127;
  const uint32_t mb = (b & 0x7FFFFFu) | 0x3F800000u;
  float m;
  std::memcpy(&m, &mb, 4);
  return float(e - 1) + m;
}

// float(½·log2(m)) for a double m: the exact profile's λ before bias (lambdaBaseExact), the bits
// of libm's log2 without calling it where that is provable. m = 2^e·x, x in [1, 2), is split at
// the centre c of x's 1/256 bucket: log2 m = e + log2 c + log2(1 + r), r = x·(1/c) − 1, |r| <
// 2^−9, the last term by its series to r³. Its error against the true value, and libm's own
// (≤ 1 ulp), together stay below eps; when no float rounding boundary (a
// midpoint between two floats) lies within eps of ½·L, ½·log2(m) from libm rounds to the same
// float as ½·L, which is returned. Near a boundary, for |½·L| < 2^−8 (fine float spacing) and for
// m not a positive normal number, libm decides, so the result is always libm's (SamplerTest
// compares millions of values).
struct HalfLog2Table {
  double invC[256], log2C[256];
  HalfLog2Table() {
    for (int i = 0; i < 256; ++i) {
      const double c = 1.0 + (i + 0.5) / 256.0;
      invC[i] = 1.0 / c;
      log2C[i] = std::log2(c);
    }
  }
};
inline const HalfLog2Table kHalfLog2Table;

inline float halfLog2ToFloat(double m) {
  uint64_t b;
  std::memcpy(&b, &m, 8);
  const int biased = int(b >> 52);  // sign bit included: negative m has biased ≥ 2048
  if (biased <= 0 || biased >= 2047) return float(0.5 * std::log2(m));
  const int e = biased - 1023;
  const int i = int((b >> 44) & 0xFFu);
  const uint64_t xb = (b & 0x000FFFFFFFFFFFFFull) | 0x3FF0000000000000ull;
  double x;
  std::memcpy(&x, &xb, 8);
  const double r = x * kHalfLog2Table.invC[i] - 1.0;
  // ln(1 + r) ≈ r − r²/2 + r³/3 (truncation ≤ r⁴/4 < 3.7·10^−12), in two independent halves.
  const double r2 = r * r;
  const double ln1p = (r + r2 * -0.5) + (r2 * r) * (1.0 / 3.0);
  const double L = double(e) + (kHalfLog2Table.log2C[i] + ln1p * 1.4426950408889634);
  const double y = 0.5 * L;
  const float f = float(y);
  const double ay = y < 0 ? -y : y;
  if (ay < 0x1p-8) return float(0.5 * std::log2(m));
  const double eps = 1e-11 + ay * 1e-14;  // the series' 2.7·10^−12 in ½·L, libm's ulp, roundings
  uint32_t fb;
  std::memcpy(&fb, &f, 4);
  const uint32_t ub = fb + 1u, db = fb - 1u;  // |f| ≥ 2^−8: both neighbours are normal, same sign
  float fu, fd;
  std::memcpy(&fu, &ub, 4);
  std::memcpy(&fd, &db, 4);
  const double m1 = (double(f) + double(fu)) * 0.5, m2 = (double(f) + double(fd)) * 0.5;
  const double d1 = y > m1 ? y - m1 : m1 - y, d2 = y > m2 ? y - m2 : m2 - y;
  if (d1 <= eps || d2 <= eps) return float(0.5 * std::log2(m));
  return f;
}

// The quad's finite differences of the coordinates, in texels of the base level (u = w_b·s ...):
// ddx = lane1 − lane0, ddy = lane2 − lane0, or with yDown (llvmpipe's TL-origin quad, see
// SamplerView.h) ddx = lane3 − lane2, ddy = lane0 − lane2. The difference is taken on s, then
// scaled by the size, as llvmpipe's lp_build_rho does.
template <int D>
inline void quadDerivatives(const SamplerView& v, const float (&c)[3][4], float (&dx)[3], float (&dy)[3]) {
  const int o = v.yDown ? 2 : 0, ox = v.yDown ? 3 : 1, oy = v.yDown ? 0 : 2;
  const LevelView& b = v.level[v.baseLevel];
  const float size[3] = {float(b.w), float(b.h), float(b.d)};
  for (int k = 0; k < 3; ++k) dx[k] = dy[k] = 0.0f;
  for (int k = 0; k < D; ++k) {
    dx[k] = (c[k][ox] - c[k][o]) * size[k];
    dy[k] = (c[k][oy] - c[k][o]) * size[k];
  }
}

// λ before bias and clamps. Exact: log2 ρ = ½·log2(max(|Dx|², |Dy|²)) in double (the spec's ρ is
// the larger vector length; the square root commutes with max). Non-finite derivatives give a
// non-finite λ, which lambdaFinal turns finite.
template <int D>
inline float lambdaBaseExact(const SamplerView& v, const float (&c)[3][4]) {
  float dx[3], dy[3];
  quadDerivatives<D>(v, c, dx, dy);
  double sx = 0, sy = 0;
  for (int k = 0; k < D; ++k) {
    sx += double(dx[k]) * dx[k];
    sy += double(dy[k]) * dy[k];
  }
  const double m = sx > sy ? sx : sy;
  return halfLog2ToFloat(m);
}

// llvmpipe (lp_build_rho without rho_approx, lp_build_lod_selector): ρ² summed in float in the
// order u² + v² (+ w²), λ = fast_log2(ρ²)·½.
template <int D>
inline float lambdaBaseLlvmpipe(const SamplerView& v, const float (&c)[3][4]) {
  float dx[3], dy[3];
  quadDerivatives<D>(v, c, dx, dy);
  float sx = dx[0] * dx[0], sy = dy[0] * dy[0];
  for (int k = 1; k < D; ++k) {
    sx = sx + dx[k] * dx[k];
    sy = sy + dy[k] * dy[k];
  }
  const float m = sx > sy ? sx : sy;  // NaN → sy, still finite-handled below
  return fastLog2(m) * 0.5f;
}

// λ = clamp(λ_base + bias, minLod, maxLod) (SPEC_NOTES 3.1; the view already holds the profile's
// bias and clamps, see buildSamplerView). NaN becomes minLod-clamped 0 so the level arithmetic
// below only ever sees a finite value in [−1000, 1000].
inline float lambdaFinal(const SamplerView& v, float base) {
  float l = base + v.bias;
  if (!(l == l)) l = 0.0f;
  if (l < v.minLod) l = v.minLod;
  if (l > v.maxLod) l = v.maxLod;
  if (l < -1000.0f) l = -1000.0f;
  if (l > 1000.0f) l = 1000.0f;
  return l;
}

template <int D, bool Llvm>
inline float quadLambda(const SamplerView& v, const float (&c)[3][4]) {
  return lambdaFinal(v, Llvm ? lambdaBaseLlvmpipe<D>(v, c) : lambdaBaseExact<D>(v, c));
}

// The min/mag switch point c (SPEC_NOTES 3.1): λ ≤ c magnifies. The reference uses c = 0 always
// (SPEC_NOTES 0, 7.1).
constexpr float switchPoint(bool llvm, Filter minF, Filter magF) {
  if (llvm) return 0.0f;
  return (magF == Filter::Linear &&
          (minF == Filter::NearestMipmapNearest || minF == Filter::NearestMipmapLinear))
             ? 0.5f
             : 0.0f;
}

// *_MIPMAP_NEAREST: the level read (absolute level number).
// exact: base if λ ≤ ½, else base + ceil(λ + ½) − 1 (λ = 1.5 → base + 1), clamped to q.
// llvmpipe: base + roundeven(λ) (lp_build_iround; λ = 1.5 → base + 2), clamped to [base, q] —
// or, with `tiesUp` (no bias and no LOD clamp in effect, SamplerView::nearestTiesUp), base +
// floor(λ + ½): probed on Mesa 22.3.6, ρ² = 2, 8, 32 from geometry (λ = 0.5, 1.5, 2.5) read levels
// 1, 2, 3 with default parameters but 0, 2, 2 once MIN_LOD is 0.25 (its integer-log2 shortcut
// rounds ties up; both agree off the ties, since fast_log2 is exact where λ + ½ is an integer).
inline int nearestMipLevel(bool llvm, float lambda, int base, int q, bool tiesUp = false) {
  int d;
  if (llvm) {
    const float l = lambda < 0.0f ? 0.0f : lambda;
    d = base + int(tiesUp ? std::floor(l + 0.5f) : std::nearbyint(l));
  } else {
    d = lambda <= 0.5f ? base : base + int(std::ceil(lambda + 0.5f)) - 1;
  }
  if (d < base) d = base;
  if (d > q) d = q;
  return d;
}

// *_MIPMAP_LINEAR: levels d1, d2 and the weight of d2 (SPEC_NOTES 3.4). When base + λ ≥ q only q
// is read (d1 == d2). The same in both profiles; llvmpipe's AoS path quantises the weight later.
struct MipPair {
  int d1, d2;
  float frac;
};
inline MipPair linearMipLevels(float lambda, int base, int q) {
  if (lambda < 0.0f) lambda = 0.0f;
  const float fl = std::floor(lambda);
  MipPair p;
  p.frac = lambda - fl;
  const int d1 = base + int(fl);
  if (d1 >= q) return MipPair{q, q, 0.0f};
  p.d1 = d1;
  p.d2 = d1 + 1;
  return p;
}

// The 8-bit weight llvmpipe's AoS path blends two levels with: trunc(frac·256). Probed on Mesa
// 22.3.6 with black/white levels 0/1 and λ·256 = k + 0.7 from geometry: k = 50 → 50/255 and
// k = 100 → 100/255 (rounding would give 51, 101); the float path (GL_CLAMP) gave 51. Agrees
// with SPEC_NOTES 0's λ = 1.25 → 53/255, 1.75 → 180/255.
inline int aosMipWeight(float frac) {
  int w = int(frac * 256.0f);
  return w < 0 ? 0 : (w > 255 ? 255 : w);
}

}  // namespace gl_compat::sample
