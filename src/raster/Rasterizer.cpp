// src/raster/Rasterizer.cpp — triangle setup and the raster core: fixed-point edge functions
// on the 1/256-pixel lattice, 2x2 quads with coverage masks handed to the fragment pipeline
// (raster/FragmentPipeline.h). One generic body, instantiated on RasterKey values for speed
// (DESIGN.md "State, keys, uniforms"); GL_COMPAT_GENERIC=1 forces the runtime-key instance of
// the same body.
//
// Two numerics (DESIGN.md "Numerics", RasterKey::llvmpipeNumerics):
// - exact: planes derived in double from GL window coordinates and rounded once to float,
//   evaluated as (c + dx*x) + dy*y.
// - llvmpipe: the reference's arithmetic, measured bit-exact on Mesa 22.3.6 llvmpipe (LLVM 15,
//   AVX-512 host) against 46,702 depth values of 150 random triangles (conformance/cases/
//   depth_probe.cpp pins it down). Window y runs down (y_down = H - y, rows H-1-py), as
//   gallium rasterizes OSMesa's buffer; the vertex stage delivers y already flipped. Setup is
//   llvmpipe's (lp_state_setup.c): in float, from the unsnapped vertices in the order it
//   receives them, which is (v1, v0, v2) for a triangle clockwise in GL terms
//   (lp_setup_tri.c triangle_cw with the last vertex provoking) — so the planes depend on the
//   vertex order, as the reference's do. Evaluation is at integer pixel coordinates, the
//   pixel centre being folded into a0, with two fused multiply-adds fma(dady, y, fma(dadx,
//   x, a0)) (lp_bld_interp.c uses lp_build_fmuladd, which LLVM makes a real FMA on this CPU;
//   unfused variants miss 13-35 % of the probed values). Depth then goes to z24 as in both
//   profiles (round-half-even of z * (2^24 - 1) in float: lp_build_clamped_float_to_unsigned_norm
//   for 24 = mantissa + 1 bits). The fused multiply-add runs on the FMA unit when the CPU has
//   one (the *Fma cores below are built for it) and through libm's correctly rounded fmaf
//   otherwise: the same bits either way.
#include "raster/Raster.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <utility>

#include "raster/FragmentPipeline.h"
#include "raster/FusedCores.h"
#include "raster/SimdLevel.h"
#include "raster/Lanes.h"
#include "raster/Numeric.h"
#include "raster/PrimitiveSink.h"
#include "raster/Setup.h"
#include "raster/QuadSetup.h"

namespace gl_compat {
namespace {

// Subpixel precision: vertices snap to 1/256 pixel, round to nearest (SPEC_NOTES 5.1,
// llvmpipe FIXED_ORDER 8). Window coordinates are bounded by clipping to the viewport, whose
// origin is clamped to ±16384 and size to 16384 (api_state.cpp glViewport): x, y lie in
// [-2^14, 2^15], snapped coordinates in [-2^22, 2^23], edge deltas below 2^24, A and B below
// 2^32, and every edge-function term (A*px with px < 2^14, C = dy*X - dx*Y) below 2^49 < 2^63.
constexpr int kSubpixelBits = 8;
constexpr float kSubpixelScale = float(1 << kSubpixelBits);

std::atomic<GLCompatTriangleHook> gHook{nullptr};
std::atomic<void*> gHookUser{nullptr};

// The per-quad pipeline (keys, texturing, depth, colour): raster/FragmentPipeline.h.
using namespace fragment;


// Blocks of 8x8 pixels are classified against the three edges first: wholly outside one edge
// (skipped), wholly inside all three (quads need no edge test), or partial.
constexpr int kBlock = 8;

template <class K>
void rasterCore(const K& key, const Setup& s, Framebuffer& fb, LocalStats& st) {
  const int par = s.rowParity;  // quad rows start at qy ≡ par (mod 2), blocks at by ≡ par (mod 8)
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
        // Lanes outside the candidate rectangle (the quad grid is aligned to rowParity rows).
        unsigned rowMask = 0xF;
        if (qy < s.y0) rowMask &= 0xC;
        if (qy + 1 >= s.y1) rowMask &= 0x3;
        for (int qx = std::max(bx, qx0); qx < xEnd; qx += 2) {
          unsigned m = rowMask;
          if (qx < s.x0) m &= 0xA;
          if (qx + 1 >= s.x1) m &= 0x5;
          if (!full) {
            for (int k = 0; k < 3; ++k) {
              const int64_t a = s.A[k], b = s.B[k], v = a * qx + b * qy + s.C[k];
              m &= (v >= 0 ? 1u : 0u) | (v + a >= 0 ? 2u : 0u) | (v + b >= 0 ? 4u : 0u) |
                   (v + a + b >= 0 ? 8u : 0u);
            }
          }
          if (m) shadeQuad(key, s, fb, qx, qy, m, st);
        }
      }
    }
  }
}

template <RasterKey K>
void coreStatic(const Setup& s, Framebuffer& fb, const RasterKey&, LocalStats& st) {
  rasterCore(StaticKey<K>{}, s, fb, st);
}
void coreGeneric(const Setup& s, Framebuffer& fb, const RasterKey& k, LocalStats& st) {
  rasterCore(DynamicKey{k}, s, fb, st);
}

// The same bodies built for an FMA unit, for the llvmpipe numerics: flatten inlines the whole
// core, so lanes::fmaExact becomes vfmadd instructions instead of libm calls. Only chosen
// when the CPU has FMA (and so AVX); the arithmetic is IEEE either way, so the pixels do not
// depend on which core runs (DESIGN.md Numerics: bit-identical whatever the target).
#if defined(__x86_64__) && defined(__GNUC__)
#define GL_COMPAT_FMA_CORES 1
template <RasterKey K>
__attribute__((target("fma"), flatten)) void coreStaticFma(const Setup& s, Framebuffer& fb,
                                                           const RasterKey&, LocalStats& st) {
  rasterCore(StaticKey<K>{}, s, fb, st);
}
__attribute__((target("fma"), flatten)) void coreGenericFma(const Setup& s, Framebuffer& fb,
                                                            const RasterKey& k, LocalStats& st) {
  rasterCore(DynamicKey{k}, s, fb, st);
}
// The FMA instances are chosen per triangle: a GL_COMPAT_SIMD cap (raster/SimdLevel.h) applies to
// contexts and draws from then on.
bool cpuHasFma() { return simdAllows(SimdLevel::Fma); }
#endif

// The keys worth a specialisation: smooth/flat × perspective/affine × depth off/LESS/LEQUAL,
// in each numerics profile, untextured and with texture unit 0 alone.
constexpr RasterKey mk(DepthFunc f, bool smooth, bool persp, bool llvmpipe, uint8_t tex) {
  RasterKey k{};
  k.texUnits = tex;
  k.depthFunc = f;
  k.depthWrite = f != DepthFunc::Off;
  k.smooth = smooth;
  k.perspective = persp;
  k.llvmpipeNumerics = llvmpipe;
  return k;
}
#define GL_COMPAT_KEYS(P, T)                                                                     \
  mk(DepthFunc::Off, true, false, P, T), mk(DepthFunc::Off, true, true, P, T),                   \
      mk(DepthFunc::Off, false, false, P, T), mk(DepthFunc::Off, false, true, P, T),             \
      mk(DepthFunc::Less, true, false, P, T), mk(DepthFunc::Less, true, true, P, T),             \
      mk(DepthFunc::Less, false, false, P, T), mk(DepthFunc::Less, false, true, P, T),           \
      mk(DepthFunc::LEqual, true, false, P, T), mk(DepthFunc::LEqual, true, true, P, T),         \
      mk(DepthFunc::LEqual, false, false, P, T), mk(DepthFunc::LEqual, false, true, P, T)
constexpr RasterKey kSpecialised[] = {GL_COMPAT_KEYS(false, 0), GL_COMPAT_KEYS(true, 0),
                                      GL_COMPAT_KEYS(false, 1), GL_COMPAT_KEYS(true, 1)};
#undef GL_COMPAT_KEYS

template <RasterKey K>
constexpr CoreFn fmaCore() {
#if GL_COMPAT_FMA_CORES
  if constexpr (K.llvmpipeNumerics) return &coreStaticFma<K>;
#endif
  return &coreStatic<K>;
}
template <size_t... I>
constexpr std::array<CoreFn, sizeof...(I)> makeTable(std::index_sequence<I...>) {
  return {&coreStatic<kSpecialised[I]>...};
}
template <size_t... I>
constexpr std::array<CoreFn, sizeof...(I)> makeFmaTable(std::index_sequence<I...>) {
  return {fmaCore<kSpecialised[I]>()...};
}
constexpr auto kTable = makeTable(std::make_index_sequence<std::size(kSpecialised)>{});
constexpr auto kFmaTable = makeFmaTable(std::make_index_sequence<std::size(kSpecialised)>{});

// Where a key would sit in kSpecialised (checked below), so selection is one comparison.
constexpr size_t specialisedIndex(const RasterKey& k) {
  const size_t d = k.depthFunc == DepthFunc::Off ? 0 : k.depthFunc == DepthFunc::Less ? 1 : 2;
  return (k.texUnits == 1 ? 24 : 0) + (k.llvmpipeNumerics ? 12 : 0) + d * 4 + (k.smooth ? 0 : 2) +
         (k.perspective ? 1 : 0);
}
constexpr bool indexMatchesTable() {
  for (size_t i = 0; i < std::size(kSpecialised); ++i)
    if (specialisedIndex(kSpecialised[i]) != i) return false;
  return true;
}
static_assert(indexMatchesTable());

// Keys compare as their bytes (no padding: checked here).
static_assert(sizeof(RasterKey) <= 16 && std::has_unique_object_representations_v<RasterKey>);
inline bool sameKey(const RasterKey& a, const RasterKey& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline CoreFn selectCore(const RasterKey& k, bool forceGeneric) {
#if GL_COMPAT_FMA_CORES
  const bool fma = k.llvmpipeNumerics && cpuHasFma();
#else
  const bool fma = false;
#endif
  if (!forceGeneric) {
    const size_t i = specialisedIndex(k);
    if (sameKey(kSpecialised[i], k)) return fma ? kFmaTable[i] : kTable[i];
  }
#if GL_COMPAT_FMA_CORES
  if (fma) return &coreGenericFma;
#endif
  return &coreGeneric;
}

void offsetDepthPlane(const RasterState& rs, Plane& z);  // defined with rasterQuad below
float llvmpipeFillOffset(const RasterState& rs, const WinVertex& v0, const WinVertex& v1, const WinVertex& v2);

inline int64_t floorDiv(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

// Plane through three values at the (unsnapped) vertex positions, evaluated at pixel centres.
Plane makePlane(const double x[3], const double y[3], double det, float a0, float a1, float a2) {
  Plane p;
  const double d1 = double(a1) - a0, d2 = double(a2) - a0;
  const double dx = (d1 * (y[2] - y[0]) - d2 * (y[1] - y[0])) / det;
  const double dy = (d2 * (x[1] - x[0]) - d1 * (x[2] - x[0])) / det;
  p.dx = float(dx);
  p.dy = float(dy);
  p.c = float(double(a0) + dx * (0.5 - x[0]) + dy * (0.5 - y[0]));
  return p;
}

// The llvmpipe numerics' setup (lp_state_setup.c init_args / calc_coef4, reproduced from its
// observable arithmetic): everything in float, each operation rounded, from the vertices in
// the order given, y down. With d01 = a0 - a1 and d20 = a2 - a0:
//   dadx = d01 * (dy20 / area) - d20 * (dy01 / area)
//   dady = d20 * (dx01 / area) - d01 * (dx20 / area)
//   c    = a0 - (dadx * (x0 - 0.5) + dady * (y0 - 0.5))
// where dxij = xi - xj, area = dx01 * dy20 - dy01 * dx20, and "/ area" is a multiply by the
// float reciprocal 1 / area. No multiply-add is fused here (a fused setup misses 2-5 % of the
// probed depth values).
struct FloatSetup {
  float x0c, y0c, dx01o, dy01o, dx20o, dy20o;
  FloatSetup(const WinVertex& v0, const WinVertex& v1, const WinVertex& v2) {
    x0c = v0.x - 0.5f;
    y0c = v0.y - 0.5f;
    const float dx01 = v0.x - v1.x, dy01 = v0.y - v1.y;
    const float dx20 = v2.x - v0.x, dy20 = v2.y - v0.y;
    const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
    dx01o = dx01 * ooa;
    dy01o = dy01 * ooa;
    dx20o = dx20 * ooa;
    dy20o = dy20 * ooa;
  }
  Plane plane(float a0, float a1, float a2) const {
    const float d01 = a0 - a1, d20 = a2 - a0;
    Plane p;
    p.dx = d01 * dy20o - d20 * dy01o;
    p.dy = d20 * dx01o - d01 * dx20o;
    p.c = a0 - (p.dx * x0c + p.dy * y0c);
    return p;
  }
};

// Setup::white: the primary colour is exactly 1 at every pixel. Flat: the provoking colour.
// Smooth and affine: every colour plane is (1, 0, 0), which both profiles' evaluations,
// fma(±0, y, fma(±0, x, 1)) and (1 + ±0·x) + ±0·y, give as exactly 1 at any pixel. Perspective
// colours are multiplied by w and may round below 1.
bool isWhite(const RasterKey& key, const Setup& s) {
  for (int c = 0; c < 4; ++c) {
    if (!key.smooth) {
      if (s.flat[c] != 1.0f) return false;
    } else if (key.perspective || s.col[c].c != 1.0f || s.col[c].dx != 0.0f || s.col[c].dy != 0.0f) {
      return false;
    }
  }
  return true;
}

// Setup::colourIsOow: perspective smooth colour planes that are the 1/w plane's bits.
bool colourIsOow(const RasterKey& key, const Setup& s) {
  if (!key.perspective || !key.smooth) return false;
  for (int c = 0; c < 4; ++c)
    if (std::memcmp(&s.col[c], &s.oow, sizeof(Plane)) != 0) return false;
  return true;
}

// One thread: shade now. Several: keep the set-up (a copy) for the tile workers.
void shadeOrKeep(const RasterState& rs, const Setup& s, const RasterKey& key) {
  CoreFn core = nullptr;
  // The common textured keys: the fused core (FusedBlock.h; same pixels, fewer operations).
  if (!rs.forceGeneric && !rs.countSamples && key.texUnits == 1) core = fused::selectFusedCore(key, rs.tex);
  if (!core) core = selectCore(key, rs.forceGeneric);
  // A small triangle is shaded at once while the binner keeps nothing (the pixel order stays the
  // submission order): keeping it costs two copies of its ~600-byte Setup and the binning, more
  // than shading its few pixels (list_bench, 100k triangles of ~3x3 px at 512x512, 2 threads:
  // 75 ms binned against 31 ms on one thread). Once one triangle is kept, the rest of the draw
  // is kept too, until finishRaster.
  constexpr int64_t kBinMinPixels = 64;
  if (rs.binner && !rs.countSamples &&
      (rs.binnerHolds || int64_t(s.x1 - s.x0) * int64_t(s.y1 - s.y0) >= kBinMinPixels)) {
    rs.binnerHolds = true;
    rs.binner->add(s, key, core, *rs.fb, *rs.stats);
    return;
  }
  LocalStats st;
  core(s, *rs.fb, key, st);
  st.addTo(*rs.stats);
  st.addToTotals(rs.totals);
}

}  // namespace

unsigned rasterThreadsFromEnv() {
  if (const char* e = std::getenv("GL_COMPAT_THREADS"); e && *e) {
    char* end = nullptr;
    const long n = std::strtol(e, &end, 10);
    if (*end == '\0' && n >= 1) return unsigned(std::min<long>(n, 256));
  }
  const unsigned hw = std::thread::hardware_concurrency();
  return hw ? hw : 1;
}

void finishRaster(const RasterState& rs) {
  if (rs.binner) rs.binner->flush();
  rs.binnerHolds = false;
}

bool rasterRunsGeneric(const RasterKey& key, bool forceGeneric) {
  if (forceGeneric) return true;
  RasterKey k = key;
  k.perspective = true;  // both variants of a specialised key are in the table
  return !sameKey(kSpecialised[specialisedIndex(k)], k);
}

void currentTriangleHook(GLCompatTriangleHook* hook, void** user) {
  *hook = gHook.load(std::memory_order_acquire);
  *user = gHookUser.load(std::memory_order_acquire);
}

void rasterTriangle(const RasterState& rs, const WinVertex& v0, const WinVertex& v1,
                    const WinVertex& v2, const float* flatColor, const float* flatSpec) {
  if (rs.sink) return sinkTriangle(rs, v0, v1, v2);  // selection or feedback (§5.2, §5.3)
  GLCompatStats& st = *rs.stats;
  const WinVertex* v[3] = {&v0, &v1, &v2};
  // llvmpipe numerics: y is the reference's y-down window coordinate (Raster.h).
  const bool lp = rs.key.llvmpipeNumerics;
  const int fbHeight = rs.fb->height;
  // Snap: X = round((x - 0.5) * 256): pixel centres land on multiples of 256 (SPEC_NOTES 5.1).
  // A y-down coordinate snaps the same way and is mirrored onto the GL lattice exactly:
  // y-down row H-1-r has its centre at 256*(H-1-r), GL row r at 256*r.
  int64_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v[i]->x) || !std::isfinite(v[i]->y) || !std::isfinite(v[i]->z)) {
      ++st.trianglesDegenerate;
      return;
    }
    X[i] = roundEven((v[i]->x - 0.5f) * kSubpixelScale);
    Y[i] = roundEven((v[i]->y - 0.5f) * kSubpixelScale);
    if (lp) Y[i] = int64_t(fbHeight - 1) * 256 - Y[i];
  }
  const int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
  if (area == 0) {
    ++st.trianglesDegenerate;
    return;
  }
  const bool ccw = area > 0;
  const bool front = ccw == rs.frontIsCCW;
  if ((front && rs.cullFront) || (!front && rs.cullBack)) {
    ++st.trianglesCulled;
    return;
  }
  if (rs.hook) {
    auto gy = [&](float y) { return lp ? double(fbHeight) - y : double(y); };  // GL window y
    const double xy[6] = {v0.x, gy(v0.y), v1.x, gy(v1.y), v2.x, gy(v2.y)};
    rs.hook(rs.hookUser, xy);
  }

  Setup s;
  // Edges of the counter-clockwise order (y up): interior to the left of each directed edge.
  const int order[3] = {0, ccw ? 1 : 2, ccw ? 2 : 1};
  for (int k = 0; k < 3; ++k) {
    const int a = order[k], b = order[(k + 1) % 3];
    const int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
    // Tie rule (SPEC_NOTES 5.1, llvmpipe bottom_edge_rule): a centre exactly on a left edge
    // (dy < 0 going counter-clockwise) or a bottom edge (dy == 0, dx > 0) is inside.
    const bool inclusive = dy < 0 || (dy == 0 && dx > 0);
    s.A[k] = -dy * (1 << kSubpixelBits);
    s.B[k] = dx * (1 << kSubpixelBits);
    s.C[k] = dy * X[a] - dx * Y[a] + (inclusive ? 0 : -1);
  }
  const int64_t xmin = std::min({X[0], X[1], X[2]}), xmax = std::max({X[0], X[1], X[2]});
  const int64_t ymin = std::min({Y[0], Y[1], Y[2]}), ymax = std::max({Y[0], Y[1], Y[2]});
  s.x0 = int(std::max<int64_t>(rs.rect[0], -floorDiv(-xmin, 256)));
  s.y0 = int(std::max<int64_t>(rs.rect[1], -floorDiv(-ymin, 256)));
  s.x1 = int(std::min<int64_t>(rs.rect[2], floorDiv(xmax, 256) + 1));
  s.y1 = int(std::min<int64_t>(rs.rect[3], floorDiv(ymax, 256) + 1));
  if (s.x0 >= s.x1 || s.y0 >= s.y1) return;
  ++st.trianglesRasterized;

  // Attribute planes from the unsnapped float positions (SPEC_NOTES 5.2).
  RasterKey key = rs.key;
  if (rs.polygonStipple) key.fragOps |= FragOp::kStipple;  // filled polygons only (§3.5.2)
  const bool colorSum = (key.fragOps & FragOp::kColorSum) != 0, fog = (key.fragOps & FragOp::kFog) != 0;
  // Interpolated attributes other than z: then the 1/w divide is needed unless every w is equal.
  const bool interpolates = key.smooth || key.texUnits || fog;
  s.fragU = &rs.frag;
  if (colorSum && !key.smooth && flatSpec)
    for (int c = 0; c < 3; ++c) s.flatSpec[c] = flatSpec[c];
  if (lp) {
    // The reference's colours are always perspective-corrected (LP_INTERP_PERSPECTIVE); with
    // every 1/w exactly 1 that gives the affine result bit for bit, so only then go affine.
    key.perspective = interpolates && !(v0.oow == 1.0f && v1.oow == 1.0f && v2.oow == 1.0f);
    const WinVertex& a = ccw ? v0 : v1;
    const WinVertex& b = ccw ? v1 : v0;
    const FloatSetup fs(a, b, v2);
    s.yFlip = fbHeight - 1;
    s.rowParity = uint8_t(fbHeight & 1);
    s.z = fs.plane(a.z, b.z, v2.z);
    if (rs.fillOffset) s.zOffset = llvmpipeFillOffset(rs, a, b, v2);  // polygon offset (below)
    if (key.perspective) s.oow = fs.plane(a.oow, b.oow, v2.oow);
    if (key.perspective && key.smooth) {
      for (int c = 0; c < 4; ++c)
        s.col[c] = fs.plane(a.color[c] * a.oow, b.color[c] * b.oow, v2.color[c] * v2.oow);
    } else if (key.smooth) {
      for (int c = 0; c < 4; ++c) s.col[c] = fs.plane(a.color[c], b.color[c], v2.color[c]);
    }
    if (!key.smooth)
      for (int c = 0; c < 4; ++c) s.flat[c] = flatColor[c];
    s.white = isWhite(key, s);
    s.colourIsOow = colourIsOow(key, s);
    for (unsigned m = key.texUnits; m; m &= m - 1) {
      const int u = __builtin_ctz(m);
      // Affine with q = 1 at every vertex: the q plane is exactly (1, 0, 0), so the divide the
      // reference does changes nothing and is skipped.
      if (!key.perspective && a.tex[u][3] == 1.0f && b.tex[u][3] == 1.0f && v2.tex[u][3] == 1.0f)
        s.texQ1 |= uint8_t(1u << u);
      for (int k = 0; k < 4; ++k)
        s.tex[u][k] = key.perspective ? fs.plane(a.tex[u][k] * a.oow, b.tex[u][k] * b.oow, v2.tex[u][k] * v2.oow)
                                      : fs.plane(a.tex[u][k], b.tex[u][k], v2.tex[u][k]);
    }
    if (colorSum && key.smooth)
      for (int c = 0; c < 3; ++c)
        s.spec[c] = key.perspective ? fs.plane(a.spec[c] * a.oow, b.spec[c] * b.oow, v2.spec[c] * v2.oow)
                                    : fs.plane(a.spec[c], b.spec[c], v2.spec[c]);
    if (fog)
      s.fog = key.perspective ? fs.plane(a.fogc * a.oow, b.fogc * b.oow, v2.fogc * v2.oow)
                              : fs.plane(a.fogc, b.fogc, v2.fogc);
    s.texU = &rs.tex;
    shadeOrKeep(rs, s, key);
    return;
  }
  const double px[3] = {v0.x, v1.x, v2.x}, py[3] = {v0.y, v1.y, v2.y};
  double det = (px[1] - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (py[1] - py[0]);
  if (det == 0.0) det = 1e-30;  // snapped area is non-zero: keep planes finite
  s.z = makePlane(px, py, det, v0.z, v1.z, v2.z);
  if (rs.fillOffset) offsetDepthPlane(rs, s.z);
  key.perspective = interpolates && !(v0.oow == v1.oow && v1.oow == v2.oow);
  if (key.perspective) s.oow = makePlane(px, py, det, v0.oow, v1.oow, v2.oow);
  if (key.smooth) {
    if (key.perspective) {
      for (int c = 0; c < 4; ++c)
        s.col[c] = makePlane(px, py, det, v0.color[c] * v0.oow, v1.color[c] * v1.oow,
                             v2.color[c] * v2.oow);
    } else {
      for (int c = 0; c < 4; ++c)
        s.col[c] = makePlane(px, py, det, v0.color[c], v1.color[c], v2.color[c]);
    }
  } else {
    for (int c = 0; c < 4; ++c) s.flat[c] = flatColor[c];
  }
  s.white = isWhite(key, s);
  s.colourIsOow = colourIsOow(key, s);
  for (unsigned m = key.texUnits; m; m &= m - 1) {
    const int u = __builtin_ctz(m);
    if (v0.tex[u][3] == 1.0f && v1.tex[u][3] == 1.0f && v2.tex[u][3] == 1.0f) s.texQ1 |= uint8_t(1u << u);
    for (int k = 0; k < 4; ++k)
      s.tex[u][k] = key.perspective
                        ? makePlane(px, py, det, v0.tex[u][k] * v0.oow, v1.tex[u][k] * v1.oow, v2.tex[u][k] * v2.oow)
                        : makePlane(px, py, det, v0.tex[u][k], v1.tex[u][k], v2.tex[u][k]);
  }
  if (colorSum && key.smooth)
    for (int c = 0; c < 3; ++c)
      s.spec[c] = key.perspective ? makePlane(px, py, det, v0.spec[c] * v0.oow, v1.spec[c] * v1.oow, v2.spec[c] * v2.oow)
                                  : makePlane(px, py, det, v0.spec[c], v1.spec[c], v2.spec[c]);
  if (fog)
    s.fog = key.perspective ? makePlane(px, py, det, v0.fogc * v0.oow, v1.fogc * v1.oow, v2.fogc * v2.oow)
                            : makePlane(px, py, det, v0.fogc, v1.fogc, v2.fogc);
  s.texU = &rs.tex;
  shadeOrKeep(rs, s, key);
}

}  // namespace gl_compat

extern "C" GLAPI void GLAPIENTRY gl_compatSetTriangleHook(GLCompatTriangleHook hook, void* user) {
  gl_compat::gHookUser.store(user, std::memory_order_release);
  gl_compat::gHook.store(hook, std::memory_order_release);
}

// ---- Line and point quads (raster/QuadSetup.h): the corners and planes come from the line and
// point setups; here they become two triangles' edge functions with the triangle tie rule (each
// centre on the shared diagonal goes to exactly one of them, so the pair covers what the quad
// covers), and the planes are used as given.
namespace gl_compat {

// Polygon offset of a filled triangle's depth plane (RasterState::fillOffset): the slope from the
// plane itself, the unit 2/(2^24 - 1) (the reference's: two z24 steps per unit, probed), the
// result clamped per fragment where depth is converted.
namespace {
void offsetDepthPlane(const RasterState& rs, Plane& z) {
  const float m = std::max(std::fabs(z.dx), std::fabs(z.dy));
  z.c += float(double(rs.offsetUnits) * (2.0 / 16777215.0)) + m * rs.offsetFactor;
}

// The llvmpipe profile's polygon offset (GL 1.5 §3.5.5; measured on Mesa 22.3.6, 185,989
// fragments of 600 random triangles under 36 factor/units pairs, every stored z24 equal): the
// setup derives the slopes from the vertices in its order (v0, v1, v2 as FloatSetup takes them),
// |(dz20·dy01 − dy20·dz01) / area| and |(dx20·dz01 − dz20·dx01) / area| (products with the float
// 1/area), o = fl(units · 2/(2^24 − 1)) + max · factor in float, and each fragment's depth is
// fl(z(x, y) + o), clamped to [0, 1] where it is converted; the z plane itself is not offset.
// Offsetting the plane's constant instead (offsetDepthPlane) misses 23 % of those fragments by
// 1-24 units.
float llvmpipeFillOffset(const RasterState& rs, const WinVertex& v0, const WinVertex& v1, const WinVertex& v2) {
  const float dx01 = v0.x - v1.x, dy01 = v0.y - v1.y, dz01 = v0.z - v1.z;
  const float dx20 = v2.x - v0.x, dy20 = v2.y - v0.y, dz20 = v2.z - v0.z;
  const float ooa = 1.0f / (dx01 * dy20 - dy01 * dx20);
  const float dzdx = std::fabs((dz20 * dy01 - dy20 * dz01) * ooa);
  const float dzdy = std::fabs((dx20 * dz01 - dz20 * dx01) * ooa);
  const float m = (dzdx > dzdy || std::isnan(dzdx) || std::isnan(dzdy)) ? dzdx : dzdy;  // unordered or greater
  return float(double(rs.offsetUnits) * (2.0 / 16777215.0)) + m * rs.offsetFactor;
}

}  // namespace

void rasterQuad(const RasterState& rs, const QuadSetup& q) {
  const bool lp = rs.key.llvmpipeNumerics;
  const int fbHeight = rs.fb->height;
  // Mirror the y-down rows onto the GL lattice, exactly as rasterTriangle does.
  int64_t X[4], Y[4];
  for (int i = 0; i < 4; ++i) {
    X[i] = q.X[i];
    Y[i] = int64_t(fbHeight - 1) * 256 - q.Y[i];
  }
  RasterKey key = rs.key;
  key.perspective = q.perspective;
  Setup s;
  s.fragU = &rs.frag;
  s.texU = &rs.tex;
  s.texQ1 = q.texQ1;
  for (int c = 0; c < 4; ++c) s.flat[c] = q.flat[c];
  for (int c = 0; c < 3; ++c) s.flatSpec[c] = q.flatSpec[c];
  // Planes: the llvmpipe core evaluates at y-down rows (Setup::yFlip) as given; the exact core at
  // GL rows r = H-1-row: c + dy*(H-1) - dy*r.
  auto conv = [&](const Plane& p) {
    if (lp) return p;
    Plane o;
    o.c = p.c + p.dy * float(fbHeight - 1);
    o.dx = p.dx;
    o.dy = -p.dy;
    return o;
  };
  s.z = conv(q.z);
  s.oow = conv(q.oow);
  for (int c = 0; c < 4; ++c) s.col[c] = conv(q.col[c]);
  for (unsigned m = key.texUnits; m; m &= m - 1) {
    const int u = __builtin_ctz(m);
    for (int k = 0; k < 4; ++k) s.tex[u][k] = conv(q.tex[u][k]);
  }
  for (int c = 0; c < 3; ++c) s.spec[c] = conv(q.spec[c]);
  s.fog = conv(q.fog);
  s.yFlip = lp ? fbHeight - 1 : 0;
  s.rowParity = lp ? uint8_t(fbHeight & 1) : uint8_t(0);
  s.white = isWhite(key, s);
  s.colourIsOow = colourIsOow(key, s);
  static constexpr int kTris[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (const auto& t : kTris) {
    const int64_t tx[3] = {X[t[0]], X[t[1]], X[t[2]]}, ty[3] = {Y[t[0]], Y[t[1]], Y[t[2]]};
    const int64_t area = (tx[1] - tx[0]) * (ty[2] - ty[0]) - (tx[2] - tx[0]) * (ty[1] - ty[0]);
    if (area == 0) continue;
    const bool ccw = area > 0;
    const int order[3] = {0, ccw ? 1 : 2, ccw ? 2 : 1};
    for (int k = 0; k < 3; ++k) {
      const int a = order[k], b = order[(k + 1) % 3];
      const int64_t dx = tx[b] - tx[a], dy = ty[b] - ty[a];
      const bool inclusive = dy < 0 || (dy == 0 && dx > 0);  // as rasterTriangle
      s.A[k] = -dy * (1 << kSubpixelBits);
      s.B[k] = dx * (1 << kSubpixelBits);
      s.C[k] = dy * tx[a] - dx * ty[a] + (inclusive ? 0 : -1);
    }
    const int64_t xmin = std::min({tx[0], tx[1], tx[2]}), xmax = std::max({tx[0], tx[1], tx[2]});
    const int64_t ymin = std::min({ty[0], ty[1], ty[2]}), ymax = std::max({ty[0], ty[1], ty[2]});
    s.x0 = int(std::max<int64_t>(rs.rect[0], -floorDiv(-xmin, 256)));
    s.y0 = int(std::max<int64_t>(rs.rect[1], -floorDiv(-ymin, 256)));
    s.x1 = int(std::min<int64_t>(rs.rect[2], floorDiv(xmax, 256) + 1));
    s.y1 = int(std::min<int64_t>(rs.rect[3], floorDiv(ymax, 256) + 1));
    if (s.x0 >= s.x1 || s.y0 >= s.y1) continue;
    shadeOrKeep(rs, s, key);
  }
}

}  // namespace gl_compat
