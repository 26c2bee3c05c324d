// conformance/cases/draw_pixels.cpp — glDrawPixels (GL 1.5 §3.6.4–3.6.5): placement at
// fractional raster positions (lroundf), clipping at the window edges, an invalid raster position,
// the unpack modes, every format and type, scale/bias, the fragment pipeline (texture with the
// raster texture coordinates, fog with coordinate 0, alpha test, blending, depth test against the
// raster z), DEPTH_COMPONENT and STENCIL_INDEX images, integer pixel zooms, and a display list.
#define GL_GLEXT_PROTOTYPES 1  // glWindowPos (GL 1.4) is declared in glext.h on the reference side
#include <cstdio>
#include <cstring>

#include "CaseUtil.h"
#include <GL/glext.h>

namespace {

// A w x h RGBA ubyte image of a hashed pattern.
void makeImage(unsigned char* img, int w, int h, unsigned seed) {
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) img[(y * w + x) * 4 + c] = conf::hashedTexelByte(x, y, 0, c, seed);
}

void errorKey(const char* key) { conf::record(key, glGetError()); }

}  // namespace

// Placement: lroundf of the raster position (x.5 rounds away from zero), images partly outside
// the window, an invalid position, a zero-size image, errors.
CONF_CASE(draw_pixels_placement, "drawpixels", 64, 48) {
  conf::pixelOrtho(64, 48);
  static unsigned char img[10 * 7 * 4];
  makeImage(img, 10, 7, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const float pos[][2] = {{2, 2}, {14.5f, 2.49f}, {26.4999f, 3.5f}, {40.51f, 1.5f}, {58, 4}, {-3, 20}, {20, 44}, {33.2f, 22.7f}};
  for (const auto& p : pos) {
    glRasterPos2f(p[0], p[1]);
    glDrawPixels(10, 7, GL_RGBA, GL_UNSIGNED_BYTE, img);
  }
  glWindowPos2f(-4.5f, 30.5f);  // a valid position left of the window: clipped
  glDrawPixels(10, 7, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glRasterPos2f(-10, 10);  // invalid: nothing drawn
  glDrawPixels(10, 7, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glRasterPos2f(45, 30);
  glDrawPixels(0, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  errorKey("err_none");
  glDrawPixels(-1, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
  errorKey("err_negative");
  glDrawPixels(2, 2, GL_RGBA, GL_BITMAP, img);
  errorKey("err_bitmap_rgba");
  glDrawPixels(2, 2, GL_INTENSITY, GL_UNSIGNED_BYTE, img);
  errorKey("err_format");
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, img);
  errorKey("err_packed_format");
  glDrawPixels(2, 2, GL_RGBA, GL_DOUBLE, img);
  errorKey("err_type");
  GLfloat rp[4];
  glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
  conf::record("rp_x_unchanged", rp[0]);
}

// Unpack modes: alignment with odd rows, row length, skips, swap bytes on a 16-bit type.
CONF_CASE(draw_pixels_unpack, "drawpixels", 64, 32) {
  conf::pixelOrtho(64, 32);
  static unsigned char img[24 * 16 * 4];
  makeImage(img, 24, 16, 2);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glRasterPos2i(1, 1);
  glDrawPixels(5, 9, GL_RGB, GL_UNSIGNED_BYTE, img);  // rows of 15 bytes padded to 16
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 24);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  glRasterPos2i(10, 1);
  glDrawPixels(11, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
  glRasterPos2i(24, 1);
  glDrawPixels(6, 10, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, img);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  glRasterPos2i(34, 1);
  glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_SHORT, img);
  glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, img);  // same place: the last one wins
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  // Another buffer: the reference caches the last image by its pointer and reuses it even when
  // only SWAP_BYTES changed (probed: the same pointer unswapped drew the swapped image).
  static unsigned char img2[24 * 16 * 4];
  std::memcpy(img2, img, sizeof img2);
  glRasterPos2i(44, 1);
  glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, img2);
  glRasterPos2i(54, 1);
  glDrawPixels(8, 8, GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, img);
  glRasterPos2i(34, 12);
  glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, img);
  glRasterPos2i(44, 12);
  glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1, img);
  glRasterPos2i(54, 12);
  glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, img);
}

// Every format with every non-packed type: one 16 x 2 strip per pair.
CONF_CASE(draw_pixels_formats_types, "drawpixels", 112, 40) {
  conf::pixelOrtho(112, 40);
  const GLenum formats[] = {GL_RGBA, GL_BGRA, GL_RGB, GL_BGR, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                            GL_ALPHA, GL_RED, GL_GREEN, GL_BLUE};
  const GLenum types[] = {GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT, GL_FLOAT};
  static unsigned char raw[16 * 2 * 4 * 4];
  for (size_t i = 0; i < sizeof raw; ++i) raw[i] = (unsigned char)((i * 73 + 19) ^ (i >> 3));
  static float fl[16 * 2 * 4];
  for (int i = 0; i < 16 * 2 * 4; ++i) fl[i] = -0.2f + 1.4f * ((i * 37) % 101) / 100.0f;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int f = 0; f < 10; ++f)
    for (int t = 0; t < 7; ++t) {
      glWindowPos2i(t * 16, f * 4);
      glDrawPixels(16, 2, formats[f], types[t], types[t] == GL_FLOAT ? (const void*)fl : (const void*)raw);
    }
  errorKey("err");
}

// Scale and bias, once per draw, on ubyte and float images.
CONF_CASE(draw_pixels_transfer, "drawpixels", 64, 32) {
  conf::pixelOrtho(64, 32);
  static unsigned char img[16 * 16 * 4];
  makeImage(img, 16, 16, 3);
  static float fimg[16 * 16 * 4];
  for (int i = 0; i < 16 * 16 * 4; ++i) fimg[i] = img[i] / 200.0f - 0.1f;
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_BIAS, 0.25f);
  glPixelTransferf(GL_BLUE_SCALE, 1.5f);
  glPixelTransferf(GL_BLUE_BIAS, -0.2f);
  glPixelTransferf(GL_ALPHA_SCALE, 0.75f);
  glRasterPos2i(1, 1);
  glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glRasterPos2i(20, 1);
  glDrawPixels(16, 16, GL_RGBA, GL_FLOAT, fimg);
  glRasterPos2i(40, 1);
  glDrawPixels(16, 16, GL_LUMINANCE, GL_UNSIGNED_BYTE, img);
  GLfloat v;
  glGetFloatv(GL_BLUE_SCALE, &v);
  conf::record("blue_scale", v);
}

// The fragment pipeline: texture (MODULATE, at the raster texture coordinates), linear fog with
// coordinate 0, alpha test, blending, depth test against the raster z.
CONF_CASE(draw_pixels_fragment_ops, "drawpixels", 64, 48) {
  conf::pixelOrtho(64, 48);
  static unsigned char img[12 * 12 * 4];
  makeImage(img, 12, 12, 4);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // A depth wall at z = 0 (depth 0.5) over the right half.
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.2f, 0.2f, 0.6f);
  glRectf(32, 0, 64, 48);
  glFlush();
  // Texture: a 2 x 2 texture sampled at the raster texture coordinate.
  const unsigned char tex[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 128};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glTexCoord2f(0.75f, 0.25f);
  glRasterPos3f(2, 2, 0.5f);  // in front of the wall? z = 0.5 -> depth 0.25: passes
  glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glTexCoord2f(0.25f, 0.75f);
  glRasterPos3f(36, 2, -0.5f);  // behind the wall: depth 0.75 fails
  glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glRasterPos3f(50, 2, 0.2f);
  glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glDisable(GL_TEXTURE_2D);
  // Fog with coordinate 0: LINEAR f = end / (end - start) = 0.5.
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, -2);
  glFogf(GL_FOG_END, 2);
  const float fogColor[4] = {1, 1, 0, 1};
  glFogfv(GL_FOG_COLOR, fogColor);
  glRasterPos3f(16, 2, 0.5f);
  glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glDisable(GL_FOG);
  // Alpha test and blending.
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.4f);
  glRasterPos3f(2, 18, 0.5f);
  glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glDisable(GL_ALPHA_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glRasterPos3f(16, 18, 0.5f);
  glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glRasterPos3f(40, 18, 0.9f);
  glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glDisable(GL_BLEND);
  // Colour mask and scissor.
  glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(4, 34, 20, 6);
  glRasterPos3f(2, 32, 0.5f);
  glDrawPixels(12, 12, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

// DEPTH_COMPONENT (FLOAT, UNSIGNED_SHORT) and STENCIL_INDEX images, made visible with quads drawn
// through the depth and stencil tests; the stored values are recorded too.
CONF_CASE(draw_pixels_depth_stencil, "drawpixels", 64, 32) {
  conf::pixelOrtho(64, 32);
  static float z[32 * 12];
  for (int i = 0; i < 32 * 12; ++i) z[i] = -0.1f + 1.2f * float((i * 29) % 97) / 96.0f;
  static unsigned short zs[32 * 12];
  for (int i = 0; i < 32 * 12; ++i) zs[i] = (unsigned short)(i * 2477u);
  static unsigned char st[32 * 12];
  for (int i = 0; i < 32 * 12; ++i) st[i] = (unsigned char)(i * 7);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
  glRasterPos2i(0, 0);
  glDrawPixels(32, 12, GL_DEPTH_COMPONENT, GL_FLOAT, z);
  glRasterPos2i(32, 0);
  glDrawPixels(32, 12, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, zs);
  // The depth test applies: LESS against what is there.
  glDepthFunc(GL_LESS);
  glRasterPos2i(0, 6);
  const float half[16] = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f, 0.9f, 1, 0, 0.05f, 0.15f, 0.25f, 0.35f, 0.45f};
  glColor3f(1, 1, 1);
  glDrawPixels(16, 1, GL_DEPTH_COMPONENT, GL_FLOAT, half);
  GLuint d[8];
  glReadPixels(0, 0, 8, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, d);
  for (int i = 0; i < 8; ++i) {
    char k[16];
    std::snprintf(k, sizeof k, "z%d", i);
    conf::record(k, double(d[i] >> 8));
  }
  // Visualise: a quad at depth 0.5 through LESS shows where the drawn depth is above 0.5.
  glColor3f(0.9f, 0.5f, 0.1f);
  glRectf(0, 0, 64, 12);
  glDisable(GL_DEPTH_TEST);
  // Stencil: write mask honoured, stencil test ignored, colour untouched.
  glStencilMask(0x3f);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_NEVER, 0, 0xff);
  glRasterPos2i(0, 16);
  glDrawPixels(32, 12, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
  glStencilMask(0xff);
  glRasterPos2i(32, 16);
  glDrawPixels(32, 12, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
  GLubyte s[8];
  glReadPixels(0, 16, 8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
  for (int i = 0; i < 8; ++i) {
    char k[16];
    std::snprintf(k, sizeof k, "s%d", i);
    conf::record(k, s[i]);
  }
  for (int b = 0; b < 6; ++b) {
    glStencilFunc(GL_EQUAL, 1 << b, 1 << b);
    glColor3f(b & 1 ? 0.5f : 0.1f, b & 2 ? 0.5f : 0.1f, b & 4 ? 0.5f : 0.1f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glRectf(0, 16, 64, 28);
    glDisable(GL_BLEND);
  }
  glDisable(GL_STENCIL_TEST);
  errorKey("err");
}

// Integer pixel zooms, positive and negative, per axis; also for a stencil image.
CONF_CASE(draw_pixels_zoom_integer, "drawpixels", 96, 64) {
  conf::pixelOrtho(96, 64);
  static unsigned char img[7 * 5 * 4];
  makeImage(img, 7, 5, 5);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const float zooms[][2] = {{2, 2}, {3, 1}, {1, 3}, {-1, 1}, {-2, 2}, {2, -3}, {-3, -2}, {1, -1}};
  const float at[][2] = {{1, 1}, {18, 1}, {42, 1}, {60, 1}, {80, 12}, {1, 40}, {40, 60}, {60, 40}};
  for (int i = 0; i < 8; ++i) {
    glPixelZoom(zooms[i][0], zooms[i][1]);
    glRasterPos2f(at[i][0], at[i][1]);
    glDrawPixels(7, 5, GL_RGBA, GL_UNSIGNED_BYTE, img);
  }
  GLfloat zx, zy;
  glGetFloatv(GL_ZOOM_X, &zx);
  glGetFloatv(GL_ZOOM_Y, &zy);
  conf::record("zoom_x", zx);
  conf::record("zoom_y", zy);
  glPixelZoom(1, 1);
}

// A display list: the image is unpacked when compiled (the unpack state changes afterwards),
// drawn at the raster position and zoom of each call.
CONF_CASE(draw_pixels_display_list, "drawpixels dlist", 64, 32) {
  conf::pixelOrtho(64, 32);
  static unsigned char img[20 * 10 * 4];
  makeImage(img, 20, 10, 6);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 20);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 4);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glEndList();
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glRasterPos2i(2, 2);
  glCallList(list);
  glRasterPos2i(14, 2);
  glPixelZoom(2, 3);
  glCallList(list);
  glPixelZoom(1, 1);
  glRasterPos2i(40, 2);
  glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, img);  // immediate: the default unpack state
  glDeleteLists(list, 1);
}

// Fractional and mixed zooms (0.5, 1.5, 2.5, −0.75, 0.3): exact ties of the nearest-pixel rule
// occur here, where llvmpipe's plane interpolation may pick the neighbouring image pixel
// (/work/briefs/pixels_findings.md §3.3, not settled): this case measures how many pixels differ.
CONF_CASE(draw_pixels_zoom_fractional, "drawpixels", 96, 64) {
  conf::pixelOrtho(96, 64);
  static unsigned char img[9 * 7 * 4];
  makeImage(img, 9, 7, 7);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const float zooms[][2] = {{0.5f, 0.5f}, {1.5f, 1.5f}, {2.5f, 1}, {-0.75f, 2}, {0.3f, 3}, {1.25f, -1.5f}};
  const float at[][2] = {{1, 1}, {10, 1}, {26, 1}, {60, 1}, {70, 1}, {80, 60}};
  for (int i = 0; i < 6; ++i) {
    glPixelZoom(zooms[i][0], zooms[i][1]);
    glRasterPos2f(at[i][0], at[i][1]);
    glDrawPixels(9, 7, GL_RGBA, GL_UNSIGNED_BYTE, img);
  }
  glPixelZoom(1, 1);
}

// The boundaries of fractional zooms on pixel centres, in a window whose size is no power of two
// (the reference's clip-space round trip then moves the quad's corners by an ulp): the four sign
// combinations, images whose diagonal passes exactly through pixel centres (4 x 6 at 1.25 x 1.5),
// once straight to the framebuffer and once through the fragment pipeline (depth test ALWAYS and
// blending), which the reference draws with the same textured quad (state/PixelDraw.cpp).
CONF_CASE(draw_pixels_zoom_ties, "drawpixels", 100, 60) {
  conf::pixelOrtho(100, 60);
  static unsigned char a[9 * 7 * 4], b[4 * 6 * 4];
  makeImage(a, 9, 7, 11);
  makeImage(b, 4, 6, 12);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const float zooms[][2] = {{1.25f, 1.5f}, {-1.5f, 2.5f}, {1.75f, -0.5f}, {-0.75f, -1.5f}, {0.5f, 1.25f}};
  const float at[][2] = {{1, 1}, {30, 3}, {33, 29}, {49, 27}, {3, 30}};
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_ALWAYS);
      glEnable(GL_BLEND);
      glBlendFunc(GL_ONE, GL_ZERO);
    }
    for (int i = 0; i < 5; ++i) {
      glPixelZoom(zooms[i][0], zooms[i][1]);
      glRasterPos2f(at[i][0] + 50.0f * float(pass), at[i][1]);
      if (i % 2 == 0) glDrawPixels(4, 6, GL_RGBA, GL_UNSIGNED_BYTE, b);
      else glDrawPixels(9, 7, GL_RGBA, GL_UNSIGNED_BYTE, a);
    }
  }
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glPixelZoom(1, 1);
}

// DEPTH_COMPONENT images of GL_UNSIGNED_INT: the reference keeps the top 23 bits of each value
// (its 32-bit unorm depth texture is sampled through a float mantissa), so the stored z24 is
// round(((u >> 9) / 2^23) · 2^23 / (2^23 − 1) · (2^24 − 1)), one unit off u / (2^32 − 1) for
// about half of all values. The stored depths are recorded and shown against a depth-tested quad.
CONF_CASE(draw_pixels_depth_uint, "drawpixels", 64, 16) {
  conf::pixelOrtho(64, 16);
  static GLuint z[64 * 8];
  unsigned h = 2166136261u;
  for (int i = 0; i < 64 * 8; ++i) {
    h = (h ^ unsigned(i)) * 16777619u;
    z[i] = h ^ (h >> 13);
  }
  z[0] = 0, z[1] = 0xffffffffu, z[2] = 0x80000000u, z[3] = 0x7fffffffu, z[4] = 0x000001ffu, z[5] = 0x00000200u;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glColor3f(0.2f, 0.4f, 0.6f);
  glWindowPos2i(0, 0);
  glDrawPixels(64, 8, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
  GLuint d[64];
  glReadPixels(0, 0, 64, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, d);
  for (int i = 0; i < 64; ++i) {
    char k[16];
    std::snprintf(k, sizeof k, "z%d", i);
    conf::record(k, double(d[i] >> 8));
  }
  glDepthFunc(GL_LESS);
  glColor3f(0.9f, 0.5f, 0.1f);
  glRectf(0, 0, 64, 16);  // z = 0.5: shows where the drawn depth is above it
  glDisable(GL_DEPTH_TEST);
  errorKey("err");
}
