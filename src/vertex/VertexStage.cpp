// src/vertex/VertexStage.cpp — transform, lighting, clip, divide, viewport and assembly (GL 1.5
// §2.10–2.14, SPEC_NOTES 5.5–5.7), and two-sided lighting's colour choice per triangle.
#include "vertex/VertexStage.h"

#include <cmath>

#include "raster/Numeric.h"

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
GL_COMPAT_FMA_CLONES [[gnu::noinline]] void viewportFused(WinVertex& w, const Vec4& clip, float oow,
                                                          const float* scale, const float* offset) {
  w.x = std::fma(clip.x * oow, scale[0], offset[0]);
  w.y = std::fma(clip.y * oow, scale[1], offset[1]);
  w.z = std::fma(clip.z * oow, scale[2], offset[2]);
}

struct Assembler {
  const VertexState& vs;
  const RasterState& rs;
  std::vector<ClipVertex> verts;
  std::vector<uint32_t> outMask;  // bit p: outside plane p; bit 31: non-finite
  int numPlanes;
  bool anyClipped = false;  // some vertex lies outside a clip plane (or is not finite)

  Assembler(const VertexState& v, const RasterState& r) : vs(v), rs(r), numPlanes(kFrustumPlanes + v.numUserPlanes) {}

  void load(const VertexBatch& b) {
    if (vs.llvmpipeArithmetic) loadAs<true>(b);
    else loadAs<false>(b);
  }
  template <bool Fused>
  void loadAs(const VertexBatch& b) {
    const size_t n = b.pos.size();
    verts.resize(n);
    outMask.resize(n);
    for (size_t i = 0; i < n; ++i) {
      ClipVertex& cv = verts[i];
      cv.generated = false;
      // Unfused, ((m0·x + m1·y) + m2·z) + m3·w, in both numerics: the reference's vertex shader
      // does not fuse the MVP transform (probed: fused misses up to 474 of 648 depth values of
      // conformance depth_probe_transform_unfused; this order misses none).
      cv.clip = transform(vs.mvp, b.pos[i]);
      frustumDistances(cv.clip, cv.dist);
      if (vs.numUserPlanes) {
        const Vec4 eye = transform(vs.modelview, b.pos[i]);
        for (int p = 0; p < vs.numUserPlanes; ++p) {
          const Vec4& pl = vs.userPlane[p];
          cv.dist[kFrustumPlanes + p] = pl.x * eye.x + pl.y * eye.y + pl.z * eye.z + pl.w * eye.w;
        }
      }
      // The eye position and normal only when lighting or a generated coordinate needs them;
      // the reference computes the eye position unfused (probed, TexGen.h).
      Vec4 eye(0.0f);
      Vec3f normal{0, 0, 1};
      const LightingSetup& lit = vs.materialSetups ? vs.materialSetups[vs.materialOf[i]] : vs.light;
      if (vs.needEye || (vs.materialSetups && lit.needEye)) {
        eye = transform(vs.modelview, b.pos[i]);
        ++rs.stats->eyePositionVertices;
      }
      if (vs.needNormal) {
        normal = eyeNormal(vs.normalTransform, i < b.normal.size() ? b.normal[i] : Vec3f{0, 0, 1});
        ++rs.stats->eyeNormalVertices;
      }
      if (vs.lighting) {
        // Lit colours, clamped (§2.14.6), replace the vertex colour (§2.14); with the colour sum
        // on, the specular part goes to the secondary colour (§3.9).
        lightVertex(lit, eye, normal, b.color[i], cv.color, cv.back, &rs.stats->lightTerms,
                    vs.colorSum ? cv.spec : nullptr, vs.colorSum ? cv.backSpec : nullptr);
        ++rs.stats->litVertices;
        if (lit.fast) ++rs.stats->litFastVertices;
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
          ++rs.stats->texGenVertices;
        }
        if ((vs.texMatrixIdentity >> u) & 1u) cv.tex[u] = tc;
        else cv.tex[u] = Fused ? transformFused(vs.texMatrix[u], tc) : transform(vs.texMatrix[u], tc);
      }
      uint32_t m = 0;
      for (int p = 0; p < numPlanes; ++p)
        if (cv.dist[p] < 0.0f) m |= 1u << p;
      if (!(std::isfinite(cv.clip.x) && std::isfinite(cv.clip.y) && std::isfinite(cv.clip.z) &&
            std::isfinite(cv.clip.w)))
        m |= 1u << 31;
      outMask[i] = m;
      anyClipped |= m != 0;
    }
  }

  WinVertex toWindow(const ClipVertex& c) const {
    WinVertex w;
    const float oow = 1.0f / c.clip.w;
    if (vs.llvmpipeArithmetic && !c.generated) {
      viewportFused(w, c.clip, oow, vs.vpScale, vs.vpOffset);
    } else {
      w.x = c.clip.x * oow * vs.vpScale[0] + vs.vpOffset[0];
      w.y = c.clip.y * oow * vs.vpScale[1] + vs.vpOffset[1];
      w.z = c.clip.z * oow * vs.vpScale[2] + vs.vpOffset[2];
    }
    w.oow = oow;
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
    const float* flat = verts[prov].color;
    const float* flatSpec = verts[prov].spec;
    const bool twoSide = vs.lighting && vs.light.twoSide;
    if ((m0 | m1 | m2) == 0) {
      WinVertex a = toWindow(verts[i0]), b = toWindow(verts[i1]), c = toWindow(verts[i2]);
      if (twoSide && showsBack(a, b, c)) {
        useBack(a, verts[i0]);
        useBack(b, verts[i1]);
        useBack(c, verts[i2]);
        flat = verts[prov].back;
        flatSpec = verts[prov].backSpec;
      }
      rasterTriangle(rs, a, b, c, flat, flatSpec);
      return;
    }
    if (m0 & m1 & m2) return;  // wholly outside one plane
    ++rs.stats->trianglesClipped;
    clipAndDraw(verts[i0], verts[i1], verts[i2], m0 | m1 | m2, flat, twoSide ? verts[prov].back : nullptr, flatSpec,
                verts[prov].backSpec);
  }

  // Sutherland–Hodgman, one plane at a time in the reference's order. A new vertex lies at
  // t = d_out / (d_out - d_in) from the outside vertex; position and every attribute are
  // lerped linearly in clip space with that t (SPEC_NOTES 5.7).
  // flatBack: the provoking vertex's back colour when two-sided lighting is on, else null.
  void clipAndDraw(const ClipVertex& a, const ClipVertex& b, const ClipVertex& c, uint32_t planes,
                   const float* flat, const float* flatBack, const float* flatSpec, const float* flatBackSpec) {
    ClipVertex bufA[kMaxPolyVerts], bufB[kMaxPolyVerts];
    ClipVertex* in = bufA;
    ClipVertex* out = bufB;
    in[0] = a;
    in[1] = b;
    in[2] = c;
    int n = 3;
    for (int p = 0; p < numPlanes && n >= 3; ++p) {
      if (!(planes & (1u << p))) continue;
      int m = 0;
      for (int i = 0; i < n; ++i) {  // edge prev -> cur, starting at in[0] -> in[1]
        const ClipVertex& prev = in[i];
        const ClipVertex& cur = in[(i + 1) % n];
        const float dc = cur.dist[p], dp = prev.dist[p];
        if (!(dp < 0.0f)) out[m++] = prev;
        if ((dc < 0.0f) != (dp < 0.0f)) {
          if (dc < 0.0f) lerp(out[m++], dc / (dc - dp), cur, prev);   // going out
          else lerp(out[m++], dp / (dp - dc), prev, cur);             // coming back in
        }
      }
      std::swap(in, out);
      n = m;
    }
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
    for (int p = 0; p < kMaxPlanes; ++p) dst.dist[p] = out.dist[p] + t * (in.dist[p] - out.dist[p]);
    for (int k = 0; k < 4; ++k) dst.color[k] = out.color[k] + t * (in.color[k] - out.color[k]);
    if (vs.lighting && vs.light.twoSide)
      for (int k = 0; k < 4; ++k) dst.back[k] = out.back[k] + t * (in.back[k] - out.back[k]);
    if (vs.colorSum) {
      for (int k = 0; k < 3; ++k) dst.spec[k] = out.spec[k] + t * (in.spec[k] - out.spec[k]);
      if (vs.lighting && vs.light.twoSide)
        for (int k = 0; k < 3; ++k) dst.backSpec[k] = out.backSpec[k] + t * (in.backSpec[k] - out.backSpec[k]);
    }
    if (vs.fog) dst.fogc = out.fogc + t * (in.fogc - out.fogc);
    for (unsigned m = vs.texUnits; m; m &= m - 1) {
      const int u = __builtin_ctz(m);
      const Vec4 &a = out.tex[u], &b = in.tex[u];
      dst.tex[u] = Vec4(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z), a.w + t * (b.w - a.w));
    }
    dst.generated = true;
  }
};

}  // namespace

void drawBatch(const VertexState& vs, const RasterState& rs, const VertexBatch& batch) {
  const size_t n = batch.pos.size();
  Assembler as(vs, rs);
  ++rs.stats->draws;
  switch (batch.mode) {
    case GL_TRIANGLES:
      as.load(batch);
      for (size_t i = 0; i + 2 < n; i += 3) as.triangle(i, i + 1, i + 2, i + 2);
      break;
    case GL_TRIANGLE_STRIP:
      as.load(batch);
      // Odd triangles swap their first two vertices to keep the winding; the last vertex
      // stays last, and is the provoking one.
      for (size_t i = 0; i + 2 < n; ++i) {
        if (i & 1) as.triangle(i + 1, i, i + 2, i + 2);
        else as.triangle(i, i + 1, i + 2, i + 2);
      }
      break;
    case GL_TRIANGLE_FAN:
      as.load(batch);
      for (size_t i = 1; i + 1 < n; ++i) as.triangle(0, i, i + 1, i + 1);
      break;
    case GL_QUADS:
      as.load(batch);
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
      as.load(batch);
      // Quad (v0, v1, v3, v2), split along v0–v3; the last vertex (v3) provokes.
      for (size_t i = 0; i + 3 < n; i += 2) {
        as.triangle(i, i + 1, i + 3, i + 3);
        as.triangle(i, i + 3, i + 2, i + 3);
      }
      break;
    case GL_POLYGON:
      as.load(batch);
      // A fan around v0; the first vertex provokes (gallium, SPEC_NOTES 5.5).
      for (size_t i = 1; i + 1 < n; ++i) as.triangle(i, i + 1, 0, 0);
      break;
    default:
      break;  // points and lines: the caller reports them (not rasterized yet)
  }
  // With several raster threads the triangles were only set up and binned: shade them now,
  // so the draw is complete when it returns, as with one thread.
  finishRaster(rs);
}

}  // namespace gl_compat
