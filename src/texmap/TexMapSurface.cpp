// src/texmap/TexMapSurface.cpp — the intermediate surfaces of gl_compat_texmap.h: frame
// validation, the S mappings (plane, cylinder, sphere, box -> (u,v)), the ISN projection and
// the ray/surface intersection the other O mappings use. Formulas are the header's; the box
// uses the GL cube-map face table (GL 1.5 §3.8.6).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "texmap/TexMapCore.h"

namespace gl_compat::texmap {
namespace {

// Below float resolution relative to the radius, a point is on the axis: its θ would be the
// rounding noise of the input, so it is reported singular instead (header: info->singular).
constexpr double kAxisEps = 1e-7;

bool finite3(const float* v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

Vec3 vec(const float* v) { return {v[0], v[1], v[2]}; }

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

// The major axis of the box-scaled point s: 0, 1 or 2; ties go to x, then y (header).
int majorAxis(const Vec3& s) {
  const double ax = std::abs(s.x), ay = std::abs(s.y), az = std::abs(s.z);
  if (ax >= ay && ax >= az) return 0;
  if (ay >= az) return 1;
  return 2;
}

// GL 1.5 §3.8.6's table: (sc, tc, ma) for the face of major axis `axis` and sign of `s` on it.
Uv boxUv(const Frame& f, const Vec3& q) {
  const Vec3 s = q / f.extent;
  const int axis = majorAxis(s);
  const bool negative = s[axis] < 0.0;
  double sc = 0.0, tc = 0.0;
  switch (axis * 2 + (negative ? 1 : 0)) {
    case 0: sc = -s.z; tc = -s.y; break;  // +x
    case 1: sc = s.z; tc = -s.y; break;   // -x
    case 2: sc = s.x; tc = s.z; break;    // +y
    case 3: sc = s.x; tc = -s.z; break;   // -y
    case 4: sc = s.x; tc = -s.y; break;   // +z
    default: sc = -s.x; tc = -s.y; break; // -z
  }
  const double ma = std::abs(s[axis]);
  const double fs = ma > 0.0 ? (sc / ma + 1.0) * 0.5 : 0.5;
  const double ft = ma > 0.0 ? (tc / ma + 1.0) * 0.5 : 0.5;
  const int face = axis * 2 + (negative ? 1 : 0);
  return {(face % 3 + std::clamp(fs, 0.0, 1.0)) / 3.0,
          (face / 3 + std::clamp(ft, 0.0, 1.0)) / 2.0, false};
}

// Roots of a t² + b t + c = 0 (a > 0), smallest first; false when there are none. The
// cancellation-free form (Numerical Recipes 5.6) keeps the near root exact for a ray that
// starts on the surface.
bool quadratic(double a, double b, double c, double* t0, double* t1) {
  const double disc = b * b - 4.0 * a * c;
  if (!(disc >= 0.0)) return false;
  const double qv = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  double r0 = qv / a, r1 = qv != 0.0 ? c / qv : r0;
  if (r0 > r1) std::swap(r0, r1);
  *t0 = r0;
  *t1 = r1;
  return true;
}

// The smaller root that is >= 0. A vertex on the surface itself has a root at 0 that the
// float rounding of its coordinates may put slightly below (a point of a unit cylinder is
// off it by up to ~1e-7): within `slack`, a few float ulps of the surface's size, that counts
// as the hit at 0 (q = the vertex), not as a miss.
bool firstForward(double t0, double t1, double slack, double* t) {
  if (t0 >= -slack) return *t = std::max(t0, 0.0), true;
  if (t1 >= -slack) return *t = std::max(t1, 0.0), true;
  return false;
}

constexpr double kHitSlack = 1e-6;

}  // namespace

double angleU(double x, double y) {
  if (x == 0.0 && y == 0.0) return 0.0;
  double u = std::atan2(y, x) * (0.5 * std::numbers::inv_pi);
  if (u < 0.0) u += 1.0;
  return u >= 1.0 ? 0.0 : u;  // -tiny + 1 rounds to 1: that is θ = 0
}

bool buildFrame(const GLCompatTexMapParams& p, Frame& f) {
  const int surface = enumValue(p.surface);
  if (surface < GL_COMPAT_TEXMAP_PLANE || surface > GL_COMPAT_TEXMAP_BOX) return false;
  if (!finite3(p.center) || !finite3(p.axis) || !finite3(p.reference)) return false;
  f.surface = p.surface;
  f.centre = vec(p.center);
  const Vec3 axis = vec(p.axis);
  const double len = glm::length(axis);
  if (!positiveFinite(len)) return false;
  f.z = axis / len;
  // The reference made perpendicular to the axis; if that leaves (almost) nothing, the world
  // axis least aligned with the axis (header).
  Vec3 ref = vec(p.reference);
  Vec3 x = ref - glm::dot(ref, f.z) * f.z;
  if (!(glm::length(x) > 1e-6 * glm::length(ref))) {
    const Vec3 a = glm::abs(f.z);
    ref = a.x <= a.y && a.x <= a.z ? Vec3(1, 0, 0) : a.y <= a.z ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
    x = ref - glm::dot(ref, f.z) * f.z;
  }
  f.x = glm::normalize(x);
  f.y = glm::cross(f.z, f.x);
  f.radius = p.radius;
  f.extent = vec(p.extent);
  switch (p.surface) {
    case GL_COMPAT_TEXMAP_PLANE:
      return positiveFinite(f.extent.x) && positiveFinite(f.extent.y);
    case GL_COMPAT_TEXMAP_CYLINDER:
      return positiveFinite(f.radius) && positiveFinite(f.extent.z);
    case GL_COMPAT_TEXMAP_SPHERE:
      return positiveFinite(f.radius);
    case GL_COMPAT_TEXMAP_BOX:
      return positiveFinite(f.extent.x) && positiveFinite(f.extent.y) &&
             positiveFinite(f.extent.z);
  }
  return false;
}

SurfacePoint isnProject(const Frame& f, const Vec3& p, Vec3* outward) {
  SurfacePoint sp;
  Vec3 o{0.0};
  switch (f.surface) {
    case GL_COMPAT_TEXMAP_PLANE:
      // The plane's normal lines are perpendicular to it: the orthogonal projection.
      sp.q = {p.x, p.y, 0.0};
      o = {0.0, 0.0, p.z > 0.0 ? -1.0 : p.z < 0.0 ? 1.0 : 0.0};
      break;
    case GL_COMPAT_TEXMAP_CYLINDER: {
      // Normal lines are radial, perpendicular to the axis; p's side is its own θ.
      const double rho = std::hypot(p.x, p.y);
      if (rho <= kAxisEps * f.radius) {
        sp.q = {f.radius, 0.0, p.z};
        sp.singular = true;
      } else {
        o = {p.x / rho, p.y / rho, 0.0};
        sp.q = {f.radius * o.x, f.radius * o.y, p.z};
      }
      break;
    }
    case GL_COMPAT_TEXMAP_SPHERE: {
      const double r = glm::length(p);
      if (r <= kAxisEps * f.radius) {
        sp.q = {0.0, 0.0, f.radius};  // the centre: north pole, u undefined
        sp.singular = true;
      } else {
        o = p / r;
        sp.q = f.radius * o;
      }
      break;
    }
    case GL_COMPAT_TEXMAP_BOX: {
      // The face whose normal lines hold p on its side: the major axis of p scaled by the
      // box, as a cube map chooses (then clamped onto that face).
      const int axis = majorAxis(p / f.extent);
      const double sign = p[axis] < 0.0 ? -1.0 : 1.0;
      sp.q = glm::clamp(p, -f.extent, f.extent);
      sp.q[axis] = sign * f.extent[axis];
      o[axis] = sign;
      break;
    }
  }
  if (outward) *outward = o;
  return sp;
}

bool intersectRay(const Frame& f, const Vec3& org, const Vec3& dir, double* t) {
  switch (f.surface) {
    case GL_COMPAT_TEXMAP_PLANE: {
      if (std::abs(dir.z) <= 1e-12) return false;  // parallel
      const double tt = -org.z / dir.z;
      return firstForward(tt, tt, kHitSlack * std::max(f.extent.x, f.extent.y), t);
    }
    case GL_COMPAT_TEXMAP_CYLINDER: {
      const double a = dir.x * dir.x + dir.y * dir.y;
      if (a <= 1e-24) return false;  // parallel to the axis: never meets it
      double t0, t1;
      if (!quadratic(a, 2.0 * (org.x * dir.x + org.y * dir.y),
                     org.x * org.x + org.y * org.y - f.radius * f.radius, &t0, &t1))
        return false;
      return firstForward(t0, t1, kHitSlack * f.radius, t);
    }
    case GL_COMPAT_TEXMAP_SPHERE: {
      double t0, t1;
      if (!quadratic(1.0, 2.0 * glm::dot(org, dir), glm::dot(org, org) - f.radius * f.radius,
                     &t0, &t1))
        return false;
      return firstForward(t0, t1, kHitSlack * f.radius, t);
    }
    case GL_COMPAT_TEXMAP_BOX: {
      // Slabs: the box is the intersection of three, the ray meets it over [near, far].
      double tNear = -INFINITY, tFar = INFINITY;
      for (int k = 0; k < 3; ++k) {
        if (std::abs(dir[k]) <= 1e-12) {
          if (std::abs(org[k]) > f.extent[k]) return false;
          continue;
        }
        double ta = (-f.extent[k] - org[k]) / dir[k], tb = (f.extent[k] - org[k]) / dir[k];
        if (ta > tb) std::swap(ta, tb);
        tNear = std::max(tNear, ta);
        tFar = std::min(tFar, tb);
      }
      if (!(tNear <= tFar) || !std::isfinite(tNear) || !std::isfinite(tFar)) return false;
      return firstForward(tNear, tFar,
                          kHitSlack * std::max(f.extent.x, std::max(f.extent.y, f.extent.z)), t);
    }
  }
  return false;
}

Uv surfaceUv(const Frame& f, const Vec3& q) {
  switch (f.surface) {
    case GL_COMPAT_TEXMAP_PLANE:
      return {0.5 + q.x / (2.0 * f.extent.x), 0.5 + q.y / (2.0 * f.extent.y), false};
    case GL_COMPAT_TEXMAP_CYLINDER: {
      const bool singular = std::hypot(q.x, q.y) <= kAxisEps * f.radius;
      return {singular ? 0.0 : angleU(q.x, q.y), 0.5 + q.z / (2.0 * f.extent.z), singular};
    }
    case GL_COMPAT_TEXMAP_SPHERE: {
      const double rho = std::hypot(q.x, q.y);
      const double phi = std::atan2(rho, q.z);  // polar angle from +axis, in [0, π]
      const bool singular = rho <= kAxisEps * glm::length(q) || rho == 0.0;
      return {singular ? 0.0 : angleU(q.x, q.y), 1.0 - phi * std::numbers::inv_pi, singular};
    }
    case GL_COMPAT_TEXMAP_BOX:
      return boxUv(f, q);
  }
  return {};
}

}  // namespace gl_compat::texmap
