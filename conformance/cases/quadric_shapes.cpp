// conformance/cases/quadric_shapes.cpp — GLU quadrics (GLU 1.3 §6) drawn by our GLU and by
// Debian's (SGI's) libGLU: every shape with texture coordinates and each normal mode, lit, both
// orientations, the untextured sphere's pole fans and the disk's centre fan. Filled styles here;
// GLU_LINE/SILHOUETTE/POINT are drawn in geometry_lines.cpp (quadric_line_styles), and every
// style's call stream is compared byte for byte in tests/glu (glu_quadrics_trace).
#include "Case.h"

namespace {

// A 16x16 texture whose texels differ from their neighbours, LINEAR, modulating the lit colour.
void quadricTexture() {
  static unsigned char img[16 * 16 * 4];
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      unsigned char* p = &img[(y * 16 + x) * 4];
      p[0] = (unsigned char)(x * 15 + 20);
      p[1] = (unsigned char)(y * 15 + 20);
      p[2] = (unsigned char)(((x ^ y) & 1) ? 230 : 60);
      p[3] = 255;
    }
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

// A frustum looking down -z, depth test on, LIGHT0 from the upper left front, a bright material.
void litScene() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 30);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const float pos[4] = {-0.4f, 0.6f, 1.0f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  const float diffuse[4] = {0.9f, 0.85f, 0.8f, 1}, ambient[4] = {0.25f, 0.25f, 0.3f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
  const float spec[4] = {0.5f, 0.5f, 0.5f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24);
}

GLUquadric* quadric(GLenum normals, GLenum orientation, bool texture) {
  GLUquadric* q = gluNewQuadric();
  gluQuadricNormals(q, normals);
  gluQuadricOrientation(q, orientation);
  gluQuadricTexture(q, texture ? GL_TRUE : GL_FALSE);
  return q;
}

}  // namespace

// Smooth normals, texture coordinates (quad strips to the poles), outside.
CONF_CASE(quadric_sphere_smooth_textured, "quadrics lighting texture", 64, 64) {
  litScene();
  quadricTexture();
  glTranslatef(0, 0, -3.5f);
  glRotatef(-60, 1, 0, 0);
  glRotatef(25, 0, 0, 1);
  GLUquadric* q = quadric(GLU_SMOOTH, GLU_OUTSIDE, true);
  gluSphere(q, 1.2, 20, 14);
  gluDeleteQuadric(q);
}

// Flat normals without texture: the pole caps are triangle fans, one face normal per face.
CONF_CASE(quadric_sphere_flat_fans, "quadrics lighting", 64, 64) {
  litScene();
  glShadeModel(GL_FLAT);
  glTranslatef(0, 0, -3.5f);
  glRotatef(-70, 1, 0, 0);
  GLUquadric* q = quadric(GLU_FLAT, GLU_OUTSIDE, false);
  gluSphere(q, 1.2, 12, 8);
  gluDeleteQuadric(q);
}

// Inside orientation: normals point inwards and the strips wind the other way; the back half is
// culled away, so what shows is the inside of the far wall, lit and textured.
CONF_CASE(quadric_sphere_inside_textured, "quadrics lighting texture", 64, 64) {
  litScene();
  quadricTexture();
  glEnable(GL_CULL_FACE);
  glTranslatef(0, 0, -3.0f);
  glRotatef(-80, 1, 0, 0);
  GLUquadric* q = quadric(GLU_SMOOTH, GLU_INSIDE, true);
  gluSphere(q, 1.4, 16, 10);
  gluDeleteQuadric(q);
}

// A cone (top radius 0) with smooth normals along its slope and texture coordinates.
CONF_CASE(quadric_cylinder_cone_smooth_textured, "quadrics lighting texture", 64, 64) {
  litScene();
  quadricTexture();
  glTranslatef(0, -0.2f, -3.5f);
  glRotatef(-75, 1, 0, 0);
  GLUquadric* q = quadric(GLU_SMOOTH, GLU_OUTSIDE, true);
  gluCylinder(q, 1.0, 0.0, 1.8, 18, 4);
  gluDeleteQuadric(q);
}

// A tapered cylinder with flat face normals, seen from the inside through its open end.
CONF_CASE(quadric_cylinder_flat_inside_textured, "quadrics lighting texture", 64, 64) {
  litScene();
  quadricTexture();
  glShadeModel(GL_FLAT);
  glEnable(GL_CULL_FACE);
  glTranslatef(0, 0, -4.0f);
  glRotatef(-30, 1, 0, 0);
  GLUquadric* q = quadric(GLU_FLAT, GLU_INSIDE, true);
  gluCylinder(q, 1.2, 0.8, 1.5, 10, 3);
  gluDeleteQuadric(q);
}

// GLU_NONE: no normals are sent, every vertex takes the current normal; the disk with inner
// radius 0 starts with a fan around its centre; textured.
CONF_CASE(quadric_disk_none_textured, "quadrics lighting texture", 64, 64) {
  litScene();
  quadricTexture();
  glNormal3f(0.3f, 0.2f, 0.93f);
  glTranslatef(0, 0, -3.0f);
  glRotatef(-35, 1, 0, 0);
  GLUquadric* q = quadric(GLU_NONE, GLU_OUTSIDE, true);
  gluDisk(q, 0.0, 1.3, 16, 4);
  gluDeleteQuadric(q);
}

// A partial disk (a ring sector, negative sweep) facing away: GLU_INSIDE flips its single
// normal to -z and its winding, so with culling it is what shows from the front.
CONF_CASE(quadric_partial_disk_inside_flat_textured, "quadrics lighting texture", 64, 64) {
  litScene();
  quadricTexture();
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glTranslatef(0, 0, -3.0f);
  GLUquadric* q = quadric(GLU_FLAT, GLU_INSIDE, true);
  gluPartialDisk(q, 0.4, 1.4, 14, 3, 200.0, -250.0);
  gluDeleteQuadric(q);
}

// Unlit, textured with REPLACE: only the texture coordinates decide the pixels; a sphere, a
// cylinder and a disk side by side.
CONF_CASE(quadric_all_texcoords_replace, "quadrics texture", 96, 48) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-3, 3, -1.5, 1.5, -3, 3);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  quadricTexture();
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  GLUquadric* q = quadric(GLU_SMOOTH, GLU_OUTSIDE, true);
  glPushMatrix();
  glTranslatef(-2, 0, 0);
  glRotatef(-60, 1, 0, 0);
  gluSphere(q, 0.9, 12, 9);
  glPopMatrix();
  glPushMatrix();
  glRotatef(-60, 1, 0, 0);
  glTranslatef(0, 0, -0.7f);
  gluCylinder(q, 0.7, 0.5, 1.4, 12, 2);
  glPopMatrix();
  glPushMatrix();
  glTranslatef(2, 0, 0);
  gluPartialDisk(q, 0.2, 0.9, 10, 2, 30.0, 300.0);
  glPopMatrix();
  gluDeleteQuadric(q);
}

namespace {
GLenum lastQuadricError = 0;
void GLAPIENTRY onQuadricError(GLenum e) { lastQuadricError = e; }
}  // namespace

// The GLU_ERROR callback: codes for bad arguments, and gluErrorString of them.
CONF_CASE(quadric_error_callback, "quadrics errors", 8, 8) {
  GLUquadric* q = gluNewQuadric();
  gluQuadricCallback(q, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(&onQuadricError));
  lastQuadricError = 0;
  gluSphere(q, -1.0, 8, 8);
  conf::record("sphere_negative_radius", double(lastQuadricError));
  lastQuadricError = 0;
  gluCylinder(q, 1.0, 1.0, 1.0, 1, 1);
  conf::record("cylinder_one_slice", double(lastQuadricError));
  lastQuadricError = 0;
  gluDisk(q, 1.5, 1.0, 8, 1);
  conf::record("disk_inner_beyond_outer", double(lastQuadricError));
  lastQuadricError = 0;
  gluQuadricDrawStyle(q, GL_TRIANGLES);
  conf::record("bad_draw_style", double(lastQuadricError));
  lastQuadricError = 0;
  gluQuadricNormals(q, GL_TRIANGLES);
  conf::record("bad_normals", double(lastQuadricError));
  conf::record("gl_error", double(glGetError()));
  gluDeleteQuadric(q);
}
