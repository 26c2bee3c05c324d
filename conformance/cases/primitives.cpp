// conformance/cases/primitives.cpp — the glBegin modes (polygon-modes) and which vertex a flat
// primitive takes its colour from (provoking-vertex).
//
// Vertices get distinct, saturated colours, so smooth shading shows how a quad or polygon is split
// into triangles and flat shading shows which vertex provokes each primitive. The provoking-vertex
// cases draw the same geometry twice: smooth on the left half, flat on the right.
#include "CaseUtil.h"

#include <cmath>

namespace {

using conf::pixelOrtho;

const GLubyte kPalette[12][3] = {
    {255, 0, 0},   {0, 255, 0},   {0, 0, 255},   {255, 255, 255}, {255, 255, 0}, {0, 255, 255},
    {255, 0, 255}, {255, 128, 0}, {128, 0, 255}, {0, 128, 64},    {128, 128, 128}, {64, 32, 0},
};

struct V {
  float x, y;
};

// Issues one glBegin/glEnd with vertex i coloured kPalette[(i + c0) % 12], shifted by dx.
void prim(GLenum mode, const V* v, int n, float dx = 0, int c0 = 0) {
  glBegin(mode);
  for (int i = 0; i < n; ++i) {
    glColor3ubv(kPalette[(i + c0) % 12]);
    glVertex2f(v[i].x + dx, v[i].y);
  }
  glEnd();
}

// Smooth left (x in [0, w/2)), flat right: the same primitive.
void smoothAndFlat(GLenum mode, const V* v, int n, float half) {
  glShadeModel(GL_SMOOTH);
  prim(mode, v, n);
  glShadeModel(GL_FLAT);
  prim(mode, v, n, half);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// polygon-modes

// Independent GL_TRIANGLES of several shapes with distinct corner colours; two trailing
// vertices of an incomplete triangle are ignored.
CONF_CASE(prim_triangles_smooth, "polygon-modes", 64, 64) {
  pixelOrtho(64, 64);
  const V v[] = {{2, 2},   {30, 4},  {6, 28},               // right-ish angle
                 {34, 2},  {62, 10}, {40, 30},              // obtuse
                 {3, 34},  {29, 36}, {16, 62},              // isosceles
                 {33.5f, 60.5f}, {36.25f, 33.75f}, {61, 47.5f},  // clockwise
                 {50, 2},  {60, 30}};                       // incomplete: ignored
  prim(GL_TRIANGLES, v, 14);
}

// A zigzag GL_TRIANGLE_STRIP of ten vertices (eight triangles, alternating winding), plus a
// two-vertex strip that draws nothing.
CONF_CASE(prim_triangle_strip_smooth, "polygon-modes", 96, 64) {
  pixelOrtho(96, 64);
  const V v[] = {{4, 8},  {10, 54}, {20, 4},  {28, 58}, {40, 10},
                 {46, 50}, {60, 6}, {70, 60}, {78, 12}, {92, 52}};
  prim(GL_TRIANGLE_STRIP, v, 10);
  const V two[] = {{10, 30}, {80, 30}};
  prim(GL_TRIANGLE_STRIP, two, 2);
}

// A GL_TRIANGLE_FAN of seven vertices around an off-centre hub.
CONF_CASE(prim_triangle_fan_smooth, "polygon-modes", 64, 64) {
  pixelOrtho(64, 64);
  const V v[] = {{24, 28}, {4, 4}, {40, 2}, {60, 20}, {58, 50}, {30, 62}, {4, 44}};
  prim(GL_TRIANGLE_FAN, v, 7);
}

// GL_QUADS with red, green, blue, white corners (square, skewed, trapezoid, clockwise): the
// diagonal each quad is split along shows in the colours; three trailing vertices are ignored.
CONF_CASE(prim_quads_smooth, "polygon-modes", 96, 64) {
  pixelOrtho(96, 64);
  const V v[] = {{4, 4},   {28, 4},  {28, 28}, {4, 28},     // square
                 {36, 6},  {60, 2},  {64, 30}, {40, 26},    // skewed
                 {70, 4},  {92, 4},  {86, 28}, {76, 28},    // trapezoid
                 {4, 60},  {40, 60}, {40, 36}, {4, 36},     // clockwise
                 {50, 36}, {90, 40}, {70, 60}};             // incomplete
  glBegin(GL_QUADS);
  for (int i = 0; i < 19; ++i) {
    glColor3ubv(kPalette[i % 4]);
    glVertex2f(v[i].x, v[i].y);
  }
  glEnd();
}

// GL_QUADS with red, green, blue, white corners crossing each side of the viewport, next to an
// unclipped one: the reference splits a clipped quad along a different diagonal (v1-v3) from an
// unclipped one (v0-v2).
CONF_CASE(prim_quads_clipped, "polygon-modes clip", 64, 64) {
  pixelOrtho(64, 64);
  const float q[5][2] = {{-10, 4}, {46, 24}, {20, -10}, {20, 56}, {20, 30}};
  glBegin(GL_QUADS);
  for (int k = 0; k < 5; ++k) {
    const float x = q[k][0], y = q[k][1], s = (k == 4) ? 20.0f : 28.0f;
    glColor3ubv(kPalette[0]); glVertex2f(x, y);
    glColor3ubv(kPalette[1]); glVertex2f(x + s, y);
    glColor3ubv(kPalette[2]); glVertex2f(x + s, y + s * 0.5f);
    glColor3ubv(kPalette[3]); glVertex2f(x, y + s * 0.5f);
  }
  glEnd();
}

// Two glBegin(GL_QUADS) blocks in a row, the second crossing the right edge: on the reference
// consecutive same-mode blocks are drawn as one batch, so the unclipped first quad is split like
// the clipped one (v1-v3).
CONF_CASE(prim_quads_batched_with_clipped, "polygon-modes clip", 64, 32) {
  pixelOrtho(64, 32);
  for (int q = 0; q < 2; ++q) {
    const float x = q ? 50.0f : 4.0f;
    glBegin(GL_QUADS);
    glColor3ubv(kPalette[0]); glVertex2f(x, 4);
    glColor3ubv(kPalette[1]); glVertex2f(x + 20, 4);
    glColor3ubv(kPalette[2]); glVertex2f(x + 20, 24);
    glColor3ubv(kPalette[3]); glVertex2f(x, 24);
    glEnd();
  }
}

// A GL_QUAD_STRIP of eight vertices (three quads) with distinct colours, and a trailing odd
// vertex that is ignored.
CONF_CASE(prim_quad_strip_smooth, "polygon-modes", 96, 64) {
  pixelOrtho(96, 64);
  const V v[] = {{4, 6},  {6, 58},  {30, 2},  {34, 54},
                 {60, 10}, {58, 62}, {90, 4},  {92, 50}, {94, 30}};
  prim(GL_QUAD_STRIP, v, 9);
}

// A convex GL_POLYGON hexagon and a four-vertex polygon with red/green/blue/white corners (to
// compare its split with GL_QUADS).
CONF_CASE(prim_polygon_smooth, "polygon-modes", 96, 64) {
  pixelOrtho(96, 64);
  const V hex[] = {{30, 4}, {54, 18}, {56, 44}, {32, 60}, {8, 48}, {4, 20}};
  prim(GL_POLYGON, hex, 6);
  const V quad[] = {{62, 10}, {92, 10}, {92, 40}, {62, 40}};
  prim(GL_POLYGON, quad, 4);
}

// The same four red/green/blue/white corners drawn as GL_QUADS, GL_POLYGON, GL_TRIANGLE_FAN and
// GL_QUAD_STRIP side by side, with a perspective tilt so colours are non-affine.
CONF_CASE(prim_quad_splits_perspective, "polygon-modes", 160, 60) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.1875, 0.1875, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -3);
  const GLenum modes[4] = {GL_QUADS, GL_POLYGON, GL_TRIANGLE_FAN, GL_QUAD_STRIP};
  for (int m = 0; m < 4; ++m) {
    glPushMatrix();
    glTranslatef(-1.0f + 0.6667f * m, 0, 0);
    glRotatef(48, 1, 0.3f, 0);
    const float c[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    const float p[4][2] = {{-0.34f, -0.34f}, {0.34f, -0.34f}, {0.34f, 0.34f}, {-0.34f, 0.34f}};
    const int order[4] = {0, 1, 3, 2};  // quad strip order for the same outline
    glBegin(modes[m]);
    for (int i = 0; i < 4; ++i) {
      const int k = modes[m] == GL_QUAD_STRIP ? order[i] : i;
      glColor3fv(c[k]);
      glVertex2fv(p[k]);
    }
    glEnd();
    glPopMatrix();
  }
}

// A 100-vertex smooth GL_POLYGON (a circle): a long fan from vertex 0 with thin triangles.
CONF_CASE(prim_polygon_100_vertices, "polygon-modes fill-rule", 96, 96) {
  pixelOrtho(96, 96);
  glBegin(GL_POLYGON);
  for (int i = 0; i < 100; ++i) {
    const double a = 2 * 3.14159265358979323846 * i / 100;
    glColor3d(0.5 + 0.5 * std::cos(3 * a), 0.5 + 0.5 * std::sin(2 * a), i / 100.0);
    glVertex2d(48 + 45 * std::cos(a), 48 + 45 * std::sin(a));
  }
  glEnd();
}

// glRect in all its forms (f, d, i, s and the v variants), with reversed corners, under a
// scaled and translated modelview.
CONF_CASE(prim_rect_variants, "polygon-modes", 64, 48) {
  pixelOrtho(64, 48);
  glColor3f(1, 0, 0);
  glRectf(2.5f, 2.5f, 12.5f, 20.5f);
  glColor3f(0, 1, 0);
  glRectd(28.0, 20.0, 14.0, 2.0);
  glColor3f(0, 0, 1);
  glRecti(30, 2, 44, 20);
  glColor3f(1, 1, 0);
  glRects(46, 2, 62, 20);
  const GLfloat a[2] = {2.25f, 24.75f}, b[2] = {20.75f, 45.25f};
  glColor3f(0, 1, 1);
  glRectfv(a, b);
  const GLint c[2] = {22, 24}, d[2] = {30, 46};
  glColor3f(1, 0, 1);
  glRectiv(c, d);
  glPushMatrix();
  glTranslatef(34, 24, 0);
  glScalef(2.5f, 1.5f, 1);
  glColor3f(1, 1, 1);
  glRectf(0, 0, 10, 14);
  glPopMatrix();
}

// Every glVertex arity and type (2/3/4; s, i, f, d; scalar and v) and several glColor types
// (b, ub, s, us, i, ui, f, d; 3 and 4 components), each as a flat-coloured cell.
CONF_CASE(prim_vertex_color_types, "polygon-modes", 64, 64) {
  pixelOrtho(64, 64);
  glShadeModel(GL_FLAT);
  int cell = 0;
  auto next = [&](float& x, float& y) {
    x = 2.0f + (cell % 6) * 10.0f;
    y = 2.0f + (cell / 6) * 10.0f;
    ++cell;
  };
  float x, y;
  glBegin(GL_TRIANGLES);
  // Vertex forms, one triangle pair per cell (the third vertex of each uses a different form).
  next(x, y); glColor3ub(200, 40, 40);
  glVertex2s(static_cast<GLshort>(x), static_cast<GLshort>(y));
  glVertex2i(static_cast<GLint>(x + 8), static_cast<GLint>(y));
  glVertex2f(x, y + 8);
  next(x, y); glColor3ub(40, 200, 40);
  glVertex2d(x, y); glVertex3f(x + 8, y, 0.5f); glVertex3d(x, y + 8, -0.5);
  next(x, y); glColor3ub(40, 40, 200);
  glVertex3i(static_cast<GLint>(x), static_cast<GLint>(y), 0);
  glVertex3s(static_cast<GLshort>(x + 8), static_cast<GLshort>(y), 0);
  glVertex4f(2 * (x + 4), 2 * (y + 8), 0, 2);
  next(x, y); glColor3ub(200, 200, 40);
  glVertex4d(x, y, 0, 1);
  glVertex4i(static_cast<GLint>(x + 8) * 4, static_cast<GLint>(y) * 4, 0, 4);
  glVertex4s(static_cast<GLshort>(x), static_cast<GLshort>(y + 8), 0, 1);
  {
    next(x, y); glColor3ub(200, 40, 200);
    const GLfloat a[2] = {x, y};
    const GLdouble b[3] = {x + 8, y, 0};
    const GLint c[4] = {static_cast<GLint>(x + 8), static_cast<GLint>(y + 8), 0, 1};
    glVertex2fv(a); glVertex3dv(b); glVertex4iv(c);
  }
  {
    next(x, y); glColor3ub(40, 200, 200);
    const GLshort a[2] = {static_cast<GLshort>(x), static_cast<GLshort>(y)};
    const GLfloat b[4] = {x + 8, y + 8, 0, 1};
    const GLdouble c[2] = {x, y + 8};
    glVertex2sv(a); glVertex4fv(b); glVertex2dv(c);
  }
  // Colour forms, each filling a square cell.
  auto cellQuad = [&]() {
    next(x, y);
    glVertex2f(x, y); glVertex2f(x + 8, y); glVertex2f(x + 8, y + 8);
    glVertex2f(x, y); glVertex2f(x + 8, y + 8); glVertex2f(x, y + 8);
  };
  glColor3b(127, 64, -20);               cellQuad();
  glColor4b(10, 100, 127, 64);           cellQuad();
  glColor3s(32767, 8000, 16384);         cellQuad();
  glColor3us(65535, 32768, 257);         cellQuad();
  glColor4us(1000, 30000, 60000, 40000); cellQuad();
  glColor3i(2147483647, 1073741824, -5); cellQuad();
  glColor3ui(4294967295u, 2147483648u, 16843009u); cellQuad();
  glColor3d(0.25, 0.5, 0.75);            cellQuad();
  glColor4d(1.5, -0.5, 0.2, 0.9);        cellQuad();  // clamped
  glColor4f(0.1f, 0.9f, 0.4f, 0.3f);     cellQuad();
  glColor4ub(1, 128, 254, 200);          cellQuad();
  {
    const GLfloat f[3] = {0.7f, 0.3f, 0.1f};       glColor3fv(f);  cellQuad();
    const GLubyte u[4] = {30, 60, 90, 120};        glColor4ubv(u); cellQuad();
    const GLdouble d[4] = {0.0, 0.33, 0.66, 1.0};  glColor4dv(d);  cellQuad();
    const GLint i[3] = {2147483647, 0, 1073741823}; glColor3iv(i); cellQuad();
    const GLbyte b[3] = {-128, 0, 127};            glColor3bv(b);  cellQuad();
  }
  glEnd();
}

// Degenerate input: repeated and collinear vertices, a zero-height quad, two-vertex polygon and
// fan, and a polygon whose first three vertices are collinear (the rest must still draw).
CONF_CASE(prim_degenerate, "polygon-modes", 64, 48) {
  pixelOrtho(64, 48);
  const V rep[] = {{5, 5}, {5, 5}, {20, 20}, {30, 5}, {40, 5}, {50, 5}};
  prim(GL_TRIANGLES, rep, 6);
  const V flatQuad[] = {{2, 30}, {20, 30}, {20, 30}, {2, 30}};
  prim(GL_QUADS, flatQuad, 4);
  const V two[] = {{10, 40}, {50, 44}};
  prim(GL_POLYGON, two, 2);
  prim(GL_TRIANGLE_FAN, two, 2);
  const V coll[] = {{30, 12}, {40, 12}, {50, 12}, {58, 28}, {44, 40}, {30, 30}};
  prim(GL_POLYGON, coll, 6);
  const V strip[] = {{4, 24}, {4, 24}, {12, 14}, {26, 24}, {26, 24}, {28, 14}};
  prim(GL_TRIANGLE_STRIP, strip, 6, 0, 3);
}

// ---------------------------------------------------------------------------------------------
// provoking-vertex

// GL_TRIANGLES flat vs smooth: each flat triangle takes its last (third) vertex's colour.
CONF_CASE(pv_triangles, "provoking-vertex polygon-modes", 96, 48) {
  pixelOrtho(96, 48);
  const V v[] = {{2, 2}, {44, 4}, {10, 44}, {46, 10}, {40, 46}, {16, 40}};
  smoothAndFlat(GL_TRIANGLES, v, 6, 48);
}

// GL_TRIANGLE_STRIP flat vs smooth: triangle i takes vertex i + 2.
CONF_CASE(pv_triangle_strip, "provoking-vertex polygon-modes", 96, 48) {
  pixelOrtho(96, 48);
  const V v[] = {{2, 4}, {4, 44}, {14, 2}, {18, 46}, {28, 6}, {32, 42}, {44, 2}, {46, 46}};
  smoothAndFlat(GL_TRIANGLE_STRIP, v, 8, 48);
}

// GL_TRIANGLE_FAN flat vs smooth: triangle i takes vertex i + 2, never the hub.
CONF_CASE(pv_triangle_fan, "provoking-vertex polygon-modes", 96, 48) {
  pixelOrtho(96, 48);
  const V v[] = {{22, 22}, {2, 2}, {24, 2}, {46, 10}, {44, 40}, {22, 46}, {2, 34}, {2, 2}};
  smoothAndFlat(GL_TRIANGLE_FAN, v, 8, 48);
}

// GL_QUADS flat vs smooth: which vertex a whole flat quad takes (both of its triangles).
CONF_CASE(pv_quads, "provoking-vertex polygon-modes", 96, 48) {
  pixelOrtho(96, 48);
  const V v[] = {{2, 2}, {22, 2}, {22, 22}, {2, 22},  {26, 4}, {46, 2}, {44, 20}, {24, 24},
                 {4, 26}, {44, 26}, {40, 46}, {8, 46}};
  smoothAndFlat(GL_QUADS, v, 12, 48);
}

// GL_QUAD_STRIP flat vs smooth: quad i takes vertex 2i + 3.
CONF_CASE(pv_quad_strip, "provoking-vertex polygon-modes", 96, 48) {
  pixelOrtho(96, 48);
  const V v[] = {{2, 2}, {2, 46}, {16, 4}, {14, 42}, {30, 2}, {32, 46}, {46, 6}, {44, 44}};
  smoothAndFlat(GL_QUAD_STRIP, v, 8, 48);
}

// GL_POLYGON flat vs smooth: the whole flat polygon takes one vertex's colour (the first on
// the reference, unlike every other mode).
CONF_CASE(pv_polygon, "provoking-vertex polygon-modes", 96, 48) {
  pixelOrtho(96, 48);
  const V v[] = {{14, 2}, {34, 2}, {46, 18}, {40, 40}, {20, 46}, {4, 30}};
  smoothAndFlat(GL_POLYGON, v, 6, 48);
  // A second, small polygon starting with a different palette entry.
  glShadeModel(GL_FLAT);
  const V w[] = {{86, 40}, {94, 44}, {90, 47}, {80, 46}};
  prim(GL_POLYGON, w, 4, 0, 5);
}

// Flat primitives whose provoking vertex lies outside the view volume: the clipped pieces keep
// that vertex's colour (triangle, strip, quad, polygon).
CONF_CASE(pv_clipped_provoking, "provoking-vertex clip", 64, 64) {
  pixelOrtho(64, 64);
  glShadeModel(GL_FLAT);
  const V tri[] = {{4, 4}, {28, 6}, {-30, 30}};
  prim(GL_TRIANGLES, tri, 3, 0, 0);
  const V strip[] = {{36, 4}, {60, 4}, {44, -20}, {70, 30}};
  prim(GL_TRIANGLE_STRIP, strip, 4, 0, 4);
  const V quad[] = {{4, 36}, {30, 34}, {30, 90}, {4, 60}};
  prim(GL_QUADS, quad, 4, 0, 6);
  const V poly[] = {{90, 50}, {36, 60}, {36, 36}, {60, 34}};
  prim(GL_POLYGON, poly, 4, 0, 8);
}

// Switching glShadeModel between primitives and changing the colour between vertices of a flat
// triangle: only the colour current at the provoking vertex counts.
CONF_CASE(pv_shade_model_switch, "provoking-vertex", 80, 32) {
  pixelOrtho(80, 32);
  const V v[] = {{2, 2}, {18, 2}, {10, 30}};
  for (int i = 0; i < 4; ++i) {
    glShadeModel(i % 2 ? GL_FLAT : GL_SMOOTH);
    prim(GL_TRIANGLES, v, 3, 16.0f * i, 3 * i);
  }
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex2f(66, 2);
  glColor3f(0, 1, 0); glVertex2f(78, 2);
  glColor3f(0, 0, 1); glColor3f(1, 1, 0); glVertex2f(72, 30);  // last colour set wins
  glEnd();
}
