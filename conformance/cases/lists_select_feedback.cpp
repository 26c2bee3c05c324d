// conformance/cases/lists_select_feedback.cpp — selection and feedback fed by the other geometry
// sources: display lists (names and glPassThrough compiled into them; GL_COMPILE_AND_EXECUTE
// while in feedback mode), GLU quadrics picked through gluPickMatrix, and vertex arrays drawn as
// a line loop. Values compared exactly, as in select_feedback.cpp.
#include <cstdio>

#include "CaseUtil.h"

namespace {

void recordValues(const char* prefix, GLint n, const GLfloat* f, const GLuint* u) {
  char key[64];
  std::snprintf(key, sizeof key, "%scount", prefix);
  conf::record(key, n);
  for (GLint i = 0; i < n && i < 512; ++i) {
    std::snprintf(key, sizeof key, "%s%d", prefix, int(i));
    conf::record(key, f ? double(f[i]) : double(u[i]));
  }
}

void square(float x, float y, float s, float z) {
  glBegin(GL_QUADS);
  glVertex3f(x, y, z);
  glVertex3f(x + s, y, z);
  glVertex3f(x + s, y + s, z - 0.25f);
  glVertex3f(x, y + s, z - 0.25f);
  glEnd();
}

}  // namespace

CONF_CASE(select_display_list, "selection", 48, 48) {
  static GLuint sel[256];
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPushName(10);
  square(-0.8f, -0.8f, 0.7f, 0.2f);
  glLoadName(11);
  square(0.1f, 0.1f, 0.6f, -0.3f);
  glPopName();
  glEndList();
  glSelectBuffer(256, sel);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(1);
  glCallList(list);
  glLoadName(2);
  glTranslatef(0.5f, -0.5f, 0.1f);
  glCallList(list);
  glPopName();
  const GLint hits = glRenderMode(GL_RENDER);
  recordValues("s", hits > 0 ? hits * 5 : 0, nullptr, sel);
  conf::record("hits", hits);
  glLoadIdentity();
  glCallList(list);  // RENDER mode: the names do nothing, the squares draw
  glDeleteLists(list, 1);
}

CONF_CASE(feedback_display_list, "feedback", 48, 48) {
  static GLfloat fb[512];
  glFeedbackBuffer(512, GL_3D_COLOR, fb);
  glRenderMode(GL_FEEDBACK);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE_AND_EXECUTE);  // executed now, in feedback mode
  glPassThrough(1.0f);
  glColor3f(0.25f, 0.5f, 1.0f);
  square(-0.5f, -0.5f, 0.9f, 0.0f);
  glPassThrough(2.0f);
  glEndList();
  glRotatef(30, 0, 0, 1);
  glCallList(list);
  const GLint n = glRenderMode(GL_RENDER);
  recordValues("f", n, fb, nullptr);
  glLoadIdentity();
  glCallList(list);
  glDeleteLists(list, 1);
}

CONF_CASE(select_quadric_pick, "selection", 64, 48) {
  static GLuint sel[256];
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  GLUquadric* q = gluNewQuadric();
  const double picks[3][2] = {{20, 24}, {44, 24}, {32, 40}};
  for (int k = 0; k < 3; ++k) {
    glSelectBuffer(256, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPickMatrix(picks[k][0], picks[k][1], 6, 6, viewport);
    gluPerspective(45, 64.0 / 48.0, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -4);
    glPushName(1);
    glPushMatrix();
    glTranslatef(-0.9f, 0, 0);
    gluSphere(q, 0.7, 12, 8);
    glPopMatrix();
    glLoadName(2);
    glPushMatrix();
    glTranslatef(0.9f, 0, -0.5f);
    gluCylinder(q, 0.5, 0.2, 1.0, 10, 2);
    glPopMatrix();
    glPopName();
    const GLint hits = glRenderMode(GL_RENDER);
    char prefix[16];
    std::snprintf(prefix, sizeof prefix, "p%d_", k);
    recordValues(prefix, hits > 0 ? hits * 4 : 0, nullptr, sel);
  }
  gluDeleteQuadric(q);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

CONF_CASE(feedback_array_line_loop, "feedback", 48, 48) {
  static GLfloat fb[256];
  static const GLfloat pos[5][2] = {{-0.75f, -0.5f}, {0.5f, -0.75f}, {0.75f, 0.25f}, {0.0f, 0.8f}, {-0.6f, 0.4f}};
  static const GLubyte col[5][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}, {0, 255, 255, 128}};
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, pos);
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
  glFeedbackBuffer(256, GL_3D_COLOR, fb);
  glRenderMode(GL_FEEDBACK);
  glDrawArrays(GL_LINE_LOOP, 0, 5);
  const GLushort idx[3] = {4, 2, 0};
  glDrawElements(GL_POINTS, 3, GL_UNSIGNED_SHORT, idx);
  const GLint n = glRenderMode(GL_RENDER);
  recordValues("f", n, fb, nullptr);
  glDrawArrays(GL_LINE_LOOP, 0, 5);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}
