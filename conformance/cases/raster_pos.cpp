// conformance/cases/raster_pos.cpp — the current raster position (GL 1.5 §2.13) compared value
// by value with the reference: glRasterPos through modelview, projection and viewport (valid
// and invalid points, boundaries, w ≠ 1, an invalid point leaving the rest unchanged), user
// clip planes, the raster colour unlit (unclamped) and lit (positional and directional lights,
// local viewer, separate specular), texture coordinates through texgen and the texture matrix,
// the raster distance, and glWindowPos (always valid, clamped colour, depth range).
#define GL_GLEXT_PROTOTYPES 1  // glWindowPos (GL 1.4) is declared in glext.h on the reference side
#include <cstdio>

#include "CaseUtil.h"
#include <GL/glext.h>

namespace {

int gN = 0;

void recordRaster(const char* tag) {
  GLfloat p[4], c[4], t[4], d;
  GLboolean valid;
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
  glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
  glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, t);
  glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
  glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  char k[64];
  auto rec = [&](const char* what, int i, double v) {
    std::snprintf(k, sizeof k, "%02d_%s_%s%d", gN, tag, what, i);
    conf::record(k, v);
  };
  rec("valid", 0, valid);
  for (int i = 0; i < 4; ++i) rec("pos", i, p[i]);
  for (int i = 0; i < 4; ++i) rec("col", i, c[i]);
  for (int i = 0; i < 4; ++i) rec("tex", i, t[i]);
  rec("dist", 0, d);
  ++gN;
}

// A deterministic pseudo-random float in [a, b).
float rnd(unsigned& s, float a, float b) {
  s = s * 1664525u + 1013904223u;
  return a + (b - a) * float(s >> 8) * (1.0f / 16777216.0f);
}

}  // namespace

CONF_CASE(raster_pos_transform, "raster-pos", 16, 16) {
  gN = 0;
  glViewport(3, 5, 200, 120);
  glDepthRange(0.2, 0.9);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1.5, -0.8, 1, 1, 40);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.3f, -0.2f, -3);
  glRotatef(25, 0.3f, 1, 0.2f);
  {
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    for (int i = 0; i < 16; ++i) {
      char k[16];
      std::snprintf(k, sizeof k, "mv%d", i);
      conf::record(k, m[i]);
    }
  }
  glColor4f(2.0f, -0.5f, 0.25f, 0.75f);  // unclamped in the raster colour
  glTexCoord4f(0.1f, 0.2f, 0.3f, 0.4f);
  unsigned s = 12345;
  for (int i = 0; i < 24; ++i) {
    glRasterPos4f(rnd(s, -4, 4), rnd(s, -4, 4), rnd(s, -30, 3), i % 5 == 0 ? rnd(s, 0.5f, 2) : 1.0f);
    recordRaster("rp");
  }
  glLoadIdentity();
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 200, 0, 120, -1, 1);
  glRasterPos2f(200, 60);  // the right boundary: valid
  recordRaster("edge");
  glRasterPos3f(10, 10, 1.0f);  // the near/far boundary
  recordRaster("edgez");
  glRasterPos2f(200.01f, 60);  // outside: invalid, the rest unchanged
  recordRaster("out");
  glRasterPos2i(17, 33);
  recordRaster("int");
  glRasterPos3d(10.3, 20.7, 0.123456789);
  recordRaster("dbl");
}

CONF_CASE(raster_pos_clip_planes_texgen, "raster-pos texgen", 16, 16) {
  gN = 0;
  glViewport(0, 0, 64, 64);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 64, 0, 64, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const GLdouble plane[4] = {1, 0, 0, -15};  // x >= 15
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  glRasterPos2f(15, 5);  // on the plane: valid
  recordRaster("on");
  glRasterPos2f(14.9f, 5);
  recordRaster("behind");
  glDisable(GL_CLIP_PLANE0);
  // Texgen: object-linear S, eye-linear T, and a texture matrix on top.
  const GLfloat sPlane[4] = {0.1f, 0.02f, 0.3f, 0.5f}, tPlane[4] = {-0.05f, 0.2f, 0.1f, 0.25f};
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, sPlane);
  glTranslatef(2, 3, 0);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  glTexGenfv(GL_T, GL_EYE_PLANE, tPlane);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glRotatef(30, 0, 0, 1);
  glScalef(2, 0.5f, 1);
  glMatrixMode(GL_MODELVIEW);
  glTexCoord4f(0.7f, 0.8f, 0.9f, 1);
  unsigned s = 777;
  for (int i = 0; i < 8; ++i) {
    glRasterPos3f(rnd(s, 0, 60), rnd(s, 0, 60), rnd(s, -0.9f, 0.9f));
    recordRaster("tg");
  }
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
}

CONF_CASE(raster_pos_lit, "raster-pos lighting", 16, 16) {
  gN = 0;
  glViewport(0, 0, 64, 64);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const GLfloat pos0[4] = {1, 2, 3, 0}, pos1[4] = {-2, 1, 1, 1}, dif1[4] = {0.6f, 0.5f, 0.9f, 1};
  const GLfloat spec[4] = {0.8f, 0.8f, 0.6f, 1}, matDif[4] = {0.7f, 0.4f, 0.3f, 0.6f};
  glLightfv(GL_LIGHT0, GL_POSITION, pos0);
  glLightfv(GL_LIGHT1, GL_POSITION, pos1);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, dif1);
  glLightfv(GL_LIGHT1, GL_SPECULAR, spec);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2f);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, matDif);
  glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT, GL_SHININESS, 12);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glNormal3f(0.2f, 0.3f, 0.9f);
  glTranslatef(0, 0, -5);
  glRasterPos3f(0.5f, -0.3f, 0.2f);
  recordRaster("dir");
  glEnable(GL_LIGHT1);
  unsigned s = 4242;
  for (int i = 0; i < 6; ++i) {
    glNormal3f(rnd(s, -1, 1), rnd(s, -1, 1), rnd(s, 0, 1));
    glRasterPos3f(rnd(s, -2, 2), rnd(s, -2, 2), rnd(s, -1, 1));
    recordRaster("pos");
  }
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glRasterPos3f(0.1f, 0.2f, 0.3f);
  recordRaster("local");
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glRasterPos3f(-0.4f, 0.6f, -0.2f);
  recordRaster("separate");
  glDisable(GL_LIGHTING);
}

CONF_CASE(raster_pos_window_pos, "raster-pos", 16, 16) {
  gN = 0;
  glDepthRange(0.25, 0.75);
  glColor4f(1.5f, -0.2f, 0.4f, 0.9f);  // clamped by glWindowPos
  glTexCoord2f(3, 4);
  glWindowPos2i(-5, 100);  // always valid, even outside the window
  recordRaster("wp2i");
  glWindowPos3f(10.25f, 20.75f, 0.5f);
  recordRaster("wp3f");
  glWindowPos3d(1, 2, 1.7);  // z clamped before the depth range
  recordRaster("wp3d");
  glWindowPos2s(7, 8);
  recordRaster("wp2s");
  glBegin(GL_POINTS);
  glWindowPos2f(1, 1);  // inside glBegin/glEnd: INVALID_OPERATION, unchanged
  glEnd();
  conf::record("err_in_begin", glGetError());
  recordRaster("after_err");
  GLint ip[4];
  glWindowPos2f(10.5f, 21.49f);
  glGetIntegerv(GL_CURRENT_RASTER_POSITION, ip);  // rounded
  conf::record("int_x", ip[0]);
  conf::record("int_y", ip[1]);
}

// glRotate's matrix bit for bit (GL 1.5 §2.11.2): general axes, the three coordinate axes in
// both directions (the exact 0s and 1s of the single-axis form), an axis shorter than 1e-4 (no
// change), glRotated, and a product of several rotations; glFrustum and glOrtho for uneven boxes.
CONF_CASE(transform_rotate_matrix_bits, "transform", 8, 8) {
  const float r[][4] = {{25, 0.3f, 1, 0.2f},  {-73.5f, 1, 1, 1},   {190, -0.2f, 0.7f, -3}, {45, 0, 0, 1},
                        {30, 0, 0, -2},       {60, 0, 1, 0},       {-15, 0, -1, 0},        {120, 1, 0, 0},
                        {33, -5, 0, 0},       {10, 1e-5f, 0, 2e-5f}, {0.001f, 3, 4, 5},    {720.5f, 0.5f, -0.5f, 0.1f}};
  int n = 0;
  for (const auto& q : r) {
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(q[0], q[1], q[2], q[3]);
    GLfloat m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    for (int i = 0; i < 16; ++i) {
      char k[24];
      std::snprintf(k, sizeof k, "rot%02d_%d", n, i);
      conf::record(k, m[i]);
    }
    ++n;
  }
  // glFrustum and glOrtho for uneven boxes.
  const double box[][6] = {{-1, 1.5, -0.8, 1, 1, 40}, {-0.3, 0.7, -0.45, 0.2, 0.05, 500}, {3, -2, 1, 7, 0.5, 9.5}};
  for (int b = 0; b < 3; ++b)
    for (int ortho = 0; ortho < 2; ++ortho) {
      glLoadIdentity();
      if (ortho) glOrtho(box[b][0], box[b][1], box[b][2], box[b][3], box[b][4], box[b][5]);
      else glFrustum(box[b][0], box[b][1], box[b][2], box[b][3], box[b][4], box[b][5]);
      GLfloat m[16];
      glGetFloatv(GL_MODELVIEW_MATRIX, m);
      for (int i = 0; i < 16; ++i) {
        char k[24];
        std::snprintf(k, sizeof k, "%s%d_%d", ortho ? "ortho" : "frustum", b, i);
        conf::record(k, m[i]);
      }
    }
  glLoadIdentity();
  glRotated(33.3, 0.1, 0.2, 0.3);
  glRotatef(-12, 1, 0, 0);
  glRotatef(77, 0.5f, 0.5f, 0);
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  for (int i = 0; i < 16; ++i) {
    char k[24];
    std::snprintf(k, sizeof k, "chain_%d", i);
    conf::record(k, m[i]);
  }
}
