// conformance/cases/tex_multitexture.cpp — multitexture against the reference (GL 1.5 §2.7,
// §3.8.15–16): 2 to 4 units chained in order, each with its own texture, env mode, env colour,
// enable, texture matrix and texture coordinates (glActiveTexture, glMultiTexCoord*); disabled
// and incomplete units passing the colour through; the 1D < 2D < 3D target priority (tag
// multitexture).
//
// Textures are NEAREST and generated in code; every unit's texel footprint is a whole number of
// pixels and each texture matrix scales by powers of two, rotates by quarter turns or shifts by
// whole texels, so pixel centres never fall on texel edges and the env chain decides the pixels.
#include "CaseUtil.h"

namespace {

using conf::pixelOrtho;

unsigned char texelByte(int x, int y, int z, int c, unsigned seed) { return conf::hashedTexelByte(x, y, z, c, seed); }

void nearest(GLenum target) {
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

// An 8×8 2D texture of `internalFormat` (uploaded as RGBA bytes) on the active unit.
void makeTexture2D(GLuint name, GLenum internalFormat, unsigned seed) {
  unsigned char px[8 * 8 * 4];
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 4; ++c) px[(y * 8 + x) * 4 + c] = texelByte(x, y, 0, c, seed);
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(internalFormat), 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  nearest(GL_TEXTURE_2D);
}

// Selects `unit`, enables TEXTURE_2D there and gives it a texture and an env mode.
void unit2D(int unit, GLuint name, GLenum internalFormat, GLenum mode, unsigned seed) {
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glEnable(GL_TEXTURE_2D);
  makeTexture2D(name, internalFormat, seed);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(mode));
}

void envColor(float r, float g, float b, float a) {
  const GLfloat c[4] = {r, g, b, a};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
}

const float kCorners[4][4] = {
    {0.95f, 0.85f, 0.6f, 1.0f}, {0.7f, 1.0f, 0.8f, 0.7f}, {0.8f, 0.75f, 1.0f, 0.4f}, {1.0f, 0.9f, 0.95f, 0.9f}};

// Per-unit texture coordinates at the four corners of a quad: (s0 + ds·u, t0 + dt·v).
struct UnitCoords {
  float s0 = 0, t0 = 0, ds = 1, dt = 1;
  bool flip = false;  // mirror both directions: (1 − s, 1 − t) at the corners
};

// A quad (x0, y0)–(x1, y1) with the smooth primary colour and coordinates on units 0..n−1.
void multiQuad(float x0, float y0, float x1, float y1, int n, const UnitCoords* uc) {
  const float xy[4][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  const float uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  glBegin(GL_QUADS);
  for (int k = 0; k < 4; ++k) {
    glColor4fv(kCorners[k]);
    for (int u = 0; u < n; ++u) {
      const float a = uc[u].flip ? 1 - uv[k][0] : uv[k][0], b = uc[u].flip ? 1 - uv[k][1] : uv[k][1];
      glMultiTexCoord2f(GLenum(GL_TEXTURE0 + u), uc[u].s0 + uc[u].ds * a, uc[u].t0 + uc[u].dt * b);
    }
    glVertex2f(xy[k][0], xy[k][1]);
  }
  glEnd();
}

}  // namespace

// A base texture MODULATEd by a LUMINANCE light map on unit 1 with coordinates over half the
// map (a texel is 8 × 8 pixels on unit 0, 16 × 16 on unit 1).
CONF_CASE(multitex_two_units_lightmap, "multitexture", 64, 64) {
  pixelOrtho(64, 64);
  unit2D(0, 1, GL_RGB, GL_MODULATE, 1);
  unit2D(1, 2, GL_LUMINANCE, GL_MODULATE, 2);
  const UnitCoords uc[2] = {{}, {0.25f, 0.5f, 0.5f, 0.5f, false}};
  multiQuad(0, 0, 64, 64, 2, uc);
}

// REPLACE on unit 0, then DECAL of an RGBA texture whose alpha mixes it in, with unit 1's
// coordinates mirrored.
CONF_CASE(multitex_replace_then_decal, "multitexture", 64, 64) {
  pixelOrtho(64, 64);
  unit2D(0, 1, GL_RGB, GL_REPLACE, 3);
  unit2D(1, 2, GL_RGBA, GL_DECAL, 4);
  UnitCoords uc[2];
  uc[1].flip = true;
  multiQuad(0, 0, 64, 64, 2, uc);
}

// Three units: MODULATE (RGBA), BLEND of an INTENSITY texture with its own env colour, ADD of
// an ALPHA texture (RGB passes, alpha multiplies).
CONF_CASE(multitex_three_units_modulate_blend_add, "multitexture", 64, 64) {
  pixelOrtho(64, 64);
  unit2D(0, 1, GL_RGBA, GL_MODULATE, 5);
  unit2D(1, 2, GL_INTENSITY, GL_BLEND, 6);
  envColor(0.1f, 0.8f, 0.3f, 0.6f);
  unit2D(2, 3, GL_ALPHA, GL_ADD, 7);
  envColor(1, 0, 1, 1);  // not read by ADD
  const UnitCoords uc[3] = {{}, {0, 0, 2, 2, false}, {0.5f, 0, 0.5f, 1, false}};
  glActiveTexture(GL_TEXTURE1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  multiQuad(0, 0, 64, 64, 3, uc);
}

// Four units, each with its own texture matrix: identity; scale 2 (REPEAT); a quarter turn
// about the centre; a shift by (2, 1) texels. Envs MODULATE, ADD, MODULATE, BLEND.
CONF_CASE(multitex_four_units_texture_matrices, "multitexture", 64, 64) {
  pixelOrtho(64, 64);
  const GLenum fmt[4] = {GL_RGBA, GL_LUMINANCE, GL_RGB, GL_LUMINANCE_ALPHA};
  const GLenum mode[4] = {GL_MODULATE, GL_ADD, GL_MODULATE, GL_BLEND};
  for (int u = 0; u < 4; ++u) {
    unit2D(u, GLuint(u + 1), fmt[u], mode[u], unsigned(10 + u));
    if (u == 1) {
      // The ADD unit's luminance is kept dark so the sum does not saturate everywhere.
      unsigned char px[8 * 8];
      for (int i = 0; i < 64; ++i) px[i] = (unsigned char)((i * 37) % 96);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, px);
    }
    envColor(0.9f, 0.4f, 0.1f, 0.5f);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    if (u == 1) glScalef(2, 2, 1);
    if (u == 2) {
      glTranslatef(0.5f, 0.5f, 0);
      glRotatef(90, 0, 0, 1);
      glTranslatef(-0.5f, -0.5f, 0);
    }
    if (u == 3) glTranslatef(0.25f, 0.125f, 0);
    glMatrixMode(GL_MODELVIEW);
  }
  const UnitCoords uc[4] = {};
  multiQuad(0, 0, 64, 64, 4, uc);
  // The texture matrices stay per unit: unit 0's is still the identity.
  glActiveTexture(GL_TEXTURE0);
  GLfloat m[16];
  glGetFloatv(GL_TEXTURE_MATRIX, m);
  conf::record("unit0_texture_matrix_00", m[0]);
  glActiveTexture(GL_TEXTURE1);
  glGetFloatv(GL_TEXTURE_MATRIX, m);
  conf::record("unit1_texture_matrix_00", m[0]);
}

// Unit 1 is disabled (its REPLACE would cover everything), unit 2 is enabled but incomplete
// (a mipmap filter with only level 0) so it is skipped too, unit 3 MODULATEs.
CONF_CASE(multitex_disabled_and_incomplete_units, "multitexture", 64, 64) {
  pixelOrtho(64, 64);
  unit2D(0, 1, GL_RGBA, GL_MODULATE, 20);
  unit2D(1, 2, GL_RGB, GL_REPLACE, 21);
  glDisable(GL_TEXTURE_2D);
  unit2D(2, 3, GL_RGB, GL_REPLACE, 22);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  unit2D(3, 4, GL_LUMINANCE_ALPHA, GL_MODULATE, 23);
  const UnitCoords uc[4] = {{}, {}, {}, {0, 0, 0.5f, 0.5f, true}};
  multiQuad(0, 0, 64, 64, 4, uc);
  for (int u = 0; u < 4; ++u) {
    glActiveTexture(GLenum(GL_TEXTURE0 + u));
    conf::record(u == 1 ? "unit1_enabled" : u == 2 ? "unit2_enabled" : u == 3 ? "unit3_enabled" : "unit0_enabled",
                 glIsEnabled(GL_TEXTURE_2D));
  }
}

// The target priority within a unit (3D over 2D over 1D, §3.8.15): unit 0 has 1D and 2D
// enabled (2D is used), unit 1 only 1D, unit 2 2D and 3D (3D is used, layer 0 of two).
CONF_CASE(multitex_target_priority, "multitexture", 64, 64) {
  pixelOrtho(64, 64);
  unsigned char px[8 * 8 * 2 * 4];
  // Unit 0: a 1D texture that would turn everything blue, and the 2D texture that wins.
  glActiveTexture(GL_TEXTURE0);
  for (int i = 0; i < 8; ++i) px[i * 4] = 0, px[i * 4 + 1] = 0, px[i * 4 + 2] = 255, px[i * 4 + 3] = 255;
  glBindTexture(GL_TEXTURE_1D, 1);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  nearest(GL_TEXTURE_1D);
  glEnable(GL_TEXTURE_1D);
  unit2D(0, 2, GL_RGB, GL_MODULATE, 30);
  // Unit 1: 1D only, a ramp, ADD.
  glActiveTexture(GL_TEXTURE1);
  for (int i = 0; i < 8; ++i)
    for (int c = 0; c < 4; ++c) px[i * 4 + c] = (unsigned char)(c == 3 ? 255 : 10 * i + 20 * c);
  glBindTexture(GL_TEXTURE_1D, 3);
  glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  nearest(GL_TEXTURE_1D);
  glEnable(GL_TEXTURE_1D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  // Unit 2: a 2D texture and an 8×8×2 3D texture, both enabled: the 3D one is used.
  unit2D(2, 4, GL_RGB, GL_REPLACE, 31);
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x)
        for (int c = 0; c < 4; ++c) px[((z * 8 + y) * 8 + x) * 4 + c] = texelByte(x, y, z, c, 32);
  glBindTexture(GL_TEXTURE_3D, 5);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 8, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  nearest(GL_TEXTURE_3D);
  glEnable(GL_TEXTURE_3D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  const float xy[4][2] = {{0, 0}, {64, 0}, {64, 64}, {0, 64}};
  const float st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  glBegin(GL_QUADS);
  for (int k = 0; k < 4; ++k) {
    glColor4fv(kCorners[k]);
    glMultiTexCoord2f(GL_TEXTURE0, st[k][0], st[k][1]);
    glMultiTexCoord1f(GL_TEXTURE1, st[k][1]);
    glMultiTexCoord3f(GL_TEXTURE2, st[k][1], st[k][0], 0.25f);
    glVertex2f(xy[k][0], xy[k][1]);
  }
  glEnd();
}

// Each unit keeps its own current texture coordinate: unit 1's is set once, outside
// glBegin/glEnd, so it samples one texel everywhere; unit 0's comes per vertex; unit 2's is
// set per vertex through glMultiTexCoord4f with q = 2 (s/q, t/q halve the range).
CONF_CASE(multitex_current_coords_per_unit, "multitexture", 64, 64) {
  pixelOrtho(64, 64);
  unit2D(0, 1, GL_RGBA, GL_MODULATE, 40);
  unit2D(1, 2, GL_RGB, GL_BLEND, 41);
  envColor(0.2f, 0.3f, 0.9f, 1);
  unit2D(2, 3, GL_LUMINANCE, GL_MODULATE, 42);
  glMultiTexCoord2f(GL_TEXTURE1, 0.6875f, 0.3125f);  // the centre of texel (5, 2)
  const float xy[4][2] = {{0, 0}, {64, 0}, {64, 64}, {0, 64}};
  const float st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  glBegin(GL_QUADS);
  for (int k = 0; k < 4; ++k) {
    glColor4fv(kCorners[k]);
    glMultiTexCoord2f(GL_TEXTURE0, st[k][0], st[k][1]);
    glMultiTexCoord4f(GL_TEXTURE2, 2 * st[k][1], 2 * st[k][0], 0, 2);
    glVertex2f(xy[k][0], xy[k][1]);
  }
  glEnd();
  GLfloat cur[4];
  glActiveTexture(GL_TEXTURE1);
  glGetFloatv(GL_CURRENT_TEXTURE_COORDS, cur);
  conf::record("unit1_current_s", cur[0]);
  conf::record("unit1_current_t", cur[1]);
}

// Per-unit env colours: three BLEND units on LUMINANCE, LUMINANCE_ALPHA and INTENSITY textures,
// each blending towards its own TEXTURE_ENV_COLOR; the left half repeats them with the units'
// colours swapped (a uniform change, no new state otherwise).
CONF_CASE(multitex_per_unit_env_colors, "multitexture", 64, 64) {
  pixelOrtho(64, 64);
  const GLenum fmt[3] = {GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY};
  const float col[3][4] = {{0.9f, 0.1f, 0.1f, 0.8f}, {0.1f, 0.9f, 0.2f, 0.3f}, {0.2f, 0.3f, 0.9f, 0.6f}};
  for (int u = 0; u < 3; ++u) {
    unit2D(u, GLuint(u + 1), fmt[u], GL_BLEND, unsigned(50 + u));
    envColor(col[u][0], col[u][1], col[u][2], col[u][3]);
  }
  UnitCoords uc[3];
  uc[1].flip = true;
  multiQuad(32, 0, 64, 64, 3, uc);
  for (int u = 0; u < 3; ++u) {
    glActiveTexture(GLenum(GL_TEXTURE0 + u));
    const int v = (u + 1) % 3;
    envColor(col[v][0], col[v][1], col[v][2], col[v][3]);
  }
  multiQuad(0, 0, 32, 64, 3, uc);
}
