// conformance/cases/tex_sampling_lod.cpp — level of detail and mip selection against the
// reference (tags lod, mipmap; SPEC_NOTES 0, 3.1, 3.4, 7.1–7.4): object and unit LOD bias, MIN/MAX
// LOD, BASE/MAX level, the min/mag switch, a MAX_LEVEL below BASE_LEVEL, mipmapped ground planes
// in perspective, explicit levels per mip filter, GENERATE_MIPMAP, gluBuild2DMipmaps.
//
// λ is set by affine quads (constant derivatives: a band whose s spans k texels per pixel has
// λ = log2 k) or by bias, and kept away from integers and k + ½ (where the profiles' tie rules
// differ or one float ulp would flip a level), except where a case says it tests the switch.
#include <cmath>

#include "tex_sampling_util.h"

namespace {

// Solid, clearly different levels 0..6 of a 64x64 texture.
const unsigned char kLevelColors[7][4] = {{230, 40, 40, 255},  {40, 200, 60, 230}, {50, 80, 230, 200},
                                          {230, 220, 50, 170}, {40, 220, 220, 140}, {220, 60, 220, 110},
                                          {250, 250, 250, 80}};

void solidChain(int size = 64, int base = 0) {
  for (int lv = base, n = size; n >= 1; ++lv, n /= 2) texs::uploadSolid(lv, n, n, kLevelColors[lv % 7]);
}

// A band (x0, y0)-(x0 + w, y0 + h) sampling `ratio` texels per pixel of a `texSize` texture along s
// (and t), starting at texel offset 0.3 so no pixel centre sits on a texel edge.
void band(float x0, float y0, float w, float h, float ratio, int texSize) {
  const float s0 = 0.3f / texSize, t0 = 0.3f / texSize;
  texs::quadST(x0, y0, x0 + w, y0 + h, s0, s0 + ratio * w / texSize, t0, t0 + ratio * h / texSize);
}

void setup(int w, int h) {
  conf::pixelOrtho(w, h);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glColor4f(1, 1, 1, 1);
}

}  // namespace

// TEXTURE_LOD_BIAS of the object selects the level at one texel per pixel: λ = bias in four
// bands (0.3, 1.2, 2.7 and −0.6, which magnifies). The reference rounds the bias to 1/256.
CONF_CASE(tex_sampling_lod_bias_object, "lod", 128, 128) {
  setup(128, 128);
  solidChain();
  texs::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  const float bias[4] = {0.3f, 1.2f, 2.7f, -0.6f};
  for (int b = 0; b < 4; ++b) {
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, bias[b]);
    band(0, 32.0f * b, 128, 32, 1.0f, 64);
  }
}

// The unit's bias (GL_TEXTURE_FILTER_CONTROL) adds to the object's; the sum is clamped to ±16.
CONF_CASE(tex_sampling_lod_bias_unit, "lod", 128, 128) {
  setup(128, 128);
  solidChain();
  texs::filters(GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST);
  const float unit[4] = {0.8f, -1.0f, 17.0f, 2.1f}, object[4] = {0.6f, 2.2f, 3.0f, -3.3f};
  for (int b = 0; b < 4; ++b) {
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, unit[b]);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, object[b]);
    band(0, 32.0f * b, 128, 32, 1.0f, 64);
  }
}

// MIN_LOD 1.3 and MAX_LOD 2.6 clamp λ from geometry (1, 2, 4.6 and 12 texels per pixel).
CONF_CASE(tex_sampling_lod_min_max, "lod", 128, 128) {
  setup(128, 128);
  solidChain();
  texs::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1.3f);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 2.6f);
  const float ratio[4] = {1.0f, 2.0f, 4.6f, 12.0f};
  for (int b = 0; b < 4; ++b) band(0, 32.0f * b, 128, 32, ratio[b], 64);
}

// A negative MIN_LOD and a MAX_LOD below 0: magnification everywhere except where λ exceeds
// both, plus NEAREST_MIPMAP_NEAREST under MAX_LOD 1.2.
CONF_CASE(tex_sampling_lod_clamp_edges, "lod", 128, 128) {
  setup(128, 128);
  solidChain();
  texs::filters(GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -2.0f);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 2.3f);
  band(0, 0, 128, 32, 0.4f, 64);
  band(0, 32, 128, 32, 9.0f, 64);
  GLuint t2 = 0;
  glGenTextures(1, &t2);
  glBindTexture(GL_TEXTURE_2D, t2);
  solidChain();
  texs::filters(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1.2f);
  band(0, 64, 128, 32, 2.8f, 64);
  band(0, 96, 128, 32, 1.3f, 64);
}

// BASE_LEVEL 1 and MAX_LEVEL 3: λ counts from level 1's size; levels 0 and 4.. are never read.
CONF_CASE(tex_sampling_lod_base_max_level, "lod mipmap", 128, 128) {
  setup(128, 128);
  solidChain();
  texs::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 3);
  // Texels per pixel of level 1 (32x32): 0.6 (magnified), 1.3, 3.1, 20.
  const float ratio[4] = {0.6f, 1.3f, 3.1f, 20.0f};
  for (int b = 0; b < 4; ++b) band(0, 32.0f * b, 128, 32, ratio[b], 32);
}

// The min/mag switch: MAG = LINEAR with MIN = NEAREST_MIPMAP_NEAREST at λ = 0.25 (bias): the
// spec magnifies (c = 0.5), the reference minifies (c = 0, SPEC_NOTES 0); MIN = NEAREST with
// MAG = LINEAR at λ = ±0.2; MIN = LINEAR with MAG = NEAREST at λ = 0.3 and −0.3.
CONF_CASE(tex_sampling_lod_minmag_switch, "lod", 128, 128) {
  setup(128, 128);
  texs::uploadChain(GL_RGBA, 32, 32);
  const struct {
    GLenum minF, magF;
    float bias;
  } bands[4] = {{GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, 0.25f},
                {GL_NEAREST, GL_LINEAR, 0.2f},
                {GL_NEAREST, GL_LINEAR, -0.2f},
                {GL_LINEAR, GL_NEAREST, 0.3f}};
  for (int b = 0; b < 4; ++b) {
    texs::filters(bands[b].minF, bands[b].magF);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, bands[b].bias);
    // Left half 1:1, so λ = bias (s offset 0.3 texel: LINEAR and NEAREST differ); right half
    // magnified 4x (λ = bias − 2).
    band(0, 32.0f * b, 64, 32, 1.0f, 32);
    band(64, 32.0f * b, 64, 32, 0.25f, 32);
  }
}

// MAX_LEVEL below BASE_LEVEL: with LINEAR the reference keeps the unit on and samples (0,0,0,0)
// (probed); with a mipmap filter the texture is incomplete and the unit passes the primary
// colour. A mipmap filter over a chain with a missing level: incomplete too.
CONF_CASE(tex_sampling_lod_incomplete, "lod", 128, 128) {
  setup(128, 128);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glColor4f(0.3f, 0.5f, 0.7f, 0.9f);
  GLuint t[3] = {0, 0, 0};
  glGenTextures(3, t);
  glBindTexture(GL_TEXTURE_2D, t[0]);
  solidChain(32);
  texs::filters(GL_LINEAR, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1);
  band(0, 0, 128, 32, 0.5f, 32);
  glBindTexture(GL_TEXTURE_2D, t[1]);
  solidChain(32);
  texs::filters(GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1);
  band(0, 32, 128, 32, 0.5f, 32);
  glBindTexture(GL_TEXTURE_2D, t[2]);
  texs::uploadSolid(0, 32, 32, kLevelColors[0]);
  texs::uploadSolid(1, 16, 16, kLevelColors[1]);
  texs::uploadSolid(3, 4, 4, kLevelColors[3]);  // level 2 missing
  texs::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  band(0, 64, 128, 32, 2.5f, 32);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 1);  // now complete: levels 0..1
  band(0, 96, 128, 32, 2.3f, 32);
}

// A rotated square (30°): both derivatives non-zero, where llvmpipe's ρ² and piecewise-linear log2
// differ from the exact λ; three scales.
CONF_CASE(tex_sampling_lod_rotated, "lod mipmap", 128, 128) {
  setup(128, 128);
  texs::uploadChain(GL_RGBA, 64, 64);
  texs::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  const float scale[3] = {1.7f, 3.3f, 6.1f};
  const float cx[3] = {32, 96, 64}, cy[3] = {32, 32, 96};
  for (int k = 0; k < 3; ++k) {
    const float a = 0.5235988f, c = std::cos(a) * 30.0f, s = std::sin(a) * 30.0f;
    const float px[4] = {-c + s, c + s, c - s, -c - s}, py[4] = {-s - c, s - c, s + c, -s + c};
    const float st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    glBegin(GL_QUADS);
    for (int v = 0; v < 4; ++v) {
      glTexCoord2f(st[v][0] * scale[k], st[v][1] * scale[k]);
      glVertex2f(cx[k] + px[v], cy[k] + py[v]);
    }
    glEnd();
  }
}

// A ground plane to the horizon in a w x h viewport, LINEAR_MIPMAP_LINEAR over levels of distinct
// solid colours: every level transition and the trilinear weights are visible.
static void groundLevels(int w, int h) {
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  solidChain();
  texs::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  texs::groundPlane(w, h, 6.0f);
}
// The same plane with patterned levels and MODULATE.
static void groundPattern(int w, int h) {
  glEnable(GL_TEXTURE_2D);
  glColor4f(0.9f, 0.8f, 1.0f, 1.0f);
  texs::uploadChain(GL_RGBA, 64, 64);
  texs::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  texs::groundPlane(w, h, 5.0f);
}
CONF_CASE(tex_sampling_mipmap_ground_levels, "mipmap", 128, 128) { groundLevels(128, 128); }
CONF_CASE(tex_sampling_mipmap_ground_pattern, "mipmap", 128, 128) { groundPattern(128, 128); }

// The same two planes at odd heights: the reference pairs its quad rows from the top of its
// y-down buffer (GL rows H-1/H-2, ..., 0/-1), so one LOD per quad falls on other row pairs
// than at an even height (Setup::rowParity); without that pairing 4469 and 6024 pixels miss
// the bar (max 83 and 31). With more than one raster thread the tile rows shift with it
// (TileBinner::rowShift_).
CONF_CASE(tex_sampling_mipmap_ground_levels_odd, "mipmap lod", 96, 95) { groundLevels(96, 95); }
CONF_CASE(tex_sampling_mipmap_ground_pattern_odd, "mipmap", 131, 97) { groundPattern(131, 97); }

// A checker through gluBuild2DMipmaps (SGI's rounding, byte-exact in both), on the plane.
CONF_CASE(tex_sampling_mipmap_ground_glu, "mipmap", 128, 128) {
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  std::vector<unsigned char> px(48 * 40 * 3);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 48; ++x) {
      const bool on = ((x / 6) + (y / 5)) & 1;
      unsigned char* p = &px[(std::size_t(y) * 48 + x) * 3];
      p[0] = on ? 240 : 30, p[1] = on ? 200 : 60, p[2] = (unsigned char)(x * 5);
    }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 48, 40, GL_RGB, GL_UNSIGNED_BYTE, px.data());
  texs::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  texs::groundPlane(128, 128, 8.0f);
}

// Explicit levels read by each mip filter at λ ≈ 1.3 (bottom half) and 2.7 (top half) in four
// quadrants: NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR,
// LINEAR_MIPMAP_LINEAR.
CONF_CASE(tex_sampling_mipmap_filters, "mipmap tex-filter", 128, 128) {
  setup(128, 128);
  const GLenum f[4] = {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
                       GL_LINEAR_MIPMAP_LINEAR};
  GLuint t[4];
  glGenTextures(4, t);
  for (int q = 0; q < 4; ++q) {
    glBindTexture(GL_TEXTURE_2D, t[q]);
    texs::uploadChain(GL_RGBA, 64, 64);
    texs::filters(f[q], GL_LINEAR);
    const float x0 = float((q & 1) * 64), y0 = float((q >> 1) * 64);
    band(x0, y0, 64, 32, 2.46f, 64);
    band(x0, y0 + 32, 64, 32, 6.5f, 64);
  }
}

// GENERATE_MIPMAP: levels made from level 0 at upload (and again after a sub-image update),
// read at λ ≈ 1.3, 2.4 and 3.7.
CONF_CASE(tex_sampling_mipmap_generate, "mipmap", 128, 128) {
  setup(128, 128);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  texs::uploadChain(GL_RGBA, 64, 64, false);
  std::vector<unsigned char> sub = texs::pattern(16, 16, 3);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 8, 8, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, sub.data());
  texs::filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
  band(0, 0, 128, 32, 2.46f, 64);
  band(0, 32, 128, 32, 5.3f, 64);
  band(0, 64, 128, 32, 13.0f, 64);
  texs::filters(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
  band(0, 96, 128, 32, 3.1f, 64);
}

// Exact ties: λ = 0.5, 1.5, 2.5, 3.5 from the bias at one texel per pixel (ρ = 1 exactly:
// a 64-wide band over s 0..2 of a 64² texture... the derivative is 1/64 in every quad).
// NEAREST_MIPMAP_NEAREST: the reference rounds half to even (levels 0, 2, 2, 4; SPEC_NOTES 0),
// the spec takes 0, 1, 2, 3.
CONF_CASE(tex_sampling_lod_nearest_ties, "lod mipmap", 128, 128) {
  setup(128, 128);
  solidChain();
  texs::filters(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
  const float bias[4] = {0.5f, 1.5f, 2.5f, 3.5f};
  for (int b = 0; b < 4; ++b) {
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, bias[b]);
    texs::quadST(0, 32.0f * b, 128, 32.0f * b + 32, 0.25f, 2.25f, 0.25f, 0.75f);
  }
}

// Ties from geometry: ddx = (f, f) texels, ddy = (0, ½) gives ρ² = 2f² = 2, 8, 32 exactly
// (λ = 0.5, 1.5, 2.5), with default LOD parameters — where the reference rounds ties up — and
// with MIN_LOD 0.25, where it rounds them to even (probed; SampleLod.h nearestMipLevel).
CONF_CASE(tex_sampling_lod_geometry_ties, "lod mipmap", 96, 64) {
  setup(96, 64);
  solidChain();
  texs::filters(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
  const float f[3] = {1, 2, 4};
  for (int half = 0; half < 2; ++half) {
    if (half == 1) glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 0.25f);
    for (int b = 0; b < 3; ++b) {
      const float x0 = 32.0f * b, y0 = 32.0f * half, s = f[b] * 32 / 64;  // 32 px wide bands
      glBegin(GL_QUADS);
      glTexCoord2f(0, 0); glVertex2f(x0, y0);
      glTexCoord2f(s, s); glVertex2f(x0 + 32, y0);
      glTexCoord2f(s, s + 0.25f); glVertex2f(x0 + 32, y0 + 32);
      glTexCoord2f(0, 0.25f); glVertex2f(x0, y0 + 32);
      glEnd();
    }
  }
}
