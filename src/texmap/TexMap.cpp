// src/texmap/TexMap.cpp — gl_compat_texmap.h's per-vertex entry points: the defaults, argument
// validation, and the O mappings of Bier and Sloan's two-part mapping (reflected ray, object
// normal, object centroid, ISN) with the half-space flip, followed by the surface's S mapping
// (TexMapSurface.cpp). The indexed variant with the seam fix is TexMapSeam.cpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "texmap/TexMapCore.h"

namespace gl_compat::texmap {
namespace {

bool finite3(const float* v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

Vec3 vec(const float* v) { return {v[0], v[1], v[2]}; }

// A unit direction, or false when d is zero or not finite (the O mapping then falls back to
// the ISN, header: info->fallbacks). Scaled first so that huge finite vectors do not overflow.
bool unitDirection(const Vec3& d, Vec3* out) {
  if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z)) return false;
  const double m = std::max(std::abs(d.x), std::max(std::abs(d.y), std::abs(d.z)));
  if (!(m > 0.0)) return false;
  const Vec3 s = d / m;
  *out = s / glm::length(s);
  return true;
}

Vec3 meshCentroid(const float* positions, size_t count, const Frame& f) {
  Vec3 sum{0.0};
  size_t n = 0;
  for (size_t i = 0; i < count; ++i) {
    const float* p = positions + 3 * i;
    if (!finite3(p)) continue;
    sum += f.toLocal(vec(p));
    ++n;
  }
  return n ? sum / double(n) : Vec3{0.0};
}

}  // namespace

Vec3 centroidOf(const GLCompatTexMapParams& params, const float* positions, size_t count,
                const Frame& f) {
  if (params.omap != GL_COMPAT_TEXMAP_OBJECT_CENTROID) return Vec3{0.0};
  return params.useMeshCentroid ? meshCentroid(positions, count, f)
                                : f.toLocal(vec(params.centroid));
}

bool validParams(const GLCompatTexMapParams* params, const float* positions,
                 const float* normals, size_t count, Frame& frame) {
  if (!params || !buildFrame(*params, frame)) return false;
  const int omap = enumValue(params->omap);
  if (omap < GL_COMPAT_TEXMAP_REFLECTED_RAY || omap > GL_COMPAT_TEXMAP_SURFACE_NORMAL)
    return false;
  const bool needsNormals = params->omap == GL_COMPAT_TEXMAP_REFLECTED_RAY ||
                            params->omap == GL_COMPAT_TEXMAP_OBJECT_NORMAL;
  if (count > 0 && (!positions || (needsNormals && !normals))) return false;
  if (params->omap == GL_COMPAT_TEXMAP_REFLECTED_RAY && !finite3(params->eye)) return false;
  if (params->omap == GL_COMPAT_TEXMAP_OBJECT_CENTROID && !params->useMeshCentroid &&
      !finite3(params->centroid))
    return false;
  // 3·count floats must be addressable.
  return count <= SIZE_MAX / (3 * sizeof(float));
}

void mapVertices(const float* positions, const float* normals, size_t count,
                 const GLCompatTexMapParams& params, const Frame& f, const Vec3& centroid,
                 VertexUv* out, GLCompatTexMapInfo& info) {
  const GLCompatTexMapOMapping omap = params.omap;
  const bool flip = params.flipHalfSpace != 0 && (omap == GL_COMPAT_TEXMAP_OBJECT_NORMAL ||
                                                  omap == GL_COMPAT_TEXMAP_OBJECT_CENTROID);
  Vec3 eye{0.0};
  if (omap == GL_COMPAT_TEXMAP_REFLECTED_RAY) eye = f.toLocal(vec(params.eye));

  for (size_t i = 0; i < count; ++i) {
    VertexUv& r = out[i];
    r = VertexUv{};
    const float* pf = positions + 3 * i;
    if (!finite3(pf)) {
      r.invalid = true;
      ++info.invalidVertices;
      continue;
    }
    const Vec3 p = f.toLocal(vec(pf));
    Vec3 outward;
    SurfacePoint sp = isnProject(f, p, &outward);

    if (omap != GL_COMPAT_TEXMAP_SURFACE_NORMAL) {
      // The ray of the O mapping: origin and unit direction.
      Vec3 origin = p, dir{0.0};
      bool ok = false;
      if (omap == GL_COMPAT_TEXMAP_OBJECT_CENTROID) {
        origin = centroid;
        ok = unitDirection(p - centroid, &dir);
      } else {
        Vec3 n;
        if (unitDirection(f.direction(vec(normals + 3 * i)), &n)) {
          if (omap == GL_COMPAT_TEXMAP_OBJECT_NORMAL) {
            dir = n;
            ok = true;
          } else {
            // R = V - 2N(N·V), V from the eye to the vertex (GL 1.5 §2.10.4's reflection).
            Vec3 v;
            if (unitDirection(p - eye, &v)) ok = unitDirection(v - 2.0 * n * glm::dot(n, v), &dir);
          }
        }
      }
      // The half-space flip (header: flipHalfSpace): a ray leaving p's side of the surface
      // would meet it on the far side; reversed, it meets it on p's side.
      if (ok && flip && glm::dot(dir, outward) < 0.0) {
        dir = -dir;
        ++info.flipped;
      }
      double t = 0.0;
      if (ok && intersectRay(f, origin, dir, &t)) {
        sp.q = origin + t * dir;
        sp.singular = false;
      } else {
        ++info.fallbacks;  // sp stays the ISN of p
      }
    }

    const Uv uv = surfaceUv(f, sp.q);
    r.u = float(uv.u);
    r.v = float(uv.v);
    r.singular = uv.singular || sp.singular;
    if (r.singular) r.u = 0.0f;
    if (r.u >= 1.0f && (f.surface == GL_COMPAT_TEXMAP_CYLINDER ||
                        f.surface == GL_COMPAT_TEXMAP_SPHERE))
      r.u = 0.0f;  // u just below 1 rounded up in float: that is θ = 0
    if (!std::isfinite(r.u) || !std::isfinite(r.v)) {
      r = VertexUv{};
      r.invalid = true;
      ++info.invalidVertices;
      continue;
    }
    if (r.singular) ++info.singular;
  }
}

}  // namespace gl_compat::texmap

using namespace gl_compat::texmap;

extern "C" {

GLAPI void GLAPIENTRY gl_compatTexMapDefaults(GLCompatTexMapParams* params) {
  if (!params) return;
  std::memset(params, 0, sizeof(*params));
  params->surface = GL_COMPAT_TEXMAP_SPHERE;
  params->omap = GL_COMPAT_TEXMAP_OBJECT_CENTROID;
  params->axis[1] = 1.0f;
  params->reference[2] = 1.0f;
  params->radius = 1.0f;
  params->extent[0] = params->extent[1] = params->extent[2] = 1.0f;
  params->useMeshCentroid = 1;
  params->flipHalfSpace = 1;
  params->fixSeam = 1;
}

GLAPI GLCompatTexMapStatus GLAPIENTRY gl_compatTexMap(const float* positions,
                                                      const float* normals, size_t count,
                                                      const GLCompatTexMapParams* params,
                                                      float* uv_out, GLCompatTexMapInfo* info) {
  Frame frame;
  if (!validParams(params, positions, normals, count, frame) || (count > 0 && !uv_out))
    return GL_COMPAT_TEXMAP_INVALID_ARGUMENT;
  GLCompatTexMapInfo local{};
  // In blocks, so that no allocation is needed (and none can fail).
  constexpr size_t kBlock = 256;
  VertexUv block[kBlock];
  const Vec3 centroid = centroidOf(*params, positions, count, frame);  // of the whole mesh
  for (size_t base = 0; base < count; base += kBlock) {
    const size_t n = std::min(kBlock, count - base);
    mapVertices(positions + 3 * base, normals ? normals + 3 * base : nullptr, n, *params, frame,
                centroid, block, local);
    for (size_t i = 0; i < n; ++i) {
      uv_out[2 * (base + i)] = block[i].u;
      uv_out[2 * (base + i) + 1] = block[i].v;
    }
  }
  if (info) *info = local;
  return GL_COMPAT_TEXMAP_OK;
}

}  // extern "C"
