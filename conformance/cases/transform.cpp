// conformance/cases/transform.cpp — the matrix stack API: glTranslate / glRotate / glScale,
// glLoadMatrix / glMultMatrix (and transpose forms), glPush/PopMatrix, glFrustum, glOrtho,
// gluPerspective, gluLookAt, gluOrtho2D, as they place smooth geometry on screen.
#include "Case.h"

#include <cmath>

namespace {

constexpr double kPi = 3.14159265358979323846;

// The three front faces of the cube [-1, 1]^3 (+x, +y, +z) and the other three, smooth.
void cube() {
  static const float c[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
  static const int faces[6][4] = {{1, 3, 7, 5}, {2, 6, 7, 3}, {4, 5, 7, 6},
                                  {0, 4, 6, 2}, {0, 1, 5, 4}, {0, 2, 3, 1}};
  glBegin(GL_QUADS);
  for (const auto& f : faces) {
    for (int k = 0; k < 4; ++k) {
      const int v = f[k];
      glColor3fv(c[v]);
      glVertex3f((v & 1) ? 1.0f : -1.0f, (v & 2) ? 1.0f : -1.0f, (v & 4) ? 1.0f : -1.0f);
    }
  }
  glEnd();
}

void smoothSquare() {
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1); glVertex2f(0, 0);
  glColor3f(1, 0, 0); glVertex2f(-1, -1);
  glColor3f(0, 1, 0); glVertex2f(1, -1);
  glColor3f(0, 0, 1); glVertex2f(1, 1);
  glColor3f(1, 1, 0); glVertex2f(-1, 1);
  glColor3f(1, 0, 0); glVertex2f(-1, -1);
  glEnd();
}

}  // namespace

// A hierarchical scene built with glPushMatrix / glPopMatrix, glTranslatef, glRotatef and
// glScalef (an arm of three segments and a ring of cubes), depth-tested under perspective.
CONF_CASE(xform_push_pop_hierarchy, "transform depth", 96, 72) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, 96.0 / 72.0, 1.0, 30.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0, 4, 12, 0, 0.5, 0, 0, 1, 0);
  glEnable(GL_DEPTH_TEST);
  glPushMatrix();
  for (int i = 0; i < 6; ++i) {
    glPushMatrix();
    glRotatef(60.0f * i + 15.0f, 0, 1, 0);
    glTranslatef(4, -1, 0);
    glScalef(0.5f, 0.5f, 0.5f);
    cube();
    glPopMatrix();
  }
  glPopMatrix();
  glTranslatef(0, -1, 0);
  for (int s = 0; s < 3; ++s) {
    glRotatef(s == 0 ? 20.0f : -35.0f, 0, 0, 1);
    glPushMatrix();
    glTranslatef(0, 0.9f, 0);
    glScalef(0.3f, 0.9f, 0.3f);
    cube();
    glPopMatrix();
    glTranslatef(0, 1.8f, 0);
  }
}

// One transform reached four ways (glTranslate/glRotate/glScale; glLoadMatrixd of the same
// matrix; glLoadTransposeMatrixf; glMultMatrixf and glMultTransposeMatrixd onto a translation),
// one panel each: all four must look the same.
CONF_CASE(xform_matrix_load_paths, "transform", 128, 40) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 128, 0, 40, -10, 10);
  glMatrixMode(GL_MODELVIEW);
  // R = rotate 30 degrees about z, then scale (14, 11, 1), around a panel centre.
  const double a = 30.0 * kPi / 180.0, c = std::cos(a), s = std::sin(a);
  const double sx = 14, sy = 11;
  auto columnMajor = [&](double tx, double ty, double out[16]) {
    const double m[16] = {c * sx, s * sx, 0, 0, -s * sy, c * sy, 0, 0, 0, 0, 1, 0, tx, ty, 0, 1};
    for (int i = 0; i < 16; ++i) out[i] = m[i];
  };
  double m[16];
  // 1: the primitive calls.
  glLoadIdentity();
  glTranslatef(16, 20, 0);
  glRotatef(30, 0, 0, 1);
  glScalef(14, 11, 1);
  smoothSquare();
  // 2: glLoadMatrixd.
  columnMajor(48, 20, m);
  glLoadMatrixd(m);
  smoothSquare();
  // 3: glLoadTransposeMatrixf of the row-major form.
  columnMajor(80, 20, m);
  GLfloat t[16];
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) t[r * 4 + k] = static_cast<GLfloat>(m[k * 4 + r]);
  glLoadTransposeMatrixf(t);
  smoothSquare();
  // 4: translation by glMultMatrixf, then the linear part by glMultTransposeMatrixd.
  glLoadIdentity();
  const GLfloat tr[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 112, 20, 0, 1};
  glMultMatrixf(tr);
  columnMajor(0, 0, m);
  double mt[16];
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) mt[r * 4 + k] = m[k * 4 + r];
  glMultTransposeMatrixd(mt);
  smoothSquare();
}

// gluLookAt with gluPerspective (left viewport), glFrustum (middle) and glOrtho (right) on the
// same depth-tested cube.
CONF_CASE(xform_projections, "transform viewport depth", 144, 48) {
  glEnable(GL_DEPTH_TEST);
  for (int p = 0; p < 3; ++p) {
    glViewport(48 * p, 0, 48, 48);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (p == 0) gluPerspective(40.0, 1.0, 2.0, 12.0);
    else if (p == 1) glFrustum(-0.5, 0.9, -0.7, 0.7, 2.0, 12.0);
    else glOrtho(-2.2, 2.2, -2.2, 2.2, 2.0, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(3.0, 2.5, 4.5, 0, 0, 0, 0, 1, 0);
    glRotatef(10.0f * p, 0, 1, 0);
    cube();
  }
}

// glRotate about non-unit and negative axes (it normalizes the axis), by negative and large
// angles, and gluOrtho2D.
CONF_CASE(xform_rotate_axes, "transform", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluOrtho2D(-32, 32, -32, 32);
  glMatrixMode(GL_MODELVIEW);
  const float rot[4][4] = {{35, 0, 0, 5}, {-50, 0, 0, -0.25f}, {400, 1, 1, 1}, {120, -1, 2, 3}};
  for (int i = 0; i < 4; ++i) {
    glLoadIdentity();
    glTranslatef(i % 2 ? 16.0f : -16.0f, i / 2 ? 16.0f : -16.0f, 0);
    glScalef(11, 7, 0.5f);  // z halved: the rotated square stays inside gluOrtho2D's z range
    glRotatef(rot[i][0], rot[i][1], rot[i][2], rot[i][3]);
    smoothSquare();
  }
}
