// src/raster/FusedCores.cpp — selectFusedCore: whether a triangle's key and the draw's texture
// unit 0 are what a fused core (raster/FusedBlock.h) reproduces, and which instance.
#include "raster/FusedCores.h"

#include <cstring>

#include "raster/SimdLevel.h"
#include "texture/SampleTable.h"

namespace gl_compat::fused {

namespace {

bool cpuHasAvx2Fma() { return simdAllows(SimdLevel::Avx2); }  // the CPU's, capped by GL_COMPAT_SIMD

bool sameKey(const RasterKey& a, const RasterKey& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

CoreFn selectFusedCore(const RasterKey& key, const TextureUniforms& tu) {
#if defined(__x86_64__) && defined(__GNUC__)
  if (key.texUnits != 1 || !cpuHasAvx2Fma()) return nullptr;
  const int d = key.depthFunc == DepthFunc::Off ? 0 : key.depthFunc == DepthFunc::Less ? 1 : 2;
  const int ki = d * 4 + (key.smooth ? 0 : 2) + (key.perspective ? 1 : 0);
  if (!sameKey(fusedKey(key.llvmpipeNumerics, ki), key)) return nullptr;
  const SamplerView& v = tu.view[0];
  if (!tu.env[0].fast.on || v.dims != 2 || v.cube || v.depth || v.llvmpipe != key.llvmpipeNumerics) return nullptr;
  if (v.magFilter != Filter::Linear) return nullptr;
  const int filter = v.minFilter == Filter::Linear ? 0 : v.minFilter == Filter::LinearMipmapLinear ? 1 : -1;
  const int wrap = v.wrap[0] == Wrap::Repeat && v.wrap[1] == Wrap::Repeat             ? 0
                   : v.wrap[0] == Wrap::ClampToEdge && v.wrap[1] == Wrap::ClampToEdge ? 1
                                                                                      : -1;
  if (filter < 0 || wrap < 0) return nullptr;
  // The view must run the very instance the fused sampler reproduces (not, say, the zero
  // sampler of an empty level range).
  const sample::WrapClass wc = wrap == 0 ? sample::WrapClass::Repeat : sample::WrapClass::Edge;
  const sample::Arith a = key.llvmpipeNumerics ? sample::Arith::LlvmAos : sample::Arith::Exact;
  if (v.sample != sample::sampleFn2D(v.minFilter, v.magFilter, wc, a) &&
      !(simdAllows(SimdLevel::Avx2) && v.sample == sample::sampleFn2DAvx2(v.minFilter, v.magFilter, wc, a)))
    return nullptr;
  return key.llvmpipeNumerics ? fusedCoreLlvmpipe(ki, filter, wrap) : fusedCoreExact(ki, filter, wrap);
#else
  (void)key;
  (void)tu;
  return nullptr;
#endif
}

}  // namespace gl_compat::fused
