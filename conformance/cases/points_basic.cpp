// conformance/cases/points_basic.cpp — aliased points (GL 1.5 §3.3) as the reference draws
// them (/work/briefs/lines_points_findings.md §6, 8): the legacy whole-pixel squares for sizes
// 0.1 to 10 at pixel centres, corners and fractional positions, clipping by the centre only (a
// wide point past the viewport edge is drawn, one whose centre is outside is not), depth and
// texture, point parameters (attenuation and the min/max clamp), and the sprite coverage rule.
#define GL_GLEXT_PROTOTYPES 1  // glPointParameter (GL 1.4) is declared in glext.h on the reference side
#include "CaseUtil.h"
#include <GL/glext.h>

#ifndef GL_POINT_SPRITE
#define GL_POINT_SPRITE 0x8861
#endif

CONF_CASE(points_basic_sizes, "points primitives", 96, 64) {
  conf::pixelOrtho(96, 64);
  const float sizes[] = {0.1f, 1.0f, 1.5f, 2.0f, 2.5f, 2.51f, 3.0f, 4.0f, 4.5f, 5.49f, 6.0f, 10.0f};
  const float offs[][2] = {{0.5f, 0.5f}, {0.0f, 0.0f}, {0.25f, 0.75f}, {0.5f, 0.0f}, {0.0f, 0.5f}};
  for (int i = 0; i < 12; ++i) {
    glPointSize(sizes[i]);
    glBegin(GL_POINTS);
    for (int k = 0; k < 5; ++k) {
      glColor3f(float(k) / 4.0f, float(i) / 11.0f, 1.0f - float(k) / 4.0f);
      glVertex2f(4.0f + float(i) * 7.5f + offs[k][0], 5.0f + float(k) * 12.0f + offs[k][1]);
    }
    glEnd();
  }
  GLfloat v[2];
  glGetFloatv(GL_POINT_SIZE, v);
  conf::record("point_size", v[0]);
  glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, v);
  conf::record("aliased_range_lo", v[0]);
  conf::record("aliased_range_hi", v[1]);
}

CONF_CASE(points_basic_clip_depth, "points primitives clip depth", 80, 64) {
  glViewport(8, 8, 64, 48);
  conf::pixelOrtho(64, 48);
  glViewport(8, 8, 64, 48);
  glEnable(GL_DEPTH_TEST);
  glPointSize(7.0f);
  glBegin(GL_POINTS);
  glColor3f(1, 0, 0);
  glVertex3f(0.5f, 20.5f, 0.0f);   // centre inside at the left edge: drawn past it
  glVertex3f(-0.5f, 30.5f, 0.0f);  // centre outside: dropped
  glVertex3f(63.9f, 10.0f, 0.0f);
  glVertex3f(64.1f, 20.0f, 0.0f);
  glVertex3f(30.0f, 47.9f, 0.0f);
  glVertex3f(40.0f, 48.2f, 0.0f);
  glColor3f(0, 1, 0);
  glVertex3f(20.0f, 20.0f, 1.5f);  // outside near/far: dropped
  glVertex3f(24.0f, 20.0f, -1.5f);
  glEnd();
  glPointSize(6.0f);
  glBegin(GL_POINTS);
  for (int i = 0; i < 8; ++i) {
    glColor3f(float(i) / 7.0f, 0.3f, 1.0f - float(i) / 7.0f);
    glVertex3f(20.0f + float(i) * 2.5f, 30.0f + float(i % 3), 0.5f - float(i) * 0.13f);
  }
  glEnd();
}

CONF_CASE(points_basic_textured, "points primitives texture", 64, 32) {
  GLubyte tex[4 * 4 * 4];
  for (int i = 0; i < 16; ++i) {
    tex[i * 4 + 0] = GLubyte(i * 16);
    tex[i * 4 + 1] = GLubyte(255 - i * 16);
    tex[i * 4 + 2] = GLubyte((i * 77) & 255);
    tex[i * 4 + 3] = 255;
  }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  conf::pixelOrtho(64, 32);
  glPointSize(5.0f);
  glBegin(GL_POINTS);
  for (int i = 0; i < 16; ++i) {
    glTexCoord2f((float(i % 4) + 0.5f) / 4.0f, (float(i / 4) + 0.5f) / 4.0f);
    glVertex2f(4.5f + float(i % 8) * 7.3f, 6.5f + float(i / 8) * 12.0f);
  }
  glEnd();
}

CONF_CASE(points_params_attenuation, "points primitives", 96, 48) {
  conf::pixelOrtho(96, 48);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 96, 0, 48, 1, -1);  // eye z = window z here
  glMatrixMode(GL_MODELVIEW);
  const GLfloat quad[3] = {0, 0, 1}, lin[3] = {1, 2, 0};
  glPointSize(8.0f);
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quad);
  glBegin(GL_POINTS);
  glColor3f(1, 0, 0);
  glVertex3f(10, 12, 0.5f);
  glVertex3f(30, 12, -0.8f);
  glVertex3f(60, 24, 0.25f);
  glEnd();
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, lin);
  glBegin(GL_POINTS);
  glColor3f(0, 1, 0);
  glVertex3f(10, 36, 0.5f);
  glVertex3f(22, 36, -0.5f);
  glEnd();
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quad);
  glPointParameterf(GL_POINT_SIZE_MAX, 12.0f);
  glBegin(GL_POINTS);
  glColor3f(0, 0, 1);
  glVertex3f(40, 40, 0.5f);
  glVertex3f(86, 10, 0.9f);
  glEnd();
  const GLfloat none[3] = {1, 0, 0};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, none);
  glPointParameterf(GL_POINT_SIZE_MAX, 5.0f);
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 20.0f);  // no effect on the reference
  glBegin(GL_POINTS);
  glColor4f(1, 1, 0, 0.5f);
  glVertex3f(74, 40, 0);
  glEnd();
  glPointParameterf(GL_POINT_SIZE_MAX, 255.0f);
  glPointParameterf(GL_POINT_SIZE_MIN, 12.0f);
  glBegin(GL_POINTS);
  glColor3f(1, 0, 1);
  glVertex3f(88, 36, 0);
  glEnd();
  GLfloat v[3];
  glGetFloatv(GL_POINT_SIZE_MIN, v);
  conf::record("size_min", v[0]);
  glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, v);
  conf::record("atten0", v[0]);
  glPointParameterf(GL_POINT_SIZE_MIN, -1.0f);
  conf::record("err_negative_min", glGetError());
}

// GL_POINT_SPRITE changes the coverage: a square of the real size with the triangle tie rule.
CONF_CASE(points_sprite_coverage, "points primitives", 64, 32) {
  conf::pixelOrtho(64, 32);
  glEnable(GL_POINT_SPRITE);
  const float sizes[] = {1.0f, 2.0f, 2.5f, 3.3f, 4.0f, 5.5f, 7.0f};
  for (int i = 0; i < 7; ++i) {
    glPointSize(sizes[i]);
    glBegin(GL_POINTS);
    glColor3f(1, float(i) / 6.0f, 0);
    glVertex2f(4.0f + float(i) * 8.5f, 6.0f);
    glColor3f(0, float(i) / 6.0f, 1);
    glVertex2f(4.5f + float(i) * 8.5f, 16.5f);
    glColor3f(0.5f, 1, float(i) / 6.0f);
    glVertex2f(4.3f + float(i) * 8.5f, 25.8f);
    glEnd();
  }
  conf::record("sprite_enabled", glIsEnabled(GL_POINT_SPRITE));
}

// GL_POINT_SMOOTH (findings §6.2): a disc; opaque it is hard-edged (alpha 255), with alpha < 1
// the inner part is brighter; blended and not.
CONF_CASE(points_smooth_discs, "points primitives blend", 96, 48) {
  conf::pixelOrtho(96, 48);
  glEnable(GL_POINT_SMOOTH);
  const float sizes[] = {1.0f, 2.0f, 3.0f, 4.0f, 5.5f, 7.0f, 9.3f, 12.0f};
  for (int pass = 0; pass < 2; ++pass) {
    if (pass) {
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    for (int i = 0; i < 8; ++i) {
      glPointSize(sizes[i]);
      glBegin(GL_POINTS);
      glColor4f(1, float(i) / 7.0f, 0.2f, 1.0f);
      glVertex2f(6.0f + float(i) * 11.5f, 6.5f + float(pass) * 24.0f);
      glColor4f(0.2f, 0.6f, 1.0f, 0.5f);
      glVertex2f(6.3f + float(i) * 11.5f, 18.2f + float(pass) * 24.0f);
      glEnd();
    }
  }
}
