// conformance/cases/stencil_ops.cpp — the stencil test (GL 1.5 §4.1.5): every operation
// (KEEP, ZERO, REPLACE, INCR, DECR, INVERT, INCR_WRAP, DECR_WRAP) on fail / zfail / zpass,
// every function, value and write masks, and multi-pass effects: a decal on a surface (the
// classic stencil decal), capping a clipped solid (INVERT parity), and stencil-shaped
// outlines. Stencil values are made visible by drawing full-screen quads with EQUAL tests.
#define GL_GLEXT_PROTOTYPES 1  // GL 1.4 entry points (glext.h) in both builds
#include "CaseUtil.h"

namespace {

using conf::rect;

// Shows stencil values 0..n-1 as colours: one EQUAL pass per value.
void showStencil(int w, int h, int n) {
  glDisable(GL_DEPTH_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glStencilMask(0xff);
  for (int v = 0; v < n; ++v) {
    glStencilFunc(GL_EQUAL, v, 0xff);
    glColor3f(float(v % 3) * 0.45f, float((v / 3) % 3) * 0.45f, float(v % 5) * 0.24f);
    rect(0, 0, float(w), float(h));
  }
}

}  // namespace

// Overlapping quads with INCR: the count of overlaps, shown as colours.
CONF_CASE(stencil_incr_overlap_count, "stencil", 64, 64) {
  conf::pixelOrtho(64, 64);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  rect(4, 4, 40, 40);
  rect(20, 10, 60, 50);
  rect(10, 24, 50, 60);
  glBegin(GL_TRIANGLES);
  glVertex2f(0, 0);
  glVertex2f(64, 30);
  glVertex2f(30, 64);
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  showStencil(64, 64, 6);
}

// Each operation applied as the zpass op of one column strip over a stencil of 1 (clear 1):
// KEEP, ZERO, REPLACE(7), INCR, DECR, INVERT, INCR_WRAP, DECR_WRAP, each drawn twice; then
// the values 0..255 are told apart in a colour ramp of EQUAL passes.
CONF_CASE(stencil_each_op_zpass, "stencil", 64, 16) {
  conf::pixelOrtho(64, 16);
  glClearStencil(1);
  glClear(GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  const GLenum ops[8] = {GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP};
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  for (int k = 0; k < 8; ++k) {
    glStencilFunc(GL_ALWAYS, 7, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, ops[k]);
    for (int rep = 0; rep < 2; ++rep) rect(float(k * 8), 0, float(k * 8 + 8), 16);
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  const int values[] = {0, 1, 3, 7, 254, 255, 249};
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  for (int i = 0; i < 7; ++i) {
    glStencilFunc(GL_EQUAL, values[i], 0xff);
    glColor3f(float(i) / 6.0f, 1.0f - float(i) / 6.0f, float(i & 1));
    rect(0, 0, 64, 16);
  }
}

// The wrap operations at the ends of the range: DECR_WRAP from 0 gives 255, INCR_WRAP from 255
// gives 0; the saturating INCR/DECR stay.
CONF_CASE(stencil_wrap_ends, "stencil", 32, 16) {
  conf::pixelOrtho(32, 16);
  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_DECR_WRAP);
  rect(0, 0, 16, 16);  // 0 -> 255
  glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
  rect(16, 0, 32, 16);  // 0 stays 0
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR_WRAP);
  rect(0, 0, 8, 16);  // 255 -> 0
  glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
  rect(8, 0, 16, 8);  // 255 stays 255
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glStencilFunc(GL_EQUAL, 255, 0xff);
  glColor3f(1, 0, 0);
  rect(0, 0, 32, 16);
  glStencilFunc(GL_EQUAL, 0, 0xff);
  glColor3f(0, 1, 0);
  rect(0, 0, 32, 16);
}

// fail / zfail / zpass separately: a depth-tested quad over a half-near, half-far base, with a
// stencil function that fails on one band.
CONF_CASE(stencil_fail_zfail_zpass, "stencil depth", 64, 64) {
  conf::pixelOrtho(64, 64);
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.3f, 0.3f, 0.3f);
  rect(0, 0, 32, 64, 0.8f);   // near base (left)
  rect(32, 0, 64, 64, -0.8f);  // far base (right)
  glEnable(GL_STENCIL_TEST);
  glClearStencil(0);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 2, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  rect(0, 40, 64, 64, 0.95f);  // top band = 2
  glStencilFunc(GL_NOTEQUAL, 2, 0xff);  // fails on the top band
  glStencilOp(GL_INVERT, GL_INCR, GL_REPLACE);
  glDepthMask(GL_FALSE);
  rect(8, 8, 56, 56, 0.0f);  // zfail on the left, zpass (REPLACE 2) on the right, fail (INVERT) on top
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  const int values[] = {1, 2, 253};
  const float cols[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  glDisable(GL_DEPTH_TEST);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  for (int i = 0; i < 3; ++i) {
    glStencilFunc(GL_EQUAL, values[i], 0xff);
    glColor3fv(cols[i]);
    rect(0, 0, 64, 64);
  }
}

// Every comparison function against a stencil ramp (columns hold 0..7), reference 4.
CONF_CASE(stencil_each_func, "stencil", 64, 64) {
  conf::pixelOrtho(64, 64);
  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  for (int v = 0; v < 8; ++v) {
    glStencilFunc(GL_ALWAYS, v, 0xff);
    rect(float(v * 8), 0, float(v * 8 + 8), 64);
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  const GLenum funcs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};
  for (int f = 0; f < 8; ++f) {
    glStencilFunc(funcs[f], 4, 0xff);
    glColor3f(float(f & 1), float((f >> 1) & 1), float((f >> 2) & 1) * 0.8f + 0.2f);
    rect(0, float(f * 8), 64, float(f * 8 + 8));
  }
}

// Value mask and write mask: REPLACE 0xF5 through write mask 0x3C, then tests through a
// value mask of 0x0C.
CONF_CASE(stencil_value_and_write_masks, "stencil", 48, 48) {
  conf::pixelOrtho(48, 48);
  glClearStencil(0x81);
  glClear(GL_STENCIL_BUFFER_BIT);
  glEnable(GL_STENCIL_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glStencilFunc(GL_ALWAYS, 0xF5, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glStencilMask(0x3C);
  rect(0, 0, 24, 48);  // left: (0x81 & ~0x3C) | (0xF5 & 0x3C) = 0xB5
  glStencilMask(0xff);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glStencilFunc(GL_EQUAL, 0xB5, 0xff);
  glColor3f(1, 0, 0);
  rect(0, 0, 48, 24);
  glStencilFunc(GL_EQUAL, 0x04, 0x0C);  // 0xB5 & 0x0C = 0x04; 0x81 & 0x0C = 0
  glColor3f(0, 1, 0);
  rect(0, 24, 48, 48);
  glStencilFunc(GL_EQUAL, 0x300, 0xff);  // reference clamped to 255: no match with 0x81
  glColor3f(0, 0, 1);
  rect(20, 20, 28, 28);
}

// The stencil decal: a ground quad writes 1 where it is visible; a decal coplanar with it is
// drawn with depth testing off where the stencil is 1; an occluder in front writes 0.
CONF_CASE(stencil_decal_multipass, "stencil depth", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -3);
  glRotatef(-55, 1, 0, 0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 1, 0xff);
  glStencilOp(GL_KEEP, GL_ZERO, GL_REPLACE);
  glColor3f(0.3f, 0.6f, 0.3f);
  rect(-1.5f, -1.5f, 1.5f, 1.5f);  // ground: stencil 1 where visible
  glStencilFunc(GL_ALWAYS, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  glColor3f(0.5f, 0.4f, 0.3f);
  rect(-0.3f, -0.3f, 0.3f, 0.3f, 0.6f);  // an occluder above the ground: stencil 0, depth
  glDisable(GL_DEPTH_TEST);
  glStencilFunc(GL_EQUAL, 1, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glBegin(GL_TRIANGLES);  // the decal, coplanar with the ground
  glColor3f(1, 1, 0);
  glVertex3f(-1, -1, 0);
  glColor3f(1, 0, 0);
  glVertex3f(1, -0.6f, 0);
  glColor3f(1, 0.5f, 0);
  glVertex3f(0, 1.2f, 0);
  glEnd();
}

// Capping: a box cut by a clip plane; back and front faces INVERT the stencil, so pixels where
// the cut is open have odd parity and get the cap colour.
CONF_CASE(stencil_capping_clip_plane, "stencil", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -4);
  glRotatef(30, 1, 0, 0);
  glRotatef(40, 0, 1, 0);
  const double plane[4] = {-0.4, -0.3, -1, 0.2};
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  glStencilMask(1);
  auto box = [] {
    const float s = 0.8f;
    const float v[8][3] = {{-s, -s, -s}, {s, -s, -s}, {s, s, -s}, {-s, s, -s},
                           {-s, -s, s},  {s, -s, s},  {s, s, s},  {-s, s, s}};
    const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    for (int i = 0; i < 6; ++i) {
      glColor3f(0.2f + 0.13f * float(i), 0.5f, 0.9f - 0.12f * float(i));
      glBegin(GL_QUADS);
      for (int k = 0; k < 4; ++k) glVertex3fv(v[f[i][k]]);
      glEnd();
    }
  };
  glDisable(GL_DEPTH_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  box();  // parity of the faces covering each pixel
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  glStencilFunc(GL_ALWAYS, 0, 0xff);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  glStencilMask(0);
  box();  // the clipped box itself
  glDisable(GL_CLIP_PLANE0);
  glDisable(GL_DEPTH_TEST);
  glStencilFunc(GL_EQUAL, 1, 1);
  glLoadIdentity();
  glColor3f(1, 0.2f, 0.2f);
  rect(-2, -2, 2, 2, -1.5f);  // the cap where parity is odd
}

// Stencil state: defaults, set values, ref clamping in the query, bad enums, glClearStencil.
CONF_CASE(stencil_state_queries, "stencil state", 8, 8) {
  GLint i = 0;
  glGetIntegerv(GL_STENCIL_FUNC, &i);
  conf::record("func_default", i);
  glGetIntegerv(GL_STENCIL_VALUE_MASK, &i);
  conf::record("value_mask_default", i);
  glGetIntegerv(GL_STENCIL_WRITEMASK, &i);
  conf::record("write_mask_default", i);
  glGetIntegerv(GL_STENCIL_FAIL, &i);
  conf::record("fail_default", i);
  glGetIntegerv(GL_STENCIL_BITS, &i);
  conf::record("bits", i);
  glStencilFunc(GL_LEQUAL, 300, 0x1F3);
  glGetIntegerv(GL_STENCIL_REF, &i);
  conf::record("ref_clamped", i);
  glGetIntegerv(GL_STENCIL_VALUE_MASK, &i);
  conf::record("value_mask", i);
  glStencilFunc(GL_LEQUAL, -4, 0x1F3);
  glGetIntegerv(GL_STENCIL_REF, &i);
  conf::record("ref_negative", i);
  glStencilOp(GL_INCR_WRAP, GL_DECR_WRAP, GL_INVERT);
  glGetIntegerv(GL_STENCIL_FAIL, &i);
  conf::record("fail", i);
  glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &i);
  conf::record("zfail", i);
  glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &i);
  conf::record("zpass", i);
  glStencilOp(GL_KEEP, GL_ADD, GL_KEEP);
  conf::record("bad_op_error", glGetError());
  glStencilFunc(GL_INVERT, 0, 0);
  conf::record("bad_func_error", glGetError());
  glStencilMask(0x0F);
  glGetIntegerv(GL_STENCIL_WRITEMASK, &i);
  conf::record("write_mask", i);
  glEnable(GL_STENCIL_TEST);
  conf::record("enabled", glIsEnabled(GL_STENCIL_TEST));
  glBegin(GL_TRIANGLES);
  glStencilMask(1);
  glEnd();
  conf::record("inside_begin_error", glGetError());
}
