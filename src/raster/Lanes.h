// src/raster/Lanes.h — the 2x2 quad as four SIMD lanes (Google Highway, static target:
// SSE2 and up on x86-64). Lane i is pixel (x + (i & 1), y + (i >> 1)). Thin named operations
// only; no intrinsics elsewhere. Multiply and add stay separate operations (no MulAdd): the
// build forbids implicit fused multiply-adds so every target rounds alike (DESIGN.md
// Numerics). Where the llvmpipe profile needs the reference's fused multiply-add, fmaExact
// says so explicitly and is correctly rounded on every target.
#pragma once
#include <hwy/highway.h>

#include <cmath>
#include <cstdint>
#if defined(__SSE4_1__)
#include <smmintrin.h>
#endif

namespace gl_compat::lanes {

namespace hn = hwy::HWY_NAMESPACE;
using DF = hn::FixedTag<float, 4>;
using DI = hn::FixedTag<int32_t, 4>;
using DU = hn::FixedTag<uint32_t, 4>;
using DU2 = hn::FixedTag<uint32_t, 2>;
using F4 = hn::Vec<DF>;
using I4 = hn::Vec<DI>;
using U4 = hn::Vec<DU>;

inline F4 splat(float v) { return hn::Set(DF(), v); }

// The quad's pixel coordinates (as floats) for lanes 0..3.
inline F4 laneX(int qx) {
  alignas(16) const float v[4] = {float(qx), float(qx + 1), float(qx), float(qx + 1)};
  return hn::Load(DF(), v);
}
inline F4 laneY(int qy) {
  alignas(16) const float v[4] = {float(qy), float(qy), float(qy + 1), float(qy + 1)};
  return hn::Load(DF(), v);
}

// Rows r0 (lanes 0, 1) and r1 (lanes 2, 3), e.g. y-down rows for the llvmpipe profile.
inline F4 laneRows(int r0, int r1) {
  alignas(16) const float v[4] = {float(r0), float(r0), float(r1), float(r1)};
  return hn::Load(DF(), v);
}

// a*b + c rounded once (IEEE fusedMultiplyAdd), lane by lane through std::fma. Built for a
// target without FMA this calls libm's correctly rounded fmaf; inlined into a function built
// for an FMA target (Rasterizer.cpp's *Fma cores) GCC turns the four calls into one
// vfmadd...ps. Both give the same bits.
inline F4 fmaExact(F4 a, F4 b, F4 c) {
  alignas(16) float x[4], y[4], z[4];
  hn::Store(a, DF(), x);
  hn::Store(b, DF(), y);
  hn::Store(c, DF(), z);
  for (int i = 0; i < 4; ++i) x[i] = std::fma(x[i], y[i], z[i]);
  return hn::Load(DF(), x);
}

// c + dx*x + dy*y, rounded after each operation.
inline F4 plane(float c, float dx, float dy, F4 x, F4 y) {
  return hn::Add(hn::Add(splat(c), hn::Mul(splat(dx), x)), hn::Mul(splat(dy), y));
}

inline F4 clamp01(F4 v) { return hn::Min(hn::Max(v, splat(0.0f)), splat(1.0f)); }  // NaN -> 0 on x86

// Round half to even (the FPU's default mode) to int32: cvtps2dq on x86.
inline U4 roundToU32(F4 v) { return hn::BitCast(DU(), hn::NearestInt(v)); }

// Four RGBA colours, channel-major (r, g, b, a: lane i is pixel i), to four RGBA8 words (byte c
// of word i = channel c of pixel i, little-endian): round half to even of clamp01(v) * 255, NaN
// -> 0 (SPEC_NOTES 0). On SSE4 the clamp is folded into the conversion: min(255, v * 255) keeps
// NaN (minps returns its second operand when unordered), cvtps2dq turns NaN and anything
// negative into a negative integer, and the unsigned-saturating packs make those 0 and cap at
// 255 — the same bits as clamping first, in a third of the operations.
inline U4 packUnorm8(F4 r, F4 g, F4 b, F4 a) {
  const F4 k255 = splat(255.0f);
#if defined(__SSE4_1__) && HWY_TARGET != HWY_EMU128 && HWY_TARGET != HWY_SCALAR
  auto cvt = [&](F4 v) { return _mm_cvtps_epi32(_mm_min_ps(k255.raw, _mm_mul_ps(v.raw, k255.raw))); };
  const __m128i rg = _mm_packus_epi32(cvt(r), cvt(g));  // r0..r3 g0..g3 as u16
  const __m128i ba = _mm_packus_epi32(cvt(b), cvt(a));
  const __m128i planar = _mm_packus_epi16(rg, ba);        // r0..r3 g0..g3 b0..b3 a0..a3 as u8
  const __m128i interleave = _mm_setr_epi8(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15);
  return U4{_mm_shuffle_epi8(planar, interleave)};
#else
  U4 px = roundToU32(hn::Mul(clamp01(r), k255));
  px = hn::Or(px, hn::ShiftLeft<8>(roundToU32(hn::Mul(clamp01(g), k255))));
  px = hn::Or(px, hn::ShiftLeft<16>(roundToU32(hn::Mul(clamp01(b), k255))));
  return hn::Or(px, hn::ShiftLeft<24>(roundToU32(hn::Mul(clamp01(a), k255))));
#endif
}

// Four 32-bit values at row0[0..1] and row1[0..1] (the buffers are padded so both pairs can
// be read even at the right and top borders).
inline U4 loadQuad(const uint32_t* row0, const uint32_t* row1) {
  return hn::Combine(DU(), hn::LoadU(DU2(), row1), hn::LoadU(DU2(), row0));
}

// Lane i of the mask as bit i.
template <class D, class M>
inline unsigned maskBits(D d, M m) {
  uint8_t bits[8] = {};
  hn::StoreMaskBits(d, m, bits);
  return bits[0] & 0xFu;
}

}  // namespace gl_compat::lanes
