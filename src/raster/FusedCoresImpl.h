// src/raster/FusedCoresImpl.h — the table of fused core instances of one profile (keys ×
// filters × wraps), built for AVX2+FMA with everything inlined (flatten: the Lanes8 operations
// become single instructions, lanes::fmaExact in the fallback quads becomes vfmadd, as
// Rasterizer.cpp's *Fma cores). Included by FusedCoresLlvmpipe.cpp and FusedCoresExact.cpp only.
#pragma once
#include <array>
#include <utility>

#include "raster/FusedBlock.h"
#include "raster/FusedCores.h"

namespace gl_compat::fused {

template <RasterKey K, class Samp>
__attribute__((target("avx2,fma"), flatten)) void coreFused(const Setup& s, Framebuffer& fb, const RasterKey&,
                                                            LocalStats& st) {
  fusedRasterCore<fragment::StaticKey<K>, Samp>(fragment::StaticKey<K>{}, s, fb, st);
}

template <bool Llvm, Filter F, WrapClass WC>
using SamplerFor = std::conditional_t<Llvm, AosSampler<F, WC>, ExactSampler<F, WC>>;

constexpr Filter kFusedFilters[2] = {Filter::Linear, Filter::LinearMipmapLinear};
constexpr WrapClass kFusedWraps[2] = {WrapClass::Repeat, WrapClass::Edge};

// Entry (keyIndex·2 + filter)·2 + wrap.
template <bool Llvm, size_t... I>
constexpr std::array<CoreFn, sizeof...(I)> fusedTable(std::index_sequence<I...>) {
  return {&coreFused<fusedKey(Llvm, int(I / 4)), SamplerFor<Llvm, kFusedFilters[(I / 2) % 2], kFusedWraps[I % 2]>>...};
}

}  // namespace gl_compat::fused
