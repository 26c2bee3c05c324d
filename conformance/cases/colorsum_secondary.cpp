// conformance/cases/colorsum_secondary.cpp — the colour sum (GL 1.5 §3.9): the secondary colour
// (glSecondaryColor3*, GL_COLOR_SUM) added after texturing, RGB only, and the separate specular
// colour of lighting (GL_SEPARATE_SPECULAR_COLOR), which is summed whether or not COLOR_SUM is
// enabled; with fog after it (§3.10).
#define GL_GLEXT_PROTOTYPES 1  // GL 1.4 entry points (glext.h) in both builds
#include "CaseUtil.h"
#include "LightUtil.h"
#include "TexgenUtil.h"

using namespace conf::light;

namespace {
void secondaryQuad(bool textured) {
  conf::pixelOrtho(48, 48);
  if (textured) {
    conf::texgenTexture2D(GL_REPEAT);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  }
  glEnable(GL_COLOR_SUM);
  glBegin(GL_QUADS);
  glColor4f(0.5f, 0.2f, 0.1f, 1);
  glSecondaryColor3f(0.0f, 0.1f, 0.6f);
  glTexCoord2f(0, 0);
  glVertex2f(4, 4);
  glColor4f(0.2f, 0.5f, 0.1f, 1);
  glSecondaryColor3ub(200, 20, 0);
  glTexCoord2f(2, 0);
  glVertex2f(44, 4);
  glColor4f(0.1f, 0.2f, 0.5f, 0.5f);
  glSecondaryColor3us(0, 40000, 20000);
  glTexCoord2f(2, 2);
  glVertex2f(44, 44);
  glColor4f(0.7f, 0.7f, 0.7f, 1);
  glSecondaryColor3b(60, 60, 100);
  glTexCoord2f(0, 2);
  glVertex2f(4, 44);
  glEnd();
}
}  // namespace

CONF_CASE(colorsum_secondary_untextured, "color-sum", 48, 48) { secondaryQuad(false); }
CONF_CASE(colorsum_secondary_textured, "color-sum", 48, 48) { secondaryQuad(true); }

// COLOR_SUM disabled (lighting off): the secondary colour is ignored.
CONF_CASE(colorsum_disabled_ignores_secondary, "color-sum", 48, 48) {
  secondaryQuad(false);
  glDisable(GL_COLOR_SUM);
  glColor3f(0.3f, 0.3f, 0.3f);
  glSecondaryColor3f(1, 1, 1);
  glBegin(GL_TRIANGLES);
  glVertex2f(10, 10);
  glVertex2f(38, 10);
  glVertex2f(24, 38);
  glEnd();
}

// Flat shading: the provoking vertex's secondary colour.
CONF_CASE(colorsum_flat_provoking, "color-sum", 48, 48) {
  glShadeModel(GL_FLAT);
  secondaryQuad(false);
}

// Fog after the colour sum.
CONF_CASE(colorsum_then_fog, "color-sum fog", 48, 48) {
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, -1);
  glFogf(GL_FOG_END, 1.5f);
  const float fc[4] = {0.2f, 0.2f, 0.3f, 1};
  glFogfv(GL_FOG_COLOR, fc);
  secondaryQuad(true);
}

// Separate specular: the highlight added after a MODULATE texture (untextured and textured
// variants of light_basic.cpp, on other meshes).
CONF_CASE(separate_specular_torus_textured, "separate-specular lighting", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  lightv(GL_LIGHT0, GL_POSITION, 0.4f, 0.7f, 1, 0);
  materialv(GL_FRONT, GL_DIFFUSE, 0.7f, 0.5f, 0.3f, 1);
  materialv(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 30);
  glTranslatef(0, 0, -3.5f);
  glRotatef(60, 1, 0, 0);
  torus(0.9f, 0.4f, 32, 16);
}

CONF_CASE(separate_specular_positional_local_viewer, "separate-specular lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  lightv(GL_LIGHT0, GL_POSITION, 1.5f, 1.0f, 0.5f, 1);
  lightv(GL_LIGHT0, GL_SPECULAR, 1.0f, 0.8f, 0.6f, 1);
  materialv(GL_FRONT, GL_DIFFUSE, 0.2f, 0.4f, 0.8f, 1);
  materialv(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 12);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 32, 24);
}

// Separate specular with COLOR_SUM also enabled and fog on: the sum happens once.
CONF_CASE(separate_specular_with_color_sum_and_fog, "separate-specular fog lighting", 64, 64) {
  camera();
  glEnable(GL_COLOR_SUM);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_EXP);
  glFogf(GL_FOG_DENSITY, 0.2f);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  lightv(GL_LIGHT0, GL_POSITION, -0.5f, 0.6f, 1, 0);
  materialv(GL_FRONT, GL_DIFFUSE, 0.5f, 0.2f, 0.2f, 1);
  materialv(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.5f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 32, 24);
}

// Lighting without separate specular ignores the current secondary colour even with COLOR_SUM.
CONF_CASE(separate_specular_off_ignores_secondary, "separate-specular lighting", 64, 64) {
  camera();
  glEnable(GL_COLOR_SUM);
  glSecondaryColor3f(0.8f, 0, 0);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  materialv(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.5f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 24, 16);
}

CONF_CASE(colorsum_state_queries, "color-sum state", 8, 8) {
  GLfloat f[4] = {0, 0, 0, 0};
  glGetFloatv(GL_CURRENT_SECONDARY_COLOR, f);
  conf::record("default_r", f[0]);
  conf::record("default_a", f[3]);
  glSecondaryColor3ub(255, 128, 0);
  glGetFloatv(GL_CURRENT_SECONDARY_COLOR, f);
  conf::record("ub_r", f[0]);
  conf::record("ub_g", f[1]);
  conf::record("ub_a", f[3]);
  glSecondaryColor3f(-0.5f, 2.0f, 0.25f);
  glGetFloatv(GL_CURRENT_SECONDARY_COLOR, f);
  conf::record("f_r_unclamped", f[0]);
  conf::record("f_g_unclamped", f[1]);
  conf::record("enabled_default", glIsEnabled(GL_COLOR_SUM));
  glEnable(GL_COLOR_SUM);
  conf::record("enabled", glIsEnabled(GL_COLOR_SUM));
  conf::record("error", glGetError());
}
