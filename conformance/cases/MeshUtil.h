// conformance/cases/MeshUtil.h — the tessellated meshes the lighting, texgen and cube-map cases
// draw: a latitude-longitude sphere (triangle strips per stack) and a torus (quad strips per
// ring), with normals along the surface normal scaled to a chosen length. Built in float with
// the same libm on both sides, so both draw the same vertices in the same order.
#pragma once
#include <cmath>
#include <initializer_list>

#include "CaseUtil.h"

namespace conf::mesh {

constexpr float kPi = 3.14159265358979f;

// No extra attribute per vertex.
struct NoExtra {
  void operator()(int, float, const float*) const {}
};

// A sphere of radius r, normals of length nlen. Before each vertex's normal, extra(i, t, n) may
// give more attributes: i is the longitude step (0..slices), t the polar angle, n the unit normal.
template <class Extra = NoExtra>
inline void sphere(float r, float nlen, int slices, int stacks, Extra&& extra = {}) {
  for (int j = 0; j < stacks; ++j) {
    const float t0 = kPi * float(j) / float(stacks), t1 = kPi * float(j + 1) / float(stacks);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= slices; ++i) {
      const float p = 2 * kPi * float(i) / float(slices);
      for (float t : {t1, t0}) {
        const float n[3] = {std::sin(t) * std::cos(p), std::cos(t), std::sin(t) * std::sin(p)};
        extra(i, t, n);
        glNormal3f(n[0] * nlen, n[1] * nlen, n[2] * nlen);
        glVertex3f(n[0] * r, n[1] * r, n[2] * r);
      }
    }
    glEnd();
  }
}

// A torus about the z axis: ring radius R, tube radius r, normals of length nlen.
inline void torus(float R, float r, float nlen, int rings, int sides) {
  for (int i = 0; i < rings; ++i) {
    const float a0 = 2 * kPi * float(i) / float(rings), a1 = 2 * kPi * float(i + 1) / float(rings);
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= sides; ++j) {
      const float b = 2 * kPi * float(j) / float(sides);
      for (float a : {a0, a1}) {
        const float n[3] = {std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b)};
        glNormal3f(n[0] * nlen, n[1] * nlen, n[2] * nlen);
        glVertex3f((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b));
      }
    }
    glEnd();
  }
}

}  // namespace conf::mesh
