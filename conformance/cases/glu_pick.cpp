// conformance/cases/glu_pick.cpp — gluPickMatrix and gluUnProject4 (GLU 1.3 §4.1, §4.2)
// against Debian's libGLU: the projection matrices gluPickMatrix builds (value by value, as
// glGetDoublev reads them) for regions inside, across and outside the viewport and with a
// non-positive size (no change), a scene drawn through a pick region (a zoomed view), and
// gluUnProject4's results and return values, including a singular matrix.
#include <cstdio>

#include "CaseUtil.h"

namespace {

void recordMatrix(const char* key) {
  GLdouble m[16];
  glGetDoublev(GL_PROJECTION_MATRIX, m);
  for (int i = 0; i < 16; ++i) {
    char k[48];
    std::snprintf(k, sizeof k, "%s_%d", key, i);
    conf::record(k, m[i]);
  }
}

void pick(const char* key, double x, double y, double dx, double dy, GLint* vp) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPickMatrix(x, y, dx, dy, vp);
  gluPerspective(50, 1.3, 0.5, 20);
  recordMatrix(key);
}

void scene() {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -4);
  glRotatef(30, 1, 1, 0);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 6; ++i) {
    const float a = float(i) * 1.047f;
    glColor3f(0.2f + 0.13f * float(i), 1 - 0.15f * float(i), 0.5f);
    glVertex3f(0, 0, 0.5f);
    glVertex3f(1.5f * __builtin_cosf(a), 1.5f * __builtin_sinf(a), 0);
    glVertex3f(1.5f * __builtin_cosf(a + 1.047f), 1.5f * __builtin_sinf(a + 1.047f), 0);
  }
  glEnd();
}

}  // namespace

CONF_CASE(glu_pick_matrix, "glu transform", 48, 48) {
  GLint vp[4] = {0, 0, 48, 48};
  pick("inside", 20, 30, 5, 5, vp);
  GLint vp2[4] = {10, 7, 300, 200};
  pick("offset_vp", 15.5, 150.25, 3, 40, vp2);
  pick("outside", -30, 500, 10, 2, vp2);
  pick("zero", 10, 10, 0, 5, vp);       // no change: the perspective alone
  pick("negative", 10, 10, 5, -1, vp);  // likewise
  // The image: a 16 x 12 region around (30, 20) blown up to the whole viewport.
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPickMatrix(30, 20, 16, 12, vp);
  gluPerspective(50, 1, 0.5, 20);
  scene();
}

CONF_CASE(glu_unproject4, "glu transform", 8, 8) {
  const GLdouble model[16] = {0.9, 0.1, -0.2, 0, -0.1, 1.1, 0.05, 0, 0.3, -0.2, 0.8, 0, 0.5, -0.25, -4, 1};
  GLdouble proj[16];
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -0.75, 0.75, 1, 30);
  glGetDoublev(GL_PROJECTION_MATRIX, proj);
  const GLint vp[4] = {4, 2, 640, 480};
  const double tests[4][4] = {{320, 240, 0.5, 1}, {4, 2, 0, 1}, {600.5, 17.25, 0.99, 2.5}, {100, 400, 0.25, -0.5}};
  for (int t = 0; t < 4; ++t) {
    GLdouble o[4] = {0, 0, 0, 0};
    const GLint r = gluUnProject4(tests[t][0], tests[t][1], tests[t][2], tests[t][3], model, proj, vp, 0.1, 0.9,
                                  &o[0], &o[1], &o[2], &o[3]);
    char k[32];
    std::snprintf(k, sizeof k, "ret_%d", t);
    conf::record(k, r);
    for (int i = 0; i < 4; ++i) {
      std::snprintf(k, sizeof k, "obj_%d_%d", t, i);
      conf::record(k, o[i]);
    }
  }
  const GLdouble singular[16] = {1, 2, 3, 4, 2, 4, 6, 8, 0, 0, 1, 0, 0, 0, 0, 1};
  GLdouble o[4] = {7, 7, 7, 7};
  conf::record("ret_singular", gluUnProject4(1, 1, 0.5, 1, singular, proj, vp, 0, 1, &o[0], &o[1], &o[2], &o[3]));
  conf::record("singular_untouched", o[0]);
}
