// conformance/cases/LightUtil.h — what the lighting cases share: the camera, vector setters for
// lights and materials, and meshes with a unit normal per vertex (MeshUtil.h's sphere with
// texture coordinates and torus, and a grid of quad strips), each fine enough that Gouraud
// interpolation of the vertex colours is what the pixels compare.
#pragma once
#include <cmath>
#include <initializer_list>

#include "MeshUtil.h"

namespace conf::light {

using mesh::kPi;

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

// A sphere of radius r with unit normals and texture coordinates (longitude, latitude).
inline void sphere(float r, int slices, int stacks) {
  mesh::sphere(r, 1, slices, stacks, [&](int i, float t, const float*) {
    glTexCoord2f(float(i) / float(slices), t / kPi);
  });
}

// A torus about the z axis: ring radius R, tube radius r, unit normals.
inline void torus(float R, float r, int rings, int sides) { mesh::torus(R, r, 1, rings, sides); }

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
