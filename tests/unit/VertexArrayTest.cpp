// tests/unit/VertexArrayTest.cpp — vertex arrays (GL 1.5 §2.8): pointer and client-state
// errors (nothing changes after one), every interleaved format against the same geometry in
// immediate mode (identical pixels), glDrawElements with each index type, glDrawRangeElements,
// glMultiDraw*, glArrayElement and the current values, type conversions, the client attribute
// stack, and the 100k-triangle timing against immediate mode. The expectations were also run
// against Debian's OSMesa (llvmpipe) by building this file with -lOSMesa and a shim gl_compat.h
// (GL_COMPAT_REFERENCE_BUILD defined); the ones where gl_compat deliberately differs say so.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <vector>

#include "GLTestUtil.h"

namespace {

using gltest::Context;

#define EXPECT_GL_ERROR(e) EXPECT_EQ(glGetError(), GLenum(e)) << "after line " << __LINE__

GLint getInt(GLenum p) {
  GLint v = -7;
  glGetIntegerv(p, &v);
  return v;
}

// The largest channel difference between two read-backs.
int maxDiff(const std::vector<uint32_t>& a, const std::vector<uint32_t>& b) {
  int m = a.size() == b.size() ? 0 : 256;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
    for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(int(gltest::channel(a[i], c)) - int(gltest::channel(b[i], c))));
  return m;
}
// Arrays against immediate mode: identical here. The reference converts array data in its
// vertex fetch and immediate-mode values on the CPU, so its two images differ by up to one
// step (probed), which its build of this file allows.
#ifdef GL_COMPAT_REFERENCE_BUILD
#define EXPECT_SAME_IMAGE(a, b) EXPECT_LE(maxDiff(a, b), 1)
#else
#define EXPECT_SAME_IMAGE(a, b) EXPECT_EQ(maxDiff(a, b), 0)
#endif

void resetArrays() {
  for (GLenum c : {GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_EDGE_FLAG_ARRAY})
    glDisableClientState(c);
}

TEST(VertexArray, PointerErrorsChangeNothing) {
  Context ctx(16, 16);
  ASSERT_TRUE(ctx.ok());
  static const float v[8] = {};
  glVertexPointer(3, GL_SHORT, 12, v);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glVertexPointer(1, GL_FLOAT, 0, nullptr);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glVertexPointer(2, GL_UNSIGNED_BYTE, 0, nullptr);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glColorPointer(2, GL_FLOAT, 0, nullptr);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glNormalPointer(GL_UNSIGNED_BYTE, 0, nullptr);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glTexCoordPointer(5, GL_FLOAT, 0, nullptr);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glEdgeFlagPointer(-1, nullptr);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_SIZE), 3);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_TYPE), GL_SHORT);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_STRIDE), 12);
  void* p = nullptr;
  glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
  EXPECT_EQ(p, static_cast<const void*>(v));
  glEnableClientState(GL_LIGHTING);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glBegin(GL_TRIANGLES);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);  // probed: both are errors inside glBegin/glEnd
  EXPECT_FALSE(glIsEnabled(GL_VERTEX_ARRAY));
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_SIZE), 3);
  // Defaults (tables 6.6–6.7).
  EXPECT_EQ(getInt(GL_COLOR_ARRAY_SIZE), 4);
  EXPECT_EQ(getInt(GL_SECONDARY_COLOR_ARRAY_SIZE), 3);
  EXPECT_EQ(getInt(GL_FOG_COORD_ARRAY_TYPE), GL_FLOAT);
  EXPECT_EQ(getInt(GL_TEXTURE_COORD_ARRAY_SIZE), 4);
  EXPECT_EQ(getInt(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH), 16);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  // A negative stride is INVALID_VALUE and changes nothing (§2.5). The reference records the
  // error but stores the pointer anyway (probed: VERTEX_ARRAY_STRIDE then reads -4).
  glVertexPointer(2, GL_FLOAT, -4, nullptr);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
#ifndef GL_COMPAT_REFERENCE_BUILD
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_STRIDE), 12);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_SIZE), 3);
#endif
}

TEST(VertexArray, DrawErrorsDrawNothing) {
  Context ctx(16, 16);
  ASSERT_TRUE(ctx.ok());
  gltest::windowOrtho(16, 16);
  static const float v[] = {0, 0, 16, 0, 16, 16, 0, 16};
  static const GLushort idx[] = {0, 1, 2};
  glVertexPointer(2, GL_FLOAT, 0, v);
  glEnableClientState(GL_VERTEX_ARRAY);
  glDrawArrays(GL_TRIANGLES, 0, -1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glDrawArrays(99, 0, 3);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, idx);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glDrawElements(GL_TRIANGLES, -1, GL_UNSIGNED_SHORT, idx);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glDrawRangeElements(GL_TRIANGLES, 5, 2, 3, GL_UNSIGNED_SHORT, idx);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  const GLint firsts[] = {0};
  const GLsizei counts[] = {-1};
  glMultiDrawArrays(GL_TRIANGLES, firsts, counts, 1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glBegin(GL_TRIANGLES);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glFinish();
  for (uint32_t p : ctx.read()) ASSERT_EQ(p, 0u);
}

// Draws the same coloured, lit quads with arrays and in immediate mode: identical pixels.
TEST(VertexArray, DrawArraysMatchesImmediateLit) {
  Context ctx(64, 64);
  ASSERT_TRUE(ctx.ok());
  gltest::windowOrtho(64, 64);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  std::vector<float> pos, nrm;
  std::vector<GLubyte> col;
  gltest::Rng rng(7);
  for (int i = 0; i < 40; ++i) {
    for (int k = 0; k < 3; ++k) {
      pos.push_back(float(rng.next() % 64));
      pos.push_back(float(rng.next() % 64));
      nrm.push_back(float(int(rng.next() % 200) - 100) / 100.f);
      nrm.push_back(float(int(rng.next() % 200) - 100) / 100.f);
      nrm.push_back(1.0f);
      for (int c = 0; c < 4; ++c) col.push_back(GLubyte(rng.next()));
    }
  }
  const int n = int(pos.size() / 2);
  glVertexPointer(2, GL_FLOAT, 0, pos.data());
  glNormalPointer(GL_FLOAT, 0, nrm.data());
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, col.data());
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawArrays(GL_TRIANGLES, 0, n);
  const auto a = ctx.read();
  glClear(GL_COLOR_BUFFER_BIT);
  resetArrays();
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < n; ++i) {
    glColor4ubv(&col[4 * i]);
    glNormal3fv(&nrm[3 * i]);
    glVertex2fv(&pos[2 * i]);
  }
  glEnd();
  const auto b = ctx.read();
  EXPECT_SAME_IMAGE(a, b);
  size_t drawn = 0;
  for (uint32_t p : a) drawn += p != 0;
  EXPECT_GT(drawn, 500u);
}

// Each of table 2.5's formats against immediate mode.
TEST(VertexArray, InterleavedFormatsMatchImmediate) {
  Context ctx(32, 32);
  ASSERT_TRUE(ctx.ok());
  gltest::windowOrtho(32, 32);
  struct F { GLenum f; int t, c, n, v; bool ub; };
  const F formats[] = {{GL_V2F, 0, 0, 0, 2, false},         {GL_V3F, 0, 0, 0, 3, false},
                       {GL_C4UB_V2F, 0, 4, 0, 2, true},     {GL_C4UB_V3F, 0, 4, 0, 3, true},
                       {GL_C3F_V3F, 0, 3, 0, 3, false},     {GL_N3F_V3F, 0, 0, 3, 3, false},
                       {GL_C4F_N3F_V3F, 0, 4, 3, 3, false}, {GL_T2F_V3F, 2, 0, 0, 3, false},
                       {GL_T4F_V4F, 4, 0, 0, 4, false},     {GL_T2F_C4UB_V3F, 2, 4, 0, 3, true},
                       {GL_T2F_C3F_V3F, 2, 3, 0, 3, false}, {GL_T2F_N3F_V3F, 2, 0, 3, 3, false},
                       {GL_T2F_C4F_N3F_V3F, 2, 4, 3, 3, false}, {GL_T4F_C4F_N3F_V4F, 4, 4, 3, 4, false}};
  // A 2x2 texture so texture coordinates show in the pixels.
  const GLubyte texels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  const float quad[4][2] = {{1, 2}, {30, 1}, {31, 29}, {2, 31}};
  for (const F& f : formats) {
    SCOPED_TRACE(f.f);
    if (f.t) glEnable(GL_TEXTURE_2D); else glDisable(GL_TEXTURE_2D);
    if (f.n) { glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_COLOR_MATERIAL); }
    else glDisable(GL_LIGHTING);
    // Vertex i: tex (i&1, i>>1, 0.5, 1), colour, normal, position; packed as the format says.
    std::vector<uint8_t> data;
    auto putf = [&](float x) { uint8_t b[4]; std::memcpy(b, &x, 4); data.insert(data.end(), b, b + 4); };
    float tc[4][4], cl[4][4], nm[4][3], vp[4][4];
    GLubyte cub[4][4];
    for (int i = 0; i < 4; ++i) {
      const float t4[4] = {float(i & 1) * 1.5f, float(i >> 1), 0.5f, f.t == 4 ? 1.0f + 0.25f * i : 1.0f};
      const float c4[4] = {0.2f + 0.2f * i, 0.9f - 0.2f * i, 0.5f, f.c == 4 ? 0.8f : 1.0f};
      const float n3[3] = {0.1f * i, 0.3f, 1.0f};
      const float w = f.v == 4 ? 1.0f + 0.5f * (i & 1) : 1.0f;
      const float v4[4] = {quad[i][0] * w, quad[i][1] * w, 0.25f * w, w};
      std::memcpy(tc[i], t4, sizeof t4);
      std::memcpy(cl[i], c4, sizeof c4);
      std::memcpy(nm[i], n3, sizeof n3);
      std::memcpy(vp[i], v4, sizeof v4);
      for (int k = 0; k < 4; ++k) cub[i][k] = GLubyte(c4[k] * 255.0f + 0.5f);
      for (int k = 0; k < f.t; ++k) putf(t4[k]);
      if (f.ub) data.insert(data.end(), cub[i], cub[i] + 4);
      else for (int k = 0; k < f.c; ++k) putf(c4[k]);
      for (int k = 0; k < f.n; ++k) putf(n3[k]);
      if (f.v == 2) { putf(v4[0]); putf(v4[1]); }
      else for (int k = 0; k < f.v; ++k) putf(v4[k]);
    }
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1, 1, 1, 1);
    glInterleavedArrays(f.f, 0, data.data());
    EXPECT_GL_ERROR(GL_NO_ERROR);
    EXPECT_EQ(getInt(GL_VERTEX_ARRAY_SIZE), f.v);
    glDrawArrays(GL_QUADS, 0, 4);
    const auto a = ctx.read();
    resetArrays();
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1, 1, 1, 1);
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; ++i) {
      if (f.t == 2) glTexCoord2fv(tc[i]); else if (f.t == 4) glTexCoord4fv(tc[i]);
      if (f.ub) glColor4ubv(cub[i]);
      else if (f.c == 3) glColor3fv(cl[i]);
      else if (f.c == 4) glColor4fv(cl[i]);
      if (f.n) glNormal3fv(nm[i]);
      if (f.v == 4) glVertex4fv(vp[i]); else if (f.v == 3) glVertex3fv(vp[i]); else glVertex2fv(vp[i]);
    }
    glEnd();
    const auto b = ctx.read();
    EXPECT_SAME_IMAGE(a, b);
    EXPECT_NE(a[16 * 32 + 16], 0u);
  }
  // Errors change nothing.
  glInterleavedArrays(0x1234, 0, nullptr);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glInterleavedArrays(GL_V2F, -1, nullptr);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_SIZE), 4);
}

// Each index type, glDrawRangeElements and glMultiDraw* draw what glDrawArrays draws.
TEST(VertexArray, ElementsAndMultiDrawMatchDrawArrays) {
  Context ctx(32, 32);
  ASSERT_TRUE(ctx.ok());
  gltest::windowOrtho(32, 32);
  const float v[] = {0, 0, 20, 2, 4, 22, 31, 31, 10, 30, 30, 8};
  const GLubyte c[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255, 0, 255, 255, 255, 255, 0, 255, 255};
  glVertexPointer(2, GL_FLOAT, 0, v);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawArrays(GL_TRIANGLES, 0, 6);
  const auto ref = ctx.read();
  const GLubyte ib[] = {0, 1, 2, 3, 4, 5};
  const GLushort is[] = {0, 1, 2, 3, 4, 5};
  const GLuint ii[] = {0, 1, 2, 3, 4, 5};
  auto check = [&](auto draw) {
    glClear(GL_COLOR_BUFFER_BIT);
    draw();
    EXPECT_GL_ERROR(GL_NO_ERROR);
    EXPECT_EQ(ctx.read(), ref);
  };
  check([&] { glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, ib); });
  check([&] { glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, is); });
  check([&] { glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_INT, ii); });
  check([&] { glDrawRangeElements(GL_TRIANGLES, 0, 5, 6, GL_UNSIGNED_SHORT, is); });
  const GLint firsts[] = {0, 3};
  const GLsizei counts[] = {3, 3};
  check([&] { glMultiDrawArrays(GL_TRIANGLES, firsts, counts, 2); });
  const void* idx[] = {is, is + 3};
  check([&] { glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_SHORT, idx, 2); });
  check([&] { glBegin(GL_TRIANGLES); for (int i = 0; i < 6; ++i) glArrayElement(i); glEnd(); });
}

TEST(VertexArray, CurrentValuesAndConversions) {
  Context ctx(8, 8);
  ASSERT_TRUE(ctx.ok());
  gltest::windowOrtho(8, 8);
  const float v[] = {0, 0, 8, 0, 8, 8, 0, 8};
  const GLbyte sc[] = {-100, 50, 1, 127, -100, 50, 1, 127, -100, 50, 1, 127, -100, 50, 1, 127};
  glVertexPointer(2, GL_FLOAT, 0, v);
  glColorPointer(4, GL_BYTE, 0, sc);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glColor4f(0.5f, 0.25f, 0.5f, 0.5f);
  glDrawArrays(GL_QUADS, 0, 4);
  // Signed bytes convert as max(c / 127, -1), as the reference converts array data (probed).
  EXPECT_EQ(ctx.read()[9], gltest::rgba(0, 100, 2, 255));
  float cur[4];
  glGetFloatv(GL_CURRENT_COLOR, cur);  // probed: glDrawArrays leaves the current colour
  EXPECT_EQ(cur[1], 0.25f);
  // glArrayElement is the immediate-mode commands (§2.8): outside glBegin/glEnd it sets the
  // current values, converted as glColor4bv converts, (2c + 1) / 255 (probed), unlike the
  // draw commands above.
  glArrayElement(1);
  glGetFloatv(GL_CURRENT_COLOR, cur);
  EXPECT_FLOAT_EQ(cur[1], 101.0f / 255.0f);
  EXPECT_FLOAT_EQ(cur[0], -199.0f / 255.0f);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST(VertexArray, ClientAttribStack) {
  Context ctx(8, 8);
  ASSERT_TRUE(ctx.ok());
  const float v[8] = {};
  glVertexPointer(2, GL_FLOAT, 0, v);
  glEnableClientState(GL_VERTEX_ARRAY);
  glClientActiveTexture(GL_TEXTURE1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  EXPECT_EQ(getInt(GL_CLIENT_ATTRIB_STACK_DEPTH), 1);
  glDisableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(4, GL_SHORT, 8, nullptr);
  glClientActiveTexture(GL_TEXTURE0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPopClientAttrib();
  EXPECT_TRUE(glIsEnabled(GL_VERTEX_ARRAY));
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_SIZE), 2);
  EXPECT_EQ(getInt(GL_CLIENT_ACTIVE_TEXTURE), GL_TEXTURE1);
  EXPECT_EQ(getInt(GL_UNPACK_ALIGNMENT), 2);
  // Only the saved group comes back.
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glDisableClientState(GL_VERTEX_ARRAY);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPopClientAttrib();
  EXPECT_FALSE(glIsEnabled(GL_VERTEX_ARRAY));
  EXPECT_EQ(getInt(GL_UNPACK_ALIGNMENT), 2);
  for (int i = 0; i < 16; ++i) glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  EXPECT_GL_ERROR(GL_STACK_OVERFLOW);
  EXPECT_EQ(getInt(GL_CLIENT_ATTRIB_STACK_DEPTH), 16);
  for (int i = 0; i < 16; ++i) glPopClientAttrib();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glPopClientAttrib();
  EXPECT_GL_ERROR(GL_STACK_UNDERFLOW);
  glBegin(GL_TRIANGLES);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(getInt(GL_CLIENT_ATTRIB_STACK_DEPTH), 0);
}

TEST(VertexArray, LockArraysIsAHint) {
  Context ctx(8, 8);
  ASSERT_TRUE(ctx.ok());
  glLockArraysEXT(0, -1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glLockArraysEXT(0, 3);
  glLockArraysEXT(0, 3);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glUnlockArraysEXT();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glUnlockArraysEXT();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
}

// 100k small triangles (issue 7's performance case): glDrawArrays against glBegin/glVertex, same pixels; timings printed.
TEST(VertexArray, HundredThousandTrianglesTiming) {
  Context ctx(256, 256);
  ASSERT_TRUE(ctx.ok());
  gltest::windowOrtho(256, 256);
  const int n = 100000;
  std::vector<float> v(size_t(n) * 6);
  std::vector<GLubyte> c(size_t(n) * 12);
  gltest::Rng rng(3);
  // Small triangles (within 4 px of a random point) so the vertex path, not the fill, dominates.
  for (size_t t = 0; t < size_t(n); ++t) {
    const float cx = float(rng.next() % 2480) / 10.0f + 4.0f, cy = float(rng.next() % 2480) / 10.0f + 4.0f;
    for (int k = 0; k < 3; ++k) {
      v[t * 6 + size_t(2 * k)] = cx + float(int(rng.next() % 80) - 40) / 10.0f;
      v[t * 6 + size_t(2 * k + 1)] = cy + float(int(rng.next() % 80) - 40) / 10.0f;
    }
  }
  for (auto& x : c) x = GLubyte(rng.next());
  using Clock = std::chrono::steady_clock;
  auto drawArrays = [&] {
    glVertexPointer(2, GL_FLOAT, 0, v.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, c.data());
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_TRIANGLES, 0, 3 * n);
    glFinish();
    resetArrays();
  };
  auto drawImmediate = [&] {
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3 * n; ++i) {
      glColor4ubv(&c[4 * size_t(i)]);
      glVertex2fv(&v[2 * size_t(i)]);
    }
    glEnd();
    glFinish();
  };
  // One untimed draw first: the pipeline's first large draw pays its page faults (perf: the
  // array fetch itself does not show in the profile; the vertex assembly and binning do).
  drawImmediate();
  glClear(GL_COLOR_BUFFER_BIT);
  auto t0 = Clock::now();
  drawArrays();
  auto t1 = Clock::now();
  const auto a = ctx.read();
  glClear(GL_COLOR_BUFFER_BIT);
  auto t2 = Clock::now();
  drawImmediate();
  auto t3 = Clock::now();
  EXPECT_SAME_IMAGE(a, ctx.read());
  std::printf("100k triangles: glDrawArrays %.1f ms, immediate %.1f ms\n",
              std::chrono::duration<double, std::milli>(t1 - t0).count(),
              std::chrono::duration<double, std::milli>(t3 - t2).count());
}

// Indexed GL_QUADS split along v1–v3, as the reference splits them (probed: triangles (v0, v1, v3)
// and (v1, v2, v3) even when nothing is clipped), while glDrawArrays and immediate mode split
// along v0–v2: a quad whose colours differ across the two diagonals tells them apart.
TEST(VertexArray, IndexedQuadsSplitAlongV1V3) {
  Context ctx(32, 32);
  ASSERT_TRUE(ctx.ok());
  gltest::windowOrtho(32, 32);
  const float v[] = {0, 0, 32, 0, 32, 32, 0, 32};
  const GLubyte c[] = {255, 0, 0, 255, 0, 255, 0, 255, 255, 0, 0, 255, 0, 0, 255, 255};
  const GLushort idx[] = {0, 1, 2, 3};
  auto immediate = [&](const int* order, int n, GLenum mode) {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(mode);
    for (int k = 0; k < n; ++k) {
      glColor4ubv(&c[4 * order[k]]);
      glVertex2fv(&v[2 * order[k]]);
    }
    glEnd();
    glFinish();
    return ctx.read();
  };
  const int quad[] = {0, 1, 2, 3}, v1v3[] = {0, 1, 3, 1, 2, 3};
  const auto q02 = immediate(quad, 4, GL_QUADS);
  const auto q13 = immediate(v1v3, 6, GL_TRIANGLES);
  ASSERT_NE(q02, q13);
  glVertexPointer(2, GL_FLOAT, 0, v);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawElements(GL_QUADS, 4, GL_UNSIGNED_SHORT, idx);
  EXPECT_SAME_IMAGE(ctx.read(), q13);
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawArrays(GL_QUADS, 0, 4);
  EXPECT_SAME_IMAGE(ctx.read(), q02);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
}

}  // namespace
