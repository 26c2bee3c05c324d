// conformance/cases/tex_pixel_transfer_map.cpp — glPixelTransfer MAP_COLOR on texture uploads
// (GL 1.5 §3.8.1: texture images go through the pixel transfer operations of §3.6.5, the RGBA to
// RGBA lookup included; §3.8.2 for glCopyTex*). Each component, after scale and bias, becomes
// entry round(c · (size − 1)) of its PIXEL_MAP_x_TO_x (ties to even, as the reference rounds).
// The texels are read back with glGetTexImage (MAP_COLOR off) and recorded exactly, and drawn
// with NEAREST / REPLACE at 4 pixels a texel (no sampling ties).
#define GL_GLEXT_PROTOTYPES 1
#include <cstdio>

#include "CaseUtil.h"

namespace {

// Maps of 4, 2, 3 and 5 entries. One component lands on a tie: red 85 scaled by 0.5, times 3.
void setMaps() {
  const GLfloat r[4] = {0.9f, 0.1f, 0.6f, 0.3f};
  const GLfloat g[2] = {0.25f, 0.75f};
  const GLfloat b[3] = {1.0f, 0.5f, 0.0f};
  const GLfloat a[5] = {0.2f, 0.4f, 0.6f, 0.8f, 1.0f};
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, r);
  glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 2, g);
  glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 3, b);
  glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 5, a);
}

void recordTexels(const char* key, int n) {
  GLubyte out[16 * 4] = {};
  glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
  for (int i = 0; i < n; ++i) {
    char k[48];
    std::snprintf(k, sizeof k, "%s_%d", key, i);
    conf::record(k, out[4 * i] << 24 | out[4 * i + 1] << 16 | out[4 * i + 2] << 8 | out[4 * i + 3]);
  }
}

void quad(float x0, float y0, float x1, float y1) {
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(x0, y0);
  glTexCoord2f(1, 0);
  glVertex2f(x1, y0);
  glTexCoord2f(1, 1);
  glVertex2f(x1, y1);
  glTexCoord2f(0, 1);
  glVertex2f(x0, y1);
  glEnd();
}

void nearestReplace() {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

}  // namespace

// glTexImage2D and glTexSubImage2D of RGBA bytes, an RGBA upload with RED_SCALE 0.5 before the
// lookup, a LUMINANCE internal format (L = mapped R) and a LUMINANCE source (L feeds R, G, B,
// each through its own map). MAP_COLOR is switched off after each upload: the stored texels keep
// the mapping.
CONF_CASE(tex_pixel_transfer_map_upload, "tex-format pixel-map", 64, 64) {
  conf::pixelOrtho(64, 64);
  setMaps();
  GLubyte img[8 * 2 * 4];
  for (int i = 0; i < 16; ++i) {
    img[4 * i + 0] = GLubyte(i * 17);
    img[4 * i + 1] = GLubyte(255 - i * 16);
    img[4 * i + 2] = GLubyte(i * 12 + 40);
    img[4 * i + 3] = GLubyte(i * 15 + 10);
  }
  GLuint t[4];
  glGenTextures(4, t);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

  glBindTexture(GL_TEXTURE_2D, t[0]);
  nearestReplace();
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  recordTexels("rgba", 16);
  quad(0, 0, 32, 32);

  // A sub-image with MAP_COLOR over a plain image: only the sub-rectangle is mapped.
  glBindTexture(GL_TEXTURE_2D, t[1]);
  nearestReplace();
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 0, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, img + 4 * 8);
  glPixelTransferf(GL_RED_SCALE, 0.5f);  // scale and bias come before the lookup
  glPixelTransferf(GL_GREEN_BIAS, 0.4f);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 1, 8, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  recordTexels("sub", 16);
  quad(32, 0, 64, 32);

  glBindTexture(GL_TEXTURE_2D, t[2]);
  nearestReplace();
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  recordTexels("lum_internal", 16);
  quad(0, 32, 32, 64);

  GLubyte lum[16];
  for (int i = 0; i < 16; ++i) lum[i] = GLubyte(i * 17);
  glBindTexture(GL_TEXTURE_2D, t[3]);
  nearestReplace();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  recordTexels("lum_source", 16);
  quad(32, 32, 64, 64);
  conf::record("error", glGetError());
  glDeleteTextures(4, t);
}

// glCopyTexImage2D and glCopyTexSubImage2D read the framebuffer through the same lookup. Only
// one-row copies: with any pixel transfer operation on (scale and bias too), the reference's
// copy of a taller rectangle stores the rectangle's top row first and unrelated memory in the
// other rows (probed on Mesa 22.3.6: a reference bug).
CONF_CASE(tex_pixel_transfer_map_copy, "tex-format pixel-map copy-pixels", 64, 64) {
  conf::pixelOrtho(64, 64);
  setMaps();
  // A source strip of 8 colours at the bottom left.
  for (int i = 0; i < 8; ++i) {
    glColor4ub(GLubyte(i * 33), GLubyte(240 - i * 30), GLubyte(20 + i * 30), GLubyte(250 - i * 25));
    glBegin(GL_QUADS);
    glVertex2i(i, 0);
    glVertex2i(i + 1, 0);
    glVertex2i(i + 1, 2);
    glVertex2i(i, 2);
    glEnd();
  }
  GLuint t[2];
  glGenTextures(2, t);
  glBindTexture(GL_TEXTURE_2D, t[0]);
  nearestReplace();
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 1, 8, 1, 0);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  recordTexels("copy", 8);
  glBindTexture(GL_TEXTURE_2D, t[1]);
  nearestReplace();
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 8, 2, 0);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 4, 1, 0, 0, 4, 1);
  glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
  recordTexels("copy_sub", 16);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBindTexture(GL_TEXTURE_2D, t[0]);
  quad(0, 8, 64, 32);
  glBindTexture(GL_TEXTURE_2D, t[1]);
  quad(0, 32, 64, 64);
  conf::record("error", glGetError());
  glDeleteTextures(2, t);
}
