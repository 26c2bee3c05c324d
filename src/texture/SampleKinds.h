// src/texture/SampleKinds.h — the compile-time classes a sampler instance is specialised on
// besides dims and filters (SampleQuad.h): the wrap class and the arithmetic. Kept apart from
// the SIMD headers so code built without the library's target flags (tests) can name them.
#pragma once
#include <cstdint>

namespace gl_compat::sample {

// Which wrap functions an instance is built with: all axes REPEAT, all CLAMP_TO_EDGE, or each
// axis's mode read from the view once per axis and quad (the only class with border texels).
enum class WrapClass : uint8_t { Repeat, Edge, Generic };

// Exact: float filtering, exact λ. LlvmFloat: llvmpipe's λ and rules with its float (SoA)
// filter. LlvmAos: llvmpipe's λ and rules with its 8-bit filter.
enum class Arith : uint8_t { Exact, LlvmFloat, LlvmAos };

}  // namespace gl_compat::sample
