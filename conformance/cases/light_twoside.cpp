// conformance/cases/light_twoside.cpp — two-sided lighting (GL 1.5 §2.14.1: the back colour
// lights the negated normal with the back material, and back-facing polygons take it,
// §2.14.1 end) and colour material (§2.14.3: glColorMaterial's terms follow the current
// colour). The two-sided scenes are an open cylinder tilted towards the eye, so its inside
// (back faces) shows through the open end next to its outside (front faces).
#include <cmath>
#include <initializer_list>

#include "LightUtil.h"

namespace {

using namespace conf::light;

// An open cylinder along y, radius r, height h, outward normals, counter-clockwise from outside;
// with colors, each vertex gets a colour ramping around the cylinder (for COLOR_MATERIAL);
// with stackColors, each stack one colour, given before its glBegin.
void cylinder(float r, float h, int slices, int stacks, bool colors, bool stackColors = false) {
  for (int j = 0; j < stacks; ++j) {
    const float y0 = -h / 2 + h * float(j) / float(stacks), y1 = -h / 2 + h * float(j + 1) / float(stacks);
    if (stackColors) glColor4f(0.9f - 0.2f * float(j), 0.3f + 0.15f * float(j), 0.6f, 0.52f + 0.1f * float(j));
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= slices; ++i) {
      const float a = 2 * kPi * float(i) / float(slices);
      const float c = std::cos(a), s = std::sin(a);
      glNormal3f(s, 0, c);
      for (float y : {y1, y0}) {
        if (colors) glColor4f(0.5f + 0.5f * c, 0.5f + 0.5f * s, (y + h / 2) / h, 0.6f + 0.4f * c);
        glVertex3f(r * s, y, r * c);
      }
    }
    glEnd();
  }
}

// A sphere with unit normals and a colour per vertex.
void colorSphere(float r, int slices, int stacks) {
  conf::mesh::sphere(r, 1, slices, stacks, [](int, float, const float* n) {
    glColor4f(0.5f + 0.5f * n[0], 0.5f + 0.5f * n[1], 0.5f - 0.5f * n[2], 0.5f + 0.5f * n[1]);
  });
}

// The cylinder scene: LIGHT0 from the upper left, a front material and a distinct back one.
void cylinderScene(bool twoSide) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, twoSide ? 1 : 0);
  lightv(GL_LIGHT0, GL_POSITION, -0.4f, 0.8f, 1, 0);
  materialv(GL_FRONT, GL_DIFFUSE, 0.9f, 0.4f, 0.2f, 1);
  materialv(GL_BACK, GL_DIFFUSE, 0.2f, 0.5f, 0.9f, 1);
  materialv(GL_BACK, GL_AMBIENT, 0.1f, 0.3f, 0.2f, 1);
  glEnable(GL_DEPTH_TEST);
  glTranslatef(0, 0, -4);
  glRotatef(55, 1, 0, 0);
  glRotatef(20, 0, 0, 1);
}

}  // namespace

// Inside and outside of an open cylinder: the inside shows the back material, lit from -n.
CONF_CASE(twoside_open_cylinder, "lighting two-side", 64, 64) {
  cylinderScene(true);
  cylinder(1, 2, 32, 4, false);
}

// The back face with its own specular and shininess, local viewer, and a positional light.
CONF_CASE(twoside_back_specular, "two-side", 64, 64) {
  cylinderScene(true);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  lightv(GL_LIGHT0, GL_POSITION, 0.3f, 0.5f, 0.6f, 1);
  materialv(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 10);
  materialv(GL_BACK, GL_SPECULAR, 1, 0.9f, 0.3f, 1);
  glMaterialf(GL_BACK, GL_SHININESS, 50);
  cylinder(1, 2, 32, 4, false);
}

// glFrontFace(GL_CW): the outside is now the back face (its normals still point outwards, so
// the back colour is lit from inside).
CONF_CASE(twoside_front_face_cw, "two-side", 64, 64) {
  cylinderScene(true);
  glFrontFace(GL_CW);
  cylinder(1, 2, 32, 4, false);
}

// Two-sided lighting off: back faces take the front colour of their un-negated normals.
CONF_CASE(twoside_off_cylinder, "lighting two-side", 64, 64) {
  cylinderScene(false);
  cylinder(1, 2, 32, 4, false);
}

// Flat shading with two-sided lighting: the provoking vertex's colour of the face shown.
CONF_CASE(twoside_flat_shaded, "two-side", 64, 64) {
  cylinderScene(true);
  glShadeModel(GL_FLAT);
  cylinder(1, 2, 16, 3, false);
}

// The cylinder cut by the near plane: clipped polygons keep both colours, and each fan
// triangle picks its face's.
CONF_CASE(twoside_clipped_near, "two-side", 64, 64) {
  cylinderScene(true);
  glLoadIdentity();
  glTranslatef(0, 0, -1.6f);
  glRotatef(80, 1, 0, 0);
  cylinder(1, 2.5f, 32, 4, false);
}

// ---- colour material ----

// The default: AMBIENT_AND_DIFFUSE of both faces follow glColor, per vertex.
CONF_CASE(color_material_ambient_diffuse, "lighting color-material", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  lightv(GL_LIGHT0, GL_POSITION, -0.5f, 0.5f, 1, 0);
  glTranslatef(0, 0, -3.5f);
  colorSphere(1.2f, 24, 16);
}

// EMISSION follows the colour (scaled down: the diffuse term still shows).
CONF_CASE(color_material_emission, "color-material", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glColorMaterial(GL_FRONT, GL_EMISSION);
  glEnable(GL_COLOR_MATERIAL);
  lightv(GL_LIGHT0, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1);
  glTranslatef(0, 0, -3.5f);
  glScalef(1, 1, 1);
  colorSphere(1.2f, 24, 16);
}

// SPECULAR follows the colour, shininess 16.
CONF_CASE(color_material_specular, "color-material", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glColorMaterial(GL_FRONT_AND_BACK, GL_SPECULAR);
  glEnable(GL_COLOR_MATERIAL);
  lightv(GL_LIGHT0, GL_POSITION, 0.3f, 0.3f, 1, 0);
  glMaterialf(GL_FRONT, GL_SHININESS, 16);
  materialv(GL_FRONT, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1);
  glTranslatef(0, 0, -3.5f);
  colorSphere(1.2f, 32, 24);
}

// DIFFUSE only: the colour's alpha becomes the lit alpha (stored in the RGBA buffer).
CONF_CASE(color_material_diffuse_alpha, "color-material", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glColorMaterial(GL_FRONT, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glTranslatef(0, 0, -3.5f);
  colorSphere(1.2f, 24, 16);
}

// The back face's diffuse follows the colour on the open cylinder's inside, colours per vertex.
// Expected failure (expected_failures.txt): the reference's back colour has saturated green
// and blue whenever only the BACK face tracks a colour given between glBegin and glEnd.
CONF_CASE(color_material_back_two_side, "color-material two-side", 64, 64) {
  cylinderScene(true);
  glColorMaterial(GL_BACK, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  cylinder(1, 2, 32, 4, true);
}

// The same with one colour per stack, given outside glBegin/glEnd (the reference draws that
// as the spec says).
CONF_CASE(color_material_back_stack_colors, "color-material two-side", 64, 64) {
  cylinderScene(true);
  glColorMaterial(GL_BACK, GL_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  cylinder(1, 2, 32, 4, false, true);
}

// Both faces' ambient and diffuse follow per-vertex colours, inside and outside.
CONF_CASE(color_material_both_faces_two_side, "color-material two-side", 64, 64) {
  cylinderScene(true);
  glEnable(GL_COLOR_MATERIAL);
  cylinder(1, 2, 32, 4, true);
}

// Tracking leaves the material at the last colour: after glDisable(GL_COLOR_MATERIAL) the
// sphere is drawn with the ambient and diffuse the last glColor set, whatever glColor says now.
CONF_CASE(color_material_state_after_disable, "color-material", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColor3f(0.2f, 0.9f, 0.4f);
  glDisable(GL_COLOR_MATERIAL);
  glColor3f(1, 0, 0);
  materialv(GL_FRONT, GL_AMBIENT, 0.5f, 0, 0.5f, 1);  // not tracked any more: taken
  glTranslatef(0, 0, -3.5f);
  colorSphere(1.2f, 24, 16);
}
