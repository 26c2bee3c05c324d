// conformance/cases/copy_pixels.cpp — glCopyPixels (GL 1.5 §4.3.3): COLOR copies with heavy
// overlap in every direction (the source is read before anything is written), with scale/bias,
// through blending, with integer zooms; DEPTH and STENCIL copies; errors.
#define GL_GLEXT_PROTOTYPES 1  // glWindowPos (GL 1.4) is declared in glext.h on the reference side
#include <cstdio>

#include "CaseUtil.h"
#include <GL/glext.h>

namespace {

// A smooth-shaded and textured-looking background to copy from.
void background(int w, int h) {
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0);
  glVertex2i(0, 0);
  glColor3f(0, 1, 0);
  glVertex2i(w, 0);
  glColor3f(0, 0, 1);
  glVertex2i(w, h);
  glColor4f(1, 1, 0, 0.5f);
  glVertex2i(0, h);
  glEnd();
  for (int i = 0; i < 8; ++i) {
    glColor3f(float(i & 1), float((i >> 1) & 1), float((i >> 2) & 1));
    glRecti(i * 7 % w, i * 5 % h, i * 7 % w + 3, i * 5 % h + 4);
  }
}

}  // namespace

// Overlapping copies: +3/−3 in x and y, and a copy onto itself shifted by one pixel.
CONF_CASE(copy_pixels_overlap, "copypixels", 64, 48) {
  conf::pixelOrtho(64, 48);
  background(64, 48);
  glRasterPos2i(3, 3);
  glCopyPixels(0, 0, 20, 16, GL_COLOR);
  glRasterPos2i(30, 20);
  glCopyPixels(33, 23, 20, 16, GL_COLOR);
  glRasterPos2i(41, 1);
  glCopyPixels(40, 0, 20, 10, GL_COLOR);
  glRasterPos2i(5, 30);
  glCopyPixels(5, 31, 16, 16, GL_COLOR);
  // Partly outside the window as destination.
  glRasterPos2i(56, 40);
  glCopyPixels(0, 0, 16, 16, GL_COLOR);
  glRasterPos2f(-1, 10);  // invalid: nothing
  glCopyPixels(0, 0, 16, 16, GL_COLOR);
  conf::record("err_none", glGetError());
  glCopyPixels(0, 0, -1, 4, GL_COLOR);
  conf::record("err_negative", glGetError());
  glCopyPixels(0, 0, 4, 4, GL_RGBA);
  conf::record("err_type", glGetError());
}

// Scale/bias (applied once), blending and integer zooms.
CONF_CASE(copy_pixels_transfer_zoom, "copypixels", 80, 64) {
  conf::pixelOrtho(80, 64);
  background(24, 16);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_BLUE_BIAS, 0.3f);
  glRasterPos2i(26, 0);
  glCopyPixels(0, 0, 24, 16, GL_COLOR);
  glPixelTransferf(GL_RED_SCALE, 1);
  glPixelTransferf(GL_BLUE_BIAS, 0);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glRasterPos2i(52, 4);
  glCopyPixels(0, 0, 24, 16, GL_COLOR);
  glDisable(GL_BLEND);
  glPixelZoom(2, 2);
  glRasterPos2i(0, 18);
  glCopyPixels(0, 0, 12, 8, GL_COLOR);
  glPixelZoom(-2, 3);
  glRasterPos2i(60, 20);
  glCopyPixels(0, 0, 12, 8, GL_COLOR);
  glPixelZoom(1, -1);
  glRasterPos2i(62, 63);
  glCopyPixels(0, 0, 16, 12, GL_COLOR);
  glPixelZoom(1, 1);
}

// DEPTH copies through the depth test, STENCIL copies through the write mask, with overlap.
CONF_CASE(copy_pixels_depth_stencil, "copypixels", 64, 32) {
  conf::pixelOrtho(64, 32);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  static float z[32 * 8];
  // Depth below 0.375 only, where every conversion agrees; copy_pixels_depth_range covers the
  // rest (the reference's two-pass conversion, api_copy_pixels.cpp).
  for (int i = 0; i < 32 * 8; ++i) z[i] = float((i * 13) % 32) / 32.0f * 0.37f;
  static unsigned char s[32 * 8];
  for (int i = 0; i < 32 * 8; ++i) s[i] = (unsigned char)(i * 11);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glColor3f(0.3f, 0.3f, 0.3f);
  glWindowPos2i(0, 0);
  glDrawPixels(32, 8, GL_DEPTH_COMPONENT, GL_FLOAT, z);
  glDrawPixels(32, 8, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  glColor3f(0.8f, 0.2f, 0.2f);
  glWindowPos2i(3, 2);
  glCopyPixels(0, 0, 32, 8, GL_DEPTH);  // overlapping, ALWAYS
  glDepthFunc(GL_LESS);
  glColor3f(0.2f, 0.8f, 0.2f);
  glWindowPos2i(32, 0);
  glCopyPixels(0, 0, 32, 10, GL_DEPTH);  // LESS against the clear value 1
  GLuint d[8];
  glReadPixels(3, 2, 8, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, d);
  for (int i = 0; i < 8; ++i) {
    char k[16];
    std::snprintf(k, sizeof k, "z%d", i);
    conf::record(k, double(d[i] >> 8));
  }
  glDisable(GL_DEPTH_TEST);
  glStencilMask(0xf0);
  glWindowPos2i(2, 14);
  glCopyPixels(0, 0, 32, 8, GL_STENCIL);
  glStencilMask(0xff);
  glWindowPos2i(34, 16);
  glCopyPixels(0, 0, 30, 8, GL_STENCIL);
  GLubyte sv[8];
  glReadPixels(2, 14, 8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sv);
  for (int i = 0; i < 8; ++i) {
    char k[16];
    std::snprintf(k, sizeof k, "s%d", i);
    conf::record(k, sv[i]);
  }
  glEnable(GL_STENCIL_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  for (int b = 0; b < 8; ++b) {
    glStencilFunc(GL_EQUAL, 1 << b, 1 << b);
    glColor3f(b & 1 ? 0.25f : 0.05f, b & 2 ? 0.25f : 0.05f, b & 4 ? 0.25f : 0.05f);
    glRectf(0, 12, 64, 32);
  }
  glDisable(GL_BLEND);
  glDisable(GL_STENCIL_TEST);
  conf::record("err", glGetError());
}

// COLOR copies at fractional zooms: the reference draws the copy with the textured quad of
// glDrawPixels, so centres on a zoomed pixel's boundary show the same image pixel as there.
CONF_CASE(copy_pixels_zoom_fractional, "copypixels", 90, 60) {
  conf::pixelOrtho(90, 60);
  background(24, 16);
  const float zooms[][2] = {{1.5f, 1.25f}, {-0.75f, 2.5f}, {2.5f, -1.5f}, {0.5f, 0.5f}};
  const int at[][2] = {{26, 0}, {88, 2}, {26, 59}, {2, 20}};
  for (int i = 0; i < 4; ++i) {
    glPixelZoom(zooms[i][0], zooms[i][1]);
    glRasterPos2i(at[i][0], at[i][1]);
    glCopyPixels(0, 0, 12, 8, GL_COLOR);
  }
  glPixelZoom(1, 1);
}

// DEPTH copies over the whole range [0, 1]: the reference converts the copied z24 twice through
// float (k · fl(1/(2^24 − 1)), then round(· (2^24 − 1))), which leaves depths below 0.375 and in
// [0.5, 0.75) unchanged, rounds odd values in [0.375, 0.5) up by one and raises [0.75, 1) by two
// units (clamped at 1). The copied values are recorded; a zoomed copy too.
CONF_CASE(copy_pixels_depth_range, "copypixels", 64, 24) {
  conf::pixelOrtho(64, 24);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  static float z[64 * 4];
  unsigned h = 2166136261u;
  for (int i = 0; i < 64 * 4; ++i) {
    h = (h ^ unsigned(i)) * 16777619u;
    z[i] = float(double((h ^ (h >> 11)) & 0xffffffu) / 16777215.0);
  }
  z[0] = 0, z[1] = 1, z[2] = 0.375f, z[3] = 0.75f, z[4] = float(16777214.0 / 16777215.0);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glColor3f(0.3f, 0.5f, 0.7f);
  glWindowPos2i(0, 0);
  glDrawPixels(64, 4, GL_DEPTH_COMPONENT, GL_FLOAT, z);
  glColor3f(0.8f, 0.3f, 0.2f);
  glWindowPos2i(0, 6);
  glCopyPixels(0, 0, 64, 4, GL_DEPTH);
  glPixelZoom(1.5f, 2);
  glWindowPos2i(3, 12);
  glCopyPixels(0, 0, 40, 4, GL_DEPTH);
  glPixelZoom(1, 1);
  GLuint d[64], e[64];
  glReadPixels(0, 6, 64, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, d);
  glReadPixels(0, 12, 64, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, e);
  for (int i = 0; i < 64; ++i) {
    char k[16];
    std::snprintf(k, sizeof k, "z%d", i);
    conf::record(k, double(d[i] >> 8));
    std::snprintf(k, sizeof k, "zz%d", i);
    conf::record(k, double(e[i] >> 8));
  }
  glDepthFunc(GL_LESS);
  glColor3f(0.9f, 0.8f, 0.1f);
  glRectf(0, 0, 64, 24);  // z = 0.5: shows where the depth is above it
  glDisable(GL_DEPTH_TEST);
  conf::record("err", glGetError());
}
