// conformance/cases/lines_basic.cpp — aliased lines (GL 1.5 §3.4) as the reference draws them
// (/work/briefs/lines_points_findings.md §1-3, 8): slopes around the circle incl. 45°, endpoints
// at pixel centres, on pixel edges and in between, both directions; strips and loops (incl. a
// 2-vertex loop); smooth and flat colour; depth-tested crossings; texture coordinates along lines,
// affine and perspective; clipping against the view volume.
#include <cmath>

#include "CaseUtil.h"

namespace {

void seg(float x0, float y0, float x1, float y1) {
  glVertex2f(x0, y0);
  glVertex2f(x1, y1);
}

// A ring of lines from (cx, cy): every 7.5°, alternately outward and inward.
void ring(float cx, float cy, float r, float r0) {
  glBegin(GL_LINES);
  for (int i = 0; i < 48; ++i) {
    const float a = float(i) * 3.14159265f / 24.0f;
    const float c = std::cos(a), s = std::sin(a);
    glColor3f(0.5f + 0.5f * c, 0.5f + 0.5f * s, float(i % 3) / 2.0f);
    if (i & 1) seg(cx + r0 * c, cy + r0 * s, cx + r * c, cy + r * s);
    else seg(cx + r * c, cy + r * s, cx + r0 * c, cy + r0 * s);
  }
  glEnd();
}

}  // namespace

// Slopes all around, from centres, edges and fractional positions; exact 45° and axis lines.
CONF_CASE(lines_basic_slopes, "lines primitives", 96, 96) {
  conf::pixelOrtho(96, 96);
  ring(24.5f, 24.5f, 22.0f, 3.0f);  // pixel centre
  ring(72.0f, 24.0f, 21.0f, 2.0f);  // pixel corner
  ring(24.3f, 71.8f, 20.6f, 2.5f);  // fractional
  glBegin(GL_LINES);
  glColor3f(1, 1, 1);
  seg(50.5f, 50.5f, 60.5f, 60.5f);  // 45° centre to centre, both directions
  seg(62.5f, 60.5f, 52.5f, 50.5f);
  seg(50.0f, 70.0f, 60.0f, 80.0f);  // 45° corner to corner
  seg(64.0f, 80.0f, 54.0f, 70.0f);
  seg(66.5f, 50.5f, 76.5f, 50.5f);  // horizontal: right, left
  seg(76.5f, 52.5f, 66.5f, 52.5f);
  seg(66.0f, 55.0f, 76.0f, 55.0f);  // on pixel edges
  seg(76.0f, 57.0f, 66.0f, 57.0f);
  seg(80.5f, 50.5f, 80.5f, 60.5f);  // vertical: up, down, on edges
  seg(82.5f, 60.5f, 82.5f, 50.5f);
  seg(85.0f, 50.0f, 85.0f, 60.0f);
  seg(88.0f, 60.0f, 88.0f, 50.0f);
  seg(66.25f, 62.75f, 90.75f, 64.25f);  // shallow, fractional
  seg(90.4f, 67.6f, 66.6f, 65.1f);
  seg(70.5f, 70.5f, 70.5f, 70.5f);  // zero length: nothing
  seg(72.2f, 70.2f, 72.7f, 70.6f);  // sub-pixel
  seg(74.9f, 70.1f, 75.1f, 71.9f);
  glEnd();
}

// Strips and loops share vertices; flat shading takes the last vertex of each segment.
CONF_CASE(lines_basic_strips_loops, "lines primitives", 96, 64) {
  conf::pixelOrtho(96, 64);
  for (int flat = 0; flat < 2; ++flat) {
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    const float oy = flat ? 32.0f : 0.0f;
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 7; ++i) {
      glColor3f(float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1) * 0.5f + 0.5f);
      glVertex2f(3.5f + float(i) * 4.3f, oy + 4.5f + float((i * 7) % 5) * 5.1f);
    }
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 0, 0);
    glVertex2f(40.5f, oy + 4.5f);
    glColor3f(0, 1, 0);
    glVertex2f(60.25f, oy + 6.75f);
    glColor3f(0, 0, 1);
    glVertex2f(55.0f, oy + 27.0f);
    glColor3f(1, 1, 0);
    glVertex2f(42.0f, oy + 22.0f);
    glEnd();
    glBegin(GL_LINE_LOOP);  // two vertices: v0->v1 then v1->v0
    glColor3f(1, 0.5f, 0);
    glVertex2f(66.3f, oy + 4.2f);
    glColor3f(0, 0.5f, 1);
    glVertex2f(90.6f, oy + 14.9f);
    glEnd();
    glBegin(GL_LINE_STRIP);  // sharp turns
    glColor3f(0.8f, 0.8f, 0.8f);
    glVertex2f(66.5f, oy + 20.5f);
    glColor3f(0.2f, 0.9f, 0.4f);
    glVertex2f(90.5f, oy + 22.5f);
    glColor3f(0.9f, 0.2f, 0.4f);
    glVertex2f(67.5f, oy + 24.5f);
    glColor3f(0.3f, 0.3f, 0.9f);
    glVertex2f(89.0f, oy + 29.0f);
    glEnd();
    glBegin(GL_LINES);  // an odd vertex is ignored
    glVertex2f(2, oy + 30);
    glVertex2f(30, oy + 29);
    glVertex2f(5, oy + 10);
    glEnd();
  }
}

// Depth: lines at different depths crossing each other and a triangle, LESS and LEQUAL.
CONF_CASE(lines_basic_depth, "lines primitives depth", 64, 64) {
  conf::pixelOrtho(64, 64);
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_TRIANGLES);
  glColor3f(0.2f, 0.2f, 0.6f);
  glVertex3f(4, 4, 0.1f);
  glVertex3f(60, 10, -0.3f);
  glVertex3f(30, 60, 0.4f);
  glEnd();
  glBegin(GL_LINES);
  for (int i = 0; i < 12; ++i) {
    const float t = float(i) / 11.0f;
    glColor3f(1, t, 0);
    glVertex3f(2.5f + float(i) * 5.0f, 1.5f, -0.9f + 1.8f * t);
    glColor3f(0, t, 1);
    glVertex3f(61.5f - float(i) * 4.1f, 62.5f, 0.9f - 1.8f * t);
  }
  glEnd();
  glDepthFunc(GL_LEQUAL);
  glBegin(GL_LINE_STRIP);
  glColor3f(1, 1, 1);
  for (int i = 0; i < 6; ++i) glVertex3f(3.3f + float(i) * 11.0f, 30.5f + float(i % 2) * 6.0f, float(i) * 0.3f - 0.8f);
  glEnd();
}

// Texture coordinates along lines (NEAREST, so the texel index shows the coordinate), affine and
// with a perspective projection.
CONF_CASE(lines_basic_textured, "lines primitives texture", 96, 64) {
  GLubyte tex[16 * 16 * 4];
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      GLubyte* p = tex + (y * 16 + x) * 4;
      p[0] = GLubyte(x * 16 + 8);
      p[1] = GLubyte(y * 16 + 8);
      p[2] = GLubyte(((x ^ y) & 1) * 255);
      p[3] = 255;
    }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  conf::pixelOrtho(96, 64);
  glBegin(GL_LINES);
  for (int i = 0; i < 10; ++i) {
    glTexCoord2f(0.0f, float(i) / 10.0f);
    glVertex2f(2.5f, 2.5f + float(i) * 3.0f);
    glTexCoord2f(1.0f, 1.0f - float(i) / 10.0f);
    glVertex2f(45.5f + float(i) * 0.7f, 4.0f + float(i) * 2.6f);
  }
  glTexCoord2f(0.1f, 0.0f);
  glVertex2f(50.5f, 2.5f);
  glTexCoord2f(0.9f, 1.0f);
  glVertex2f(52.5f, 30.5f);
  glEnd();
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glViewport(0, 32, 96, 32);
  glFrustum(-1, 1, -0.5, 0.5, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_LINES);
  for (int i = 0; i < 8; ++i) {
    const float x = -2.0f + float(i) * 0.55f;
    glTexCoord2f(0, 0);
    glVertex3f(x, -1.0f, -1.5f);
    glTexCoord2f(1, 1);
    glVertex3f(x + 0.4f, 1.0f, -6.0f);
  }
  glTexCoord2f(0, 0.5f);
  glVertex3f(-3, 0.2f, -2);
  glTexCoord2f(1, 0.5f);
  glVertex3f(3, -0.1f, -9);
  glEnd();
}

// Clipping: lines leaving every side of the view volume, incl. near and far, under a perspective
// projection; a viewport smaller than the buffer (pixels outside it are not clipped away for the
// part of a wide line's width, but the geometry is).
CONF_CASE(lines_basic_clipped, "lines primitives clip", 80, 64) {
  glViewport(8, 8, 64, 48);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -0.75, 0.75, 1, 8);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_LINES);
  for (int i = 0; i < 24; ++i) {
    const float a = float(i) * 0.2618f;
    glColor3f(0.5f + 0.5f * std::cos(a), 0.5f + 0.5f * std::sin(a), 0.5f);
    glVertex3f(0.1f * std::cos(a), 0.1f * std::sin(a), -2.0f);
    glColor3f(0.5f - 0.5f * std::cos(a), 0.2f, 0.5f - 0.5f * std::sin(a));
    glVertex3f(6.0f * std::cos(a), 4.0f * std::sin(a), -1.5f - float(i % 4) * 2.5f);
  }
  glColor3f(1, 1, 1);
  glVertex3f(-0.5f, 0.3f, 0.5f);  // through the near plane
  glVertex3f(0.6f, -0.2f, -3.0f);
  glVertex3f(-0.5f, -0.4f, -3.0f);  // through the far plane
  glVertex3f(0.4f, -0.5f, -12.0f);
  glVertex3f(-9.0f, 0.0f, -2.0f);  // wholly outside
  glVertex3f(-5.0f, 1.0f, -2.0f);
  glEnd();
  glLineWidth(5.0f);
  glBegin(GL_LINE_STRIP);
  glColor3f(1, 0.5f, 0);
  glVertex3f(-3.0f, 1.48f, -2.0f);
  glVertex3f(3.0f, 1.45f, -2.0f);
  glVertex3f(1.95f, -3.0f, -2.0f);
  glEnd();
}
