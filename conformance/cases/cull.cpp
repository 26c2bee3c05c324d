// conformance/cases/cull.cpp — face culling: glCullFace(FRONT / BACK / FRONT_AND_BACK),
// glFrontFace(CW / CCW), winding of strips, fans, quads and polygons, and winding flipped by
// transforms (it is decided in window coordinates).
#include "CaseUtil.h"

#include <cstdio>

namespace {

using conf::pixelOrtho;

void tri(float ax, float ay, float bx, float by, float cx, float cy) {
  glColor3f(1, 0, 0); glVertex2f(ax, ay);
  glColor3f(0, 1, 0); glVertex2f(bx, by);
  glColor3f(0, 0, 1); glVertex2f(cx, cy);
}

// Two counter-clockwise and two clockwise triangles of different shapes.
void fourTriangles() {
  glBegin(GL_TRIANGLES);
  tri(4, 4, 28, 6, 10, 28);     // CCW
  tri(36, 4, 40, 28, 60, 10);   // CW
  tri(6, 36, 12, 60, 28, 40);   // CW
  tri(36, 36, 60, 40, 48, 60);  // CCW
  glEnd();
}

// Every polygon primitive, once wound CCW (bottom row) and once CW (top row).
void allModes(float y0, bool cw) {
  auto Y = [&](float y) { return cw ? y0 + 28 - y : y0 + y; };  // mirror vertically = flip winding
  glBegin(GL_TRIANGLE_STRIP);  // alternating triangles, all the same facing
  tri(2, Y(2), 18, Y(2), 4, Y(26));
  glColor3f(1, 1, 1); glVertex2f(16, Y(24));
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  tri(30, Y(14), 22, Y(2), 38, Y(2));
  glColor3f(1, 1, 0); glVertex2f(38, Y(26));
  glColor3f(0, 1, 1); glVertex2f(22, Y(26));
  glEnd();
  glBegin(GL_QUADS);
  tri(42, Y(2), 58, Y(4), 56, Y(26));
  glColor3f(1, 1, 1); glVertex2f(44, Y(24));
  glEnd();
  glBegin(GL_QUAD_STRIP);
  tri(62, Y(26), 62, Y(2), 70, Y(24));
  glColor3f(1, 1, 1); glVertex2f(70, Y(4));
  glColor3f(1, 0, 1); glVertex2f(78, Y(26));
  glColor3f(0, 1, 1); glVertex2f(78, Y(2));
  glEnd();
  glBegin(GL_POLYGON);
  tri(84, Y(2), 94, Y(6), 94, Y(22));
  glColor3f(1, 1, 0); glVertex2f(88, Y(26));
  glColor3f(1, 1, 1); glVertex2f(82, Y(16));
  glEnd();
}

void recordCullState(const char* prefix) {
  GLint mode = 0, front = 0;
  glGetIntegerv(GL_CULL_FACE_MODE, &mode);
  glGetIntegerv(GL_FRONT_FACE, &front);
  char key[64];
  std::snprintf(key, sizeof key, "%s_cull_face_mode", prefix);
  conf::record(key, mode);
  std::snprintf(key, sizeof key, "%s_front_face", prefix);
  conf::record(key, front);
  std::snprintf(key, sizeof key, "%s_cull_enabled", prefix);
  conf::record(key, glIsEnabled(GL_CULL_FACE));
}

}  // namespace

// Culling enabled with the defaults (cull GL_BACK, front GL_CCW): only the counter-clockwise
// triangles draw.
CONF_CASE(cull_back_default, "cull", 64, 64) {
  pixelOrtho(64, 64);
  recordCullState("default");
  glEnable(GL_CULL_FACE);
  fourTriangles();
  recordCullState("enabled");
}

// glCullFace(GL_FRONT): only the clockwise triangles draw.
CONF_CASE(cull_front, "cull", 64, 64) {
  pixelOrtho(64, 64);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  fourTriangles();
}

// glCullFace(GL_FRONT_AND_BACK) discards every polygon; the background drawn before enabling
// culling stays.
CONF_CASE(cull_front_and_back, "cull", 64, 64) {
  pixelOrtho(64, 64);
  glBegin(GL_TRIANGLES);
  tri(0, 0, 64, 0, 0, 64);
  glEnd();
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT_AND_BACK);
  fourTriangles();
  glColor3f(1, 1, 1);
  glRectf(10, 10, 50, 50);
  glRectf(50, 12, 12, 48);
  recordCullState("fab");
}

// glFrontFace(GL_CW) with back-face culling: the clockwise triangles are now front and draw.
CONF_CASE(cull_frontface_cw, "cull", 64, 64) {
  pixelOrtho(64, 64);
  glEnable(GL_CULL_FACE);
  glFrontFace(GL_CW);
  fourTriangles();
  recordCullState("cw");
}

// Strips, fans, quads, quad strips and polygons, CCW in the bottom row and mirrored (CW) in the
// top, with back-face culling: strips' alternating triangles count as one facing.
CONF_CASE(cull_all_modes_back, "cull polygon-modes", 96, 64) {
  pixelOrtho(96, 64);
  glEnable(GL_CULL_FACE);
  allModes(2, false);
  allModes(34, true);
}

// The same with front-face culling: only the mirrored (CW) row draws.
CONF_CASE(cull_all_modes_front, "cull polygon-modes", 96, 64) {
  pixelOrtho(96, 64);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  allModes(2, false);
  allModes(34, true);
}

// Winding is decided in window space: a mirroring modelview (glScalef(-1, 1, 1)) and a mirrored
// projection (gluOrtho2D(w, 0, 0, h)) each flip it; both together cancel. glRect with reversed
// corners is clockwise.
CONF_CASE(cull_mirror_transforms, "cull", 96, 48) {
  glEnable(GL_CULL_FACE);
  for (int k = 0; k < 4; ++k) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (k & 2) gluOrtho2D(96, 0, 0, 48);
    else gluOrtho2D(0, 96, 0, 48);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const float cx = (k & 2) ? 96.0f - (12.0f + 24.0f * k) : 12.0f + 24.0f * k;
    glTranslatef(cx, 0, 0);
    if (k & 1) glScalef(-1, 1, 1);
    glBegin(GL_TRIANGLES);
    tri(-10, 2, 10, 2, 0, 22);  // CCW in object space
    glEnd();
    glColor3f(1, 1, 0);
    glRectf(-8, 26, 8, 46);     // CCW
    glColor3f(0, 1, 1);
    glRectf(8, 30, -8, 42);     // CW
  }
}

// Winding of triangles clipped by the near plane under perspective is that of the visible part;
// front-facing pieces draw, back-facing ones are culled, whatever the clipping.
CONF_CASE(cull_perspective_clipped, "cull clip", 96, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(70.0, 1.5, 0.5, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_CULL_FACE);
  glBegin(GL_TRIANGLES);
  // Floor pieces reaching behind the eye, one CCW seen from above (front), one CW (culled).
  glColor3f(1, 0, 0); glVertex3f(-3, -1, 2);
  glColor3f(0, 1, 0); glVertex3f(-0.2f, -1, 2);
  glColor3f(0, 0, 1); glVertex3f(-1.5f, -1, -8);
  glColor3f(1, 0, 0); glVertex3f(0.2f, -1, 2);
  glColor3f(0, 0, 1); glVertex3f(1.5f, -1, -8);
  glColor3f(0, 1, 0); glVertex3f(3, -1, 2);
  // A wall facing the eye (CCW) and one facing away (CW).
  glColor3f(1, 1, 0); glVertex3f(-2, 0, -4);
  glColor3f(0, 1, 1); glVertex3f(-0.5f, 0, -4);
  glColor3f(1, 0, 1); glVertex3f(-1.2f, 1.8f, -4);
  glColor3f(1, 1, 0); glVertex3f(0.5f, 0, -4);
  glColor3f(1, 0, 1); glVertex3f(1.2f, 1.8f, -4);
  glColor3f(0, 1, 1); glVertex3f(2, 0, -4);
  glEnd();
}
