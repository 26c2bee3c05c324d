// src/raster/SimdLevel.cpp — the CPU's instruction-set level and the GL_COMPAT_SIMD cap
// (SimdLevel.h).
#include "raster/SimdLevel.h"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace gl_compat {

namespace {

SimdLevel cpuLevel() {
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  if (!__builtin_cpu_supports("fma")) return SimdLevel::Sse4;
  return __builtin_cpu_supports("avx2") ? SimdLevel::Avx2 : SimdLevel::Fma;
#else
  return SimdLevel::Sse4;
#endif
}

SimdLevel envCap() {
  const char* e = std::getenv("GL_COMPAT_SIMD");
  if (!e || !*e) return SimdLevel::Avx2;
  for (SimdLevel l : {SimdLevel::Sse4, SimdLevel::Fma, SimdLevel::Avx2})
    if (std::strcmp(e, simdLevelName(l)) == 0) return l;
  std::fprintf(stderr, "gl_compat: GL_COMPAT_SIMD=%s is not sse4, fma or avx2; ignored\n", e);
  return SimdLevel::Avx2;
}

// -1: not read yet. Relaxed is enough: the value only selects among bit-identical code.
std::atomic<int> gCap{-1};

}  // namespace

const char* simdLevelName(SimdLevel l) {
  switch (l) {
    case SimdLevel::Sse4: return "sse4";
    case SimdLevel::Fma: return "fma";
    case SimdLevel::Avx2: return "avx2";
  }
  return "?";
}

SimdLevel simdLevel() {
  static const SimdLevel cpu = cpuLevel();
  int cap = gCap.load(std::memory_order_relaxed);
  if (cap < 0) {
    int expected = -1;
    gCap.compare_exchange_strong(expected, int(envCap()), std::memory_order_relaxed);
    cap = gCap.load(std::memory_order_relaxed);
  }
  return int(cpu) < cap ? cpu : SimdLevel(cap);
}

SimdLevel setSimdCap(SimdLevel cap) {
  (void)simdLevel();  // the environment's cap is read first, so the previous value is real
  return SimdLevel(gCap.exchange(int(cap), std::memory_order_relaxed));
}

}  // namespace gl_compat
