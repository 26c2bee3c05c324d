// src/raster/SimdLevel.h — which instruction-set level the hand-picked code paths may use. The
// library's floor is x86-64-v2 (SSE4.2, Highway's static SSE4 target); above it three kinds of
// instance are compiled with target attributes: raster cores with FMA (Rasterizer.cpp), the 2D
// sampler tables for AVX2 (SampleTable2DAvx2.cpp) and the fused AVX2+FMA cores (FusedCores.cpp).
// Each is bit-identical to the floor's code (DESIGN.md Numerics: -ffp-contract=off, fmaExact
// correctly rounded everywhere), and GL_COMPAT_SIMD lets that be checked: the level is the CPU's
// best, capped by GL_COMPAT_SIMD=sse4|fma|avx2 (issue 5: "a test renders the stress and bench
// scenes with each SIMD target forced in turn").
#pragma once

namespace gl_compat {

enum class SimdLevel : int {
  Sse4 = 0,  // the x86-64-v2 floor: Highway SSE4 only
  Fma = 1,   // + FMA3 raster cores
  Avx2 = 2,  // + AVX2 sampler tables and fused AVX2+FMA cores (needs FMA too)
};

// The CPU's best level (Sse4 off x86-64), capped by GL_COMPAT_SIMD read at the first call, or
// by the last setSimdCap. Draws choose their code at validation, so a context created after a
// change uses the new level.
SimdLevel simdLevel();
inline bool simdAllows(SimdLevel l) { return int(simdLevel()) >= int(l); }

// Caps the level for the rest of the process (tests); returns the previous cap.
SimdLevel setSimdCap(SimdLevel cap);

// The name GL_COMPAT_SIMD takes for a level: "sse4", "fma", "avx2".
const char* simdLevelName(SimdLevel l);

}  // namespace gl_compat
