// src/glut/GlutTeapot.cpp — glutSolidTeapot / glutWireTeapot: Newell's teapot, the 10 bicubic
// Bézier patches of the classic GLUT data (rim, body ×2, lid ×2, bottom rotated into the four
// quadrants; handle ×2 and spout ×2 mirrored across the x-y plane), tessellated as freeglut 3
// tessellates them: an 8×8 grid per patch for the solid (two triangles per cell, texture
// coordinates u,v in [0,1] per patch), 10×10 for the wire (line strips along u then v);
// normals from the cross product of the two partial derivatives, the degenerate first rows of
// the lid top and the bottom centre fixed to ±y. Control points are turned into freeglut's
// frame (a 270° turn about x, scaled by size/2, z offset 1.575 to centre the teapot), so the
// front faces wind clockwise as in GLUT. The teacup and teaspoon are not provided (they warn).
#include <array>
#include <cmath>
#include <vector>

#include "GlutState.h"

namespace gl_compat::glut {
namespace {

using P3 = std::array<float, 3>;

// The control points, indexed as the patch table below indexes them. A "ring" is four points of a
// quarter circle of radius r at height z: (r,0), (r,-0.56r), (0.56r,-r), (0,-r) — the 0.56 handle
// length of Newell's data.
std::vector<P3> controlPoints() {
  std::vector<P3> cp;
  auto ring = [&](float r, float z) {
    const float k = r * 0.56f;
    cp.push_back({r, 0, z});
    cp.push_back({r, -k, z});
    cp.push_back({k, -r, z});
    cp.push_back({0, -r, z});
  };
  // 0-39: rim, body.
  const float rz[10][2] = {{1.4f, 2.4f}, {1.3375f, 2.53125f}, {1.4375f, 2.53125f}, {1.5f, 2.4f}, {1.75f, 1.875f},
                           {2.0f, 1.35f}, {2.0f, 0.9f}, {2.0f, 0.45f}, {1.5f, 0.225f}, {1.5f, 0.15f}};
  for (auto& e : rz) ring(e[0], e[1]);
  // 40-47: the lid's knob top (three nearly coincident points) and its ring, then the knob's foot.
  cp.insert(cp.end(), {P3{0, 0, 3.15f}, P3{0, -0.002f, 3.15f}, P3{0.002f, 0, 3.15f}, P3{0.8f, 0, 3.15f},
                       P3{0.8f, -0.45f, 3.15f}, P3{0.45f, -0.8f, 3.15f}, P3{0, -0.8f, 3.15f}, P3{0, 0, 2.85f}});
  // 48-63: lid.
  ring(0.2f, 2.7f);
  ring(0.4f, 2.55f);
  ring(1.3f, 2.55f);
  ring(1.3f, 2.4f);
  // 64-72: bottom centre and two rings, listed from the y axis towards x.
  cp.push_back({0, 0, 0});
  cp.insert(cp.end(), {P3{0, -1.425f, 0}, P3{0.798f, -1.425f, 0}, P3{1.425f, -0.798f, 0}, P3{1.425f, 0, 0},
                       P3{0, -1.5f, 0.075f}, P3{0.84f, -1.5f, 0.075f}, P3{1.5f, -0.84f, 0.075f},
                       P3{1.5f, 0, 0.075f}});
  // 73-100 handle, 101-128 spout: groups (x1,0,z1) (x1,-w,z1) (x2,-w,z2) (x2,0,z2).
  auto group = [&](float x1, float z1, float x2, float z2, float w) {
    cp.insert(cp.end(), {P3{x1, 0, z1}, P3{x1, -w, z1}, P3{x2, -w, z2}, P3{x2, 0, z2}});
  };
  group(-1.6f, 2.025f, -1.5f, 2.25f, 0.3f);
  group(-2.3f, 2.025f, -2.5f, 2.25f, 0.3f);
  group(-2.7f, 2.025f, -3.0f, 2.25f, 0.3f);
  group(-2.7f, 1.8f, -3.0f, 1.8f, 0.3f);
  group(-2.7f, 1.575f, -3.0f, 1.35f, 0.3f);
  group(-2.5f, 1.125f, -2.65f, 0.9375f, 0.3f);
  group(-2.0f, 0.9f, -1.9f, 0.6f, 0.3f);
  group(1.7f, 1.425f, 1.7f, 0.6f, 0.66f);
  group(2.6f, 1.425f, 3.1f, 0.825f, 0.66f);
  group(2.3f, 2.1f, 2.4f, 2.025f, 0.25f);
  group(2.7f, 2.4f, 3.3f, 2.4f, 0.25f);
  group(2.8f, 2.475f, 3.525f, 2.49375f, 0.25f);
  group(2.9f, 2.475f, 3.45f, 2.5125f, 0.15f);
  group(2.8f, 2.4f, 3.2f, 2.4f, 0.15f);
  return cp;
}

// Each patch's 16 control points, row by row. Patches 0-5 are rotated into all four quadrants,
// 6-9 mirrored once.
constexpr int kPatches[10][16] = {
    {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15},
    {12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27},
    {24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39},
    {40, 41, 42, 40, 43, 44, 45, 46, 47, 47, 47, 47, 48, 49, 50, 51},
    {48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63},
    {64, 64, 64, 64, 65, 66, 67, 68, 69, 70, 71, 72, 39, 38, 37, 36},
    {73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88},
    {85, 86, 87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100},
    {101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115, 116},
    {113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128}};

constexpr float kZOffset = 1.575f;

void bernstein(int i, float x, float* b, float* d) {
  const float ix = 1.f - x;
  switch (i) {
    case 0: *b = ix * (ix * ix); *d = -3 * (ix * ix); break;
    case 1: *b = 3 * x * (ix * ix); *d = 3 * (ix * ix) - 6 * x * ix; break;
    case 2: *b = 3 * (x * x) * ix; *d = 6 * x * ix - 3 * (x * x); break;
    default: *b = x * (x * x); *d = 3 * (x * x); break;
  }
}

struct Tessellation {
  int n = 0;  // grid points per patch side
  std::vector<float> v, nrm;  // xyz, 32 patches × n×n
};

// Copies the patch just evaluated (n×n points at `base`) into its rotated or mirrored
// siblings, which follow it.
void replicate(int copies, int n, std::vector<float>& a, size_t base) {
  const size_t count = size_t(n) * size_t(n) * 3;
  if (copies == 4) {
    for (size_t o = 0; o < count; o += 3) {
      const float x = a[base + o], y = a[base + o + 1], z = a[base + o + 2];
      const float r[3][3] = {{z, y, -x}, {-x, y, -z}, {-z, y, x}};  // 90°, 180°, 270° about y
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) a[base + count * size_t(k + 1) + o + size_t(c)] = r[k][c];
    }
  } else {
    // Rows in reverse order keep the winding after the mirror z → -z.
    for (int u = 0; u < n; ++u)
      for (int i = 0; i < n * 3; i += 3) {
        const size_t src = base + size_t(n - u - 1) * size_t(n) * 3 + size_t(i);
        const size_t dst = base + count + size_t(u) * size_t(n) * 3 + size_t(i);
        a[dst] = a[src];
        a[dst + 1] = a[src + 1];
        a[dst + 2] = -a[src + 2];
      }
  }
}

Tessellation tessellate(float scale, int n) {
  static const std::vector<P3> cpdata = controlPoints();
  std::vector<std::array<float, 4>> b0(static_cast<size_t>(n)), b1(static_cast<size_t>(n));
  for (int s = 0; s < n; ++s)
    for (int i = 0; i < 4; ++i) bernstein(i, float(s) / (float(n) - 1.f), &b0[size_t(s)][size_t(i)], &b1[size_t(s)][size_t(i)]);
  Tessellation t;
  t.n = n;
  const size_t perPatch = size_t(n) * size_t(n) * 3;
  t.v.assign(perPatch * 32, 0.0f);
  t.nrm.assign(perPatch * 32, 0.0f);
  size_t base = 0;
  for (int p = 0; p < 10; ++p) {
    float cp[4][4][3];
    for (int i = 0; i < 16; ++i) {
      const P3& c = cpdata[size_t(kPatches[p][i])];
      cp[i / 4][i % 4][0] = c[0] * scale / 2.f;
      cp[i / 4][i % 4][1] = (c[2] - kZOffset) * scale / 2.f;
      cp[i / 4][i % 4][2] = -c[1] * scale / 2.f;
    }
    for (int u = 0, o = 0; u < n; ++u)
      for (int v = 0; v < n; ++v, o += 3) {
        float t1[3] = {0, 0, 0}, t2[3] = {0, 0, 0};
        float* out = &t.v[base + size_t(o)];
        for (int i = 0; i < 4; ++i) {
          float p0[3] = {0, 0, 0}, p1[3] = {0, 0, 0};
          for (int j = 0; j < 4; ++j)
            for (int c = 0; c < 3; ++c) {
              p0[c] += b0[size_t(v)][size_t(j)] * cp[i][j][c];
              p1[c] += b1[size_t(v)][size_t(j)] * cp[i][j][c];
            }
          for (int c = 0; c < 3; ++c) {
            out[c] += b0[size_t(u)][size_t(i)] * p0[c];
            t1[c] += b0[size_t(u)][size_t(i)] * p1[c];
            t2[c] += b1[size_t(u)][size_t(i)] * p0[c];
          }
        }
        float* nm = &t.nrm[base + size_t(o)];
        nm[0] = t1[1] * t2[2] - t1[2] * t2[1];
        nm[1] = t1[2] * t2[0] - t1[0] * t2[2];
        nm[2] = t1[0] * t2[1] - t1[1] * t2[0];
        const float len = float(std::sqrt(nm[0] * nm[0] + nm[1] * nm[1] + nm[2] * nm[2]));
        if (len > 0) nm[0] /= len, nm[1] /= len, nm[2] /= len;
      }
    // The lid's top (patch 3) and the bottom's centre (patch 5) have a degenerate first row.
    if (p == 3 || p == 5)
      for (int o = 0; o < n * 3; o += 3) {
        t.nrm[base + size_t(o)] = 0;
        t.nrm[base + size_t(o) + 1] = p == 3 ? 1.f : -1.f;
        t.nrm[base + size_t(o) + 2] = 0;
      }
    const int copies = p < 6 ? 4 : 2;
    replicate(copies, n, t.v, base);
    replicate(copies, n, t.nrm, base);
    base += perPatch * size_t(copies);
  }
  return t;
}

void teapot(double size, bool wire) {
  if (!std::isfinite(size)) return;
  const int n = wire ? 10 : 8;
  // Cached per size, as freeglut caches it (a demo draws the same teapot every frame).
  static Tessellation cache[2];
  static float cachedSize[2] = {0, 0};
  Tessellation& t = cache[wire ? 1 : 0];
  if (t.n == 0 || cachedSize[wire ? 1 : 0] != float(size)) {
    t = tessellate(float(size), n);
    cachedSize[wire ? 1 : 0] = float(size);
  }
  auto vertex = [&](int idx) {
    const size_t k = size_t(idx) * 3;
    glNormal3fv(&t.nrm[k]);
    glVertex3fv(&t.v[k]);
  };
  if (wire) {
    for (int p = 0; p < 32; ++p) {
      const int idx = n * n * p;
      for (int c = 0; c < n; ++c) {
        glBegin(GL_LINE_STRIP);
        for (int r = 0; r < n; ++r) vertex(idx + r * n + c);
        glEnd();
      }
    }
    for (int p = 0; p < 32; ++p) {
      const int idx = n * n * p;
      for (int r = 0; r < n; ++r) {
        glBegin(GL_LINE_STRIP);
        for (int c = 0; c < n; ++c) vertex(idx + r * n + c);
        glEnd();
      }
    }
    return;
  }
  glBegin(GL_TRIANGLES);
  for (int p = 0; p < 32; ++p) {
    const int idx = n * n * p;
    for (int r = 0; r < n - 1; ++r)
      for (int c = 0; c < n - 1; ++c) {
        const int row1 = idx + r * n + c, row2 = row1 + n;
        const int tri[6] = {row1, row2, row2 + 1, row1, row2 + 1, row1 + 1};
        for (int k : tri) {
          const int local = k - idx;  // texture coordinates: u along rows, v along columns
          glTexCoord2f(float(local / n) / (float(n) - 1.f), float(local % n) / (float(n) - 1.f));
          vertex(k);
        }
      }
  }
  glEnd();
}

}  // namespace
}  // namespace gl_compat::glut

using namespace gl_compat::glut;

extern "C" {
FGAPI void FGAPIENTRY glutSolidTeapot(double size) { teapot(size, false); }
FGAPI void FGAPIENTRY glutWireTeapot(double size) { teapot(size, true); }
// The rest of the tea set is not provided.
FGAPI void FGAPIENTRY glutSolidTeacup(double size) { (void)size; warning("glutSolidTeacup is not implemented"); }
FGAPI void FGAPIENTRY glutWireTeacup(double size) { (void)size; warning("glutWireTeacup is not implemented"); }
FGAPI void FGAPIENTRY glutSolidTeaspoon(double size) { (void)size; warning("glutSolidTeaspoon is not implemented"); }
FGAPI void FGAPIENTRY glutWireTeaspoon(double size) { (void)size; warning("glutWireTeaspoon is not implemented"); }
}
