// src/glut/GlutFonts.cpp — glutBitmap* and glutStroke*: characters drawn the way GLUT draws
// them, bitmap glyphs with glBitmap at the raster position (unpack state set to tight, MSB-first
// rows and restored), stroke glyphs as GL_LINE_STRIPs followed by a glTranslatef of the advance.
// Both need core features that may not exist yet (glBitmap/glRasterPos, lines): the calls are
// the right ones, and draw as soon as the core implements them (docs/coverage.md).
#include "GlutFonts.h"

#include <GL/freeglut.h>

#include <algorithm>

#include "GlutState.h"

extern "C" {
// The font handles: only their addresses matter (GLUT_BITMAP_8_BY_13 is &glutBitmap8By13).
FGAPI_DATA void* glutStrokeRoman = nullptr;
FGAPI_DATA void* glutStrokeMonoRoman = nullptr;
FGAPI_DATA void* glutBitmap9By15 = nullptr;
FGAPI_DATA void* glutBitmap8By13 = nullptr;
FGAPI_DATA void* glutBitmapTimesRoman10 = nullptr;
FGAPI_DATA void* glutBitmapTimesRoman24 = nullptr;
FGAPI_DATA void* glutBitmapHelvetica10 = nullptr;
FGAPI_DATA void* glutBitmapHelvetica12 = nullptr;
FGAPI_DATA void* glutBitmapHelvetica18 = nullptr;
}

namespace gl_compat::glut {

const BitmapFont* bitmapFont(const void* font) {
  if (font == GLUT_BITMAP_8_BY_13) return &kBitmap8By13;
  if (font == GLUT_BITMAP_9_BY_15) return &kBitmap9By15;
  if (font == GLUT_BITMAP_TIMES_ROMAN_10) return &kBitmapTimesRoman10;
  if (font == GLUT_BITMAP_TIMES_ROMAN_24) return &kBitmapTimesRoman24;
  if (font == GLUT_BITMAP_HELVETICA_10) return &kBitmapHelvetica10;
  if (font == GLUT_BITMAP_HELVETICA_12) return &kBitmapHelvetica12;
  if (font == GLUT_BITMAP_HELVETICA_18) return &kBitmapHelvetica18;
  return nullptr;
}

const StrokeFont* strokeFont(const void* font) {
  if (font == GLUT_STROKE_ROMAN) return &kStrokeRoman;
  if (font == GLUT_STROKE_MONO_ROMAN) return &kStrokeMonoRoman;
  return nullptr;
}

const BitmapGlyph* bitmapGlyph(const BitmapFont& f, int c) {
  if (c < f.first || c >= f.first + f.count) return nullptr;
  const BitmapGlyph& g = f.glyphs[c - f.first];
  return g.bits || g.advance != 0 ? &g : nullptr;
}

static const StrokeGlyph* strokeGlyph(const StrokeFont& f, int c) {
  if (c < 0 || c >= f.count) return nullptr;
  return &f.glyphs[c];
}

}  // namespace gl_compat::glut

using namespace gl_compat::glut;

static void bitmapCharacter(const BitmapFont& f, int c) {
  const BitmapGlyph* g = bitmapGlyph(f, c);
  if (!g) return;
  glBitmap(g->width, g->height, g->xorig, g->yorig, g->advance, 0.0f, g->bits);
}

static void strokeCharacter(const StrokeFont& f, int c) {
  const StrokeGlyph* g = strokeGlyph(f, c);
  if (!g) return;
  const float* pt = g->points;
  for (int s = 0; s < g->strips; ++s) {
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < g->stripLengths[s]; ++i, pt += 2) glVertex2f(pt[0], pt[1]);
    glEnd();
  }
  glTranslatef(g->advance, 0.0f, 0.0f);
}

// Tight, MSB-first, unswapped rows for glBitmap, restored afterwards (GLUT does the same).
struct UnpackForBitmaps {
  GLint swap = 0, lsb = 0, rowLength = 0, skipRows = 0, skipPixels = 0, alignment = 4;
  UnpackForBitmaps() {
    glGetIntegerv(GL_UNPACK_SWAP_BYTES, &swap);
    glGetIntegerv(GL_UNPACK_LSB_FIRST, &lsb);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &rowLength);
    glGetIntegerv(GL_UNPACK_SKIP_ROWS, &skipRows);
    glGetIntegerv(GL_UNPACK_SKIP_PIXELS, &skipPixels);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
    glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  }
  ~UnpackForBitmaps() {
    glPixelStorei(GL_UNPACK_SWAP_BYTES, swap);
    glPixelStorei(GL_UNPACK_LSB_FIRST, lsb);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, rowLength);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, skipRows);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, skipPixels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
  }
};

extern "C" {

FGAPI void FGAPIENTRY glutBitmapCharacter(void* font, int character) {
  const BitmapFont* f = bitmapFont(font);
  if (!f) return warning("glutBitmapCharacter: not a bitmap font");
  UnpackForBitmaps unpack;
  bitmapCharacter(*f, character);
}

FGAPI void FGAPIENTRY glutBitmapString(void* font, const unsigned char* string) {
  const BitmapFont* f = bitmapFont(font);
  if (!f) return warning("glutBitmapString: not a bitmap font");
  if (!string) return;
  UnpackForBitmaps unpack;
  // A newline goes back to the start of the string's first line, one font height down
  // (freeglut).
  float x = 0;
  for (const unsigned char* c = string; *c; ++c) {
    if (*c == '\n') {
      glBitmap(0, 0, 0, 0, -x, float(-f->height), nullptr);
      x = 0;
    } else {
      const BitmapGlyph* g = bitmapGlyph(*f, *c);
      if (!g) continue;
      bitmapCharacter(*f, *c);
      x += g->advance;
    }
  }
}

FGAPI int FGAPIENTRY glutBitmapWidth(void* font, int character) {
  const BitmapFont* f = bitmapFont(font);
  if (!f) return 0;
  const BitmapGlyph* g = bitmapGlyph(*f, character);
  return g ? int(g->advance) : 0;
}

FGAPI int FGAPIENTRY glutBitmapLength(void* font, const unsigned char* string) {
  const BitmapFont* f = bitmapFont(font);
  if (!f || !string) return 0;
  // The longest line (freeglut).
  int longest = 0, line = 0;
  for (const unsigned char* c = string; *c; ++c) {
    if (*c == '\n') {
      longest = std::max(longest, line);
      line = 0;
    } else if (const BitmapGlyph* g = bitmapGlyph(*f, *c)) {
      line += int(g->advance);
    }
  }
  return std::max(longest, line);
}

FGAPI int FGAPIENTRY glutBitmapHeight(void* font) {
  const BitmapFont* f = bitmapFont(font);
  return f ? f->height : 0;
}

FGAPI void FGAPIENTRY glutStrokeCharacter(void* font, int character) {
  const StrokeFont* f = strokeFont(font);
  if (!f) return warning("glutStrokeCharacter: not a stroke font");
  strokeCharacter(*f, character);
}

FGAPI void FGAPIENTRY glutStrokeString(void* font, const unsigned char* string) {
  const StrokeFont* f = strokeFont(font);
  if (!f) return warning("glutStrokeString: not a stroke font");
  if (!string) return;
  // A newline returns to the line's start and moves one font height down (freeglut).
  float x = 0;
  for (const unsigned char* c = string; *c; ++c) {
    if (*c == '\n') {
      glTranslatef(-x, -f->height, 0.0f);
      x = 0;
    } else if (const StrokeGlyph* g = strokeGlyph(*f, *c)) {
      strokeCharacter(*f, *c);
      x += g->advance;
    }
  }
}

FGAPI GLfloat FGAPIENTRY glutStrokeWidthf(void* font, int character) {
  const StrokeFont* f = strokeFont(font);
  if (!f) return 0;
  const StrokeGlyph* g = strokeGlyph(*f, character);
  return g ? g->advance : 0;
}

FGAPI int FGAPIENTRY glutStrokeWidth(void* font, int character) {
  return int(glutStrokeWidthf(font, character) + 0.5f);
}

FGAPI GLfloat FGAPIENTRY glutStrokeLengthf(void* font, const unsigned char* string) {
  const StrokeFont* f = strokeFont(font);
  if (!f || !string) return 0;
  float longest = 0, line = 0;
  for (const unsigned char* c = string; *c; ++c) {
    if (*c == '\n') {
      longest = std::max(longest, line);
      line = 0;
    } else if (const StrokeGlyph* g = strokeGlyph(*f, *c)) {
      line += g->advance;
    }
  }
  return std::max(longest, line);
}

FGAPI int FGAPIENTRY glutStrokeLength(void* font, const unsigned char* string) {
  return int(glutStrokeLengthf(font, string) + 0.5f);
}

FGAPI GLfloat FGAPIENTRY glutStrokeHeight(void* font) {
  const StrokeFont* f = strokeFont(font);
  return f ? f->height : 0;
}

}  // extern "C"
