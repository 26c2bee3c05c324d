// conformance/cases/array_mesh.cpp — meshes from vertex arrays and buffer objects (issue 7):
// a lit, textured grid from glInterleavedArrays, integer normal and colour types, texture
// coordinates on two units through glClientActiveTexture, glArrayElement inside glBegin/glEnd,
// unsigned-byte indices from an element buffer, and an interleaved buffer with a stride.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <cmath>
#include <vector>

#include "CaseUtil.h"

namespace {

// An n x n grid of quads over [4, 60]^2 bulged in z, as T2F_N3F_V3F, with GL_QUADS indices.
struct Grid {
  std::vector<float> data;  // t2 n3 v3 per vertex
  std::vector<GLushort> idx;
};
Grid makeGrid(int n) {
  Grid g;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float u = float(i) / float(n), v = float(j) / float(n);
      const float x = u * 2.0f - 1.0f, y = v * 2.0f - 1.0f;
      const float nx = x * 0.6f, ny = y * 0.6f, nz = 1.0f;
      const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
      const float d[8] = {u * 2.0f, v * 2.0f, nx / len, ny / len, nz / len, 4.0f + 56.0f * u, 4.0f + 56.0f * v, 0.0f};
      g.data.insert(g.data.end(), d, d + 8);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      const GLushort q[4] = {GLushort(a), GLushort(a + 1), GLushort(a + n + 2), GLushort(a + n + 1)};
      g.idx.insert(g.idx.end(), q, q + 4);
    }
  return g;
}

void checkerTexture() {
  GLubyte t[8 * 8 * 4];
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 4; ++c) t[(y * 8 + x) * 4 + c] = conf::hashedTexelByte(x, y, 0, c, 5);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
}

void light() {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const float pos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
}

}  // namespace

CONF_CASE(array_lit_textured_grid_interleaved, "arrays tex-env lighting", 64, 64) {
  conf::pixelOrtho(64, 64);
  light();
  checkerTexture();
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  const Grid g = makeGrid(6);
  glInterleavedArrays(GL_T2F_N3F_V3F, 0, g.data.data());
  glDrawElements(GL_QUADS, GLsizei(g.idx.size()), GL_UNSIGNED_SHORT, g.idx.data());
}

CONF_CASE(array_integer_normals_colors_lit, "arrays lighting", 64, 64) {
  conf::pixelOrtho(64, 64);
  light();
  glEnable(GL_COLOR_MATERIAL);
  const Grid g = makeGrid(5);
  const size_t nv = g.data.size() / 8;
  std::vector<float> pos;
  std::vector<GLshort> nrm;
  std::vector<GLushort> col;
  for (size_t i = 0; i < nv; ++i) {
    pos.push_back(g.data[i * 8 + 5]);
    pos.push_back(g.data[i * 8 + 6]);
    for (int k = 0; k < 3; ++k) nrm.push_back(GLshort(g.data[i * 8 + 2 + k] * 32767.0f));
    col.push_back(GLushort(i * 2000 % 65536));
    col.push_back(GLushort(65535 - i * 1500 % 65536));
    col.push_back(40000);
  }
  glVertexPointer(2, GL_FLOAT, 0, pos.data());
  glNormalPointer(GL_SHORT, 0, nrm.data());
  glColorPointer(3, GL_UNSIGNED_SHORT, 0, col.data());
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawElements(GL_QUADS, GLsizei(g.idx.size()), GL_UNSIGNED_SHORT, g.idx.data());
}

CONF_CASE(array_two_unit_texcoords_client_active, "arrays tex-env", 64, 64) {
  conf::pixelOrtho(64, 64);
  checkerTexture();
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE1);
  checkerTexture();
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  const float v[] = {4, 4, 60, 6, 58, 60, 6, 58};
  const float t0[] = {0, 0, 1, 0, 1, 1, 0, 1};
  const GLshort t1[] = {0, 0, 0, 1, 3, 0, 3, 1, 3, 3, 0, 1, 0, 3, 0, 1};
  glVertexPointer(2, GL_FLOAT, 0, v);
  glEnableClientState(GL_VERTEX_ARRAY);
  glClientActiveTexture(GL_TEXTURE0);
  glTexCoordPointer(2, GL_FLOAT, 0, t0);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glClientActiveTexture(GL_TEXTURE1);
  glTexCoordPointer(4, GL_SHORT, 0, t1);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glDrawArrays(GL_QUADS, 0, 4);
}

CONF_CASE(array_element_in_begin_end, "arrays", 64, 64) {
  conf::pixelOrtho(64, 64);
  const int v[] = {4, 4, 60, 4, 32, 60, 10, 50, 54, 50, 32, 8};
  const GLbyte c[] = {127, 0, 0, 0, 127, 0, 0, 0, 127, 127, 127, 0, 0, 127, 127, 127, 0, 127};
  glVertexPointer(2, GL_INT, 0, v);
  glColorPointer(3, GL_BYTE, 0, c);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 6; ++i) glArrayElement(i);
  glEnd();
  float cur[4];
  glGetFloatv(GL_CURRENT_COLOR, cur);
  conf::record("current_r_x255", std::floor(cur[0] * 255.0f + 0.5f));
}

CONF_CASE(buffer_ubyte_indices_strip, "buffers arrays", 64, 64) {
  conf::pixelOrtho(64, 64);
  const Grid g = makeGrid(4);
  GLuint b[2];
  glGenBuffers(2, b);
  glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(g.data.size() * sizeof(float)), g.data.data(), GL_STATIC_DRAW);
  glTexCoordPointer(2, GL_FLOAT, 32, nullptr);
  glColorPointer(3, GL_FLOAT, 32, reinterpret_cast<const void*>(8));  // the normal read as a colour
  glVertexPointer(3, GL_FLOAT, 32, reinterpret_cast<const void*>(20));
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  // One strip across the first two rows, indices as unsigned bytes from a buffer.
  GLubyte idx[10];
  for (int i = 0; i < 5; ++i) idx[2 * i] = GLubyte(i + 5), idx[2 * i + 1] = GLubyte(i);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
  glDrawElements(GL_TRIANGLE_STRIP, 10, GL_UNSIGNED_BYTE, nullptr);
}

CONF_CASE(buffer_interleaved_lit_c4f_n3f, "buffers arrays lighting", 64, 64) {
  conf::pixelOrtho(64, 64);
  light();
  glEnable(GL_COLOR_MATERIAL);
  const Grid g = makeGrid(3);
  std::vector<float> d;  // C4F_N3F_V3F
  for (size_t i = 0; i < g.data.size() / 8; ++i) {
    const float* s = &g.data[i * 8];
    const float e[10] = {s[0] * 0.5f, 1.0f - s[1] * 0.5f, 0.6f, 1.0f, s[2], s[3], s[4], s[5], s[6], s[7]};
    d.insert(d.end(), e, e + 10);
  }
  GLuint b;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(d.size() * sizeof(float)), d.data(), GL_STATIC_DRAW);
  glInterleavedArrays(GL_C4F_N3F_V3F, 0, nullptr);  // offsets into the bound buffer
  glDrawElements(GL_QUADS, GLsizei(g.idx.size()), GL_UNSIGNED_SHORT, g.idx.data());
}
