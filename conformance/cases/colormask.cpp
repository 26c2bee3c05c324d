// conformance/cases/colormask.cpp — glColorMask per channel, on drawing and on glClear.
//
// The buffer is RGBA, so masked alpha writes are visible in the recorded buffer (the sentinel's
// alpha is 127) even though a PNG viewer hides them.
#include "CaseUtil.h"

#include <cstdio>

namespace {

using conf::pixelOrtho;

// A smooth background over [x0, x1] x [y0, y1] with varying alpha.
void background(float x0, float y0, float x1, float y1, float z = 0) {
  glBegin(GL_TRIANGLES);
  glColor4f(1, 0, 0, 0.2f); glVertex3f(x0, y0, z);
  glColor4f(0, 1, 0, 0.5f); glVertex3f(x1, y0, z);
  glColor4f(0, 0, 1, 0.8f); glVertex3f(x1, y1, z);
  glColor4f(1, 0, 0, 0.2f); glVertex3f(x0, y0, z);
  glColor4f(0, 0, 1, 0.8f); glVertex3f(x1, y1, z);
  glColor4f(1, 1, 1, 1.0f); glVertex3f(x0, y1, z);
  glEnd();
}

void recordMask(const char* prefix) {
  GLboolean m[4] = {9, 9, 9, 9};
  glGetBooleanv(GL_COLOR_WRITEMASK, m);
  static const char* const kCh[4] = {"r", "g", "b", "a"};
  for (int i = 0; i < 4; ++i) {
    char key[64];
    std::snprintf(key, sizeof key, "%s_%s", prefix, kCh[i]);
    conf::record(key, m[i]);
  }
}

}  // namespace

// Single-channel and two-channel masks while drawing smooth quads over a smooth background:
// masked channels keep the background's value.
CONF_CASE(colormask_draw_channels, "colormask", 96, 64) {
  pixelOrtho(96, 64);
  background(0, 0, 96, 64);
  const GLboolean masks[6][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0},
                                 {0, 0, 0, 1}, {1, 1, 0, 0}, {0, 1, 1, 1}};
  for (int i = 0; i < 6; ++i) {
    glColorMask(masks[i][0], masks[i][1], masks[i][2], masks[i][3]);
    const float x = 4.0f + (i % 3) * 31.0f, y = 4.0f + (i / 3) * 31.0f;
    glBegin(GL_TRIANGLES);
    glColor4f(0.9f, 0.8f, 0.7f, 0.1f); glVertex2f(x, y);
    glColor4f(0.2f, 0.9f, 0.4f, 0.9f); glVertex2f(x + 26, y);
    glColor4f(0.6f, 0.1f, 0.95f, 0.5f); glVertex2f(x + 13, y + 26);
    glEnd();
  }
  recordMask("last");
}

// Masked clears: each glClear changes only the unmasked channels, over both drawn pixels and
// the sentinel.
CONF_CASE(colormask_clear, "colormask clear", 64, 48) {
  pixelOrtho(64, 48);
  background(0, 0, 32, 48);
  glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_FALSE);
  glClearColor(0.75f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_TRUE);
  glClearColor(1.0f, 1.0f, 0.25f, 0.5f);
  glClear(GL_COLOR_BUFFER_BIT);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  // Draw after restoring the mask: full writes again.
  glColor4f(0.1f, 0.2f, 0.3f, 0.4f);
  glRectf(40, 4, 60, 20);
}

// All sixteen channel masks, one cell each, drawing the same smooth triangle pair over a smooth
// background.
CONF_CASE(colormask_all_sixteen, "colormask", 64, 64) {
  pixelOrtho(64, 64);
  background(0, 0, 64, 64);
  for (int m = 0; m < 16; ++m) {
    glColorMask((m & 1) != 0, (m & 2) != 0, (m & 4) != 0, (m & 8) != 0);
    const float x = 1.0f + (m % 4) * 16.0f, y = 1.0f + (m / 4) * 16.0f;
    glBegin(GL_QUADS);
    glColor4f(0.0f, 0.0f, 0.0f, 0.0f); glVertex2f(x, y);
    glColor4f(1.0f, 1.0f, 0.0f, 1.0f); glVertex2f(x + 14, y);
    glColor4f(1.0f, 1.0f, 1.0f, 0.5f); glVertex2f(x + 14, y + 14);
    glColor4f(0.5f, 0.0f, 1.0f, 1.0f); glVertex2f(x, y + 14);
    glEnd();
  }
}

// An all-false colour mask with depth writes on (a depth-only pass): nothing changes colour, but
// the shape then hides a farther full-screen quad.
CONF_CASE(colormask_depth_only_pass, "colormask depth", 64, 64) {
  pixelOrtho(64, 64);
  glEnable(GL_DEPTH_TEST);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  recordMask("off");
  glBegin(GL_TRIANGLES);
  glColor3f(1, 1, 1);
  glVertex3f(10, 8, 0.5f); glVertex3f(56, 20, 0.5f); glVertex3f(24, 58, 0.5f);
  glEnd();
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  recordMask("on");
  background(0, 0, 64, 64, -0.5f);
}

// Colour masks and scissor together on a clear and a draw: only unmasked channels inside the box
// change.
CONF_CASE(colormask_with_scissor, "colormask scissor clear", 48, 48) {
  pixelOrtho(48, 48);
  background(0, 0, 48, 48);
  glEnable(GL_SCISSOR_TEST);
  glScissor(5, 7, 23, 29);
  glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glScissor(17, 3, 27, 21);
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
  glBegin(GL_TRIANGLES);
  glColor3f(0, 1, 0); glVertex2f(0, 0);
  glColor3f(1, 1, 1); glVertex2f(48, 0);
  glColor3f(0, 0, 0); glVertex2f(24, 48);
  glEnd();
}
