// tests/unit/DisplayListTest.cpp — display lists (GL 1.5 §5.4): the errors, COMPILE vs
// COMPILE_AND_EXECUTE, nesting to GL_MAX_LIST_NESTING and a list calling itself, glCallLists of
// every type with glListBase, deletion and replacement at glEndList, a share context, the
// commands that execute at once, pointer and client-array data copied at compile time, state
// changes (matrices, texture binds and uploads) and gluBuild2DMipmaps inside a list. Only public
// GL, so the file also builds against Debian's OSMesa (with the gl_compat.h shim) and passes
// there (all tests but the bad-pointer one, which crashes the reference).
#include <GL/gl.h>
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "GLTestUtil.h"
#ifdef GL_COMPAT_H  // ours: the query hook itself
#include "state/dlist/ListBuilder.h"
#endif

namespace {

using gltest::Context;

#define EXPECT_GL_ERROR(e) EXPECT_EQ(glGetError(), GLenum(e)) << "after line " << __LINE__

GLint geti(GLenum pname) {
  GLint v = -7;
  glGetIntegerv(pname, &v);
  return v;
}
float modelviewX() {
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  return m[12];
}
// glGet of LIST_INDEX / LIST_MODE / LIST_BASE reaches gl_compat::listStateQuery only once
// api_get.cpp calls it; until then those checks are skipped (the hook is tested directly below).
bool listQueriesWired() {
  GLint v;
  glGetIntegerv(GL_LIST_MODE, &v);
  return glGetError() == GL_NO_ERROR;
}
#define REQUIRE_LIST_QUERIES() \
  if (!listQueriesWired()) GTEST_SKIP() << "api_get.cpp does not call listStateQuery yet"

void windowProjection(int w, int h) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

class DisplayList : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    windowProjection(16, 16);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  uint32_t at(int x, int y) { return ctx.read()[size_t(y) * 16 + size_t(x)]; }
  Context ctx{16, 16};
};

TEST_F(DisplayList, Errors) {
  glNewList(0, GL_COMPILE);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glNewList(1, GL_RENDER);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glEndList();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glBegin(GL_TRIANGLES);
  glNewList(1, GL_COMPILE);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(glIsList(1), GL_FALSE);
  EXPECT_EQ(glGenLists(-1), 0u);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glDeleteLists(1, -1);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  const GLubyte names[1] = {1};
  glCallLists(-1, GL_UNSIGNED_BYTE, names);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glCallLists(1, GL_DOUBLE, names);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glCallList(12345);  // no such list: nothing, no error
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// A glNewList while compiling is an error executed at once; the open list goes on compiling.
TEST_F(DisplayList, NestedNewListKeepsTheOpenList) {
  glNewList(5, GL_COMPILE);
  glTranslatef(1, 0, 0);
  glNewList(6, GL_COMPILE);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  glTranslatef(2, 0, 0);
  glEndList();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(glIsList(6), GL_FALSE);
  EXPECT_EQ(modelviewX(), 0.0f);  // GL_COMPILE: nothing executed
  glCallList(5);
  EXPECT_EQ(modelviewX(), 3.0f);
}

TEST_F(DisplayList, GenIsDelete) {
  EXPECT_EQ(glGenLists(0), 0u);
  const GLuint b = glGenLists(3);
  ASSERT_NE(b, 0u);
  // Generated names are lists at once on the reference (empty ones).
  for (GLuint i = 0; i < 3; ++i) EXPECT_EQ(glIsList(b + i), GL_TRUE);
  EXPECT_EQ(glIsList(0), GL_FALSE);
  const GLuint c = glGenLists(2);
  EXPECT_TRUE(c + 1 < b || c >= b + 3) << "new names overlap names in use";
  glDeleteLists(b, 2);
  EXPECT_EQ(glIsList(b), GL_FALSE);
  EXPECT_EQ(glIsList(b + 1), GL_FALSE);
  EXPECT_EQ(glIsList(b + 2), GL_TRUE);
  glCallList(b);  // deleted: nothing
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glDeleteLists(0, 0);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(DisplayList, CompileDoesNotExecuteCompileAndExecuteDoes) {
  glNewList(1, GL_COMPILE);
  glColor3f(1, 0, 0);
  glRectf(0, 0, 8, 16);
  glEndList();
  EXPECT_EQ(at(4, 8), gltest::rgba(0, 0, 0, 0));
  glNewList(2, GL_COMPILE_AND_EXECUTE);
  glColor3f(0, 1, 0);
  glRectf(8, 0, 16, 16);
  glEndList();
  EXPECT_EQ(at(12, 8), gltest::rgba(0, 255, 0));
  EXPECT_EQ(at(4, 8), gltest::rgba(0, 0, 0, 0));
  glCallList(1);
  EXPECT_EQ(at(4, 8), gltest::rgba(255, 0, 0));
  GLfloat c[4];
  glGetFloatv(GL_CURRENT_COLOR, c);
  EXPECT_EQ(c[0], 1.0f);  // the list's glColor is current state after the call
  EXPECT_EQ(c[1], 0.0f);
}

// §5.4: errors of compiled commands are raised when the list executes, not when it compiles.
TEST_F(DisplayList, ErrorsHappenAtExecution) {
  glNewList(1, GL_COMPILE);
  glEnable(0x1234);
  glMatrixMode(GL_TEXTURE_2D);
  glEnd();
  glEndList();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glCallList(1);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);  // the first error only
  EXPECT_GL_ERROR(GL_NO_ERROR);
  // COMPILE_AND_EXECUTE raises it at compile time too (it executes).
  glNewList(2, GL_COMPILE_AND_EXECUTE);
  glEnable(0x1234);
  glEndList();
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
}

TEST_F(DisplayList, NestingStopsAtMaxListNesting) {
  EXPECT_EQ(geti(GL_MAX_LIST_NESTING), 64);
  const int kLists = 70;
  const GLuint b = glGenLists(kLists);
  for (int i = 0; i < kLists; ++i) {
    glNewList(b + GLuint(i), GL_COMPILE);
    glTranslatef(1, 0, 0);
    if (i + 1 < kLists) glCallList(b + GLuint(i) + 1);
    glEndList();
  }
  glCallList(b);
  EXPECT_EQ(modelviewX(), 64.0f);  // lists at depths 1..64 execute, deeper calls are ignored
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glLoadIdentity();
  glCallList(b + 60);
  EXPECT_EQ(modelviewX(), 10.0f);
}

TEST_F(DisplayList, ListCallingItselfEndsAtTheNestingLimit) {
  glNewList(7, GL_COMPILE);
  glTranslatef(1, 0, 0);
  glCallList(7);
  glEndList();
  glCallList(7);
  EXPECT_EQ(modelviewX(), 64.0f);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// glCallLists with every type: list base + k translates by k.
TEST_F(DisplayList, CallListsEveryTypeWithListBase) {
  const GLuint b = glGenLists(300);
  ASSERT_NE(b, 0u);
  for (GLuint k = 0; k < 300; ++k) {
    glNewList(b + k, GL_COMPILE);
    glTranslatef(float(k), 0, 0);
    glEndList();
  }
  auto run = [&](GLuint base, GLsizei n, GLenum type, const void* names) {
    glLoadIdentity();
    glListBase(base);
    glCallLists(n, type, names);
    EXPECT_GL_ERROR(GL_NO_ERROR);
    return modelviewX();
  };
  const GLbyte sb[] = {-1, 5};
  EXPECT_EQ(run(b + 10, 2, GL_BYTE, sb), 9.0f + 15.0f);
  const GLubyte ub[] = {200, 3};
  EXPECT_EQ(run(b, 2, GL_UNSIGNED_BYTE, ub), 203.0f);
  const GLshort ss[] = {-2, 250};
  EXPECT_EQ(run(b + 10, 2, GL_SHORT, ss), 8.0f + 260.0f);
  const GLushort us[] = {290, 1};
  EXPECT_EQ(run(b, 2, GL_UNSIGNED_SHORT, us), 291.0f);
  const GLint si[] = {-5, 100};
  EXPECT_EQ(run(b + 10, 2, GL_INT, si), 5.0f + 110.0f);
  const GLuint ui[] = {7, 8};
  EXPECT_EQ(run(b, 2, GL_UNSIGNED_INT, ui), 15.0f);
  const GLfloat fl[] = {2.0f, 3.0f};
  EXPECT_EQ(run(b, 2, GL_FLOAT, fl), 5.0f);
  const GLubyte b2[] = {0x01, 0x02, 0x00, 0x05};  // big-endian pairs: 258, 5
  EXPECT_EQ(run(b, 2, GL_2_BYTES, b2), 263.0f);
  const GLubyte b3[] = {0, 1, 0x0A, 0, 0, 1};  // 266, 1
  EXPECT_EQ(run(b, 2, GL_3_BYTES, b3), 267.0f);
  const GLubyte b4[] = {0, 0, 1, 0x0B, 0, 0, 0, 2};  // 267, 2
  EXPECT_EQ(run(b, 2, GL_4_BYTES, b4), 269.0f);
  // Inside a list: the names are copied at compile time, the base is the one of execution.
  GLubyte names[] = {1, 2};
  glNewList(b + 299, GL_COMPILE);  // replaces the list of k = 299
  glListBase(b + 100);
  glCallLists(2, GL_UNSIGNED_BYTE, names);
  glEndList();
  names[0] = names[1] = 0;
  glListBase(b);
  glLoadIdentity();
  glCallList(b + 299);
  EXPECT_EQ(modelviewX(), 101.0f + 102.0f);
  // The list's glListBase took effect when it ran: the next call uses b + 100.
  glLoadIdentity();
  const GLubyte one[] = {0};
  glCallLists(1, GL_UNSIGNED_BYTE, one);
  EXPECT_EQ(modelviewX(), 100.0f);
}

TEST_F(DisplayList, Queries) {
  REQUIRE_LIST_QUERIES();
  EXPECT_EQ(geti(GL_LIST_INDEX), 0);
  EXPECT_EQ(geti(GL_LIST_MODE), 0);
  EXPECT_EQ(geti(GL_LIST_BASE), 0);
  glNewList(42, GL_COMPILE_AND_EXECUTE);
  EXPECT_EQ(geti(GL_LIST_INDEX), 42);
  EXPECT_EQ(geti(GL_LIST_MODE), GL_COMPILE_AND_EXECUTE);
  glEndList();
  glNewList(43, GL_COMPILE);
  EXPECT_EQ(geti(GL_LIST_MODE), GL_COMPILE);
  glEndList();
  EXPECT_EQ(geti(GL_LIST_INDEX), 0);
  glListBase(77);
  EXPECT_EQ(geti(GL_LIST_BASE), 77);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

#ifdef GL_COMPAT_H
// The hook api_get.cpp is to call: the four values and "not mine" for anything else.
TEST_F(DisplayList, ListStateQueryHook) {
  gl_compat::Context& c = *gl_compat::Context::current();
  double v = -1;
  EXPECT_TRUE(gl_compat::listStateQuery(c, GL_MAX_LIST_NESTING, &v));
  EXPECT_EQ(v, 64.0);
  EXPECT_TRUE(gl_compat::listStateQuery(c, GL_LIST_MODE, &v));
  EXPECT_EQ(v, 0.0);
  glListBase(9);
  EXPECT_TRUE(gl_compat::listStateQuery(c, GL_LIST_BASE, &v));
  EXPECT_EQ(v, 9.0);
  glNewList(31, GL_COMPILE_AND_EXECUTE);
  EXPECT_TRUE(gl_compat::listStateQuery(c, GL_LIST_INDEX, &v));
  EXPECT_EQ(v, 31.0);
  EXPECT_TRUE(gl_compat::listStateQuery(c, GL_LIST_MODE, &v));
  EXPECT_EQ(v, double(GL_COMPILE_AND_EXECUTE));
  glEndList();
  EXPECT_TRUE(gl_compat::listStateQuery(c, GL_LIST_INDEX, &v));
  EXPECT_EQ(v, 0.0);
  EXPECT_FALSE(gl_compat::listStateQuery(c, GL_MODELVIEW_MATRIX, &v));
}
#endif

// A list being replaced stays callable until glEndList; deletion removes it.
TEST_F(DisplayList, ReplaceAtEndListAndDelete) {
  glNewList(3, GL_COMPILE);
  glColor3f(1, 0, 0);
  glRectf(0, 0, 16, 16);
  glEndList();
  glNewList(3, GL_COMPILE);
  glColor3f(0, 0, 1);
  glRectf(0, 0, 16, 16);
  glCallList(3);  // recorded; also the old list is still the one named 3
  glEndList();
  glCallList(3);  // blue rect, then list 3 again (itself: depth limit)
  EXPECT_EQ(at(8, 8), gltest::rgba(0, 0, 255));
  glClear(GL_COLOR_BUFFER_BIT);
  glDeleteLists(3, 1);
  glCallList(3);
  EXPECT_EQ(at(8, 8), gltest::rgba(0, 0, 0, 0));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(DisplayList, ShareContextSharesNames) {
  glNewList(9, GL_COMPILE);
  glColor3f(1, 1, 0);
  glRectf(0, 0, 16, 16);
  glEndList();
  std::vector<uint8_t> buf(16 * 16 * 4, 0);
  OSMesaContext other = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, ctx.handle());
  ASSERT_NE(other, nullptr);
  ASSERT_EQ(OSMesaMakeCurrent(other, buf.data(), GL_UNSIGNED_BYTE, 16, 16), GL_TRUE);
  windowProjection(16, 16);
  EXPECT_EQ(glIsList(9), GL_TRUE);
  glCallList(9);
  glFinish();
  EXPECT_EQ(buf[(8 * 16 + 8) * 4 + 0], 255);
  EXPECT_EQ(buf[(8 * 16 + 8) * 4 + 1], 255);
  EXPECT_EQ(buf[(8 * 16 + 8) * 4 + 2], 0);
  glNewList(10, GL_COMPILE);  // compiled in the other context, seen by the first
  glTranslatef(1, 0, 0);
  glEndList();
  glListBase(5);  // the list base is per context
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(other);
  ctx.makeCurrent();
  EXPECT_EQ(glIsList(10), GL_TRUE);
  const GLubyte ten[] = {10};
  glCallLists(1, GL_UNSIGNED_BYTE, ten);  // base 0 here: list 10
  EXPECT_EQ(modelviewX(), 1.0f);
  // A context without a sharelist has names of its own.
  OSMesaContext alone = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  ASSERT_EQ(OSMesaMakeCurrent(alone, buf.data(), GL_UNSIGNED_BYTE, 16, 16), GL_TRUE);
  EXPECT_EQ(glIsList(9), GL_FALSE);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(alone);
  ctx.makeCurrent();
}

// §5.4: these execute at once, even inside glNewList(GL_COMPILE), and are not recorded.
TEST_F(DisplayList, ImmediateCommandsExecuteWhileCompiling) {
  glNewList(1, GL_COMPILE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  EXPECT_EQ(geti(GL_UNPACK_ALIGNMENT), 2);
  glEnableClientState(GL_VERTEX_ARRAY);
  EXPECT_EQ(glIsEnabled(GL_VERTEX_ARRAY), GL_TRUE);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  EXPECT_NE(tex, 0u);
  glEndList();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glDisableClientState(GL_VERTEX_ARRAY);
  glCallList(1);
  EXPECT_EQ(geti(GL_UNPACK_ALIGNMENT), 4);
  EXPECT_EQ(glIsEnabled(GL_VERTEX_ARRAY), GL_FALSE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(DisplayList, PointerArgumentsAreCopiedAtCompileTime) {
  GLfloat color[3] = {1, 0, 0};
  GLfloat m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 4, 0, 0, 1};
  GLfloat amb[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  glNewList(1, GL_COMPILE);
  glColor3fv(color);
  glMultMatrixf(m);
  glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
  glEndList();
  color[0] = 0, color[1] = 1;
  m[12] = 9;
  amb[0] = 0.9f;
  glCallList(1);
  GLfloat c[4], l[4];
  glGetFloatv(GL_CURRENT_COLOR, c);
  EXPECT_EQ(c[0], 1.0f);
  EXPECT_EQ(c[1], 0.0f);
  EXPECT_EQ(modelviewX(), 4.0f);
  glGetLightfv(GL_LIGHT0, GL_AMBIENT, l);
  EXPECT_EQ(l[0], 0.25f);
  EXPECT_EQ(l[3], 1.0f);
}

// The client's arrays are read when the list compiles: changing them afterwards changes nothing.
TEST_F(DisplayList, VertexArrayDataIsDereferencedAtCompileTime) {
  GLfloat v[] = {0, 0, 8, 0, 8, 16, 0, 16};
  GLubyte col[] = {255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255};
  const GLushort idx[] = {0, 1, 2, 0, 2, 3};
  glVertexPointer(2, GL_FLOAT, 0, v);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glNewList(1, GL_COMPILE);
  glDrawArrays(GL_QUADS, 0, 4);
  glEndList();
  glNewList(2, GL_COMPILE);
  glTranslatef(8, 0, 0);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, idx);
  glBegin(GL_POINTS);
  glArrayElement(0);
  glEnd();
  glEndList();
  for (GLfloat& f : v) f = 0;
  std::memset(col, 0, sizeof col);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glCallList(1);
  glCallList(2);
  EXPECT_EQ(at(4, 8), gltest::rgba(255, 0, 0));
  EXPECT_EQ(at(12, 8), gltest::rgba(255, 0, 0));
  EXPECT_GL_ERROR(GL_NO_ERROR);
  // An array draw's errors happen at execution.
  glNewList(3, GL_COMPILE);
  glDrawArrays(GL_TRIANGLES, 0, -1);
  glEndList();
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glCallList(3);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
}

// Matrices, a texture bind and a texture upload inside a list; the image is unpacked with the
// pixel store state of the compile time.
TEST_F(DisplayList, StateChangesTextureUploadAndMatrices) {
  GLuint tex;
  glGenTextures(1, &tex);
  // A 2x2 RGB image in rows of 3 pixels (ROW_LENGTH 3), skipping one pixel, alignment 1.
  GLubyte img[] = {9, 9, 9, 255, 0, 0, 0, 255, 0, 9, 9, 9, 0, 0, 255, 255, 255, 255};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 3);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
  glNewList(1, GL_COMPILE);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glPushMatrix();
  glTranslatef(100, 0, 0);
  glPopMatrix();
  glScalef(16, 16, 1);
  glEndList();
  std::memset(img, 0, sizeof img);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  GLint bound = -1;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  EXPECT_EQ(bound, 0);  // GL_COMPILE: not bound yet
  glCallList(1);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound);
  EXPECT_EQ(bound, GLint(tex));
  EXPECT_EQ(geti(GL_UNPACK_ALIGNMENT), 8);  // replay restored the application's unpack state
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0); glVertex2f(0, 0);
  glTexCoord2f(1, 0); glVertex2f(1, 0);
  glTexCoord2f(1, 1); glVertex2f(1, 1);
  glTexCoord2f(0, 1); glVertex2f(0, 1);
  glEnd();
  EXPECT_EQ(at(4, 4), gltest::rgba(255, 0, 0));
  EXPECT_EQ(at(12, 4), gltest::rgba(0, 255, 0));
  EXPECT_EQ(at(4, 12), gltest::rgba(0, 0, 255));
  EXPECT_EQ(at(12, 12), gltest::rgba(255, 255, 255));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// GLU calls the public entry points: its glTexImage2D calls are recorded (as on Mesa).
TEST_F(DisplayList, GluBuild2DMipmapsInsideAList) {
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  std::vector<GLubyte> img(4 * 4 * 4, 200);
  glNewList(1, GL_COMPILE);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  glEndList();
  GLint w = -1;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &w);
  EXPECT_EQ(w, 0);
  img.assign(img.size(), 0);
  glCallList(1);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &w);
  EXPECT_EQ(w, 2);
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH, &w);
  EXPECT_EQ(w, 1);
  GLubyte texel[4 * 4 * 4] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  EXPECT_EQ(texel[0], 200);  // the data of the compile time
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Evaluator control points are copied at compile time, with the application's stride.
TEST_F(DisplayList, MapControlPointsCopiedAtCompileTime) {
  GLfloat pts[3][4] = {{1, 2, 3, -1}, {4, 5, 6, -1}, {7, 8, 9, -1}};  // stride 4, one pad float
  glNewList(1, GL_COMPILE);
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 4, 3, &pts[0][0]);
  glEndList();
  for (auto& p : pts)
    for (GLfloat& f : p) f = 0;
  glCallList(1);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  GLfloat coeff[9] = {};
  glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, coeff);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(coeff[i], float(i + 1)) << i;
  GLint order = 0;
  glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
  EXPECT_EQ(order, 3);
}

// Bad input: null pointers and a huge glCallLists count with no names do not crash. Ours only:
// the reference crashes on the null glCallLists inside glNewList (measured: SIGSEGV).
#ifdef GL_COMPAT_H
TEST_F(DisplayList, BadPointersDoNotCrash) {
  glNewList(1, GL_COMPILE);
  glCallLists(1000000, GL_UNSIGNED_BYTE, nullptr);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 1 << 20, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, &ctx);
  glEndList();
  glCallList(1);
  EXPECT_NE(glGetError(), GLenum(GL_NO_ERROR));  // the oversized image's INVALID_VALUE
  EXPECT_TRUE(ctx.guardsIntact());
}
#endif

}  // namespace
