// src/raster/Numeric.h — the rounding rules the pixels depend on (SPEC_NOTES 0 and 7.8).
#pragma once
#include <cmath>
#include <cstdint>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace gl_compat {

// Round half to even, as cvtss2si does in the default rounding mode (and as llvmpipe's
// conversions do). Valid for |v| < 2^31.
inline int32_t roundEven(float v) {
#if defined(__SSE2__)
  return _mm_cvtss_si32(_mm_set_ss(v));
#else
  return int32_t(std::nearbyint(v));
#endif
}

// float colour -> unorm8: clamp to [0,1], then round-half-even of the single-precision
// product v * 255 (SPEC_NOTES 0: exact on every probed value in llvmpipe and softpipe).
// NaN clamps to 0.
inline uint8_t toUnorm8(float v) {
  v = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
  return uint8_t(roundEven(v * 255.0f));
}

}  // namespace gl_compat
