/* demos/FogTerrain.c — a fogged, textured terrain: a lit 48x48 heightfield flown over (the
 * heights and texture coordinates scroll, the grid stays), a mipmapped procedural ground texture
 * repeated across it (GL 1.5 §3.8.8) and per-fragment fog (§3.10) in the sky's colour.
 * Keys: f fog mode (LINEAR / EXP / EXP2 / off), + and - fog density or range, m min filter,
 * space pause, Esc/q quit. */
#include "DemoCommon.h"

#include <math.h>
#include <stdio.h>

#define GRID 48
static const float kExtent = 14.0f;  /* the grid spans [-kExtent, kExtent] in x and z */
static const GLenum kFog[] = {GL_LINEAR, GL_EXP, GL_EXP2, 0};
static const char* const kFogName[] = {"LINEAR", "EXP", "EXP2", "off"};
static const GLenum kMin[] = {GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR};
static const char* const kMinName[] = {"LINEAR_MIPMAP_LINEAR", "NEAREST_MIPMAP_NEAREST", "LINEAR"};
static const float kSky[4] = {0.62f, 0.7f, 0.8f, 1.0f};

static int fogMode = 0, minMode = 0;
static float density = 0.08f;
static GLuint tex;

static float height(float x, float z) {
  return 1.1f * sinf(0.35f * x) * cosf(0.3f * z) + 0.5f * sinf(0.8f * x + 0.6f * z) + 0.25f * cosf(1.7f * z - 0.4f * x);
}

/* 64x64 grass and earth: hash noise over two tones, blotches from a coarser hash. */
static void makeTexture(void) {
  static unsigned char img[64][64][3];
  int x, y;
  for (y = 0; y < 64; ++y)
    for (x = 0; x < 64; ++x) {
      const unsigned fine = demoHash((unsigned)x, (unsigned)y, 3u) & 63u;
      const int earth = (demoHash((unsigned)x >> 3, (unsigned)y >> 3, 4u) & 3u) == 0;
      img[y][x][0] = (unsigned char)((earth ? 120 : 60) + fine);
      img[y][x][1] = (unsigned char)((earth ? 95 : 125) + fine);
      img[y][x][2] = (unsigned char)((earth ? 50 : 40) + fine / 2);
    }
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

static void vertex(int i, int j, float scroll) {
  const float step = 2.0f * kExtent / GRID;
  const float x = -kExtent + step * i, z = -kExtent + step * j, wz = z - scroll;
  const float hx = height(x + 0.1f, wz) - height(x - 0.1f, wz), hz = height(x, wz + 0.1f) - height(x, wz - 0.1f);
  const float y = height(x, wz);
  /* Tint by height: valleys greener, crests paler. */
  const float k = 0.5f + 0.25f * y;
  glColor3f(0.75f + 0.25f * k, 0.85f + 0.1f * k, 0.7f + 0.3f * k);
  glNormal3f(-hx, 0.2f, -hz);
  glTexCoord2f(x * 0.25f, wz * 0.25f);
  glVertex3f(x, y, z);
}

static void display(void) {
  const double t = demoTime();
  static const float sun[4] = {-0.4f, 0.8f, 0.3f, 0.0f};
  char l1[64], l2[64];
  const char* help[4];
  const float scroll = (float)(2.5 * t);
  int i, j;
  glClearColor(kSky[0], kSky[1], kSky[2], kSky[3]);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  glRotatef(14.0f, 1.0f, 0.0f, 0.0f);
  glRotatef((float)(10.0 * sin(0.4 * t)), 0.0f, 1.0f, 0.0f);
  glTranslatef(0.0f, -3.2f, -2.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, sun);
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHTING);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_NORMALIZE);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)kMin[minMode]);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  if (kFog[fogMode]) {
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, (GLint)kFog[fogMode]);
    glFogfv(GL_FOG_COLOR, kSky);
    glFogf(GL_FOG_DENSITY, density);
    glFogf(GL_FOG_START, 3.0f);
    glFogf(GL_FOG_END, 4.0f + 2.0f / density);
  }
  for (j = 0; j < GRID; ++j) {
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= GRID; ++i) {
      vertex(i, j + 1, scroll);
      vertex(i, j, scroll);
    }
    glEnd();
  }
  glDisable(GL_FOG);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_COLOR_MATERIAL);
  glDisable(GL_LIGHTING);
  snprintf(l1, sizeof l1, "f fog %s", kFogName[fogMode]);
  snprintf(l2, sizeof l2, "+/- density %.3f", density);
  help[0] = l1, help[1] = l2;
  help[2] = kMinName[minMode];
  help[3] = "m filter  space pause  esc";
  demoHelp(help, 4);
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  demoQuitKey(key);
  if (key == 'f') fogMode = (fogMode + 1) % 4;
  if (key == 'm') minMode = (minMode + 1) % 3;
  if (key == '+' && density < 0.5f) density *= 1.5f;
  if (key == '-' && density > 0.01f) density /= 1.5f;
  if (key == ' ') demoTogglePause();
  glutPostRedisplay();
}

static void idle(void) { glutPostRedisplay(); }

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(256, 256);
  glutCreateWindow("terrain: fog over mipmaps");
  glutDisplayFunc(display);
  glutReshapeFunc(demoReshape);
  glutKeyboardFunc(keyboard);
  glutIdleFunc(idle);
  makeTexture();
  glutMainLoop();
  return 0;
}
