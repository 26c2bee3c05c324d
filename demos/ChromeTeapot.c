/* demos/ChromeTeapot.c — a chrome teapot: glutSolidTeapot with sphere-map texture coordinate
 * generation (GL 1.5 §2.11.4, GL_SPHERE_MAP on S and T) over a procedural, mipmapped sphere-map
 * image of a sky, a bright horizon and a checkered floor, modulated by specular lighting.
 * Keys: t texture on/off, l lighting on/off, m metal (chrome / gold), space pause, Esc/q quit. */
#include "DemoCommon.h"

#include <math.h>
#include <stdio.h>

static int textured = 1, lit = 1, gold = 0;
static GLuint tex;

/* A 128x128 sphere map: texel (s,t) maps to the point (x,y) = 2(s,t)-1 of the unit disc, whose
 * height y stands for the reflected direction's elevation. Sky above, a white horizon band, and a
 * floor checker whose squares shrink toward the rim (as a reflected floor does). */
static void makeTexture(void) {
  static unsigned char img[128][128][3];
  int s, t;
  for (t = 0; t < 128; ++t)
    for (s = 0; s < 128; ++s) {
      const double x = (s + 0.5) / 64.0 - 1.0, y = (t + 0.5) / 64.0 - 1.0;
      double r = sqrt(x * x + y * y);
      double cr, cg, cb;
      if (r > 1.0) r = 1.0;
      if (y > 0.08) {
        const double k = y;  /* deeper blue upward, with soft cloud bands */
        const double cloud = 0.5 + 0.5 * sin(18.0 * y + 6.0 * x);
        cr = 0.45 - 0.3 * k + 0.25 * cloud * (1.0 - k);
        cg = 0.6 - 0.25 * k + 0.25 * cloud * (1.0 - k);
        cb = 0.95;
      } else if (y > -0.06) {
        cr = cg = cb = 1.0;
      } else {
        const double d = 1.0 / (0.2 + r);
        const int check = ((int)floor(x * 4.0 * d + 8.0) ^ (int)floor(y * 4.0 * d + 8.0)) & 1;
        cr = check ? 0.55 : 0.18;
        cg = check ? 0.5 : 0.16;
        cb = check ? 0.45 : 0.14;
      }
      img[t][s][0] = (unsigned char)(cr * 255.0 + 0.5);
      img[t][s][1] = (unsigned char)(cg * 255.0 + 0.5);
      img[t][s][2] = (unsigned char)(cb * 255.0 + 0.5);
    }
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 128, 128, GL_RGB, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

static void setupLight(void) {
  static const float pos[4] = {2.0f, 4.0f, 5.0f, 0.0f};
  static const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  static const float amb[4] = {0.25f, 0.25f, 0.25f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
  glEnable(GL_LIGHT0);
}

static void material(void) {
  static const float chrome[4] = {0.9f, 0.9f, 0.95f, 1.0f};
  static const float yellow[4] = {1.0f, 0.78f, 0.3f, 1.0f};
  static const float spec[4] = {0.8f, 0.8f, 0.8f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, gold ? yellow : chrome);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
}

static void display(void) {
  const double t = demoTime();
  char l1[64];
  const char* help[3];
  glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  setupLight();  /* directional, given with the identity modelview: fixed in eye space */
  glTranslatef(0.0f, -0.1f, -4.0f);
  glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
  glRotatef((float)(50.0 * t), 0.0f, 1.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  if (lit) glEnable(GL_LIGHTING);
  else glColor3f(1.0f, 1.0f, 1.0f);
  material();
  if (textured) {
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  }
  glutSolidTeapot(1.0);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_LIGHTING);
  snprintf(l1, sizeof l1, "t tex %s  l light %s", textured ? "on" : "off", lit ? "on" : "off");
  help[0] = l1;
  help[1] = gold ? "m metal: gold" : "m metal: chrome";
  help[2] = "space pause  esc quit";
  demoHelp(help, 3);
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  demoQuitKey(key);
  if (key == 't') textured = !textured;
  if (key == 'l') lit = !lit;
  if (key == 'm') gold = !gold;
  if (key == ' ') demoTogglePause();
  glutPostRedisplay();
}

static void idle(void) { glutPostRedisplay(); }

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(256, 256);
  glutCreateWindow("teapot: sphere-mapped chrome");
  glutDisplayFunc(display);
  glutReshapeFunc(demoReshape);
  glutKeyboardFunc(keyboard);
  glutIdleFunc(idle);
  makeTexture();
  glutMainLoop();
  return 0;
}
