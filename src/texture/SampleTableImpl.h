// src/texture/SampleTableImpl.h — builds a constexpr table of sampleQuad instances over the six
// min filters x two mag filters for fixed dims / wrap class / arithmetic (used by
// SampleTable*.cpp only).
#pragma once
#include <array>
#include <utility>

#include "texture/SampleQuad.h"
#include "texture/SampleTable.h"

namespace gl_compat::sample {

template <int D, WrapClass WC, Arith A, size_t... I>
constexpr std::array<SampleQuadFn, 12> filterTable(std::index_sequence<I...>) {
  return {{&sampleQuad<D, Filter(I / 2), (I % 2) ? Filter::Linear : Filter::Nearest, WC, A>...}};
}

template <int D, WrapClass WC, Arith A>
constexpr std::array<SampleQuadFn, 12> filterTable() {
  return filterTable<D, WC, A>(std::make_index_sequence<12>());
}

constexpr int filterIndex(Filter minF, Filter magF) {
  return int(minF) * 2 + (magF == Filter::Linear ? 1 : 0);
}

}  // namespace gl_compat::sample
