// conformance/cases/clip.cpp — view-volume and user clip planes.
//
// Every clipped primitive carries smooth, distinct vertex colours, so the colours at a cut show
// whether the new vertices were interpolated like the reference's (linearly in clip space).
#include "Case.h"

#include <cmath>

namespace {

void project(double l, double r, double b, double t, double n, double f) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(l, r, b, t, n, f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void perspective(double fovy, double aspect, double n, double f) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(fovy, aspect, n, f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

}  // namespace

// A ground plane running from behind the eye to beyond the far plane under gluPerspective: the
// near-plane cut and perspective-correct colours across it.
CONF_CASE(clip_near_perspective, "clip", 128, 96) {
  perspective(60.0, 128.0 / 96.0, 1.0, 30.0);
  gluLookAt(0, 1.5, 0, 0, 1.0, -5, 0, 1, 0);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex3f(-6, 0, 6);
  glColor3f(0, 1, 0); glVertex3f(6, 0, 6);
  glColor3f(0, 0, 1); glVertex3f(6, 0, -40);
  glColor3f(1, 0, 0); glVertex3f(-6, 0, 6);
  glColor3f(0, 0, 1); glVertex3f(6, 0, -40);
  glColor3f(1, 1, 0); glVertex3f(-6, 0, -40);
  glEnd();
  // A vertical triangle whose apex is behind the eye, crossing the near plane sideways.
  glBegin(GL_TRIANGLES);
  glColor3f(0, 1, 1); glVertex3f(-1.5f, 0.2f, -3);
  glColor3f(1, 0, 1); glVertex3f(-0.5f, 2.5f, -6);
  glColor3f(1, 1, 1); glVertex3f(-0.2f, 1.2f, 2);
  glEnd();
}

// Triangles poking out of each side of an orthographic view volume (left, right, bottom, top,
// near, far) and one enclosing the whole volume, clipped on all four sides at once.
CONF_CASE(clip_ortho_every_side, "clip", 64, 64) {
  project(-1, 1, -1, 1, -1, 1);
  glBegin(GL_TRIANGLES);
  // Encloses the whole viewport: an octagon after clipping, dim colours.
  glColor3f(0.3f, 0.0f, 0.0f); glVertex2f(-3.0f, -2.5f);
  glColor3f(0.0f, 0.3f, 0.0f); glVertex2f(3.5f, -2.0f);
  glColor3f(0.0f, 0.0f, 0.3f); glVertex2f(0.2f, 3.0f);
  // Left.
  glColor3f(1, 0, 0); glVertex2f(-1.8f, 0.2f);
  glColor3f(0, 1, 0); glVertex2f(-0.4f, 0.4f);
  glColor3f(0, 0, 1); glVertex2f(-0.6f, 0.9f);
  // Right.
  glColor3f(1, 1, 0); glVertex2f(0.4f, -0.3f);
  glColor3f(0, 1, 1); glVertex2f(1.7f, 0.1f);
  glColor3f(1, 0, 1); glVertex2f(0.5f, 0.5f);
  // Bottom.
  glColor3f(1, 0, 0); glVertex2f(-0.7f, -1.9f);
  glColor3f(1, 1, 1); glVertex2f(-0.1f, -0.5f);
  glColor3f(0, 0, 1); glVertex2f(-0.5f, -0.4f);
  // Top.
  glColor3f(0, 1, 0); glVertex2f(0.6f, 0.7f);
  glColor3f(1, 0.5f, 0); glVertex2f(0.9f, 2.2f);
  glColor3f(0.5f, 0, 1); glVertex2f(0.2f, 0.8f);
  // Near (eye z > 1 is in front of the near plane at -(-1)): z runs from -0.5 to 3.
  glColor3f(1, 1, 1); glVertex3f(-0.3f, -0.9f, -0.5f);
  glColor3f(1, 0, 0); glVertex3f(0.9f, -0.9f, -0.5f);
  glColor3f(0, 0, 1); glVertex3f(0.3f, -0.1f, 3.0f);
  // Far: z runs from 0.5 to -2.5.
  glColor3f(0, 1, 0); glVertex3f(-0.9f, 0.0f, 0.5f);
  glColor3f(1, 1, 0); glVertex3f(-0.1f, 0.0f, 0.5f);
  glColor3f(1, 0, 1); glVertex3f(-0.5f, -0.35f, -2.5f);
  glEnd();
}

// A perspective frustum cut on every side plane and on the far plane by large tilted triangles
// (glFrustum, asymmetric).
CONF_CASE(clip_frustum_sides_far, "clip", 96, 80) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.4, -0.35, 0.45, 1.0, 12.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glBegin(GL_TRIANGLES);
  // Crosses left, right and bottom at depth ~5.
  glColor3f(1, 0, 0); glVertex3f(-9, -6, -5);
  glColor3f(0, 1, 0); glVertex3f(8, -5, -4);
  glColor3f(0, 0, 1); glVertex3f(0.5f, 0.5f, -6);
  // Crosses the far plane.
  glColor3f(1, 1, 0); glVertex3f(-3.0f, -2.0f, -6);
  glColor3f(0, 1, 1); glVertex3f(-3.0f, 2.0f, -6);
  glColor3f(1, 0, 1); glVertex3f(5.0f, 0.0f, -20);
  // Crosses the top plane.
  glColor3f(1, 1, 1); glVertex3f(-2.0f, 1.0f, -4);
  glColor3f(1, 0, 0); glVertex3f(-1.0f, 5.0f, -4);
  glColor3f(0, 0, 1); glVertex3f(-0.5f, 0.5f, -5);
  glEnd();
}

// Six user clip planes at once in eye space, carving a smooth full-viewport quad into a polygon.
CONF_CASE(clip_user_planes_six, "clip", 64, 64) {
  project(-1, 1, -1, 1, -1, 1);
  const GLdouble planes[6][4] = {
      {1, 0, 0, 0.8},    {-1, 0, 0, 0.7},   {0, 1, 0, 0.75},
      {0, -1, 0, 0.85},  {1, 1, 0, 0.9},    {-1, 1, 0, 1.1},
  };
  for (int i = 0; i < 6; ++i) {
    glClipPlane(GL_CLIP_PLANE0 + i, planes[i]);
    glEnable(GL_CLIP_PLANE0 + i);
  }
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex2f(-1, -1);
  glColor3f(0, 1, 0); glVertex2f(1, -1);
  glColor3f(0, 0, 1); glVertex2f(1, 1);
  glColor3f(1, 0, 0); glVertex2f(-1, -1);
  glColor3f(0, 0, 1); glVertex2f(1, 1);
  glColor3f(1, 1, 1); glVertex2f(-1, 1);
  glEnd();
}

// Clip planes are transformed by the modelview current when glClipPlane is called, not at draw
// time; disabling a plane stops it clipping.
CONF_CASE(clip_user_plane_modelview, "clip", 64, 64) {
  project(-1, 1, -1, 1, -1, 1);
  const GLdouble p0[4] = {1, 0, 0, 0};   // x >= 0 in object space ...
  const GLdouble p1[4] = {0, 1, 0, 0};
  const GLdouble p2[4] = {0, -1, 0, 0.5};
  glPushMatrix();
  glTranslatef(-0.3f, 0, 0);
  glRotatef(30, 0, 0, 1);
  glClipPlane(GL_CLIP_PLANE0, p0);       // ... rotated 30 degrees and moved left
  glPopMatrix();
  glPushMatrix();
  glScalef(1, 2, 1);
  glTranslatef(0, -0.4f, 0);
  glClipPlane(GL_CLIP_PLANE3, p1);       // y >= -0.8 in eye space
  glClipPlane(GL_CLIP_PLANE5, p2);       // y <= 0.2 in eye space (disabled below)
  glPopMatrix();
  glEnable(GL_CLIP_PLANE0);
  glEnable(GL_CLIP_PLANE3);
  glEnable(GL_CLIP_PLANE5);
  glDisable(GL_CLIP_PLANE5);
  glTranslatef(0.1f, 0.05f, 0);          // moving the geometry does not move the planes
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1); glVertex2f(0, 0);
  glColor3f(1, 0, 0); glVertex2f(-0.95f, -0.95f);
  glColor3f(0, 1, 0); glVertex2f(0.85f, -0.95f);
  glColor3f(0, 0, 1); glVertex2f(0.85f, 0.85f);
  glColor3f(1, 1, 0); glVertex2f(-0.95f, 0.85f);
  glColor3f(1, 0, 0); glVertex2f(-0.95f, -0.95f);
  glEnd();
}

// A user plane cutting a perspective ground plane at a fixed eye-space depth, combined with the
// near plane.
CONF_CASE(clip_user_plane_perspective, "clip", 96, 72) {
  perspective(55.0, 96.0 / 72.0, 0.5, 40.0);
  const GLdouble farCut[4] = {0, 0, 1, 9};  // eye space (identity modelview): keep eye z >= -9
  glClipPlane(GL_CLIP_PLANE1, farCut);
  glEnable(GL_CLIP_PLANE1);
  gluLookAt(1.0, 2.0, 3.0, 0.0, 0.0, -4.0, 0.0, 1.0, 0.0);
  const GLdouble diag[4] = {1, 0, 0.5, 2};   // world space: x + z/2 >= -2
  glClipPlane(GL_CLIP_PLANE2, diag);
  glEnable(GL_CLIP_PLANE2);
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0); glVertex3f(-10, 0, 3);
  glColor3f(0, 1, 0); glVertex3f(10, 0, 3);
  glColor3f(0, 0, 1); glVertex3f(10, 0, -30);
  glColor3f(1, 1, 1); glVertex3f(-10, 0, -30);
  glEnd();
}

// Vertices at +-10^6 in a pixel-space ortho: the clipped remains of enormous triangles, smooth
// colours interpolated across the cut, and triangles entirely outside in z drawing nothing.
CONF_CASE(clip_huge_coords, "clip", 64, 64) {
  project(0, 64, 0, 64, -1, 1);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex2f(-1e6f, 10);
  glColor3f(0, 1, 0); glVertex2f(1e6f, 22);
  glColor3f(0, 0, 1); glVertex2f(32, 60);
  // One vertex a million pixels up: nearly vertical edges.
  glColor3f(1, 1, 0); glVertex2f(8, 2);
  glColor3f(0, 1, 1); glVertex2f(24, 3);
  glColor3f(1, 0, 1); glVertex2f(15, 1e6f);
  // One a million pixels down-right.
  glColor3f(1, 1, 1); glVertex2f(44, 62);
  glColor3f(0, 0, 1); glVertex2f(60, 50);
  glColor3f(1, 0, 0); glVertex2f(1e6f, -1e6f);
  // Entirely beyond near/far: nothing.
  glColor3f(1, 1, 1); glVertex3f(5, 5, 1e6f); glVertex3f(60, 5, 1e6f); glVertex3f(30, 60, 1e6f);
  glVertex3f(5, 5, -1e6f); glVertex3f(60, 5, -1e6f); glVertex3f(30, 60, -1e6f);
  glEnd();
}

// Homogeneous vertices with w near 0, w = 0 and w < 0 (glVertex4f): clipping in clip space,
// where an all-negative-w triangle is rejected although its divided coordinates are on screen.
CONF_CASE(clip_w_near_zero, "clip", 64, 64) {
  project(-1, 1, -1, 1, -1, 1);
  glBegin(GL_TRIANGLES);
  // Third vertex at w = 1e-6: its direction shoots far up and right.
  glColor3f(1, 0, 0); glVertex4f(-0.9f, -0.9f, 0, 1);
  glColor3f(0, 1, 0); glVertex4f(-0.2f, -0.9f, 0, 1);
  glColor3f(0, 0, 1); glVertex4f(0.3e-6f, 0.5e-6f, 0, 1e-6f);
  // A vertex at infinity (w = 0).
  glColor3f(1, 1, 0); glVertex4f(0.1f, -0.8f, 0, 1);
  glColor3f(0, 1, 1); glVertex4f(0.8f, -0.6f, 0, 1);
  glColor3f(1, 0, 1); glVertex4f(0.2f, 1.0f, 0, 0);
  // One vertex with negative w.
  glColor3f(1, 1, 1); glVertex4f(-0.9f, 0.2f, 0, 1);
  glColor3f(1, 0, 0); glVertex4f(-0.3f, 0.3f, 0, 1);
  glColor3f(0, 0, 1); glVertex4f(0.2f, -0.5f, 0, -0.5f);
  // All w negative: the same triangle divides to on-screen points, but it is clipped away.
  glColor3f(1, 1, 1);
  glVertex4f(0.3f, 0.5f, 0, -1); glVertex4f(0.9f, 0.5f, 0, -1); glVertex4f(0.6f, 0.95f, 0, -1);
  // Scaled w (same shape as a w = 1 triangle at 1/4 scale of w): drawn.
  glColor3f(0, 1, 0); glVertex4f(-0.3f, 0.7f, 0, 0.5f);
  glColor3f(1, 0, 0); glVertex4f(0.1f, 0.3f, 0, 0.5f);
  glColor3f(0, 0, 1); glVertex4f(0.05f, 0.9f, 0, 2.0f);
  glEnd();
}

// A GL_POLYGON clipped by the view volume and two user planes into many pieces of one polygon,
// with a rotated ortho projection.
CONF_CASE(clip_polygon_many_planes, "clip", 80, 60) {
  project(-1.6, 1.6, -1.2, 1.2, -1, 1);
  const GLdouble a[4] = {0.3, 1, 0, 0.6};
  const GLdouble b[4] = {-1, 0.2, 0, 0.9};
  glClipPlane(GL_CLIP_PLANE0, a);
  glClipPlane(GL_CLIP_PLANE4, b);
  glEnable(GL_CLIP_PLANE0);
  glEnable(GL_CLIP_PLANE4);
  glRotatef(20, 0, 0, 1);
  glBegin(GL_POLYGON);
  const float c[8][3] = {{1, 0, 0}, {1, 0.5f, 0}, {1, 1, 0}, {0, 1, 0},
                         {0, 1, 1}, {0, 0, 1},    {0.5f, 0, 1}, {1, 1, 1}};
  for (int i = 0; i < 8; ++i) {
    const double ang = i * 0.785398163397448;  // 45 degrees
    glColor3fv(c[i]);
    glVertex3d(1.9 * std::cos(ang), 1.5 * std::sin(ang), 0.0);
  }
  glEnd();
}

// An extreme perspective (near 0.001, far 1e5, 90 degrees): a floor triangle from just beyond
// the near plane to far away, and a triangle in front of it, depth-tested.
CONF_CASE(clip_extreme_near_far, "clip depth", 96, 64) {
  perspective(90.0, 1.5, 0.001, 1e5);
  glEnable(GL_DEPTH_TEST);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0); glVertex3f(-1, -0.5f, -0.0005f);
  glColor3f(0, 1, 0); glVertex3f(1, -0.5f, -0.0005f);
  glColor3f(0, 0, 1); glVertex3f(0, -0.5f, -5e4f);
  glColor3f(1, 1, 0); glVertex3f(-3, -2, -3);
  glColor3f(0, 1, 1); glVertex3f(3, -1, -3.5f);
  glColor3f(1, 0, 1); glVertex3f(0, 3, -2.5f);
  glEnd();
}
