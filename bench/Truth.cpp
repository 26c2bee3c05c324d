// bench/Truth.cpp — the ground-truth evaluator (Truth.h). Method, all in double:
// - Vertices go through the scene's glFrustum/glTranslated matrices as the GL spec defines them
//   (GL 1.5 §2.11, §2.11.1), to clip coordinates. Triangles are taken as submitted; a quad
//   (v0,v1,v2,v3) is the triangles (v0,v1,v2), (v0,v2,v3): the v0–v2 diagonal llvmpipe 22.3.6 uses
//   (SPEC_NOTES 0, 5.6) — the GL spec leaves the split open, and it shows only for a quad whose
//   attributes are not affine over it (the `quad` scene's four colours).
// - A sample point p = (x, y, 1) in window coordinates is tested against a triangle by 2D
//   homogeneous rasterization: with M the 3x3 matrix of the vertices' homogeneous window
//   coordinates (X, Y, W), λ = M⁻¹p are its clip-space barycentrics up to a common factor; the
//   point is on the triangle where all λ_i share the sign of det M, and in front of the eye where
//   Σλ_i W_i > 0. No clipping of geometry is needed: near/far clipping is the per-sample test
//   −1 ≤ z_ndc ≤ 1 (GL 1.5 §2.12), and every attribute is Σ b_i a_i with b = λ/Σλ, the exact
//   perspective-correct interpolation (§3.5.1 eq. 3.9).
// - Depth test GL_LESS: the nearest sample wins, the first drawn on a tie.
// - Colour = vertex colour × texture (GL_MODULATE, §3.13), texture = the analytic pattern or the
//   bilinear reconstruction of the base level with GL_REPEAT (§3.8.8) at the interpolated (s, t),
//   with (s, t) from GL_SPHERE_MAP texgen per vertex where the scene asks (§2.11.4, SPEC_NOTES 2).
// - Background = the harness's clear colour, black.
// The pixel value is the mean over its samples: the box filter over the pixel square.
#include "Truth.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace gl_compat::bench {
namespace {

// Column-major 4x4, as GL stores matrices.
struct Mat4 {
  double m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  void apply(const double in[4], double out[4]) const {
    for (int r = 0; r < 4; ++r) out[r] = m[r] * in[0] + m[4 + r] * in[1] + m[8 + r] * in[2] + m[12 + r] * in[3];
  }
};

Mat4 projectionOf(const SceneDesc& d) {
  Mat4 p;
  if (d.projection == DescProjection::Frustum) {
    const double l = d.frustum[0], r = d.frustum[1], b = d.frustum[2], t = d.frustum[3], n = d.frustum[4],
                 f = d.frustum[5];
    p = Mat4{};
    std::fill(std::begin(p.m), std::end(p.m), 0.0);
    p.m[0] = 2 * n / (r - l);
    p.m[5] = 2 * n / (t - b);
    p.m[8] = (r + l) / (r - l);
    p.m[9] = (t + b) / (t - b);
    p.m[10] = -(f + n) / (f - n);
    p.m[11] = -1;
    p.m[14] = -2 * f * n / (f - n);
  }
  return p;
}

void eyeOf(const SceneDesc& d, const float pos[3], double eye[4]) {
  for (int k = 0; k < 3; ++k) eye[k] = static_cast<double>(pos[k]) + d.translate[k];
  eye[3] = 1.0;
}

struct Tri {
  double e[3][3];  // λ_i = e[i][0] x + e[i][1] y + e[i][2], signs normalised so inside is λ >= 0
  double z[3], w[3];
  double color[3][3], st[3][2];
};

struct Sampler {
  const SceneDesc& d;
  std::vector<Tri> tris;
  int tilesPerSide = 0;
  static constexpr int kTile = 8;
  std::vector<std::vector<int>> tiles;
  std::vector<double> texels;  // base level RGB in [0,1]

  explicit Sampler(const SceneDesc& desc) : d(desc) {
    const double W = d.size, H = d.size;
    auto addTri = [&](const DescVertex& a, const DescVertex& b, const DescVertex& c) {
      Tri t{};
      double X[3], Y[3];
      const DescVertex* v[3] = {&a, &b, &c};
      for (int i = 0; i < 3; ++i) {
        double clip[4];
        truthClip(d, v[i]->pos, clip);
        X[i] = (clip[0] + clip[3]) * 0.5 * W;
        Y[i] = (clip[1] + clip[3]) * 0.5 * H;
        t.w[i] = clip[3];
        t.z[i] = clip[2];
        for (int k = 0; k < 3; ++k) t.color[i][k] = v[i]->color[k];
        if (d.sphereMap) truthSphereMap(d, *v[i], t.st[i]);
        else t.st[i][0] = v[i]->tex[0], t.st[i][1] = v[i]->tex[1];
      }
      // adj(M), M = [X; Y; W] with the vertices as columns: λ = adj(M) p / det.
      const double* Wv = t.w;
      const double a00 = Y[1] * Wv[2] - Y[2] * Wv[1], a01 = X[2] * Wv[1] - X[1] * Wv[2], a02 = X[1] * Y[2] - X[2] * Y[1];
      const double a10 = Y[2] * Wv[0] - Y[0] * Wv[2], a11 = X[0] * Wv[2] - X[2] * Wv[0], a12 = X[2] * Y[0] - X[0] * Y[2];
      const double a20 = Y[0] * Wv[1] - Y[1] * Wv[0], a21 = X[1] * Wv[0] - X[0] * Wv[1], a22 = X[0] * Y[1] - X[1] * Y[0];
      const double det = X[0] * a00 + X[1] * a10 + X[2] * a20;
      if (!(std::fabs(det) > 0) || !std::isfinite(det)) return;  // degenerate: covers no area
      const double sg = det > 0 ? 1.0 : -1.0;
      const double rows[3][3] = {{a00, a01, a02}, {a10, a11, a12}, {a20, a21, a22}};
      for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) t.e[i][k] = sg * rows[i][k];
      tris.push_back(t);
      // Bin by the window-space bounding box when every vertex is in front of the eye; a
      // triangle crossing w = 0 may cover anything, so it goes to every tile.
      int x0 = 0, y0 = 0, x1 = d.size - 1, y1 = d.size - 1;
      if (Wv[0] > 0 && Wv[1] > 0 && Wv[2] > 0) {
        double mnx = 1e300, mny = 1e300, mxx = -1e300, mxy = -1e300;
        for (int i = 0; i < 3; ++i) {
          mnx = std::min(mnx, X[i] / Wv[i]), mxx = std::max(mxx, X[i] / Wv[i]);
          mny = std::min(mny, Y[i] / Wv[i]), mxy = std::max(mxy, Y[i] / Wv[i]);
        }
        if (mxx < 0 || mxy < 0 || mnx > W || mny > H) {
          tris.pop_back();
          return;
        }
        x0 = std::max(0, static_cast<int>(std::floor(mnx)) - 1), x1 = std::min(d.size - 1, static_cast<int>(mxx) + 1);
        y0 = std::max(0, static_cast<int>(std::floor(mny)) - 1), y1 = std::min(d.size - 1, static_cast<int>(mxy) + 1);
      }
      const int id = static_cast<int>(tris.size()) - 1;
      for (int ty = y0 / kTile; ty <= y1 / kTile; ++ty)
        for (int tx = x0 / kTile; tx <= x1 / kTile; ++tx) tiles[static_cast<size_t>(ty) * tilesPerSide + tx].push_back(id);
    };
    tilesPerSide = (d.size + kTile - 1) / kTile;
    tiles.resize(static_cast<size_t>(tilesPerSide) * tilesPerSide);
    const auto& v = d.verts;
    if (d.prim == DescPrim::Quads) {
      for (size_t i = 0; i + 3 < v.size(); i += 4) {
        addTri(v[i], v[i + 1], v[i + 2]);
        addTri(v[i], v[i + 2], v[i + 3]);
      }
    } else {
      for (size_t i = 0; i + 2 < v.size(); i += 3) addTri(v[i], v[i + 1], v[i + 2]);
    }
    if (d.texture.size > 0 && d.texture.texel) {
      const int n = d.texture.size;
      texels.resize(static_cast<size_t>(n) * n * 3);
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          uint8_t p[4];
          d.texture.texel(x, y, p);
          for (int c = 0; c < 3; ++c) texels[(static_cast<size_t>(y) * n + x) * 3 + c] = p[c] / 255.0;
        }
    }
  }

  // GL_REPEAT bilinear reconstruction of the base level (GL 1.5 §3.8.8, eq. 3.24 with the
  // wrap of §3.8.7), in double.
  void bilinear(double s, double t, double out[3]) const {
    const int n = d.texture.size;
    const double u = s * n - 0.5, v = t * n - 0.5;
    const double fu = std::floor(u), fv = std::floor(v);
    const double a = u - fu, b = v - fv;
    auto wrap = [n](double i) {
      const double m = std::fmod(i, static_cast<double>(n));
      return static_cast<int>(m < 0 ? m + n : m);
    };
    const int i0 = wrap(fu), i1 = (i0 + 1) % n, j0 = wrap(fv), j1 = (j0 + 1) % n;
    auto at = [&](int i, int j, int c) { return texels[(static_cast<size_t>(j) * n + i) * 3 + c]; };
    for (int c = 0; c < 3; ++c)
      out[c] = (1 - a) * (1 - b) * at(i0, j0, c) + a * (1 - b) * at(i1, j0, c) + (1 - a) * b * at(i0, j1, c) +
               a * b * at(i1, j1, c);
  }

  // The colour at window point (x, y); black where nothing is drawn.
  void shade(int tileIndex, double x, double y, double out[3]) const {
    const Tri* best = nullptr;
    double bestZ = 0, bl[3] = {0, 0, 0};
    for (int id : tiles[static_cast<size_t>(tileIndex)]) {
      const Tri& t = tris[static_cast<size_t>(id)];
      const double l0 = t.e[0][0] * x + t.e[0][1] * y + t.e[0][2];
      if (l0 < 0) continue;
      const double l1 = t.e[1][0] * x + t.e[1][1] * y + t.e[1][2];
      if (l1 < 0) continue;
      const double l2 = t.e[2][0] * x + t.e[2][1] * y + t.e[2][2];
      if (l2 < 0) continue;
      const double wsum = l0 * t.w[0] + l1 * t.w[1] + l2 * t.w[2];
      if (!(wsum > 0)) continue;  // behind the eye (or on the triangle's own vanishing line)
      const double zn = (l0 * t.z[0] + l1 * t.z[1] + l2 * t.z[2]) / wsum;
      if (zn < -1 || zn > 1) continue;  // near/far clipping
      if (best && !(zn < bestZ)) continue;
      best = &t, bestZ = zn, bl[0] = l0, bl[1] = l1, bl[2] = l2;
    }
    if (!best) {
      out[0] = out[1] = out[2] = 0;
      return;
    }
    const double inv = 1.0 / (bl[0] + bl[1] + bl[2]);
    const double b0 = bl[0] * inv, b1 = bl[1] * inv, b2 = bl[2] * inv;
    double col[3];
    for (int c = 0; c < 3; ++c) col[c] = b0 * best->color[0][c] + b1 * best->color[1][c] + b2 * best->color[2][c];
    if (d.texture.size > 0) {
      const double s = b0 * best->st[0][0] + b1 * best->st[1][0] + b2 * best->st[2][0];
      const double t = b0 * best->st[0][1] + b1 * best->st[1][1] + b2 * best->st[2][1];
      double tex[3];
      if (d.texture.analytic) d.texture.analytic(s, t, tex);
      else bilinear(s, t, tex);
      for (int c = 0; c < 3; ++c) col[c] *= tex[c];
    }
    for (int c = 0; c < 3; ++c) out[c] = col[c];
  }
};

// SplitMix64, seeded per pixel and round: the truth is the same whatever the thread count.
struct Rng {
  uint64_t s;
  uint64_t next() {
    uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
};

// t_{0.975, dof} / 1.96: how much wider a 95 % interval from `dof` degrees of freedom is than
// one from a known standard deviation.
double studentWidening(int dof) {
  static constexpr double kT975[] = {12.71, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228};
  const double t = dof <= 10 ? kT975[std::max(dof, 1) - 1] : 1.96 + 2.4 / dof;
  return t / 1.96;
}

}  // namespace

void truthClip(const SceneDesc& d, const float pos[3], double clip[4]) {
  double eye[4];
  eyeOf(d, pos, eye);
  projectionOf(d).apply(eye, clip);
}

void truthSphereMap(const SceneDesc& d, const DescVertex& v, double st[2]) {
  double eye[4];
  eyeOf(d, v.pos, eye);
  const double len = std::sqrt(eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2]);
  const double u[3] = {eye[0] / len, eye[1] / len, eye[2] / len};
  // The modelview is a translation: the eye-space normal is the object normal, used as given
  // (GL_NORMALIZE off, SPEC_NOTES 2).
  const double n[3] = {v.normal[0], v.normal[1], v.normal[2]};
  const double nu = n[0] * u[0] + n[1] * u[1] + n[2] * u[2];
  const double r[3] = {u[0] - 2 * n[0] * nu, u[1] - 2 * n[1] * nu, u[2] - 2 * n[2] * nu};
  const double m = 2.0 * std::sqrt(r[0] * r[0] + r[1] * r[1] + (r[2] + 1) * (r[2] + 1));
  st[0] = r[0] / m + 0.5;
  st[1] = r[1] / m + 0.5;
}

TruthImage computeTruth(const SceneDesc& d, const TruthOptions& opt, const std::function<void(int, int)>& progress) {
  const Sampler sampler(d);
  TruthImage img;
  const int n = d.size;
  img.size = n;
  img.rgb.assign(static_cast<size_t>(n) * n * 3, 0.0f);
  img.se.assign(static_cast<size_t>(n) * n, 0.0f);
  img.rounds.assign(static_cast<size_t>(n) * n, 0);
  const uint64_t digest = describeDigest(d);
  const int minRounds = std::max(2, opt.minRounds), maxRounds = std::max(minRounds, opt.maxRounds);
  std::atomic<int> nextRow{0}, rowsDone{0};

  auto work = [&](bool reporter) {
    std::vector<double> means(static_cast<size_t>(maxRounds) * 3);
    for (int y; (y = nextRow.fetch_add(1)) < n;) {  // y: GL window row, 0 at the bottom
      for (int x = 0; x < n; ++x) {
        const int tile = (y / Sampler::kTile) * sampler.tilesPerSide + x / Sampler::kTile;
        const uint64_t pix = static_cast<uint64_t>(y) * static_cast<uint64_t>(n) + static_cast<uint64_t>(x);
        int k = 0;
        double se = 0;
        for (; k < maxRounds; ++k) {
          Rng rng{digest ^ (pix * 0x9E3779B97F4A7C15ull) ^ (static_cast<uint64_t>(k) << 48)};
          double sum[3] = {0, 0, 0};
          for (int j = 0; j < 16; ++j)
            for (int i = 0; i < 16; ++i) {
              const double sx = x + (i + rng.uniform()) / 16.0, sy = y + (j + rng.uniform()) / 16.0;
              double c[3];
              sampler.shade(tile, sx, sy, c);
              sum[0] += c[0], sum[1] += c[1], sum[2] += c[2];
            }
          for (int c = 0; c < 3; ++c) means[static_cast<size_t>(k) * 3 + c] = sum[c] / 256.0;
          if (k + 1 < minRounds) continue;
          // Standard error of the mean of k+1 independent stratified rounds, worst channel.
          se = 0;
          const int m = k + 1;
          for (int c = 0; c < 3; ++c) {
            double mu = 0, var = 0;
            for (int r = 0; r < m; ++r) mu += means[static_cast<size_t>(r) * 3 + c];
            mu /= m;
            for (int r = 0; r < m; ++r) {
              const double dv = means[static_cast<size_t>(r) * 3 + c] - mu;
              var += dv * dv;
            }
            se = std::max(se, std::sqrt(var / (m - 1) / m));
          }
          // Three rounds estimate the error poorly (2 degrees of freedom): stop only when the
          // estimate, widened by Student's t over the normal quantile, meets the target, so
          // an unluckily small estimate from few rounds does not end the pixel early.
          if (se * studentWidening(m - 1) <= opt.targetSe) {
            ++k;
            break;
          }
        }
        const int m = std::min(k, maxRounds);
        const size_t out = static_cast<size_t>(n - 1 - y) * n + x;  // top-down
        for (int c = 0; c < 3; ++c) {
          double mu = 0;
          for (int r = 0; r < m; ++r) mu += means[static_cast<size_t>(r) * 3 + c];
          img.rgb[out * 3 + c] = static_cast<float>(mu / m);
        }
        img.se[out] = static_cast<float>(se);
        img.rounds[out] = static_cast<uint16_t>(m);
      }
      const int done = rowsDone.fetch_add(1) + 1;
      if (reporter && progress) progress(done, n);
    }
  };
  unsigned threads = opt.threads > 0 ? static_cast<unsigned>(opt.threads) : std::thread::hardware_concurrency();
  threads = std::max(1u, std::min(threads, 64u));
  std::vector<std::thread> pool;
  for (unsigned i = 1; i < threads; ++i) pool.emplace_back(work, false);
  work(true);
  for (auto& t : pool) t.join();
  if (progress) progress(n, n);
  return img;
}

}  // namespace gl_compat::bench
