// tests/unit/BufferObjectTest.cpp — GL 1.5 buffer objects (§2.9): names, bindings, data stores,
// sub-data, mapping, parameters and their errors (nothing changes after one); drawing from
// buffers with offsets as pointers (identical pixels to client memory); indices and arrays past
// a buffer's end (never read outside memory: run under ASan; they read as zeros, as on the
// reference); drawing from a mapped buffer. Expectations also run against Debian's OSMesa with
// GL_COMPAT_REFERENCE_BUILD defined; where gl_compat deliberately differs it says so.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "GLTestUtil.h"

namespace {

using gltest::Context;

#define EXPECT_GL_ERROR(e) EXPECT_EQ(glGetError(), GLenum(e)) << "after line " << __LINE__

GLint bufParam(GLenum target, GLenum p) {
  GLint v = -7;
  glGetBufferParameteriv(target, p, &v);
  return v;
}
GLint getInt(GLenum p) {
  GLint v = -7;
  glGetIntegerv(p, &v);
  return v;
}

TEST(BufferObject, NamesAndBindings) {
  Context ctx(8, 8);
  ASSERT_TRUE(ctx.ok());
  GLuint n[3];
  glGenBuffers(3, n);
  EXPECT_EQ(n[0], 1u);
  EXPECT_EQ(n[2], 3u);
  EXPECT_FALSE(glIsBuffer(n[0]));  // probed: a generated name is a buffer only once bound
  glBindBuffer(GL_ARRAY_BUFFER, n[0]);
  EXPECT_TRUE(glIsBuffer(n[0]));
  EXPECT_EQ(getInt(GL_ARRAY_BUFFER_BINDING), GLint(n[0]));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, n[1]);
  EXPECT_EQ(getInt(GL_ELEMENT_ARRAY_BUFFER_BINDING), GLint(n[1]));
  glBindBuffer(0x1234, n[0]);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glGenBuffers(-1, n);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_BUFFER_BINDING), GLint(n[0]));
  glDeleteBuffers(1, &n[0]);
  EXPECT_FALSE(glIsBuffer(n[0]));
  EXPECT_EQ(getInt(GL_ARRAY_BUFFER_BINDING), 0);
  EXPECT_EQ(getInt(GL_VERTEX_ARRAY_BUFFER_BINDING), 0);  // probed: reset with the deletion
  GLuint m;
  glGenBuffers(1, &m);
  EXPECT_EQ(m, 4u);  // names continue after the highest handed out (probed)
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST(BufferObject, DataMapAndErrors) {
  Context ctx(8, 8);
  ASSERT_TRUE(ctx.ok());
  GLuint b;
  glGenBuffers(1, &b);
  glBufferData(GL_ARRAY_BUFFER, 16, nullptr, GL_STATIC_DRAW);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);  // nothing bound
  glBindBuffer(GL_ARRAY_BUFFER, b);
  EXPECT_EQ(bufParam(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 0);
  EXPECT_EQ(bufParam(GL_ARRAY_BUFFER, GL_BUFFER_USAGE), GL_STATIC_DRAW);
  EXPECT_EQ(bufParam(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS), GL_READ_WRITE);
  const uint8_t bytes[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  glBufferSubData(GL_ARRAY_BUFFER, 0, 4, bytes);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);  // past the (empty) store
  glBufferData(GL_ARRAY_BUFFER, 16, nullptr, 0x1234);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glBufferData(GL_ARRAY_BUFFER, -1, nullptr, GL_STATIC_DRAW);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  EXPECT_EQ(bufParam(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 0);
  glBufferData(GL_ARRAY_BUFFER, 8, bytes, GL_DYNAMIC_DRAW);
  EXPECT_EQ(bufParam(GL_ARRAY_BUFFER, GL_BUFFER_SIZE), 8);
  glBufferSubData(GL_ARRAY_BUFFER, 2, 2, bytes + 6);
  uint8_t out[8] = {};
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, 8, out);
  EXPECT_EQ(out[2], 7);
  EXPECT_EQ(out[3], 8);
  EXPECT_EQ(out[4], 5);
  glGetBufferSubData(GL_ARRAY_BUFFER, 4, 8, out);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glBufferSubData(GL_ARRAY_BUFFER, -1, 4, bytes);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glUnmapBuffer(GL_ARRAY_BUFFER);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glMapBuffer(GL_ARRAY_BUFFER, 0x1234);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  auto* p = static_cast<uint8_t*>(glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE));
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p[2], 7);
  p[0] = 42;
  EXPECT_EQ(bufParam(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED), GL_TRUE);
  void* mp = nullptr;
  glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mp);
  EXPECT_EQ(mp, p);
  glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glBufferSubData(GL_ARRAY_BUFFER, 0, 1, bytes);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(glUnmapBuffer(GL_ARRAY_BUFFER), GL_TRUE);
  glGetBufferSubData(GL_ARRAY_BUFFER, 0, 1, out);
  EXPECT_EQ(out[0], 42);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Vertices, colours and indices from buffers at non-zero offsets, against client memory.
TEST(BufferObject, DrawWithOffsetsMatchesClientMemory) {
  Context ctx(32, 32);
  ASSERT_TRUE(ctx.ok());
  gltest::windowOrtho(32, 32);
  const float v[] = {0, 0, 20, 2, 4, 22, 31, 31, 10, 30, 30, 8};
  const GLubyte c[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255, 0, 255, 255, 255, 255, 0, 255, 255};
  const GLushort idx[] = {0, 1, 2, 3, 4, 5};
  glVertexPointer(2, GL_FLOAT, 0, v);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, idx);
  const auto ref = ctx.read();
  GLuint b[2];
  glGenBuffers(2, b);
  glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  std::vector<uint8_t> store(16 + sizeof v + sizeof c);
  std::memcpy(store.data() + 16, v, sizeof v);
  std::memcpy(store.data() + 16 + sizeof v, c, sizeof c);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(store.size()), store.data(), GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, reinterpret_cast<const void*>(16));
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, reinterpret_cast<const void*>(16 + sizeof v));
  glBindBuffer(GL_ARRAY_BUFFER, 0);  // the arrays keep their buffer
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
  GLushort eidx[8] = {9, 9, 0, 1, 2, 3, 4, 5};
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof eidx, eidx, GL_STATIC_DRAW);
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, reinterpret_cast<const void*>(4));
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(ctx.read(), ref);
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawRangeElements(GL_TRIANGLES, 0, 5, 6, GL_UNSIGNED_SHORT, reinterpret_cast<const void*>(4));
  EXPECT_EQ(ctx.read(), ref);
  void* ptr = nullptr;
  glGetPointerv(GL_COLOR_ARRAY_POINTER, &ptr);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(ptr), 16 + sizeof v);
  EXPECT_EQ(getInt(GL_COLOR_ARRAY_BUFFER_BINDING), GLint(b[0]));
}

// Indices past the vertex buffer and index reads past the element buffer: nothing outside
// memory (ASan), the missing elements read as zeros (probed: an index of 100 into a 4-vertex
// buffer draws its vertex at (0, 0)).
TEST(BufferObject, OutOfRangeReadsZeros) {
  Context ctx(64, 64);
  ASSERT_TRUE(ctx.ok());
  const float v[] = {-1, -1, 1, -1, 1, 1, -1, 1};
  GLuint b[2];
  glGenBuffers(2, b);
  glBindBuffer(GL_ARRAY_BUFFER, b[0]);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glEnableClientState(GL_VERTEX_ARRAY);
  const GLuint idx[] = {0, 1, 100000000u};
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  auto px = ctx.read();
  EXPECT_NE(px[20 * 64 + 40], 0u);  // inside (-1,-1) (1,-1) (0,0)
  EXPECT_EQ(px[40 * 64 + 20], 0u);
  EXPECT_EQ(px[2 * 64 + 62], 0u);
  glClear(GL_COLOR_BUFFER_BIT);
  glDrawArrays(GL_TRIANGLES, 2, 1000);  // far past the end
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[1]);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, 6, idx, GL_STATIC_DRAW);  // 1.5 indices
  glDrawElements(GL_TRIANGLES, 300, GL_UNSIGNED_INT, reinterpret_cast<const void*>(2));
  glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, reinterpret_cast<const void*>(1 << 30));
  glVertexPointer(2, GL_FLOAT, 0, reinterpret_cast<const void*>(1 << 30));
  glDrawArrays(GL_TRIANGLES, 0, 3);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  // A deleted buffer keeps feeding its arrays from inside its store (the reference reads
  // the offset as a client address and crashes).
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glDeleteBuffers(1, &b[0]);
#ifndef GL_COMPAT_REFERENCE_BUILD
  glDrawArrays(GL_TRIANGLES, 0, 3);
#endif
  EXPECT_TRUE(ctx.guardsIntact());
}

// Drawing from a mapped buffer: INVALID_OPERATION and nothing drawn (issue 7). The reference
// records no error and draws (probed), so the reference build expects that.
TEST(BufferObject, MappedBufferDraw) {
  Context ctx(16, 16);
  ASSERT_TRUE(ctx.ok());
  const float v[] = {-1, -1, 1, -1, 1, 1};
  GLuint b;
  glGenBuffers(1, &b);
  glBindBuffer(GL_ARRAY_BUFFER, b);
  glBufferData(GL_ARRAY_BUFFER, sizeof v, v, GL_STATIC_DRAW);
  glVertexPointer(2, GL_FLOAT, 0, nullptr);
  glEnableClientState(GL_VERTEX_ARRAY);
  glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
  glDrawArrays(GL_TRIANGLES, 0, 3);
#ifdef GL_COMPAT_REFERENCE_BUILD
  EXPECT_GL_ERROR(GL_NO_ERROR);
#else
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glFinish();
  for (uint32_t p : ctx.read()) ASSERT_EQ(p, 0u);
#endif
  glUnmapBuffer(GL_ARRAY_BUFFER);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_NE(ctx.read()[2 * 16 + 12], 0u);
}

}  // namespace
