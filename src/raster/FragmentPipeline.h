// src/raster/FragmentPipeline.h — the per-quad fragment pipeline of the raster core, in the
// order of GL 1.5 chapters 3.8–4.1: texturing (texture units, then the environment chain),
// depth test and write, colour mask and write. Included by Rasterizer.cpp only, which
// instantiates it on keys (DESIGN.md "State, keys, uniforms"): a static key folds every test at
// compile time, a dynamic key (the generic path) tests at run time.
#pragma once
#include <cstddef>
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
// may be writing (TileBinner.h). The top border's dead lanes read the buffer's padding row,
// which no tile owns.
inline lanes::U4 loadQuadInTile(const uint32_t* base, size_t row0, size_t row1, bool rightEdge) {
  if (!rightEdge) return lanes::loadQuad(base + row0, base + row1);
  alignas(16) const uint32_t v[4] = {base[row0], 0u, base[row1], 0u};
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

// One 2x2 quad: lanes 0..3 are (x,y), (x+1,y), (x,y+1), (x+1,y+1) (raster/Lanes.h). The
// stages run in the order of GL 1.5 chapters 3.8–4.1; a stage the key turns off compiles
// away. Each stage computes all four lanes and masks the result with `live`.
template <class K>
inline void shadeQuad(const K& key, const Setup& s, Framebuffer& fb, int qx, int qy, unsigned live,
                      LocalStats& st) {
  namespace hn = lanes::hn;
  using lanes::F4;
  using lanes::U4;
  ++st.quads;
  st.fragments += kLaneCount[live];
  const size_t W = size_t(fb.width);
  const size_t row0 = size_t(qy) * W + size_t(qx), row1 = row0 + W;
  // A quad at the right border of an odd-width buffer has dead lanes 1 and 3 on the first
  // pixels of the next rows, which belong to another tile: they must not be read.
  const bool rightEdge = qx + 1 >= fb.width;
  const F4 fx = lanes::laneX(qx);
  const F4 fy = key.llvmpipe() ? lanes::laneRows(s.yFlip - qy, s.yFlip - qy - 1) : lanes::laneY(qy);

  // Depth test (§4.1.5). z is linear in window space; stored with rounding (SPEC_NOTES 5.3).
  if (key.depthFunc() != DepthFunc::Off) {
    ++st.depthTests;
    const float zmax = key.depth16() ? 65535.0f : 16777215.0f;
    const F4 z = lanes::clamp01(evalPlane(key, s.z, fx, fy));
    const U4 zi = lanes::roundToU32(hn::Mul(z, lanes::splat(zmax)));
    alignas(16) uint32_t storedArr[4];
    U4 stored;
    if (key.depth16()) {
      const uint16_t* d = fb.depth16.data();
      storedArr[0] = d[row0];
      storedArr[1] = d[row0 + 1];
      storedArr[2] = d[row1];
      storedArr[3] = d[row1 + 1];
      stored = hn::Load(lanes::DU(), storedArr);
    } else {
      stored = loadQuadInTile(fb.depth32.data(), row0, row1, rightEdge);
    }
    // Depth values are below 2^24: signed comparisons order them correctly.
    const lanes::I4 a = hn::BitCast(lanes::DI(), zi), b = hn::BitCast(lanes::DI(), stored);
    unsigned pass = 0xF;
    switch (key.depthFunc()) {
      case DepthFunc::Never: pass = 0; break;
      case DepthFunc::Less: pass = lanes::maskBits(lanes::DI(), hn::Lt(a, b)); break;
      case DepthFunc::Equal: pass = lanes::maskBits(lanes::DI(), hn::Eq(a, b)); break;
      case DepthFunc::LEqual: pass = lanes::maskBits(lanes::DI(), hn::Not(hn::Gt(a, b))) ; break;
      case DepthFunc::Greater: pass = lanes::maskBits(lanes::DI(), hn::Gt(a, b)); break;
      case DepthFunc::NotEqual: pass = 0xF & ~lanes::maskBits(lanes::DI(), hn::Eq(a, b)); break;
      case DepthFunc::GEqual: pass = 0xF & ~lanes::maskBits(lanes::DI(), hn::Lt(a, b)); break;
      default: break;
    }
    live &= pass;
    if (!live) return;
    if (key.depthWrite() && !key.depth16()) {
      storeQuadLive(fb.depth32.data(), row0, row1, zi, live);
    } else if (key.depthWrite()) {
      alignas(16) uint32_t zw[4];
      hn::Store(zi, lanes::DU(), zw);
      const size_t idx[4] = {row0, row0 + 1, row1, row1 + 1};
      for (int i = 0; i < 4; ++i) {
        if (!(live & (1u << i))) continue;
        fb.depth16[idx[i]] = uint16_t(zw[i]);
      }
    }
  }

  if (key.colorWrite() == 0) return;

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

  // To unorm8 (round half to even of v*255, SPEC_NOTES 0), colour mask and write (§4.2.2).
  // Byte c of a pixel word is channel c in memory order (little-endian hosts).
  static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "colour words assume little-endian");
  U4 px = lanes::packUnorm8(rgba[0], rgba[1], rgba[2], rgba[3]);
  const uint32_t cw = key.colorWrite();
  const uint32_t writeMask = (cw & 1 ? 0xffu : 0u) | (cw & 2 ? 0xff00u : 0u) | (cw & 4 ? 0xff0000u : 0u) |
                             (cw & 8 ? 0xff000000u : 0u);
  uint32_t* color = fb.color.data();
  if (writeMask != 0xffffffffu) {
    const U4 old = loadQuadInTile(color, row0, row1, rightEdge);
    const U4 m = hn::Set(lanes::DU(), writeMask);
    px = hn::Or(hn::And(px, m), hn::AndNot(m, old));
  }
  storeQuadLive(color, row0, row1, px, live);
  st.written += kLaneCount[live];
}

}  // namespace gl_compat::fragment
