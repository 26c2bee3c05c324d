// conformance/cases/depth.cpp — the depth test: all eight functions, glDepthRange, glDepthMask,
// glClearDepth, and interpenetrating geometry.
//
// Under glOrtho(0, w, 0, h, -1, 1) a vertex at eye z lands at window depth (1 - z) / 2, so
// z = 0.5, 0, -0.5 give 0.25, 0.5, 0.75 exactly.
#include "CaseUtil.h"

namespace {

using conf::eyeZ;
using conf::pixelOrtho;


void quad(float x0, float y0, float x1, float y1, float z) {
  glVertex3f(x0, y0, z); glVertex3f(x1, y0, z); glVertex3f(x1, y1, z); glVertex3f(x0, y1, z);
}

void smoothQuad(float x0, float y0, float x1, float y1, float z0, float z1) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex3f(x0, y0, z0);
  glColor3f(0, 1, 0); glVertex3f(x1, y0, z1);
  glColor3f(0, 0, 1); glVertex3f(x1, y1, z1);
  glColor3f(1, 0, 0); glVertex3f(x0, y0, z0);
  glColor3f(0, 0, 1); glVertex3f(x1, y1, z1);
  glColor3f(1, 1, 0); glVertex3f(x0, y1, z0);
  glEnd();
}

const GLenum kFuncs[8] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                          GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};

}  // namespace

// Each of the eight depth functions in its own band, testing a depth-0.5 quad against stored
// depths 0.25 / 0.5 / 0.75 (exactly representable, so EQUAL and NOTEQUAL are exact).
CONF_CASE(depth_funcs_constant, "depth", 96, 64) {
  pixelOrtho(96, 64);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  const float stored[3] = {0.25f, 0.5f, 0.75f};
  glBegin(GL_QUADS);
  for (int k = 0; k < 3; ++k) {
    glColor3f(0.2f + 0.2f * k, 0.2f, 0.2f);
    quad(32.0f * k, 0, 32.0f * (k + 1), 64, eyeZ(stored[k]));
  }
  glEnd();
  for (int f = 0; f < 8; ++f) {
    glDepthFunc(kFuncs[f]);
    smoothQuad(2, 8.0f * f + 1, 94, 8.0f * f + 7, 0.0f, 0.0f);
  }
}

// The eight functions against a sloped stored surface, with a test quad sloped the other way:
// the passing region flips at the interpenetration line.
CONF_CASE(depth_funcs_sloped, "depth", 96, 64) {
  pixelOrtho(96, 64);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glBegin(GL_QUADS);
  glColor3f(0.2f, 0.2f, 0.2f);
  glVertex3f(0, 0, 0.9f); glVertex3f(96, 0, -0.9f); glVertex3f(96, 64, -0.9f);
  glVertex3f(0, 64, 0.9f);
  glEnd();
  for (int f = 0; f < 8; ++f) {
    glDepthFunc(kFuncs[f]);
    smoothQuad(2, 8.0f * f + 1, 94, 8.0f * f + 7, -0.7f, 0.6f);
  }
}

// glDepthRange: a compressed range, a reversed range (1, 0) where GL_LESS keeps the farther
// surface, and a degenerate range (0.5, 0.5) where later equal fragments fail GL_LESS.
CONF_CASE(depth_range_variants, "depth", 96, 48) {
  pixelOrtho(96, 48);
  glEnable(GL_DEPTH_TEST);
  const double ranges[3][2] = {{0.25, 0.75}, {1.0, 0.0}, {0.5, 0.5}};
  for (int r = 0; r < 3; ++r) {
    glDepthRange(ranges[r][0], ranges[r][1]);
    const float x = 32.0f * r;
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0);  quad(x + 2, 2, x + 22, 30, 0.5f);     // near (eye z 0.5)
    glColor3f(0, 1, 0);  quad(x + 10, 10, x + 30, 46, -0.5f);  // far
    glColor3f(0, 0, 1);  quad(x + 6, 20, x + 26, 26, 0.0f);    // middle
    glEnd();
  }
  glDepthRange(0, 1);
  // Read back stored depths (exact values: the range maps 0.5 -> 0.375 and so on).
  GLuint ui = 0;
  GLfloat f = 0;
  glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &f);
  conf::record("depth_float_compressed_near", f);
  glReadPixels(37, 5, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &f);
  conf::record("depth_float_reversed_near", f);
  glReadPixels(69, 5, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &f);
  conf::record("depth_float_degenerate", f);
  glReadPixels(95, 47, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &f);
  conf::record("depth_float_untouched", f);
  glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &ui);
  conf::record("depth_uint_compressed_near", ui);
  glReadPixels(95, 47, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &ui);
  conf::record("depth_uint_untouched", ui);
}

// glDepthMask(GL_FALSE): a near surface drawn without writing depth is overdrawn by a farther
// one; re-enabled writes then block it again.
CONF_CASE(depth_mask_off, "depth", 64, 64) {
  pixelOrtho(64, 64);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  smoothQuad(4, 4, 40, 40, 0.6f, 0.6f);  // near, depth not written
  GLboolean m = GL_TRUE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &m);
  conf::record("writemask_after_false", m);
  glColor3f(0.8f, 0.8f, 0.8f);
  glBegin(GL_QUADS);
  quad(20, 20, 60, 60, -0.6f);            // far, still passes over the near one
  glEnd();
  glDepthMask(GL_TRUE);
  smoothQuad(8, 30, 56, 52, 0.2f, 0.2f);  // writes depth
  glColor3f(0.0f, 0.3f, 0.9f);
  glBegin(GL_QUADS);
  quad(2, 36, 62, 46, -0.2f);             // farther: hidden where the last quad is
  glEnd();
}

// glClearDepth values: depth cleared to 0.5, then quads at 0.25, 0.5 and 0.75 with GL_LESS and
// GL_LEQUAL; only what is nearer (or equal, with LEQUAL) than the cleared depth shows.
CONF_CASE(depth_clear_value_half, "depth clear", 64, 64) {
  pixelOrtho(64, 64);
  glClearDepth(0.5);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  const float d[3] = {0.25f, 0.5f, 0.75f};
  for (int k = 0; k < 3; ++k) {
    glDepthFunc(GL_LESS);
    smoothQuad(2 + 21.0f * k, 2, 20 + 21.0f * k, 30, eyeZ(d[k]), eyeZ(d[k]));
    glDepthFunc(GL_LEQUAL);
    smoothQuad(2 + 21.0f * k, 34, 20 + 21.0f * k, 62, eyeZ(d[k]), eyeZ(d[k]));
  }
}

// Two large smooth triangles piercing each other under a perspective camera, plus a third
// crossing both: the visible surface changes along the intersection lines.
CONF_CASE(depth_interpenetrating_perspective, "depth", 128, 96) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 128.0 / 96.0, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.5, 1.0, 5.0, 0, 0, 0, 0, 1, 0);
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex3f(-2.0f, -1.5f, -1.0f);
  glColor3f(1, 1, 0); glVertex3f(2.0f, -1.0f, 1.0f);
  glColor3f(1, 0, 1); glVertex3f(0.0f, 1.8f, 0.0f);
  glColor3f(0, 1, 0); glVertex3f(-2.0f, -1.0f, 1.2f);
  glColor3f(0, 1, 1); glVertex3f(2.2f, -1.4f, -1.2f);
  glColor3f(0, 0, 1); glVertex3f(0.3f, 1.5f, 0.2f);
  glColor3f(1, 1, 1); glVertex3f(-2.5f, 0.2f, -0.3f);
  glColor3f(0.5f, 0.5f, 0.5f); glVertex3f(2.5f, 0.0f, 0.4f);
  glColor3f(0, 0, 0); glVertex3f(0.0f, -0.3f, 2.0f);
  glEnd();
}

// With GL_DEPTH_TEST disabled nothing writes depth (even with the mask on): a later depth-tested
// far quad draws over everything drawn before.
CONF_CASE(depth_disabled_no_write, "depth", 64, 48) {
  pixelOrtho(64, 48);
  smoothQuad(4, 4, 44, 44, 0.8f, 0.8f);  // near, depth test off
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.9f, 0.9f, 0.9f);
  glBegin(GL_QUADS);
  quad(24, 10, 60, 30, -0.8f);  // far, passes against the cleared 1.0
  glEnd();
  glColor3f(0.1f, 0.5f, 0.1f);
  glBegin(GL_QUADS);
  quad(30, 2, 50, 46, -0.9f);   // farther still: hidden under the previous quad only
  glEnd();
}

// Redrawing the same sloped perspective triangles with GL_EQUAL (same vertices, same order)
// passes everywhere they were drawn.
CONF_CASE(depth_equal_redraw, "depth", 80, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -0.8, 0.8, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -3);
  glRotatef(40, 1, 0.5f, 0);
  glEnable(GL_DEPTH_TEST);
  auto draw = [](bool second) {
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 8; ++i) {
      const float x = -1.5f + 3.0f * (i / 2) / 3.0f, y = (i & 1) ? 1.2f : -1.2f;
      if (second) glColor3f(0.1f, 0.3f + 0.1f * i, 0.9f);
      else glColor3f(1.0f, 0.1f * i, 0.0f);
      glVertex3f(x, y, 0.3f * (i & 3));
    }
    glEnd();
  };
  draw(false);
  glDepthFunc(GL_EQUAL);
  draw(true);
}

// The same sloped perspective triangle redrawn with GL_EQUAL but its vertices rotated (v1, v2,
// v0): the reference's depth plane then differs in the last bits, so only part of it passes —
// this pins down exactly how depth is interpolated and rounded.
CONF_CASE(depth_equal_rotated_order, "depth", 80, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -0.8, 0.8, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -3);
  glRotatef(40, 1, 0.5f, 0);
  glEnable(GL_DEPTH_TEST);
  const float v[3][3] = {{-1.5f, -1.2f, 0.0f}, {1.5f, -1.0f, 0.9f}, {0.2f, 1.3f, -0.4f}};
  glColor3f(1, 0, 0);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 3; ++i) glVertex3fv(v[i]);
  glEnd();
  glDepthFunc(GL_EQUAL);
  glColor3f(0, 1, 0);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 3; ++i) glVertex3fv(v[(i + 1) % 3]);
  glEnd();
}

// A wall facing the eye at distance 100 and a second wall crossing it at a very shallow angle,
// under a wide near/far ratio (0.05 .. 500): near their crossing line the two depths are within
// a unit of the 24-bit buffer, so which wall wins each pixel there depends on exactly how depth
// is interpolated and rounded (a z-fighting band).
CONF_CASE(depth_zfight_far, "depth", 96, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, 1.5, 0.05, 500.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0);
  glVertex3f(-60, -40, -100); glVertex3f(60, -40, -100);
  glVertex3f(60, 40, -100); glVertex3f(-60, 40, -100);
  auto z = [](float x, float y) { return -100.0f + 0.002f * x + 0.0005f * y; };
  glColor3f(0, 1, 0);
  glVertex3f(-60, -40, z(-60, -40)); glVertex3f(60, -40, z(60, -40));
  glVertex3f(60, 40, z(60, 40)); glVertex3f(-60, 40, z(-60, 40));
  glEnd();
}
