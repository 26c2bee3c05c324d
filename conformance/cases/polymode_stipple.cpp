// conformance/cases/polymode_stipple.cpp — line stipple (GL 1.5 §3.4.2) on the edges that
// glPolygonMode(GL_LINE) draws (§3.5.4). The spec leaves the counter's restarts to the
// implementation for polygon edges; the reference's unfilled stage (measured with pattern
// 0x0001, which lights one fragment in 16 and so shows each edge's starting count):
//  - every triangle of GL_TRIANGLES, GL_TRIANGLE_STRIP and GL_TRIANGLE_FAN restarts the count,
//    every quad of GL_QUADS and GL_QUAD_STRIP, and a GL_POLYGON only at its first triangle;
//  - within a triangle the count carries from edge to edge (edge order c->a, a->b, b->c of the
//    decomposed triangle), each edge adding ceil(max(|dx|, |dy|)); a quad's second triangle and
//    a polygon's later ones carry it on;
//  - a restart happens even when the triangle draws no edge (all hidden by glEdgeFlag), and a
//    hidden edge does not advance the count;
//  - a triangle that is clipped restarts the count at its first piece, wherever it stands in
//    the primitive (a polygon's middle triangle, a quad's second).
#include "CaseUtil.h"

namespace {

void v(float x, float y) { glVertex2f(x, y); }

void setup(int w, int h, GLint factor, GLushort pattern) {
  conf::pixelOrtho(w, h);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(factor, pattern);
}

// A GL_LINES segment of 5 fragments: leaves the counter at 5 (no restart follows it here).
void advance5(float y) {
  glBegin(GL_LINES);
  v(1.5f, y);
  v(6.5f, y);
  glEnd();
}

}  // namespace

CONF_CASE(polymode_stipple_triangles, "stipple polygon-mode lines", 128, 96) {
  setup(128, 96, 1, 0x0001);
  glBegin(GL_TRIANGLES);  // two triangles: each restarts
  glColor3f(1, 1, 1);
  v(4.5f, 4.5f);
  v(24.5f, 4.5f);
  v(24.5f, 24.5f);
  glColor3f(1, 0.5f, 0);
  v(30.5f, 4.5f);
  v(53.5f, 4.5f);
  v(53.5f, 27.5f);
  glEnd();
  glColor3f(0, 1, 0);
  glBegin(GL_TRIANGLE_STRIP);  // every strip triangle restarts (not only the first)
  v(60.5f, 4.5f);
  v(60.5f, 34.5f);
  v(90.5f, 4.5f);
  v(90.5f, 34.5f);
  v(120.5f, 4.5f);
  glEnd();
  glColor3f(0, 0.5f, 1);
  glBegin(GL_TRIANGLE_FAN);  // every fan triangle restarts
  v(4.5f, 40.5f);
  v(54.5f, 40.5f);
  v(54.5f, 70.5f);
  v(4.5f, 70.5f);
  glEnd();
  glLineStipple(3, 0x1C47);  // factor 3, arbitrary slopes
  glColor3f(1, 0, 1);
  glBegin(GL_TRIANGLE_STRIP);
  v(62.25f, 42.0f);
  v(66.0f, 90.75f);
  v(90.5f, 45.25f);
  v(97.0f, 88.0f);
  v(123.75f, 50.5f);
  v(118.0f, 93.0f);
  glEnd();
  glLineStipple(2, 0x00FF);
  glColor3f(1, 1, 0);
  glBegin(GL_TRIANGLE_FAN);
  v(30.0f, 80.0f);
  v(8.25f, 76.5f);
  v(20.0f, 93.5f);
  v(44.75f, 92.0f);
  v(55.5f, 78.25f);
  glEnd();
}

CONF_CASE(polymode_stipple_quads_polygons, "stipple polygon-mode lines", 128, 128) {
  setup(128, 128, 1, 0x0001);
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);  // each quad restarts; its second triangle carries on
  v(4.5f, 4.5f);
  v(44.5f, 4.5f);
  v(44.5f, 29.5f);
  v(4.5f, 29.5f);
  v(50.5f, 4.5f);
  v(93.5f, 4.5f);
  v(93.5f, 31.5f);
  v(50.5f, 31.5f);
  glEnd();
  glColor3f(0, 1, 1);
  glBegin(GL_QUAD_STRIP);  // each quad of the strip restarts
  v(4.5f, 40.5f);
  v(4.5f, 65.5f);
  v(39.5f, 40.5f);
  v(39.5f, 65.5f);
  v(64.5f, 40.5f);
  v(64.5f, 65.5f);
  v(90.5f, 42.5f);
  v(95.5f, 63.5f);
  glEnd();
  glColor3f(1, 0.5f, 0.5f);
  glBegin(GL_POLYGON);  // one restart, the count carried over all five edges
  v(4.5f, 72.5f);
  v(54.5f, 72.5f);
  v(54.5f, 102.5f);
  v(39.5f, 117.5f);
  v(4.5f, 117.5f);
  glEnd();
  glLineStipple(3, 0x0F0F);
  glColor3f(0.5f, 1, 0.5f);
  glBegin(GL_POLYGON);
  v(70.0f, 75.25f);
  v(118.5f, 80.0f);
  v(124.25f, 101.5f);
  v(104.0f, 124.0f);
  v(76.5f, 119.75f);
  v(64.0f, 98.0f);
  glEnd();
  glLineStipple(2, 0x3F07);
  glColor3f(0.5f, 0.5f, 1);
  glBegin(GL_QUADS);
  v(98.25f, 6.0f);
  v(125.0f, 9.5f);
  v(121.5f, 36.25f);
  v(100.0f, 33.0f);
  glEnd();
}

CONF_CASE(polymode_stipple_edge_flags, "stipple polygon-mode lines", 128, 128) {
  setup(128, 128, 1, 0x0001);
  glColor3f(1, 1, 1);
  // A quad whose first triangle's edges (3->0, 0->1) are hidden: the quad still restarts, so
  // 1->2 starts at 0 and not at the 5 left by the segment before.
  advance5(125.5f);
  glBegin(GL_QUADS);
  glEdgeFlag(GL_FALSE);
  v(4.5f, 4.5f);
  glEdgeFlag(GL_TRUE);
  v(44.5f, 4.5f);
  v(44.5f, 29.5f);
  glEdgeFlag(GL_FALSE);
  v(4.5f, 29.5f);
  glEdgeFlag(GL_TRUE);
  glEnd();
  // Only 0->1 hidden: 1->2 carries 3->0's count alone (a hidden edge adds nothing).
  advance5(122.5f);
  glColor3f(1, 1, 0);
  glBegin(GL_QUADS);
  glEdgeFlag(GL_FALSE);
  v(50.5f, 4.5f);
  glEdgeFlag(GL_TRUE);
  v(90.5f, 4.5f);
  v(90.5f, 29.5f);
  v(50.5f, 29.5f);
  glEnd();
  // A polygon whose first triangle draws nothing: 2->3 starts at 0.
  advance5(119.5f);
  glColor3f(0, 1, 1);
  glBegin(GL_POLYGON);
  glEdgeFlag(GL_FALSE);
  v(4.5f, 40.5f);
  v(54.5f, 40.5f);
  glEdgeFlag(GL_TRUE);
  v(54.5f, 70.5f);
  v(39.5f, 85.5f);
  v(4.5f, 85.5f);
  glEnd();
  // A strip with its middle triangle's own edges hidden, factor 3.
  glLineStipple(3, 0x0001);
  glColor3f(1, 0, 1);
  glBegin(GL_TRIANGLE_STRIP);
  v(62.5f, 40.5f);
  v(62.5f, 80.5f);
  glEdgeFlag(GL_FALSE);
  v(92.5f, 40.5f);
  v(92.5f, 80.5f);
  glEdgeFlag(GL_TRUE);
  v(122.5f, 40.5f);
  v(122.5f, 80.5f);
  glEnd();
  // Hidden edges in a fan, pattern 0x00FF.
  glLineStipple(1, 0x00FF);
  glColor3f(0.5f, 1, 0.5f);
  glBegin(GL_TRIANGLE_FAN);
  v(40.0f, 100.0f);
  v(8.5f, 92.25f);
  glEdgeFlag(GL_FALSE);
  v(20.0f, 117.0f);
  glEdgeFlag(GL_TRUE);
  v(60.25f, 116.5f);
  v(75.0f, 94.0f);
  glEnd();
}

CONF_CASE(polymode_stipple_clipped, "stipple polygon-mode lines", 128, 128) {
  setup(128, 128, 1, 0x0001);
  glColor3f(1, 1, 1);
  glBegin(GL_QUADS);  // the second triangle is clipped by the top: it restarts
  v(4.5f, 4.5f);
  v(30.5f, 4.5f);
  v(30.5f, 150.5f);
  v(4.5f, 100.5f);
  glEnd();
  glColor3f(1, 1, 0);
  glBegin(GL_POLYGON);  // the middle and last triangles are clipped by the right: both restart
  v(36.5f, 4.5f);
  v(100.5f, 4.5f);
  v(100.5f, 24.5f);
  v(160.5f, 70.5f);
  v(36.5f, 70.5f);
  glEnd();
  glLineStipple(2, 0x0F0F);
  glColor3f(0, 1, 1);
  glBegin(GL_TRIANGLE_FAN);  // fan around a centre, clipped on the left and bottom
  v(20.0f, 90.0f);
  v(-20.0f, 80.25f);
  v(10.5f, 60.0f);
  v(45.25f, 76.0f);
  v(50.0f, 110.5f);
  v(-10.0f, 126.0f);
  glEnd();
  glLineStipple(1, 0x00FF);
  glColor3f(1, 0, 1);
  glBegin(GL_QUAD_STRIP);  // crosses the right edge
  v(70.5f, 80.5f);
  v(70.5f, 120.5f);
  v(110.25f, 84.0f);
  v(112.0f, 118.5f);
  v(150.0f, 86.0f);
  v(149.0f, 122.0f);
  glEnd();
}

CONF_CASE(polymode_stipple_draws, "stipple polygon-mode lines", 128, 96) {
  setup(128, 96, 1, 0x00FF);
  // Consecutive draws: each starts at 0 whatever the previous left.
  glColor3f(1, 1, 1);
  for (int i = 0; i < 3; ++i) {
    const float x = 4.5f + float(i) * 40.0f;
    glBegin(GL_QUADS);
    v(x, 4.5f);
    v(x + 27.0f + float(i), 4.5f);
    v(x + 27.0f + float(i), 33.5f - float(i) * 3.0f);
    v(x, 33.5f);
    glEnd();
  }
  // A LINE-mode triangle between a segment and a strip whose first segment is clipped away:
  // the strip's second segment goes on from the triangle's count.
  glLineStipple(1, 0x0001);
  glColor3f(1, 1, 0);
  advance5(90.5f);
  glBegin(GL_TRIANGLES);
  v(4.5f, 40.5f);
  v(27.5f, 40.5f);
  v(27.5f, 61.5f);
  glEnd();
  glBegin(GL_LINE_STRIP);
  v(-30.5f, 70.5f);
  v(-10.5f, 70.5f);
  v(60.5f, 70.5f);
  glEnd();
}

// Faces drawn FILL or POINT while the other face is LINE (glPolygonMode per face): a filled
// face restarts the count wherever it stands in the primitive, and so does each point a POINT
// face draws; a culled triangle restarts nothing. Each restart shows on a LINE_STRIP whose first
// segment is clipped away (its second segment goes on from the count left before it).
CONF_CASE(polymode_stipple_mixed_faces, "stipple polygon-mode lines", 96, 96) {
  setup(96, 96, 1, 0x0001);
  auto clippedStrip = [](float y) {
    glBegin(GL_LINE_STRIP);
    v(-30.5f, y);
    v(-10.5f, y);
    v(60.5f, y);
    glEnd();
  };
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_FILL);
  glColor3f(1, 1, 1);
  advance5(93.5f);
  glBegin(GL_QUADS);  // bow tie: first triangle front (LINE), second back (FILL)
  v(10.0f, 10.0f);
  v(30.0f, 10.0f);
  v(5.0f, 5.0f);
  v(10.0f, 30.0f);
  glEnd();
  clippedStrip(90.5f);
  glPolygonMode(GL_BACK, GL_POINT);
  glColor3f(1, 1, 0);
  advance5(87.5f);
  glBegin(GL_QUADS);  // second triangle back (POINT)
  v(40.0f, 10.0f);
  v(60.0f, 10.0f);
  v(35.0f, 5.0f);
  v(40.0f, 30.0f);
  glEnd();
  clippedStrip(84.5f);
  glPolygonMode(GL_BACK, GL_LINE);
  glEnable(GL_CULL_FACE);  // the polygon's first triangle is culled: no restart
  glColor3f(0, 1, 1);
  advance5(81.5f);
  glBegin(GL_POLYGON);
  v(64.5f, 44.5f);
  v(84.5f, 44.5f);
  v(84.5f, 24.5f);
  v(84.5f, 74.5f);
  glEnd();
  clippedStrip(78.5f);
  glDisable(GL_CULL_FACE);
  // A self-intersecting polygon, partly clipped, front FILL and back LINE, factor 2.
  glPolygonMode(GL_FRONT, GL_FILL);
  glPolygonMode(GL_BACK, GL_LINE);
  glLineStipple(2, 0x3F07);
  glColor3f(1, 0.5f, 0.5f);
  glBegin(GL_POLYGON);
  v(79.2896f, 43.8174f);
  v(149.642f, 167.712f);
  v(30.7476f, -25.0703f);
  v(58.0444f, 69.3281f);
  v(140.004f, 125.343f);
  v(8.11133f, 35.2051f);
  v(79.0752f, 82.3521f);
  v(5.29395f, 21.0732f);
  v(72.4731f, 90.2461f);
  glEnd();
}
