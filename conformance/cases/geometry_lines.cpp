// conformance/cases/geometry_lines.cpp — the geometry sources of issue 7 drawn as lines and
// points, now that they rasterize: glEvalMesh1/2 in GL_LINE and GL_POINT, glEvalPoint, GLU
// quadrics in GLU_LINE, GLU_SILHOUETTE and GLU_POINT styles, tessellated boundaries
// (GLU_TESS_BOUNDARY_ONLY: LINE_LOOPs), and vertex arrays with secondary colour and fog
// coordinate pointers drawn as GL_LINE_STRIP.
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>

#include <array>
#include <deque>
#include <vector>

#include "CaseUtil.h"

#ifndef CALLBACK
#define CALLBACK
#endif

namespace {

void perspectiveCamera(float aspect) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(40.0, aspect, 1.0, 20.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -5);
  glRotatef(-35, 1, 0, 0);
  glRotatef(20, 0, 0, 1);
}

void bezierPatch() {
  static GLfloat ctrl[4][4][3];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      ctrl[i][j][0] = -1.5f + float(j);
      ctrl[i][j][1] = -1.5f + float(i);
      ctrl[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 1.2f : -0.3f * float((i + j) % 2);
    }
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &ctrl[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  static const GLfloat col[2][2][4] = {{{1, 0.2f, 0.2f, 1}, {0.2f, 1, 0.2f, 1}}, {{0.2f, 0.2f, 1, 1}, {1, 1, 0.2f, 1}}};
  glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 2, &col[0][0][0]);
  glEnable(GL_MAP2_COLOR_4);
}

}  // namespace

CONF_CASE(eval_mesh_line_point, "evaluators", 96, 64) {
  perspectiveCamera(96.0f / 64.0f);
  bezierPatch();
  glMapGrid2f(8, 0, 1, 6, 0, 1);
  glEnable(GL_DEPTH_TEST);
  glEvalMesh2(GL_LINE, 0, 8, 0, 6);
  glTranslatef(0, 0, 0.4f);
  glPointSize(3);
  glEvalMesh2(GL_POINT, 2, 6, 1, 5);
  glBegin(GL_POINTS);
  glEvalPoint2(0, 0);
  glEvalPoint2(8, 6);
  glEnd();
  static const GLfloat curve[4][3] = {{-2, 1.8f, 0}, {-0.5f, 3, 0.5f}, {0.5f, -1, 0.5f}, {2, 1.8f, 0}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &curve[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glMapGrid1f(12, 0, 1);
  glColor3f(1, 1, 1);
  glDisable(GL_MAP2_COLOR_4);
  glEvalMesh1(GL_LINE, 0, 12);
  glEvalMesh1(GL_POINT, 0, 12);
}

CONF_CASE(quadric_line_styles, "quadrics", 96, 64) {
  perspectiveCamera(96.0f / 64.0f);
  GLUquadric* q = gluNewQuadric();
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.9f, 0.9f, 0.4f);
  gluQuadricDrawStyle(q, GLU_LINE);
  glPushMatrix();
  glTranslatef(-1.3f, 0, 0);
  gluSphere(q, 0.8, 10, 7);
  glPopMatrix();
  gluQuadricDrawStyle(q, GLU_SILHOUETTE);
  glColor3f(0.4f, 0.9f, 0.9f);
  glPushMatrix();
  glTranslatef(1.2f, 0, -0.5f);
  gluCylinder(q, 0.6, 0.3, 1.2, 9, 3);
  gluPartialDisk(q, 0.2, 0.7, 8, 2, 30, 250);
  glPopMatrix();
  gluQuadricDrawStyle(q, GLU_POINT);
  glPointSize(2);
  glColor3f(1, 0.5f, 0.8f);
  glPushMatrix();
  glTranslatef(0, 1.2f, 0);
  gluDisk(q, 0.2, 0.8, 10, 3);
  glPopMatrix();
  gluDeleteQuadric(q);
}

namespace {

void CALLBACK tessBegin(GLenum mode) { glBegin(mode); }
void CALLBACK tessVertex(void* v) { glVertex3dv(static_cast<const GLdouble*>(v)); }
void CALLBACK tessEnd() { glEnd(); }
void CALLBACK tessCombine(GLdouble c[3], void*[4], GLfloat[4], void** out) {
  // The new vertices must outlive the polygon: a deque keeps them in place as it grows, and
  // frees them at exit.
  static std::deque<std::array<GLdouble, 3>> pool;
  pool.push_back({c[0], c[1], c[2]});
  *out = pool.back().data();
}

}  // namespace

// The boundary of a self-intersecting star and a square with a hole, under ODD and NONZERO,
// as line loops (widths 1 and 2).
CONF_CASE(glu_tess_boundary_lines, "tessellation", 96, 64) {
  conf::pixelOrtho(96, 64);
  GLUtesselator* t = gluNewTess();
  gluTessCallback(t, GLU_TESS_BEGIN, reinterpret_cast<void(CALLBACK*)()>(tessBegin));
  gluTessCallback(t, GLU_TESS_VERTEX, reinterpret_cast<void(CALLBACK*)()>(tessVertex));
  gluTessCallback(t, GLU_TESS_END, reinterpret_cast<void(CALLBACK*)()>(tessEnd));
  gluTessCallback(t, GLU_TESS_COMBINE, reinterpret_cast<void(CALLBACK*)()>(tessCombine));
  gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
  static GLdouble star[5][3] = {{24.3, 4.6, 0}, {37.2, 42.8, 0}, {4.4, 19.7, 0}, {44.1, 19.3, 0}, {11.6, 42.9, 0}};
  static GLdouble outer[4][3] = {{54.5, 6.5, 0}, {90.5, 6.5, 0}, {90.5, 42.5, 0}, {54.5, 42.5, 0}};
  static GLdouble inner[4][3] = {{64.5, 16.5, 0}, {64.5, 32.5, 0}, {80.5, 32.5, 0}, {80.5, 16.5, 0}};
  const GLenum rules[2] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO};
  for (int r = 0; r < 2; ++r) {
    gluTessProperty(t, GLU_TESS_WINDING_RULE, rules[r]);
    glLineWidth(r ? 2.0f : 1.0f);
    glColor3f(r ? 0.3f : 1.0f, 1.0f, r ? 1.0f : 0.3f);
    glPushMatrix();
    glTranslatef(0, float(r) * 16.0f, 0);
    gluTessBeginPolygon(t, nullptr);
    gluTessBeginContour(t);
    for (auto& v : star) gluTessVertex(t, v, v);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    glPopMatrix();
  }
  glLineWidth(1);
  glColor3f(1, 0.6f, 0.2f);
  gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
  gluTessBeginPolygon(t, nullptr);
  gluTessBeginContour(t);
  for (auto& v : outer) gluTessVertex(t, v, v);
  gluTessEndContour(t);
  gluTessBeginContour(t);
  for (auto& v : inner) gluTessVertex(t, v, v);
  gluTessEndContour(t);
  gluTessEndPolygon(t);
  gluDeleteTess(t);
}

// Vertex arrays with secondary colour (colour sum) and fog coordinates (FOG_COORD fog) drawn
// as a line strip and points.
CONF_CASE(array_secondary_fog_lines, "arrays", 64, 48) {
  conf::pixelOrtho(64, 48);
  std::vector<GLfloat> pos, col, sec, fog;
  for (int i = 0; i < 12; ++i) {
    const float x = 4.5f + 5.0f * float(i), y = 8.5f + float((i * 7) % 30);
    pos.insert(pos.end(), {x, y});
    col.insert(col.end(), {0.2f + 0.05f * float(i), 0.3f, 0.5f});
    sec.insert(sec.end(), {0.0f, 0.04f * float(i), 0.3f - 0.02f * float(i)});
    fog.push_back(0.08f * float(i));
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 0, pos.data());
  glEnableClientState(GL_COLOR_ARRAY);
  glColorPointer(3, GL_FLOAT, 0, col.data());
  glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
  glSecondaryColorPointer(3, GL_FLOAT, 0, sec.data());
  glEnableClientState(GL_FOG_COORD_ARRAY);
  glFogCoordPointer(GL_FLOAT, 0, fog.data());
  glEnable(GL_COLOR_SUM);
  glEnable(GL_FOG);
  glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0.0f);
  glFogf(GL_FOG_END, 1.0f);
  const GLfloat fogColor[4] = {0.9f, 0.9f, 0.9f, 1};
  glFogfv(GL_FOG_COLOR, fogColor);
  glLineWidth(2);
  glDrawArrays(GL_LINE_STRIP, 0, 12);
  glPointSize(4);
  glTranslatef(0, 6, 0);
  glDrawArrays(GL_POINTS, 0, 12);
  glDisableClientState(GL_FOG_COORD_ARRAY);
  glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  conf::record("error", glGetError());
}
