/* demos/TexCube.c — a spinning cube with a mipmapped procedural texture (GL 1.5 §3.8.8-3.8.9),
 * whose keys cycle the minification filter (all six), the magnification filter and the wrap mode
 * (texture coordinates run from -0.5 to 1.5 across each face, so the wrap mode shows).
 * Keys: f min filter, g mag filter, w wrap mode, space pause, Esc/q quit. */
#include "DemoCommon.h"

#include <stdio.h>

static const GLenum kMin[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                              GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
static const char* const kMinName[] = {"NEAREST", "LINEAR", "NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_NEAREST",
                                       "NEAREST_MIPMAP_LINEAR", "LINEAR_MIPMAP_LINEAR"};
static const GLenum kMag[] = {GL_LINEAR, GL_NEAREST};
static const char* const kMagName[] = {"LINEAR", "NEAREST"};
static const GLenum kWrap[] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, GL_CLAMP};
static const char* const kWrapName[] = {"REPEAT", "CLAMP_TO_EDGE", "MIRRORED_REPEAT", "CLAMP"};

static int minMode = 5, magMode = 0, wrapMode = 0;
static GLuint tex;

/* 64x64: a checkerboard of 8-texel squares in two tones, a bright border ring and hash noise,
 * so every filter and every mipmap level looks different. */
static void makeTexture(void) {
  static unsigned char img[64][64][3];
  int x, y;
  for (y = 0; y < 64; ++y)
    for (x = 0; x < 64; ++x) {
      const int check = ((x >> 3) ^ (y >> 3)) & 1;
      const unsigned n = demoHash((unsigned)x, (unsigned)y, 1u) & 31u;
      unsigned char r = check ? 230 : 40, g = check ? 180 : 60, b = check ? 60 : 170;
      if (x < 2 || y < 2 || x > 61 || y > 61) r = 250, g = 250, b = 250;
      img[y][x][0] = (unsigned char)(r - n / 2);
      img[y][x][1] = (unsigned char)(g - n / 2);
      img[y][x][2] = (unsigned char)(b - n / 4);
    }
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, img);
}

static void applyModes(void) {
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)kMin[minMode]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)kMag[magMode]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLint)kWrap[wrapMode]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (GLint)kWrap[wrapMode]);
}

static void face(const float n[3], const float v[4][3]) {
  static const float st[4][2] = {{-0.5f, -0.5f}, {1.5f, -0.5f}, {1.5f, 1.5f}, {-0.5f, 1.5f}};
  int i;
  glNormal3fv(n);
  for (i = 0; i < 4; ++i) {
    glTexCoord2fv(st[i]);
    glVertex3fv(v[i]);
  }
}

static void cube(void) {
  static const float n[6][3] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
  static const float v[6][4][3] = {
      {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},     {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}},
      {{1, -1, 1}, {1, -1, -1}, {1, 1, -1}, {1, 1, 1}},     {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
      {{-1, 1, 1}, {1, 1, 1}, {1, 1, -1}, {-1, 1, -1}},     {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}}};
  int f;
  glBegin(GL_QUADS);
  for (f = 0; f < 6; ++f) face(n[f], v[f]);
  glEnd();
}

static void display(void) {
  const double t = demoTime();
  char l1[64], l2[64], l3[64];
  const char* help[4];
  glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glTranslatef(0.0f, -0.2f, -5.5f);
  glRotatef((float)(25.0 + 40.0 * t), 1.0f, 0.0f, 0.0f);
  glRotatef((float)(30.0 + 65.0 * t), 0.0f, 1.0f, 0.0f);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_CULL_FACE);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  applyModes();
  cube();
  glDisable(GL_TEXTURE_2D);
  snprintf(l1, sizeof l1, "f min %s", kMinName[minMode]);
  snprintf(l2, sizeof l2, "g mag %s", kMagName[magMode]);
  snprintf(l3, sizeof l3, "w wrap %s", kWrapName[wrapMode]);
  help[0] = l1, help[1] = l2, help[2] = l3, help[3] = "space pause  esc quit";
  demoHelp(help, 4);
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  demoQuitKey(key);
  if (key == 'f') minMode = (minMode + 1) % 6;
  if (key == 'g') magMode = (magMode + 1) % 2;
  if (key == 'w') wrapMode = (wrapMode + 1) % 4;
  if (key == ' ') demoTogglePause();
  glutPostRedisplay();
}

static void idle(void) { glutPostRedisplay(); }

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(256, 256);
  glutCreateWindow("texcube: mipmapped cube");
  glutDisplayFunc(display);
  glutReshapeFunc(demoReshape);
  glutKeyboardFunc(keyboard);
  glutIdleFunc(idle);
  makeTexture();
  glutMainLoop();
  return 0;
}
