// conformance/cases/polymode_basic.cpp — glPolygonMode LINE and POINT (GL 1.5 §3.5.4) as the
// reference's unfilled stage draws them (/work/briefs/lines_points_findings.md §7): every
// polygon primitive's own decomposition (quads split v1-v3 with the diagonal never drawn,
// polygons as (v_{i+1}, v_{i+2}, v0), strips and fans with their interior edges), per-face
// modes with culling, flat shading by the primitive's provoking vertex, wide edges and points,
// polygon offset of lines (hidden-line removal over a filled pass) and points, two-sided
// lighting's colour choice, and clipped polygons.
#include <cmath>
#include <cstdio>

#include "CaseUtil.h"

namespace {

void shapes(float ox, float oy) {
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(ox + 2.5f, oy + 2.5f);
  glColor3f(0, 1, 0);
  glVertex2f(ox + 20.0f, oy + 4.25f);
  glColor3f(0, 0, 1);
  glVertex2f(ox + 9.5f, oy + 19.5f);
  glEnd();
  glBegin(GL_QUADS);
  glColor3f(1, 1, 0);
  glVertex2f(ox + 24.5f, oy + 2.5f);
  glColor3f(0, 1, 1);
  glVertex2f(ox + 42.0f, oy + 3.0f);
  glColor3f(1, 0, 1);
  glVertex2f(ox + 40.5f, oy + 19.5f);
  glColor3f(1, 1, 1);
  glVertex2f(ox + 26.0f, oy + 17.0f);
  glEnd();
  glBegin(GL_POLYGON);
  for (int i = 0; i < 6; ++i) {
    const float a = float(i) * 1.0472f;
    glColor3f(0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a), float(i) / 5.0f);
    glVertex2f(ox + 54.5f + 8.7f * std::cos(a), oy + 11.5f + 8.7f * std::sin(a));
  }
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 6; ++i) {
    glColor3f(float(i & 1), 0.5f, float(i) / 5.0f);
    glVertex2f(ox + 2.5f + float(i / 2) * 9.0f, oy + 24.5f + float(i & 1) * 12.0f);
  }
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1);
  glVertex2f(ox + 42.5f, oy + 30.5f);
  for (int i = 0; i < 5; ++i) {
    const float a = float(i) * 0.7f;
    glColor3f(float(i) / 4.0f, 1.0f - float(i) / 4.0f, 0.5f);
    glVertex2f(ox + 42.5f + 11.0f * std::cos(a), oy + 30.5f + 9.0f * std::sin(a));
  }
  glEnd();
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i < 6; ++i) {
    glColor3f(0.3f + float(i) * 0.1f, float(i & 1), 0.8f);
    glVertex2f(ox + 58.0f + float(i & 1) * 10.0f, oy + 24.5f + float(i / 2) * 6.0f);
  }
  glEnd();
}

}  // namespace

CONF_CASE(polymode_line_primitives, "polygon-mode lines", 80, 48) {
  conf::pixelOrtho(80, 48);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  shapes(0, 0);
  GLint m[2];
  glGetIntegerv(GL_POLYGON_MODE, m);
  conf::record("mode_front", m[0]);
  conf::record("mode_back", m[1]);
}

CONF_CASE(polymode_point_primitives, "polygon-mode points", 80, 48) {
  conf::pixelOrtho(80, 48);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glPointSize(2.0f);
  shapes(0, 0);
}

// Flat shading, wide edges, per-face modes with culling.
CONF_CASE(polymode_faces_flat_wide, "polygon-mode lines cull", 80, 96) {
  conf::pixelOrtho(80, 96);
  glShadeModel(GL_FLAT);
  glLineWidth(2.0f);
  glPolygonMode(GL_FRONT, GL_LINE);
  glPolygonMode(GL_BACK, GL_POINT);
  glPointSize(3.0f);
  shapes(0, 0);
  glFrontFace(GL_CW);  // the same shapes now back-facing
  shapes(0, 48);
  glFrontFace(GL_CCW);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glBegin(GL_TRIANGLES);  // one of each winding: only the back one is drawn
  glColor3f(1, 1, 1);
  glVertex2f(70, 60);
  glVertex2f(78, 62);
  glVertex2f(74, 70);
  glVertex2f(70, 75);
  glVertex2f(74, 85);
  glVertex2f(78, 77);
  glEnd();
}

// Hidden-line removal: a filled pass with depth, then the edges offset towards the eye.
CONF_CASE(polymode_offset_hidden_line, "polygon-mode polygon-offset lines depth", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1.5, 8);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0, 0, -4);
  glRotatef(35, 1, 0.6f, 0.2f);
  glEnable(GL_DEPTH_TEST);
  auto cube = [] {
    static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    glBegin(GL_QUADS);
    for (const auto& q : f)
      for (int k : q) glVertex3fv(v[k]);
    glEnd();
  };
  glColor3f(0.2f, 0.2f, 0.3f);
  cube();
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonOffset(-1.0f, -1.0f);
  glColor3f(1, 1, 0.6f);
  cube();
  glDisable(GL_POLYGON_OFFSET_LINE);
  glTranslatef(0.3f, 0.2f, 0.1f);  // a second cube without offset: its edges partly hidden
  glColor3f(0.4f, 1, 0.4f);
  cube();
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  glEnable(GL_POLYGON_OFFSET_POINT);
  glPolygonOffset(2.0f, 3.0f);
  glPointSize(3.0f);
  glColor3f(1, 0.3f, 0.3f);
  cube();
  GLfloat fu[2];
  glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &fu[0]);
  glGetFloatv(GL_POLYGON_OFFSET_UNITS, &fu[1]);
  conf::record("factor", fu[0]);
  conf::record("units", fu[1]);
  conf::record("offset_point_enabled", glIsEnabled(GL_POLYGON_OFFSET_POINT));
}

// Two-sided lighting picks the colour per decomposed triangle's face; clipped polygons.
CONF_CASE(polymode_twoside_clipped, "polygon-mode two-side clip lines", 64, 64) {
  conf::pixelOrtho(64, 64);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLfloat front[4] = {1, 0.3f, 0.2f, 1}, back[4] = {0.2f, 0.4f, 1, 1};
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
  glNormal3f(0, 0, 1);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glBegin(GL_QUADS);  // counter-clockwise, then clockwise
  glVertex2f(4, 4);
  glVertex2f(28, 6);
  glVertex2f(26, 28);
  glVertex2f(6, 24);
  glVertex2f(36, 4);
  glVertex2f(38, 28);
  glVertex2f(60, 26);
  glVertex2f(58, 6);
  glEnd();
  glDisable(GL_LIGHTING);
  glBegin(GL_POLYGON);  // partly outside the left and top edges
  glColor3f(1, 1, 0);
  glVertex2f(-10, 40);
  glColor3f(0, 1, 1);
  glVertex2f(30, 36);
  glColor3f(1, 0, 1);
  glVertex2f(34, 75);
  glColor3f(1, 1, 1);
  glVertex2f(-6, 70);
  glEnd();
}


// GL_POLYGON_OFFSET_FILL: units (two z24 steps each on the reference), slope factor, negative
// values, each scene tested against the previous one's depth (LEQUAL), so an offset drawn
// behind or in front shows. (The stored z24 values are recorded by polymode_offset_fill_values.)
CONF_CASE(polymode_offset_fill_depth, "polygon-offset depth", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1.5, 8);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glEnable(GL_POLYGON_OFFSET_FILL);
  const float offs[][2] = {{0, 0}, {0, 40}, {0, -30}, {1, 0}, {2.5f, -4}, {-1.5f, 40}};
  for (int o = 0; o < 6; ++o) {
    glPolygonOffset(offs[o][0], offs[o][1]);
    glBegin(GL_TRIANGLES);
    glColor3f(0.2f * float(o), 1, 0.5f);
    glVertex3f(-2.5f, -2.0f, -2.0f);
    glVertex3f(2.0f, -1.5f, -4.5f);
    glVertex3f(0.3f, 2.5f, -7.5f);
    glVertex3f(-2.0f, 2.0f, -2.2f);  // clockwise, nearly facing
    glVertex3f(-1.0f, 2.5f, -2.3f);
    glVertex3f(-1.5f, 0.5f, -2.1f);
    glEnd();
  }
  // Decal: coplanar quads, the second pulled forward, LESS.
  glClear(GL_DEPTH_BUFFER_BIT);
  glDepthFunc(GL_LESS);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glBegin(GL_QUADS);
  glColor3f(0.3f, 0.3f, 0.3f);
  glVertex3f(-2, -2, -3);
  glVertex3f(2, -2, -5);
  glVertex3f(2, 2, -5);
  glVertex3f(-2, 2, -3);
  glEnd();
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1, -1);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0.2f, 0.2f);
  glVertex3f(-1, -1, -3.5f);
  glVertex3f(1, -1, -4.5f);
  glVertex3f(0, 1.5f, -4.5f);
  glEnd();
  conf::record("fill_enabled", glIsEnabled(GL_POLYGON_OFFSET_FILL));
}

// Polygon offset of LINE edges by slope only (factor, no units) over a filled, tilted quad, then
// unoffset edges in front. (Line stipple on LINE-mode edges: polymode_stipple.cpp.)
CONF_CASE(polymode_offset_slope_lines, "polygon-mode polygon-offset lines depth", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1.5, 8);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_QUADS);
  glColor3f(0.25f, 0.25f, 0.4f);
  glVertex3f(-2.5f, -2.0f, -2.5f);
  glVertex3f(2.5f, -2.0f, -6.0f);
  glVertex3f(2.0f, 2.5f, -6.5f);
  glVertex3f(-2.0f, 2.0f, -2.5f);
  glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonOffset(-1.5f, 0.0f);
  glBegin(GL_QUADS);
  glColor3f(1, 1, 0.5f);
  glVertex3f(-2.5f, -2.0f, -2.5f);
  glVertex3f(2.5f, -2.0f, -6.0f);
  glVertex3f(2.0f, 2.5f, -6.5f);
  glVertex3f(-2.0f, 2.0f, -2.5f);
  glEnd();
  glDisable(GL_POLYGON_OFFSET_LINE);
  glBegin(GL_TRIANGLES);
  glColor3f(0.5f, 1, 0.5f);
  glVertex3f(-0.6f, -0.6f, -2.0f);
  glVertex3f(0.6f, -0.5f, -2.0f);
  glVertex3f(0.0f, 0.7f, -2.0f);
  glColor3f(1, 0.5f, 0.5f);
  glVertex3f(-0.9f, 0.6f, -2.2f);
  glVertex3f(-0.3f, 0.7f, -2.2f);
  glVertex3f(-0.6f, 0.95f, -2.2f);
  glEnd();
}

// GL_POLYGON_OFFSET_FILL, the stored z24 values: 36 triangles with arbitrary window vertices, one
// per (factor, units) pair, each drawn alone on a cleared depth buffer with ALWAYS; the sum and
// count of its stored depths are recorded (any one-unit difference changes the sum). The
// reference adds the offset to each fragment's interpolated z (Rasterizer.cpp
// llvmpipeFillOffset); offsetting the plane's constant misses about 23 % of these fragments.
CONF_CASE(polymode_offset_fill_values, "polygon-offset depth", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 64, 0, 64, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glEnable(GL_POLYGON_OFFSET_FILL);
  const float factors[] = {0, 1, 2, -1, 0.5f, 4}, units[] = {0, 1, 2, -3, 4, 1.5f};
  unsigned r = 12345;
  auto next = [&r] {
    r = r * 1103515245u + 12345u;
    return float(r >> 8) / 16777216.0f;
  };
  static GLuint d[64 * 64];
  for (int t = 0; t < 36; ++t) {
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glPolygonOffset(factors[t % 6], units[t / 6]);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    for (int v = 0; v < 3; ++v) {
      const float x = next() * 64.0f, y = next() * 64.0f, z = next() * 1.8f - 0.9f;
      glVertex3f(x, y, z);
    }
    glEnd();
    glReadPixels(0, 0, 64, 64, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, d);
    static GLubyte c[64 * 64 * 4];
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, c);
    double sum = 0, n = 0;
    for (int i = 0; i < 64 * 64; ++i)
      if (c[4 * i] == 255) sum += double(d[i] >> 8), n += 1;
    char k[24];
    std::snprintf(k, sizeof k, "sum%d", t);
    conf::record(k, sum);
    std::snprintf(k, sizeof k, "n%d", t);
    conf::record(k, n);
  }
  glClearDepth(1);
  // Show the last scene's depth: a quad at z = 0.5 through LESS where the triangle is behind it.
  glDepthFunc(GL_LESS);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glColor3f(0.2f, 0.5f, 0.9f);
  glRectf(0, 0, 64, 64);
}
