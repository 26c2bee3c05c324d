// conformance/cases/fog_modes.cpp — fog (GL 1.5 §3.10): LINEAR, EXP and EXP2 on untextured and
// textured geometry receding in depth (the fog coordinate |z_eye| varies per fragment and is
// perspective-corrected, SPEC_NOTES 2), the fog coordinate from glFogCoord (GL 1.4), fog after
// the colour sum, alpha left alone, and the fog state queries.
#define GL_GLEXT_PROTOTYPES 1  // GL 1.4 entry points (glext.h) in both builds
#include "CaseUtil.h"
#include "TexgenUtil.h"

namespace {

// A perspective ground plane from z = -1 to z = -12 with a colour gradient: every fragment has
// its own eye distance.
void groundCamera() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.45, 0.45, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

void ground(bool textured) {
  glBegin(GL_QUADS);
  glColor3f(0.9f, 0.3f, 0.2f);
  if (textured) glTexCoord2f(0, 0);
  glVertex3f(-3, -1, -1.2f);
  glColor3f(0.2f, 0.8f, 0.3f);
  if (textured) glTexCoord2f(4, 0);
  glVertex3f(3, -1, -1.2f);
  glColor3f(0.3f, 0.4f, 0.9f);
  if (textured) glTexCoord2f(4, 8);
  glVertex3f(3, -1, -14);
  glColor3f(0.9f, 0.9f, 0.2f);
  if (textured) glTexCoord2f(0, 8);
  glVertex3f(-3, -1, -14);
  glEnd();
  // A wall across the far end, so the top half has fog too.
  glBegin(GL_QUADS);
  glColor3f(0.8f, 0.8f, 0.8f);
  if (textured) glTexCoord2f(0, 0);
  glVertex3f(-3, -1, -9);
  if (textured) glTexCoord2f(2, 0);
  glVertex3f(3, -1, -5);
  if (textured) glTexCoord2f(2, 2);
  glVertex3f(3, 3, -5);
  if (textured) glTexCoord2f(0, 2);
  glVertex3f(-3, 3, -9);
  glEnd();
}

void fogScene(GLenum mode, bool textured) {
  groundCamera();
  glEnable(GL_DEPTH_TEST);
  if (textured) {
    conf::texgenTexture2D(GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  }
  glEnable(GL_FOG);
  const float fc[4] = {0.6f, 0.65f, 0.7f, 1};
  glFogfv(GL_FOG_COLOR, fc);
  glFogi(GL_FOG_MODE, GLint(mode));
  glFogf(GL_FOG_START, 2.0f);
  glFogf(GL_FOG_END, 11.0f);
  glFogf(GL_FOG_DENSITY, mode == GL_EXP ? 0.18f : 0.12f);
  ground(textured);
}

}  // namespace

CONF_CASE(fog_linear_untextured, "fog", 64, 48) { fogScene(GL_LINEAR, false); }
CONF_CASE(fog_exp_untextured, "fog", 64, 48) { fogScene(GL_EXP, false); }
CONF_CASE(fog_exp2_untextured, "fog", 64, 48) { fogScene(GL_EXP2, false); }
CONF_CASE(fog_linear_textured, "fog", 64, 48) { fogScene(GL_LINEAR, true); }
CONF_CASE(fog_exp_textured, "fog", 64, 48) { fogScene(GL_EXP, true); }
CONF_CASE(fog_exp2_textured, "fog", 64, 48) { fogScene(GL_EXP2, true); }

// The default mode (EXP, density 1) with the default black fog colour, and the nicest hint.
CONF_CASE(fog_defaults_exp, "fog", 48, 48) {
  groundCamera();
  glEnable(GL_FOG);
  glHint(GL_FOG_HINT, GL_NICEST);
  glScalef(0.25f, 0.25f, 0.25f);
  ground(false);
}

// Fog coordinates from glFogCoordf per vertex (FOG_COORD_SRC = FOG_COORD): independent of the
// depth, linear fog from 0 to 10 across an orthographic quad.
CONF_CASE(fog_coord_source, "fog", 48, 48) {
  conf::pixelOrtho(48, 48);
  glEnable(GL_FOG);
  glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0);
  glFogf(GL_FOG_END, 10);
  const float fc[4] = {0.1f, 0.2f, 0.9f, 1};
  glFogfv(GL_FOG_COLOR, fc);
  glColor3f(1, 0.9f, 0.2f);
  glBegin(GL_QUADS);
  glFogCoordf(0);
  glVertex2f(4, 4);
  glFogCoordf(10);
  glVertex2f(44, 4);
  glFogCoordf(4);
  glVertex2f(44, 44);
  glFogCoordf(7);
  glVertex2f(4, 44);
  glEnd();
}

// EXP2 with fog coordinates under perspective: the coordinate is perspective-corrected.
CONF_CASE(fog_coord_perspective_exp2, "fog", 64, 48) {
  groundCamera();
  glEnable(GL_FOG);
  glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  glFogi(GL_FOG_MODE, GL_EXP2);
  glFogf(GL_FOG_DENSITY, 0.35f);
  const float fc[4] = {1, 1, 1, 1};
  glFogfv(GL_FOG_COLOR, fc);
  glColor3f(0.1f, 0.5f, 0.2f);
  glBegin(GL_QUADS);
  glFogCoordf(0);
  glVertex3f(-3, -1, -1.2f);
  glFogCoordf(1);
  glVertex3f(3, -1, -1.2f);
  glFogCoordf(6);
  glVertex3f(3, -1, -14);
  glFogCoordf(3);
  glVertex3f(-3, -1, -14);
  glEnd();
}

// Fog changes RGB only: alpha passes through (seen through blending onto a white background).
CONF_CASE(fog_keeps_alpha, "fog blend", 48, 48) {
  conf::pixelOrtho(48, 48);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_FOG);
  glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0);
  glFogf(GL_FOG_END, 1);
  glFogCoordf(0.5f);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBegin(GL_QUADS);
  glColor4f(1, 0, 0, 0.2f);
  glVertex2f(4, 4);
  glColor4f(1, 0, 0, 0.9f);
  glVertex2f(44, 4);
  glVertex2f(44, 44);
  glColor4f(1, 0, 0, 0.2f);
  glVertex2f(4, 44);
  glEnd();
}

// LINEAR with start = end: the reference's parameters (scale 1, bias -end).
CONF_CASE(fog_linear_start_equals_end, "fog", 48, 48) {
  groundCamera();
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 5);
  glFogf(GL_FOG_END, 5);
  const float fc[4] = {0.5f, 0.5f, 0.5f, 1};
  glFogfv(GL_FOG_COLOR, fc);
  ground(false);
}

// Fog state: defaults, set values, the clamped colour, errors (bad mode, negative density).
CONF_CASE(fog_state_queries, "fog state", 8, 8) {
  GLint i = 0;
  GLfloat f[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_FOG_MODE, &i);
  conf::record("mode_default", i);
  glGetFloatv(GL_FOG_DENSITY, f);
  conf::record("density_default", f[0]);
  glGetFloatv(GL_FOG_END, f);
  conf::record("end_default", f[0]);
  glGetIntegerv(GL_FOG_COORD_SRC, &i);
  conf::record("coord_src_default", i);
  conf::record("enabled_default", glIsEnabled(GL_FOG));
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glGetIntegerv(GL_FOG_MODE, &i);
  conf::record("mode_linear", i);
  glFogi(GL_FOG_MODE, GL_LINE);
  conf::record("bad_mode_error", glGetError());
  glFogf(GL_FOG_DENSITY, -1);
  conf::record("negative_density_error", glGetError());
  glGetFloatv(GL_FOG_DENSITY, f);
  conf::record("density_kept", f[0]);
  const float fc[4] = {-0.5f, 0.25f, 2.0f, 0.5f};
  glFogfv(GL_FOG_COLOR, fc);
  glGetFloatv(GL_FOG_COLOR, f);
  for (int k = 0; k < 4; ++k) conf::record(k == 0 ? "color_r" : k == 1 ? "color_g" : k == 2 ? "color_b" : "color_a", f[k]);
  glFogCoordf(3.5f);
  glGetFloatv(GL_CURRENT_FOG_COORD, f);
  conf::record("current_fog_coord", f[0]);
  glEnable(GL_FOG);
  conf::record("enabled", glIsEnabled(GL_FOG));
  glBegin(GL_TRIANGLES);
  glFogf(GL_FOG_START, 1);
  glEnd();
  conf::record("inside_begin_error", glGetError());
  conf::record("final_error", glGetError());
}
