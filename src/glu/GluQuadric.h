// src/glu/GluQuadric.h — the quadric object and what the four shapes share (GLU 1.3 §6):
// settings, the error path, and the trigonometric tables. The arithmetic matches SGI's GLU as
// Debian ships it, learned by recording the calls it makes (tests/glu/QuadricTrace.cpp): angles
// are computed in double and stored as float, their sine and cosine are taken in double of that
// float and stored as float, products of two stored floats are float products.
#pragma once
#include <GL/glu.h>

#include <array>
#include <cmath>

struct GLUquadric {
  GLenum normals = GLU_SMOOTH;
  GLenum orientation = GLU_OUTSIDE;
  GLenum drawStyle = GLU_FILL;
  bool texture = false;
  void(GLAPIENTRYP errorCallback)(GLenum) = nullptr;
};

namespace gl_compat::glu {

// SGI's tables hold 240 entries: more slices or stacks than 239 are drawn as 239 (measured).
constexpr int kQuadricCache = 240;
constexpr double kPi = 3.14159265358979323846;

// One table of floats per ring; one spare entry so that index `slices` (the closing copy of
// entry 0) and index `stacks` in a slice table (read by the sphere's south pole normal) stay
// in bounds. Zero-filled: where SGI's reads an entry it never wrote, we read 0.
using Ring = std::array<float, kQuadricCache + 1>;

inline float sinOf(float angle) { return float(std::sin(double(angle))); }
inline float cosOf(float angle) { return float(std::cos(double(angle))); }

// Reports `code` through the quadric's GLU_ERROR callback, if one is set.
inline void quadricError(GLUquadric* q, GLenum code) {
  if (q && q->errorCallback) q->errorCallback(code);
}

// The calls every shape makes, skipping texture coordinates when the quadric has none.
struct QuadricEmit {
  const GLUquadric& q;
  void tex(float s, float t) const {
    if (q.texture) glTexCoord2f(s, t);
  }
  static void normal(float x, float y, float z) { glNormal3f(x, y, z); }
  static void vertex(float x, float y, float z) { glVertex3f(x, y, z); }
  bool outside() const { return q.orientation == GLU_OUTSIDE; }
  bool smooth() const { return q.normals == GLU_SMOOTH; }
  bool flat() const { return q.normals == GLU_FLAT; }
};

}  // namespace gl_compat::glu
