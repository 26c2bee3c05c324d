// src/texture/SampleTable2D.cpp — the 2D sampler instances: 6 min x 2 mag filters x {REPEAT,
// CLAMP_TO_EDGE, per-axis} wraps x {exact, llvmpipe float, llvmpipe 8-bit}.
#include "texture/SampleTable.h"
#include "texture/SampleTableImpl.h"

namespace gl_compat::sample {

namespace {
template <Arith A>
constexpr std::array<std::array<SampleQuadFn, 12>, 3> wrapTables() {
  return {{filterTable<2, WrapClass::Repeat, A>(), filterTable<2, WrapClass::Edge, A>(),
           filterTable<2, WrapClass::Generic, A>()}};
}
constexpr std::array<std::array<std::array<SampleQuadFn, 12>, 3>, 3> kTable2D = {
    {wrapTables<Arith::Exact>(), wrapTables<Arith::LlvmFloat>(), wrapTables<Arith::LlvmAos>()}};
}  // namespace

SampleQuadFn sampleFn2D(Filter minF, Filter magF, WrapClass wc, Arith a) {
  return kTable2D[int(a)][int(wc)][filterIndex(minF, magF)];
}

void sampleQuadZero(const SamplerView&, const float (&)[3][4], float (&out)[4][4], SampleCounters&) {
  for (auto& ch : out)
    for (float& x : ch) x = 0.0f;
}

SampleQuadFn sampleFnDepth(int dims, bool llvm) {
  if (dims == 1) return llvm ? &sampleQuadDepth<1, true> : &sampleQuadDepth<1, false>;
  if (dims == 3) return llvm ? &sampleQuadDepth<3, true> : &sampleQuadDepth<3, false>;
  return llvm ? &sampleQuadDepth<2, true> : &sampleQuadDepth<2, false>;
}

}  // namespace gl_compat::sample
