/* demos/CubeEnv.c — cube-map environment mapping (GL 1.5 §3.8.6, §2.11.4): an object moving on a
 * loop through a skybox, its texture coordinates generated with GL_REFLECTION_MAP (or
 * GL_NORMAL_MAP) on S, T and R and rotated back into world space by the texture matrix, so the
 * reflection matches the sky drawn around it. The six 64x64 faces are procedural (each its own
 * colour, a checker and a disc marking its centre) with hand-made box-filtered mipmaps.
 * Keys: o object (sphere / torus / teapot), n REFLECTION_MAP or NORMAL_MAP, s skybox on/off,
 * space pause, Esc/q quit. */
#include "DemoCommon.h"

#include <math.h>
#include <stdio.h>

static int object = 0, normalMap = 0, skybox = 1;
static GLuint tex;

static void makeFace(int face, int size, unsigned char* out) {
  static const unsigned char base[6][3] = {{200, 70, 60},  {60, 160, 80},  {90, 140, 230},
                                           {120, 90, 60},  {220, 190, 70}, {150, 80, 190}};
  int x, y, c;
  for (y = 0; y < size; ++y)
    for (x = 0; x < size; ++x) {
      const int check = ((x >> 3) ^ (y >> 3)) & 1;
      const int dx = 2 * x - size + 1, dy = 2 * y - size + 1;
      const int disc = dx * dx + dy * dy < (size * size) / 9;
      const unsigned n = demoHash((unsigned)x, (unsigned)y, (unsigned)face + 7u) & 15u;
      for (c = 0; c < 3; ++c) {
        int v = base[face][c];
        if (check) v = v * 3 / 5;
        if (disc) v = 255 - v / 3;
        v += (int)n - 8;
        out[(y * size + x) * 3 + c] = (unsigned char)(v < 0 ? 0 : v > 255 ? 255 : v);
      }
    }
}

/* A 2x2 box filter, level by level (the GL leaves the reduction to the application). */
static void halve(const unsigned char* in, int size, unsigned char* out) {
  int x, y, c;
  const int h = size / 2;
  for (y = 0; y < h; ++y)
    for (x = 0; x < h; ++x)
      for (c = 0; c < 3; ++c) {
        const int s = in[((2 * y) * size + 2 * x) * 3 + c] + in[((2 * y) * size + 2 * x + 1) * 3 + c] +
                      in[((2 * y + 1) * size + 2 * x) * 3 + c] + in[((2 * y + 1) * size + 2 * x + 1) * 3 + c];
        out[(y * h + x) * 3 + c] = (unsigned char)((s + 2) / 4);
      }
}

static void makeCubeMap(void) {
  static unsigned char a[64 * 64 * 3], b[64 * 64 * 3];
  int face;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (face = 0; face < 6; ++face) {
    int size = 64, level = 0;
    unsigned char *cur = a, *next = b, *swap;
    makeFace(face, size, cur);
    for (;;) {
      glTexImage2D((GLenum)(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), level, GL_RGB, size, size, 0, GL_RGB,
                   GL_UNSIGNED_BYTE, cur);
      if (size == 1) break;
      halve(cur, size, next);
      swap = cur, cur = next, next = swap;
      size /= 2;
      ++level;
    }
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

/* The sky: a cube around the eye, each corner's texture coordinate its own direction. */
static void drawSkybox(void) {
  static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  /* Seen from inside: every face wound counter-clockwise as the eye sees it. */
  static const int q[6][4] = {{0, 1, 2, 3}, {5, 4, 7, 6}, {4, 0, 3, 7}, {1, 5, 6, 2}, {3, 2, 6, 7}, {4, 5, 1, 0}};
  int f, i;
  glBegin(GL_QUADS);
  for (f = 0; f < 6; ++f)
    for (i = 0; i < 4; ++i) {
      const float* p = v[q[f][i]];
      glTexCoord3fv(p);
      glVertex3f(p[0] * 20.0f, p[1] * 20.0f, p[2] * 20.0f);
    }
  glEnd();
}

static void display(void) {
  const double t = demoTime();
  const float cam = (float)(20.0 * t), tilt = 15.0f;
  static const char* const kObject[] = {"sphere", "torus", "teapot"};
  char l1[64], l2[64];
  const char* help[4];
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

  glLoadIdentity();
  glRotatef(tilt, 1.0f, 0.0f, 0.0f);
  glRotatef(cam, 0.0f, 1.0f, 0.0f);
  if (skybox) {
    glDisable(GL_DEPTH_TEST);
    drawSkybox();
  }

  /* Texture coordinates are generated in eye space; the texture matrix undoes the camera's
   * rotation so they point into the same (world-space) sky. */
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glRotatef(-cam, 0.0f, 1.0f, 0.0f);
  glRotatef(-tilt, 1.0f, 0.0f, 0.0f);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(0.0f, 0.0f, -6.0f);
  glRotatef(tilt, 1.0f, 0.0f, 0.0f);
  glRotatef(cam, 0.0f, 1.0f, 0.0f);
  /* The object's loop: a figure eight around the origin, spinning as it goes. */
  glTranslatef((float)(1.2 * sin(0.9 * t)), (float)(0.5 * sin(1.8 * t)), (float)(0.8 * cos(0.9 * t)));
  glRotatef((float)(70.0 * t), 0.3f, 1.0f, 0.2f);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, normalMap ? GL_NORMAL_MAP : GL_REFLECTION_MAP);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, normalMap ? GL_NORMAL_MAP : GL_REFLECTION_MAP);
  glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, normalMap ? GL_NORMAL_MAP : GL_REFLECTION_MAP);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_T);
  glEnable(GL_TEXTURE_GEN_R);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  if (object == 0) glutSolidSphere(0.9, 40, 24);
  else if (object == 1) glutSolidTorus(0.3, 0.75, 24, 40);
  else glutSolidTeapot(0.75);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_GEN_R);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glDisable(GL_TEXTURE_CUBE_MAP);

  snprintf(l1, sizeof l1, "o object: %s", kObject[object]);
  snprintf(l2, sizeof l2, "n %s", normalMap ? "NORMAL_MAP" : "REFLECTION_MAP");
  help[0] = l1, help[1] = l2;
  help[2] = skybox ? "s skybox on" : "s skybox off";
  help[3] = "space pause  esc quit";
  demoHelp(help, 4);
  glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y) {
  demoQuitKey(key);
  if (key == 'o') object = (object + 1) % 3;
  if (key == 'n') normalMap = !normalMap;
  if (key == 's') skybox = !skybox;
  if (key == ' ') demoTogglePause();
  glutPostRedisplay();
}

static void idle(void) { glutPostRedisplay(); }

int main(int argc, char** argv) {
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(256, 256);
  glutCreateWindow("cubeenv: cube-map reflections");
  glutDisplayFunc(display);
  glutReshapeFunc(demoReshape);
  glutKeyboardFunc(keyboard);
  glutIdleFunc(idle);
  makeCubeMap();
  glutMainLoop();
  return 0;
}
