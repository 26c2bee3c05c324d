// conformance/cases/CubeUtil.h — helpers of the cube-map case files (tex_cube*.cpp): the six face
// targets, per-face texel patterns and solid mip chains, tiles of explicit lookup directions, a
// full-screen "sky box" quad, and the sphere and torus meshes for environment mapping. Plain GL
// 1.x, compiled into both programs.
//
// Faces are numbered in GL's enum order: 0 +X, 1 −X, 2 +Y, 3 −Y, 4 +Z, 5 −Z (GL 1.5 §3.8.6,
// Table 3.19 maps a direction to a face and to (s, t) on it).
#pragma once
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <vector>

#include "MeshUtil.h"

namespace cube {

using conf::mesh::kPi;

inline GLenum faceTarget(int face) { return GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face); }

// A blue level per face (20, 65, .. 245) so a wrong face shows in the blue channel, and a visible
// tint in red/green so the faces also look different in the PNGs.
inline void faceTexel(int face, int x, int y, int n, unsigned char* p) {
  const int step = n > 1 ? 200 / (n - 1) : 0;
  p[0] = (unsigned char)(16 + x * step + (face == 1 || face == 4 ? 30 : 0));
  p[1] = (unsigned char)(16 + y * step + (face == 3 || face == 5 ? 30 : 0));
  p[2] = (unsigned char)(20 + face * 45 + (((x ^ y) & 1) ? 10 : 0));
  p[3] = 255;
}

// R ramps with the texel's x, G with its y (so a flipped axis or an off-by-one texel shows), B
// names the face; `seed` != 0 hashes the pattern (CaseUtil's hashed bytes) for a second image.
inline std::vector<unsigned char> faceImage(int face, int n, unsigned seed = 0) {
  std::vector<unsigned char> px(std::size_t(n) * n * 4);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      unsigned char* p = &px[(std::size_t(y) * n + x) * 4];
      faceTexel(face, x, y, n, p);
      if (seed) p[1] = conf::hashedTexelByte(x, y, face, 2, seed);
    }
  return px;
}

inline void filters(GLenum minF, GLenum magF) {
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GLint(minF));
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GLint(magF));
}

inline void wraps(GLenum w) {
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GLint(w));
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GLint(w));
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GLint(w));
}

// A new cube texture bound to the active unit, six n x n faces of faceImage, one level.
inline GLuint patternedCube(int n, GLenum filter, unsigned seed = 0) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int f = 0; f < 6; ++f) {
    const std::vector<unsigned char> px = faceImage(f, n, seed);
    glTexImage2D(faceTarget(f), 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  }
  filters(filter, filter);
  wraps(GL_CLAMP_TO_EDGE);
  return t;
}

// The colour of mip level `level` of face `face` in the solid chains: red and green name the
// level, blue the face, alpha both (so any wrong level or face shows in some channel).
inline void levelColor(int face, int level, unsigned char* p) {
  static const unsigned char kLevel[8][2] = {{230, 30},  {40, 210}, {140, 60}, {240, 200},
                                             {20, 120}, {180, 250}, {90, 20}, {250, 250}};
  p[0] = kLevel[level % 8][0];
  p[1] = kLevel[level % 8][1];
  p[2] = (unsigned char)(20 + face * 45);
  p[3] = (unsigned char)(255 - level * 20 - face * 5);
}

// Solid levels 0..log2(n) on every face of the bound cube texture.
inline void solidChain(int n) {
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int f = 0; f < 6; ++f)
    for (int lv = 0, s = n; s >= 1; ++lv, s /= 2) {
      std::vector<unsigned char> px(std::size_t(s) * s * 4);
      for (std::size_t i = 0; i < px.size(); i += 4) levelColor(f, lv, &px[i]);
      glTexImage2D(faceTarget(f), lv, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    }
}

inline void replaceEnv() {
  glEnable(GL_TEXTURE_CUBE_MAP);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

// The axes of a tile looking at face `face`: its centre direction c (the major axis, sign
// included) and two tangent axes a, b (the other two axes in cyclic order).
inline void faceAxes(int face, float* c, float* a, float* b) {
  const int axis = face / 2;
  for (int i = 0; i < 3; ++i) c[i] = a[i] = b[i] = 0;
  c[axis] = (face & 1) ? -1.0f : 1.0f;
  a[(axis + 1) % 3] = 1;
  b[(axis + 2) % 3] = 1;
}

// The direction that GL 1.5 Table 3.19 maps to face `face` at (sc, tc) with |ma| = 1 (the
// table inverted: +X (1, −tc, −sc), −X (−1, −tc, sc), +Y (sc, 1, tc), −Y (sc, −1, −tc),
// +Z (sc, −tc, 1), −Z (−sc, −tc, −1)), for building images that are continuous across faces.
inline void texelDirection(int face, float sc, float tc, float* d) {
  const float t[6][3] = {{1, -tc, -sc}, {-1, -tc, sc}, {sc, 1, tc}, {sc, -1, -tc}, {sc, -tc, 1}, {-sc, -tc, -1}};
  for (int j = 0; j < 3; ++j) d[j] = t[face][j];
}

// An axis-aligned quad (x0, y0)-(x1, y1) whose corners carry the directions
// k·(c + u·a + v·b), u from u0 to u1 along x and v from v0 to v1 along y: the face
// coordinates of the centre face are then affine in the window (constant λ), and where |u| or
// |v| passes |k| the neighbouring face shows.
inline void directionTile(float x0, float y0, float x1, float y1, const float* c, const float* a,
                          const float* b, float u0, float u1, float v0, float v1, float k = 1) {
  const float xs[4] = {x0, x1, x1, x0}, ys[4] = {y0, y0, y1, y1};
  const float us[4] = {u0, u1, u1, u0}, vs[4] = {v0, v0, v1, v1};
  glBegin(GL_QUADS);
  for (int i = 0; i < 4; ++i) {
    float d[3];
    for (int j = 0; j < 3; ++j) d[j] = k * (c[j] + us[i] * a[j] + vs[i] * b[j]);
    glTexCoord3fv(d);
    glVertex2f(xs[i], ys[i]);
  }
  glEnd();
}

// A tile centred on face `face`: u, v over [−spread, spread], shifted by 0.3 pixel in u and 0.15
// in v so that no pixel centre sits on the tile's diagonals (|u| = |v|: the face ties), on a face
// boundary, or on the face's centre lines (texel boundaries of NEAREST).
inline void faceTile(int face, float x0, float y0, float size, float spread, float k = 1) {
  float c[3], a[3], b[3];
  faceAxes(face, c, a, b);
  const float px = 2 * spread / size;
  directionTile(x0, y0, x0 + size, y0 + size, c, a, b, -spread + 0.3f * px, spread + 0.3f * px,
                -spread + 0.15f * px, spread + 0.15f * px, k);
}

// The six faces in a 3 x 2 grid of `size`-pixel tiles (faces 0..2 on the bottom row).
inline void faceGrid(float size, float spread, float k = 1) {
  for (int f = 0; f < 6; ++f) faceTile(f, float(f % 3) * size, float(f / 3) * size, size, spread, k);
}

// 3x3 rotation R (row-major) of `deg` degrees about the unit axis (x, y, z), as glRotatef builds.
inline void rotation(float deg, float x, float y, float z, float* r) {
  const float l = std::sqrt(x * x + y * y + z * z);
  x /= l, y /= l, z /= l;
  const float a = deg * kPi / 180, c = std::cos(a), s = std::sin(a), t = 1 - c;
  const float m[9] = {t * x * x + c,     t * x * y - s * z, t * x * z + s * y,
                      t * x * y + s * z, t * y * y + c,     t * y * z - s * x,
                      t * x * z - s * y, t * y * z + s * x, t * z * z + c};
  for (int i = 0; i < 9; ++i) r[i] = m[i];
}

// A full-screen quad over the w x h viewport (pixelOrtho) whose corners carry R·(±fx, ±fy, −1):
// the ray directions of a pinhole camera, which are affine in the window, so this is the inside
// of a sky box seen through a camera of half-angle atan(fx) x atan(fy) rotated by R.
inline void skyQuad(int w, int h, const float* r, float fx, float fy) {
  const float xs[4] = {0, float(w), float(w), 0}, ys[4] = {0, 0, float(h), float(h)};
  const float ex[4] = {-fx, fx, fx, -fx}, ey[4] = {-fy, -fy, fy, fy};
  glBegin(GL_QUADS);
  for (int i = 0; i < 4; ++i) {
    const float e[3] = {ex[i], ey[i], -1};
    float d[3];
    for (int j = 0; j < 3; ++j) d[j] = r[j * 3] * e[0] + r[j * 3 + 1] * e[1] + r[j * 3 + 2] * e[2];
    glTexCoord3fv(d);
    glVertex2f(xs[i], ys[i]);
  }
  glEnd();
}

// A perspective camera looking down −z (for the meshes).
inline void camera() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 30);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// The generated mode on S, T and R.
inline void genSTR(GLenum mode) {
  for (GLenum c : {GLenum(GL_S), GLenum(GL_T), GLenum(GL_R)}) glTexGeni(c, GL_TEXTURE_GEN_MODE, GLint(mode));
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_TEXTURE_GEN_R);
}

// A latitude-longitude sphere of radius r with unit normals; with `uv` it also gives unit 0 a
// (longitude, latitude) coordinate for a base texture.
inline void sphere(float r, int slices, int stacks, bool uv = false) {
  conf::mesh::sphere(r, 1, slices, stacks, [&](int i, float t, const float*) {
    if (uv) glMultiTexCoord2f(GL_TEXTURE0, 2 * float(i) / float(slices), t / kPi);
  });
}

// A torus about the z axis: ring radius R, tube radius r, normals of length nlen.
using conf::mesh::torus;

}  // namespace cube
