// conformance/cases/light_spot.cpp — spot lights (GL 1.5 §2.14.1: spot_i = (-VP·ŝ)^e inside
// the cone of half-angle cutoff, 0 outside): the cutoff alone, the exponent, a spot direction
// given under a rotated modelview, a spot with attenuation and specular, a directional light
// with a cone, and several spots at once. Drawn on fine grids so the cone's edge is a row of
// vertices switching from lit to unlit.
#include <cmath>
#include <initializer_list>

#include "LightUtil.h"

namespace {

using namespace conf::light;

// A plane facing the eye at z = -3 and a spot 2 units in front of it, pointing at it.
void spotScene(float cutoff, float exponent) {
  camera(false);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const float black[4] = {0, 0, 0, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  lightv(GL_LIGHT0, GL_POSITION, 0.2f, 0.1f, -1, 1);
  lightv(GL_LIGHT0, GL_SPOT_DIRECTION, -0.1f, -0.05f, -1, 0);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
}

}  // namespace

// A 25° cone, exponent 0: a lit disc with a hard (vertex-resolution) edge.
CONF_CASE(spot_cutoff_only, "lighting spot", 64, 64) {
  spotScene(25, 0);
  glTranslatef(0, 0, -3);
  grid(1.6f, 32);
}

// A 60° cone with exponent 12: the falloff towards the edge.
CONF_CASE(spot_exponent, "lighting spot", 64, 64) {
  spotScene(60, 12);
  glTranslatef(0, 0, -3);
  grid(1.6f, 32);
}

// The maximum exponent 128 and a 90° cone.
CONF_CASE(spot_exponent_max_cutoff_90, "spot", 64, 64) {
  spotScene(90, 128);
  glTranslatef(0, 0, -3);
  grid(1.6f, 32);
}

// Spot direction given under a rotated modelview (taken into eye space by its upper 3x3) on a
// tilted plane.
CONF_CASE(spot_rotated_direction, "lighting spot", 64, 64) {
  camera(false);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT2);
  lightv(GL_LIGHT2, GL_DIFFUSE, 1, 0.9f, 0.6f, 1);
  glPushMatrix();
  glTranslatef(0, 0, -1.5f);
  glRotatef(25, 0, 1, 0);
  glRotatef(15, 1, 0, 0);
  lightv(GL_LIGHT2, GL_POSITION, 0, 0, 0, 1);
  lightv(GL_LIGHT2, GL_SPOT_DIRECTION, 0, 0, -1, 0);
  glPopMatrix();
  glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 30);
  glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 4);
  glTranslatef(0, 0, -3.2f);
  glRotatef(-30, 1, 0, 0);
  grid(2, 32);
}

// A spot with distance attenuation and a specular highlight (shininess 40).
CONF_CASE(spot_attenuated_specular, "lighting spot", 64, 64) {
  spotScene(40, 2);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f);
  glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.2f);
  lightv(GL_LIGHT0, GL_DIFFUSE, 1.4f, 1.2f, 1, 1);
  const float spec[4] = {1, 1, 1, 1};
  glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT, GL_SHININESS, 40);
  glTranslatef(0, 0, -3);
  glRotatef(-20, 1, 0, 0);
  grid(1.6f, 32);
}

// A directional light with a cone: the spot factor uses the light's direction, the same for
// every vertex (all in or all out): here all in, exponent 3.
CONF_CASE(spot_directional_light, "spot", 48, 48) {
  camera(false);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lightv(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
  lightv(GL_LIGHT0, GL_SPOT_DIRECTION, 0.2f, 0, -1, 0);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45);
  glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3);
  glTranslatef(0, 0, -3);
  grid(1.5f, 8);
}

// Three coloured spots overlapping on a plane.
CONF_CASE(spot_three_colored, "lighting spot", 64, 64) {
  camera(false);
  glEnable(GL_LIGHTING);
  const float black[4] = {0, 0, 0, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  const float colors[3][4] = {{1, 0.2f, 0.2f, 1}, {0.2f, 1, 0.2f, 1}, {0.2f, 0.3f, 1, 1}};
  for (int i = 0; i < 3; ++i) {
    const GLenum l = GL_LIGHT1 + i;
    const float a = 2.0944f * float(i);
    glEnable(l);
    glLightfv(l, GL_DIFFUSE, colors[i]);
    lightv(l, GL_POSITION, 0.5f * std::cos(a), 0.5f * std::sin(a), -1.2f, 1);
    lightv(l, GL_SPOT_DIRECTION, 0.3f * std::cos(a), 0.3f * std::sin(a), -1, 0);
    glLightf(l, GL_SPOT_CUTOFF, 28);
    glLightf(l, GL_SPOT_EXPONENT, 5);
  }
  glTranslatef(0, 0, -3);
  grid(1.6f, 40);
}
