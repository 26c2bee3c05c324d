/* tests/glut/GlutDemo.c — a tiny GLUT program in classic style, in C99, for the GLUT tests.
 * Draws a rotating triangle and a solid cube over a background; a 16 ms timer turns it by 10
 * degrees; key 's' switches the background from blue to red; the right button's menu (value 7)
 * turns the triangle white. Every callback logs one line to stdout with GLUT's clock, so the
 * headless test can check the order and arguments of what the runner delivered.
 * GLUT_DEMO_STATIC=1: no timer (a still picture, for comparing a window with a headless frame).
 * Built with GL_COMPAT_TEST_SCREENSHOT (the window test): 300 ms after the first frame it reads
 * the window back with XGetImage, writes it to GLUT_DEMO_SCREENSHOT (binary PPM), checks that no
 * libGL is mapped into the process, and exits. */
#include <GL/freeglut.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef GL_COMPAT_TEST_SCREENSHOT
#include <dlfcn.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#endif

static int angle = 0;
static int red = 0;
static int white = 0;
static int isStatic = 0;

static void log_event(const char* what) { printf("%d %s\n", glutGet(GLUT_ELAPSED_TIME), what); fflush(stdout); }

static void display(void) {
  log_event("display");
  if (red) glClearColor(0.6f, 0.1f, 0.1f, 1.0f);
  else glClearColor(0.1f, 0.2f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glPushMatrix();
  glRotatef((float)angle, 0.0f, 0.0f, 1.0f);
  glBegin(GL_TRIANGLES);
  if (white) glColor3f(1, 1, 1); else glColor3f(1, 1, 0);
  glVertex2f(-0.8f, -0.6f);
  if (!white) glColor3f(0, 1, 0);
  glVertex2f(0.8f, -0.6f);
  if (!white) glColor3f(1, 0, 1);
  glVertex2f(0.0f, 0.8f);
  glEnd();
  glPopMatrix();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glTranslatef(0.55f, 0.5f, 0.0f);
  glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
  glutSolidCube(0.3);
  glDisable(GL_LIGHTING);
  glDisable(GL_DEPTH_TEST);
  glutSwapBuffers();
}

static void reshape(int w, int h) {
  char line[64];
  snprintf(line, sizeof line, "reshape %d %d", w, h);
  log_event(line);
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);
}

static void timer(int value) {
  char line[64];
  snprintf(line, sizeof line, "timer %d", value);
  log_event(line);
  angle += 10;
  glutPostRedisplay();
  glutTimerFunc(16, timer, value + 1);
}

static void keyboard(unsigned char key, int x, int y) {
  char line[64];
  snprintf(line, sizeof line, "key %d %d %d mods %d", key, x, y, glutGetModifiers());
  log_event(line);
  if (key == 's') red = !red;
  if (key == 27) exit(0);
  glutPostRedisplay();
}

static void special(int key, int x, int y) {
  char line[64];
  snprintf(line, sizeof line, "special %d %d %d", key, x, y);
  log_event(line);
}

static void mouse(int button, int state, int x, int y) {
  char line[64];
  snprintf(line, sizeof line, "mouse %d %d %d %d", button, state, x, y);
  log_event(line);
}

static void menu(int value) {
  char line[64];
  snprintf(line, sizeof line, "menu %d", value);
  log_event(line);
  if (value == 7) white = 1;
  glutPostRedisplay();
}

#ifdef GL_COMPAT_TEST_SCREENSHOT
/* The system's libGL.so / libOpenGL.so export gl* entry points that would collide with ours;
 * neither may be mapped, and glClear must resolve to libgl_compat. (libGLX.so.0 may be there:
 * OpenImageIO's OpenCV needs it; it exports only glX* functions.) */
static int libGLMapped(void) {
  FILE* f = fopen("/proc/self/maps", "r");
  char line[512];
  int found = 0;
  Dl_info info;
  void* clear = dlsym(RTLD_DEFAULT, "glClear");
  if (!f) return 0;
  while (fgets(line, sizeof line, f))
    if (strstr(line, "/libGL.so") || strstr(line, "/libOpenGL.so")) {
      fprintf(stderr, "mapped: %s", line);
      found = 1;
    }
  fclose(f);
  if (!clear || !dladdr(clear, &info) || !info.dli_fname || !strstr(info.dli_fname, "gl_compat")) {
    fprintf(stderr, "glClear does not resolve to libgl_compat (%s)\n", clear && info.dli_fname ? info.dli_fname : "?");
    found = 1;
  }
  return found;
}

static Window findByName(Display* dpy, Window w, const char* name) {
  char* got = NULL;
  Window root, parent, *kids = NULL;
  unsigned n = 0, i;
  Window hit = 0;
  if (XFetchName(dpy, w, &got) && got) {
    int same = strcmp(got, name) == 0;
    XFree(got);
    if (same) return w;
  }
  if (!XQueryTree(dpy, w, &root, &parent, &kids, &n)) return 0;
  for (i = 0; i < n && !hit; ++i) hit = findByName(dpy, kids[i], name);
  if (kids) XFree(kids);
  return hit;
}

static void screenshot(int value) {
  const char* path = getenv("GLUT_DEMO_SCREENSHOT");
  Display* dpy = XOpenDisplay(NULL);
  Window w;
  XImage* img;
  FILE* out;
  int x, y, width = glutGet(GLUT_WINDOW_WIDTH), height = glutGet(GLUT_WINDOW_HEIGHT);
  (void)value;
  if (libGLMapped()) { fprintf(stderr, "FAIL: libGL is mapped into the process\n"); exit(3); }
  if (!dpy || !path) { fprintf(stderr, "FAIL: no display or no GLUT_DEMO_SCREENSHOT\n"); exit(4); }
  w = findByName(dpy, DefaultRootWindow(dpy), "glut demo");
  if (!w) { fprintf(stderr, "FAIL: window 'glut demo' not found\n"); exit(5); }
  img = XGetImage(dpy, w, 0, 0, (unsigned)width, (unsigned)height, AllPlanes, ZPixmap);
  if (!img) { fprintf(stderr, "FAIL: XGetImage\n"); exit(6); }
  out = fopen(path, "wb");
  if (!out) exit(7);
  fprintf(out, "P6\n%d %d\n255\n", width, height);
  for (y = 0; y < height; ++y)
    for (x = 0; x < width; ++x) {
      unsigned long p = XGetPixel(img, x, y);
      unsigned char rgb[3];
      rgb[0] = (unsigned char)((p & img->red_mask) >> 16);
      rgb[1] = (unsigned char)((p & img->green_mask) >> 8);
      rgb[2] = (unsigned char)(p & img->blue_mask);
      fwrite(rgb, 1, 3, out);
    }
  fclose(out);
  XDestroyImage(img);
  XCloseDisplay(dpy);
  log_event("screenshot");
  glutLeaveMainLoop();
}
#endif

int main(int argc, char** argv) {
  int win;
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(64, 48);
  win = glutCreateWindow("glut demo");
  glutDisplayFunc(display);
  glutReshapeFunc(reshape);
  glutKeyboardFunc(keyboard);
  glutSpecialFunc(special);
  glutMouseFunc(mouse);
  glutCreateMenu(menu);
  glutAddMenuEntry("white triangle", 7);
  glutAttachMenu(GLUT_RIGHT_BUTTON);
  isStatic = getenv("GLUT_DEMO_STATIC") != NULL;
  if (!isStatic) glutTimerFunc(16, timer, 1);
#ifdef GL_COMPAT_TEST_SCREENSHOT
  if (!getenv("GL_COMPAT_HEADLESS")) glutTimerFunc(300, screenshot, 0);
#endif
  (void)win;
  glutMainLoop();
  log_event("main loop returned");
  return 0;
}
