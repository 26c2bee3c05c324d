// src/texture/SampleCube.h — cube map lookups (GL 1.5 §3.8.6): the face a direction selects,
// its face coordinates, and the per-pixel level of detail, in the two profiles. The sampler
// built on them is SampleCube.cpp; the unit tests check this file against the spec's table.
//
// Measured on Mesa 22.3.6 llvmpipe (the probes of /work/briefs/cube_findings.md, bit-exact over
// tens of thousands of samples), and followed in both profiles unless said otherwise:
// - the face is chosen per pixel (two pixels of one quad may read different faces);
// - ties go z > y > x (the spec leaves them open): (1,1,0) → +Y, (1,0,1) → +Z, (1,1,1) → +Z;
// - the sign bit of the major axis decides the sign of the face (−0 selects the negative face);
// - face coordinates are s = sc·k + ½ with k = ½ / |ma| (one divide, separate mul and add);
// - with a mip filter λ is per pixel: the quad's finite differences of the direction, carried
//   through each pixel's own face by the quotient rule, scaled by the base face size.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>

#include "texture/SampleLod.h"
#include "texture/SamplerView.h"

namespace gl_compat::sample {

inline bool signBit(float x) {
  uint32_t b;
  std::memcpy(&b, &x, 4);
  return (b >> 31) != 0;
}

// One pixel's face, (sc, tc, ma) of Table 3.19 (GL 1.5 §3.8.6) and which of x, y, z is major.
struct CubeFace {
  int face;   // 0 +X, 1 −X, 2 +Y, 3 −Y, 4 +Z, 5 −Z (TEXTURE_CUBE_MAP_POSITIVE_X + face)
  int axis;   // 0 x, 1 y, 2 z
  float sc, tc, ma;
};

// Face selection with the reference's comparisons, NaN included: "x > y" and "z ≥ max(x, y)"
// hold when an operand is NaN, and max(|x|, NaN) is NaN (x86 maxps returns its second operand).
inline CubeFace selectCubeFace(float x, float y, float z) {
  const float ax = std::fabs(x), ay = std::fabs(y), az = std::fabs(z);
  const bool xgy = !(ax <= ay);
  const float mxy = ax > ay ? ax : ay;
  const bool zsel = !(az < mxy);
  CubeFace f;
  if (zsel) {
    f = CubeFace{4, 2, signBit(z) ? -x : x, -y, z};
  } else if (xgy) {
    f = CubeFace{0, 0, signBit(x) ? z : -z, -y, x};
  } else {
    f = CubeFace{2, 1, x, signBit(y) ? -z : z, y};
  }
  f.face += signBit(f.ma) ? 1 : 0;
  return f;
}

// The face coordinates (s, t) in [0, 1]: sc·k + ½, tc·k + ½ with k = ½ / |ma|. With `guardZero`
// a zero (or NaN-free non-positive) |ma| gives k = 0, the face centre; the reference guards only
// when no λ is computed (its λ path forms 1/ma unguarded: (0, 0, 0) then samples NaN).
inline void cubeFaceCoords(const CubeFace& f, bool guardZero, float* s, float* t) {
  const float am = std::fabs(f.ma);
  const float k = (!guardZero || !(am <= 0.0f)) ? 0.5f / am : 0.0f;
  *s = f.sc * k + 0.5f;
  *t = f.tc * k + 0.5f;
}

// d(face s, t) for one pixel from the quad's differences of the direction (quotient rule on
// sc / (2|ma|)): dsc, dtc carry the face's sign flips of sc, tc; dma is the raw major component's.
// The reference forms ih = ½ · (1 / ma) with the signed ma; the sign cancels in ρ².
struct FaceDeriv {
  float ds, dt;
};
inline FaceDeriv faceDerivative(const CubeFace& f, const float (&d)[3]) {
  float dsc, dtc;
  const float dma = d[f.axis];
  switch (f.face) {
    case 0: dsc = -d[2], dtc = -d[1]; break;
    case 1: dsc = d[2], dtc = -d[1]; break;
    case 2: dsc = d[0], dtc = d[2]; break;
    case 3: dsc = d[0], dtc = -d[2]; break;
    case 4: dsc = d[0], dtc = -d[1]; break;
    default: dsc = -d[0], dtc = -d[1]; break;
  }
  const float ima = 1.0f / f.ma;
  const float ih = 0.5f * ima;
  const float dm = dma * ima;
  return FaceDeriv{(dsc - dm * f.sc) * ih, (dtc - dm * f.tc) * ih};
}

// λ of one pixel before bias and clamps, from its face derivatives along x and y, n = the base
// face size. llvmpipe: ρ² = max(a² + b², c² + d²) in float (non-finite → 0), ½·fast_log2(ρ²).
// Exact: the larger vector length and a true log2, as the 2D exact profile (SampleLod.h).
template <bool Llvm>
inline float cubeLambdaBase(FaceDeriv dx, FaceDeriv dy, float n) {
  if constexpr (Llvm) {
    const float a = n * dx.ds, b = n * dx.dt, c = n * dy.ds, d = n * dy.dt;
    const float rx = a * a + b * b, ry = c * c + d * d;
    float m = rx > ry ? rx : ry;
    if (!std::isfinite(m)) m = 0.0f;
    return 0.5f * fastLog2(m);
  } else {
    const double a = double(n) * dx.ds, b = double(n) * dx.dt, c = double(n) * dy.ds, d = double(n) * dy.dt;
    const double rx = a * a + b * b, ry = c * c + d * d;
    return float(0.5 * std::log2(rx > ry ? rx : ry));
  }
}

}  // namespace gl_compat::sample
