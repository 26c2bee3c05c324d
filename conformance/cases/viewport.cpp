// conformance/cases/viewport.cpp — glViewport: odd sizes and offsets, several viewports per
// frame, viewports larger than the buffer or partly off it, and the viewport state.
//
// Scenes here are drawn in normalized device coordinates (identity matrices) so the viewport
// alone places them.
#include "Case.h"

#include <cstdio>

namespace {

void identity() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// A smooth NDC scene: a quad covering exactly [-1, 1]^2, a fan, and a thin frame inset by 10 %.
void ndcScene() {
  glBegin(GL_QUADS);
  glColor3f(0.25f, 0.0f, 0.0f); glVertex2f(-1, -1);
  glColor3f(0.0f, 0.25f, 0.0f); glVertex2f(1, -1);
  glColor3f(0.0f, 0.0f, 0.25f); glVertex2f(1, 1);
  glColor3f(0.25f, 0.25f, 0.25f); glVertex2f(-1, 1);
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1); glVertex2f(0.1f, -0.1f);
  glColor3f(1, 0, 0); glVertex2f(-0.8f, -0.8f);
  glColor3f(0, 1, 0); glVertex2f(0.8f, -0.7f);
  glColor3f(0, 0, 1); glVertex2f(0.7f, 0.8f);
  glColor3f(1, 1, 0); glVertex2f(-0.6f, 0.7f);
  glEnd();
  glColor3f(0, 1, 1);
  glRectf(-0.9f, -0.9f, 0.9f, -0.85f);
  glRectf(-0.9f, 0.85f, 0.9f, 0.9f);
  glRectf(-0.9f, -0.85f, -0.85f, 0.85f);
  glRectf(0.85f, -0.85f, 0.9f, 0.85f);
}

}  // namespace

// A 37x23 viewport at offset (5, 7) in a 64x64 buffer: the [-1, 1]^2 quad covers exactly the
// viewport's pixels.
CONF_CASE(viewport_odd_37x23, "viewport", 64, 64) {
  identity();
  glViewport(5, 7, 37, 23);
  ndcScene();
}

// Four viewports of odd sizes and positions in one frame, the same scene in each.
CONF_CASE(viewport_multiple, "viewport", 96, 64) {
  identity();
  const GLint vp[4][4] = {{1, 2, 45, 29}, {50, 3, 43, 27}, {3, 35, 31, 27}, {41, 33, 53, 30}};
  for (const auto& v : vp) {
    glViewport(v[0], v[1], v[2], v[3]);
    ndcScene();
  }
}

// A viewport larger than the buffer (200x150 at (-20, -10) on 64x64): only a window of the
// scene lands in the buffer.
CONF_CASE(viewport_larger_than_buffer, "viewport", 64, 64) {
  identity();
  glViewport(-20, -10, 200, 150);
  ndcScene();
}

// Negative viewport offsets: the scene's lower-left part falls off the buffer.
CONF_CASE(viewport_negative_offset, "viewport", 64, 48) {
  identity();
  glViewport(-30, -17, 64, 48);
  ndcScene();
  glViewport(40, -10, 30, 70);  // also sticking out of the right and top edges
  ndcScene();
}

// A perspective scene in a non-square viewport whose aspect differs from gluPerspective's: the
// scene stretches with the viewport; depth-tested.
CONF_CASE(viewport_perspective_aspect, "viewport depth", 80, 60) {
  glViewport(10, 5, 53, 41);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(50.0, 1.0, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(2, 2.6, 3, 0, 0, 0, 0, 1, 0);
  glEnable(GL_DEPTH_TEST);
  const float c[6][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
  glBegin(GL_QUADS);
  for (int f = 0; f < 3; ++f) {  // three visible faces of a unit cube, smooth
    for (int k = 0; k < 4; ++k) {
      const int a = (k == 1 || k == 2), b = (k >= 2);
      float p[3];
      p[f] = 1;
      p[(f + 1) % 3] = a ? 1.0f : -1.0f;
      p[(f + 2) % 3] = b ? 1.0f : -1.0f;
      glColor3fv(c[(f + k) % 6]);
      glVertex3fv(p);
    }
  }
  glEnd();
}

// Viewport state: the default (the buffer size), values after glViewport with negative offsets,
// GL_INVALID_VALUE for negative sizes, GL_MAX_VIEWPORT_DIMS, and the clamp of a huge viewport,
// drawn so the clamp also shows in the image.
CONF_CASE(viewport_state, "viewport state", 64, 48) {
  GLint v[4] = {-9, -9, -9, -9};
  auto rec = [&](const char* k) {
    glGetIntegerv(GL_VIEWPORT, v);
    static const char* const kSuffix[4] = {"_x", "_y", "_w", "_h"};
    for (int i = 0; i < 4; ++i) {
      char key[64];
      std::snprintf(key, sizeof key, "%s%s", k, kSuffix[i]);
      conf::record(key, v[i]);
    }
  };
  rec("default");
  glViewport(3, 5, 37, 23);
  rec("set");
  glViewport(-7, -11, 20, 30);
  rec("negative_offset");
  glViewport(0, 0, -1, 10);
  conf::record("negative_width_error", glGetError());
  glViewport(0, 0, 10, -1);
  conf::record("negative_height_error", glGetError());
  rec("after_errors");
  GLint dims[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
  conf::record("max_viewport_w", dims[0]);
  conf::record("max_viewport_h", dims[1]);
  glViewport(0, 0, 1000000, 1000000);
  rec("huge");
  // With the clamped viewport, NDC -1 + 2k/W lands at window x = k: draw a triangle at the
  // buffer's corner in those units.
  identity();
  glMatrixMode(GL_PROJECTION);
  glTranslatef(-1, -1, 0);
  glScalef(2.0f / v[2], 2.0f / v[3], 1);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex2f(2, 2);
  glColor3f(0, 1, 0); glVertex2f(60, 4);
  glColor3f(0, 0, 1); glVertex2f(20, 46);
  glEnd();
  glViewport(0, 0, 64, 48);
}

// The largest viewport (16384 square) placed at (-8000, -6000) so the buffer sees a window near
// its middle, with a matching glOrtho: a flat grid of small arbitrary triangles must land on
// the same pixels despite the large window coordinates.
CONF_CASE(viewport_huge_offset_grid, "viewport fill-rule", 64, 64) {
  glViewport(-8000, -6000, 16384, 16384);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-8000, 8384, -6000, 10384, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLES);
  unsigned n = 0;
  auto colour = [&]() {
    const unsigned h = (++n) * 2654435761u;
    glColor3ub(static_cast<GLubyte>(h >> 24), static_cast<GLubyte>(h >> 16),
               static_cast<GLubyte>(h >> 8));
  };
  for (int j = 0; j < 16; ++j) {
    for (int i = 0; i < 16; ++i) {
      const float x = i * 4 + 0.37f, y = j * 4 + 0.61f;
      colour();
      glVertex2f(x, y); glVertex2f(x + 4.1f, y + 0.3f); glVertex2f(x + 0.2f, y + 3.9f);
      colour();
      glVertex2f(x + 4.1f, y + 0.3f); glVertex2f(x + 4.0f, y + 4.2f);
      glVertex2f(x + 0.2f, y + 3.9f);
    }
  }
  glEnd();
}
