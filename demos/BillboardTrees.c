/* demos/BillboardTrees.c — alpha-tested, blended billboard trees (GL 1.5 §4.1.4 alpha test,
 * §4.1.8 blending): 25 camera-facing quads carrying a procedural RGBA tree (opaque inside, soft
 * alpha at the rim, transparent around it) over a mipmapped grass plane, as the camera circles.
 * The alpha test discards the empty texels, so the trees can write depth; blending softens the
 * rims, which needs the trees drawn back to front: they are sorted by distance every frame.
 * Keys: a alpha test on/off, b blending on/off, s sorting on/off, space pause, Esc/q quit. */
#include "DemoCommon.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define NTREES 25
static int alphaTest = 1, blend = 1, sorted = 1;
static GLuint treeTex, grassTex;
static float treeX[NTREES], treeZ[NTREES], treeS[NTREES];

typedef struct {
  int index;
  float dist;
} Order;

static int farFirst(const void* a, const void* b) {
  const Order *x = (const Order*)a, *y = (const Order*)b;
  if (x->dist != y->dist) return x->dist < y->dist ? 1 : -1;
  return x->index - y->index;
}

/* 64x64 RGBA: a trunk and a rounded, layered canopy; alpha 255 inside, a 3-texel ramp at the
 * canopy's rim (what blending smooths) and 0 outside (what the alpha test removes). */
static void makeTreeTexture(void) {
  static unsigned char img[64][64][4];
  int x, y;
  for (y = 0; y < 64; ++y)
    for (x = 0; x < 64; ++x) {
      unsigned char* p = img[y][x];
      const double cx = x + 0.5 - 32.0, cy = y + 0.5;
      /* The canopy: three stacked discs; the signed distance to the nearest rim decides alpha. */
      const double d1 = 22.0 - sqrt(cx * cx + (cy - 30.0) * (cy - 30.0));
      const double d2 = 17.0 - sqrt(cx * cx + (cy - 44.0) * (cy - 44.0));
      const double d3 = 11.0 - sqrt(cx * cx + (cy - 55.0) * (cy - 55.0));
      const double d = d1 > d2 ? (d1 > d3 ? d1 : d3) : (d2 > d3 ? d2 : d3);
      const unsigned n = demoHash((unsigned)x, (unsigned)y, 5u) & 63u;
      if (d > 0.0) {
        const double a = d >= 3.0 ? 1.0 : d / 3.0;
        p[0] = (unsigned char)(20 + n / 2);
        p[1] = (unsigned char)(90 + n + (cy > 40.0 ? 30 : 0));
        p[2] = (unsigned char)(25 + n / 4);
        p[3] = (unsigned char)(a * 255.0 + 0.5);
      } else if (fabs(cx) < 3.5 && cy < 12.0) {
        p[0] = (unsigned char)(90 + n / 4), p[1] = (unsigned char)(60 + n / 4), p[2] = 30, p[3] = 255;
      } else {
        p[0] = 40, p[1] = 80, p[2] = 30, p[3] = 0;  /* the colour filters pull in at the rim */
      }
    }
  glGenTextures(1, &treeTex);
  glBindTexture(GL_TEXTURE_2D, treeTex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

static void makeGrassTexture(void) {
  static unsigned char img[32][32][3];
  int x, y;
  for (y = 0; y < 32; ++y)
    for (x = 0; x < 32; ++x) {
      const unsigned n = demoHash((unsigned)x, (unsigned)y, 6u) & 47u;
      img[y][x][0] = (unsigned char)(50 + n / 2);
      img[y][x][1] = (unsigned char)(110 + n);
      img[y][x][2] = (unsigned char)(40 + n / 3);
    }
  glGenTextures(1, &grassTex);
  glBindTexture(GL_TEXTURE_2D, grassTex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 32, 32, GL_RGB, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

/* A 5x5 grid jittered by the hash: the same forest on every run. */
static void plantTrees(void) {
  int i;
  for (i = 0; i < NTREES; ++i) {
    const unsigned h = demoHash((unsigned)i, 17u, 9u);
    treeX[i] = -6.0f + 3.0f * (float)(i % 5) + (float)(h & 255u) / 255.0f * 1.6f - 0.8f;
    treeZ[i] = -6.0f + 3.0f * (float)(i / 5) + (float)((h >> 8) & 255u) / 255.0f * 1.6f - 0.8f;
    treeS[i] = 1.4f + (float)((h >> 16) & 255u) / 255.0f * 1.0f;
  }
}

static void display(void) {
  const double t = demoTime();
  const double orbit = 0.35 * t + 0.4;
  const float ex = (float)(13.0 * sin(orbit)), ez = (float)(13.0 * cos(orbit));
  /* Billboards turn about the vertical axis to face the camera: their right vector is the
   * camera's horizontal right. */
  const float rx = (float)cos(orbit), rz = (float)-sin(orbit);
  Order order[NTREES];
  char l1[64];
  const char* help[3];
  int i;
  glClearColor(0.55f, 0.7f, 0.9f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glLoadIdentity();
  gluLookAt(ex, 4.0, ez, 0.0, 0.8, 0.0, 0.0, 1.0, 0.0);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

  glBindTexture(GL_TEXTURE_2D, grassTex);
  glBegin(GL_QUADS);
  glTexCoord2f(0.0f, 0.0f), glVertex3f(-18.0f, 0.0f, 18.0f);
  glTexCoord2f(12.0f, 0.0f), glVertex3f(18.0f, 0.0f, 18.0f);
  glTexCoord2f(12.0f, 12.0f), glVertex3f(18.0f, 0.0f, -18.0f);
  glTexCoord2f(0.0f, 12.0f), glVertex3f(-18.0f, 0.0f, -18.0f);
  glEnd();

  for (i = 0; i < NTREES; ++i) {
    const float dx = treeX[i] - ex, dz = treeZ[i] - ez;
    order[i].index = i;
    order[i].dist = dx * dx + dz * dz;
  }
  if (sorted) qsort(order, NTREES, sizeof order[0], farFirst);
  if (alphaTest) {
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.1f);
  }
  if (blend) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  glBindTexture(GL_TEXTURE_2D, treeTex);
  glBegin(GL_QUADS);
  for (i = 0; i < NTREES; ++i) {
    const int k = order[i].index;
    const float s = treeS[k], x = treeX[k], z = treeZ[k];
    glTexCoord2f(0.0f, 0.0f), glVertex3f(x - rx * s * 0.5f, 0.0f, z - rz * s * 0.5f);
    glTexCoord2f(1.0f, 0.0f), glVertex3f(x + rx * s * 0.5f, 0.0f, z + rz * s * 0.5f);
    glTexCoord2f(1.0f, 1.0f), glVertex3f(x + rx * s * 0.5f, s * 1.1f, z + rz * s * 0.5f);
    glTexCoord2f(0.0f, 1.0f), glVertex3f(x - rx * s * 0.5f, s * 1.1f, z - rz * s * 0.5f);
  }
  glEnd();
  glDisable(GL_BLEND);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_TEXTURE_2D);

  snprintf(l1, sizeof l1, "a alpha %s  b blend %s", alphaTest ? "on" : "off", blend ? "on" : "off");
  help[0] = l1;
  help[1] = sorted ? "s sorted back to front" : "s unsorted";
  help[2] = "space pause  esc quit";
  demoHelp(help, 3);
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  demoQuitKey(key);
  if (key == 'a') alphaTest = !alphaTest;
  if (key == 'b') blend = !blend;
  if (key == 's') sorted = !sorted;
  if (key == ' ') demoTogglePause();
  glutPostRedisplay();
}

static void idle(void) { glutPostRedisplay(); }

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(256, 256);
  glutCreateWindow("trees: alpha-tested billboards");
  glutDisplayFunc(display);
  glutReshapeFunc(demoReshape);
  glutKeyboardFunc(keyboard);
  glutIdleFunc(idle);
  makeTreeTexture();
  makeGrassTexture();
  plantTrees();
  glutMainLoop();
  return 0;
}
