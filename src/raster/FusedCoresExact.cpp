// src/raster/FusedCoresExact.cpp — the exact profile's fused textured cores (float
// sampler; raster/FusedCoresImpl.h). Split from the llvmpipe profile's to build in parallel.
#include "raster/FusedCoresImpl.h"

namespace gl_compat::fused {

namespace {
constexpr auto kTable = fusedTable<false>(std::make_index_sequence<kFusedKeys * 4>{});
}  // namespace

CoreFn fusedCoreExact(int keyIndex, int filter, int wrap) { return kTable[size_t((keyIndex * 2 + filter) * 2 + wrap)]; }

}  // namespace gl_compat::fused
