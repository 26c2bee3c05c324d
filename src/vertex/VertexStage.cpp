// src/vertex/VertexStage.cpp — transform, lighting, clip, divide, viewport and assembly (GL 1.5
// §2.10–2.14, SPEC_NOTES 5.5–5.7), and two-sided lighting's colour choice per triangle.
#include "vertex/VertexStage.h"

#include <algorithm>
#include <cmath>

#include "raster/Numeric.h"
#include "raster/PrimitiveSink.h"

namespace gl_compat {
namespace {

constexpr int kFrustumPlanes = 6;
constexpr int kMaxPlanes = kFrustumPlanes + 8;
// Clipping keeps at most one extra vertex per plane.
constexpr int kMaxPolyVerts = 3 + kMaxPlanes;

struct ClipVertex {
  Vec4 clip;
  float dist[kMaxPlanes];
  float color[4];
  float back[4];           // the back colour (VertexState::light.twoSide only)
  float spec[3], backSpec[3];  // secondary colours (VertexState::colorSum only; back: twoSide)
  float fogc;              // fog coordinate (VertexState::fog only)
  Vec4 tex[kMaxTexUnits];  // units of VertexState::texUnits only
  float pointSize;         // GL_POINTS only: the size after attenuation and clamping
  bool generated;  // made by the clipper (VertexState::llvmpipeArithmetic); no initialiser:
                   // the clipper's vertex arrays stay trivially constructed
};

// Clip distances in the reference's plane order (the draw module's bit order): x <= w,
// x >= -w, y <= w, y >= -w, z >= -w, z <= w, then user planes (SPEC_NOTES 5.7).
inline void frustumDistances(const Vec4& c, float* d) {
  d[0] = c.w - c.x;
  d[1] = c.w + c.x;
  d[2] = c.w - c.y;
  d[3] = c.w + c.y;
  d[4] = c.w + c.z;
  d[5] = c.w - c.z;
}

// Clip coordinates as the reference's vertex shader computes them (llvmpipe profile): per
// row, m0*x, then fused multiply-adds with y, z and w in that order (gallivm turns the
// shader's multiply-adds into FMAs on this CPU; measured: with unfused dot products the
// reference's GL_EQUAL redraw of a rotated triangle is not reproduced).
// Built twice (GCC target_clones, chosen once at load by the CPU): with an FMA unit the
// std::fma calls become instructions; without one they are libm's correctly rounded fmaf.
// Same bits either way.
#if defined(__x86_64__) && defined(__GNUC__)
#define GL_COMPAT_FMA_CLONES [[gnu::target_clones("fma", "default")]]
#else
#define GL_COMPAT_FMA_CLONES
#endif
GL_COMPAT_FMA_CLONES [[gnu::noinline]] Vec4 transformFused(const Mat4& m, const Vec4& v) {
  float r[4];
  for (int k = 0; k < 4; ++k) {
    float o = m[0][k] * v.x;
    o = std::fma(m[1][k], v.y, o);
    o = std::fma(m[2][k], v.z, o);
    r[k] = std::fma(m[3][k], v.w, o);
  }
  return Vec4(r[0], r[1], r[2], r[3]);
}

// window = fma(ndc, scale, offset), ndc = clip * (1/w); out of line, which also keeps
// toWindow, and the triangle() it is inlined into, small.
GL_COMPAT_FMA_CLONES [[gnu::noinline]] void viewportFused(float& x, float& y, float& z, const Vec4& clip, float oow,
                                                          const float* scale, const float* offset) {
  x = std::fma(clip.x * oow, scale[0], offset[0]);
  y = std::fma(clip.y * oow, scale[1], offset[1]);
  z = std::fma(clip.z * oow, scale[2], offset[2]);
}

// A vertex of a filled-triangle draw, as the assembler keeps it: 48 bytes where a ClipVertex
// takes 280 (it carries every clip distance and eight texture units). The clip distances are
// recomputed, and a ClipVertex rebuilt, only for the triangles that need clipping; window
// coordinates are computed once per vertex (a strip or fan vertex serves up to three
// triangles). The attributes a draw may not have live in VertexScratch::extra.
struct LeanVertex {
  Vec4 clip;
  float win[4];  // x, y, z, 1/w (the window coordinates of toWindow); only when outMask is 0
  float color[4];
};

}  // namespace

// Per-vertex storage of drawBatch, kept by the context between draws (Context::vertexScratch):
// a fresh std::vector per draw meant 280 bytes per vertex allocated, zeroed and faulted in every
// time (list_bench: 300k vertices, 127k page faults per 6 frames; more system time than user).
struct VertexScratch {
  std::vector<ClipVertex> verts;
  std::vector<uint32_t> outMask;
  std::vector<LeanVertex> lean;
  std::vector<float> extra;
};

std::shared_ptr<VertexScratch> makeVertexScratch() { return std::make_shared<VertexScratch>(); }

namespace {

struct Assembler {
  const VertexState& vs;
  const RasterState& rs;
  std::vector<ClipVertex>& verts;  // lines, points and polygon modes (load(b, false))
  std::vector<uint32_t>& outMask;  // bit p: outside plane p; bit 31: non-finite
  // Filled triangles (load(b, true)): one LeanVertex per vertex, and per vertex extraStride
  // floats of the attributes the draw has, at these offsets (-1: absent): the back colour
  // (two-sided lighting), the secondary colours (colour sum; back: two-sided), the fog
  // coordinate, and 4 per texture unit up to the highest of vs.texUnits.
  std::vector<LeanVertex>& leanVerts;
  std::vector<float>& extra;
  bool lean = false;
  int offBack = -1, offSpec = -1, offBackSpec = -1, offFog = -1, offTex = -1, extraStride = 0;
  const VertexBatch* batch = nullptr;
  int numPlanes;
  bool anyClipped = false;  // some vertex lies outside a clip plane (or is not finite)
  const uint8_t* edgeFlags = nullptr;  // VertexBatch::edgeFlag (polygon modes), null: all true
  size_t edgeFlagCount = 0;

  Assembler(const VertexState& v, const RasterState& r, VertexScratch& s)
      : vs(v), rs(r), verts(s.verts), outMask(s.outMask), leanVerts(s.lean), extra(s.extra),
        numPlanes(kFrustumPlanes + v.numUserPlanes) {}

  bool twoSided() const { return vs.lighting && vs.light.twoSide; }

  void load(const VertexBatch& b, bool leanRecords) {
    batch = &b;
    lean = leanRecords;
    if (lean) {
      int at = 0;
      auto take = [&at](bool on, int floats) { return on ? (at += floats) - floats : -1; };
      offBack = take(twoSided(), 4);
      offSpec = take(vs.colorSum, 3);
      offBackSpec = take(vs.colorSum && twoSided(), 3);
      offFog = take(vs.fog, 1);
      offTex = take(vs.texUnits != 0, 4 * (32 - __builtin_clz(unsigned(vs.texUnits) | 1u)));
      extraStride = at;
    }
    if (lean && extraStride == 0 && plainVertices(b)) loadPlain(b);
    else if (vs.llvmpipeArithmetic) loadAs<true>(b);
    else loadAs<false>(b);
  }

  // Filled triangles whose vertices carry a position and a colour only: no lighting, texture
  // unit, texgen, fog, colour sum, user clip plane or per-vertex material. loadPlain computes
  // for them exactly what loadAs computes (the same functions in the same order), without the
  // per-vertex ClipVertex and the tests of the stages that are off (list_bench: 100k
  // smooth triangles, the common case of an untextured scene).
  bool plainVertices(const VertexBatch& b) const {
    return !vs.lighting && !vs.needEye && !vs.needNormal && !vs.colorSum && !vs.fog && vs.texUnits == 0 &&
           vs.numUserPlanes == 0 && !vs.materialSetups && b.mode != GL_POINTS && !vs.unfilled.active;
  }
  void loadPlain(const VertexBatch& b) {
    const size_t n = b.pos.size();
    outMask.resize(n);
    leanVerts.resize(n);
    extra.clear();
    const Mat4 mvp = vs.mvp;  // a local copy: the stores below cannot alias it
    const Vec4* pos = b.pos.data();
    const Vec4* col = b.color.data();
    LeanVertex* out = leanVerts.data();
    uint32_t* mask = outMask.data();
    bool any = false;
    for (size_t i = 0; i < n; ++i) {
      LeanVertex& lv = out[i];
      lv.clip = transform(mvp, pos[i]);  // unfused, as loadAs
      float d[kFrustumPlanes];
      frustumDistances(lv.clip, d);
      uint32_t m = 0;
      for (int p = 0; p < kFrustumPlanes; ++p)
        if (d[p] < 0.0f) m |= 1u << p;
      if (!(std::isfinite(lv.clip.x) && std::isfinite(lv.clip.y) && std::isfinite(lv.clip.z) &&
            std::isfinite(lv.clip.w)))
        m |= 1u << 31;
      for (int c = 0; c < 4; ++c) lv.color[c] = clamp01(col[i][c]);  // §2.14.6, lighting off
      if (m == 0) windowOf(lv.clip, false, lv.win[0], lv.win[1], lv.win[2], lv.win[3]);
      mask[i] = m;
      any |= m != 0;
    }
    anyClipped |= any;
  }

  // User clip distances (eye space, §2.12) of an object-space position.
  void userDistances(const Vec4& pos, float* d) const {
    const Vec4 eye = transform(vs.modelview, pos);
    for (int p = 0; p < vs.numUserPlanes; ++p) {
      const Vec4& pl = vs.userPlane[p];
      d[kFrustumPlanes + p] = pl.x * eye.x + pl.y * eye.y + pl.z * eye.z + pl.w * eye.w;
    }
  }

  // Window x, y, z and 1/w of clip coordinates (§2.11); `generated`: made by the clipper.
  void windowOf(const Vec4& clip, bool generated, float& x, float& y, float& z, float& oow) const {
    oow = 1.0f / clip.w;
    if (vs.llvmpipeArithmetic && !generated) {
      viewportFused(x, y, z, clip, oow, vs.vpScale, vs.vpOffset);
    } else {
      x = clip.x * oow * vs.vpScale[0] + vs.vpOffset[0];
      y = clip.y * oow * vs.vpScale[1] + vs.vpOffset[1];
      z = clip.z * oow * vs.vpScale[2] + vs.vpOffset[2];
    }
  }

  // The per-vertex counters of loadAs, kept per range so that ranges may run on several threads.
  struct LoadCounts {
    unsigned long long eye = 0, normal = 0, lightTerms = 0, lit = 0, litFast = 0, texGen = 0;
    bool anyClipped = false;
  };
  // Vertices are independent, so with raster threads (rs.binner) a large batch is cut into one
  // contiguous range per thread: each vertex gets the same arithmetic wherever it runs, and the
  // counters are summed after (DESIGN.md Numerics: bit-identical whatever the thread count). The
  // single-threaded vertex stage was a third of a 2-thread sphere_map frame, with the worker idle.
  static constexpr size_t kParallelVertices = 4096;

  template <bool Fused>
  void loadAs(const VertexBatch& b) {
    const size_t n = b.pos.size();
    outMask.resize(n);
    if (lean) {
      leanVerts.resize(n);
      extra.resize(n * size_t(extraStride));
    } else {
      verts.resize(n);
    }
    LoadCounts total;
    if (rs.binner && n >= kParallelVertices) {
      LoadCounts per[kMaxLoadThreads];
      rs.binner->parallelFor(n, kMaxLoadThreads, [&](unsigned w, size_t begin, size_t end) {
        loadRange<Fused>(b, begin, end, per[w]);
      });
      for (const LoadCounts& k : per) {
        total.eye += k.eye, total.normal += k.normal, total.lightTerms += k.lightTerms;
        total.lit += k.lit, total.litFast += k.litFast, total.texGen += k.texGen;
        total.anyClipped |= k.anyClipped;
      }
    } else {
      loadRange<Fused>(b, 0, n, total);
    }
    GLCompatStats& st = *rs.stats;
    st.eyePositionVertices += total.eye;
    st.eyeNormalVertices += total.normal;
    st.lightTerms += total.lightTerms;
    st.litVertices += total.lit;
    st.litFastVertices += total.litFast;
    st.texGenVertices += total.texGen;
    anyClipped |= total.anyClipped;
  }
  static constexpr unsigned kMaxLoadThreads = 16;

  template <bool Fused>
  void loadRange(const VertexBatch& b, size_t begin, size_t end, LoadCounts& k) const {
    ClipVertex leanTmp;  // lean: each vertex is computed here, then the parts the draw has kept
    for (size_t i = begin; i < end; ++i) {
      ClipVertex& cv = lean ? leanTmp : verts[i];
      // The scratch is reused between draws: start a full record from zeros, as a fresh vector
      // gave (a lean one copies out only what is computed below).
      if (!lean) cv = ClipVertex{};
      cv.generated = false;
      // Unfused, ((m0·x + m1·y) + m2·z) + m3·w, in both numerics: the reference's vertex shader
      // does not fuse the MVP transform (probed: fused misses up to 474 of 648 depth values of
      // conformance depth_probe_transform_unfused; this order misses none).
      cv.clip = transform(vs.mvp, b.pos[i]);
      frustumDistances(cv.clip, cv.dist);
      if (vs.numUserPlanes) userDistances(b.pos[i], cv.dist);
      // The eye position and normal only when lighting or a generated coordinate needs them;
      // the reference computes the eye position unfused (probed, TexGen.h).
      Vec4 eye(0.0f);
      Vec3f normal{0, 0, 1};
      const LightingSetup& lit = vs.materialSetups ? vs.materialSetups[vs.materialOf[i]] : vs.light;
      if (vs.needEye || (vs.materialSetups && lit.needEye)) {
        eye = transform(vs.modelview, b.pos[i]);
        ++k.eye;
      }
      if (vs.needNormal) {
        normal = eyeNormal(vs.normalTransform, i < b.normal.size() ? b.normal[i] : Vec3f{0, 0, 1});
        ++k.normal;
      }
      if (vs.lighting) {
        // Lit colours, clamped (§2.14.6), replace the vertex colour (§2.14); with the colour sum
        // on, the specular part goes to the secondary colour (§3.9).
        lightVertex(lit, eye, normal, b.color[i], cv.color, cv.back, &k.lightTerms,
                    vs.colorSum ? cv.spec : nullptr, vs.colorSum ? cv.backSpec : nullptr);
        ++k.lit;
        if (lit.fast) ++k.litFast;
      } else {
        // Colours are clamped to [0,1] per vertex (GL 1.5 §2.14.6, lighting off).
        for (int c = 0; c < 4; ++c) cv.color[c] = clamp01(b.color[i][c]);
        if (vs.colorSum) {
          const Vec4& sc = i < b.secondary.size() ? b.secondary[i] : vs.secondary;
          for (int c = 0; c < 3; ++c) cv.spec[c] = clamp01(sc[c]);
        }
      }
      if (vs.fog) {
        // FRAGMENT_DEPTH: |z_eye| (Mesa's default plane distance, SPEC_NOTES 2), else the
        // current fog coordinate as given.
        if (vs.fogFromDepth) {
          const Mat4& mv = vs.modelview;
          const Vec4& p = b.pos[i];
          cv.fogc = std::fabs(mv[0][2] * p.x + mv[1][2] * p.y + mv[2][2] * p.z + mv[3][2] * p.w);
        } else {
          cv.fogc = i < b.fogCoord.size() ? b.fogCoord[i] : vs.fogCoord;
        }
      }
      // Texgen first, then the unit's texture matrix (§2.10.2, SPEC_NOTES 1).
      for (unsigned m = vs.texUnits; m; m &= m - 1) {
        const int u = __builtin_ctz(m);
        Vec4 tc = b.tex[i * size_t(b.texUnits) + size_t(u)];
        if ((vs.texGenUnits >> u) & 1u) {
          tc = generateTexCoords(vs.texGen[u], tc, b.pos[i], eye, normal);
          ++k.texGen;
        }
        if ((vs.texMatrixIdentity >> u) & 1u) cv.tex[u] = tc;
        else cv.tex[u] = Fused ? transformFused(vs.texMatrix[u], tc) : transform(vs.texMatrix[u], tc);
      }
      if (b.mode == GL_POINTS || vs.unfilled.active) {
        // Attenuation by the eye distance |z_eye| (findings §6.3), clamped even without it.
        float d = 0.0f;
        if (vs.point.attenuate) {
          const Mat4& mv = vs.modelview;
          const Vec4& p = b.pos[i];
          d = std::fabs(mv[0][2] * p.x + mv[1][2] * p.y + mv[2][2] * p.z + mv[3][2] * p.w);
        }
        cv.pointSize = pointSizeFor(vs.point, d);
      } else {
        cv.pointSize = 0.0f;
      }
      uint32_t m = 0;
      for (int p = 0; p < numPlanes; ++p)
        if (cv.dist[p] < 0.0f) m |= 1u << p;
      if (!(std::isfinite(cv.clip.x) && std::isfinite(cv.clip.y) && std::isfinite(cv.clip.z) &&
            std::isfinite(cv.clip.w)))
        m |= 1u << 31;
      outMask[i] = m;
      k.anyClipped |= m != 0;
      if (lean) {
        LeanVertex& lv = leanVerts[i];
        lv.clip = cv.clip;
        for (int c = 0; c < 4; ++c) lv.color[c] = cv.color[c];
        if (m == 0) windowOf(cv.clip, false, lv.win[0], lv.win[1], lv.win[2], lv.win[3]);
        float* e = extra.data() + i * size_t(extraStride);
        if (offBack >= 0)
          for (int c = 0; c < 4; ++c) e[offBack + c] = cv.back[c];
        if (offSpec >= 0)
          for (int c = 0; c < 3; ++c) e[offSpec + c] = cv.spec[c];
        if (offBackSpec >= 0)
          for (int c = 0; c < 3; ++c) e[offBackSpec + c] = cv.backSpec[c];
        if (offFog >= 0) e[offFog] = cv.fogc;
        for (unsigned tm = vs.texUnits; tm; tm &= tm - 1) {
          const int u = __builtin_ctz(tm);
          float* t = e + offTex + 4 * u;
          t[0] = cv.tex[u].x, t[1] = cv.tex[u].y, t[2] = cv.tex[u].z, t[3] = cv.tex[u].w;
        }
      }
    }
  }

  // ---- Lean records (filled triangles).
  const float* extraOf(size_t i) const { return extra.data() + i * size_t(extraStride); }
  // The window vertex of an unclipped lean vertex: what toWindow gives for its ClipVertex.
  void leanWindow(size_t i, WinVertex& w) const {
    const LeanVertex& lv = leanVerts[i];
    w.x = lv.win[0], w.y = lv.win[1], w.z = lv.win[2], w.oow = lv.win[3];
    for (int k = 0; k < 4; ++k) w.color[k] = lv.color[k];
    const float* e = extraOf(i);
    if (vs.colorSum)
      for (int k = 0; k < 3; ++k) w.spec[k] = e[offSpec + k];
    if (vs.fog) w.fogc = e[offFog];
    for (unsigned m = vs.texUnits; m; m &= m - 1) {
      const int u = __builtin_ctz(m);
      for (int k = 0; k < 4; ++k) w.tex[u][k] = e[offTex + 4 * u + k];
    }
  }
  void leanUseBack(WinVertex& w, size_t i) const {
    const float* e = extraOf(i);
    for (int k = 0; k < 4; ++k) w.color[k] = e[offBack + k];
    if (vs.colorSum)
      for (int k = 0; k < 3; ++k) w.spec[k] = e[offBackSpec + k];
  }
  // The full ClipVertex of lean vertex i, for the clipper: the same values load computed (the
  // clip distances recomputed by the same code), zeros where a fresh record had zeros.
  void clipVertexOf(size_t i, ClipVertex& cv) const {
    const LeanVertex& lv = leanVerts[i];
    cv = ClipVertex{};
    cv.generated = false;
    cv.clip = lv.clip;
    frustumDistances(cv.clip, cv.dist);
    if (vs.numUserPlanes) userDistances(batch->pos[i], cv.dist);
    for (int c = 0; c < 4; ++c) cv.color[c] = lv.color[c];
    const float* e = extraOf(i);
    if (offBack >= 0)
      for (int c = 0; c < 4; ++c) cv.back[c] = e[offBack + c];
    if (offSpec >= 0)
      for (int c = 0; c < 3; ++c) cv.spec[c] = e[offSpec + c];
    if (offBackSpec >= 0)
      for (int c = 0; c < 3; ++c) cv.backSpec[c] = e[offBackSpec + c];
    if (offFog >= 0) cv.fogc = e[offFog];
    for (unsigned m = vs.texUnits; m; m &= m - 1) {
      const int u = __builtin_ctz(m);
      const float* t = e + offTex + 4 * u;
      cv.tex[u] = Vec4(t[0], t[1], t[2], t[3]);
    }
    cv.pointSize = 0.0f;  // filled triangles: load's value for them
  }

  WinVertex toWindow(const ClipVertex& c) const {
    WinVertex w;
    windowOf(c.clip, c.generated, w.x, w.y, w.z, w.oow);
    for (int k = 0; k < 4; ++k) w.color[k] = c.color[k];
    if (vs.colorSum)
      for (int k = 0; k < 3; ++k) w.spec[k] = c.spec[k];
    if (vs.fog) w.fogc = c.fogc;
    for (unsigned m = vs.texUnits; m; m &= m - 1) {
      const int u = __builtin_ctz(m);
      w.tex[u][0] = c.tex[u].x;
      w.tex[u][1] = c.tex[u].y;
      w.tex[u][2] = c.tex[u].z;
      w.tex[u][3] = c.tex[u].w;
    }
    return w;
  }

  // Two-sided lighting: whether the triangle shows its back, decided as llvmpipe's setup
  // decides the face it selects colours by (lp_setup_tri.c): the sign of the area of the
  // snapped vertices (1/256 px, SPEC_NOTES 5.1, y mirrored onto the GL lattice in the llvmpipe
  // profile), the same test the rasterizer culls by (raster/Rasterizer.cpp), taken on each
  // triangle after clipping. Zero area (dropped by the rasterizer) counts as front.
  bool showsBack(const WinVertex& a, const WinVertex& b, const WinVertex& c) const {
    const WinVertex* v[3] = {&a, &b, &c};
    int64_t X[3], Y[3];
    for (int i = 0; i < 3; ++i) {
      if (!(std::fabs(v[i]->x) < 2.0e6f && std::fabs(v[i]->y) < 2.0e6f)) return false;  // dropped later
      X[i] = roundEven((v[i]->x - 0.5f) * 256.0f);
      Y[i] = roundEven((v[i]->y - 0.5f) * 256.0f);
      if (vs.llvmpipeArithmetic) Y[i] = int64_t(rs.fb->height - 1) * 256 - Y[i];
    }
    const int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    if (area == 0) return false;
    return (area > 0) != rs.frontIsCCW;
  }
  void useBack(WinVertex& w, const ClipVertex& c) const {
    for (int k = 0; k < 4; ++k) w.color[k] = c.back[k];
    if (vs.colorSum)
      for (int k = 0; k < 3; ++k) w.spec[k] = c.backSpec[k];
  }

  // One triangle of the batch; prov is the provoking vertex (flat shading, §2.13.7).
  void triangle(size_t i0, size_t i1, size_t i2, size_t prov) {
    ++rs.stats->trianglesIn;
    const uint32_t m0 = outMask[i0], m1 = outMask[i1], m2 = outMask[i2];
    // NaN or Inf anywhere: discarded, as the reference discards it.
    if ((m0 | m1 | m2) & (1u << 31)) {
      ++rs.stats->trianglesDegenerate;
      return;
    }
    // The provoking vertex's colours (lean records: filled triangles only). A secondary colour
    // the draw does not carry reads as zeros, as the zeroed ClipVertex gave.
    static constexpr float kZero[4] = {0, 0, 0, 0};
    const float* pe = extraOf(prov);
    const float* flat = leanVerts[prov].color;
    const float* flatSpec = offSpec >= 0 ? pe + offSpec : kZero;
    const bool twoSide = twoSided();
    const float* flatBack = twoSide ? pe + offBack : nullptr;
    const float* flatBackSpec = offBackSpec >= 0 ? pe + offBackSpec : kZero;
    if ((m0 | m1 | m2) == 0) {
      WinVertex a, b, c;
      leanWindow(i0, a);
      leanWindow(i1, b);
      leanWindow(i2, c);
      if (twoSide && showsBack(a, b, c)) {
        leanUseBack(a, i0);
        leanUseBack(b, i1);
        leanUseBack(c, i2);
        flat = flatBack;
        flatSpec = flatBackSpec;
      }
      rasterTriangle(rs, a, b, c, flat, flatSpec);
      return;
    }
    if (m0 & m1 & m2) return;  // wholly outside one plane
    ++rs.stats->trianglesClipped;
    ClipVertex a, b, c;
    clipVertexOf(i0, a);
    clipVertexOf(i1, b);
    clipVertexOf(i2, c);
    clipAndDraw(a, b, c, m0 | m1 | m2, flat, flatBack, flatSpec, flatBackSpec);
  }

  // A point is clipped by its centre alone: outside any plane, it is dropped whole; inside, all
  // of it is drawn, past the viewport too (findings §8).
  void point(size_t i) {
    if (outMask[i]) return;
    pointOut(toWindow(verts[i]), verts[i].pointSize);
  }

  // A point or a segment to the rasterizer, or in selection and feedback (rs.sink, §5.2-5.3)
  // to the sink: a segment whole, before stipple, as the reference's feedback reports it, and
  // GL_LINE_RESET_TOKEN only for the first edge of a polygon in LINE mode (probed: segments of
  // GL_LINES, strips and loops are all LINE_TOKENs, stippled or not).
  void pointOut(const WinVertex& w, float size) {
    if (rs.sink) {
      const WinVertex* v[1] = {&w};
      return rs.sink->primitive(1, v, false);
    }
    rasterPoint(rs, vs.point, w, size);
  }
  void segment(const WinVertex& a, const WinVertex& b, const float* flat, const float* flatSpec, bool reset,
               bool polygonEdge) {
    if (rs.sink) {
      const WinVertex* v[2] = {&a, &b};
      return rs.sink->primitive(2, v, reset && polygonEdge);
    }
    rasterLineStippled(rs, vs.line, a, b, flat, flatSpec, reset);
  }

  // One segment i0 -> i1 (i1 provokes, §2.13.7 table 2.12), clipped as the reference's draw
  // module clips lines (findings §8): per plane either end is outside of, the parameters
  // t1 = max(t1, d1/(d1 - d0)) and t0 = max(t0, d0/(d0 - d1)); dropped when t0 + t1 >= 1. A
  // clipped end is out + t·(in − out), made window coordinates unfused (ClipVertex::generated).
  // reset: the segment restarts the stipple pattern (a segment dropped here never resets it).
  void line(size_t i0, size_t i1, bool reset) {
    const uint32_t m0 = outMask[i0], m1 = outMask[i1];
    if ((m0 | m1) & (1u << 31)) return;  // not finite
    if (m0 & m1) return;                 // both outside one plane
    const float* flat = verts[i1].color;
    const float* flatSpec = verts[i1].spec;
    if (!(m0 | m1)) {
      segment(toWindow(verts[i0]), toWindow(verts[i1]), flat, flatSpec, reset, false);
      return;
    }
    const ClipVertex &v0 = verts[i0], &v1 = verts[i1];
    float t0 = 0.0f, t1 = 0.0f;
    for (int p = 0; p < numPlanes; ++p) {
      if (!((m0 | m1) & (1u << p))) continue;
      const float d0 = v0.dist[p], d1 = v1.dist[p];
      if (d1 < 0.0f) t1 = std::max(t1, d1 / (d1 - d0));
      if (d0 < 0.0f) t0 = std::max(t0, d0 / (d0 - d1));
      if (t0 + t1 >= 1.0f) return;
    }
    ClipVertex a, b;
    if (m0) lerp(a, t0, v0, v1);
    else a = v0;
    if (m1) lerp(b, t1, v1, v0);
    else b = v1;
    segment(toWindow(a), toWindow(b), flat, flatSpec, reset, false);
  }

  // ---- glPolygonMode LINE / POINT: the reference's unfilled stage (findings §7), after
  // clipping and the viewport, per decomposed triangle. flags bit i: edge e_i (e0 = a->b,
  // e1 = b->c, e2 = c->a) belongs to the polygon's boundary; it is drawn when the edge flag of
  // its first vertex is true too. reset: the triangle restarts the line stipple (all but the
  // second triangle of a quad and the later ones of a polygon, drawUnfilled; measured).
  bool edgeFlagOf(size_t i) const { return edgeFlags == nullptr || i >= edgeFlagCount || edgeFlags[i] != 0; }

  void unfilled(size_t i0, size_t i1, size_t i2, size_t prov, unsigned flags, bool reset) {
    ++rs.stats->trianglesIn;
    const uint32_t m0 = outMask[i0], m1 = outMask[i1], m2 = outMask[i2];
    if ((m0 | m1 | m2) & (1u << 31)) {
      ++rs.stats->trianglesDegenerate;
      return;
    }
    const unsigned ef = flags & ((edgeFlagOf(i0) ? 1u : 0u) | (edgeFlagOf(i1) ? 2u : 0u) | (edgeFlagOf(i2) ? 4u : 0u));
    const ClipVertex& pv = verts[prov];
    if ((m0 | m1 | m2) == 0) {
      const ClipVertex* c[3] = {&verts[i0], &verts[i1], &verts[i2]};
      WinVertex w[3] = {toWindow(*c[0]), toWindow(*c[1]), toWindow(*c[2])};
      unfilledWindow(w, c, ef, pv, reset);
      return;
    }
    if (m0 & m1 & m2) return;
    ++rs.stats->trianglesClipped;
    // Sutherland–Hodgman as clipAndDraw, carrying each vertex's flag of the edge that starts at
    // it: an edge along a clip plane is not a polygon edge (not probed; findings §7.3).
    ClipVertex bufA[kMaxPolyVerts], bufB[kMaxPolyVerts];
    bool fa[kMaxPolyVerts], fb[kMaxPolyVerts];
    ClipVertex* in = bufA;
    bool* fin = fa;
    in[0] = verts[i0], in[1] = verts[i1], in[2] = verts[i2];
    fin[0] = ef & 1u, fin[1] = ef & 2u, fin[2] = ef & 4u;
    const int n = clipPolygon<true>(in, bufB, fin, fb, m0 | m1 | m2);
    if (n < 3) return;
    WinVertex w[kMaxPolyVerts];
    for (int i = 0; i < n; ++i) w[i] = toWindow(in[i]);
    // The clipped polygon as the fan (v[i-1], v[i], v[0]), boundary edges flagged.
    for (int i = 2; i < n; ++i) {
      const unsigned f = (fin[i - 1] ? 1u : 0u) | (i == n - 1 && fin[n - 1] ? 2u : 0u) | (i == 2 && fin[0] ? 4u : 0u);
      const ClipVertex* c[3] = {&in[i - 1], &in[i], &in[0]};
      WinVertex t[3] = {w[i - 1], w[i], w[0]};
      // A clipped triangle restarts the stipple at its first piece whatever its place in the
      // primitive (measured: the middle triangle of a GL_POLYGON, the second of a quad).
      unfilledWindow(t, c, f, pv, i == 2);
    }
  }

  // The line stipple counter back to 0 (GL 1.5 §3.4.2; where polygon modes restart it is the
  // implementation's choice, the reference's is measured in conformance/cases/polymode_stipple.cpp).
  // Only while the stipple is on (the counter is not touched otherwise), never in feedback.
  void restartStipple() const {
    if (vs.line.stipple && vs.line.stippleCounter && !rs.sink) *vs.line.stippleCounter = 0.0f;
  }

  // One triangle in window coordinates: cull, face, two-sided colours, offset, then edges or
  // points (findings §7.2), or the filled triangle for a FILL face.
  void unfilledWindow(WinVertex* w, const ClipVertex* const* c, unsigned ef, const ClipVertex& pv, bool reset) {
    const float ex = w[0].x - w[2].x, ey = w[0].y - w[2].y, fx = w[1].x - w[2].x, fy = w[1].y - w[2].y;
    const float det = ex * fy - ey * fx;
    // Counter-clockwise on screen is a negative det with y down (the llvmpipe profile's window
    // y), positive with GL's y up.
    const bool ccw = vs.llvmpipeArithmetic ? det < 0.0f : det > 0.0f;
    const bool front = ccw == rs.frontIsCCW;
    if ((rs.cullFront || rs.cullBack) && !(det != 0.0f)) {
      ++rs.stats->trianglesCulled;
      return;
    }
    if ((front && rs.cullFront) || (!front && rs.cullBack)) {
      ++rs.stats->trianglesCulled;
      return;
    }
    const float* flat = pv.color;
    const float* flatSpec = pv.spec;
    if (vs.lighting && vs.light.twoSide && !front) {
      for (int i = 0; i < 3; ++i) useBack(w[i], *c[i]);
      flat = pv.back;
      flatSpec = pv.backSpec;
    }
    const GLenum mode = vs.unfilled.mode[front ? 0 : 1];
    if (mode == GL_FILL) {
      // A filled face restarts the line stipple, whatever its place in the primitive (measured:
      // a segment, a bow-tie quad whose first triangle is a LINE front face and its second a
      // FILL back face, then a strip whose first segment is clipped away: the strip starts at 0).
      restartStipple();
      rasterTriangle(rs, w[0], w[1], w[2], flat, flatSpec);
      return;
    }
    if ((mode == GL_LINE && vs.unfilled.offsetLine) || (mode == GL_POINT && vs.unfilled.offsetPoint)) {
      // The draw module's offset stage: the slope from this triangle, the unit 2/(2^24 - 1)
      // (measured, findings §7.2), every vertex clamped to [0, 1].
      const float ez = w[0].z - w[2].z, fz = w[1].z - w[2].z;
      const float a = ey * fz - ez * fy, b = ez * fx - ex * fz;
      const float inv = 1.0f / det;
      const float dzdx = std::fabs(a * inv), dzdy = std::fabs(b * inv);
      const float zo = float(double(vs.unfilled.units) * (2.0 / 16777215.0)) + std::max(dzdx, dzdy) * vs.unfilled.factor;
      for (int i = 0; i < 3; ++i) {
        const float z = w[i].z + zo;
        w[i].z = z < 0.0f ? 0.0f : z > 1.0f ? 1.0f : z;
      }
    }
    if (mode == GL_LINE) {
      static constexpr int kOrder[3] = {2, 0, 1};  // the draw module's edge order (measured)
      // The triangle restarts the stipple counter even when none of its edges is drawn
      // (measured: a quad whose first triangle's edges are both hidden by glEdgeFlag starts its
      // third edge at 0); hidden edges do not advance it. Only while the stipple is on.
      if (reset) restartStipple();
      bool first = reset;
      for (const int e : kOrder) {
        if (!((ef >> e) & 1u)) continue;
        segment(w[e], w[(e + 1) % 3], flat, flatSpec, first, true);
        first = false;
      }
      return;
    }
    for (int i = 0; i < 3; ++i) {  // GL_POINT: vertex i if edge e_i is drawn
      if (!((ef >> i) & 1u)) continue;
      // Each point a POINT face draws restarts the line stipple, whatever the triangle's place
      // (measured as for FILL; a POINT quad whose edge flags are all false restarts nothing).
      restartStipple();
      WinVertex p = w[i];
      if (!rs.key.smooth) {
        for (int k = 0; k < 4; ++k) p.color[k] = flat[k];
        if (vs.colorSum)
          for (int k = 0; k < 3; ++k) p.spec[k] = flatSpec[k];
      }
      pointOut(p, c[i]->pointSize);
    }
  }

  // ---- The polygon clipper (GL 1.5 §2.12, SPEC_NOTES 5.7), shared by filled triangles and the
  // polygon modes. Sutherland–Hodgman, one plane at a time in the reference's order; in/out by
  // the float clip distances. A new vertex where edge (o outside, i inside) crosses plane p is
  // lerped in clip space, every attribute with the same t, from the end NEARER the plane:
  // o + t·(i − o) with t = d_o/(d_o − d_i) when −d_o < d_i, else i + t·(o − i) with t =
  // d_i/(d_i − d_o) (the reference's draw module does so), the new vertex's frustum distances
  // taken from its position (lerp). So t <= 1/2 and no far vertex is subtracted from a near one.
  // Measured on the issue-5 scenes (tests/stress/ExtremeCoordStressTest.cpp,
  // GrazingPlaneStressTest.cpp) with this float path alone: the reference's own figures — the
  // 10^9 px quad 2,048 of 4,096 pixels, the 10^7:1 grazing plane missing its right wedge (448
  // px), near-eye triangles reaching 10^6–10^9 exact; lerping from the outside end with lerped
  // distances gave 0, 896 (both wedges) and 17,668 missing + 1,074 wild pixels.
  //
  // Float rounding still breaks down when both ends lie far out on either side of the plane
  // (t near 1/2, a result much smaller than the ends: a 10^9 px quad, a plane whose near corners
  // are at x = ±10^7 w): the float sum cancels, and the reference draws such vertices tens of
  // pixels off (issue 5). So each vertex also carries its clip position and distances in double
  // (ClipShadow), lerped from the double ends by the same rule; where the float vertex strays
  // from its double shadow by more than kClipTolPx window pixels, relative to its own size
  // (|Δ| > tol·max|x,y,z,w|: a vertex far outside is allowed its own rounding, which moves the
  // final polygon no more than that), the float vertex is replaced by the rounded shadow. The
  // choice depends only on the two ends, so triangles sharing an edge make the same vertex on it
  // (watertight). Ordinary clipping never strays that far (t <= 1/2 keeps the error within a few
  // float ulps of the ends), so the reference's float vertices are kept bit for bit there.
  struct ClipShadow {
    double clip[4];
    double dist[kMaxPlanes];
  };
  static constexpr double kClipTolPx = 1.0 / 512;

  void shadowOf(const ClipVertex& v, ClipShadow& s) const {
    s.clip[0] = v.clip.x, s.clip[1] = v.clip.y, s.clip[2] = v.clip.z, s.clip[3] = v.clip.w;
    // Frustum distances exactly (float clip coordinates: the double differences are exact).
    s.dist[0] = s.clip[3] - s.clip[0], s.dist[1] = s.clip[3] + s.clip[0];
    s.dist[2] = s.clip[3] - s.clip[1], s.dist[3] = s.clip[3] + s.clip[1];
    s.dist[4] = s.clip[3] + s.clip[2], s.dist[5] = s.clip[3] - s.clip[2];
    for (int p = kFrustumPlanes; p < numPlanes; ++p) s.dist[p] = v.dist[p];
  }

  void cross(ClipVertex& dst, ClipShadow& ds, int p, const ClipVertex& o, const ClipShadow& os, const ClipVertex& i,
             const ClipShadow& is) const {
    const float dO = o.dist[p], dI = i.dist[p];
    if (-dO < dI) lerp(dst, dO / (dO - dI), o, i);
    else lerp(dst, dI / (dI - dO), i, o);
    // The shadow, by the same rule in double. The float sides decided in/out; a double distance
    // of the other sign (the vertex within rounding of the plane) counts as on it.
    const double eO = std::min(os.dist[p], 0.0), eI = std::max(is.dist[p], 0.0);
    const bool fromO = -eO < eI;
    const ClipShadow& a = fromO ? os : is;
    const ClipShadow& b = fromO ? is : os;
    const double den = fromO ? eO - eI : eI - eO;
    const double t = den != 0.0 ? (fromO ? eO : eI) / den : 0.0;
    double dev = 0, mag = 0;
    const float fc[4] = {dst.clip.x, dst.clip.y, dst.clip.z, dst.clip.w};
    for (int k = 0; k < 4; ++k) {
      ds.clip[k] = a.clip[k] + t * (b.clip[k] - a.clip[k]);
      dev = std::max(dev, std::fabs(double(fc[k]) - ds.clip[k]));
      mag = std::max(mag, std::fabs(ds.clip[k]));
    }
    ds.dist[0] = ds.clip[3] - ds.clip[0], ds.dist[1] = ds.clip[3] + ds.clip[0];
    ds.dist[2] = ds.clip[3] - ds.clip[1], ds.dist[3] = ds.clip[3] + ds.clip[1];
    ds.dist[4] = ds.clip[3] + ds.clip[2], ds.dist[5] = ds.clip[3] - ds.clip[2];
    for (int q = kFrustumPlanes; q < numPlanes; ++q) ds.dist[q] = a.dist[q] + t * (b.dist[q] - a.dist[q]);
    // Window error of a vertex inside the volume (|x|, |y|, |z| <= w = mag): up to
    // scale·(Δx + Δw)/w <= 2·scale·dev/mag pixels.
    const double scale = std::max({std::fabs(double(vs.vpScale[0])), std::fabs(double(vs.vpScale[1])), 1.0});
    if (dev * 2.0 * scale <= kClipTolPx * mag) return;  // also false for NaN: replaced
    lerp(dst, float(t), fromO ? o : i, fromO ? i : o);  // the attributes with the exact t
    dst.clip = Vec4(float(ds.clip[0]), float(ds.clip[1]), float(ds.clip[2]), float(ds.clip[3]));
    for (int q = 0; q < numPlanes; ++q) dst.dist[q] = float(ds.dist[q]);
  }

  // Clips the triangle in[0..2] (bufA) against `planes`; returns the vertex count and points
  // `in` (and `fin`, Flags: the polygon-mode flag of the edge starting at each vertex) at the
  // result. Flags: a vertex where the polygon leaves through a plane starts an edge along the
  // plane, which is not a polygon edge (not probed; findings §7.3); one where it comes back in
  // continues the edge it lies on.
  template <bool Flags>
  int clipPolygon(ClipVertex*& in, ClipVertex* out, bool*& fin, bool* fout, uint32_t planes) const {
    ClipShadow sa[kMaxPolyVerts], sb[kMaxPolyVerts];
    ClipShadow *sin = sa, *sout = sb;
    for (int k = 0; k < 3; ++k) shadowOf(in[k], sin[k]);
    int n = 3;
    for (int p = 0; p < numPlanes && n >= 3; ++p) {
      if (!(planes & (1u << p))) continue;
      int m = 0;
      for (int i = 0; i < n; ++i) {  // edge prev -> cur, starting at in[0] -> in[1]
        const int j = i + 1 == n ? 0 : i + 1;
        const float dp = in[i].dist[p], dc = in[j].dist[p];
        if (!(dp < 0.0f)) {
          if constexpr (Flags) fout[m] = fin[i];
          sout[m] = sin[i];
          out[m++] = in[i];
        }
        if ((dc < 0.0f) != (dp < 0.0f)) {
          if constexpr (Flags) fout[m] = dc < 0.0f ? false : fin[i];
          if (dc < 0.0f) cross(out[m], sout[m], p, in[j], sin[j], in[i], sin[i]);  // going out
          else cross(out[m], sout[m], p, in[i], sin[i], in[j], sin[j]);            // coming back in
          ++m;
        }
      }
      std::swap(in, out);
      std::swap(sin, sout);
      if constexpr (Flags) std::swap(fin, fout);
      n = m;
    }
    return n;
  }

  // A clipped triangle (clipPolygon) drawn as a fan. flatBack: the provoking vertex's back colour when two-sided lighting is on, else null.
  void clipAndDraw(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, uint32_t planes,
                   const float* flat, const float* flatBack, const float* flatSpec, const float* flatBackSpec) {
    ClipVertex bufA[kMaxPolyVerts], bufB[kMaxPolyVerts];
    ClipVertex* in = bufA;
    in[0] = a;
    in[1] = b;
    in[2] = c;
    bool* noFlags = nullptr;
    const int n = clipPolygon<false>(in, bufB, noFlags, nullptr, planes);
    if (n < 3) return;
    WinVertex w[kMaxPolyVerts];
    for (int i = 0; i < n; ++i) w[i] = toWindow(in[i]);
    // The clipped polygon is drawn as a fan (v[i-1], v[i], v[0]); with two-sided lighting each
    // fan triangle picks its face's colours (the reference's setup decides per triangle).
    for (int i = 2; i < n; ++i) {
      if (flatBack && showsBack(w[i - 1], w[i], w[0])) {
        WinVertex t0 = w[i - 1], t1 = w[i], t2 = w[0];
        useBack(t0, in[i - 1]);
        useBack(t1, in[i]);
        useBack(t2, in[0]);
        rasterTriangle(rs, t0, t1, t2, flatBack, flatBackSpec);
      } else {
        rasterTriangle(rs, w[i - 1], w[i], w[0], flat, flatSpec);
      }
    }
  }

  void lerp(ClipVertex& dst, float t, const ClipVertex& out, const ClipVertex& in) const {
    dst.clip = Vec4(out.clip.x + t * (in.clip.x - out.clip.x), out.clip.y + t * (in.clip.y - out.clip.y),
                    out.clip.z + t * (in.clip.z - out.clip.z), out.clip.w + t * (in.clip.w - out.clip.w));
    // The frustum distances of the new position, not lerped ones: the reference takes each
    // plane's distance from the vertex's clip position (draw module), and a lerped distance
    // cancels where the position does not (measured: the 10^7:1 grazing plane loses its left
    // wedge too with lerped distances, which the reference does not).
    frustumDistances(dst.clip, dst.dist);
    for (int p = kFrustumPlanes; p < kMaxPlanes; ++p) dst.dist[p] = out.dist[p] + t * (in.dist[p] - out.dist[p]);
    for (int k = 0; k < 4; ++k) dst.color[k] = out.color[k] + t * (in.color[k] - out.color[k]);
    if (vs.lighting && vs.light.twoSide)
      for (int k = 0; k < 4; ++k) dst.back[k] = out.back[k] + t * (in.back[k] - out.back[k]);
    if (vs.colorSum) {
      for (int k = 0; k < 3; ++k) dst.spec[k] = out.spec[k] + t * (in.spec[k] - out.spec[k]);
      if (vs.lighting && vs.light.twoSide)
        for (int k = 0; k < 3; ++k) dst.backSpec[k] = out.backSpec[k] + t * (in.backSpec[k] - out.backSpec[k]);
    }
    if (vs.fog) dst.fogc = out.fogc + t * (in.fogc - out.fogc);
    dst.pointSize = out.pointSize + t * (in.pointSize - out.pointSize);
    for (unsigned m = vs.texUnits; m; m &= m - 1) {
      const int u = __builtin_ctz(m);
      const Vec4 &a = out.tex[u], &b = in.tex[u];
      dst.tex[u] = Vec4(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z), a.w + t * (b.w - a.w));
    }
    dst.generated = true;
  }
};

}  // namespace

namespace {

// glPolygonMode other than FILL: the unfilled stage's decomposition (findings §7.1), which is not
// the filled one (quads split along v1-v3, polygons as (v_{i+1}, v_{i+2}, v0)), with the
// boundary flags of each triangle and the primitive's provoking vertex.
void drawUnfilled(Assembler& as, const VertexBatch& batch) {
  const size_t n = batch.pos.size();
  if (!batch.edgeFlag.empty()) {
    as.edgeFlags = batch.edgeFlag.data();
    as.edgeFlagCount = batch.edgeFlag.size();
  }
  switch (batch.mode) {
    case GL_TRIANGLES:
      for (size_t i = 0; i + 2 < n; i += 3) as.unfilled(i, i + 1, i + 2, i + 2, 7, true);
      break;
    case GL_TRIANGLE_STRIP:
      for (size_t i = 0; i + 2 < n; ++i) {
        // Every triangle of a strip or fan restarts the stipple, as in GL_TRIANGLES (measured:
        // pattern 0x0001, each triangle's first edge starts at 0; feedback has a
        // LINE_RESET_TOKEN per triangle).
        if (i & 1) as.unfilled(i + 1, i, i + 2, i + 2, 7, true);
        else as.unfilled(i, i + 1, i + 2, i + 2, 7, true);
      }
      break;
    case GL_TRIANGLE_FAN:
      for (size_t i = 0; i + 2 < n; ++i) as.unfilled(0, i + 1, i + 2, i + 2, 7, true);
      break;
    case GL_QUADS:
      for (size_t i = 0; i + 3 < n; i += 4) {
        as.unfilled(i, i + 1, i + 3, i + 3, 1 | 4, true);
        as.unfilled(i + 1, i + 2, i + 3, i + 3, 1 | 2, false);
      }
      break;
    case GL_QUAD_STRIP:
      // Quad (v_{b+2}, v_b, v_{b+1}, v_{b+3}) split as GL_QUADS (measured), each quad restarting
      // the stipple as in GL_QUADS (measured: the second quad's first edge starts at 0).
      for (size_t b = 0; b + 3 < n; b += 2) {
        as.unfilled(b + 2, b, b + 3, b + 3, 1 | 4, true);
        as.unfilled(b, b + 1, b + 3, b + 3, 1 | 2, false);
      }
      break;
    case GL_POLYGON:
      for (size_t i = 0; i + 2 < n; ++i) {
        const unsigned f = 1u | (i + 3 == n ? 2u : 0u) | (i == 0 ? 4u : 0u);
        as.unfilled(i + 1, i + 2, 0, 0, f, i == 0);
      }
      break;
    default:
      break;
  }
}

}  // namespace

void drawBatch(const VertexState& vs, const RasterState& rs, const VertexBatch& batch, VertexScratch* scratch) {
  const size_t n = batch.pos.size();
  VertexScratch local;
  Assembler as(vs, rs, scratch ? *scratch : local);
  ++rs.stats->draws;
  if (vs.unfilled.active && batch.mode >= GL_TRIANGLES && batch.mode <= GL_POLYGON) {
    as.load(batch, false);
    drawUnfilled(as, batch);
    finishRaster(rs);
    return;
  }
  switch (batch.mode) {
    case GL_TRIANGLES:
      as.load(batch, true);
      for (size_t i = 0; i + 2 < n; i += 3) as.triangle(i, i + 1, i + 2, i + 2);
      break;
    case GL_TRIANGLE_STRIP:
      as.load(batch, true);
      // Odd triangles swap their first two vertices to keep the winding; the last vertex
      // stays last, and is the provoking one.
      for (size_t i = 0; i + 2 < n; ++i) {
        if (i & 1) as.triangle(i + 1, i, i + 2, i + 2);
        else as.triangle(i, i + 1, i + 2, i + 2);
      }
      break;
    case GL_TRIANGLE_FAN:
      as.load(batch, true);
      for (size_t i = 1; i + 1 < n; ++i) as.triangle(0, i, i + 1, i + 1);
      break;
    case GL_QUADS:
      as.load(batch, true);
      // llvmpipe (Mesa 22.3.6) splits along v0–v2 when it draws the quads itself; when any
      // vertex of the draw needs clipping, the draw module's pipeline splits every quad of
      // that draw along v1–v3 (measured; SPEC_NOTES 0), as it splits indexed quads always
      // (VertexBatch::indexed). The last vertex provokes either way.
      for (size_t i = 0; i + 3 < n; i += 4) {
        if (as.anyClipped || batch.indexed || rs.sink) {  // selection/feedback: the draw module's split
          as.triangle(i, i + 1, i + 3, i + 3);
          as.triangle(i + 1, i + 2, i + 3, i + 3);
        } else {
          as.triangle(i, i + 1, i + 2, i + 3);
          as.triangle(i, i + 2, i + 3, i + 3);
        }
      }
      break;
    case GL_QUAD_STRIP:
      as.load(batch, true);
      // Quad (v0, v1, v3, v2), split along v0–v3; the last vertex (v3) provokes.
      for (size_t i = 0; i + 3 < n; i += 2) {
        as.triangle(i, i + 1, i + 3, i + 3);
        as.triangle(i, i + 3, i + 2, i + 3);
      }
      break;
    case GL_POLYGON:
      as.load(batch, true);
      // A fan around v0; the first vertex provokes (gallium, SPEC_NOTES 5.5).
      for (size_t i = 1; i + 1 < n; ++i) as.triangle(i, i + 1, 0, 0);
      break;
    case GL_POINTS:
      as.load(batch, false);
      for (size_t i = 0; i < n; ++i) as.point(i);
      break;
    case GL_LINES:
      as.load(batch, false);
      for (size_t i = 0; i + 1 < n; i += 2) as.line(i, i + 1, true);
      break;
    case GL_LINE_STRIP:
    case GL_LINE_LOOP:
      as.load(batch, false);
      // Each segment is set up on its own, its first vertex as v1 (findings §1.3); a loop closes
      // with (v_{n-1}, v0), also when n = 2 (measured). The stipple restarts at the first one.
      for (size_t i = 0; i + 1 < n; ++i) as.line(i, i + 1, i == 0);
      if (batch.mode == GL_LINE_LOOP && n >= 2) as.line(n - 1, 0, false);
      break;
    default:
      break;
  }
  // With several raster threads the triangles were only set up and binned: shade them now,
  // so the draw is complete when it returns, as with one thread.
  finishRaster(rs);
}

}  // namespace gl_compat
