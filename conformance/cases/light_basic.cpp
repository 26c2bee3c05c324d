// conformance/cases/light_basic.cpp — per-vertex lighting (GL 1.5 §2.14.1, equations 2.4–2.6)
// on tessellated meshes with a normal per vertex: each term alone and together (scene
// ambient, emission, diffuse from directional and positional lights, specular with
// shininess, the local viewer, distance attenuation), several lights at once, normals under
// NORMALIZE / RESCALE_NORMAL, flat shading, and lighting feeding a 2D texture (MODULATE).
// Spot lights: light_spot.cpp; two-sided lighting and colour material: light_twoside.cpp.
//
// Meshes are built in float with the same libm on both sides; every mesh is fine enough that
// Gouraud interpolation of the vertex colours is what the pixels compare.
#include "LightUtil.h"
#include "TexgenUtil.h"

using namespace conf::light;

// Lighting on, no light enabled: the scene colour e + a_cs·a_cm alone (a flat disc).
CONF_CASE(light_scene_ambient_only, "lighting", 48, 48) {
  camera();
  glEnable(GL_LIGHTING);
  const float amb[4] = {0.5f, 0.3f, 0.9f, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  materialv(GL_FRONT, GL_AMBIENT, 0.8f, 0.6f, 0.4f, 1);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 16, 12);
}

// The default LIGHT0: white, directional along +z; default material (diffuse 0.8).
CONF_CASE(light_diffuse_default_light0, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 24, 16);
}

// A coloured directional light given under a rotated modelview (its direction is taken into
// eye space then), a coloured material, and the light's own ambient term.
CONF_CASE(light_diffuse_directional_rotated, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT1);
  glPushMatrix();
  glRotatef(50, 0, 1, 0);
  glRotatef(-30, 1, 0, 0);
  lightv(GL_LIGHT1, GL_POSITION, 0, 0, 1, 0);
  glPopMatrix();
  lightv(GL_LIGHT1, GL_DIFFUSE, 1.0f, 0.7f, 0.3f, 1);
  lightv(GL_LIGHT1, GL_AMBIENT, 0.1f, 0.15f, 0.3f, 1);
  materialv(GL_FRONT, GL_DIFFUSE, 0.9f, 0.8f, 1.0f, 1);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 24, 16);
}

// Emission adds to everything; a negative light colour subtracts (values are unclamped).
CONF_CASE(light_emission_negative_light, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT2);
  materialv(GL_FRONT, GL_EMISSION, 0.2f, 0.1f, 0.0f, 1);
  lightv(GL_LIGHT2, GL_POSITION, 1, 0, 0.3f, 0);
  lightv(GL_LIGHT2, GL_DIFFUSE, -0.6f, 0.2f, 1.5f, 1);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 24, 16);
}

// Specular highlight, infinite viewer: half vector normalize(VP + (0,0,1)), shininess 20.
CONF_CASE(light_specular_infinite_viewer, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lightv(GL_LIGHT0, GL_POSITION, -0.5f, 0.6f, 1, 0);
  materialv(GL_FRONT, GL_DIFFUSE, 0.6f, 0.2f, 0.2f, 1);
  materialv(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.7f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 32, 24);
}

// The same with LOCAL_VIEWER: the half vector from the eye direction of each vertex.
CONF_CASE(light_specular_local_viewer, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  lightv(GL_LIGHT0, GL_POSITION, -0.5f, 0.6f, 1, 0);
  materialv(GL_FRONT, GL_DIFFUSE, 0.2f, 0.3f, 0.6f, 1);
  materialv(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 64);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 32, 24);
}

// A high shininess exponent with a positional light close to the surface.
CONF_CASE(light_specular_positional_shiny, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT3);
  lightv(GL_LIGHT3, GL_POSITION, 1.5f, 1.0f, 0.5f, 1);
  lightv(GL_LIGHT3, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1);
  lightv(GL_LIGHT3, GL_SPECULAR, 1, 0.8f, 0.5f, 1);
  materialv(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 110);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 32, 24);
}

// A positional light (homogeneous: w = 2) over a plane: the direction to the light changes
// across the plane; no attenuation.
CONF_CASE(light_positional_plane, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lightv(GL_LIGHT0, GL_POSITION, 0.6f, -0.4f, 1.2f, 2);
  glTranslatef(0, 0, -3);
  glRotatef(-40, 1, 0, 0);
  grid(1.5f, 16);
}

// Distance attenuation 1 / (k0 + k1·d + k2·d²) over a plane, with an ambient light term
// (attenuated too) and specular.
CONF_CASE(light_attenuation_plane, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const float black[4] = {0, 0, 0, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
  lightv(GL_LIGHT0, GL_POSITION, 0, 0.3f, 0.6f, 1);
  lightv(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.1f, 0.1f, 1);
  lightv(GL_LIGHT0, GL_DIFFUSE, 1.5f, 1.5f, 1.2f, 1);
  glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.4f);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.6f);
  glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.9f);
  materialv(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 8);
  glTranslatef(0, 0, -3);
  glRotatef(-50, 1, 0, 0);
  grid(1.5f, 20);
}

// Quadratic attenuation only, on a sphere lit from close by.
CONF_CASE(light_attenuation_quadratic_sphere, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT5);
  lightv(GL_LIGHT5, GL_POSITION, 0.5f, 1.2f, -2.0f, 1);
  lightv(GL_LIGHT5, GL_DIFFUSE, 2, 1.6f, 1, 1);
  glLightf(GL_LIGHT5, GL_CONSTANT_ATTENUATION, 0);
  glLightf(GL_LIGHT5, GL_QUADRATIC_ATTENUATION, 1.0f);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 24, 16);
}

// Three lights of different colours at once: directional, positional attenuated, and one
// with specular.
CONF_CASE(light_three_lights, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT4);
  glEnable(GL_LIGHT6);
  lightv(GL_LIGHT0, GL_POSITION, -1, 0.2f, 0.5f, 0);
  lightv(GL_LIGHT0, GL_DIFFUSE, 0.8f, 0.1f, 0.1f, 1);
  lightv(GL_LIGHT0, GL_SPECULAR, 0, 0, 0, 1);
  lightv(GL_LIGHT4, GL_POSITION, 1.5f, 1.5f, 0, 1);
  lightv(GL_LIGHT4, GL_DIFFUSE, 0.1f, 0.9f, 0.2f, 1);
  glLightf(GL_LIGHT4, GL_LINEAR_ATTENUATION, 0.2f);
  lightv(GL_LIGHT6, GL_POSITION, 0.2f, -1, 1, 0);
  lightv(GL_LIGHT6, GL_DIFFUSE, 0.1f, 0.2f, 0.9f, 1);
  lightv(GL_LIGHT6, GL_SPECULAR, 1, 1, 1, 1);
  materialv(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 30);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 32, 24);
}

// All eight lights, dim, from all around; local viewer.
CONF_CASE(light_eight_lights, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  for (int i = 0; i < 8; ++i) {
    const float a = 2 * kPi * float(i) / 8;
    glEnable(GL_LIGHT0 + i);
    lightv(GL_LIGHT0 + i, GL_POSITION, 2 * std::cos(a), 2 * std::sin(a), 1.0f, i & 1 ? 1.0f : 0.0f);
    lightv(GL_LIGHT0 + i, GL_DIFFUSE, 0.25f * float(i & 1) + 0.1f, 0.03f * float(i), 0.3f - 0.03f * float(i), 1);
    lightv(GL_LIGHT0 + i, GL_SPECULAR, 0.2f, 0.2f, 0.2f, 1);
  }
  materialv(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 16);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 24, 16);
}

// A torus under a non-uniform scale, NORMALIZE on, lit with specular.
CONF_CASE(light_torus_normalize, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  lightv(GL_LIGHT0, GL_POSITION, 0.3f, 0.8f, 1, 0);
  materialv(GL_FRONT, GL_DIFFUSE, 0.9f, 0.5f, 0.1f, 1);
  materialv(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 12);
  glEnable(GL_DEPTH_TEST);
  glTranslatef(0, 0, -4);
  glRotatef(-55, 1, 0, 0);
  glScalef(1.2f, 0.9f, 1.4f);
  torus(1, 0.4f, 32, 16);
}

// A uniform scale with RESCALE_NORMAL: unit normals again without NORMALIZE.
CONF_CASE(light_rescale_normal, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_RESCALE_NORMAL);
  lightv(GL_LIGHT0, GL_POSITION, -0.4f, 0.5f, 1, 0);
  glEnable(GL_DEPTH_TEST);
  glTranslatef(0, 0, -4);
  glRotatef(35, 1, 1, 0);
  glScalef(0.6f, 0.6f, 0.6f);
  torus(2, 0.7f, 32, 16);
}

// Flat shading of lit triangles: the provoking vertex's lit colour per triangle.
CONF_CASE(light_flat_shaded_sphere, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glShadeModel(GL_FLAT);
  lightv(GL_LIGHT0, GL_POSITION, 0.5f, 0.5f, 1, 0);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 12, 8);
}

// Lit colour as the primary colour of texenv MODULATE on a 2D texture.
CONF_CASE(light_texture_modulate, "lighting", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lightv(GL_LIGHT0, GL_POSITION, -0.5f, 0.7f, 1, 0);
  materialv(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 10);
  glTranslatef(0, 0, -3.5f);
  glRotatef(20, 1, 0, 0);
  sphere(1.2f, 24, 16);
}

// A lit grid clipped by the near plane and the frustum sides (clipping lerps lit colours).
CONF_CASE(light_clipped_plane, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lightv(GL_LIGHT0, GL_POSITION, 0.2f, 1.0f, 0.4f, 1);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5f);
  glTranslatef(0, -0.6f, -2);
  glRotatef(-80, 1, 0, 0);
  grid(4, 8);
}

// The state as queried: light position and spot direction in eye space, colours, material
// and light model values (recorded, compared exactly).
CONF_CASE(light_state_queries, "lighting", 8, 8) {
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(1, 2, 3);
  glRotatef(30, 0, 0, 1);
  lightv(GL_LIGHT1, GL_POSITION, 1, 0.5f, -2, 1);
  lightv(GL_LIGHT1, GL_SPOT_DIRECTION, 0.5f, 1, -1, 0);
  glLoadIdentity();
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 33.3f);
  glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 95);  // INVALID_VALUE, unchanged
  conf::record("err_cutoff", double(glGetError()));
  float f[4];
  glGetLightfv(GL_LIGHT1, GL_POSITION, f);
  for (int k = 0; k < 4; ++k) conf::record(k == 0 ? "pos0" : k == 1 ? "pos1" : k == 2 ? "pos2" : "pos3", double(f[k]));
  glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, f);
  for (int k = 0; k < 3; ++k) conf::record(k == 0 ? "dir0" : k == 1 ? "dir1" : "dir2", double(f[k]));
  glGetLightfv(GL_LIGHT1, GL_SPOT_CUTOFF, f);
  conf::record("cutoff", double(f[0]));
  int iv[4];
  glGetLightiv(GL_LIGHT1, GL_POSITION, iv);
  conf::record("pos_iv0", double(iv[0]));
  glGetLightiv(GL_LIGHT0, GL_DIFFUSE, iv);
  conf::record("l0_diffuse_iv", double(iv[0]));
  materialv(GL_BACK, GL_SPECULAR, 0.25f, 1.5f, -0.5f, 1);
  glGetMaterialiv(GL_BACK, GL_SPECULAR, iv);
  conf::record("back_spec_iv0", double(iv[0]));
  conf::record("back_spec_iv2", double(iv[2]));
  glGetMaterialfv(GL_BACK, GL_SPECULAR, f);
  conf::record("back_spec_f1", double(f[1]));
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 37.6f);
  glGetMaterialiv(GL_BACK, GL_SHININESS, iv);
  conf::record("shininess_iv", double(iv[0]));
  glGetMaterialfv(GL_FRONT, GL_AMBIENT, f);
  conf::record("front_ambient0", double(f[0]));
  glGetFloatv(GL_LIGHT_MODEL_AMBIENT, f);
  conf::record("model_ambient0", double(f[0]));
  glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, iv);
  conf::record("cm_param", double(iv[0]));
  glGetIntegerv(GL_MAX_LIGHTS, iv);
  conf::record("max_lights", double(iv[0]));
  glEnable(GL_LIGHT3);
  conf::record("light3_enabled", double(glIsEnabled(GL_LIGHT3)));
  conf::record("lighting_enabled", double(glIsEnabled(GL_LIGHTING)));
  conf::record("err_end", double(glGetError()));
}

// A stress scene at 128x128: a torus under NORMALIZE with six lights of every kind (directional,
// positional attenuated, spot with exponent), local viewer, high shininess and two-sided
// lighting, so every rounding of the reference's program shows somewhere on 10k pixels.
CONF_CASE(light_stress_torus_all_terms, "lighting spot two-side", 128, 128) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_NORMALIZE);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 1);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  const GLint amb[4] = {1 << 28, 1 << 27, 1 << 29, 2147483647};
  glLightModeliv(GL_LIGHT_MODEL_AMBIENT, amb);
  for (int i = 0; i < 6; ++i) {
    const GLenum l = GL_LIGHT0 + i;
    const float a = 1.047f * float(i);
    glEnable(l);
    lightv(l, GL_POSITION, 2.5f * std::cos(a), 2.5f * std::sin(a), 1.5f, i % 3 == 0 ? 0.0f : 1.0f);
    lightv(l, GL_DIFFUSE, 0.3f + 0.1f * float(i % 3), 0.25f, 0.5f - 0.05f * float(i), 1);
    lightv(l, GL_SPECULAR, 0.6f, 0.6f, 0.5f + 0.1f * float(i & 1), 1);
    if (i % 3 == 1) {
      glLightf(l, GL_LINEAR_ATTENUATION, 0.15f);
      glLightf(l, GL_QUADRATIC_ATTENUATION, 0.05f);
    }
    if (i % 3 == 2) {
      lightv(l, GL_SPOT_DIRECTION, -std::cos(a), -std::sin(a), -0.8f, 0);
      glLightf(l, GL_SPOT_CUTOFF, 50);
      glLightf(l, GL_SPOT_EXPONENT, 6);
    }
  }
  materialv(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 96);
  materialv(GL_BACK, GL_DIFFUSE, 0.9f, 0.2f, 0.6f, 1);
  materialv(GL_BACK, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1);
  glMaterialf(GL_BACK, GL_SHININESS, 7);
  glTranslatef(0, 0, -4);
  glRotatef(-60, 1, 0, 0);
  glRotatef(15, 0, 1, 0);
  glScalef(1.3f, 0.8f, 1.1f);
  torus(1, 0.45f, 48, 24);
}

// The same sphere at 128x128 with a shiny positional light, flat-looking high exponents.
CONF_CASE(light_stress_sphere_shiny, "lighting", 128, 128) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  lightv(GL_LIGHT0, GL_POSITION, -2, 2, 1, 1);
  lightv(GL_LIGHT1, GL_POSITION, 1, -0.5f, 1, 0);
  lightv(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.3f, 0.6f, 1);
  lightv(GL_LIGHT1, GL_SPECULAR, 0.8f, 0.8f, 1, 1);
  materialv(GL_FRONT, GL_DIFFUSE, 0.7f, 0.5f, 0.3f, 1);
  materialv(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 128);
  glTranslatef(0, 0, -3.5f);
  sphere(1.3f, 64, 48);
}

// glMaterial between glBegin and glEnd: each vertex takes the material in force when it is
// given, so the colours blend across the triangles that straddle a change (a strip around a
// sphere's band, the diffuse colour changing every few vertices).
CONF_CASE(light_material_inside_begin_end, "lighting", 64, 64) {
  camera();
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  lightv(GL_LIGHT0, GL_POSITION, -0.3f, 0.4f, 1, 0);
  glTranslatef(0, 0, -3.5f);
  glRotatef(20, 1, 0, 0);
  const int slices = 32;
  for (int j = 0; j < 6; ++j) {
    const float t0 = kPi * float(j + 1) / 8.0f, t1 = kPi * float(j + 2) / 8.0f;
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= slices; ++i) {
      if (i % 4 == 0) {
        materialv(GL_FRONT, GL_DIFFUSE, 0.2f + 0.1f * float(j), float(i) / slices, 1.0f - float(i) / slices, 1);
        glMaterialf(GL_FRONT, GL_SHININESS, float(4 * i));
        materialv(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
      }
      const float p = 2 * kPi * float(i) / float(slices);
      for (float t : {t0, t1}) {
        const float n[3] = {std::sin(t) * std::cos(p), std::cos(t), std::sin(t) * std::sin(p)};
        glNormal3f(n[0], n[1], n[2]);
        glVertex3f(n[0] * 1.3f, n[1] * 1.3f, n[2] * 1.3f);
      }
    }
    glEnd();
  }
}

// GL_SEPARATE_SPECULAR_COLOR without texturing: primary and secondary colours summed per
// fragment by the reference, per vertex (each clamped first) here — the same wherever the
// clamped sum does not saturate inside a triangle.
CONF_CASE(light_separate_specular_untextured, "lighting", 64, 64) {
  camera();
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

// GL_SEPARATE_SPECULAR_COLOR with a MODULATE texture: the highlight is added after texturing
// (GL 1.5 §3.9). Expected failure until the fragment-side colour sum exists
// (expected_failures.txt): the specular term is modulated by the texture here.
CONF_CASE(light_separate_specular_textured, "lighting", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  lightv(GL_LIGHT0, GL_POSITION, -0.5f, 0.6f, 1, 0);
  materialv(GL_FRONT, GL_SPECULAR, 1, 1, 1, 1);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 32, 24);
}
