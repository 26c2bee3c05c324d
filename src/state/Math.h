// src/state/Math.h — the small value types the pipeline passes around (float, as the
// reference computes). GLM does the matrix work off the hot path (inverses, products).
#pragma once
#include <glm/glm.hpp>

namespace gl_compat {

using Vec4 = glm::vec4;
using Mat4 = glm::mat4;  // column-major, as GL stores matrices

// clip = M * v, written out so the order of the float additions is fixed.
inline Vec4 transform(const Mat4& m, const Vec4& v) {
  return Vec4(m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z + m[3][0] * v.w,
              m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z + m[3][1] * v.w,
              m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z + m[3][2] * v.w,
              m[0][3] * v.x + m[1][3] * v.y + m[2][3] * v.z + m[3][3] * v.w);
}

inline float clamp01(float v) { return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f; }  // NaN -> 0

}  // namespace gl_compat
