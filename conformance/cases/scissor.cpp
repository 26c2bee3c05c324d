// conformance/cases/scissor.cpp — glScissor and GL_SCISSOR_TEST on drawing and on glClear.
#include "CaseUtil.h"

namespace {

using conf::pixelOrtho;

// A smooth quad over the whole w x h buffer.
void fullQuad(int w, int h, float z = 0) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex3f(0, 0, z);
  glColor3f(0, 1, 0); glVertex3f(static_cast<float>(w), 0, z);
  glColor3f(0, 0, 1); glVertex3f(static_cast<float>(w), static_cast<float>(h), z);
  glColor3f(1, 0, 0); glVertex3f(0, 0, z);
  glColor3f(0, 0, 1); glVertex3f(static_cast<float>(w), static_cast<float>(h), z);
  glColor3f(1, 1, 1); glVertex3f(0, static_cast<float>(h), z);
  glEnd();
}

}  // namespace

// A full-buffer smooth quad drawn through one scissor box at an odd position and size.
CONF_CASE(scissor_box_draw, "scissor", 64, 64) {
  pixelOrtho(64, 64);
  glEnable(GL_SCISSOR_TEST);
  glScissor(7, 13, 37, 23);
  fullQuad(64, 64);
}

// Scissored glClear: only the box is cleared (colour), the rest keeps the sentinel; a second,
// overlapping clear with another colour.
CONF_CASE(scissor_clear, "scissor clear", 64, 48) {
  glEnable(GL_SCISSOR_TEST);
  glScissor(5, 3, 29, 17);
  glClearColor(0.2f, 0.6f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glScissor(20, 11, 40, 33);
  glClearColor(1.0f, 0.5f, 0.0f, 0.25f);
  glClear(GL_COLOR_BUFFER_BIT);
}

// Boxes of odd and extreme sizes, one draw each: 1x1, 1xN, Nx1, 3x7, a box hanging off every
// edge of the buffer, and a zero-area box that passes nothing.
CONF_CASE(scissor_odd_sizes, "scissor", 37, 29) {
  pixelOrtho(37, 29);
  glEnable(GL_SCISSOR_TEST);
  const GLint boxes[][4] = {{2, 2, 1, 1},  {5, 2, 1, 20}, {8, 2, 20, 1}, {10, 6, 3, 7},
                            {-5, 20, 12, 30}, {30, -4, 20, 12}, {28, 24, 100, 100},
                            {15, 15, 0, 9}, {18, 15, 9, 0}};
  for (const auto& b : boxes) {
    glScissor(b[0], b[1], b[2], b[3]);
    fullQuad(37, 29);
  }
}

// Scissor toggled between draws: enabled for one quad, disabled for another, re-enabled with a
// new box; the box state survives glDisable.
CONF_CASE(scissor_toggle, "scissor", 64, 64) {
  pixelOrtho(64, 64);
  glScissor(4, 4, 20, 20);
  glEnable(GL_SCISSOR_TEST);
  fullQuad(64, 64);
  glDisable(GL_SCISSOR_TEST);
  glColor3f(0.5f, 0.5f, 0.5f);
  glRectf(30, 2, 34, 62);  // unscissored
  glEnable(GL_SCISSOR_TEST);
  glColor3f(1, 1, 0);
  glRectf(0, 10, 64, 14);  // clipped to the old box again
  glScissor(40, 30, 21, 31);
  glBegin(GL_TRIANGLES);
  glColor3f(0, 1, 1); glVertex2f(20, 20);
  glColor3f(1, 0, 1); glVertex2f(64, 30);
  glColor3f(1, 1, 1); glVertex2f(50, 64);
  glEnd();
  GLint box[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_SCISSOR_BOX, box);
  for (int i = 0; i < 4; ++i) {
    static const char* const kKeys[4] = {"box_x", "box_y", "box_w", "box_h"};
    conf::record(kKeys[i], box[i]);
  }
}

// A scissored depth clear: only inside the box is depth reset, so a far quad drawn with
// GL_LESS afterwards shows only there (the near quad drawn first blocks it elsewhere).
CONF_CASE(scissor_depth_clear, "scissor depth clear", 64, 64) {
  pixelOrtho(64, 64);
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.3f, 0.3f, 0.8f);
  glBegin(GL_QUADS);
  glVertex3f(0, 0, 0.5f); glVertex3f(64, 0, 0.5f);
  glVertex3f(64, 64, 0.5f); glVertex3f(0, 64, 0.5f);
  glEnd();
  glEnable(GL_SCISSOR_TEST);
  glScissor(9, 17, 33, 19);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  fullQuad(64, 64, -0.5f);
}

// Default scissor state (box = the whole buffer, test off) and GL_INVALID_VALUE for a negative
// width or height, which leaves the box unchanged.
CONF_CASE(scissor_state, "scissor state", 37, 29) {
  GLint box[4] = {-1, -1, -1, -1};
  glGetIntegerv(GL_SCISSOR_BOX, box);
  conf::record("default_x", box[0]);
  conf::record("default_y", box[1]);
  conf::record("default_w", box[2]);
  conf::record("default_h", box[3]);
  conf::record("default_enabled", glIsEnabled(GL_SCISSOR_TEST));
  glScissor(3, 4, 5, 6);
  glScissor(1, 1, -1, 5);
  conf::record("negative_width_error", glGetError());
  glScissor(1, 1, 5, -1);
  conf::record("negative_height_error", glGetError());
  glGetIntegerv(GL_SCISSOR_BOX, box);
  conf::record("after_x", box[0]);
  conf::record("after_y", box[1]);
  conf::record("after_w", box[2]);
  conf::record("after_h", box[3]);
  glEnable(GL_SCISSOR_TEST);
  conf::record("enabled", glIsEnabled(GL_SCISSOR_TEST));
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_SCISSOR_TEST, &b);
  conf::record("enabled_boolean", b);
  // Draw through the surviving box so the image shows it too.
  glClearColor(0, 1, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
}
