// conformance/cases/polymode_edge_flags.cpp — glEdgeFlag (GL 1.5 §2.6.2) with glPolygonMode LINE
// and POINT: an edge whose first vertex has its flag false is not drawn (nor, in POINT mode, is
// that vertex), in independent triangles, quads and polygons, and across merged GL_QUADS
// batches; FILL ignores the flags.
#include "CaseUtil.h"

namespace {

void quad(float x, float y, float s, bool flagged) {
  glBegin(GL_QUADS);
  glVertex2f(x, y);
  if (flagged) glEdgeFlag(GL_FALSE);
  glVertex2f(x + s, y);
  glEdgeFlag(GL_TRUE);
  glVertex2f(x + s, y + s);
  glVertex2f(x, y + s);
  glEnd();
}

}  // namespace

CONF_CASE(polymode_edge_flags, "polygon-mode", 96, 64) {
  conf::pixelOrtho(96, 64);
  glColor3f(1, 1, 0.5f);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  quad(4.3f, 4.6f, 20, true);
  quad(30.3f, 4.6f, 20, false);  // merged with the previous quads draw
  glBegin(GL_POLYGON);  // a pentagon with its second and fourth edges hidden
  glVertex2f(60.5f, 5.2f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(85.4f, 8.3f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(90.2f, 25.7f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(75.1f, 30.4f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(58.3f, 22.9f);
  glEnd();
  glBegin(GL_TRIANGLES);
  glEdgeFlag(GL_FALSE);
  glVertex2f(5.5f, 35.5f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(30.5f, 36.5f);
  glVertex2f(15.5f, 58.5f);
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glPointSize(3);
  glBegin(GL_TRIANGLES);
  glVertex2f(40.5f, 35.5f);
  glEdgeFlag(GL_FALSE);
  glVertex2f(60.5f, 36.5f);
  glEdgeFlag(GL_TRUE);
  glVertex2f(50.5f, 58.5f);
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glColor3f(0.3f, 0.6f, 1);
  glBegin(GL_TRIANGLES);
  glEdgeFlag(GL_FALSE);
  glVertex2f(70.5f, 35.5f);
  glVertex2f(92.5f, 36.5f);
  glVertex2f(80.5f, 58.5f);
  glEnd();
  glEdgeFlag(GL_TRUE);
}
