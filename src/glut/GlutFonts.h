// src/glut/GlutFonts.h — the GLUT fonts: bitmap fonts as glBitmap arguments per character,
// stroke fonts as line strips in font units (GlutFontData.cpp holds the data).
#pragma once

#include <cstdint>

namespace gl_compat::glut {

struct BitmapGlyph {
  int width = 0, height = 0;     // bitmap size in pixels
  float xorig = 0, yorig = 0;    // glBitmap's origin: pixels left of / below the bitmap's corner
  float advance = 0;             // glBitmap's xmove
  const uint8_t* bits = nullptr; // rows bottom first, each (width+7)/8 bytes, MSB first
};

struct BitmapFont {
  const char* name;
  int height;  // glutBitmapHeight: the font's line spacing (ascent + descent)
  int first, count;
  const BitmapGlyph* glyphs;
};

struct StrokeGlyph {
  float advance = 0;
  int strips = 0;
  const uint16_t* stripLengths = nullptr;  // points per strip
  const float* points = nullptr;           // x, y pairs, all strips in order
};

struct StrokeFont {
  const char* name;
  float height;  // glutStrokeHeight
  int count;
  const StrokeGlyph* glyphs;
};

// NULL when `font` is not one of the GLUT font handles (GLUT_BITMAP_8_BY_13 ...).
const BitmapFont* bitmapFont(const void* font);
const StrokeFont* strokeFont(const void* font);
const BitmapGlyph* bitmapGlyph(const BitmapFont& f, int c);

// The font objects (GlutFontData.cpp).
extern const BitmapFont kBitmap8By13, kBitmap9By15, kBitmapTimesRoman10, kBitmapTimesRoman24,
    kBitmapHelvetica10, kBitmapHelvetica12, kBitmapHelvetica18;
extern const StrokeFont kStrokeRoman, kStrokeMonoRoman;

}  // namespace gl_compat::glut
