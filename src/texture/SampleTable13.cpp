// src/texture/SampleTable13.cpp — the 1D and 3D sampler instances: 6 min x 2 mag filters, each
// axis's wrap read from the view, x {exact, llvmpipe float, llvmpipe 8-bit}.
#include "texture/SampleTable.h"
#include "texture/SampleTableImpl.h"

namespace gl_compat::sample {

namespace {
template <int D>
constexpr std::array<std::array<SampleQuadFn, 12>, 3> arithTables() {
  return {{filterTable<D, WrapClass::Generic, Arith::Exact>(), filterTable<D, WrapClass::Generic, Arith::LlvmFloat>(),
           filterTable<D, WrapClass::Generic, Arith::LlvmAos>()}};
}
constexpr auto kTable1D = arithTables<1>();
constexpr auto kTable3D = arithTables<3>();
}  // namespace

SampleQuadFn sampleFn1D3D(int dims, Filter minF, Filter magF, Arith a) {
  return (dims == 3 ? kTable3D : kTable1D)[int(a)][filterIndex(minF, magF)];
}

}  // namespace gl_compat::sample
