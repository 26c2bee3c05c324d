// conformance/cases/bitmap.cpp — glBitmap (GL 1.5 §3.7): placement at fractional raster
// positions and origins, the raster position advance (and no advance when invalid), the unpack
// modes (alignment, row length, skips, LSB first), the raster colour and z through the depth and
// alpha tests, a texture applied with the raster texture coordinates, and "text": one display
// list per glyph called with glCallLists.
#include <cstdio>

#include "CaseUtil.h"

namespace {

// A 12 x 10 glyph-like pattern (MSB first, rows of 2 bytes), row 0 at the bottom.
const GLubyte kGlyph[20] = {0xFF, 0xF0, 0x80, 0x10, 0xBF, 0xD0, 0xA0, 0x50, 0xAF, 0x50,
                            0xA9, 0x50, 0xAF, 0x50, 0xA0, 0x50, 0xBF, 0xD0, 0xFF, 0xF0};

void ortho(int w, int h) { conf::pixelOrtho(w, h); }

void recordRasterPos(const char* key) {
  GLfloat p[4];
  GLboolean valid;
  glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
  glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
  char k[48];
  std::snprintf(k, sizeof k, "%s_x", key);
  conf::record(k, p[0]);
  std::snprintf(k, sizeof k, "%s_y", key);
  conf::record(k, p[1]);
  std::snprintf(k, sizeof k, "%s_valid", key);
  conf::record(k, valid);
}

}  // namespace

// Fractional raster positions and origins: floor(x + 0.0001 − xorig) decides the pixel.
CONF_CASE(bitmap_placement_advance, "bitmap raster-pos", 64, 48) {
  ortho(64, 48);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const float pos[][4] = {{2, 2, 0, 0},         {17.9999f, 3.5f, 0, 0}, {33.49f, 2.2f, 1.5f, -0.75f},
                          {47.99995f, 1, 0, 0}, {3.3f, 20.7f, -2.2f, 0.6f}, {-4.5f, 30, 0, 0}};
  const float colors[][3] = {{1, 0.2f, 0.2f}, {0.2f, 1, 0.2f}, {0.3f, 0.4f, 1}, {1, 1, 0.2f}, {1, 0.5f, 0}, {0.6f, 0.6f, 0.9f}};
  for (int i = 0; i < 6; ++i) {
    glColor3fv(colors[i]);
    glRasterPos2f(pos[i][0], pos[i][1]);
    glBitmap(12, 10, pos[i][2], pos[i][3], 13.25f, 0.5f, kGlyph);  // moves right after drawing
    glBitmap(12, 10, pos[i][2], pos[i][3], 0, 0, kGlyph);
    char key[16];
    std::snprintf(key, sizeof key, "rp%d", i);
    recordRasterPos(key);
  }
  // An invalid raster position draws nothing and does not move; NULL with zero size just moves.
  glRasterPos2f(-10, 5);
  glBitmap(12, 10, 0, 0, 5, 5, kGlyph);
  recordRasterPos("invalid");
  glRasterPos2f(40, 30);
  glBitmap(0, 0, 0, 0, 7.5f, -2.25f, nullptr);
  recordRasterPos("null_move");
  glBitmap(12, 10, 0, 0, 0, 0, kGlyph);
  glBitmap(-1, 10, 0, 0, 0, 0, kGlyph);
  conf::record("err_negative", glGetError());
}

// Unpack modes: LSB first, alignment 4 with odd row bytes, row length and skips.
CONF_CASE(bitmap_unpack_modes, "bitmap", 64, 32) {
  ortho(64, 32);
  GLubyte big[64];
  for (int i = 0; i < 64; ++i) big[i] = GLubyte((i * 37) ^ 0x5A);
  glColor3f(1, 1, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glRasterPos2i(2, 2);
  glBitmap(13, 9, 0, 0, 0, 0, big);  // rows of 2 bytes padded to 4
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  glColor3f(1, 0.3f, 0.3f);
  glRasterPos2i(20, 2);
  glBitmap(13, 9, 0, 0, 0, 0, big);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 24);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 5);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
  glColor3f(0.3f, 1, 0.3f);
  glRasterPos2i(40, 4);
  glBitmap(15, 12, 0, 0, 0, 0, big);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
}

// The raster colour (not the current colour), the raster z through the depth test, the alpha
// test, and a texture sampled at the raster texture coordinates.
CONF_CASE(bitmap_fragment_ops, "bitmap depth alpha-test", 64, 32) {
  ortho(64, 32);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glEnable(GL_DEPTH_TEST);
  glColor3f(0.2f, 0.2f, 0.8f);
  glBegin(GL_QUADS);  // a wall at window depth 0.5 over the left half
  glVertex3f(0, 0, 0), glVertex3f(32, 0, 0), glVertex3f(32, 32, 0), glVertex3f(0, 32, 0);
  glEnd();
  glColor3f(1, 1, 0);
  glRasterPos3f(10, 4, 0.4f);  // in front of the wall (z 0.3)
  glColor3f(0, 0, 0);          // the raster colour was taken at glRasterPos
  for (int i = 0; i < 4; ++i) glBitmap(12, 10, 0, 0, 12, 0, kGlyph);
  glColor3f(0, 1, 1);
  glRasterPos3f(10, 18, -0.6f);  // behind the wall (z 0.8): only the right half shows
  for (int i = 0; i < 4; ++i) glBitmap(12, 10, 0, 0, 12, 0, kGlyph);
  // The reference batches bitmaps and draws the batch at its next flush with the state of then
  // (probed: disabling the depth test right after these draws them untested); glFlush draws it
  // now, with the state the bitmaps were given under.
  glFlush();
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.5f);
  glColor4f(1, 0, 1, 0.4f);  // killed
  glRasterPos2f(2, 28);
  glBitmap(12, 10, 0, 6, 0, 0, kGlyph);
  glFlush();
  glDisable(GL_ALPHA_TEST);
  // A texture at the raster texture coordinates: one texel colours the whole bitmap.
  GLubyte tex[4 * 4 * 4];
  for (int i = 0; i < 64; ++i) tex[i] = GLubyte(i * 13 + 40);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glColor3f(1, 1, 1);
  glTexCoord2f(0.6f, 0.3f);
  glRasterPos2f(50, 20);
  glBitmap(12, 10, 0, 0, 0, 0, kGlyph);
  glDisable(GL_TEXTURE_2D);
}

// Text the legacy way: one display list per glyph (a bitmap and its advance), glListBase and
// glCallLists over a string.
CONF_CASE(bitmap_text_display_lists, "bitmap lists", 96, 32) {
  ortho(96, 32);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  GLubyte glyphs[8][16];
  for (int g = 0; g < 8; ++g)
    for (int r = 0; r < 8; ++r) {
      glyphs[g][2 * r] = GLubyte(((g + 1) * 0x35 + r * 0x47) & 0xFE);
      glyphs[g][2 * r + 1] = GLubyte(r == 0 || r == 7 ? 0xC0 : 0x40);
    }
  const GLuint base = glGenLists(8);
  for (int g = 0; g < 8; ++g) {
    glNewList(base + GLuint(g), GL_COMPILE);
    glBitmap(10, 8, 0.5f, 1, 11, 0, glyphs[g]);
    glEndList();
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);  // the lists keep the bitmaps as compiled
  glColor3f(1, 0.9f, 0.3f);
  glRasterPos2f(3.5f, 20.25f);
  glListBase(base);
  const GLubyte text[] = {0, 1, 2, 3, 4, 5, 6, 7};
  glCallLists(8, GL_UNSIGNED_BYTE, text);
  glColor3f(0.4f, 1, 0.8f);
  glRasterPos2f(6, 6);
  const GLubyte text2[] = {7, 3, 3, 1, 0, 5};
  glCallLists(6, GL_UNSIGNED_BYTE, text2);
  glListBase(0);
  recordRasterPos("after_text");
}
