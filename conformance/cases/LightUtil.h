// conformance/cases/LightUtil.h — what the lighting cases share: the camera, vector setters for
// lights and materials, and the meshes with a unit normal per vertex (a sphere of triangle
// strips with texture coordinates, a torus and a grid of quad strips). Every mesh is emitted
// with the same float arithmetic on both sides, fine enough that Gouraud interpolation of the
// vertex colours is what the pixels compare.
#pragma once
#include <cmath>
#include <initializer_list>

#include "CaseUtil.h"

namespace conf::light {

constexpr float kPi = 3.14159265358979f;

// A frustum looking down -z; depth testing for closed meshes, whose near side must win whatever
// the strip order.
inline void camera(bool depthTest = true) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 30);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  if (depthTest) glEnable(GL_DEPTH_TEST);
}

inline void lightv(GLenum l, GLenum p, float a, float b, float c, float d) {
  const float v[4] = {a, b, c, d};
  glLightfv(l, p, v);
}
inline void materialv(GLenum f, GLenum p, float a, float b, float c, float d) {
  const float v[4] = {a, b, c, d};
  glMaterialfv(f, p, v);
}

// A sphere of radius r with unit normals and texture coordinates, triangle strips per stack.
inline void sphere(float r, int slices, int stacks) {
  for (int j = 0; j < stacks; ++j) {
    const float t0 = kPi * float(j) / float(stacks), t1 = kPi * float(j + 1) / float(stacks);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= slices; ++i) {
      const float p = 2 * kPi * float(i) / float(slices);
      for (float t : {t1, t0}) {
        const float n[3] = {std::sin(t) * std::cos(p), std::cos(t), std::sin(t) * std::sin(p)};
        glTexCoord2f(float(i) / float(slices), t / kPi);
        glNormal3f(n[0], n[1], n[2]);
        glVertex3f(n[0] * r, n[1] * r, n[2] * r);
      }
    }
    glEnd();
  }
}

// A torus about the z axis: ring radius R, tube radius r, unit normals.
inline void torus(float R, float r, int rings, int sides) {
  for (int i = 0; i < rings; ++i) {
    const float a0 = 2 * kPi * float(i) / float(rings), a1 = 2 * kPi * float(i + 1) / float(rings);
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= sides; ++j) {
      const float b = 2 * kPi * float(j) / float(sides);
      for (float a : {a0, a1}) {
        glNormal3f(std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b));
        glVertex3f((R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b));
      }
    }
    glEnd();
  }
}

// A square grid in the z = 0 plane, [-s, s]^2, n x n cells, normal +z.
inline void grid(float s, int n) {
  glNormal3f(0, 0, 1);
  for (int j = 0; j < n; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= n; ++i)
      for (int k : {j + 1, j}) glVertex3f(-s + 2 * s * float(i) / float(n), -s + 2 * s * float(k) / float(n), 0);
    glEnd();
  }
}

}  // namespace conf::light
