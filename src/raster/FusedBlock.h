// src/raster/FusedBlock.h — the fused textured raster core: for the common textured key (one 2D
// unit, a REPEAT / CLAMP_TO_EDGE bilinear or trilinear sampler, a REPLACE/MODULATE-like
// environment, all colour bits, 24-bit depth off/LESS/LEQUAL) two horizontally adjacent quads
// are shaded at once as one 4x2 block on eight AVX2 lanes (raster/Lanes8.h), with the sampler
// inlined (raster/FusedSample.h): no coordinate store, no function pointer, and where the
// environment result is the texel's bytes no float round trip (AoS) or no divide by 255
// (exact). Every stage is the 4-lane pipeline's (raster/FragmentPipeline.h shadeQuad /
// textureStage) lane by lane, in the same order, so the pixels, depths and counters are the
// same; a block that is not two covered quads wholly inside the buffer's width goes through
// shadeQuad itself. Instantiated by
// FusedCores*.cpp, selected at validation (Rasterizer.cpp shadeOrKeep).
#pragma once
#include <algorithm>

#include "raster/FragmentPipeline.h"
#include "raster/FusedSample.h"

namespace gl_compat::fused {

// Quad masks (bit k = lane k of raster/Lanes.h's quad order) to block lanes and back.
constexpr unsigned toBlock(unsigned mA, unsigned mB) {
  return (mA & 3u) | ((mA & 0xCu) << 2) | ((mB & 3u) << 2) | ((mB & 0xCu) << 4);
}
constexpr unsigned quadA(unsigned b) { return (b & 3u) | ((b >> 2) & 0xCu); }
constexpr unsigned quadB(unsigned b) { return ((b >> 2) & 3u) | ((b >> 4) & 0xCu); }

template <bool Llvm>
GL_COMPAT_AVX2_INLINE F8 evalPlane(const Plane& p, F8 x, F8 y) {
  if constexpr (Llvm) return fmaExact(splat(p.dy), y, fmaExact(splat(p.dx), x, splat(p.c)));
  else return add(add(splat(p.c), mul(splat(p.dx), x)), mul(splat(p.dy), y));
}

// What the environment makes of the texel when its result is exactly the texel's bytes: a
// channel whose term is the texture, or the texture times a primary colour of exactly 1, keeps
// the texel byte (FusedPathTest: AoS, pack(unorm8(b)·1) = b for every byte b; exact, pack(x/255·1)
// = x rounded for every float x in [0, 255]); a channel whose term is a previous colour of
// exactly 1 is 255. `on` false: the float environment runs.
struct ByteEnv {
  bool on = false;
  uint32_t keep = 0, set = 0;
};
inline ByteEnv byteEnv(const EnvFastPath& f, bool white) {
  ByteEnv b;
  uint32_t keep = 0, set = 0;
  auto term = [&](EnvTerm t, uint32_t mask) {
    if (t == EnvTerm::Texture || (white && t == EnvTerm::TextureTimesPrevious)) keep |= mask;
    else if (white && t == EnvTerm::Previous) set |= mask;
    else return false;
    return true;
  };
  b.on = term(f.rgb, 0x00ffffffu) & term(f.alpha, 0xff000000u);
  b.keep = keep;
  b.set = set;
  return b;
}

template <class K, class Samp>
GL_COMPAT_AVX2_INLINE void shadeBlock(const K& key, const Setup& s, Framebuffer& fb, int qx, int qy, unsigned mA,
                                      unsigned mB, const ByteEnv& be, const ByteEnv& beOow, LodCache& lod,
                                      LocalStats& st) {
  using fragment::kLaneCount;
  constexpr bool kLlvm = K::llvmpipe();
  st.quads += 2;
  st.fragments += kLaneCount[mA] + kLaneCount[mB];
  const size_t W = size_t(fb.width);
  const size_t row0 = size_t(qy) * W + size_t(qx), row1 = row0 + W;
  const F8 fx = columns(qx);
  const F8 fy = kLlvm ? rows(s.yFlip - qy, s.yFlip - qy - 1) : rows(qy, qy + 1);
  unsigned live = toBlock(mA, mB);

  if constexpr (K::depthFunc() != DepthFunc::Off) {
    static_assert(K::depthFunc() == DepthFunc::Less || K::depthFunc() == DepthFunc::LEqual);
    st.depthTests += 2;
    const F8 z = clamp01(add(evalPlane<kLlvm>(s.z, fx, fy), splat(s.zOffset)));
    const I8 zi = nearestInt(mul(z, splat(16777215.0f)));
    uint32_t* d = fb.depth32.data();
    const I8 stored = loadRows(d + row0, d + row1);
    // Depth values are below 2^24: signed comparisons order them (as shadeQuad).
    const unsigned pass = K::depthFunc() == DepthFunc::Less ? maskBits(gt(stored, zi)) : 0xFFu & ~maskBits(gt(zi, stored));
    live &= pass;
    if (!live) return;
    if constexpr (K::depthWrite()) storeRows(d + row0, d + row1, zi, live);
  }
  const unsigned lA = quadA(live), lB = quadB(live);
  const unsigned liveQuads = (lA ? 1u : 0u) + (lB ? 1u : 0u);

  F8 w = splat(1.0f), oow = splat(1.0f);
  if constexpr (K::perspective()) {
    st.perspectiveQuads += liveQuads;
    oow = evalPlane<kLlvm>(s.oow, fx, fy);
    w = div(splat(1.0f), oow);
  }
  // Texture coordinates (textureStage): unit 0, 2D, divided by q unless q = 1 everywhere.
  const SamplerView& view = s.texU->view[0];
  st.texCoordQuads += liveQuads;
  auto interp = [&](int k) GL_COMPAT_AVX2_LAMBDA {
    const F8 v = evalPlane<kLlvm>(s.tex[0][k], fx, fy);
    return K::perspective() ? mul(v, w) : v;
  };
  F8 sc = interp(0), tc = interp(1);
  if (!(s.texQ1 & 1u)) {
    const F8 oneOverQ = div(splat(1.0f), interp(3));
    sc = mul(sc, oneOverQ);
    tc = mul(tc, oneOverQ);
  }
  SampleCounters counters;
  I8 px;
  auto primary = [&](F8 (&rgba)[4]) GL_COMPAT_AVX2_LAMBDA {
    if (s.white) {
      for (int c = 0; c < 4; ++c) rgba[c] = splat(1.0f);
    } else if constexpr (!K::smooth()) {
      for (int c = 0; c < 4; ++c) rgba[c] = splat(s.flat[c]);
    } else if (K::perspective() && s.colourIsOow) {
      const F8 v = mul(oow, w);  // = evalPlane(col[c])·w: the planes are the same bits
      for (int c = 0; c < 4; ++c) rgba[c] = v;
    } else {
      for (int c = 0; c < 4; ++c) {
        const F8 v = evalPlane<kLlvm>(s.col[c], fx, fy);
        rgba[c] = K::perspective() ? mul(v, w) : v;
      }
    }
  };
  // The chain's one unit with its fast program (textureStage's EnvFastPath branch).
  auto env = [&](const F8 (&tex)[4]) GL_COMPAT_AVX2_LAMBDA {
    F8 rgba[4];
    primary(rgba);
    const EnvFastPath& f = s.texU->env[0].fast;
    auto term = [&](EnvTerm t, int c) GL_COMPAT_AVX2_LAMBDA {
      const F8 v = t == EnvTerm::Texture ? tex[c] : t == EnvTerm::Previous ? rgba[c] : mul(tex[c], rgba[c]);
      rgba[c] = clamp01(v);
    };
    for (int c = 0; c < 3; ++c) term(f.rgb, c);
    term(f.alpha, 3);
    return packUnorm8(rgba[0], rgba[1], rgba[2], rgba[3]);
  };
  if constexpr (Samp::kArith == Arith::LlvmAos) {
    const I8 texel = Samp::sample(view, sc, tc, lA != 0, lB != 0, counters, lod);
    if (be.on) {
      px = bor(band(texel, isplat(int(be.keep))), isplat(int(be.set)));
    } else if (K::perspective() && K::smooth() && beOow.on && allNearOne(mul(oow, w))) {
      // A perspective colour whose planes are the 1/w plane is oow·(1/oow) per lane: 1 or a few
      // ulps from it (Lanes8.h allNearOne), which keeps every texel byte as white does.
      px = bor(band(texel, isplat(int(beOow.keep))), isplat(int(beOow.set)));
    } else {
      // SampleSimd8.h unpackToFloat: byte / 255 by two products and a sum.
      auto unorm = [](F8 f) GL_COMPAT_AVX2_LAMBDA {
        return add(mul(f, splat(sample::kInv255Hi)), mul(f, splat(sample::kInv255Lo)));
      };
      const F8 tex[4] = {unorm(channelF<0>(texel)), unorm(channelF<1>(texel)), unorm(channelF<2>(texel)),
                         unorm(channelF<3>(texel))};
      px = env(tex);
    }
  } else {
    F8 acc[4];
    Samp::sample(view, sc, tc, lA != 0, lB != 0, counters, lod, acc);
    if (be.on) {
      // The environment's bytes are the texel's: packUnorm8(div255(x)) is x rounded half to even
      // for every float x in [+0, 255] (FusedPathTest checks them all), so no divide, no scale.
      px = bor(band(packRounded(acc[0], acc[1], acc[2], acc[3]), isplat(int(be.keep))), isplat(int(be.set)));
    } else {
      const F8 tex[4] = {div255(acc[0]), div255(acc[1]), div255(acc[2]), div255(acc[3])};
      px = env(tex);
    }
  }
  st.lodQuads += counters.lodQuads;
  st.mipQuads += counters.mipQuads;
  uint32_t* color = fb.color.data();
  storeRows(color + row0, color + row1, px, live);
  st.written += kLaneCount[lA] + kLaneCount[lB];
}

// Blocks of 8x8 pixels classified against the edges (Rasterizer.cpp rasterCore, the same
// classification and quad masks), quads taken two at a time.
template <class K, class Samp>
GL_COMPAT_AVX2_INLINE void fusedRasterCore(const K& key, const Setup& s, Framebuffer& fb, LocalStats& st) {
  constexpr int kBlock = 8;
  const ByteEnv be = byteEnv(s.texU->env[0].fast, s.white);
  // The AoS shortcut under a near-one perspective colour (Lanes8.h allNearOne), block by block.
  const ByteEnv beOow = Samp::kArith == Arith::LlvmAos && K::perspective() && K::smooth() && s.colourIsOow && !s.white
                            ? byteEnv(s.texU->env[0].fast, true)
                            : ByteEnv{};
  LodCache lod;
  // λ ≤ 0 for every ρ² ≤ 1 when the view's bias and clamps keep λ = 0 from minifying
  // (FusedSample.h blockLambdaBase).
  if (const float l0 = sample::lambdaFinal(s.texU->view[0], 0.0f); l0 <= 0.0f) lod.lambdaUpTo1 = l0;
  const int par = s.rowParity;  // as rasterCore: quad rows at qy ≡ par (mod 2)
  const int qx0 = s.x0 & ~1, qy0 = ((s.y0 - par) & ~1) + par;
  for (int by = ((s.y0 - par) & ~(kBlock - 1)) + par; by < s.y1; by += kBlock) {
    for (int bx = s.x0 & ~(kBlock - 1); bx < s.x1; bx += kBlock) {
      bool full = true, empty = false;
      for (int k = 0; k < 3; ++k) {
        const int64_t e = s.A[k] * bx + s.B[k] * by + s.C[k];
        const int64_t ax = s.A[k] * (kBlock - 1), by7 = s.B[k] * (kBlock - 1);
        const int64_t lo = e + std::min<int64_t>(0, ax) + std::min<int64_t>(0, by7);
        const int64_t hi = e + std::max<int64_t>(0, ax) + std::max<int64_t>(0, by7);
        if (hi < 0) empty = true;
        if (lo < 0) full = false;
      }
      if (empty) continue;
      const int yEnd = std::min(by + kBlock, s.y1), xEnd = std::min(bx + kBlock, s.x1);
      for (int qy = std::max(by, qy0); qy < yEnd; qy += 2) {
        unsigned rowMask = 0xF;
        if (qy < s.y0) rowMask &= 0xC;
        if (qy + 1 >= s.y1) rowMask &= 0x3;
        auto quadMask = [&](int qx) GL_COMPAT_AVX2_LAMBDA {
          unsigned m = rowMask;
          if (qx < s.x0) m &= 0xA;
          if (qx + 1 >= s.x1) m &= 0x5;
          if (!full) {
            for (int k = 0; k < 3; ++k) {
              const int64_t a = s.A[k], b = s.B[k], v = a * qx + b * qy + s.C[k];
              m &= (v >= 0 ? 1u : 0u) | (v + a >= 0 ? 2u : 0u) | (v + b >= 0 ? 4u : 0u) | (v + a + b >= 0 ? 8u : 0u);
            }
          }
          return m;
        };
        for (int qx = std::max(bx, qx0); qx < xEnd; qx += 4) {
          const unsigned mA = quadMask(qx);
          const unsigned mB = qx + 2 < xEnd ? quadMask(qx + 2) : 0u;
          // With rowParity a block reads only rows inside [y0, y1) (Setup::rowParity).
          if (mA && mB && qx + 3 < fb.width && (!par || rowMask == 0xF)) {
            shadeBlock<K, Samp>(key, s, fb, qx, qy, mA, mB, be, beOow, lod, st);
          } else {
            if (mA) fragment::shadeQuad(key, s, fb, qx, qy, mA, st);
            if (mB) fragment::shadeQuad(key, s, fb, qx + 2, qy, mB, st);
          }
        }
      }
    }
  }
}

}  // namespace gl_compat::fused
