// src/texture/GenerateMipmap.cpp — GL_GENERATE_MIPMAP through the samplers (GenerateMipmap.h).
#include "texture/GenerateMipmap.h"

#include <algorithm>
#include <cmath>
#include <new>

#include "texture/SamplerView.h"
#include "texture/Unpack.h"

namespace gl_compat {

bool generateMipmaps(TextureObject& obj, int face, bool llvmpipe) {
  const int base = obj.sampler.baseLevel;
  if (base < 0 || base >= kMaxTextureLevels) return true;
  const TexImage& top = obj.image(face, base);
  if (!top.defined() || top.fmt.isDepth()) return true;
  const int dims = top.depth > 1 || obj.target == kTex3D ? 3 : top.height > 1 || obj.target != kTex1D ? 2 : 1;
  const int maxLevel = std::min(obj.sampler.maxLevel, kMaxTextureLevels - 1);
  for (int level = base + 1; level <= maxLevel; ++level) {
    const TexImage& src = obj.image(face, level - 1);
    if (src.width <= 1 && src.height <= 1 && src.depth <= 1) break;
    TexImage dst;
    dst.internalFormat = src.internalFormat;
    dst.fmt = src.fmt;
    dst.width = std::max(1, src.width / 2);
    dst.height = dims >= 2 ? std::max(1, src.height / 2) : 1;
    dst.depth = dims == 3 ? std::max(1, src.depth / 2) : 1;
    try {
      clearImage(dst);
    } catch (const std::bad_alloc&) {
      return false;
    }
    // A one-level object holding the source level, sampled LINEAR and clamped to the edge.
    TextureObject one;
    one.target = obj.target == kTexCube ? kTex2D : obj.target;  // a face is a 2D image
    one.sampler.minFilter = GL_LINEAR;
    one.sampler.magFilter = GL_LINEAR;
    one.sampler.wrapS = one.sampler.wrapT = one.sampler.wrapR = GL_CLAMP_TO_EDGE;
    one.levels[0] = src;  // a copy: generation is rare, and the view must not see dst
    SamplerView view;
    if (!buildSamplerView(one, 0.0f, llvmpipe, false, &view)) return true;
    SampleCounters counters;
    const size_t n = size_t(dst.width) * size_t(dst.height) * size_t(dst.depth);
    for (size_t i0 = 0; i0 < n; i0 += 4) {
      // Four destination texels at a time as one "quad": every filter here is LINEAR with no λ,
      // so the lanes are independent.
      float coord[3][4] = {};
      for (int l = 0; l < 4; ++l) {
        const size_t i = std::min(i0 + size_t(l), n - 1);
        const size_t x = i % size_t(dst.width), y = (i / size_t(dst.width)) % size_t(dst.height),
                     z = i / (size_t(dst.width) * size_t(dst.height));
        coord[0][l] = (float(x) + 0.5f) / float(dst.width);
        coord[1][l] = (float(y) + 0.5f) / float(dst.height);
        coord[2][l] = (float(z) + 0.5f) / float(dst.depth);
      }
      float out[4][4];
      view.sample(view, coord, out, counters);
      for (int l = 0; l < 4 && i0 + size_t(l) < n; ++l)
        for (int c = 0; c < 4; ++c) {
          // Back to the stored precision (TextureObject.h: b bits widened to 8 by replication).
          const int bits = dst.fmt.bits[c] ? dst.fmt.bits[c] : 8;
          const float v = std::clamp(out[c][l], 0.0f, 1.0f);
          const uint32_t q = uint32_t(std::nearbyint(v * float((1u << bits) - 1)));
          dst.texels[(i0 + size_t(l)) * 4 + size_t(c)] = uint8_t(unormToUnorm(q, bits, 8));
        }
    }
    obj.image(face, level) = std::move(dst);
  }
  return true;
}

}  // namespace gl_compat
