// src/raster/Lanes8.h — a 4x2 pixel block as eight AVX2 lanes, for the fused textured cores
// (raster/FusedBlock.h): lane i is pixel (x + (i & 3), y + (i >> 2)), so each row of the block
// is one 128-bit half and loads/stores go straight to the buffers. Thin named operations only,
// each the 8-lane form of the raster/Lanes.h or texture/SampleSimd.h operation of the same
// name, with the same instruction (same operand order for min/max, whose NaN result is their
// second operand): lane by lane the same IEEE / integer results, so the fused cores give the
// 4-lane pipeline's bits. Every function is built for AVX2+FMA and always inlined: only call
// them from functions built for that target (chosen at run time, FusedCores.cpp).
#pragma once
#include <immintrin.h>

#include <cstdint>

#define GL_COMPAT_AVX2_INLINE __attribute__((target("avx2,fma"), always_inline)) inline
// For lambdas inside such functions (a lambda does not inherit its enclosing function's target).
#define GL_COMPAT_AVX2_LAMBDA __attribute__((target("avx2,fma"), always_inline))

namespace gl_compat::lanes8 {

struct F8 {
  __m256 v;
};
struct I8 {
  __m256i v;
};

GL_COMPAT_AVX2_INLINE F8 splat(float x) { return {_mm256_set1_ps(x)}; }
GL_COMPAT_AVX2_INLINE I8 isplat(int x) { return {_mm256_set1_epi32(x)}; }
// Rows r0 (lanes 0..3) and r1 (lanes 4..7) as floats.
GL_COMPAT_AVX2_INLINE F8 rows(int r0, int r1) {
  return {_mm256_setr_ps(float(r0), float(r0), float(r0), float(r0), float(r1), float(r1), float(r1), float(r1))};
}
// Columns x .. x + 3 on both rows, each float(x + k) as Lanes.h laneX computes it.
GL_COMPAT_AVX2_INLINE F8 columns(int x) {
  return {_mm256_cvtepi32_ps(_mm256_add_epi32(_mm256_set1_epi32(x), _mm256_setr_epi32(0, 1, 2, 3, 0, 1, 2, 3)))};
}

GL_COMPAT_AVX2_INLINE F8 add(F8 a, F8 b) { return {_mm256_add_ps(a.v, b.v)}; }
GL_COMPAT_AVX2_INLINE F8 sub(F8 a, F8 b) { return {_mm256_sub_ps(a.v, b.v)}; }
GL_COMPAT_AVX2_INLINE F8 mul(F8 a, F8 b) { return {_mm256_mul_ps(a.v, b.v)}; }
GL_COMPAT_AVX2_INLINE F8 div(F8 a, F8 b) { return {_mm256_div_ps(a.v, b.v)}; }
GL_COMPAT_AVX2_INLINE F8 min(F8 a, F8 b) { return {_mm256_min_ps(a.v, b.v)}; }  // NaN -> b
GL_COMPAT_AVX2_INLINE F8 max(F8 a, F8 b) { return {_mm256_max_ps(a.v, b.v)}; }  // NaN -> b
GL_COMPAT_AVX2_INLINE F8 floor(F8 a) { return {_mm256_round_ps(a.v, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)}; }
// a*b + c rounded once (Lanes.h fmaExact).
GL_COMPAT_AVX2_INLINE F8 fmaExact(F8 a, F8 b, F8 c) { return {_mm256_fmadd_ps(a.v, b.v, c.v)}; }
// x / 255, correctly rounded, for every float x in [+0, 255] without a divide: q = x·fl(1/255),
// then one correction q + fl(1/255)·(x − q·255) with the residual exact in a fused multiply-add.
// Bit-identical to the IEEE quotient on that whole domain (FusedPathTest checks every one of its
// 1.1·10⁹ floats); the exact profile's filtered 0..255 values never leave it (SampleQuad.h finish).
GL_COMPAT_AVX2_INLINE F8 div255(F8 x) {
  const __m256 r = _mm256_set1_ps(1.0f / 255.0f);
  const __m256 q = _mm256_mul_ps(x.v, r);
  return {_mm256_fmadd_ps(_mm256_fnmadd_ps(q, _mm256_set1_ps(255.0f), x.v), r, q)};
}
// Lanes.h clamp01: max(v, 0) then min(., 1), NaN -> 0.
GL_COMPAT_AVX2_INLINE F8 clamp01(F8 v) { return min(max(v, splat(0.0f)), splat(1.0f)); }
// Round half to even (cvtps2dq), Lanes.h roundToU32 / NearestInt.
GL_COMPAT_AVX2_INLINE I8 nearestInt(F8 v) { return {_mm256_cvtps_epi32(v.v)}; }
GL_COMPAT_AVX2_INLINE F8 toFloat(I8 v) { return {_mm256_cvtepi32_ps(v.v)}; }
GL_COMPAT_AVX2_INLINE I8 bitsOf(F8 v) { return {_mm256_castps_si256(v.v)}; }

GL_COMPAT_AVX2_INLINE I8 add(I8 a, I8 b) { return {_mm256_add_epi32(a.v, b.v)}; }
GL_COMPAT_AVX2_INLINE I8 sub(I8 a, I8 b) { return {_mm256_sub_epi32(a.v, b.v)}; }
GL_COMPAT_AVX2_INLINE I8 mulLo(I8 a, I8 b) { return {_mm256_mullo_epi32(a.v, b.v)}; }
GL_COMPAT_AVX2_INLINE I8 band(I8 a, I8 b) { return {_mm256_and_si256(a.v, b.v)}; }
GL_COMPAT_AVX2_INLINE I8 bor(I8 a, I8 b) { return {_mm256_or_si256(a.v, b.v)}; }
GL_COMPAT_AVX2_INLINE I8 andNot(I8 m, I8 a) { return {_mm256_andnot_si256(m.v, a.v)}; }  // ~m & a
GL_COMPAT_AVX2_INLINE I8 min(I8 a, I8 b) { return {_mm256_min_epi32(a.v, b.v)}; }
GL_COMPAT_AVX2_INLINE I8 max(I8 a, I8 b) { return {_mm256_max_epi32(a.v, b.v)}; }
GL_COMPAT_AVX2_INLINE I8 eq(I8 a, I8 b) { return {_mm256_cmpeq_epi32(a.v, b.v)}; }
GL_COMPAT_AVX2_INLINE I8 gt(I8 a, I8 b) { return {_mm256_cmpgt_epi32(a.v, b.v)}; }
template <int N>
GL_COMPAT_AVX2_INLINE I8 shiftRightArith(I8 a) { return {_mm256_srai_epi32(a.v, N)}; }
template <int N>
GL_COMPAT_AVX2_INLINE I8 shiftRightLogical(I8 a) { return {_mm256_srli_epi32(a.v, N)}; }

// Byte C of each lane moved to the lane's low byte, the other bytes zero (one PSHUFB).
template <int C>
GL_COMPAT_AVX2_INLINE I8 byteToLane(I8 v) {
  constexpr char Z = char(0x80);  // PSHUFB: an index with the top bit set gives 0
  const __m256i sel = _mm256_setr_epi8(C, Z, Z, Z, 4 + C, Z, Z, Z, 8 + C, Z, Z, Z, 12 + C, Z, Z, Z, C, Z, Z, Z, 4 + C, Z,
                                       Z, Z, 8 + C, Z, Z, Z, 12 + C, Z, Z, Z);
  return {_mm256_shuffle_epi8(v.v, sel)};
}

// Lane i of a comparison mask as bit i.
GL_COMPAT_AVX2_INLINE unsigned maskBits(I8 m) { return unsigned(_mm256_movemask_ps(_mm256_castsi256_ps(m.v))); }

// base[idx[i]] as 32-bit words (idx in words; every index must be inside the array).
GL_COMPAT_AVX2_INLINE I8 gather(const uint8_t* base, I8 idx) {
  return {_mm256_i32gather_epi32(reinterpret_cast<const int*>(base), idx.v, 4)};
}

// The word pairs base[idx[i]], base[idx[i] + 1] (the horizontal pair of a bilinear footprint):
// eight 64-bit loads instead of sixteen 32-bit ones, split into the left and the right words.
// Every idx[i] + 1 must be inside the array.
GL_COMPAT_AVX2_INLINE void gatherPairs(const uint8_t* base, I8 idx, I8& left, I8& right) {
  const long long* b = reinterpret_cast<const long long*>(base);
  const __m256i g0 = _mm256_i32gather_epi64(b, _mm256_castsi256_si128(idx.v), 4);       // l0 r0 .. l3 r3
  const __m256i g1 = _mm256_i32gather_epi64(b, _mm256_extracti128_si256(idx.v, 1), 4);  // l4 r4 .. l7 r7
  const __m256i perm = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
  const __m256i p0 = _mm256_permutevar8x32_epi32(g0, perm), p1 = _mm256_permutevar8x32_epi32(g1, perm);
  left.v = _mm256_permute2x128_si256(p0, p1, 0x20);
  right.v = _mm256_permute2x128_si256(p0, p1, 0x31);
}

// Four words at row0[0..3] (lanes 0..3) and row1[0..3] (lanes 4..7).
GL_COMPAT_AVX2_INLINE I8 loadRows(const uint32_t* row0, const uint32_t* row1) {
  return {_mm256_setr_m128i(_mm_loadu_si128(reinterpret_cast<const __m128i*>(row0)),
                            _mm_loadu_si128(reinterpret_cast<const __m128i*>(row1)))};
}
// Stores the lanes of `live` (bit i = lane i): whole rows as one store, partial ones masked,
// so nothing outside the live pixels is written (TileBinner.h: other tiles' pixels).
GL_COMPAT_AVX2_INLINE void storeRows(uint32_t* row0, uint32_t* row1, I8 v, unsigned live) {
  const __m128i lo = _mm256_castsi256_si128(v.v), hi = _mm256_extracti128_si256(v.v, 1);
  auto rowMask = [](unsigned m) GL_COMPAT_AVX2_LAMBDA {
    return _mm_setr_epi32(m & 1 ? -1 : 0, m & 2 ? -1 : 0, m & 4 ? -1 : 0, m & 8 ? -1 : 0);
  };
  if ((live & 0xF) == 0xF) _mm_storeu_si128(reinterpret_cast<__m128i*>(row0), lo);
  else if (live & 0xF) _mm_maskstore_epi32(reinterpret_cast<int*>(row0), rowMask(live & 0xF), lo);
  if ((live >> 4) == 0xF) _mm_storeu_si128(reinterpret_cast<__m128i*>(row1), hi);
  else if (live >> 4) _mm_maskstore_epi32(reinterpret_cast<int*>(row1), rowMask(live >> 4), hi);
}

// Four channels of whole numbers in [0, 255] (as floats) to RGBA words: cvtps2dq (round half
// to even), unsigned-saturating packs, then bytes interleaved (the tail of packUnorm8).
GL_COMPAT_AVX2_INLINE I8 packRounded(F8 r, F8 g, F8 b, F8 a) {
  const __m256i rg = _mm256_packus_epi32(_mm256_cvtps_epi32(r.v), _mm256_cvtps_epi32(g.v));
  const __m256i ba = _mm256_packus_epi32(_mm256_cvtps_epi32(b.v), _mm256_cvtps_epi32(a.v));
  const __m256i planar = _mm256_packus_epi16(rg, ba);
  const __m256i interleave = _mm256_setr_epi8(0, 4, 8, 12, 1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 0, 4, 8, 12,
                                              1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15);
  return {_mm256_shuffle_epi8(planar, interleave)};
}

// Lanes.h packUnorm8 on eight lanes (the SSE4 sequence per 128-bit half: min(255, v·255) keeps
// NaN, cvtps2dq, unsigned-saturating packs, then bytes interleaved to RGBA words).
GL_COMPAT_AVX2_INLINE I8 packUnorm8(F8 r, F8 g, F8 b, F8 a) {
  const __m256 k255 = _mm256_set1_ps(255.0f);
  auto scale = [&](F8 v) GL_COMPAT_AVX2_LAMBDA { return F8{_mm256_min_ps(k255, _mm256_mul_ps(v.v, k255))}; };
  return packRounded(scale(r), scale(g), scale(b), scale(a));
}

// Whether every lane is in [kNearOneLo, kNearOneHi] (NaN is not). The fused AoS environment
// keeps every texel byte under a colour in that range — unorm8(b)·v·255 is within 255·2.4·10⁻⁷
// of b, far from a rounding boundary — and a previous colour there packs to 255 (FusedPathTest
// checks every byte with every float of the range): the colour acts as white (FusedBlock.h).
constexpr float kNearOneLo = 0x1.fffff8p-1f, kNearOneHi = 0x1.000004p+0f;  // 1 − 4 ulp, 1 + 2 ulp
GL_COMPAT_AVX2_INLINE bool allNearOne(F8 v) {
  const __m256 in = _mm256_and_ps(_mm256_cmp_ps(v.v, _mm256_set1_ps(kNearOneLo), _CMP_GE_OQ),
                                  _mm256_cmp_ps(v.v, _mm256_set1_ps(kNearOneHi), _CMP_LE_OQ));
  return _mm256_movemask_ps(in) == 0xFF;
}

// Half h (0: lanes 0..3, 1: lanes 4..7) and back.
GL_COMPAT_AVX2_INLINE __m128i half0(I8 v) { return _mm256_castsi256_si128(v.v); }
GL_COMPAT_AVX2_INLINE __m128i half1(I8 v) { return _mm256_extracti128_si256(v.v, 1); }
GL_COMPAT_AVX2_INLINE I8 combine(__m128i lo, __m128i hi) { return {_mm256_setr_m128i(lo, hi)}; }

// Lanes selected by `m` from a, the others from b.
GL_COMPAT_AVX2_INLINE I8 select(I8 m, I8 a, I8 b) { return {_mm256_blendv_epi8(b.v, a.v, m.v)}; }
GL_COMPAT_AVX2_INLINE F8 select(I8 m, F8 a, F8 b) { return {_mm256_blendv_ps(b.v, a.v, _mm256_castsi256_ps(m.v))}; }
// A lane mask from bits (bit i set: lane i all ones).
GL_COMPAT_AVX2_INLINE I8 laneMask(unsigned bits) {
  const __m256i bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  return {_mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(int(bits)), bit), bit)};
}

}  // namespace gl_compat::lanes8
