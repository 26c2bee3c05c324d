// conformance/cases/glu_tess.cpp — GLU tessellation (GLU 1.3 §5) drawn by our GLU and by
// Debian's (SGI's) libGLU through callbacks that forward to glBegin/glVertex3dv/glEnd, flat
// colours so that only the covered pixels matter (the two tessellators cut regions into
// different triangles; under the fill rule any cut covers the same pixels): self-intersecting
// stars under every winding rule, letters with holes, nested and overlapping contours, edge
// flags, the GLU 1.1 API, and a polygon in a tilted plane in perspective.
// tests/glu (glu_tess_trace) compares the callbacks themselves.
#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

#include "CaseUtil.h"

namespace {

std::deque<std::vector<double>> pool;  // vertices handed to GLU (stable addresses)

void GLAPIENTRY tessBegin(GLenum mode) { glBegin(mode); }
void GLAPIENTRY tessVertex(void* data) { glVertex3dv(static_cast<const GLdouble*>(data)); }
void GLAPIENTRY tessEnd() { glEnd(); }
void GLAPIENTRY tessEdge(GLboolean flag) { glEdgeFlag(flag); }
void GLAPIENTRY tessCombine(GLdouble c[3], void* d[4], GLfloat w[4], void** out) {
  (void)d, (void)w;
  pool.push_back({c[0], c[1], c[2]});
  *out = pool.back().data();
}

GLUtesselator* newTess(GLenum rule, bool edgeFlags = false) {
  GLUtesselator* t = gluNewTess();
  gluTessCallback(t, GLU_TESS_BEGIN, reinterpret_cast<_GLUfuncptr>(&tessBegin));
  gluTessCallback(t, GLU_TESS_VERTEX, reinterpret_cast<_GLUfuncptr>(&tessVertex));
  gluTessCallback(t, GLU_TESS_END, reinterpret_cast<_GLUfuncptr>(&tessEnd));
  gluTessCallback(t, GLU_TESS_COMBINE, reinterpret_cast<_GLUfuncptr>(&tessCombine));
  if (edgeFlags) gluTessCallback(t, GLU_TESS_EDGE_FLAG, reinterpret_cast<_GLUfuncptr>(&tessEdge));
  gluTessProperty(t, GLU_TESS_WINDING_RULE, rule);
  return t;
}

using Contour = std::vector<std::vector<double>>;

void draw(GLUtesselator* t, const std::vector<Contour>& contours) {
  gluTessBeginPolygon(t, nullptr);
  for (const Contour& c : contours) {
    gluTessBeginContour(t);
    for (const std::vector<double>& p : c) {
      pool.push_back({p[0], p[1], p.size() > 2 ? p[2] : 0.0});
      gluTessVertex(t, pool.back().data(), pool.back().data());
    }
    gluTessEndContour(t);
  }
  gluTessEndPolygon(t);
}

// An n-pointed star polygon {n/step} around (cx, cy): one self-intersecting contour.
Contour starPolygon(int n, int step, double r, double cx, double cy, double phase) {
  Contour c;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * 3.14159265358979323846 * ((i * step) % n) / n + phase;
    c.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return c;
}

Contour rect(double x0, double y0, double x1, double y1, bool cw = false) {
  Contour c = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  if (cw) c = {{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}};
  return c;
}

const GLenum kRules[5] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                          GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};
const float kColours[5][3] = {{1, 0.2f, 0.2f}, {0.2f, 1, 0.3f}, {0.3f, 0.4f, 1}, {1, 1, 0.2f}, {0.9f, 0.3f, 1}};

}  // namespace

// A pentagram {5/2} and a heptagram {7/3} (windings up to 3) under each rule, one column each.
CONF_CASE(glu_tess_stars_rules, "tessellation glu", 160, 64) {
  conf::pixelOrtho(160, 64);
  for (int r = 0; r < 5; ++r) {
    GLUtesselator* t = newTess(kRules[r]);
    glColor3fv(kColours[r]);
    draw(t, {starPolygon(5, 2, 14.3, 16 + 32 * r, 16.2, 0.3)});
    draw(t, {starPolygon(7, 3, 14.6, 16.4 + 32 * r, 47.7, 0.1)});
    gluDeleteTess(t);
  }
}

// Holes: the letters B, O and A (counter-clockwise outlines, clockwise counters), ODD and
// NONZERO; then the same outlines with counters in the same direction (NONZERO fills them).
CONF_CASE(glu_tess_letters_holes, "tessellation glu", 128, 64) {
  conf::pixelOrtho(128, 64);
  const std::vector<Contour> letterB = {
      {{4, 4}, {24, 4}, {29.5, 9}, {29.5, 15}, {25, 19.5}, {29.5, 24}, {29.5, 30}, {24, 35}, {4, 35}},
      {{9, 8}, {9, 17.5}, {22, 17.5}, {24.5, 15}, {24.5, 10.5}, {22, 8}},
      {{9, 21.5}, {9, 31}, {22, 31}, {24.5, 28.5}, {24.5, 24}, {22, 21.5}}};
  Contour ringOut = starPolygon(24, 1, 15.2, 52, 20, 0.05), ringIn = starPolygon(24, 1, 9.1, 52.3, 20.4, 0.2);
  std::reverse(ringIn.begin(), ringIn.end());
  const std::vector<Contour> letterO = {ringOut, ringIn};
  const std::vector<Contour> letterA = {{{72, 4}, {78.5, 4}, {81, 12}, {93, 12}, {95.5, 4}, {102, 4}, {90, 36}, {84, 36}},
                                        {{83, 17}, {87, 29}, {91, 17}}};
  GLUtesselator* t = newTess(GLU_TESS_WINDING_ODD);
  glColor3f(0.9f, 0.8f, 0.2f);
  draw(t, letterB);
  draw(t, letterO);
  draw(t, letterA);
  gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO);
  glColor3f(0.2f, 0.7f, 0.9f);
  glPushMatrix();
  glTranslatef(0, 27, 0);
  glScalef(0.8f, 0.9f, 1);
  std::vector<Contour> sameB = letterB;
  for (size_t k = 1; k < sameB.size(); ++k) std::reverse(sameB[k].begin(), sameB[k].end());
  draw(t, sameB);  // counters as the outline: filled under NONZERO
  draw(t, letterA);
  glPopMatrix();
  gluDeleteTess(t);
}

// Nested squares in one direction (windings 1..4) and overlapping rectangles, under each rule.
CONF_CASE(glu_tess_nested_overlap_rules, "tessellation glu", 160, 72) {
  conf::pixelOrtho(160, 72);
  for (int r = 0; r < 5; ++r) {
    GLUtesselator* t = newTess(kRules[r]);
    glColor3fv(kColours[r]);
    const double x = 2.5 + 32 * r;
    draw(t, {rect(x, 2.5, x + 27, 29.5), rect(x + 3.3, 5.6, x + 23.8, 26.1), rect(x + 6.7, 9.1, x + 20.2, 22.6),
             rect(x + 10.1, 12.3, x + 16.9, 19.4)});
    draw(t, {rect(x, 36.2, x + 18.3, 54.1), rect(x + 7.6, 41.3, x + 27.1, 60.4), rect(x + 3.1, 47.7, x + 22.2, 69.3, true),
             rect(x + 12.4, 33.3, x + 15.9, 68.8)});
    gluDeleteTess(t);
  }
}

// An explicit normal: clockwise contours about +z have winding -1 under gluTessNormal(0, 0, 1)
// (NEGATIVE fills them, POSITIVE does not), and the GLU 1.1 API (gluBeginPolygon/
// gluNextContour/gluEndPolygon, ODD) with a hole and a crossing.
CONF_CASE(glu_tess_normal_and_glu11, "tessellation glu", 96, 48) {
  conf::pixelOrtho(96, 48);
  const std::vector<Contour> shape = {starPolygon(5, 2, 13.2, 16, 24, 1.1), rect(3.5, 3.5, 29.1, 9.3, true)};
  for (int r = 0; r < 2; ++r) {
    GLUtesselator* t = newTess(r == 0 ? GLU_TESS_WINDING_POSITIVE : GLU_TESS_WINDING_NEGATIVE);
    gluTessNormal(t, 0, 0, 1);
    glColor3fv(kColours[r + 2]);
    glPushMatrix();
    glTranslatef(float(32 * r), 0, 0);
    draw(t, shape);
    glPopMatrix();
    gluDeleteTess(t);
  }
  GLUtesselator* t = newTess(GLU_TESS_WINDING_ODD);
  glColor3f(0.8f, 0.5f, 0.2f);
  static double pts[][3] = {{66, 4, 0}, {93, 6, 0}, {90, 44, 0}, {68, 41, 0}, {72, 10, 0}, {75, 38, 0},
                            {86, 36, 0}, {84, 12, 0}, {62, 22, 0}, {95, 25, 0}, {94, 28, 0}};
  gluBeginPolygon(t);
  for (int i = 0; i < 4; ++i) gluTessVertex(t, pts[i], pts[i]);
  gluNextContour(t, GLU_INTERIOR);
  for (int i = 4; i < 8; ++i) gluTessVertex(t, pts[i], pts[i]);
  gluNextContour(t, GLU_UNKNOWN);
  for (int i = 8; i < 11; ++i) gluTessVertex(t, pts[i], pts[i]);
  gluEndPolygon(t);
  gluDeleteTess(t);
}

// A concave polygon with a hole in a tilted plane, projected by perspective, depth-tested over a
// quad: the tessellator projects onto the plane of its computed normal; the normal's sign makes
// the triangles face the viewer or not, which back-face culling shows.
CONF_CASE(glu_tess_tilted_plane_culled, "tessellation glu", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -4);
  glRotatef(35, 1, 0.3f, 0);
  glEnable(GL_CULL_FACE);
  GLUtesselator* t = newTess(GLU_TESS_WINDING_ODD);
  glColor3f(0.3f, 0.9f, 0.6f);
  Contour outline = {{-1.5, -1.4, 0.2}, {1.4, -1.5, 0.2}, {0.3, 0.05, 0.2}, {1.5, 1.4, 0.2}, {-1.3, 1.5, 0.2}};
  Contour hole = {{-1, -0.6, 0.2}, {-0.9, 0.8, 0.2}, {-0.2, 0.1, 0.2}};
  draw(t, {outline, hole});
  // The same, clockwise as seen: its computed normal points away, its triangles too (culled).
  glColor3f(0.9f, 0.2f, 0.2f);
  std::reverse(outline.begin(), outline.end());
  std::reverse(hole.begin(), hole.end());
  glTranslatef(0.2f, 0.1f, -0.5f);
  draw(t, {outline, hole});
  // With gluTessNormal towards the viewer (+z), the reversed outline still faces it.
  gluTessNormal(t, 0, 0, 1);
  glColor3f(0.2f, 0.4f, 0.9f);
  glTranslatef(0.1f, -0.3f, -0.5f);
  glScalef(0.5f, 0.5f, 1);
  draw(t, {outline, hole});
  gluDeleteTess(t);
  glDisable(GL_CULL_FACE);
}

// Edge flags: with an edge-flag callback the tessellator emits GL_TRIANGLES only, a flag before
// each vertex whose edge's flag changes, TRUE on the region's boundary. The triangles are drawn
// filled (polygon mode LINE is not compared here), and the recorded values are what both
// tessellators must agree on: the primitive types, the total length of flagged edges and the
// area covered (rounded to 1e-4), for a star with a hole and two overlapping squares (NONZERO).
namespace {
struct FlagTrace {
  std::vector<std::vector<double>> v;
  std::vector<int> flag;
  int current = -1;
  int nonTriangles = 0;
} flagTrace;
void GLAPIENTRY flagBegin(GLenum mode) {
  if (mode != GL_TRIANGLES) ++flagTrace.nonTriangles;
  glBegin(mode);
}
void GLAPIENTRY flagEdge(GLboolean f) {
  flagTrace.current = f ? 1 : 0;
  glEdgeFlag(f);
}
void GLAPIENTRY flagVertex(void* data) {
  const GLdouble* p = static_cast<const GLdouble*>(data);
  flagTrace.v.push_back({p[0], p[1]});
  flagTrace.flag.push_back(flagTrace.current);
  glVertex3dv(p);
}
}  // namespace

CONF_CASE(glu_tess_edge_flags, "tessellation glu", 96, 48) {
  conf::pixelOrtho(96, 48);
  GLUtesselator* t = newTess(GLU_TESS_WINDING_NONZERO);
  gluTessCallback(t, GLU_TESS_BEGIN, reinterpret_cast<_GLUfuncptr>(&flagBegin));
  gluTessCallback(t, GLU_TESS_VERTEX, reinterpret_cast<_GLUfuncptr>(&flagVertex));
  gluTessCallback(t, GLU_TESS_EDGE_FLAG, reinterpret_cast<_GLUfuncptr>(&flagEdge));
  glColor3f(0.9f, 0.9f, 0.5f);
  Contour hole = starPolygon(6, 1, 5.3, 24.2, 24.1, 0.4);
  std::reverse(hole.begin(), hole.end());
  Contour star;
  for (int i = 0; i < 16; ++i) {
    const double a = 3.14159265358979323846 * i / 8 + 0.13, r = (i & 1) ? 11.2 : 20.7;
    star.push_back({24.3 + r * std::cos(a), 24.2 + r * std::sin(a)});
  }
  draw(t, {star, hole});
  draw(t, {rect(52.5, 6.5, 78.2, 30.3), rect(63.1, 17.2, 90.4, 42.6)});
  gluDeleteTess(t);
  double flagged = 0, area = 0;
  const std::vector<std::vector<double>>& v = flagTrace.v;
  for (size_t i = 0; i + 2 < v.size(); i += 3) {
    area += 0.5 * ((v[i + 1][0] - v[i][0]) * (v[i + 2][1] - v[i][1]) - (v[i + 2][0] - v[i][0]) * (v[i + 1][1] - v[i][1]));
    for (size_t k = 0; k < 3; ++k) {
      const size_t a = i + k, b = i + (k + 1) % 3;
      if (flagTrace.flag[a] == 1) flagged += std::hypot(v[b][0] - v[a][0], v[b][1] - v[a][1]);
    }
  }
  conf::record("non_triangle_primitives", flagTrace.nonTriangles);
  conf::record("flagged_length", std::round(flagged * 1e4) / 1e4);
  conf::record("covered_area", std::round(area * 1e4) / 1e4);
}
