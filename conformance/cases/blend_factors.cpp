// conformance/cases/blend_factors.cpp — blending (GL 1.5 §4.1.8): every source and destination
// factor of Table 4.2 (CONSTANT_* and SRC_ALPHA_SATURATE included), every equation (FUNC_ADD,
// SUBTRACT, REVERSE_SUBTRACT, MIN, MAX), glBlendFuncSeparate, glBlendColor, and the
// blending-order example: three translucent polygons drawn in different orders. The reference's
// unorm8 arithmetic (SPEC_NOTES 0) is what the llvmpipe profile reproduces.
#define GL_GLEXT_PROTOTYPES 1  // GL 1.4 entry points (glext.h) in both builds
#include "CaseUtil.h"

namespace {

const GLenum kFactors[15] = {GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
                             GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
                             GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR,
                             GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE};

// A destination with colour and alpha gradients (alpha written too: the buffer has alpha).
void background(int w, int h) {
  conf::pixelOrtho(w, h);
  glBegin(GL_QUADS);
  glColor4f(0.9f, 0.1f, 0.3f, 0.1f);
  glVertex2f(0, 0);
  glColor4f(0.1f, 0.8f, 0.2f, 0.9f);
  glVertex2f(float(w), 0);
  glColor4f(0.3f, 0.3f, 0.9f, 0.6f);
  glVertex2f(float(w), float(h));
  glColor4f(1.0f, 1.0f, 0.4f, 0.3f);
  glVertex2f(0, float(h));
  glEnd();
}

// A smooth source patch over [x0, x1) x [y0, y1).
void patch(float x0, float y0, float x1, float y1) {
  glBegin(GL_QUADS);
  glColor4f(0.2f, 0.6f, 1.0f, 0.25f);
  glVertex2f(x0, y0);
  glColor4f(0.8f, 0.4f, 0.1f, 0.75f);
  glVertex2f(x1, y0);
  glColor4f(1.0f, 0.9f, 0.6f, 1.0f);
  glVertex2f(x1, y1);
  glColor4f(0.5f, 0.1f, 0.7f, 0.5f);
  glVertex2f(x0, y1);
  glEnd();
}

// One patch per factor of kFactors[first..first+n): as the source factor (dst fixed) or as the
// destination factor (src fixed).
void factorGrid(bool source, GLenum fixed, GLenum eq) {
  background(80, 48);
  glEnable(GL_BLEND);
  glBlendColor(0.3f, 0.55f, 0.8f, 0.45f);
  glBlendEquation(eq);
  for (int i = 0; i < 15; ++i) {
    glBlendFunc(source ? kFactors[i] : fixed, source ? fixed : kFactors[i]);
    const float x = float((i % 5) * 16), y = float((i / 5) * 16);
    patch(x + 1, y + 1, x + 15, y + 15);
  }
}

}  // namespace

CONF_CASE(blend_src_factors_dst_one_minus_src_alpha, "blend", 80, 48) {
  factorGrid(true, GL_ONE_MINUS_SRC_ALPHA, GL_FUNC_ADD);
}
CONF_CASE(blend_src_factors_dst_one, "blend", 80, 48) { factorGrid(true, GL_ONE, GL_FUNC_ADD); }
CONF_CASE(blend_dst_factors_src_src_alpha, "blend", 80, 48) { factorGrid(false, GL_SRC_ALPHA, GL_FUNC_ADD); }
CONF_CASE(blend_dst_factors_src_one, "blend", 80, 48) { factorGrid(false, GL_ONE, GL_FUNC_ADD); }
CONF_CASE(blend_subtract_src_factors, "blend", 80, 48) { factorGrid(true, GL_ONE, GL_FUNC_SUBTRACT); }
CONF_CASE(blend_reverse_subtract_dst_factors, "blend", 80, 48) {
  factorGrid(false, GL_ONE, GL_FUNC_REVERSE_SUBTRACT);
}

// MIN and MAX ignore the factors.
CONF_CASE(blend_min_max, "blend", 64, 32) {
  background(64, 32);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ZERO, GL_ZERO);
  glBlendEquation(GL_MIN);
  patch(2, 2, 30, 30);
  glBlendEquation(GL_MAX);
  patch(34, 2, 62, 30);
}

// glBlendFuncSeparate: different factors for RGB and alpha; alpha then shows through a second
// pass that uses DST_ALPHA.
CONF_CASE(blend_func_separate, "blend", 64, 32) {
  background(64, 32);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
  patch(2, 2, 62, 30);
  glBlendFunc(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA);
  glBegin(GL_QUADS);
  glColor4f(1, 1, 1, 1);
  glVertex2f(16, 8);
  glVertex2f(48, 8);
  glVertex2f(48, 24);
  glVertex2f(16, 24);
  glEnd();
}

// The constant colour: a cross-fade with CONSTANT_ALPHA and a tint with CONSTANT_COLOR.
CONF_CASE(blend_constant_color_fade, "blend", 64, 32) {
  background(64, 32);
  glEnable(GL_BLEND);
  glBlendColor(0.2f, 0.7f, 0.4f, 0.35f);
  glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
  patch(2, 2, 30, 30);
  glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR);
  patch(34, 2, 62, 30);
}

// SRC_ALPHA_SATURATE, ONE: front-to-back polygon antialiasing's blend, over a black cleared
// buffer with destination alpha accumulating.
CONF_CASE(blend_alpha_saturate_front_to_back, "blend", 48, 48) {
  conf::pixelOrtho(48, 48);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
  for (int i = 0; i < 4; ++i) {
    glColor4f(0.3f * float(i + 1) - 0.1f, 0.8f - 0.2f * float(i), 0.5f, 0.35f + 0.1f * float(i));
    const float o = float(i * 6);
    glBegin(GL_TRIANGLES);
    glVertex2f(2 + o, 2);
    glVertex2f(40 + o * 0.2f, 8 + o);
    glVertex2f(10, 44 - o);
    glEnd();
  }
}

// The blending-order example (the Red Book's alpha3D idea): three translucent overlapping
// polygons drawn in two orders give different pixels.
namespace {
void translucentTriple(const int order[3]) {
  conf::pixelOrtho(48, 48);
  glClearColor(0.1f, 0.1f, 0.1f, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  const float col[3][4] = {{1, 0, 0, 0.6f}, {0, 1, 0, 0.5f}, {0, 0, 1, 0.4f}};
  const float off[3][2] = {{4, 4}, {16, 10}, {10, 18}};
  for (int k = 0; k < 3; ++k) {
    const int i = order[k];
    glColor4fv(col[i]);
    glBegin(GL_QUADS);
    glVertex2f(off[i][0], off[i][1]);
    glVertex2f(off[i][0] + 26, off[i][1]);
    glVertex2f(off[i][0] + 26, off[i][1] + 26);
    glVertex2f(off[i][0], off[i][1] + 26);
    glEnd();
  }
}
}  // namespace
CONF_CASE(blend_order_rgb, "blend", 48, 48) {
  const int o[3] = {0, 1, 2};
  translucentTriple(o);
}
CONF_CASE(blend_order_bgr, "blend", 48, 48) {
  const int o[3] = {2, 1, 0};
  translucentTriple(o);
}
CONF_CASE(blend_order_gbr, "blend", 48, 48) {
  const int o[3] = {1, 2, 0};
  translucentTriple(o);
}

// Blending a MODULATE-textured, depth-tested billboard stack in perspective (the billboard
// case: alpha from the texture).
CONF_CASE(blend_textured_billboards, "blend", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  unsigned char tex[16 * 16 * 4];
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      unsigned char* p = tex + (y * 16 + x) * 4;
      const int dx = x - 8, dy = y - 8;
      const int d2 = dx * dx + dy * dy;
      p[0] = 255;
      p[1] = (unsigned char)(128 + x * 8);
      p[2] = (unsigned char)(y * 16);
      p[3] = (unsigned char)(d2 >= 64 ? 0 : 255 - d2 * 4);
    }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
  // NEAREST: the texels themselves blend (bilinear filtering would add the reference's ±2).
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  for (int i = 0; i < 4; ++i) {
    const float z = -5.0f + float(i) * 0.8f, x = -0.9f + 0.5f * float(i), y = 0.6f - 0.35f * float(i);
    glColor4f(1, 1 - 0.2f * float(i), 0.5f + 0.1f * float(i), 0.9f);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(x - 1, y - 1, z);
    glTexCoord2f(1, 0); glVertex3f(x + 1, y - 1, z);
    glTexCoord2f(1, 1); glVertex3f(x + 1, y + 1, z);
    glTexCoord2f(0, 1); glVertex3f(x - 1, y + 1, z);
    glEnd();
  }
}

// Additive particles (ONE, ONE) saturating at 255.
CONF_CASE(blend_additive_saturates, "blend", 48, 48) {
  conf::pixelOrtho(48, 48);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  for (int i = 0; i < 6; ++i) {
    glBegin(GL_TRIANGLES);
    glColor4f(0.3f, 0.2f, 0.1f, 0.2f);
    glVertex2f(float(2 + i * 4), 2);
    glColor4f(0.1f, 0.3f, 0.25f, 0.2f);
    glVertex2f(46, float(4 + i * 5));
    glColor4f(0.2f, 0.1f, 0.4f, 0.2f);
    glVertex2f(float(20 - i), 46);
    glEnd();
  }
}

// Blend state: defaults, EXT-era queries, errors (SRC_ALPHA_SATURATE as a destination, a bad
// equation), the clamped constant colour.
CONF_CASE(blend_state_queries, "blend state", 8, 8) {
  GLint i = 0;
  GLfloat f[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_BLEND_SRC, &i);
  conf::record("src_default", i);
  glGetIntegerv(GL_BLEND_DST, &i);
  conf::record("dst_default", i);
  glGetIntegerv(GL_BLEND_EQUATION, &i);
  conf::record("equation_default", i);
  glBlendFuncSeparate(GL_SRC_COLOR, GL_DST_COLOR, GL_CONSTANT_ALPHA, GL_ONE_MINUS_DST_ALPHA);
  glGetIntegerv(GL_BLEND_SRC_RGB, &i);
  conf::record("src_rgb", i);
  glGetIntegerv(GL_BLEND_DST_RGB, &i);
  conf::record("dst_rgb", i);
  glGetIntegerv(GL_BLEND_SRC_ALPHA, &i);
  conf::record("src_alpha", i);
  glGetIntegerv(GL_BLEND_DST_ALPHA, &i);
  conf::record("dst_alpha", i);
  glGetIntegerv(GL_BLEND_SRC, &i);
  conf::record("src_legacy", i);
  glBlendFunc(GL_ONE, GL_SRC_ALPHA_SATURATE);  // accepted by the reference (GL 1.5: source only)
  conf::record("saturate_as_dst_error", glGetError());
  glBlendFunc(GL_SRC_COLOR, GL_DST_COLOR);
  glBlendFunc(GL_LESS, GL_ONE);
  conf::record("bad_factor_error", glGetError());
  glGetIntegerv(GL_BLEND_DST_RGB, &i);
  conf::record("dst_rgb_kept", i);
  glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
  glGetIntegerv(GL_BLEND_EQUATION, &i);
  conf::record("equation", i);
  glBlendEquation(GL_ADD);
  conf::record("bad_equation_error", glGetError());
  glBlendColor(-1, 0.5f, 2, 0.25f);
  glGetFloatv(GL_BLEND_COLOR, f);
  conf::record("color_r", f[0]);
  conf::record("color_g", f[1]);
  conf::record("color_b", f[2]);
  conf::record("color_a", f[3]);
  glEnable(GL_BLEND);
  conf::record("enabled", glIsEnabled(GL_BLEND));
  glBegin(GL_TRIANGLES);
  glBlendFunc(GL_ONE, GL_ONE);
  glEnd();
  conf::record("inside_begin_error", glGetError());
}
