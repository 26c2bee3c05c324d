// src/raster/FusedCoresLlvmpipe.cpp — the llvmpipe profile's fused textured cores (8-bit AoS
// sampler; raster/FusedCoresImpl.h). Split from the exact profile's to build in parallel.
#include "raster/FusedCoresImpl.h"

namespace gl_compat::fused {

namespace {
constexpr auto kTable = fusedTable<true>(std::make_index_sequence<kFusedKeys * 4>{});
}  // namespace

CoreFn fusedCoreLlvmpipe(int keyIndex, int filter, int wrap) { return kTable[size_t((keyIndex * 2 + filter) * 2 + wrap)]; }

}  // namespace gl_compat::fused
