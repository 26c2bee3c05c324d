// conformance/cases/polygon_stipple.cpp — polygon stipple (GL 1.5 §3.5.2): a filled polygon's
// fragment at window (x, y) survives only where bit (x mod 32, y mod 32) of the 32x32 pattern is
// set, rows from the bottom. The pattern is unpacked like a bitmap (§3.6.1 unpack modes,
// LSB_FIRST); it applies to filled polygons only — not to LINE/POINT polygon modes, lines,
// points, bitmaps or pixel rectangles — and removes fragments before every per-fragment test
// (depth and stencil stay untouched, occlusion queries don't count them).
#define GL_GLEXT_PROTOTYPES 1  // glBeginQuery (GL 1.5) in both builds
#include <cmath>

#include "CaseUtil.h"

namespace {

// A pattern with no symmetry that would hide a flipped row or column order: row r has bits
// from a hash of (r, c), and row 0 and column 0 are marked distinctly.
void makePattern(GLubyte (&p)[128], unsigned seed) {
  for (int r = 0; r < 32; ++r)
    for (int b = 0; b < 4; ++b) {
      unsigned v = (unsigned(r) * 2654435761u) ^ (unsigned(b) * 40503u) ^ seed;
      v ^= v >> 13;
      v *= 0x5bd1e995u;
      v ^= v >> 15;
      p[r * 4 + b] = GLubyte(v);
    }
  p[0] = 0xF0;  // row 0: first four columns set
  p[1] = p[2] = p[3] = 0x00;
}

void smoothTriangle(float w, float h) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(-3.0f, -2.0f);
  glColor3f(0, 1, 0);
  glVertex2f(w + 6.0f, 1.5f);
  glColor3f(0, 0, 1);
  glVertex2f(w * 0.4f, h + 9.0f);
  glEnd();
}

using conf::rect;

}  // namespace

// A smooth triangle over a 70x45 viewport (neither side a multiple of 32, so a pattern row
// anchored at the top instead of the bottom would show), then the pattern read back.
CONF_CASE(polygon_stipple_basic, "stipple", 70, 45) {
  conf::pixelOrtho(70, 45);
  GLubyte pat[128];
  makePattern(pat, 0x1234u);
  glPolygonStipple(pat);
  glEnable(GL_POLYGON_STIPPLE);
  glShadeModel(GL_SMOOTH);
  smoothTriangle(70, 45);
  GLubyte back[128] = {};
  glGetPolygonStipple(back);
  int same = 0;
  for (int i = 0; i < 128; ++i) same += back[i] == pat[i];
  conf::record("readback_same_bytes", same);
  conf::record("enabled", glIsEnabled(GL_POLYGON_STIPPLE));
  conf::record("error", glGetError());
}

// The unpack modes (§3.6.1): LSB_FIRST, ROW_LENGTH, SKIP_ROWS and SKIP_PIXELS, ALIGNMENT apply
// to glPolygonStipple, and the pack modes to glGetPolygonStipple; the pattern is compiled into
// a display list as unpacked at compile time. A perspective textured quad under MODULATE and a
// viewport offset: the bits follow window coordinates, not the viewport.
CONF_CASE(polygon_stipple_unpack_list_textured, "stipple tex-env", 64, 64) {
  GLubyte raw[8 * 40] = {};
  for (int i = 0; i < int(sizeof raw); ++i) raw[i] = GLubyte((i * 37 + (i >> 3) * 11) ^ 0x5A);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 48);  // 6 bytes a row
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 8);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPolygonStipple(raw);
  glEndList();
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glCallList(list);

  GLubyte tex[16 * 16 * 4];
  for (int i = 0; i < 16 * 16 * 4; ++i) tex[i] = conf::hashedTexelByte(i / 4 % 16, i / 64, 0, i % 4, 7u);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glViewport(5, 3, 57, 59);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_POLYGON_STIPPLE);
  glBegin(GL_QUADS);
  glColor3f(1.0f, 0.8f, 0.6f);
  glTexCoord2f(0, 0);
  glVertex3f(-1.5f, -1.0f, -1.2f);
  glTexCoord2f(2, 0);
  glVertex3f(1.5f, -1.0f, -1.2f);
  glTexCoord2f(2, 2);
  glVertex3f(1.2f, 1.0f, -3.0f);
  glTexCoord2f(0, 2);
  glVertex3f(-1.2f, 1.0f, -3.0f);
  glEnd();
  // Read back with the pack modes: LSB_FIRST and a 5-byte row length.
  glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
  glPixelStorei(GL_PACK_ROW_LENGTH, 40);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  GLubyte back[5 * 32] = {};
  glGetPolygonStipple(back);
  unsigned sum = 0;
  for (int i = 0; i < 5 * 32; ++i) sum = sum * 31u + back[i];
  conf::record("packed_hash", double(sum % 1000003u));
  conf::record("error", glGetError());
}

// Stipple comes before the depth and stencil tests: a stippled quad writes depth and stencil
// only where its bits are set, so a second, unstippled quad behind it shows through the holes
// (depth) and a third pass keyed on the stencil paints exactly the stippled pixels. An
// occlusion query counts only the surviving fragments.
CONF_CASE(polygon_stipple_depth_stencil_query, "stipple stencil occlusion-query", 64, 48) {
  conf::pixelOrtho(64, 48);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  GLubyte pat[128];
  for (int r = 0; r < 32; ++r)
    for (int b = 0; b < 4; ++b) pat[r * 4 + b] = GLubyte((r % 3 == 0) ? 0xFF : (0xAA >> (r & 1)) ^ (b * 0x11));
  glPolygonStipple(pat);
  glEnable(GL_POLYGON_STIPPLE);
  GLuint q[2];
  glGenQueries(2, q);
  glBeginQuery(GL_SAMPLES_PASSED, q[0]);
  glColor3f(1, 0.5f, 0);
  rect(4, 4, 44, 40, 0.5f);  // near
  glEndQuery(GL_SAMPLES_PASSED);
  glDisable(GL_POLYGON_STIPPLE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glBeginQuery(GL_SAMPLES_PASSED, q[1]);
  glColor3f(0, 0.4f, 1);
  rect(20, 10, 60, 46, -0.2f);  // far: visible through the holes only
  glEndQuery(GL_SAMPLES_PASSED);
  glDisable(GL_DEPTH_TEST);
  glStencilFunc(GL_EQUAL, 1, 0xff);
  glColor3f(1, 1, 1);
  rect(0, 0, 30, 24);  // paints the stippled pixels of the first quad within it
  GLuint n0 = 0, n1 = 0;
  glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &n0);
  glGetQueryObjectuiv(q[1], GL_QUERY_RESULT, &n1);
  conf::record("samples_stippled", n0);
  conf::record("samples_behind", n1);
  conf::record("error", glGetError());
}

// What the stipple does not apply to (§3.5.2 "polygon rasterization" only): LINE and POINT
// polygon modes, lines, points, glBitmap and glDrawPixels all draw whole while it is enabled;
// and a mixed glPolygonMode (front FILL, back LINE) stipples only the filled faces. An
// all-zero pattern makes the difference plain.
CONF_CASE(polygon_stipple_not_lines_points_pixels, "stipple polygon-mode", 80, 48) {
  conf::pixelOrtho(80, 48);
  GLubyte zero[128] = {};
  for (int i = 0; i < 128; i += 8) zero[i] = 0x81;  // a few bits so filled faces show a trace
  glPolygonStipple(zero);
  glEnable(GL_POLYGON_STIPPLE);
  glPolygonMode(GL_FRONT, GL_FILL);
  glPolygonMode(GL_BACK, GL_LINE);
  glColor3f(1, 0, 0);
  rect(2, 2, 22, 22);  // front (CCW): filled and stippled
  glColor3f(0, 1, 0);
  glBegin(GL_QUADS);  // back (CW): edges drawn whole
  glVertex2f(26.5f, 2.5f);
  glVertex2f(26.5f, 21.5f);
  glVertex2f(45.5f, 21.5f);
  glVertex2f(45.5f, 2.5f);
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glPointSize(3);
  glColor3f(0, 0, 1);
  rect(52.5f, 4.5f, 74.5f, 20.5f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPointSize(1);
  glColor3f(1, 1, 0);
  glBegin(GL_LINES);
  glVertex2f(2, 27.5f);
  glVertex2f(78, 30.5f);
  glEnd();
  glBegin(GL_POINTS);
  for (int i = 0; i < 10; ++i) glVertex2f(4.5f + 7 * i, 34.5f);
  glEnd();
  const GLubyte bits[4 * 8] = {0xFF, 0x0F, 0xF0, 0x3C, 0xFF, 0x0F, 0xF0, 0x3C, 0x81, 0x42, 0x24, 0x18,
                               0x18, 0x24, 0x42, 0x81, 0xAA, 0x55, 0xAA, 0x55, 0xFF, 0xFF, 0x00, 0x00,
                               0x0F, 0xF0, 0x0F, 0xF0, 0x3C, 0x3C, 0xC3, 0xC3};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glColor3f(1, 0, 1);
  glRasterPos2i(4, 38);
  glBitmap(32, 8, 0, 0, 0, 0, bits);
  GLubyte px[12 * 6 * 4];
  for (int i = 0; i < 12 * 6 * 4; ++i) px[i] = GLubyte(i * 7);
  glRasterPos2i(50, 38);
  glDrawPixels(12, 6, GL_RGBA, GL_UNSIGNED_BYTE, px);
  conf::record("error", glGetError());
}

// The stipple moves with the window, not with the primitive: the same quad drawn at four
// offsets under a blend keeps the pattern fixed in window space; and glPushAttrib of
// POLYGON_STIPPLE_BIT and ENABLE_BIT restores the pattern and the enable.
CONF_CASE(polygon_stipple_push_pop_blend, "stipple push-pop blend", 72, 72) {
  conf::pixelOrtho(72, 72);
  GLubyte a[128], b[128];
  makePattern(a, 0xBEEFu);
  makePattern(b, 0x0F0Fu);
  glPolygonStipple(a);
  glEnable(GL_POLYGON_STIPPLE);
  glPushAttrib(GL_POLYGON_STIPPLE_BIT | GL_ENABLE_BIT);
  glPolygonStipple(b);
  glDisable(GL_POLYGON_STIPPLE);
  glColor3f(0.2f, 0.2f, 0.2f);
  rect(0, 0, 72, 8);  // unstippled strip
  glPopAttrib();
  conf::record("enabled_after_pop", glIsEnabled(GL_POLYGON_STIPPLE));
  GLubyte back[128];
  glGetPolygonStipple(back);
  int same = 0;
  for (int i = 0; i < 128; ++i) same += back[i] == a[i];
  conf::record("pattern_restored_bytes", same);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE);
  for (int k = 0; k < 4; ++k) {
    glColor4f(k == 0 || k == 3 ? 0.9f : 0.1f, k == 1 || k == 3 ? 0.9f : 0.1f, k == 2 ? 0.9f : 0.1f, 0.6f);
    rect(4.0f + 13.0f * float(k), 12.0f + 9.0f * float(k), 40.0f + 13.0f * float(k), 40.0f + 9.0f * float(k));
  }
  conf::record("error", glGetError());
}
