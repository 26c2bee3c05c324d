// conformance/cases/clear.cpp — glClear, glClearColor and glClearDepth: float-to-unorm8
// rounding of clear colours, clamping, which buffers a clear touches, and depth clears checked
// with EQUAL / LEQUAL / LESS.
#include "CaseUtil.h"

#include <cmath>

namespace {

using conf::eyeZ;
using conf::pixelOrtho;


void clearBox(int x, int y, int w, int h, float r, float g, float b, float a) {
  glScissor(x, y, w, h);
  glClearColor(r, g, b, a);
  glClear(GL_COLOR_BUFFER_BIT);
}

void smoothQuad(float x0, float y0, float x1, float y1, float z) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex3f(x0, y0, z);
  glColor3f(0, 1, 0); glVertex3f(x1, y0, z);
  glColor3f(0, 0, 1); glVertex3f(x1, y1, z);
  glColor3f(1, 0, 0); glVertex3f(x0, y0, z);
  glColor3f(0, 0, 1); glVertex3f(x1, y1, z);
  glColor3f(1, 1, 0); glVertex3f(x0, y1, z);
  glEnd();
}

}  // namespace

// A full, unscissored glClear to a plain colour.
CONF_CASE(clear_full, "clear", 37, 29) {
  glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

// Clear colours that test float-to-unorm8 rounding, one 8x8 cell each (scissored clears): 0.5,
// 1/3, 2/3, values just around k + 0.5 steps, 0.499 / 0.501, 0 and 1, out of range (clamped).
CONF_CASE(clear_color_rounding, "clear", 128, 32) {
  glEnable(GL_SCISSOR_TEST);
  const float v[16] = {0.5f,          1.0f / 3.0f,    2.0f / 3.0f,    0.499f,
                       0.501f,        0.5f / 255.0f,  1.5f / 255.0f,  2.5f / 255.0f,
                       127.5f / 255,  128.5f / 255,   254.5f / 255,   1.0f / 255.0f,
                       254.0f / 255,  0.0f,           1.0f,           0.998f};
  for (int i = 0; i < 16; ++i) {
    // Row 0: grey; row 1: the value in one channel; row 2: alpha; row 3: out of range.
    clearBox(i * 8, 0, 8, 8, v[i], v[i], v[i], 1.0f);
    clearBox(i * 8, 8, 8, 8, v[i], 1.0f - v[i], v[(i + 5) % 16], v[(i + 9) % 16]);
    clearBox(i * 8, 16, 8, 8, 0.0f, 0.0f, 0.0f, v[i]);
    const float o = -1.0f + i * 0.2f;  // -1 .. 2
    clearBox(i * 8, 24, 8, 8, o, 1.0f - o, o * 0.5f + 0.5f, o);
  }
}

// Every 1/255 step in one-pixel columns (256 scissored clears), with half steps (k + 0.5)/255
// and quarter steps in other channels.
CONF_CASE(clear_1_255_steps, "clear", 256, 8) {
  glEnable(GL_SCISSOR_TEST);
  for (int k = 0; k < 256; ++k) {
    const float fk = static_cast<float>(k);
    clearBox(k, 0, 1, 4, fk / 255.0f, (fk + 0.5f) / 255.0f, (255.0f - fk) / 255.0f,
             (fk + 0.25f) / 255.0f);
    clearBox(k, 4, 1, 4, (fk - 0.5f) / 255.0f, (fk + 0.75f) / 255.0f, (fk + 0.49f) / 255.0f,
             (fk + 0.51f) / 255.0f);
  }
}

// Depth cleared to 0 / 0.25 (bottom-left / bottom-right) and 0.75 / 1 (top-left / top-right) by
// scissored clears, then strips at exact depths with EQUAL, LEQUAL and LESS: a fragment at the
// cleared depth passes EQUAL and LEQUAL but not LESS, also at the near (0) and far (1) planes.
CONF_CASE(clear_depth_equal_lequal, "clear depth", 64, 64) {
  pixelOrtho(64, 64);
  glEnable(GL_SCISSOR_TEST);
  const double d[4] = {0.0, 0.25, 0.75, 1.0};
  for (int q = 0; q < 4; ++q) {
    glScissor((q % 2) * 32, (q / 2) * 32, 32, 32);
    glClearDepth(d[q]);
    glClear(GL_DEPTH_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  auto strip = [](GLenum func, float x0, float y0, float x1, float y1, float depth) {
    glDepthFunc(func);
    smoothQuad(x0, y0, x1, y1, eyeZ(depth));
  };
  // Bottom half (0 | 0.25).
  strip(GL_EQUAL, 2, 2, 62, 9, 0.25f);     // right only
  strip(GL_LEQUAL, 2, 11, 62, 19, 0.25f);  // right only (0.25 > 0 on the left)
  strip(GL_LESS, 34, 21, 62, 30, 0.25f);   // nowhere
  strip(GL_LEQUAL, 3, 21, 15, 30, 0.0f);   // passes on depth 0
  strip(GL_LESS, 17, 21, 29, 30, 0.0f);    // fails on depth 0
  // Top half (0.75 | 1).
  strip(GL_EQUAL, 2, 34, 62, 41, 1.0f);    // right only
  strip(GL_LEQUAL, 2, 43, 62, 51, 0.75f);  // both
  strip(GL_LESS, 2, 53, 62, 62, 1.0f);     // nowhere
  strip(GL_EQUAL, 2, 53, 30, 62, 0.75f);   // left only
}

// glClear with one buffer bit at a time: a depth-only clear keeps colour, a colour-only clear
// keeps depth, and glDepthMask(GL_FALSE) stops a depth clear.
CONF_CASE(clear_buffers_selective, "clear depth", 64, 64) {
  pixelOrtho(64, 64);
  glEnable(GL_DEPTH_TEST);
  smoothQuad(4, 4, 30, 30, eyeZ(0.25f));
  glClear(GL_DEPTH_BUFFER_BIT);              // colour of the quad stays
  glColor3f(0.7f, 0.7f, 0.7f);
  glRectf(20, 20, 44, 44);                   // depth 0.5 passes over it: depth was cleared
  glClearColor(0.1f, 0.2f, 0.6f, 1.0f);
  glEnable(GL_SCISSOR_TEST);
  glScissor(32, 0, 32, 64);
  glClear(GL_COLOR_BUFFER_BIT);              // right half blue, depth of the rect kept
  glDisable(GL_SCISSOR_TEST);
  smoothQuad(34, 22, 62, 42, eyeZ(0.75f));   // hidden where the rect was
  glDepthMask(GL_FALSE);
  glClear(GL_DEPTH_BUFFER_BIT);              // no effect: depth writes are off
  glDepthMask(GL_TRUE);
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);
  glVertex3f(10, 36, eyeZ(0.6f)); glVertex3f(60, 36, eyeZ(0.6f));
  glVertex3f(60, 40, eyeZ(0.6f)); glVertex3f(10, 40, eyeZ(0.6f));
  glEnd();                                   // hidden behind the rect's 0.5 still
  glClear(0);                                // clears nothing, no error
  conf::record("clear_zero_error", glGetError());
}

// Clear values are clamped to [0, 1]: queried GL_COLOR_CLEAR_VALUE and GL_DEPTH_CLEAR_VALUE
// after out-of-range glClearColor / glClearDepth, and the cleared pixels.
CONF_CASE(clear_clamp_state, "clear state", 32, 16) {
  glClearColor(-0.5f, 2.0f, 0.25f, 1.5f);
  GLfloat c[4] = {-9, -9, -9, -9};
  glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
  conf::record("clear_color_r", c[0]);
  conf::record("clear_color_g", c[1]);
  conf::record("clear_color_b", c[2]);
  conf::record("clear_color_a", c[3]);
  glClearDepth(2.0);
  GLfloat d = -9;
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &d);
  conf::record("clear_depth_above", d);
  glClearDepth(-1.0);
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &d);
  conf::record("clear_depth_below", d);
  glClearDepth(0.5);
  glGetFloatv(GL_DEPTH_CLEAR_VALUE, &d);
  conf::record("clear_depth_half", d);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  GLfloat z = -9;
  glReadPixels(3, 3, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
  conf::record("cleared_depth_read", std::round(z * 1e6));
  GLubyte px[4] = {0, 0, 0, 0};
  glReadPixels(3, 3, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  for (int i = 0; i < 4; ++i) {
    static const char* const kKeys[4] = {"read_r", "read_g", "read_b", "read_a"};
    conf::record(kKeys[i], px[i]);
  }
}

// glClearColor / glClear interleaved with drawing: the clear overwrites what was drawn (colour
// and depth), and later draws go over the clear.
CONF_CASE(clear_between_draws, "clear depth", 48, 48) {
  pixelOrtho(48, 48);
  glEnable(GL_DEPTH_TEST);
  smoothQuad(0, 0, 48, 48, 0.9f);
  glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
  glClearDepth(0.75);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  smoothQuad(4, 4, 30, 30, eyeZ(0.7f));    // nearer than 0.75: drawn
  smoothQuad(18, 18, 44, 44, eyeZ(0.8f));  // farther: not drawn
}
