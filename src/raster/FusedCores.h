// src/raster/FusedCores.h — which fused textured core (raster/FusedBlock.h) serves a draw, if
// any: chosen per triangle from the key and unit 0's validated sampler and environment, like the
// key-specialised cores (Rasterizer.cpp selectCore), only on CPUs with AVX2 and FMA.
#pragma once
#include "raster/PipelineKey.h"
#include "raster/Setup.h"
#include "raster/TextureUniforms.h"

namespace gl_compat::fused {

// The keys with a fused core: texture unit 0 alone, all colour bits, 24-bit depth off / LESS /
// LEQUAL with writes, smooth or flat, perspective or affine. Index d·4 + (flat ? 2 : 0) +
// (perspective ? 1 : 0), d = 0 off, 1 LESS, 2 LEQUAL (Rasterizer.cpp specialisedIndex's order).
constexpr RasterKey fusedKey(bool llvmpipe, int i) {
  RasterKey k{};
  const int d = i / 4;
  k.texUnits = 1;
  k.depthFunc = d == 0 ? DepthFunc::Off : d == 1 ? DepthFunc::Less : DepthFunc::LEqual;
  k.depthWrite = d != 0;
  k.smooth = (i & 2) == 0;
  k.perspective = (i & 1) != 0;
  k.llvmpipeNumerics = llvmpipe;
  return k;
}
constexpr int kFusedKeys = 12;

// filter: 0 LINEAR, 1 LINEAR_MIPMAP_LINEAR (magnification LINEAR); wrap: 0 REPEAT, 1
// CLAMP_TO_EDGE. FusedCoresLlvmpipe.cpp / FusedCoresExact.cpp.
CoreFn fusedCoreLlvmpipe(int keyIndex, int filter, int wrap);
CoreFn fusedCoreExact(int keyIndex, int filter, int wrap);

// The fused core for this triangle's key and the draw's unit 0, or nullptr (FusedCores.cpp).
CoreFn selectFusedCore(const RasterKey& key, const TextureUniforms& tu);

}  // namespace gl_compat::fused
