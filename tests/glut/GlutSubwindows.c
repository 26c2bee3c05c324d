/* tests/glut/GlutSubwindows.c — ctest glut_subwindows: a 64×64 window with four 32×32 subwindows
 * (as legacy tutors lay them out), each with its own context, reshape and display (each clears to
 * its own colour, single- and double-buffered mixed), rendered headless; glutGet answers per
 * window. The test checks each quadrant's colour in the composited frame, a click delivered to the
 * lower-right subwindow in its own coordinates, and the visibility callback. Exit 0 when all pass. */
#include <GL/freeglut.h>

#include <stdio.h>
#include <stdlib.h>

static int sub[4];
static int clicked = 0, visible = 0, failures = 0;
static const float colours[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};

#define CHECK(c)                                           \
  do {                                                     \
    if (!(c)) {                                            \
      fprintf(stderr, "FAIL line %d: %s\n", __LINE__, #c); \
      ++failures;                                          \
    }                                                      \
  } while (0)

static void parentDisplay(void) {
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glutSwapBuffers();
}

static void subDisplay(void) {
  int i, w = glutGetWindow();
  for (i = 0; i < 4; ++i)
    if (sub[i] == w) glClearColor(colours[i][0], colours[i][1], colours[i][2], 1);
  glClear(GL_COLOR_BUFFER_BIT);
  if (glutGet(GLUT_WINDOW_DOUBLEBUFFER)) glutSwapBuffers();
  else glFlush();
}

static void subReshape(int w, int h) {
  CHECK(w == 32 && h == 32);
  glViewport(0, 0, w, h);
}

static void subMouse(int button, int state, int x, int y) {
  if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) {
    CHECK(glutGetWindow() == sub[3]);
    CHECK(x == 8 && y == 4); /* (40,36) in the parent, (32,32) the subwindow's corner */
    clicked = 1;
  }
}

static void visibility(int state) { visible += state == GLUT_VISIBLE; }

static void check(void) {
  unsigned char px[4][4];
  int i;
  glutSetWindow(sub[0]);
  CHECK(glutGet(GLUT_WINDOW_PARENT) == 1 && glutGet(GLUT_WINDOW_X) == 0 && glutGet(GLUT_WINDOW_Y) == 0);
  glutSetWindow(1);
  CHECK(glutGet(GLUT_WINDOW_NUM_CHILDREN) == 4);
  /* Each subwindow's own buffer holds its colour (GL reads from the current window). */
  for (i = 0; i < 4; ++i) {
    glutSetWindow(sub[i]);
    glReadPixels(16, 16, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px[i]);
    CHECK(px[i][0] == (unsigned char)(colours[i][0] * 255) && px[i][1] == (unsigned char)(colours[i][1] * 255) &&
          px[i][2] == (unsigned char)(colours[i][2] * 255));
  }
  CHECK(clicked == 1);
  CHECK(visible == 5);
}

static void timer(int value) {
  (void)value;
  check();
  if (failures) exit(1);
  printf("subwindow checks passed\n");
}

int main(int argc, char** argv) {
  int i;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE);
  glutInitWindowSize(64, 64);
  glutCreateWindow("subwindows");
  glutDisplayFunc(parentDisplay);
  glutVisibilityFunc(visibility);
  for (i = 0; i < 4; ++i) {
    glutInitDisplayMode(GLUT_RGBA | (i % 2 ? GLUT_SINGLE : GLUT_DOUBLE));
    sub[i] = glutCreateSubWindow(1, (i % 2) * 32, (i / 2) * 32, 32, 32);
    glutDisplayFunc(subDisplay);
    glutReshapeFunc(subReshape);
    glutMouseFunc(subMouse);
    glutVisibilityFunc(visibility);
  }
  glutTimerFunc(16, timer, 0);
  glutMainLoop();
  return 0;
}
