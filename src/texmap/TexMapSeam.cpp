// src/texmap/TexMapSeam.cpp — gl_compatTexMapIndexed: the per-vertex mapping of TexMap.cpp
// on an indexed triangle list, then the seam fix of the cylinder and the sphere (header): u is
// an angle, so each triangle's corners are placed on the shortest arc that holds them (the
// wrap-around fix), the poles' undefined u takes the mean of the other corners, and every
// corner whose u changed gets a copy of its vertex (shared by the triangles that agree on it).
#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstring>
#include <new>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "texmap/TexMapCore.h"

namespace gl_compat::texmap {
namespace {

struct Copy {
  unsigned source;
  float u, v;
};

uint64_t copyKey(unsigned source, float u) {
  uint32_t bits;
  std::memcpy(&bits, &u, sizeof bits);
  return (uint64_t(source) << 32) | bits;
}

// The unwrapped u of one triangle's corners (in place); true when any moved by +1.
// `use[k]` marks the corners with a defined u. The corners after the largest circular gap
// between the sorted u values get +1, so the triangle covers the shortest arc; a tie keeps
// the seam gap (no change).
bool unwrapTriangle(double u[3], const bool use[3]) {
  int order[3], n = 0;
  for (int k = 0; k < 3; ++k)
    if (use[k]) order[n++] = k;
  if (n < 2) return false;
  // Insertion sort of at most three corners by u (stable, as std::sort is on so few; written out
  // because GCC 12's -Warray-bounds misreads std::sort on a runtime length under -O2 -g).
  for (int i = 1; i < n; ++i) {
    const int v = order[i];
    int j = i;
    for (; j > 0 && u[v] < u[order[j - 1]]; --j) order[j] = order[j - 1];
    order[j] = v;
  }
  // gaps[i] is the gap after sorted value i (the last one wraps round through 1).
  double gaps[3];
  for (int i = 0; i < n; ++i)
    gaps[i] = i + 1 < n ? u[order[i + 1]] - u[order[i]] : u[order[0]] + 1.0 - u[order[n - 1]];
  int widest = n - 1;
  for (int i = 0; i < n - 1; ++i)
    if (gaps[i] > gaps[widest]) widest = i;
  if (widest == n - 1) return false;
  for (int i = 0; i <= widest; ++i) u[order[i]] += 1.0;
  return true;
}

GLCompatTexMapStatus indexed(const float* positions, const float* normals, size_t vertexCount,
                             const unsigned* indices, size_t triangleCount,
                             const GLCompatTexMapParams* params, float* uv_out,
                             size_t uvCapacity, unsigned* remap_out, unsigned* indices_out,
                             size_t* uvCount_out, GLCompatTexMapInfo* info) {
  Frame frame;
  if (!uvCount_out || !validParams(params, positions, normals, vertexCount, frame))
    return GL_COMPAT_TEXMAP_INVALID_ARGUMENT;
  // Vertex numbers must fit the unsigned indices; 3·triangleCount corners must be addressable.
  if (vertexCount > size_t(UINT_MAX) + 1 || triangleCount > SIZE_MAX / (3 * sizeof(unsigned)) ||
      (triangleCount > 0 && !indices))
    return GL_COMPAT_TEXMAP_INVALID_ARGUMENT;
  const size_t corners = 3 * triangleCount;
  for (size_t i = 0; i < corners; ++i)
    if (indices[i] >= vertexCount) return GL_COMPAT_TEXMAP_INVALID_ARGUMENT;

  GLCompatTexMapInfo local{};
  std::vector<VertexUv> base(vertexCount);
  mapVertices(positions, normals, vertexCount, *params, frame,
              centroidOf(*params, positions, vertexCount, frame), base.data(), local);

  const bool seam = params->fixSeam != 0 && (frame.surface == GL_COMPAT_TEXMAP_CYLINDER ||
                                              frame.surface == GL_COMPAT_TEXMAP_SPHERE);
  std::vector<unsigned> newIndex;
  std::vector<Copy> copies;
  if (seam) {
    newIndex.resize(corners);
    std::unordered_map<uint64_t, unsigned> copyOf;
    for (size_t tri = 0; tri < triangleCount; ++tri) {
      const unsigned* idx = indices + 3 * tri;
      double u[3];
      bool use[3], pole[3];
      for (int k = 0; k < 3; ++k) {
        const VertexUv& b = base[idx[k]];
        u[k] = b.u;
        use[k] = !b.singular && !b.invalid;
        pole[k] = b.singular && !b.invalid;
      }
      if (unwrapTriangle(u, use)) ++local.seamTriangles;
      // A pole corner takes the mean unwrapped u of the corners whose u is defined.
      double sum = 0.0;
      int n = 0;
      for (int k = 0; k < 3; ++k)
        if (use[k]) sum += u[k], ++n;
      for (int k = 0; k < 3; ++k)
        if (pole[k] && n > 0) u[k] = sum / n, ++local.poleCorners;
      for (int k = 0; k < 3; ++k) {
        const VertexUv& b = base[idx[k]];
        const float fu = float(u[k]);
        if (fu == b.u) {
          newIndex[3 * tri + k] = idx[k];
          continue;
        }
        auto [it, added] = copyOf.try_emplace(copyKey(idx[k], fu),
                                              unsigned(vertexCount + copies.size()));
        if (added) copies.push_back({idx[k], fu, b.v});
        newIndex[3 * tri + k] = it->second;
      }
    }
  }

  const size_t uvCount = vertexCount + copies.size();
  if (uvCount > size_t(UINT_MAX) + 1) return GL_COMPAT_TEXMAP_INVALID_ARGUMENT;  // unindexable
  *uvCount_out = uvCount;
  if (uvCount > uvCapacity) return GL_COMPAT_TEXMAP_CAPACITY;
  if ((uvCount > 0 && !uv_out) || (corners > 0 && !indices_out))
    return GL_COMPAT_TEXMAP_INVALID_ARGUMENT;

  for (size_t i = 0; i < vertexCount; ++i) {
    uv_out[2 * i] = base[i].u;
    uv_out[2 * i + 1] = base[i].v;
    if (remap_out) remap_out[i] = unsigned(i);
  }
  for (size_t c = 0; c < copies.size(); ++c) {
    uv_out[2 * (vertexCount + c)] = copies[c].u;
    uv_out[2 * (vertexCount + c) + 1] = copies[c].v;
    if (remap_out) remap_out[vertexCount + c] = copies[c].source;
  }
  if (seam)
    std::copy(newIndex.begin(), newIndex.end(), indices_out);
  else if (indices_out != indices && corners > 0)
    std::memmove(indices_out, indices, corners * sizeof(unsigned));
  local.duplicated = copies.size();
  if (info) *info = local;
  return GL_COMPAT_TEXMAP_OK;
}

}  // namespace
}  // namespace gl_compat::texmap

extern "C" {

GLAPI GLCompatTexMapStatus GLAPIENTRY gl_compatTexMapIndexed(
    const float* positions, const float* normals, size_t vertexCount, const unsigned* indices,
    size_t triangleCount, const GLCompatTexMapParams* params, float* uv_out, size_t uvCapacity,
    unsigned* remap_out, unsigned* indices_out, size_t* uvCount_out, GLCompatTexMapInfo* info) {
  // The C boundary: an allocation failure is a status, never an exception into C.
  try {
    return gl_compat::texmap::indexed(positions, normals, vertexCount, indices, triangleCount,
                                      params, uv_out, uvCapacity, remap_out, indices_out,
                                      uvCount_out, info);
  } catch (const std::bad_alloc&) {
    return GL_COMPAT_TEXMAP_OUT_OF_MEMORY;
  } catch (const std::length_error&) {
    return GL_COMPAT_TEXMAP_OUT_OF_MEMORY;
  }
}

}  // extern "C"
