// conformance/cases/array_interleaved.cpp — every one of glInterleavedArrays' 14 formats (GL 1.5
// §2.8, table 2.5), one case each: a 4 x 4 grid of quads drawn by glDrawElements from the
// packed array, with whatever the format carries in use: colours (float or unsigned bytes),
// lit normals, texture coordinates on a checker texture (four-component ones projective, q != 1)
// and four-component positions (w != 1). Odd formats use an explicit stride with padding, so
// both the packed and the strided layouts are read.
#include <cmath>
#include <cstring>
#include <vector>

#include "CaseUtil.h"

namespace {

struct Layout {
  int t, c, n, v;  // components: texture 0/2/4, colour 0/3/4, normal 0/3, vertex 2/3/4
  bool ubColor;    // colour as four unsigned bytes
};

Layout layoutOf(GLenum f) {
  switch (f) {
    case GL_V2F: return {0, 0, 0, 2, false};
    case GL_V3F: return {0, 0, 0, 3, false};
    case GL_C4UB_V2F: return {0, 4, 0, 2, true};
    case GL_C4UB_V3F: return {0, 4, 0, 3, true};
    case GL_C3F_V3F: return {0, 3, 0, 3, false};
    case GL_N3F_V3F: return {0, 0, 3, 3, false};
    case GL_C4F_N3F_V3F: return {0, 4, 3, 3, false};
    case GL_T2F_V3F: return {2, 0, 0, 3, false};
    case GL_T4F_V4F: return {4, 0, 0, 4, false};
    case GL_T2F_C4UB_V3F: return {2, 4, 0, 3, true};
    case GL_T2F_C3F_V3F: return {2, 3, 0, 3, false};
    case GL_T2F_N3F_V3F: return {2, 0, 3, 3, false};
    case GL_T2F_C4F_N3F_V3F: return {2, 4, 3, 3, false};
    default: return {4, 4, 3, 4, false};  // GL_T4F_C4F_N3F_V4F
  }
}

void appendFloats(std::vector<unsigned char>& out, const float* f, int n) {
  const size_t at = out.size();
  out.resize(at + size_t(n) * sizeof(float));
  std::memcpy(out.data() + at, f, size_t(n) * sizeof(float));
}

void drawFormat(GLenum format, int padding) {
  const Layout L = layoutOf(format);
  const int n = 4;
  std::vector<unsigned char> data;
  size_t vertexBytes = 0;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const size_t start = data.size();
      const float u = float(i) / float(n), v = float(j) / float(n);
      const float q = 1.0f + 0.5f * u;  // projective texture coordinates
      if (L.t == 2) {
        const float t[2] = {u * 2.0f, v * 2.0f};
        appendFloats(data, t, 2);
      } else if (L.t == 4) {
        const float t[4] = {u * 2.0f * q, v * 2.0f * q, 0.0f, q};
        appendFloats(data, t, 4);
      }
      const float col[4] = {0.2f + 0.8f * u, 0.3f + 0.6f * v, 1.0f - 0.7f * u * v, 0.5f + 0.5f * v};
      if (L.ubColor) {
        for (int k = 0; k < 4; ++k) data.push_back((unsigned char)std::lround(col[k] * 255.0f));
      } else if (L.c) {
        appendFloats(data, col, L.c);
      }
      if (L.n) {
        const float nx = (u - 0.5f) * 1.2f, ny = (v - 0.5f) * 1.2f;
        const float len = std::sqrt(nx * nx + ny * ny + 1.0f);
        const float nn[3] = {nx / len, ny / len, 1.0f / len};
        appendFloats(data, nn, 3);
      }
      const float w = L.v == 4 ? 1.25f + 0.25f * v : 1.0f;
      const float pos[4] = {(-0.8f + 1.6f * u) * w, (-0.8f + 1.6f * v) * w, 0.1f * (u - v) * w, w};
      appendFloats(data, pos, L.v);
      vertexBytes = data.size() - start;
      data.resize(data.size() + size_t(padding), 0xAB);  // padding bytes never read
    }
  std::vector<GLushort> idx;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      const GLushort quad[4] = {GLushort(a), GLushort(a + 1), GLushort(a + n + 2), GLushort(a + n + 1)};
      idx.insert(idx.end(), quad, quad + 4);
    }
  if (L.t) {
    static GLubyte tex[8 * 8 * 4];
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x)
        for (int c = 0; c < 4; ++c) tex[(y * 8 + x) * 4 + c] = conf::hashedTexelByte(x, y, 0, c, 11);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, L.c || L.n ? GL_MODULATE : GL_REPLACE);
  }
  if (L.n) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const GLfloat pos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    if (L.c) {
      glEnable(GL_COLOR_MATERIAL);
      glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    }
  }
  glColor4f(0.9f, 0.6f, 0.3f, 1.0f);  // the colour when the format carries none
  glInterleavedArrays(format, padding ? GLsizei(vertexBytes) + padding : 0, data.data());
  glDrawElements(GL_QUADS, GLsizei(idx.size()), GL_UNSIGNED_SHORT, idx.data());
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_TEXTURE_COORD_ARRAY);
  conf::record("error", glGetError());
}

}  // namespace

#define INTERLEAVED_CASE(NAME, FORMAT, PADDING) \
  CONF_CASE(array_interleaved_##NAME, "arrays", 48, 48) { drawFormat(FORMAT, PADDING); }

INTERLEAVED_CASE(v2f, GL_V2F, 0)
INTERLEAVED_CASE(v3f, GL_V3F, 4)
INTERLEAVED_CASE(c4ub_v2f, GL_C4UB_V2F, 0)
INTERLEAVED_CASE(c4ub_v3f, GL_C4UB_V3F, 8)
INTERLEAVED_CASE(c3f_v3f, GL_C3F_V3F, 0)
INTERLEAVED_CASE(n3f_v3f, GL_N3F_V3F, 4)
INTERLEAVED_CASE(c4f_n3f_v3f, GL_C4F_N3F_V3F, 0)
INTERLEAVED_CASE(t2f_v3f, GL_T2F_V3F, 12)
INTERLEAVED_CASE(t4f_v4f, GL_T4F_V4F, 0)
INTERLEAVED_CASE(t2f_c4ub_v3f, GL_T2F_C4UB_V3F, 4)
INTERLEAVED_CASE(t2f_c3f_v3f, GL_T2F_C3F_V3F, 0)
INTERLEAVED_CASE(t2f_n3f_v3f, GL_T2F_N3F_V3F, 8)
INTERLEAVED_CASE(t2f_c4f_n3f_v3f, GL_T2F_C4F_N3F_V3F, 0)
INTERLEAVED_CASE(t4f_c4f_n3f_v4f, GL_T4F_C4F_N3F_V4F, 4)
