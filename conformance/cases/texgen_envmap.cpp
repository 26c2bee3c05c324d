// conformance/cases/texgen_envmap.cpp — the texgen modes built on eye-space normals
// (GL 1.5 §2.10.4, SPEC_NOTES 1): SPHERE_MAP (s, t), REFLECTION_MAP (s, t, r: into a 3D
// texture, or s, t into a 2D one, through a texture matrix that maps [−1, 1] onto [0, 1]),
// NORMAL_MAP, and the normals themselves (§2.10.3): the normal matrix, NORMALIZE,
// RESCALE_NORMAL under a uniform scale, normals given per vertex as bytes, shorts and ints.
// Cube maps are not here (issue 4's cube-map part).
//
// Meshes (a latitude-longitude sphere, a torus) are built here with a glNormal per vertex, in
// float with the same libm on both sides. Textures are sampled LINEAR from one level.
#include <cmath>
#include <initializer_list>

#include "MeshUtil.h"
#include "TexgenUtil.h"

namespace {

using conf::mesh::kPi;

// The generated mode on the coordinates in `coords` (a string of "strq" letters).
void gen(const char* coords, GLenum mode) {
  for (const char* c = coords; *c; ++c) {
    const GLenum coord = *c == 's' ? GL_S : *c == 't' ? GL_T : *c == 'r' ? GL_R : GL_Q;
    glTexGeni(coord, GL_TEXTURE_GEN_MODE, GLint(mode));
    glEnable(GL_TEXTURE_GEN_S + (coord - GL_S));
  }
}

// Texture matrix mapping [−1, 1] onto [0, 1] on s, t and r.
void biasMatrix() {
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glTranslatef(0.5f, 0.5f, 0.5f);
  glScalef(0.5f, 0.5f, 0.5f);
  glMatrixMode(GL_MODELVIEW);
}

void camera() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 30);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// A sphere of radius r, its normals of length nlen along the radius; a torus about the z axis.
void sphere(float r, float nlen, int slices, int stacks) { conf::mesh::sphere(r, nlen, slices, stacks); }
using conf::mesh::torus;

// A quad of 4 x 4 cells in the xy plane whose normals tilt across it (a "bumpy" flat patch).
void tiltedQuad(float size) {
  const int n = 4;
  for (int j = 0; j < n; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= n; ++i)
      for (int k : {j, j + 1}) {
        const float u = float(i) / n * 2 - 1, v = float(k) / n * 2 - 1;
        glNormal3f(0.5f * u, 0.4f * v * v - 0.2f, 1);
        glVertex3f(u * size, v * size, 0);
      }
    glEnd();
  }
}

}  // namespace

// ---- SPHERE_MAP ----

// The classic: a tessellated sphere with unit normals, sphere-mapped.
CONF_CASE(texgen_sphere_tessellated_sphere, "texgen-sphere", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  gen("st", GL_SPHERE_MAP);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 1, 24, 16);
}

// A torus under a non-uniform scale with NORMALIZE on: unit eye normals.
CONF_CASE(texgen_sphere_torus_normalize, "texgen-sphere normals", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  gen("st", GL_SPHERE_MAP);
  glEnable(GL_NORMALIZE);
  glTranslatef(0, 0, -4);
  glRotatef(-55, 1, 0, 0);
  glScalef(1.2f, 0.9f, 1.4f);
  torus(1, 0.4f, 1, 24, 12);
}

// The same torus with NORMALIZE off and normals of length 0.7: the formulas run on the
// unnormalised normal as the spec (and the reference) say.
CONF_CASE(texgen_sphere_torus_unnormalized, "texgen-sphere normals", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  gen("st", GL_SPHERE_MAP);
  glTranslatef(0, 0, -4);
  glRotatef(-55, 1, 0, 0);
  glScalef(1.2f, 0.9f, 1.4f);
  torus(1, 0.4f, 0.7f, 24, 12);
}

// A flat patch with tilted normals in perspective, rotated: the eye vector u changes over
// the patch as much as the normal does.
CONF_CASE(texgen_sphere_tilted_patch, "texgen-sphere", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  gen("st", GL_SPHERE_MAP);
  glEnable(GL_NORMALIZE);
  glTranslatef(0.2f, 0, -3);
  glRotatef(30, 0, 1, 0);
  tiltedQuad(1.3f);
}

// Sphere map on unit 1 over a base texture on unit 0 (from glTexCoord), modulated, with a
// texture matrix on the sphere-mapped unit.
CONF_CASE(texgen_sphere_multitexture_matrix, "texgen-sphere multitexture texture-matrix", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  glActiveTexture(GL_TEXTURE1);
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gen("st", GL_SPHERE_MAP);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.5f, 0.5f, 0);
  glRotatef(40, 0, 0, 1);
  glTranslatef(-0.5f, -0.5f, 0);
  glMatrixMode(GL_MODELVIEW);
  glActiveTexture(GL_TEXTURE0);
  glTranslatef(0, 0, -3.5f);
  glTexCoord2f(0.3f, 0.6f);
  sphere(1.2f, 1, 20, 14);
}

// Sphere map on S only; T from the current coordinate.
CONF_CASE(texgen_sphere_s_only, "texgen-sphere", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  gen("s", GL_SPHERE_MAP);
  glTexCoord2f(0, 0.4f);
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 1, 20, 14);
}

// ---- REFLECTION_MAP ----

// S, T, R into a 3D texture through the bias matrix, on the sphere.
CONF_CASE(texgen_reflection_sphere_3d, "texgen-reflection", 64, 64) {
  camera();
  conf::texgenTexture3D(GL_CLAMP_TO_EDGE);
  gen("str", GL_REFLECTION_MAP);
  biasMatrix();
  glTranslatef(0, 0, -3.5f);
  sphere(1.2f, 1, 24, 16);
}

// S and T into a 2D texture on the torus, NORMALIZE on.
CONF_CASE(texgen_reflection_torus_2d, "texgen-reflection normals", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  gen("st", GL_REFLECTION_MAP);
  biasMatrix();
  glEnable(GL_NORMALIZE);
  glTranslatef(0, 0, -4);
  glRotatef(-60, 1, 0.2f, 0);
  torus(1, 0.45f, 1, 24, 12);
}

// Reflection under a rotated view: the reflection vector is an eye-space one.
CONF_CASE(texgen_reflection_rotated_view, "texgen-reflection", 64, 64) {
  camera();
  conf::texgenTexture3D(GL_CLAMP_TO_EDGE);
  gen("str", GL_REFLECTION_MAP);
  biasMatrix();
  glTranslatef(0.3f, -0.2f, -3.5f);
  glRotatef(70, 0.3f, 1, 0);
  sphere(1.1f, 1, 24, 16);
}

// Reflection on the tilted patch, S and T only (R keeps the current 0.5).
CONF_CASE(texgen_reflection_tilted_patch, "texgen-reflection", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  gen("st", GL_REFLECTION_MAP);
  biasMatrix();
  glEnable(GL_NORMALIZE);
  glTranslatef(-0.2f, 0.1f, -3);
  glRotatef(-25, 1, 0, 0);
  tiltedQuad(1.3f);
}

// ---- NORMAL_MAP ----

CONF_CASE(texgen_normal_sphere_3d, "texgen-normal", 64, 64) {
  camera();
  conf::texgenTexture3D(GL_CLAMP_TO_EDGE);
  gen("str", GL_NORMAL_MAP);
  biasMatrix();
  glTranslatef(0, 0, -3.5f);
  glRotatef(30, 1, 1, 0);
  sphere(1.2f, 1, 24, 16);
}

CONF_CASE(texgen_normal_torus_2d, "texgen-normal", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  gen("st", GL_NORMAL_MAP);
  biasMatrix();
  glTranslatef(0, 0, -4);
  glRotatef(-50, 1, 0, 0);
  torus(1, 0.4f, 1, 24, 12);
}

// Normal map on R only (into a 3D texture), S and T from the current coordinate.
CONF_CASE(texgen_normal_r_only, "texgen-normal", 64, 64) {
  camera();
  conf::texgenTexture3D(GL_CLAMP_TO_EDGE);
  gen("r", GL_NORMAL_MAP);
  biasMatrix();
  glTexCoord2f(0, 0.2f);
  glTranslatef(0, 0, -3.5f);
  glRotatef(-40, 0, 1, 0);
  sphere(1.2f, 1, 20, 14);
}

// ---- normals ----

// RESCALE_NORMAL under a uniform scale: a sphere of radius 2.4 drawn at scale 0.5 with unit
// object normals; the eye normals (length 2 before the rescale) come back to unit length.
CONF_CASE(normals_rescale_uniform_scale, "normals texgen-normal", 64, 64) {
  camera();
  conf::texgenTexture3D(GL_CLAMP_TO_EDGE);
  gen("str", GL_NORMAL_MAP);
  biasMatrix();
  glEnable(GL_RESCALE_NORMAL);
  glTranslatef(0, 0, -3.5f);
  glRotatef(20, 1, 0, 0);
  glScalef(0.5f, 0.5f, 0.5f);
  sphere(2.4f, 1, 24, 16);
}

// The same without RESCALE_NORMAL: the eye normals have length 2 (the bias matrix maps
// [−1, 1], so the colours saturate at the clamp).
CONF_CASE(normals_uniform_scale_unrescaled, "normals texgen-normal", 64, 64) {
  camera();
  conf::texgenTexture3D(GL_CLAMP_TO_EDGE);
  gen("str", GL_NORMAL_MAP);
  biasMatrix();
  glTranslatef(0, 0, -3.5f);
  glRotatef(20, 1, 0, 0);
  glScalef(0.5f, 0.5f, 0.5f);
  sphere(2.4f, 1, 24, 16);
}

// RESCALE_NORMAL with sphere mapping under a uniform scale of 2.
CONF_CASE(normals_rescale_sphere_map, "normals texgen-sphere", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  gen("st", GL_SPHERE_MAP);
  glEnable(GL_RESCALE_NORMAL);
  glTranslatef(0, 0, -3.5f);
  glScalef(2, 2, 2);
  sphere(0.6f, 1, 24, 16);
}

// NORMALIZE under a non-uniform scale, normals of length 3 in object space.
CONF_CASE(normals_normalize_nonuniform, "normals texgen-normal", 64, 64) {
  camera();
  conf::texgenTexture3D(GL_CLAMP_TO_EDGE);
  gen("str", GL_NORMAL_MAP);
  biasMatrix();
  glEnable(GL_NORMALIZE);
  glTranslatef(0, 0, -3.5f);
  glScalef(1.4f, 0.8f, 1);
  sphere(1, 3, 24, 16);
}

// Normals given as bytes, shorts and ints (mapped to [−1, 1] as (2c + 1)/(2^b − 1)) on three
// quads, normal-mapped.
CONF_CASE(normals_integer_types, "normals texgen-normal", 96, 32) {
  conf::pixelOrtho(96, 32);
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  gen("st", GL_NORMAL_MAP);
  biasMatrix();
  const float x0[3] = {2, 34, 66};
  for (int k = 0; k < 3; ++k) {
    glBegin(GL_QUADS);
    for (int c = 0; c < 4; ++c) {
      const int sx = (c == 1 || c == 2) ? 1 : -1, sy = c >= 2 ? 1 : -1;
      if (k == 0) glNormal3b(GLbyte(sx * 90), GLbyte(sy * 50), 100);
      if (k == 1) glNormal3s(GLshort(sx * 20000), GLshort(sy * 9000), 30000);
      if (k == 2) glNormal3i(sx * 1500000000, sy * 400000000, 1000000000);
      glVertex2f(x0[k] + (sx > 0 ? 28.0f : 0.0f), sy > 0 ? 30.0f : 2.0f);
    }
    glEnd();
  }
}

// ---- NEAREST on a fine texture: a texel boundary shows any coordinate that differs ----

namespace {
// 64x64 NEAREST, every texel distinct: a coordinate off by more than a texel boundary's
// rounding shows as a different colour.
void fineNearest2D() {
  static unsigned char img[64 * 64 * 4];
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      unsigned char* p = &img[(y * 64 + x) * 4];
      p[0] = (unsigned char)(x * 4 + 2);
      p[1] = (unsigned char)(y * 4 + 2);
      p[2] = (unsigned char)(((x ^ y) & 1) ? 200 : 60);
      p[3] = 255;
    }
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}
}  // namespace

CONF_CASE(texgen_sphere_nearest_fine, "texgen-sphere", 64, 64) {
  camera();
  fineNearest2D();
  gen("st", GL_SPHERE_MAP);
  glEnable(GL_NORMALIZE);
  glTranslatef(0, 0, -3.5f);
  glRotatef(20, 1, 0.5f, 0);
  sphere(1.2f, 1, 24, 16);
}

CONF_CASE(texgen_reflection_nearest_fine, "texgen-reflection", 64, 64) {
  camera();
  fineNearest2D();
  gen("st", GL_REFLECTION_MAP);
  biasMatrix();
  glTranslatef(0, 0, -4);
  glRotatef(-60, 1, 0.2f, 0);
  torus(1, 0.45f, 1, 24, 12);
}

CONF_CASE(texgen_normal_nearest_fine_rescale, "texgen-normal normals", 64, 64) {
  camera();
  fineNearest2D();
  gen("st", GL_NORMAL_MAP);
  biasMatrix();
  glEnable(GL_RESCALE_NORMAL);
  glTranslatef(0, 0, -3.5f);
  glRotatef(35, 0, 1, 0.3f);
  glScalef(0.7f, 0.7f, 0.7f);
  sphere(1.6f, 1, 24, 16);
}
