// src/eval/Bezier.cpp — Horner and de Casteljau evaluation of Bézier maps (Bezier.h). Every
// operation is a float operation in the order written: the bits are the reference's.
#include "eval/Bezier.h"

#include <array>
#include <cmath>

namespace gl_compat::eval {

void hornerCurve(const float* cp, int stride, int dim, int order, float t, float* out) {
  if (order < 2) {  // a constant map
    for (int k = 0; k < dim; ++k) out[k] = cp[k];
    return;
  }
  const float s = 1.0f - t;
  float binomial = float(order - 1);  // C(order-1, i), built up as a float product
  for (int k = 0; k < dim; ++k) out[k] = s * cp[k] + binomial * t * cp[stride + k];
  float tPower = t * t;
  for (int i = 2; i < order; ++i) {
    binomial *= float(order - i);
    binomial *= 1.0f / float(i);
    const float* p = cp + i * stride;
    for (int k = 0; k < dim; ++k) out[k] = s * out[k] + binomial * tPower * p[k];
    tPower *= t;
  }
}

void hornerSurface(const float* cn, int dim, int uorder, int vorder, float u, float v, float* out) {
  std::array<float, kMaxEvalOrder * 4> curve{};  // the control points of the curve left over
  const int uStride = vorder * dim;
  if (vorder > uorder) {
    if (uorder < 2) return hornerCurve(cn, dim, dim, vorder, v, out);
    // Each column j in u at u, then the resulting curve in v.
    for (int j = 0; j < vorder; ++j) hornerCurve(cn + j * dim, uStride, dim, uorder, u, &curve[j * dim]);
    hornerCurve(curve.data(), dim, dim, vorder, v, out);
  } else {
    if (vorder < 2) return hornerCurve(cn, uStride, dim, uorder, u, out);
    // Each row i in v at v, then the resulting curve in u.
    for (int i = 0; i < uorder; ++i) hornerCurve(cn + i * uStride, dim, dim, vorder, v, &curve[i * dim]);
    hornerCurve(curve.data(), dim, dim, uorder, u, out);
  }
}

namespace {

// One component of de Casteljau's algorithm over an uorder x vorder net g (row-major, u rows).
// While both directions have more than two points, a bilinear step: the u pair first, then v.
// With two points left in one direction, that direction's difference (the derivative) and its
// interpolation (the point) become two curves reduced linearly in the other direction.
void casteljauComponent(std::array<float, kMaxEvalOrder * kMaxEvalOrder>& g, int uorder, int vorder, float u,
                        float v, float* out, float* du, float* dv) {
  const float us = 1.0f - u, vs = 1.0f - v;
  const int w = vorder;  // row stride of g
  int nu = uorder, nv = vorder;
  for (; nu > 2 && nv > 2; --nu, --nv)
    for (int i = 0; i < nu - 1; ++i)
      for (int j = 0; j < nv - 1; ++j) {
        const float lo = us * g[i * w + j] + u * g[(i + 1) * w + j];
        const float hi = us * g[i * w + j + 1] + u * g[(i + 1) * w + j + 1];
        g[i * w + j] = vs * lo + v * hi;
      }
  if (nu == 2 && nv == 2) {
    const float a = g[0], b = g[1], c = g[w], d = g[w + 1];
    *du = vs * (c - a) + v * (d - b);
    *dv = us * (b - a) + u * (d - c);
    *out = us * (vs * a + v * b) + u * (vs * c + v * d);
    return;
  }
  std::array<float, kMaxEvalOrder> diff{}, point{};
  if (nu == 2) {  // two rows left: curves in v
    for (int j = 0; j < nv; ++j) {
      diff[j] = g[w + j] - g[j];
      point[j] = us * g[j] + u * g[w + j];
    }
    for (int n = nv; n > 2; --n)
      for (int j = 0; j < n - 1; ++j) {
        diff[j] = vs * diff[j] + v * diff[j + 1];
        point[j] = vs * point[j] + v * point[j + 1];
      }
    *dv = point[1] - point[0];
    *du = vs * diff[0] + v * diff[1];
    *out = vs * point[0] + v * point[1];
  } else {  // two columns left: curves in u
    for (int i = 0; i < nu; ++i) {
      diff[i] = g[i * w + 1] - g[i * w];
      point[i] = vs * g[i * w] + v * g[i * w + 1];
    }
    for (int n = nu; n > 2; --n)
      for (int i = 0; i < n - 1; ++i) {
        diff[i] = us * diff[i] + u * diff[i + 1];
        point[i] = us * point[i] + u * point[i + 1];
      }
    *du = point[1] - point[0];
    *dv = us * diff[0] + u * diff[1];
    *out = us * point[0] + u * point[1];
  }
}

}  // namespace

void casteljauSurface(const float* cn, int dim, int uorder, int vorder, float u, float v, float* out, float* du,
                      float* dv) {
  // Degenerate nets are padded to 2 in that direction by repeating the points: a well-defined
  // (zero) derivative there instead of reading past the map.
  const int nu = uorder < 2 ? 2 : uorder, nv = vorder < 2 ? 2 : vorder;
  std::array<float, kMaxEvalOrder * kMaxEvalOrder> g;
  for (int k = 0; k < dim; ++k) {
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        const int si = i < uorder ? i : uorder - 1, sj = j < vorder ? j : vorder - 1;
        g[i * nv + j] = cn[(si * vorder + sj) * dim + k];
      }
    casteljauComponent(g, nu, nv, u, v, &out[k], &du[k], &dv[k]);
  }
}

void surfaceNormal(const float* point, const float* du, const float* dv, int dim, float n[3]) {
  float a[3] = {du[0], du[1], du[2]}, b[3] = {dv[0], dv[1], dv[2]};
  if (dim == 4)
    for (int k = 0; k < 3; ++k) {
      a[k] = du[k] * point[3] - du[3] * point[k];
      b[k] = dv[k] * point[3] - dv[3] * point[k];
    }
  n[0] = a[1] * b[2] - a[2] * b[1];
  n[1] = a[2] * b[0] - a[0] * b[2];
  n[2] = a[0] * b[1] - a[1] * b[0];
  const float len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  if (len2 != 0.0f) {
    const float inv = 1.0f / std::sqrt(len2);
    for (int k = 0; k < 3; ++k) n[k] *= inv;
  }
}

}  // namespace gl_compat::eval
