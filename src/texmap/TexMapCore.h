// src/texmap/TexMapCore.h — the internals of the two-part texture mapping of
// gl_compat_texmap.h (Bier and Sloan 1986): the intermediate surface's frame, its S mapping
// (surface point -> (u,v)), its ISN projection and ray intersection (TexMapSurface.cpp), and the
// per-vertex O mapping (TexMap.cpp). Everything works in the surface's local frame, in double:
// the input is float, so double keeps the (θ,φ) of a float point exact to float precision.
#pragma once

#include <gl_compat_texmap.h>

#include <glm/glm.hpp>

#include <cstring>

namespace gl_compat::texmap {

using Vec3 = glm::dvec3;

// The intermediate surface, validated: an orthonormal frame (x = reference made perpendicular
// to the axis, y = axis × x, z = axis) around the centre, and its sizes.
struct Frame {
  GLCompatTexMapSurface surface = GL_COMPAT_TEXMAP_SPHERE;
  Vec3 centre{0.0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  double radius = 1.0;
  Vec3 extent{1.0};
  Vec3 toLocal(const Vec3& p) const { return direction(p - centre); }
  Vec3 direction(const Vec3& d) const { return {glm::dot(d, x), glm::dot(d, y), glm::dot(d, z)}; }
};

// The value a C caller stored in an enum field, read as the int it is (sizeof(enum) ==
// sizeof(int) in the C ABI), so that an out-of-range value is seen as such and never trusted
// by a C++ switch.
template <typename E>
int enumValue(const E& e) {
  static_assert(sizeof(E) == sizeof(int));
  int v;
  std::memcpy(&v, &e, sizeof v);
  return v;
}

// Fills `frame` from `params`; false for the header's INVALID_ARGUMENT cases of the surface.
bool buildFrame(const GLCompatTexMapParams& params, Frame& frame);

// A point on the intermediate surface (local coordinates), and whether its u is undefined
// (on the cylinder's or sphere's axis).
struct SurfacePoint {
  Vec3 q{0.0};
  bool singular = false;
};

// The ISN projection of the local point p (header: GL_COMPAT_TEXMAP_SURFACE_NORMAL). `outward`
// receives the direction the half-space flip compares against (the surface's outward normal at
// the projection; for the plane, the direction from p towards the plane; zero where undefined).
SurfacePoint isnProject(const Frame& f, const Vec3& p, Vec3* outward);

// The smallest t >= 0 at which origin + t·dir (dir unit length) meets the surface, if any.
bool intersectRay(const Frame& f, const Vec3& origin, const Vec3& dir, double* t);

// The S mapping of a surface point: (u,v) by the header's formula for f.surface. `singular`
// is set when u is undefined there (then u = 0).
struct Uv {
  double u = 0.0, v = 0.0;
  bool singular = false;
};
Uv surfaceUv(const Frame& f, const Vec3& q);

// u = θ/2π in [0,1) for the local direction (x,y); 0 when both are 0.
double angleU(double x, double y);

// The per-vertex result of the whole mapping, before the indexed seam fix.
struct VertexUv {
  float u = 0.0f, v = 0.0f;
  bool singular = false;  // u undefined (set to 0)
  bool invalid = false;   // non-finite input or result: (0,0)
};

// The local centroid OBJECT_CENTROID uses (the mean of the finite positions when
// params.useMeshCentroid, header); zero for the other O mappings.
Vec3 centroidOf(const GLCompatTexMapParams& params, const float* positions, size_t count,
                const Frame& frame);

// Maps `count` vertices (arguments already validated by the caller), adding to `info`.
// `centroid` is centroidOf(...) of the whole mesh (the caller may map it in blocks).
void mapVertices(const float* positions, const float* normals, size_t count,
                 const GLCompatTexMapParams& params, const Frame& frame, const Vec3& centroid,
                 VertexUv* out, GLCompatTexMapInfo& info);

// Validates the arguments common to both entry points (header: INVALID_ARGUMENT).
bool validParams(const GLCompatTexMapParams* params, const float* positions,
                 const float* normals, size_t count, Frame& frame);

}  // namespace gl_compat::texmap
