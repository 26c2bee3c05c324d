// src/texture/SampleTable2DAvx2.cpp — the SIMD 2D sampler instances (REPEAT / CLAMP_TO_EDGE, all
// filters and arithmetics) built a second time for CPUs with AVX2. The code is the same Highway
// SSE4 code (SampleSimd*.h), flattened into a function compiled for AVX2: the compiler emits the
// VEX three-operand forms (no register copies) and may schedule wider, but every operation is the
// same IEEE / integer operation, and -ffp-contract=off still forbids fusing (DESIGN.md
// Numerics), so the bits are those of the SSE4 instances (SamplerTest compares all three).
#include "texture/SampleTable.h"
#include "texture/SampleTableImpl.h"

namespace gl_compat::sample {

namespace {

template <int D, Filter MinF, Filter MagF, WrapClass WC, Arith A>
__attribute__((target("avx2"), flatten)) void sampleQuadAvx2(const SamplerView& v, const float (&c)[3][4],
                                                             float (&out)[4][4], SampleCounters& k) {
  sampleQuad<D, MinF, MagF, WC, A>(v, c, out, k);
}

template <WrapClass WC, Arith A, size_t... I>
constexpr std::array<SampleQuadFn, 12> avx2Table(std::index_sequence<I...>) {
  return {{&sampleQuadAvx2<2, Filter(I / 2), (I % 2) ? Filter::Linear : Filter::Nearest, WC, A>...}};
}

template <Arith A>
constexpr std::array<std::array<SampleQuadFn, 12>, 2> wrapTables() {
  return {{avx2Table<WrapClass::Repeat, A>(std::make_index_sequence<12>()),
           avx2Table<WrapClass::Edge, A>(std::make_index_sequence<12>())}};
}

constexpr std::array<std::array<std::array<SampleQuadFn, 12>, 2>, 3> kTable2DAvx2 = {
    {wrapTables<Arith::Exact>(), wrapTables<Arith::LlvmFloat>(), wrapTables<Arith::LlvmAos>()}};

}  // namespace

bool cpuHasAvx2() {
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return has;
}

SampleQuadFn sampleFn2DAvx2(Filter minF, Filter magF, WrapClass wc, Arith a) {
  if (wc == WrapClass::Generic) return nullptr;
  return kTable2DAvx2[int(a)][wc == WrapClass::Repeat ? 0 : 1][filterIndex(minF, magF)];
}

}  // namespace gl_compat::sample
