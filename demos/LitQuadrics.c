/* demos/LitQuadrics.c — lit, textured GLU quadrics (GLU 1.3 §6: gluSphere, gluCylinder,
 * gluDisk, gluPartialDisk with gluQuadricTexture and gluQuadricNormals): four shapes turning
 * under two lights (a white directional one and an orange point light circling them), with
 * two-sided lighting for the disks' backs and a mipmapped stripe texture modulated by the lit
 * colour (GL 1.5 §2.14, §3.8).
 * Keys: t texture on/off, 1 and 2 the lights, n normals smooth/flat, o orientation outside/inside,
 * space pause, Esc/q quit. */
#include "DemoCommon.h"

#include <math.h>
#include <stdio.h>

static int textured = 1, light1 = 1, light2 = 1, smooth = 1, outside = 1;
static GLuint tex;
static GLUquadric* quad;

/* 64x64: diagonal stripes in three colours crossed by a checker, so s and t both show. */
static void makeTexture(void) {
  static unsigned char img[64][64][3];
  static const unsigned char band[3][3] = {{235, 200, 90}, {90, 170, 220}, {230, 110, 120}};
  int x, y, c;
  for (y = 0; y < 64; ++y)
    for (x = 0; x < 64; ++x) {
      const int b = ((x + y) / 6) % 3;
      const int check = ((x >> 4) ^ (y >> 4)) & 1;
      for (c = 0; c < 3; ++c) img[y][x][c] = (unsigned char)(check ? band[b][c] : band[b][c] * 3 / 4);
    }
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

static void lights(double t) {
  static const float dir[4] = {0.5f, 0.8f, 1.0f, 0.0f};
  static const float white[4] = {0.85f, 0.85f, 0.85f, 1.0f};
  static const float orange[4] = {1.0f, 0.55f, 0.2f, 1.0f};
  static const float amb[4] = {0.15f, 0.15f, 0.18f, 1.0f};
  const float pos[4] = {(float)(3.0 * cos(t)), 1.0f, (float)(3.0 * sin(t)), 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, dir);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightfv(GL_LIGHT1, GL_POSITION, pos);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, orange);
  glLightfv(GL_LIGHT1, GL_SPECULAR, orange);
  glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.15f);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  if (light1) glEnable(GL_LIGHT0);
  else glDisable(GL_LIGHT0);
  if (light2) glEnable(GL_LIGHT1);
  else glDisable(GL_LIGHT1);
}

static void place(float x, float y, double t, float speed) {
  glPushMatrix();
  glTranslatef(x, y, 0.0f);
  glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
  glRotatef((float)(speed * t), 0.0f, 0.0f, 1.0f);
}

static void display(void) {
  const double t = demoTime();
  static const float spec[4] = {0.6f, 0.6f, 0.6f, 1.0f};
  static const float diff[4] = {0.9f, 0.9f, 0.9f, 1.0f};
  char l1[64], l2[64];
  const char* help[4];
  glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, -0.2f, -7.0f);
  glRotatef(10.0f, 1.0f, 0.0f, 0.0f);
  lights(t);
  glEnable(GL_LIGHTING);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diff);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
  if (textured) {
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  }
  gluQuadricTexture(quad, textured ? GL_TRUE : GL_FALSE);
  gluQuadricNormals(quad, smooth ? GLU_SMOOTH : GLU_FLAT);
  gluQuadricOrientation(quad, outside ? GLU_OUTSIDE : GLU_INSIDE);

  place(-1.3f, 1.1f, t, 40.0f);
  gluSphere(quad, 0.9, 28, 18);
  glPopMatrix();
  place(1.3f, 1.1f, t, -35.0f);
  glTranslatef(0.0f, 0.0f, -0.7f);
  gluCylinder(quad, 0.7, 0.35, 1.4, 28, 6);
  glPopMatrix();
  place(-1.3f, -1.2f, t, 25.0f);
  gluDisk(quad, 0.3, 0.95, 32, 4);
  glPopMatrix();
  place(1.3f, -1.2f, t, -50.0f);
  gluPartialDisk(quad, 0.2, 0.95, 32, 4, 30.0, 250.0);
  glPopMatrix();

  glDisable(GL_TEXTURE_2D);
  glDisable(GL_LIGHTING);
  snprintf(l1, sizeof l1, "t tex %s  1/2 lights %s%s", textured ? "on" : "off", light1 ? "1" : "-", light2 ? "2" : "-");
  snprintf(l2, sizeof l2, "n %s  o %s", smooth ? "GLU_SMOOTH" : "GLU_FLAT", outside ? "OUTSIDE" : "INSIDE");
  help[0] = l1, help[1] = l2, help[2] = "space pause  esc quit";
  demoHelp(help, 3);
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  demoQuitKey(key);
  if (key == 't') textured = !textured;
  if (key == '1') light1 = !light1;
  if (key == '2') light2 = !light2;
  if (key == 'n') smooth = !smooth;
  if (key == 'o') outside = !outside;
  if (key == ' ') demoTogglePause();
  glutPostRedisplay();
}

static void idle(void) { glutPostRedisplay(); }

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(256, 256);
  glutCreateWindow("quadrics: lit GLU shapes");
  glutDisplayFunc(display);
  glutReshapeFunc(demoReshape);
  glutKeyboardFunc(keyboard);
  glutIdleFunc(idle);
  quad = gluNewQuadric();
  makeTexture();
  glutMainLoop();
  return 0;
}
