// conformance/cases/tex_env.cpp — the texture environment against the reference: every legacy
// mode (REPLACE, MODULATE, DECAL, BLEND, ADD) on every base format with TEXTURE_ENV_COLOR and a
// smooth primary colour (tag tex-env), and GL_COMBINE: every function, source, operand and
// scale, the GL 1.4 crossbar, ATI_texture_env_combine3 (tag combine). SPEC_NOTES 2.
//
// So that the env arithmetic, not filtering, decides the pixels: textures are NEAREST, 8×8,
// generated in code, drawn on axis-aligned quads whose sides are whole multiples of the texel
// footprint, so every pixel centre lies inside a texel, never on a texel edge.
#include "CaseUtil.h"

#ifndef GL_MODULATE_ADD_ATI  // ATI_texture_env_combine3 (Debian's glext.h has it; ours not yet)
#define GL_MODULATE_ADD_ATI 0x8744
#define GL_MODULATE_SIGNED_ADD_ATI 0x8745
#define GL_MODULATE_SUBTRACT_ATI 0x8746
#endif

namespace {

using conf::pixelOrtho;

// One byte of an 8×8 texel pattern (CaseUtil.h).
unsigned char texelByte(int x, int y, int c, unsigned seed) { return conf::hashedTexelByte(x, y, 0, c, seed); }

// Binds a new 8×8 NEAREST texture of `internalFormat` (uploaded as RGBA bytes) to TEXTURE_2D of
// the active unit, named `name`.
void makeTexture(GLuint name, GLenum internalFormat, unsigned seed) {
  unsigned char px[8 * 8 * 4];
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 4; ++c) px[(y * 8 + x) * 4 + c] = texelByte(x, y, c, seed);
  glBindTexture(GL_TEXTURE_2D, name);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(internalFormat), 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

// Smooth corner colours for the primary colour (alpha varies too).
const float kCorners[4][4] = {
    {1.0f, 0.2f, 0.1f, 1.0f}, {0.1f, 0.9f, 0.3f, 0.6f}, {0.2f, 0.3f, 1.0f, 0.15f}, {0.9f, 0.8f, 0.2f, 0.85f}};

// A quad from (x0, y0) to (x1, y1) with texture coordinates 0..1 on every unit in `units`
// (bit n: TEXTURE n) and the smooth primary colour.
void texQuad(float x0, float y0, float x1, float y1, unsigned units = 1) {
  const float xy[4][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  const float st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  glBegin(GL_QUADS);
  for (int k = 0; k < 4; ++k) {
    glColor4fv(kCorners[k]);
    if (units & 1u) glTexCoord2f(st[k][0], st[k][1]);  // unit 0 through the GL 1.0 call
    for (unsigned u = 1; u < 8; ++u)
      if (units >> u & 1u) glMultiTexCoord2f(GL_TEXTURE0 + u, st[k][0], st[k][1]);
    glVertex2f(xy[k][0], xy[k][1]);
  }
  glEnd();
}

void envColor(float r, float g, float b, float a) {
  const GLfloat c[4] = {r, g, b, a};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
}

const GLenum kBases[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};

// One legacy mode on all six base formats: a 3 × 2 grid of 40 × 64 quads (5 × 8 pixels a
// texel) in a 128 × 128 viewport.
void legacyGrid(GLenum mode, const GLenum (&formats)[6]) {
  pixelOrtho(128, 128);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(mode));
  envColor(0.3f, 0.6f, 0.9f, 0.45f);
  for (int k = 0; k < 6; ++k) {
    makeTexture(GLuint(k + 1), formats[k], unsigned(k) + 1u);
    const float x = 2.0f + 42.0f * float(k % 3), y = 64.0f * float(k / 3);
    texQuad(x, y, x + 40, y + 64);
  }
}

// Sets COMBINE with RGB function `rgb` over (s0, s1, s2)/(o0, o1, o2) and alpha function
// `alpha` over (a0, a1, a2)/(p0, p1, p2).
struct Combine {
  GLenum rgb = GL_MODULATE, alpha = GL_MODULATE;
  GLenum src[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  GLenum op[3] = {GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA};
  GLenum srcA[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  GLenum opA[3] = {GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
  float rgbScale = 1, alphaScale = 1;
  void apply() const {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GLint(rgb));
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GLint(alpha));
    for (int i = 0; i < 3; ++i) {
      glTexEnvi(GL_TEXTURE_ENV, GLenum(GL_SOURCE0_RGB + i), GLint(src[i]));
      glTexEnvi(GL_TEXTURE_ENV, GLenum(GL_OPERAND0_RGB + i), GLint(op[i]));
      glTexEnvi(GL_TEXTURE_ENV, GLenum(GL_SOURCE0_ALPHA + i), GLint(srcA[i]));
      glTexEnvi(GL_TEXTURE_ENV, GLenum(GL_OPERAND0_ALPHA + i), GLint(opA[i]));
    }
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, rgbScale);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, alphaScale);
  }
};

// Four 32 × 32 quadrants of a 64 × 64 viewport (4 pixels a texel), each with its own combine
// state on unit 0 and an RGBA texture.
void quadrants(const Combine (&c)[4], float envR = 0.35f, float envG = 0.55f, float envB = 0.8f, float envA = 0.4f) {
  pixelOrtho(64, 64);
  glEnable(GL_TEXTURE_2D);
  makeTexture(1, GL_RGBA, 7);
  envColor(envR, envG, envB, envA);
  for (int k = 0; k < 4; ++k) {
    c[k].apply();
    const float x = 32.0f * float(k & 1), y = 32.0f * float(k >> 1);
    texQuad(x, y, x + 32, y + 32);
  }
}

}  // namespace

// --- tex-env: the legacy modes -------------------------------------------------------------

CONF_CASE(tex_env_replace_formats, "tex-env", 128, 128) { legacyGrid(GL_REPLACE, kBases); }
CONF_CASE(tex_env_modulate_formats, "tex-env", 128, 128) { legacyGrid(GL_MODULATE, kBases); }
// DECAL on ALPHA/L/LA/I is undefined by the spec; the reference passes (Cp, Ap) (SPEC_NOTES 0).
CONF_CASE(tex_env_decal_formats, "tex-env", 128, 128) { legacyGrid(GL_DECAL, kBases); }
CONF_CASE(tex_env_blend_formats, "tex-env", 128, 128) { legacyGrid(GL_BLEND, kBases); }
CONF_CASE(tex_env_add_formats, "tex-env", 128, 128) { legacyGrid(GL_ADD, kBases); }

// The numeric internal formats 1–4 (L, LA, RGB, RGBA) and sized ones under BLEND, whose
// TEXTURE_ENV_COLOR term shows each format's expansion.
CONF_CASE(tex_env_blend_numeric_formats, "tex-env", 128, 128) {
  const GLenum f[6] = {1, 2, 3, 4, GL_INTENSITY8, GL_LUMINANCE8_ALPHA8};
  legacyGrid(GL_BLEND, f);
}

// Every mode in one picture, on RGBA, with the env colour changed between quads (a uniform,
// not a new program) — five bands of a 128 × 128 viewport.
CONF_CASE(tex_env_modes_env_color_changes, "tex-env", 128, 128) {
  pixelOrtho(128, 128);
  glEnable(GL_TEXTURE_2D);
  makeTexture(1, GL_RGBA, 3);
  const GLenum modes[5] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};
  for (int m = 0; m < 5; ++m) {
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(modes[m]));
    for (int k = 0; k < 2; ++k) {
      envColor(0.1f + 0.4f * float(k), 0.9f - 0.3f * float(m) / 4.0f, 0.5f, 0.2f + 0.6f * float(k));
      texQuad(64.0f * float(k), 24.0f * float(m), 64.0f * float(k) + 64, 24.0f * float(m) + 24);
    }
  }
}

// --- combine: functions, sources, operands, scales ----------------------------------------

// REPLACE of each source in turn: TEXTURE, CONSTANT, PRIMARY_COLOR, PREVIOUS (alpha sources
// rotated against the RGB ones so each quadrant mixes two).
CONF_CASE(combine_replace_sources, "combine", 64, 64) {
  const GLenum s[4] = {GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR, GL_PREVIOUS};
  Combine c[4];
  for (int k = 0; k < 4; ++k) {
    c[k].rgb = c[k].alpha = GL_REPLACE;
    c[k].src[0] = s[k];
    c[k].srcA[0] = s[(k + 1) & 3];
  }
  quadrants(c);
}

// MODULATE with each RGB operand on arg0 (COLOR, 1−COLOR, ALPHA, 1−ALPHA) and the opposite
// on arg1; alpha operands alternate.
CONF_CASE(combine_modulate_operands, "combine", 64, 64) {
  const GLenum o[4] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA};
  Combine c[4];
  for (int k = 0; k < 4; ++k) {
    c[k].src[1] = GL_PRIMARY_COLOR;
    c[k].srcA[1] = GL_PRIMARY_COLOR;
    c[k].op[0] = o[k];
    c[k].op[1] = o[3 - k];
    c[k].opA[0] = (k & 1) ? GL_ONE_MINUS_SRC_ALPHA : GL_SRC_ALPHA;
    c[k].opA[1] = (k & 2) ? GL_ONE_MINUS_SRC_ALPHA : GL_SRC_ALPHA;
  }
  quadrants(c);
}

// ADD (clamps at 1) and ADD_SIGNED (clamps at 0 and 1) of texture and primary, with
// complemented operands in the lower quadrants.
CONF_CASE(combine_add_and_add_signed, "combine", 64, 64) {
  Combine c[4];
  for (int k = 0; k < 4; ++k) {
    c[k].rgb = c[k].alpha = (k & 1) ? GL_ADD_SIGNED : GL_ADD;
    c[k].src[1] = c[k].srcA[1] = GL_PRIMARY_COLOR;
    if (k & 2) {
      c[k].op[0] = GL_ONE_MINUS_SRC_COLOR;
      c[k].opA[1] = GL_ONE_MINUS_SRC_ALPHA;
    }
  }
  quadrants(c);
}

// SUBTRACT both ways round (negative results clamp to 0), RGB and alpha.
CONF_CASE(combine_subtract, "combine", 64, 64) {
  Combine c[4];
  for (int k = 0; k < 4; ++k) {
    c[k].rgb = c[k].alpha = GL_SUBTRACT;
    c[k].src[0] = (k & 1) ? GL_PRIMARY_COLOR : GL_TEXTURE;
    c[k].src[1] = (k & 1) ? GL_TEXTURE : GL_PRIMARY_COLOR;
    c[k].srcA[0] = (k & 2) ? GL_CONSTANT : GL_TEXTURE;
    c[k].srcA[1] = (k & 2) ? GL_TEXTURE : GL_PRIMARY_COLOR;
  }
  quadrants(c);
}

// INTERPOLATE(arg0, arg1, arg2) with arg2 from the constant's alpha, the texture's alpha, the
// primary colour (per channel) and 1 − texture colour.
CONF_CASE(combine_interpolate, "combine", 64, 64) {
  Combine c[4];
  const GLenum s2[4] = {GL_CONSTANT, GL_TEXTURE, GL_PRIMARY_COLOR, GL_TEXTURE};
  const GLenum o2[4] = {GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR};
  for (int k = 0; k < 4; ++k) {
    c[k].rgb = c[k].alpha = GL_INTERPOLATE;
    c[k].src[0] = GL_TEXTURE;
    c[k].src[1] = GL_PRIMARY_COLOR;
    c[k].src[2] = s2[k];
    c[k].op[2] = o2[k];
    c[k].srcA[0] = GL_PRIMARY_COLOR;
    c[k].srcA[1] = GL_CONSTANT;
    c[k].srcA[2] = GL_TEXTURE;
    c[k].opA[2] = (k & 1) ? GL_ONE_MINUS_SRC_ALPHA : GL_SRC_ALPHA;
  }
  quadrants(c);
}

// DOT3_RGB against a "normal map" texture: the primary colour and the constant as the light
// vector, with RGB_SCALE 1 and 2, and the alpha computed separately.
CONF_CASE(combine_dot3_rgb, "combine", 64, 64) {
  Combine c[4];
  for (int k = 0; k < 4; ++k) {
    c[k].rgb = GL_DOT3_RGB;
    c[k].alpha = GL_MODULATE;
    c[k].src[1] = (k & 1) ? GL_CONSTANT : GL_PRIMARY_COLOR;
    c[k].srcA[1] = GL_PRIMARY_COLOR;
    c[k].rgbScale = (k & 2) ? 2.0f : 1.0f;
  }
  quadrants(c, 0.8f, 0.7f, 0.9f, 0.5f);
}

// DOT3_RGBA: the dot product is alpha too, COMBINE_ALPHA is ignored, and (as the reference
// does) the alpha takes ALPHA_SCALE: scales (1,1), (4,1), (1,4), (2,2).
CONF_CASE(combine_dot3_rgba_scales, "combine", 64, 64) {
  const float rs[4] = {1, 4, 1, 2}, as[4] = {1, 1, 4, 2};
  Combine c[4];
  for (int k = 0; k < 4; ++k) {
    c[k].rgb = GL_DOT3_RGBA;
    c[k].alpha = GL_SUBTRACT;  // ignored
    c[k].src[1] = GL_PRIMARY_COLOR;
    c[k].rgbScale = rs[k];
    c[k].alphaScale = as[k];
  }
  quadrants(c);
}

// RGB_SCALE × ALPHA_SCALE over {1, 2, 4}² with MODULATE(TEXTURE, PRIMARY): nine 40 × 40 quads
// (5 pixels a texel) of a 128 × 128 viewport.
CONF_CASE(combine_scales_grid, "combine", 128, 128) {
  pixelOrtho(128, 128);
  glEnable(GL_TEXTURE_2D);
  makeTexture(1, GL_RGBA, 11);
  const float s[3] = {1, 2, 4};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      Combine c;
      c.src[1] = c.srcA[1] = GL_PRIMARY_COLOR;
      c.rgbScale = s[i];
      c.alphaScale = s[j];
      c.apply();
      const float x = 2.0f + 42.0f * float(i), y = 2.0f + 42.0f * float(j);
      texQuad(x, y, x + 40, y + 40);
    }
}

// RGB and alpha functions differ in every quadrant, so they are evaluated separately.
CONF_CASE(combine_separate_rgb_alpha, "combine", 64, 64) {
  const GLenum rgb[4] = {GL_INTERPOLATE, GL_ADD_SIGNED, GL_SUBTRACT, GL_REPLACE};
  const GLenum alpha[4] = {GL_SUBTRACT, GL_REPLACE, GL_ADD, GL_INTERPOLATE};
  Combine c[4];
  for (int k = 0; k < 4; ++k) {
    c[k].rgb = rgb[k];
    c[k].alpha = alpha[k];
    c[k].src[1] = GL_PRIMARY_COLOR;
    c[k].srcA[0] = GL_PRIMARY_COLOR;
    c[k].srcA[1] = GL_TEXTURE;
    c[k].opA[1] = GL_ONE_MINUS_SRC_ALPHA;
  }
  quadrants(c);
}

// The GL 1.4 crossbar: unit 0 computes INTERPOLATE(TEXTURE1, TEXTURE0, PRIMARY alpha) — it reads
// unit 1's texture before unit 1 runs — and unit 1 SUBTRACTs TEXTURE0 from PREVIOUS. Different
// texture coordinates per unit (unit 1's texture is LUMINANCE_ALPHA).
CONF_CASE(combine_crossbar_two_units, "combine", 64, 64) {
  pixelOrtho(64, 64);
  glActiveTexture(GL_TEXTURE1);
  glEnable(GL_TEXTURE_2D);
  makeTexture(2, GL_LUMINANCE_ALPHA, 5);
  Combine c1;
  c1.rgb = c1.alpha = GL_ADD_SIGNED;
  c1.src[0] = c1.srcA[0] = GL_PREVIOUS;
  c1.src[1] = c1.srcA[1] = GL_TEXTURE0;
  c1.op[1] = GL_ONE_MINUS_SRC_COLOR;
  c1.apply();
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_TEXTURE_2D);
  makeTexture(1, GL_RGBA, 9);
  Combine c0;
  c0.rgb = c0.alpha = GL_INTERPOLATE;
  c0.src[0] = c0.srcA[0] = GL_TEXTURE1;
  c0.src[1] = c0.srcA[1] = GL_TEXTURE0;
  c0.src[2] = c0.srcA[2] = GL_PRIMARY_COLOR;
  c0.op[2] = GL_SRC_ALPHA;
  c0.apply();
  texQuad(0, 0, 64, 64, 3u);
}

// A combine source naming a disabled unit (undefined by the spec). The reference reads red 0
// and leaves the other channels undefined; ADD(TEXTURE1, PRIMARY) with unit 1 disabled drew the
// primary colour (probed), and the chain goes on into unit 2's MODULATE.
CONF_CASE(combine_crossbar_disabled_unit, "combine", 64, 64) {
  pixelOrtho(64, 64);
  glActiveTexture(GL_TEXTURE1);
  makeTexture(2, GL_RGBA, 4);  // bound but not enabled
  glActiveTexture(GL_TEXTURE2);
  glEnable(GL_TEXTURE_2D);
  makeTexture(3, GL_RGB, 6);
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_TEXTURE_2D);
  makeTexture(1, GL_RGBA, 8);
  Combine c;
  c.rgb = c.alpha = GL_ADD;
  c.src[0] = c.srcA[0] = GL_TEXTURE1;
  c.src[1] = c.srcA[1] = GL_PRIMARY_COLOR;
  c.apply();
  texQuad(0, 0, 64, 32, 7u);
  // Upper half: the same with unit 2 off, so only unit 0 runs.
  glActiveTexture(GL_TEXTURE2);
  glDisable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0);
  texQuad(0, 32, 64, 64, 7u);
}

// Three chained combine units: SUBTRACT, then ADD_SIGNED of PREVIOUS and a second texture,
// then MODULATE by the constant with RGB_SCALE 4 / ALPHA_SCALE 2.
CONF_CASE(combine_three_stage_chain, "combine", 64, 64) {
  pixelOrtho(64, 64);
  for (int u = 0; u < 3; ++u) {
    glActiveTexture(GLenum(GL_TEXTURE0 + u));
    glEnable(GL_TEXTURE_2D);
    makeTexture(GLuint(u + 1), u == 1 ? GL_INTENSITY : GL_RGBA, unsigned(20 + u));
    envColor(0.3f + 0.2f * float(u), 0.5f, 0.7f - 0.2f * float(u), 0.35f);
    Combine c;
    if (u == 0) {
      c.rgb = c.alpha = GL_SUBTRACT;
      c.src[0] = c.srcA[0] = GL_PRIMARY_COLOR;
      c.src[1] = GL_TEXTURE;
      c.op[1] = GL_SRC_ALPHA;
    } else if (u == 1) {
      c.rgb = c.alpha = GL_ADD_SIGNED;
      c.src[0] = c.srcA[0] = GL_PREVIOUS;
      c.src[1] = c.srcA[1] = GL_TEXTURE;
    } else {
      c.src[0] = c.srcA[0] = GL_PREVIOUS;
      c.src[1] = c.srcA[1] = GL_CONSTANT;
      c.rgbScale = 4;
      c.alphaScale = 2;
    }
    c.apply();
  }
  glActiveTexture(GL_TEXTURE0);
  texQuad(0, 0, 64, 64, 7u);
}

// ATI_texture_env_combine3 (the reference exposes it): MODULATE_ADD, MODULATE_SIGNED_ADD and
// MODULATE_SUBTRACT, and the ZERO / ONE sources.
CONF_CASE(combine_ati_combine3, "combine", 64, 64) {
  const GLenum f[4] = {GL_MODULATE_ADD_ATI, GL_MODULATE_SIGNED_ADD_ATI, GL_MODULATE_SUBTRACT_ATI, GL_MODULATE_ADD_ATI};
  Combine c[4];
  for (int k = 0; k < 4; ++k) {
    c[k].rgb = c[k].alpha = f[k];
    c[k].src[1] = c[k].srcA[1] = GL_PRIMARY_COLOR;
    c[k].src[2] = k == 3 ? GL_ONE : GL_CONSTANT;
    c[k].op[2] = k == 3 ? GL_ONE_MINUS_SRC_COLOR : GL_SRC_COLOR;  // 1 − ONE = 0: arg1 alone
    c[k].srcA[2] = k == 3 ? GL_ZERO : GL_CONSTANT;
  }
  quadrants(c, 0.5f, 0.25f, 0.75f, 0.6f);
}

// The legacy modes on one unit and COMBINE on the next (unit 1 INTERPOLATEs the primary colour
// back in by the constant's alpha), on a LUMINANCE_ALPHA and an RGB texture.
CONF_CASE(combine_after_legacy_unit, "combine tex-env", 64, 64) {
  pixelOrtho(64, 64);
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_TEXTURE_2D);
  makeTexture(1, GL_LUMINANCE_ALPHA, 12);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
  envColor(0.9f, 0.1f, 0.4f, 0.7f);
  glActiveTexture(GL_TEXTURE1);
  glEnable(GL_TEXTURE_2D);
  makeTexture(2, GL_RGB, 13);
  envColor(0.2f, 0.2f, 0.2f, 0.3f);
  Combine c;
  c.rgb = c.alpha = GL_INTERPOLATE;
  c.src[0] = c.srcA[0] = GL_PREVIOUS;
  c.src[1] = c.srcA[1] = GL_PRIMARY_COLOR;
  c.src[2] = c.srcA[2] = GL_CONSTANT;
  c.apply();
  glActiveTexture(GL_TEXTURE0);
  texQuad(0, 0, 64, 64, 3u);
}
