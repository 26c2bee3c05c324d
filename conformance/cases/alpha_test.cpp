// conformance/cases/alpha_test.cpp — the alpha test (GL 1.5 §4.1.4): every function on an alpha
// gradient, a textured cut-out with depth (killed fragments write no depth: the test runs
// before the depth test), the reference clamped, and the state.
#define GL_GLEXT_PROTOTYPES 1  // GL 1.4 entry points (glext.h) in both builds
#include "CaseUtil.h"

namespace {

// A quad whose alpha ramps 0 → 1 left to right, colour ramping with it, over a second quad
// at a fixed alpha so ties at the reference appear.
void alphaRamp(GLenum func, float ref) {
  conf::pixelOrtho(64, 32);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(func, ref);
  glBegin(GL_QUADS);
  glColor4f(0.1f, 0.9f, 0.2f, 0.0f);
  glVertex2f(0, 0);
  glColor4f(0.9f, 0.1f, 0.6f, 1.0f);
  glVertex2f(64, 0);
  glVertex2f(64, 20);
  glColor4f(0.1f, 0.9f, 0.2f, 0.0f);
  glVertex2f(0, 20);
  glColor4f(0.3f, 0.3f, 0.9f, 0.5f);  // exactly the reference 0.5: ties
  glVertex2f(0, 22);
  glVertex2f(64, 22);
  glVertex2f(64, 32);
  glVertex2f(0, 32);
  glEnd();
}

}  // namespace

CONF_CASE(alpha_func_never, "alpha-test", 64, 32) { alphaRamp(GL_NEVER, 0.5f); }
CONF_CASE(alpha_func_less, "alpha-test", 64, 32) { alphaRamp(GL_LESS, 0.5f); }
CONF_CASE(alpha_func_equal, "alpha-test", 64, 32) { alphaRamp(GL_EQUAL, 0.5f); }
CONF_CASE(alpha_func_lequal, "alpha-test", 64, 32) { alphaRamp(GL_LEQUAL, 0.5f); }
CONF_CASE(alpha_func_greater, "alpha-test", 64, 32) { alphaRamp(GL_GREATER, 0.5f); }
CONF_CASE(alpha_func_notequal, "alpha-test", 64, 32) { alphaRamp(GL_NOTEQUAL, 0.5f); }
CONF_CASE(alpha_func_gequal, "alpha-test", 64, 32) { alphaRamp(GL_GEQUAL, 0.5f); }
CONF_CASE(alpha_func_always, "alpha-test", 64, 32) { alphaRamp(GL_ALWAYS, 0.5f); }
// The reference is clamped to [0, 1]: 1.7 acts as 1, so LESS keeps everything below opaque.
CONF_CASE(alpha_ref_clamped, "alpha-test", 64, 32) { alphaRamp(GL_LESS, 1.7f); }

// A cut-out texture (alpha 0 or 1 checker with a soft edge) drawn in front with depth: where
// the alpha test kills a fragment the quad behind, drawn after, must still show (no depth
// was written there).
CONF_CASE(alpha_cutout_depth, "alpha-test depth", 64, 64) {
  conf::pixelOrtho(64, 64);
  unsigned char tex[16 * 16 * 4];
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      unsigned char* p = tex + (y * 16 + x) * 4;
      p[0] = (unsigned char)(x * 16);
      p[1] = (unsigned char)(y * 16);
      p[2] = 200;
      p[3] = ((x / 4 + y / 4) & 1) ? 255 : (unsigned char)(x * 8);
    }
  GLuint t;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.3f);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBegin(GL_QUADS);  // front, z = 0.5 (depth 0.25)
  glTexCoord2f(0, 0); glVertex3f(4, 4, 0.5f);
  glTexCoord2f(1, 0); glVertex3f(60, 4, 0.5f);
  glTexCoord2f(1, 1); glVertex3f(60, 60, 0.5f);
  glTexCoord2f(0, 1); glVertex3f(4, 60, 0.5f);
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_ALPHA_TEST);
  glColor3f(0.9f, 0.5f, 0.1f);
  glBegin(GL_QUADS);  // behind, drawn after
  glVertex3f(0, 16, -0.5f);
  glVertex3f(64, 16, -0.5f);
  glVertex3f(64, 48, -0.5f);
  glVertex3f(0, 48, -0.5f);
  glEnd();
}

// Alpha test with a MODULATE texture and a smooth alpha: the test reads the textured alpha.
CONF_CASE(alpha_textured_modulate_gequal, "alpha-test", 64, 64) {
  conf::pixelOrtho(64, 64);
  unsigned char tex[8 * 8 * 2];
  for (int i = 0; i < 64; ++i) {
    tex[2 * i] = (unsigned char)(255 - i * 3);
    tex[2 * i + 1] = (unsigned char)(i * 4);
  }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 8, 8, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, tex);
  // NEAREST: a bilinear alpha within the reference's ±1 of ours would move the cut edge.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GEQUAL, 0.35f);
  glBegin(GL_QUADS);
  glColor4f(1, 0.5f, 0.5f, 1); glTexCoord2f(0, 0); glVertex2f(2, 2);
  glColor4f(0.5f, 1, 0.5f, 0.6f); glTexCoord2f(1, 0); glVertex2f(62, 2);
  glColor4f(0.5f, 0.5f, 1, 1); glTexCoord2f(1, 1); glVertex2f(62, 62);
  glColor4f(1, 1, 1, 0.8f); glTexCoord2f(0, 1); glVertex2f(2, 62);
  glEnd();
}

// State: default func/ref, clamping of the reference, a bad function, and inside Begin/End.
CONF_CASE(alpha_state_queries, "alpha-test state", 8, 8) {
  GLint i = 0;
  GLfloat f = 0;
  glGetIntegerv(GL_ALPHA_TEST_FUNC, &i);
  conf::record("func_default", i);
  glGetFloatv(GL_ALPHA_TEST_REF, &f);
  conf::record("ref_default", f);
  glAlphaFunc(GL_GEQUAL, 1.5f);
  glGetFloatv(GL_ALPHA_TEST_REF, &f);
  conf::record("ref_clamped_high", f);
  glAlphaFunc(GL_GEQUAL, -0.5f);
  glGetFloatv(GL_ALPHA_TEST_REF, &f);
  conf::record("ref_clamped_low", f);
  glAlphaFunc(GL_LESS, 0.25f);
  glGetFloatv(GL_ALPHA_TEST_REF, &f);
  conf::record("ref", f);
  glGetIntegerv(GL_ALPHA_TEST_FUNC, &i);
  conf::record("func", i);
  glAlphaFunc(GL_ZERO, 0.5f);
  conf::record("bad_func_error", glGetError());
  glGetIntegerv(GL_ALPHA_TEST_FUNC, &i);
  conf::record("func_kept", i);
  glEnable(GL_ALPHA_TEST);
  conf::record("enabled", glIsEnabled(GL_ALPHA_TEST));
  glBegin(GL_POINTS);
  glAlphaFunc(GL_LESS, 0.5f);
  glEnd();
  conf::record("inside_begin_error", glGetError());
}
