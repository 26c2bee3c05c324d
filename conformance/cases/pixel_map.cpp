// conformance/cases/pixel_map.cpp — glPixelMap / glGetPixelMap (GL 1.5 §3.6.3, §6.1.3): limits,
// defaults, size and enum errors, clamping and the integer conversions, the pixel-mode queries
// and PIXEL_MODE_BIT; MAP_COLOR on glDrawPixels and glCopyPixels (R and G through their maps;
// B and A as the reference computes them, see /work/briefs/pixels_findings.md §3.5).
#include <cstdio>

#include "CaseUtil.h"

namespace {

void rec(const char* key, double v) { conf::record(key, v); }
void recErr(const char* key) { rec(key, glGetError()); }

}  // namespace

CONF_CASE(pixel_map_api, "drawpixels pixel-map", 8, 8) {
  GLint v;
  glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &v);
  rec("max_table", v);
  for (GLenum s = GL_PIXEL_MAP_I_TO_I_SIZE; s <= GL_PIXEL_MAP_A_TO_A_SIZE; ++s) {
    glGetIntegerv(s, &v);
    char k[24];
    std::snprintf(k, sizeof k, "size_default_%x", s);
    rec(k, v);
  }
  GLfloat f[8] = {9, 9, 9, 9, 9, 9, 9, 9};
  glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, f);
  rec("default_r0", f[0]);
  const GLfloat vals[4] = {-0.5f, 0.25f, 1.5f, 0.7f};
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, vals);
  recErr("err_size0");
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, vals);
  recErr("err_size257");
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, vals);
  recErr("err_r_size3");
  glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 3, vals);
  recErr("err_s_size3");
  glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, vals);
  recErr("err_i_to_r_size3");
  glPixelMapfv(GL_ZOOM_X, 4, vals);
  recErr("err_enum");
  glGetPixelMapfv(GL_ZOOM_X, f);
  recErr("err_get_enum");
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 4, vals);
  glGetIntegerv(GL_PIXEL_MAP_G_TO_G_SIZE, &v);
  rec("g_size", v);
  glGetPixelMapfv(GL_PIXEL_MAP_G_TO_G, f);
  for (int i = 0; i < 4; ++i) {
    char k[16];
    std::snprintf(k, sizeof k, "g_f%d", i);
    rec(k, f[i]);
  }
  GLuint ui[4];
  glGetPixelMapuiv(GL_PIXEL_MAP_G_TO_G, ui);
  GLushort us[4];
  glGetPixelMapusv(GL_PIXEL_MAP_G_TO_G, us);
  for (int i = 0; i < 4; ++i) {
    char k[16];
    std::snprintf(k, sizeof k, "g_ui%d", i);
    rec(k, ui[i]);
    std::snprintf(k, sizeof k, "g_us%d", i);
    rec(k, us[i]);
  }
  const GLuint uin[2] = {2147483648u, 4294967295u};
  glPixelMapuiv(GL_PIXEL_MAP_B_TO_B, 2, uin);
  const GLushort usn[2] = {16384, 65535};
  glPixelMapusv(GL_PIXEL_MAP_A_TO_A, 2, usn);
  glGetPixelMapfv(GL_PIXEL_MAP_B_TO_B, f);
  rec("b_from_ui0", f[0]);
  rec("b_from_ui1", f[1]);
  glGetPixelMapfv(GL_PIXEL_MAP_A_TO_A, f);
  rec("a_from_us0", f[0]);
  rec("a_from_us1", f[1]);
  const GLfloat idx[2] = {7, 300};
  glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 2, idx);
  glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I, f);
  rec("i_f0", f[0]);
  rec("i_f1", f[1]);
  const GLushort sus[2] = {5, 250};
  glPixelMapusv(GL_PIXEL_MAP_S_TO_S, 2, sus);
  glGetPixelMapfv(GL_PIXEL_MAP_S_TO_S, f);
  rec("s_f0", f[0]);
  rec("s_f1", f[1]);
  glGetPixelMapusv(GL_PIXEL_MAP_S_TO_S, us);
  rec("s_us1", us[1]);
  // Pixel-mode queries and PIXEL_MODE_BIT.
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glPixelTransferi(GL_INDEX_SHIFT, 3);
  glPixelTransferi(GL_INDEX_OFFSET, -2);
  glPixelZoom(2.5f, -1);
  GLboolean b;
  glGetBooleanv(GL_MAP_COLOR, &b);
  rec("map_color", b);
  glGetIntegerv(GL_INDEX_SHIFT, &v);
  rec("index_shift", v);
  glGetIntegerv(GL_INDEX_OFFSET, &v);
  rec("index_offset", v);
  glPushAttrib(GL_PIXEL_MODE_BIT);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
  glPixelZoom(1, 1);
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 1, vals);
  glPopAttrib();
  glGetBooleanv(GL_MAP_COLOR, &b);
  rec("pop_map_color", b);
  glGetBooleanv(GL_MAP_STENCIL, &b);
  rec("pop_map_stencil", b);
  GLfloat z;
  glGetFloatv(GL_ZOOM_X, &z);
  rec("pop_zoom_x", z);
  glGetFloatv(GL_ZOOM_Y, &z);
  rec("pop_zoom_y", z);
  glGetIntegerv(GL_PIXEL_MAP_G_TO_G_SIZE, &v);
  rec("pop_g_size", v);
  glGetIntegerv(GL_INDEX_SHIFT, &v);
  rec("pop_index_shift", v);
  recErr("err_end");
}

// MAP_COLOR on a 16 x 16 image: R and G through maps of several sizes, B and A with default
// maps and with their own, with and without scale/bias; then the same through glCopyPixels.
CONF_CASE(pixel_map_color_draw, "drawpixels copypixels pixel-map", 80, 40) {
  conf::pixelOrtho(80, 40);
  static unsigned char img[16 * 16 * 4];
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      unsigned char* p = &img[(y * 16 + x) * 4];
      p[0] = (unsigned char)(x * 17);
      p[1] = (unsigned char)(y * 17);
      p[2] = (unsigned char)((x * 37 + y * 11) & 0xff);
      p[3] = (unsigned char)((x * 5 + y * 53) & 0xff);
    }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLfloat rmap[8], gmap[3];
  for (int i = 0; i < 8; ++i) rmap[i] = 1.0f - i / 7.0f;
  for (int i = 0; i < 3; ++i) gmap[i] = 0.2f + 0.3f * i;
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 8, rmap);
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 3, gmap);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glRasterPos2i(0, 0);
  glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_BIAS, 0.2f);
  glRasterPos2i(20, 0);
  glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelTransferf(GL_RED_SCALE, 1);
  glPixelTransferf(GL_GREEN_BIAS, 0);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  glRasterPos2i(40, 0);
  glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);  // the plain image, for the copy below
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glRasterPos2i(60, 0);
  glCopyPixels(40, 0, 16, 16, GL_COLOR);
  glRasterPos2i(0, 20);
  glDrawPixels(16, 16, GL_RGB, GL_UNSIGNED_BYTE, img);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  recErr("err");
}

// MAP_COLOR on glReadPixels: every component through its map, map[round(clamp(c)·(size − 1))],
// after scale and bias (the reference's software read path).
CONF_CASE(pixel_map_color_read, "readpixels pixel-map", 16, 4) {
  conf::pixelOrtho(16, 4);
  glBegin(GL_QUADS);
  glColor4f(0, 0, 0, 0);
  glVertex2i(0, 0);
  glColor4f(1, 0.5f, 0.25f, 1);
  glVertex2i(16, 0);
  glColor4f(0.5f, 1, 0, 0.5f);
  glVertex2i(16, 4);
  glColor4f(0.2f, 0.7f, 1, 0.1f);
  glVertex2i(0, 4);
  glEnd();
  const GLfloat r[1] = {0.5f}, g[2] = {0.25f, 1}, b[5] = {0, 0.1f, 0.4f, 0.9f, 0.3f}, a[4] = {1, 0.6f, 0.3f, 0};
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, r);
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, g);
  glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 5, b);
  glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 4, a);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  GLubyte px[16 * 4 * 4];
  glReadPixels(0, 0, 16, 4, GL_RGBA, GL_UNSIGNED_BYTE, px);
  GLfloat fx[4 * 4];
  glPixelTransferf(GL_GREEN_SCALE, 0.5f);
  glReadPixels(3, 1, 4, 1, GL_RGBA, GL_FLOAT, fx);
  glPixelTransferf(GL_GREEN_SCALE, 1);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  for (int i = 0; i < 16 * 4; i += 5)
    for (int c = 0; c < 4; ++c) {
      char k[24];
      std::snprintf(k, sizeof k, "px%d_%d", i, c);
      rec(k, px[i * 4 + c]);
    }
  for (int i = 0; i < 16; ++i) {
    char k[16];
    std::snprintf(k, sizeof k, "f%d", i);
    rec(k, fx[i]);
  }
  recErr("err");
}
