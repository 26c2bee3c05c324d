// src/eval/Bezier.h — Bézier curve and surface evaluation for the evaluators (GL 1.5 §5.1), with
// the reference's float arithmetic (probed through feedback on Mesa 22.3.6, bit for bit on
// thousands of random maps; tests/unit/EvaluatorTest.cpp holds the recorded values):
//  - points without AUTO_NORMAL: Horner's scheme on the Bernstein form, s = 1 - t,
//    out = s·out + (C(n,i)·t^i)·P_i, the binomial kept as a running float product;
//    surfaces reduce the shorter direction first (curves of the longer one at v, or at u);
//  - points with AUTO_NORMAL: de Casteljau's algorithm, which yields the partial derivatives
//    (unscaled: only their cross product's direction is used).
#pragma once

namespace gl_compat::eval {

constexpr int kMaxEvalOrder = 30;  // GL_MAX_EVAL_ORDER, as the reference reports

// out[0..dim) = the curve of `order` control points at t; point i is cp[i*stride + k].
void hornerCurve(const float* cp, int stride, int dim, int order, float t, float* out);

// out[0..dim) = the surface at (u, v); point (i, j) is cn[(i*vorder + j)*dim + k] (u major).
void hornerSurface(const float* cn, int dim, int uorder, int vorder, float u, float v, float* out);

// The point and its partial derivative directions by de Casteljau. Orders of at least 2 give the
// reference's bits; an order of 1 is a degenerate surface (the reference's normal then depends on
// memory it never wrote: not matched).
void casteljauSurface(const float* cn, int dim, int uorder, int vorder, float u, float v, float* out, float* du,
                      float* dv);

// AUTO_NORMAL's normal from casteljauSurface's results: for 4-component points the partials
// of the projected point (du·w - dw·p, up to the common 1/w²), then their cross product scaled
// by 1/sqrtf of its squared length (left alone when that is 0), as the reference computes it.
void surfaceNormal(const float* point, const float* du, const float* dv, int dim, float n[3]);

}  // namespace gl_compat::eval
