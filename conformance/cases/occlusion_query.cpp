// conformance/cases/occlusion_query.cpp — occlusion queries (GL 1.5 §4.1.7): SAMPLES_PASSED
// counts fragments passing the stencil and depth tests, recorded and compared exactly, with the
// drawn scene as a picture; object state and errors.
#define GL_GLEXT_PROTOTYPES 1  // GL 1.5 entry points (glext.h) in both builds
#include <cstdio>

#include "CaseUtil.h"

namespace {
using conf::rect;
GLuint result(GLuint q) {
  GLuint v = 12345;
  glGetQueryObjectuiv(q, GL_QUERY_RESULT, &v);
  return v;
}
}  // namespace

// An occluder, then queries around quads partly behind it, one fully hidden, one with the
// colour mask off (still counted), one with a stencil test that rejects half.
CONF_CASE(occlusion_query_depth_counts, "occlusion-query depth", 48, 48) {
  conf::pixelOrtho(48, 48);
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.5f, 0.5f, 0.5f);
  rect(10, 10, 30, 30, 0.5f);
  GLuint q[4];
  glGenQueries(4, q);
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glColor3f(1, 0, 0);
  rect(0, 0, 20, 20, 0.0f);  // 400 - 100 hidden
  glEndQuery(GL_SAMPLES_PASSED);
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  rect(12, 12, 28, 28, -0.5f);  // fully hidden
  glEndQuery(GL_SAMPLES_PASSED);
  glBeginQuery(GL_SAMPLES_PASSED, q[2]);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  rect(30, 30, 46, 46, 0.0f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEndQuery(GL_SAMPLES_PASSED);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColor3f(0, 0, 1);
  rect(32, 0, 48, 8, 0.9f);
  glStencilFunc(GL_EQUAL, 0, 0xff);
  glBeginQuery(GL_SAMPLES_PASSED, q[3]);
  glColor3f(0, 1, 0);
  rect(32, 0, 48, 16, 0.8f);
  glEndQuery(GL_SAMPLES_PASSED);
  for (int i = 0; i < 4; ++i) {
    char k[16] = "samples_0";
    k[8] = char('0' + i);
    conf::record(k, result(q[i]));
  }
  GLuint avail = 0;
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT_AVAILABLE, &avail);
  conf::record("available", avail);
  conf::record("error", glGetError());
}

CONF_CASE(occlusion_query_state_errors, "occlusion-query state", 8, 8) {
  GLuint q[2];
  glGenQueries(2, q);
  conf::record("is_query_before_begin", glIsQuery(q[0]));
  GLint cur = -1;
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
  conf::record("current_none", cur);
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
  conf::record("current_active", cur == GLint(q[0]));
  conf::record("is_query_active", glIsQuery(q[0]));
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  conf::record("begin_while_active_error", glGetError());
  GLuint v = 0;
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &v);
  conf::record("result_of_active_error", glGetError());
  glEndQuery(GL_SAMPLES_PASSED);
  glEndQuery(GL_SAMPLES_PASSED);
  conf::record("end_inactive_error", glGetError());
  glBeginQuery(GL_SAMPLES_PASSED, 0);
  conf::record("begin_zero_error", glGetError());
  glBeginQuery(GL_TEXTURE_2D, q[1]);
  conf::record("bad_target_error", glGetError());
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &v);
  conf::record("empty_result", v);
  glDeleteQueries(2, q);
  conf::record("is_query_deleted", glIsQuery(q[0]));
  conf::record("final_error", glGetError());
}

namespace {
void recordResults(const GLuint* q, int n) {
  for (int i = 0; i < n; ++i) {
    char k[24];
    std::snprintf(k, sizeof k, "samples_%d", i);
    conf::record(k, result(q[i]));
  }
}
}  // namespace

// Queries around vertex arrays (glDrawArrays, glDrawElements), a display list, and a display
// list that holds the query itself (glBeginQuery / glEndQuery are compiled, §5.4); several queries
// one after another, read back out of order, and a query object reused (its new result replaces
// the old). QUERY_COUNTER_BITS as queried.
CONF_CASE(occlusion_query_arrays_lists, "occlusion-query arrays display-lists", 64, 64) {
  conf::pixelOrtho(64, 64);
  GLint bits = -1;
  glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &bits);
  conf::record("counter_bits", bits);
  glEnable(GL_DEPTH_TEST);
  static const GLfloat quad[] = {2, 2, 22, 2, 22, 17, 2, 17};
  static const GLfloat tris[] = {30, 2, 60, 2, 45, 30, 30, 40, 60, 40, 30, 62};
  static const GLushort idx[] = {0, 1, 2, 3, 4, 5};
  GLuint q[6];
  glGenQueries(6, q);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, quad);
  glColor3f(1, 0, 0);
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glDrawArrays(GL_QUADS, 0, 4);  // 20 x 15
  glEndQuery(GL_SAMPLES_PASSED);
  glVertexPointer(2, GL_FLOAT, 0, tris);
  glColor3f(0, 1, 0);
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, idx);
  glEndQuery(GL_SAMPLES_PASSED);
  glDisableClientState(GL_VERTEX_ARRAY);
  const GLuint list = glGenLists(2);
  glNewList(list, GL_COMPILE);
  glColor3f(0, 0, 1);
  rect(4, 24, 24, 44, 0.5f);
  glEndList();
  glNewList(list + 1, GL_COMPILE);
  glBeginQuery(GL_SAMPLES_PASSED, q[3]);
  glColor3f(1, 1, 0);
  rect(10, 30, 28, 60, 0.0f);  // partly behind the blue square
  glEndQuery(GL_SAMPLES_PASSED);
  glEndList();
  glBeginQuery(GL_SAMPLES_PASSED, q[2]);
  glCallList(list);
  glEndQuery(GL_SAMPLES_PASSED);
  GLint cur = -1;
  glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
  conf::record("current_after_compile", cur);
  glCallList(list + 1);
  glBeginQuery(GL_SAMPLES_PASSED, q[4]);  // 12 x 10, partly behind the green triangles
  glColor3f(1, 0, 1);
  rect(40, 44, 52, 54, 0.0f);
  glEndQuery(GL_SAMPLES_PASSED);
  // q[0] again: its new result replaces the first one.
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glColor3f(0, 1, 1);
  rect(12, 8, 32, 20, 0.9f);  // depth 0.05 in front of everything
  glEndQuery(GL_SAMPLES_PASSED);
  // An empty query: nothing drawn between begin and end.
  glBeginQuery(GL_SAMPLES_PASSED, q[5]);
  glEndQuery(GL_SAMPLES_PASSED);
  const int order[6] = {4, 2, 0, 5, 1, 3};
  for (int i = 0; i < 6; ++i) {
    char k[24];
    std::snprintf(k, sizeof k, "samples_%d", order[i]);
    conf::record(k, result(q[order[i]]));
  }
  GLint ires = -1;
  glGetQueryObjectiv(q[1], GL_QUERY_RESULT, &ires);
  conf::record("samples_1_signed", ires);
  conf::record("error", glGetError());
  glDeleteQueries(6, q);
}

// Lines, wide lines and points are counted; a draw scissored away, a culled one and one failing
// every depth test count 0; an alpha test rejecting a part and blending with depth writes off
// (both layers counted, since the second still passes LEQUAL on the untouched depth).
CONF_CASE(occlusion_query_lines_points_culled, "occlusion-query lines points cull", 64, 64) {
  conf::pixelOrtho(64, 64);
  GLuint q[9];
  glGenQueries(9, q);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glColor3f(1, 1, 1);
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glBegin(GL_LINES);
  glVertex2f(2.5f, 2.5f);
  glVertex2f(40.5f, 2.5f);  // 38 pixels
  glVertex2f(2.5f, 5.5f);
  glVertex2f(20.5f, 14.5f);
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  glLineWidth(3);
  glColor3f(1, 0.5f, 0);
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  glBegin(GL_LINE_STRIP);
  glVertex2f(44, 4);
  glVertex2f(60, 20);
  glVertex2f(44, 30);
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  glLineWidth(1);
  glPointSize(4);
  glColor3f(0, 1, 0);
  glBeginQuery(GL_SAMPLES_PASSED, q[2]);
  glBegin(GL_POINTS);
  glVertex2f(10, 24);
  glVertex2f(20, 24);
  glVertex2f(30.5f, 24.5f);
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  glPointSize(1);
  // Scissored away.
  glEnable(GL_SCISSOR_TEST);
  glScissor(60, 60, 4, 4);
  glBeginQuery(GL_SAMPLES_PASSED, q[3]);
  rect(2, 30, 30, 50, 0.0f);
  glEndQuery(GL_SAMPLES_PASSED);
  glDisable(GL_SCISSOR_TEST);
  // Culled: a clockwise quad with back faces culled.
  glEnable(GL_CULL_FACE);
  glBeginQuery(GL_SAMPLES_PASSED, q[4]);
  glBegin(GL_QUADS);
  glVertex2f(2, 30);
  glVertex2f(2, 50);
  glVertex2f(30, 50);
  glVertex2f(30, 30);
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  glDisable(GL_CULL_FACE);
  // Depth NEVER.
  glDepthFunc(GL_NEVER);
  glBeginQuery(GL_SAMPLES_PASSED, q[5]);
  rect(2, 30, 30, 50, 0.0f);
  glEndQuery(GL_SAMPLES_PASSED);
  glDepthFunc(GL_LEQUAL);
  // Alpha test: the left half of a smooth alpha ramp fails GREATER 0.5.
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  glBeginQuery(GL_SAMPLES_PASSED, q[6]);
  glBegin(GL_QUADS);
  glColor4f(0, 0, 1, 0.0f);
  glVertex2f(2, 52);
  glColor4f(0, 0, 1, 1.0f);
  glVertex2f(34, 52);
  glVertex2f(34, 62);
  glColor4f(0, 0, 1, 0.0f);
  glVertex2f(2, 62);
  glEnd();
  glEndQuery(GL_SAMPLES_PASSED);
  glDisable(GL_ALPHA_TEST);
  // Blending with depth writes off: two overlapping translucent quads, both fully counted.
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBeginQuery(GL_SAMPLES_PASSED, q[7]);
  glColor4f(1, 0, 0, 0.5f);
  rect(36, 34, 56, 54, 0.5f);
  glColor4f(0, 1, 0, 0.5f);
  rect(44, 40, 62, 62, 0.0f);  // behind the first in z, but the first wrote no depth
  glEndQuery(GL_SAMPLES_PASSED);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  // Colour writes off and depth writes on: a later draw behind it is hidden.
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  rect(4, 32, 28, 48, 0.8f);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glBeginQuery(GL_SAMPLES_PASSED, q[8]);
  glColor3f(1, 1, 0);
  rect(0, 28, 32, 50, 0.0f);  // a frame around the invisible occluder
  glEndQuery(GL_SAMPLES_PASSED);
  recordResults(q, 9);
  conf::record("error", glGetError());
  glDeleteQueries(9, q);
}

// glBitmap, glDrawPixels (zoomed, and with depth: only fragments passing the depth test count)
// and glCopyPixels generate fragments that a query counts; glClear generates none.
CONF_CASE(occlusion_query_pixels, "occlusion-query bitmap draw-pixels", 64, 64) {
  conf::pixelOrtho(64, 64);
  GLuint q[6];
  glGenQueries(6, q);
  glEnable(GL_DEPTH_TEST);
  glColor3f(1, 1, 0);
  rect(20, 20, 44, 44, 0.5f);  // an occluder at depth 0.25
  const GLubyte bits[16] = {0xF0, 0x0F, 0x81, 0x81, 0xFF, 0x00, 0xAA, 0x55,
                            0x3C, 0xC3, 0x18, 0x18, 0x7E, 0x7E, 0x01, 0x80};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of 2 bytes
  glColor3f(1, 0, 0);
  glRasterPos2f(4, 4);
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glBitmap(16, 8, 0, 0, 0, 0, bits);
  glEndQuery(GL_SAMPLES_PASSED);
  glColor3f(0, 1, 0);
  glRasterPos3f(16, 24, 0.0f);  // depth 0.5: half of the bitmap is behind the occluder
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  glBitmap(16, 8, 0, 0, 0, 0, bits);
  glEndQuery(GL_SAMPLES_PASSED);
  GLubyte img[6 * 5 * 4];
  for (int i = 0; i < 6 * 5; ++i) {
    img[4 * i + 0] = GLubyte(i * 8);
    img[4 * i + 1] = GLubyte(255 - i * 8);
    img[4 * i + 2] = GLubyte(128);
    img[4 * i + 3] = 255;
  }
  glRasterPos3f(4, 48, 0.0f);
  glPixelZoom(2, 2);
  glBeginQuery(GL_SAMPLES_PASSED, q[2]);
  glDrawPixels(6, 5, GL_RGBA, GL_UNSIGNED_BYTE, img);  // 12 x 10
  glEndQuery(GL_SAMPLES_PASSED);
  glRasterPos3f(36, 36, 0.0f);  // 12 x 10 at depth 0.5, partly behind the occluder
  glBeginQuery(GL_SAMPLES_PASSED, q[3]);
  glDrawPixels(6, 5, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glEndQuery(GL_SAMPLES_PASSED);
  glPixelZoom(1, 1);
  glRasterPos2f(50, 4);
  glBeginQuery(GL_SAMPLES_PASSED, q[4]);
  glCopyPixels(4, 4, 12, 8, GL_COLOR);
  glEndQuery(GL_SAMPLES_PASSED);
  glBeginQuery(GL_SAMPLES_PASSED, q[5]);
  glEnable(GL_SCISSOR_TEST);
  glScissor(56, 56, 8, 8);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glEndQuery(GL_SAMPLES_PASSED);
  recordResults(q, 6);
  conf::record("error", glGetError());
  glDeleteQueries(6, q);
}
