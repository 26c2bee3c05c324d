// src/raster/FragmentPipeline.h — the per-quad fragment pipeline of the raster core, in the
// order of GL 1.5 chapters 3.8–4.1: texturing (texture units, then the environment chain),
// colour sum, fog, alpha test, stencil, depth test and write, blending or logic op, colour
// mask and write. Included by Rasterizer.cpp only, which
// instantiates it on keys (DESIGN.md "State, keys, uniforms"): a static key folds every test at
// compile time, a dynamic key (the generic path) tests at run time.
#pragma once
#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <cstdint>

#include "raster/Framebuffer.h"
#include "raster/Lanes.h"
#include "raster/PipelineKey.h"
#include "raster/Setup.h"
#include "raster/TextureUniforms.h"

namespace gl_compat::fragment {

// --- keys: a static key folds every test at compile time, a dynamic key tests at run time.
template <RasterKey K>
struct StaticKey {
  static constexpr DepthFunc depthFunc() { return K.depthFunc; }
  static constexpr bool depthWrite() { return K.depthWrite; }
  static constexpr bool depth16() { return K.depth16; }
  static constexpr bool smooth() { return K.smooth; }
  static constexpr bool perspective() { return K.perspective; }
  static constexpr uint8_t colorWrite() { return K.colorWrite; }
  static constexpr bool llvmpipe() { return K.llvmpipeNumerics; }
  static constexpr uint8_t texUnits() { return K.texUnits; }
  static constexpr uint8_t fragOps() { return K.fragOps; }
};
struct DynamicKey {
  RasterKey k;
  DepthFunc depthFunc() const { return k.depthFunc; }
  bool depthWrite() const { return k.depthWrite; }
  bool depth16() const { return k.depth16; }
  bool smooth() const { return k.smooth; }
  bool perspective() const { return k.perspective; }
  uint8_t colorWrite() const { return k.colorWrite; }
  bool llvmpipe() const { return k.llvmpipeNumerics; }
  uint8_t texUnits() const { return k.texUnits; }
  uint8_t fragOps() const { return k.fragOps; }
};

// A plane at the quad's four pixels. llvmpipe: fma(dy, y, fma(dx, x, c)) with y-down rows;
// exact: (c + dx*x) + dy*y.
template <class K>
inline lanes::F4 evalPlane(const K& key, const Plane& p, lanes::F4 x, lanes::F4 y) {
  if (key.llvmpipe())
    return lanes::fmaExact(lanes::splat(p.dy), y,
                           lanes::fmaExact(lanes::splat(p.dx), x, lanes::splat(p.c)));
  return lanes::plane(p.c, p.dx, p.dy, x, y);
}

constexpr uint8_t kLaneCount[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};

// lanes::loadQuad of base[row0..row0+1] and base[row1..row1+1], except that with rightEdge the
// dead lanes 1 and 3 read as 0 instead of the next rows' first pixels, which another worker
// may be writing (TileBinner.h), and a row not in `rows` (bit 0: row0, bit 1: row1) reads as 0
// (Setup::rowParity: row -1, or another tile's row). The top border's dead lanes read the
// buffer's padding row, which no tile owns.
inline lanes::U4 loadQuadInTile(const uint32_t* base, size_t row0, size_t row1, bool rightEdge, unsigned rows = 3) {
  if (!rightEdge && rows == 3) return lanes::loadQuad(base + row0, base + row1);
  const bool r0 = rows & 1, r1 = rows & 2;
  alignas(16) const uint32_t v[4] = {r0 ? base[row0] : 0u, r0 && !rightEdge ? base[row0 + 1] : 0u,
                                     r1 ? base[row1] : 0u, r1 && !rightEdge ? base[row1 + 1] : 0u};
  return lanes::hn::Load(lanes::DU(), v);
}

// Texturing (GL 1.5 §3.8): each unit of key.texUnits interpolates its (s, t, r, q) —
// perspective-correct through w when the key says so — divides by q per fragment (projective
// texturing, SPEC_NOTES 1), samples, and then the units' environments chain in unit order from
// the primary colour (§3.8.13; a unit that is off or incomplete is not in the mask and passes
// the previous colour on). rgba is the primary colour on entry and the textured colour on return.
template <class K>
inline void textureStage(const K& key, const Setup& s, lanes::F4 fx, lanes::F4 fy, lanes::F4 w,
                         lanes::F4 (&rgba)[4], LocalStats& st) {
  namespace hn = lanes::hn;
  using lanes::F4;
  const TextureUniforms& tu = *s.texU;
  alignas(16) Quad4 texel[kRasterTexUnits];
  SampleCounters counters;
  for (unsigned m = key.texUnits(); m; m &= m - 1) {
    const int u = __builtin_ctz(m);
    const SamplerView& view = tu.view[u];
    // r is read only by 3D textures, cube maps and depth comparisons. q = 1 at every vertex needs
    // no divide (Setup::texQ1): in the exact profile always; in the llvmpipe profile, which divides
    // as the reference does, only for an affine triangle, where the interpolated q is exactly 1.
    // A cube map's direction is (s, t, r) alone in the exact profile (GL 1.5 §3.8.6); the
    // reference divides it by q like any coordinate (probed: q = −1 flips the face).
    const int nc = view.dims == 3 || view.depth || view.cube ? 3 : 2;
    const bool divide = !((s.texQ1 >> u) & 1u) && (view.llvmpipe || !view.cube);
    auto interp = [&](int k) {
      const F4 v = evalPlane(key, s.tex[u][k], fx, fy);
      return key.perspective() ? hn::Mul(v, w) : v;
    };
    alignas(16) float coord[3][4] = {};
    const F4 oneOverQ = divide ? hn::Div(lanes::splat(1.0f), interp(3)) : lanes::splat(1.0f);
    for (int k = 0; k < nc; ++k) hn::Store(divide ? hn::Mul(interp(k), oneOverQ) : interp(k), lanes::DF(), coord[k]);
    view.sample(view, coord, texel[u].v, counters);
    ++st.texCoordQuads;
  }
  st.lodQuads += counters.lodQuads;
  st.mipQuads += counters.mipQuads;
  // The chain. The previous colour stays in registers through REPLACE/MODULATE programs
  // (EnvFastPath: applyEnvFast's operations on four lanes, same bits); a general program runs
  // applyEnv on Quad4s.
  const F4 primary[4] = {rgba[0], rgba[1], rgba[2], rgba[3]};
  for (unsigned m = key.texUnits(); m; m &= m - 1) {
    const int u = __builtin_ctz(m);
    const EnvProgram& env = tu.env[u];
    if (env.fast.on) {
      auto term = [&](EnvTerm t, int c) {
        const F4 tx = hn::Load(lanes::DF(), texel[u].v[c]);
        const F4 v = t == EnvTerm::Texture ? tx : t == EnvTerm::Previous ? rgba[c] : hn::Mul(tx, rgba[c]);
        rgba[c] = lanes::clamp01(v);  // max(v, 0) then min(., 1): NaN -> 0, as envClamp01
      };
      for (int c = 0; c < 3; ++c) term(env.fast.rgb, c);
      term(env.fast.alpha, 3);
    } else {
      alignas(16) Quad4 prim, prev;
      for (int c = 0; c < 4; ++c) {
        hn::Store(primary[c], lanes::DF(), prim.v[c]);
        hn::Store(rgba[c], lanes::DF(), prev.v[c]);
      }
      applyEnv(env, texel, prim, prev);
      for (int c = 0; c < 4; ++c) rgba[c] = hn::Load(lanes::DF(), prev.v[c]);
    }
  }
}

// Stores the live lanes of v at base[row0..row0+1] and base[row1..row1+1]. A whole quad is two
// 8-byte stores; a partial one stores lane by lane, since a dead lane may lie outside the
// buffer or in another tile (TileBinner.h).
inline void storeQuadLive(uint32_t* base, size_t row0, size_t row1, lanes::U4 v, unsigned live) {
  namespace hn = lanes::hn;
  if (live == 0xF) {
    hn::StoreU(hn::LowerHalf(lanes::DU2(), v), lanes::DU2(), base + row0);
    hn::StoreU(hn::UpperHalf(lanes::DU2(), v), lanes::DU2(), base + row1);
    return;
  }
  alignas(16) uint32_t out[4];
  hn::Store(v, lanes::DU(), out);
  if (live & 1) base[row0] = out[0];
  if (live & 2) base[row0 + 1] = out[1];
  if (live & 4) base[row1] = out[2];
  if (live & 8) base[row1 + 1] = out[3];
}


// --- the stages after texturing (GL 1.5 §3.9–4.1.10), on the four lanes of a quad. They run
// only for keys with RasterKey::fragOps bits, always through the generic core, so they are
// written for clarity (scalar lanes) rather than speed.

inline float clamp01f(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }  // NaN -> 0

inline bool compareFunc(DepthFunc f, float a, float b) {
  switch (f) {
    case DepthFunc::Never: return false;
    case DepthFunc::Less: return a < b;
    case DepthFunc::Equal: return a == b;
    case DepthFunc::LEqual: return a <= b;
    case DepthFunc::Greater: return a > b;
    case DepthFunc::NotEqual: return a != b;
    case DepthFunc::GEqual: return a >= b;
    default: return true;
  }
}
inline bool compareFunc(DepthFunc f, unsigned a, unsigned b) {
  switch (f) {
    case DepthFunc::Never: return false;
    case DepthFunc::Less: return a < b;
    case DepthFunc::Equal: return a == b;
    case DepthFunc::LEqual: return a <= b;
    case DepthFunc::Greater: return a > b;
    case DepthFunc::NotEqual: return a != b;
    case DepthFunc::GEqual: return a >= b;
    default: return true;
  }
}

// Fog (§3.10): C = f·C + (1 − f)·C_fog on RGB, f clamped to [0, 1]. llvmpipe: the reference's
// parameters and operations (FragmentUniforms), the blend as fog + f·(C − fog).
inline void applyFog(const FragmentUniforms& u, bool llvmpipe, lanes::F4 coord, lanes::F4 (&rgba)[4]) {
  namespace hn = lanes::hn;
  alignas(16) float c[4], col[3][4];
  hn::Store(coord, lanes::DF(), c);
  for (int k = 0; k < 3; ++k) hn::Store(llvmpipe ? rgba[k] : lanes::clamp01(rgba[k]), lanes::DF(), col[k]);
  for (int i = 0; i < 4; ++i) {
    float f;
    if (llvmpipe) {
      switch (u.fogMode) {
        case 0: f = std::fma(c[i], u.linScale, u.linBias); break;
        case 1: f = std::exp2(-(c[i] * u.expScale)); break;
        default: { const float t = c[i] * u.exp2Scale; f = std::exp2(-(t * t)); break; }
      }
    } else {
      switch (u.fogMode) {
        case 0: f = u.fogEnd == u.fogStart ? u.linBias + c[i] * u.linScale : (u.fogEnd - c[i]) / (u.fogEnd - u.fogStart); break;
        case 1: f = std::exp(-(u.fogDensity * c[i])); break;
        default: { const float t = u.fogDensity * c[i]; f = std::exp(-(t * t)); break; }
      }
    }
    f = clamp01f(f);
    for (int k = 0; k < 3; ++k)
      col[k][i] = llvmpipe ? u.fogColor[k] + f * (col[k][i] - u.fogColor[k])
                           : f * col[k][i] + (1.0f - f) * u.fogColor[k];
  }
  for (int k = 0; k < 3; ++k) rgba[k] = hn::Load(lanes::DF(), col[k]);
}

// Alpha test (§4.1.4): the lanes whose (clamped) alpha passes against the reference. exact: in
// float, as the spec says. llvmpipe: the reference compares the unorm8 values of both,
// round-half-even(a·255) against round-half-even(ref·255) (probed exact on 2,551 alphas × 8
// references × LESS/EQUAL/GEQUAL/GREATER against Mesa 22.3.6).
inline unsigned alphaPasses(const FragmentUniforms& u, bool llvmpipe, lanes::F4 alpha) {
  alignas(16) float a[4];
  lanes::hn::Store(alpha, lanes::DF(), a);
  unsigned m = 0;
  for (int i = 0; i < 4; ++i) {
    const bool pass = llvmpipe ? compareFunc(u.alphaFunc, std::nearbyint(a[i] * 255.0f), u.alphaRef8)
                               : compareFunc(u.alphaFunc, a[i], u.alphaRef);
    if (pass) m |= 1u << i;
  }
  return m;
}

// Stencil test (§4.1.5): (ref & mask) func (stored & mask), ref on the left.
inline unsigned stencilPasses(const FragmentUniforms& u, const uint8_t (&sv)[4]) {
  const unsigned ref = u.stencilRef & u.stencilValueMask;
  unsigned m = 0;
  for (int i = 0; i < 4; ++i)
    if (compareFunc(u.stencilFunc, ref, unsigned(sv[i] & u.stencilValueMask))) m |= 1u << i;
  return m;
}

// One stencil operation on the lanes of `lanes`, through the write mask; sv keeps the values.
inline void stencilUpdate(const FragmentUniforms& u, uint8_t* stencil, const size_t (&idx)[4], uint8_t (&sv)[4],
                          unsigned lanes, uint32_t op) {
  if (op == GL_KEEP) return;
  for (int i = 0; i < 4; ++i) {
    if (!(lanes & (1u << i))) continue;
    const unsigned v = sv[i];
    unsigned n = v;
    switch (op) {
      case GL_ZERO: n = 0; break;
      case GL_REPLACE: n = u.stencilRef; break;
      case GL_INCR: n = v < 255 ? v + 1 : 255; break;
      case GL_DECR: n = v > 0 ? v - 1 : 0; break;
      case GL_INVERT: n = ~v & 0xffu; break;
      case GL_INCR_WRAP: n = (v + 1) & 0xffu; break;
      case GL_DECR_WRAP: n = (v - 1) & 0xffu; break;
      default: break;
    }
    const uint8_t out = uint8_t((v & ~unsigned(u.stencilWriteMask)) | (n & u.stencilWriteMask));
    sv[i] = out;
    stencil[idx[i]] = out;
  }
}

// Blend factor (Table 4.2) of channel c (3 = alpha), in float on [0, 1].
inline float blendFactor(uint32_t f, const float* s, const float* d, const float* k, int c) {
  switch (f) {
    case GL_ZERO: return 0.0f;
    case GL_ONE: return 1.0f;
    case GL_SRC_COLOR: return s[c];
    case GL_ONE_MINUS_SRC_COLOR: return 1.0f - s[c];
    case GL_DST_COLOR: return d[c];
    case GL_ONE_MINUS_DST_COLOR: return 1.0f - d[c];
    case GL_SRC_ALPHA: return s[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 1.0f - s[3];
    case GL_DST_ALPHA: return d[3];
    case GL_ONE_MINUS_DST_ALPHA: return 1.0f - d[3];
    case GL_CONSTANT_COLOR: return k[c];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 1.0f - k[c];
    case GL_CONSTANT_ALPHA: return k[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 1.0f - k[3];
    case GL_SRC_ALPHA_SATURATE: return c == 3 ? 1.0f : std::fmin(s[3], 1.0f - d[3]);
    default: return 0.0f;
  }
}
// The same in unorm8, as the reference computes it (255 = 1).
inline unsigned blendFactor8(uint32_t f, const uint8_t* s, const uint8_t* d, const uint8_t* k, int c) {
  switch (f) {
    case GL_ZERO: return 0;
    case GL_ONE: return 255;
    case GL_SRC_COLOR: return s[c];
    case GL_ONE_MINUS_SRC_COLOR: return 255u - s[c];
    case GL_DST_COLOR: return d[c];
    case GL_ONE_MINUS_DST_COLOR: return 255u - d[c];
    case GL_SRC_ALPHA: return s[3];
    case GL_ONE_MINUS_SRC_ALPHA: return 255u - s[3];
    case GL_DST_ALPHA: return d[3];
    case GL_ONE_MINUS_DST_ALPHA: return 255u - d[3];
    case GL_CONSTANT_COLOR: return k[c];
    case GL_ONE_MINUS_CONSTANT_COLOR: return 255u - k[c];
    case GL_CONSTANT_ALPHA: return k[3];
    case GL_ONE_MINUS_CONSTANT_ALPHA: return 255u - k[3];
    case GL_SRC_ALPHA_SATURATE: return c == 3 ? 255u : std::min<unsigned>(s[3], 255u - d[3]);
    default: return 0;
  }
}
// a·b/255 as llvmpipe's lp_build_mul_norm computes it for 8 bits (SPEC_NOTES 0, 7.9).
inline unsigned mulNorm8(unsigned a, unsigned b) {
  const unsigned ab = a * b;
  return (ab + (ab >> 8) + 128) >> 8;
}

// Blending (§4.1.8) of a quad's source colour with the destination words. llvmpipe: the source
// converted to unorm8 first, factors and products in unorm8 (mulNorm8), sums saturated — the
// model was probed exact on every factor pair and equation against Mesa 22.3.6 over 4,096
// random source/destination pairs each (SPEC_NOTES 0). exact: in float on d/255, clamped,
// round half to even.
inline lanes::U4 blendQuad(const FragmentUniforms& u, bool llvmpipe, const lanes::F4 (&rgba)[4], lanes::U4 dstV) {
  namespace hn = lanes::hn;
  alignas(16) uint32_t dst[4], out[4];
  hn::Store(dstV, lanes::DU(), dst);
  const bool minmax = u.equation == GL_MIN || u.equation == GL_MAX;
  if (llvmpipe) {
    alignas(16) uint32_t src[4];
    hn::Store(lanes::packUnorm8(rgba[0], rgba[1], rgba[2], rgba[3]), lanes::DU(), src);
    for (int i = 0; i < 4; ++i) {
      uint8_t sb[4], db[4], ob[4];
      std::memcpy(sb, &src[i], 4);
      std::memcpy(db, &dst[i], 4);
      for (int c = 0; c < 4; ++c) {
        int r;
        if (minmax) {
          r = u.equation == GL_MIN ? std::min(sb[c], db[c]) : std::max(sb[c], db[c]);
        } else {
          const int a = int(mulNorm8(sb[c], blendFactor8(c == 3 ? u.srcA : u.srcRGB, sb, db, u.blendColor8, c)));
          const int b = int(mulNorm8(db[c], blendFactor8(c == 3 ? u.dstA : u.dstRGB, sb, db, u.blendColor8, c)));
          r = u.equation == GL_FUNC_ADD ? a + b : u.equation == GL_FUNC_SUBTRACT ? a - b : b - a;
        }
        ob[c] = uint8_t(std::clamp(r, 0, 255));
      }
      std::memcpy(&out[i], ob, 4);
    }
    return hn::Load(lanes::DU(), out);
  }
  alignas(16) float sc[4][4];
  for (int c = 0; c < 4; ++c) hn::Store(lanes::clamp01(rgba[c]), lanes::DF(), sc[c]);
  for (int i = 0; i < 4; ++i) {
    uint8_t db[4], ob[4];
    std::memcpy(db, &dst[i], 4);
    const float s[4] = {sc[0][i], sc[1][i], sc[2][i], sc[3][i]};
    const float d[4] = {db[0] / 255.0f, db[1] / 255.0f, db[2] / 255.0f, db[3] / 255.0f};
    for (int c = 0; c < 4; ++c) {
      float r;
      if (minmax) {
        r = u.equation == GL_MIN ? std::fmin(s[c], d[c]) : std::fmax(s[c], d[c]);
      } else {
        const float a = s[c] * blendFactor(c == 3 ? u.srcA : u.srcRGB, s, d, u.blendColor, c);
        const float b = d[c] * blendFactor(c == 3 ? u.dstA : u.dstRGB, s, d, u.blendColor, c);
        r = u.equation == GL_FUNC_ADD ? a + b : u.equation == GL_FUNC_SUBTRACT ? a - b : b - a;
      }
      ob[c] = uint8_t(std::nearbyint(clamp01f(r) * 255.0f));
    }
    std::memcpy(&out[i], ob, 4);
  }
  return hn::Load(lanes::DU(), out);
}

// Logic op (§4.1.10, Table 4.3) on the unorm8 words of source and destination.
inline lanes::U4 logicOpQuad(const FragmentUniforms& u, lanes::U4 srcV, lanes::U4 dstV) {
  namespace hn = lanes::hn;
  alignas(16) uint32_t s[4], d[4], o[4];
  hn::Store(srcV, lanes::DU(), s);
  hn::Store(dstV, lanes::DU(), d);
  for (int i = 0; i < 4; ++i) {
    const uint32_t a = s[i], b = d[i];
    uint32_t r = a;
    switch (u.logicOp) {
      case GL_CLEAR: r = 0; break;
      case GL_AND: r = a & b; break;
      case GL_AND_REVERSE: r = a & ~b; break;
      case GL_COPY: r = a; break;
      case GL_AND_INVERTED: r = ~a & b; break;
      case GL_NOOP: r = b; break;
      case GL_XOR: r = a ^ b; break;
      case GL_OR: r = a | b; break;
      case GL_NOR: r = ~(a | b); break;
      case GL_EQUIV: r = ~(a ^ b); break;
      case GL_INVERT: r = ~b; break;
      case GL_OR_REVERSE: r = a | ~b; break;
      case GL_COPY_INVERTED: r = ~a; break;
      case GL_OR_INVERTED: r = ~a | b; break;
      case GL_NAND: r = ~(a & b); break;
      case GL_SET: r = 0xffffffffu; break;
      default: break;
    }
    o[i] = r;
  }
  return hn::Load(lanes::DU(), o);
}

// Depth test (§4.1.6) of the lanes in live, with the stencil test and its operations (§4.1.5)
// around it when the key has FragOp::kStencil; returns the lanes that pass both. z is linear in
// window space; stored with rounding (SPEC_NOTES 5.3).
template <class K>
inline unsigned stencilDepthStage(const K& key, const Setup& s, Framebuffer& fb, lanes::F4 fx, lanes::F4 fy,
                                  size_t row0, size_t row1, bool rightEdge, unsigned rows, unsigned live,
                                  LocalStats& st) {
  namespace hn = lanes::hn;
  using lanes::U4;
  const bool stencil = (key.fragOps() & FragOp::kStencil) != 0;
  const size_t idx[4] = {row0, row0 + 1, row1, row1 + 1};
  uint8_t sv[4] = {0, 0, 0, 0};
  if (stencil) {
    st.stencilFragments += kLaneCount[live];
    const FragmentUniforms& fu = *s.fragU;
    for (int i = 0; i < 4; ++i)
      if (live & (1u << i)) sv[i] = fb.stencil[idx[i]];
    const unsigned pass = stencilPasses(fu, sv) & live;
    if (live & ~pass) stencilUpdate(fu, fb.stencil.data(), idx, sv, live & ~pass, fu.stencilFail);
    live = pass;
    if (!live) return 0;
  }
  unsigned zpass = 0xF;
  U4 zi = hn::Zero(lanes::DU());
  if (key.depthFunc() != DepthFunc::Off) {
    ++st.depthTests;
    const float zmax = key.depth16() ? 65535.0f : 16777215.0f;
    const lanes::F4 z = lanes::clamp01(hn::Add(evalPlane(key, s.z, fx, fy), lanes::splat(s.zOffset)));
    zi = lanes::roundToU32(hn::Mul(z, lanes::splat(zmax)));
    alignas(16) uint32_t storedArr[4];
    U4 stored;
    if (key.depth16()) {
      const uint16_t* d = fb.depth16.data();
      for (int i = 0; i < 4; ++i) storedArr[i] = (rows >> (i >> 1)) & 1 ? d[idx[i]] : 0u;
      stored = hn::Load(lanes::DU(), storedArr);
    } else {
      stored = loadQuadInTile(fb.depth32.data(), row0, row1, rightEdge, rows);
    }
    // Depth values are below 2^24: signed comparisons order them correctly.
    const lanes::I4 a = hn::BitCast(lanes::DI(), zi), b = hn::BitCast(lanes::DI(), stored);
    switch (key.depthFunc()) {
      case DepthFunc::Never: zpass = 0; break;
      case DepthFunc::Less: zpass = lanes::maskBits(lanes::DI(), hn::Lt(a, b)); break;
      case DepthFunc::Equal: zpass = lanes::maskBits(lanes::DI(), hn::Eq(a, b)); break;
      case DepthFunc::LEqual: zpass = lanes::maskBits(lanes::DI(), hn::Not(hn::Gt(a, b))) ; break;
      case DepthFunc::Greater: zpass = lanes::maskBits(lanes::DI(), hn::Gt(a, b)); break;
      case DepthFunc::NotEqual: zpass = 0xF & ~lanes::maskBits(lanes::DI(), hn::Eq(a, b)); break;
      case DepthFunc::GEqual: zpass = 0xF & ~lanes::maskBits(lanes::DI(), hn::Lt(a, b)); break;
      default: break;
    }
  }
  if (stencil) {
    const FragmentUniforms& fu = *s.fragU;
    if (live & ~zpass) stencilUpdate(fu, fb.stencil.data(), idx, sv, live & ~zpass, fu.stencilZFail);
    if (live & zpass) stencilUpdate(fu, fb.stencil.data(), idx, sv, live & zpass, fu.stencilZPass);
  }
  live &= zpass;
  if (!live) return 0;
  if (key.depthFunc() != DepthFunc::Off && key.depthWrite()) {
    if (!key.depth16()) {
      storeQuadLive(fb.depth32.data(), row0, row1, zi, live);
    } else {
      alignas(16) uint32_t zw[4];
      hn::Store(zi, lanes::DU(), zw);
      for (int i = 0; i < 4; ++i)
        if (live & (1u << i)) fb.depth16[idx[i]] = uint16_t(zw[i]);
    }
  }
  return live;
}

// Polygon stipple (§3.5.2): the lanes whose window pixel has its pattern bit set. qy is the
// framebuffer row, which counts from the bottom in both profiles, as the pattern's rows do
// (the reference flips its pattern for its y-down rows, so the bits land on the same pixels).
inline unsigned stippleLanes(const FragmentUniforms& u, int qx, int qy) {
  const uint32_t r0 = u.stipple[unsigned(qy) & 31u], r1 = u.stipple[unsigned(qy + 1) & 31u];
  const unsigned c0 = unsigned(qx) & 31u, c1 = unsigned(qx + 1) & 31u;
  return ((r0 >> (31 - c0)) & 1u) | ((r0 >> (31 - c1)) & 1u) << 1 | ((r1 >> (31 - c0)) & 1u) << 2 |
         ((r1 >> (31 - c1)) & 1u) << 3;
}

// One 2x2 quad: lanes 0..3 are (x,y), (x+1,y), (x,y+1), (x+1,y+1) (raster/Lanes.h). The
// stages run in the order of GL 1.5 chapters 3.8–4.1; a stage the key turns off compiles
// away. Each stage computes all four lanes and masks the result with `live`. The depth (and
// stencil) test runs before texturing unless the alpha test, which can kill a fragment after
// it, is on: early depth gives the same pixels only when nothing after texturing kills.
template <class K>
inline void shadeQuad(const K& key, const Setup& s, Framebuffer& fb, int qx, int qy, unsigned live,
                      LocalStats& st) {
  namespace hn = lanes::hn;
  using lanes::F4;
  using lanes::U4;
  // Stipple is part of polygon rasterization: a fragment it removes never reaches a test.
  if (key.fragOps() & FragOp::kStipple) {
    live &= stippleLanes(*s.fragU, qx, qy);
    if (!live) return;
  }
  ++st.quads;
  st.fragments += kLaneCount[live];
  const size_t W = size_t(fb.width);
  const size_t row0 = size_t(qy) * W + size_t(qx), row1 = row0 + W;
  // A quad at the right border of an odd-width buffer has dead lanes 1 and 3 on the first
  // pixels of the next rows, which belong to another tile: they must not be read.
  const bool rightEdge = qx + 1 >= fb.width;
  // The rows this quad may read (Setup::rowParity; without it every quad reads both rows).
  const unsigned rows = !s.rowParity ? 3u : (qy < s.y0 ? 2u : 3u) & (qy + 1 >= s.y1 ? 1u : 3u);
  const F4 fx = lanes::laneX(qx);
  const F4 fy = key.llvmpipe() ? lanes::laneRows(s.yFlip - qy, s.yFlip - qy - 1) : lanes::laneY(qy);
  const uint8_t ops = key.fragOps();
  const bool lateDepth = (ops & FragOp::kAlphaTest) != 0;
  const bool earlyDepth = !lateDepth && (key.depthFunc() != DepthFunc::Off || (ops & FragOp::kStencil));

  if (earlyDepth) {
    live = stencilDepthStage(key, s, fb, fx, fy, row0, row1, rightEdge, rows, live, st);
    if (!live) return;
    st.samplesPassed += kLaneCount[live];
  }

  if (key.colorWrite() == 0 && !lateDepth) {
    if (!earlyDepth) st.samplesPassed += kLaneCount[live];
    return;
  }

  // Colour: flat, or interpolated (perspective-correct through 1/w, SPEC_NOTES 5.2).
  F4 rgba[4];
  F4 w = lanes::splat(1.0f);
  if (key.perspective()) {  // set only when something is interpolated (colour or texture)
    ++st.perspectiveQuads;
    w = hn::Div(lanes::splat(1.0f), evalPlane(key, s.oow, fx, fy));
  }
  if (!key.smooth()) {
    for (int c = 0; c < 4; ++c) rgba[c] = lanes::splat(s.flat[c]);
  } else if (key.perspective()) {
    for (int c = 0; c < 4; ++c) rgba[c] = hn::Mul(evalPlane(key, s.col[c], fx, fy), w);
  } else {
    for (int c = 0; c < 4; ++c) rgba[c] = evalPlane(key, s.col[c], fx, fy);
  }
  if (key.texUnits()) textureStage(key, s, fx, fy, w, rgba, st);

  if (ops) {
    auto interp = [&](const Plane& p) {
      const F4 v = evalPlane(key, p, fx, fy);
      return key.perspective() ? hn::Mul(v, w) : v;
    };
    if (ops & FragOp::kColorSum) {
      // §3.9: RGB of the secondary colour added, then clamped. The reference does not clamp the
      // sum: fog then blends the unclamped colour and the output conversion clamps (probed: a
      // sum above 1 under fog is brighter there, by up to 44/255).
      for (int c = 0; c < 3; ++c) {
        const F4 sec = key.smooth() ? interp(s.spec[c]) : lanes::splat(s.flatSpec[c]);
        const F4 sum = hn::Add(lanes::clamp01(rgba[c]), sec);
        rgba[c] = key.llvmpipe() ? sum : lanes::clamp01(sum);
      }
    }
    if (ops & FragOp::kFog) {  // §3.10, from the interpolated fog coordinate
      ++st.foggedQuads;
      applyFog(*s.fragU, key.llvmpipe(), interp(s.fog), rgba);
    }
    if (ops & FragOp::kAlphaTest) {  // §4.1.4, on the clamped alpha
      ++st.alphaTestedQuads;
      live &= alphaPasses(*s.fragU, key.llvmpipe(), lanes::clamp01(rgba[3]));
      if (!live) return;
    }
    if (lateDepth) {
      if (key.depthFunc() != DepthFunc::Off || (ops & FragOp::kStencil)) {
        live = stencilDepthStage(key, s, fb, fx, fy, row0, row1, rightEdge, rows, live, st);
        if (!live) return;
      }
      st.samplesPassed += kLaneCount[live];
      if (key.colorWrite() == 0) return;
    }
  }
  if (!earlyDepth && !lateDepth) st.samplesPassed += kLaneCount[live];

  // To unorm8 (round half to even of v*255, SPEC_NOTES 0), colour mask and write (§4.2.2).
  // Byte c of a pixel word is channel c in memory order (little-endian hosts).
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "colour words assume little-endian");
  uint32_t* color = fb.color.data();
  U4 px;
  if (ops & (FragOp::kBlend | FragOp::kLogicOp)) {
    const U4 dst = loadQuadInTile(color, row0, row1, rightEdge, rows);
    st.blendedFragments += kLaneCount[live];
    px = (ops & FragOp::kLogicOp) ? logicOpQuad(*s.fragU, lanes::packUnorm8(rgba[0], rgba[1], rgba[2], rgba[3]), dst)
                                  : blendQuad(*s.fragU, key.llvmpipe(), rgba, dst);
  } else {
    px = lanes::packUnorm8(rgba[0], rgba[1], rgba[2], rgba[3]);
  }
  const uint32_t cw = key.colorWrite();
  const uint32_t writeMask = (cw & 1 ? 0xffu : 0u) | (cw & 2 ? 0xff00u : 0u) | (cw & 4 ? 0xff0000u : 0u) |
                             (cw & 8 ? 0xff000000u : 0u);
  if (writeMask != 0xffffffffu) {
    const U4 old = loadQuadInTile(color, row0, row1, rightEdge, rows);
    const U4 m = hn::Set(lanes::DU(), writeMask);
    px = hn::Or(hn::And(px, m), hn::AndNot(m, old));
  }
  storeQuadLive(color, row0, row1, px, live);
  st.written += kLaneCount[live];
}

}  // namespace gl_compat::fragment
