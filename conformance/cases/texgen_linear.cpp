// conformance/cases/texgen_linear.cpp — the linear texgen modes (GL 1.5 §2.10.4, SPEC_NOTES 1):
// OBJECT_LINEAR (planes in object space: the texture sticks to a rotating model), EYE_LINEAR
// (planes multiplied by the inverse modelview current when they are specified, then applied to
// eye coordinates: specified under one modelview and drawn under another), generated
// coordinates through the texture matrix, with multitexture, and the slide projector (EYE_LINEAR
// on all four coordinates, a projector texture matrix, the q divide per fragment).
//
// Textures are sampled LINEAR from one level (no texel-boundary flips from sub-ulp coordinate
// differences, no level choice): the coordinate path is what is compared.
#include <cmath>

#include "CaseUtil.h"
#include "TexgenUtil.h"

namespace {

using conf::pixelOrtho;

void gen(GLenum coord, GLenum mode, GLenum planeName, float a, float b, float c, float d) {
  const GLfloat p[4] = {a, b, c, d};
  glTexGeni(coord, GL_TEXTURE_GEN_MODE, GLint(mode));
  glTexGenfv(coord, planeName, p);
  glEnable(GL_TEXTURE_GEN_S + (coord - GL_S));
}

void camera() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 30);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// An n x n grid of GL_QUADS over [x0,x1] x [y0,y1] at z (normal +z), no texture coordinates.
void grid(float x0, float y0, float x1, float y1, float z, int n) {
  glNormal3f(0, 0, 1);
  glBegin(GL_QUADS);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float xa = x0 + (x1 - x0) * float(i) / float(n), xb = x0 + (x1 - x0) * float(i + 1) / float(n);
      const float ya = y0 + (y1 - y0) * float(j) / float(n), yb = y0 + (y1 - y0) * float(j + 1) / float(n);
      glVertex3f(xa, ya, z);
      glVertex3f(xb, ya, z);
      glVertex3f(xb, yb, z);
      glVertex3f(xa, yb, z);
    }
  glEnd();
}

// A unit cube's six faces (GL_QUADS), centred at the origin.
void cube() {
  static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  static const int f[6][4] = {{4, 5, 6, 7}, {1, 0, 3, 2}, {5, 1, 2, 6}, {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4}};
  glEnable(GL_CULL_FACE);
  glBegin(GL_QUADS);
  for (const auto& face : f)
    for (int k : face) glVertex3fv(v[k]);
  glEnd();
  glDisable(GL_CULL_FACE);
}

// The slide projector's texture matrix: bias and scale into [0,1], the projector's frustum,
// then its view (looking from (px,py,pz) at (ax,ay,az)).
void projectorMatrix(float px, float py, float pz, float ax, float ay, float az) {
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glTranslatef(0.5f, 0.5f, 0);
  glScalef(0.5f, 0.5f, 1);
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1, 20);
  gluLookAt(px, py, pz, ax, ay, az, 0, 1, 0);
  glMatrixMode(GL_MODELVIEW);
}

// EYE_LINEAR on S, T, R, Q with the identity planes, specified under the modelview current now.
void eyeIdentityPlanes() {
  gen(GL_S, GL_EYE_LINEAR, GL_EYE_PLANE, 1, 0, 0, 0);
  gen(GL_T, GL_EYE_LINEAR, GL_EYE_PLANE, 0, 1, 0, 0);
  gen(GL_R, GL_EYE_LINEAR, GL_EYE_PLANE, 0, 0, 1, 0);
  gen(GL_Q, GL_EYE_LINEAR, GL_EYE_PLANE, 0, 0, 0, 1);
}

// The camera's view of the scene: a floor and a back wall.
void cameraView() {
  glLoadIdentity();
  glTranslatef(0, -1, -6);
  glRotatef(25, 1, 0, 0);
}
void floorAndWall() {
  glPushMatrix();
  glRotatef(-90, 1, 0, 0);
  grid(-3, -3, 3, 3, 0, 6);  // floor y = 0
  glPopMatrix();
  grid(-3, 0, 3, 4, -3, 6);  // back wall z = -3
}

}  // namespace

// ---- OBJECT_LINEAR ----

// Planes with both slopes and offsets on S and T over a screen-aligned quad, REPEAT.
CONF_CASE(texgen_object_st_planes, "texgen-object", 64, 64) {
  pixelOrtho(64, 64);
  conf::texgenTexture2D(GL_REPEAT);
  gen(GL_S, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 1.0f / 28, 0.004f, 0, 0.1f);
  gen(GL_T, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, -0.01f, 1.0f / 22, 0, 0.3f);
  grid(3, 3, 61, 61, 0, 1);
  GLint mode = 0;
  glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &mode);
  conf::record("s_mode", mode);
}

// The same cube drawn three times under different rotations: object planes make the texture
// stick to the model (the modelview does not enter OBJECT_LINEAR).
CONF_CASE(texgen_object_rotating_model, "texgen-object", 96, 64) {
  camera();
  conf::texgenTexture2D(GL_REPEAT);
  gen(GL_S, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0.5f, 0, 0.25f, 0.5f);
  gen(GL_T, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0, 0.5f, -0.25f, 0.5f);
  const float angle[3] = {10, 55, 130};
  for (int k = 0; k < 3; ++k) {
    glLoadIdentity();
    glTranslatef(-2.6f + 2.6f * float(k), 0, -7);
    glRotatef(angle[k], 1, 0.6f, 0.2f);
    glScalef(0.8f, 0.8f, 0.8f);
    cube();
  }
}

// S, T and R from object planes into a 3D texture: a slanted quad slices the volume.
CONF_CASE(texgen_object_str_3d, "texgen-object", 64, 64) {
  camera();
  conf::texgenTexture3D(GL_REPEAT);
  gen(GL_S, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0.4f, 0, 0, 0.5f);
  gen(GL_T, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0, 0.4f, 0, 0.5f);
  gen(GL_R, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0.1f, 0.15f, 0.5f, 0.5f);
  glTranslatef(0, 0, -4);
  glRotatef(40, 1, 1, 0);
  grid(-1.2f, -1.2f, 1.2f, 1.2f, 0, 4);
}

// Q from an object plane too: q = 1 + 0.6 x varies over the quad, so the divide per fragment
// bends the texture.
CONF_CASE(texgen_object_q_plane, "texgen-object projective", 64, 64) {
  pixelOrtho(64, 64);
  conf::texgenTexture2D(GL_REPEAT);
  gen(GL_S, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 1.0f / 20, 0, 0, 0);
  gen(GL_T, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0, 1.0f / 20, 0, 0);
  gen(GL_Q, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0.03f, 0.01f, 0, 0.7f);
  grid(2, 2, 62, 62, 0, 1);
}

// Generated coordinates go through the texture matrix (rotate about the centre, scale).
CONF_CASE(texgen_object_texture_matrix, "texgen-object texture-matrix", 64, 64) {
  pixelOrtho(64, 64);
  conf::texgenTexture2D(GL_REPEAT);
  gen(GL_S, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 1.0f / 64, 0, 0, 0);
  gen(GL_T, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0, 1.0f / 64, 0, 0);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.5f, 0.5f, 0);
  glRotatef(33, 0, 0, 1);
  glScalef(1.7f, 1.3f, 1);
  glTranslatef(-0.5f, -0.5f, 0);
  glMatrixMode(GL_MODELVIEW);
  grid(2, 2, 62, 62, 0, 2);
}

// ---- EYE_LINEAR ----

// Identity-equivalent planes under the identity modelview, drawn under a rotated modelview in
// perspective: the pattern follows eye space, not the object.
CONF_CASE(texgen_eye_st_perspective, "texgen-eye", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_REPEAT);
  gen(GL_S, GL_EYE_LINEAR, GL_EYE_PLANE, 0.5f, 0, 0, 0.5f);
  gen(GL_T, GL_EYE_LINEAR, GL_EYE_PLANE, 0, 0.5f, 0.1f, 0.5f);
  glTranslatef(0, 0, -4);
  glRotatef(-50, 1, 0, 0);
  glRotatef(20, 0, 0, 1);
  grid(-1.5f, -1.5f, 1.5f, 1.5f, 0, 3);
}

// Planes specified under one modelview (a rotation and translation: stored as p·M⁻¹) and
// drawn under another; the stored planes are recorded as the reference reads them back.
CONF_CASE(texgen_eye_planes_two_modelviews, "texgen-eye", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_REPEAT);
  glTranslatef(0.3f, -0.2f, -2);
  glRotatef(30, 0, 0, 1);
  glScalef(1.5f, 1.5f, 1.5f);
  gen(GL_S, GL_EYE_LINEAR, GL_EYE_PLANE, 0.6f, 0, 0, 0.5f);
  gen(GL_T, GL_EYE_LINEAR, GL_EYE_PLANE, 0, 0.6f, 0.2f, 0.5f);
  GLfloat p[4];
  glGetTexGenfv(GL_S, GL_EYE_PLANE, p);
  for (int k = 0; k < 4; ++k) conf::record(k == 0 ? "s_plane0" : k == 1 ? "s_plane1" : k == 2 ? "s_plane2" : "s_plane3", std::round(p[k] * 1e5) / 1e5);
  glLoadIdentity();
  glTranslatef(0, 0, -4);
  glRotatef(25, 0, 1, 0);
  grid(-1.5f, -1.5f, 1.5f, 1.5f, 0, 3);
}

// S, T, R from eye planes into a 3D texture, Q from an eye plane as well.
CONF_CASE(texgen_eye_strq_3d, "texgen-eye projective", 64, 64) {
  camera();
  conf::texgenTexture3D(GL_REPEAT);
  gen(GL_S, GL_EYE_LINEAR, GL_EYE_PLANE, 0.3f, 0, 0, 0.5f);
  gen(GL_T, GL_EYE_LINEAR, GL_EYE_PLANE, 0, 0.3f, 0, 0.5f);
  gen(GL_R, GL_EYE_LINEAR, GL_EYE_PLANE, 0, 0, 0.25f, 1.5f);
  gen(GL_Q, GL_EYE_LINEAR, GL_EYE_PLANE, 0, 0, -0.1f, 0.8f);
  glTranslatef(0, 0, -4);
  glRotatef(50, 1, 0.3f, 0);
  grid(-1.5f, -1.5f, 1.5f, 1.5f, 0, 4);
}

// Two units: unit 0 EYE_LINEAR on one texture, unit 1 OBJECT_LINEAR on another, modulated.
CONF_CASE(texgen_eye_object_multitexture, "texgen-eye texgen-object multitexture", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_REPEAT);
  gen(GL_S, GL_EYE_LINEAR, GL_EYE_PLANE, 0.4f, 0, 0, 0.5f);
  gen(GL_T, GL_EYE_LINEAR, GL_EYE_PLANE, 0, 0.4f, 0, 0.5f);
  glActiveTexture(GL_TEXTURE1);
  conf::texgenTexture2D(GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  gen(GL_S, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0, 0.7f, 0, 0.2f);
  gen(GL_T, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0.7f, 0, 0, 0.6f);
  glActiveTexture(GL_TEXTURE0);
  glTranslatef(0, 0, -4);
  glRotatef(-35, 1, 0, 0);
  grid(-1.5f, -1.5f, 1.5f, 1.5f, 0, 3);
}

// S generated from an eye plane, T from glTexCoord per vertex (a disabled coordinate keeps the
// current value), on a unit with no glTexCoord for S.
CONF_CASE(texgen_eye_s_only, "texgen-eye", 64, 64) {
  pixelOrtho(64, 64);
  conf::texgenTexture2D(GL_REPEAT);
  gen(GL_S, GL_EYE_LINEAR, GL_EYE_PLANE, 1.0f / 30, 1.0f / 90, 0, 0);
  glBegin(GL_QUADS);
  glTexCoord2f(9, 0.1f); glVertex2f(3, 3);
  glTexCoord2f(9, 0.1f); glVertex2f(61, 3);
  glTexCoord2f(9, 1.9f); glVertex2f(61, 61);
  glTexCoord2f(9, 1.2f); glVertex2f(3, 61);
  glEnd();
}

// ---- the slide projector ----

// EYE_LINEAR on all four coordinates with identity planes specified under the camera's view
// matrix (so they give world coordinates), a projector texture matrix: the image is thrown on
// a floor and a wall; q is divided per fragment.
CONF_CASE(texgen_projector_floor_wall, "projective texgen-eye", 96, 96) {
  camera();
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  cameraView();
  eyeIdentityPlanes();
  projectorMatrix(1.5f, 3, 3, 0, 0.5f, -1);
  floorAndWall();
}

// The same scene with the planes given under the identity (eye coordinates) and the camera's
// inverse view folded into the texture matrix instead: the same projection, other arithmetic.
CONF_CASE(texgen_projector_inverse_view, "projective texgen-eye texture-matrix", 96, 96) {
  camera();
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  eyeIdentityPlanes();
  projectorMatrix(-1.5f, 2.5f, 3, 0.5f, 0.5f, -1);
  glMatrixMode(GL_TEXTURE);
  glRotatef(-25, 1, 0, 0);  // inverse of cameraView()
  glTranslatef(0, 1, 6);
  glMatrixMode(GL_MODELVIEW);
  cameraView();
  floorAndWall();
}

// A floor that runs through the camera's near plane: the clipper lerps the generated (s,t,r,q).
CONF_CASE(texgen_projector_clipped, "projective texgen-eye clip", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_REPEAT);
  glLoadIdentity();
  glTranslatef(0, -0.8f, 0);
  eyeIdentityPlanes();
  projectorMatrix(0, 3, -2, 0, 0, -6);
  glRotatef(-90, 1, 0, 0);
  grid(-3, -8, 3, 2, 0, 2);
}

// The projector over a base texture: unit 0 textured from glTexCoord, unit 1 the projector
// (EYE_LINEAR STRQ), modulated.
CONF_CASE(texgen_projector_multitexture, "projective texgen-eye multitexture", 64, 64) {
  camera();
  conf::texgenTexture2D(GL_REPEAT);
  glActiveTexture(GL_TEXTURE1);
  conf::texgenTexture2D(GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  cameraView();
  eyeIdentityPlanes();
  projectorMatrix(0.5f, 3, 2, 0, 0, -1);
  glActiveTexture(GL_TEXTURE0);
  glRotatef(-90, 1, 0, 0);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0); glVertex3f(-3, -3, 0);
  glTexCoord2f(3, 0); glVertex3f(3, -3, 0);
  glTexCoord2f(3, 3); glVertex3f(3, 3, 0);
  glTexCoord2f(0, 3); glVertex3f(-3, 3, 0);
  glEnd();
}

// ---- NEAREST on a fine texture: a texel boundary shows any coordinate that differs ----

namespace {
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

// Eye planes under one rotated modelview, drawn under another, NEAREST.
CONF_CASE(texgen_eye_nearest_fine, "texgen-eye", 64, 64) {
  camera();
  fineNearest2D();
  glRotatef(17, 0.2f, 0.4f, 1);
  glTranslatef(0.1f, 0.3f, -1);
  gen(GL_S, GL_EYE_LINEAR, GL_EYE_PLANE, 0.37f, 0.05f, 0.11f, 0.5f);
  gen(GL_T, GL_EYE_LINEAR, GL_EYE_PLANE, -0.04f, 0.41f, 0.07f, 0.5f);
  glLoadIdentity();
  glTranslatef(0, 0, -4);
  glRotatef(-40, 1, 0.3f, 0);
  grid(-1.5f, -1.5f, 1.5f, 1.5f, 0, 3);
}

CONF_CASE(texgen_object_nearest_fine, "texgen-object", 64, 64) {
  camera();
  fineNearest2D();
  gen(GL_S, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0.31f, 0.07f, 0.13f, 0.5f);
  gen(GL_T, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, -0.06f, 0.33f, 0.09f, 0.5f);
  gen(GL_Q, GL_OBJECT_LINEAR, GL_OBJECT_PLANE, 0.05f, 0.02f, 0, 1);
  glTranslatef(0, 0, -4);
  glRotatef(35, 1, 0.6f, 0.2f);
  cube();
}

// The slide projector, NEAREST.
CONF_CASE(texgen_projector_nearest_fine, "projective texgen-eye", 96, 96) {
  camera();
  fineNearest2D();
  cameraView();
  eyeIdentityPlanes();
  projectorMatrix(1.5f, 3, 3, 0, 0.5f, -1);
  floorAndWall();
}

// ---- state: errors and queries, recorded and compared with the reference (draws nothing) ----

CONF_CASE(texgen_state_errors_queries, "texgen-eye texgen-object state", 16, 16) {
  while (glGetError() != GL_NO_ERROR) {
  }
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
  conf::record("sphere_on_r", glGetError());
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  conf::record("reflection_on_q", glGetError());
  glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
  conf::record("normal_on_q", glGetError());
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
  conf::record("reflection_on_r", glGetError());
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REPLACE);
  conf::record("bad_mode", glGetError());
  glTexGeni(GL_Q + 1, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  conf::record("bad_coord", glGetError());
  glTexGenf(GL_T, GL_TEXTURE_GEN_MODE, 9217.6f);  // truncated: GL_OBJECT_LINEAR
  conf::record("float_mode_error", glGetError());
  GLint m = 0;
  glGetTexGeniv(GL_T, GL_TEXTURE_GEN_MODE, &m);
  conf::record("float_mode", m);
  glGetTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, &m);
  conf::record("r_mode", m);
  glTexGeni(GL_S, GL_EYE_PLANE, 2);  // a scalar plane form: (2, 0, 0, 0)
  conf::record("scalar_plane_error", glGetError());
  GLfloat p[4] = {9, 9, 9, 9};
  glGetTexGenfv(GL_S, GL_EYE_PLANE, p);
  conf::record("scalar_plane0", p[0]);
  conf::record("scalar_plane1", p[1]);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(1, 2, 3);
  glScalef(2, 4, 2);
  const GLfloat pl[4] = {1.5f, -2.7f, 0.25f, 0.5f};
  glTexGenfv(GL_Q, GL_EYE_PLANE, pl);
  glTexGenfv(GL_Q, GL_OBJECT_PLANE, pl);
  glLoadIdentity();
  GLint pi[4];
  GLdouble pd[4];
  glGetTexGeniv(GL_Q, GL_EYE_PLANE, pi);
  glGetTexGendv(GL_Q, GL_EYE_PLANE, pd);
  const char* ki[4] = {"eye_plane_i0", "eye_plane_i1", "eye_plane_i2", "eye_plane_i3"};
  const char* kd[4] = {"eye_plane_d0", "eye_plane_d1", "eye_plane_d2", "eye_plane_d3"};
  for (int k = 0; k < 4; ++k) {
    conf::record(ki[k], pi[k]);
    conf::record(kd[k], pd[k]);
  }
  glGetTexGeniv(GL_Q, GL_OBJECT_PLANE, pi);
  conf::record("object_plane_i1", pi[1]);
  glGetTexGeniv(GL_S, GL_OBJECT_PLANE + 9, pi);
  conf::record("bad_pname", glGetError());
  glActiveTexture(GL_TEXTURE3);
  glEnable(GL_TEXTURE_GEN_R);
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_TEXTURE_GEN_R, &b);
  conf::record("unit3_gen_r", b);
  glActiveTexture(GL_TEXTURE0);
  conf::record("unit0_gen_r", glIsEnabled(GL_TEXTURE_GEN_R));
  conf::record("final_error", glGetError());
}
