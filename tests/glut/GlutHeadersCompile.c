/* tests/glut/GlutHeadersCompile.c — <GL/glew.h>, <GL/glut.h> and <GL/freeglut.h> compile as C99
 * and (copied to a .cpp) as C++20, in the order legacy programs include them, and work: run with
 * GL_COMPAT_HEADLESS=1, it opens a headless window, calls glewInit and checks that the GLEW
 * flags agree with glGetString and glutExtensionSupported, and checks some font metrics (the X11
 * fonts' advance widths). Exit status 0 when every check passes. */
#include <GL/glew.h>
#include <GL/glut.h>
#include <GL/freeglut.h>

#include <stdio.h>
#include <string.h>

#if !defined(CALLBACK) || !defined(APIENTRY) || !defined(FREEGLUT) || GLUT_API_VERSION < 4
#error "GLUT macros missing"
#endif

static void CALLBACK display(void) {}
static void APIENTRY keyboard(unsigned char key, int x, int y) { (void)key, (void)x, (void)y; }

static int failures = 0;
#define CHECK(c)                                            \
  do {                                                      \
    if (!(c)) {                                             \
      fprintf(stderr, "FAIL line %d: %s\n", __LINE__, #c);  \
      ++failures;                                           \
    }                                                       \
  } while (0)

int main(int argc, char** argv) {
  /* Entry points are real functions. */
  void (*mainLoopEvent)(void) = glutMainLoopEvent;
  void (*leave)(void) = glutLeaveMainLoop;
  void (*wheel)(void (*)(int, int, int, int)) = glutMouseWheelFunc;
  GLenum (*init)(void) = glewInit;
  CHECK(mainLoopEvent && leave && wheel && init);
  CHECK(GLUT_KEY_UP == 0x0065 && GLUT_ELAPSED_TIME == 0x02BC && GLUT_WINDOW_WIDTH == 0x0066);
  CHECK(GLUT_DOUBLE == 2 && GLUT_DEPTH == 16 && GLUT_ACTION_ON_WINDOW_CLOSE == 0x01F9);

  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
  glutInitWindowSize(32, 16);
  CHECK(glutCreateWindow("headers") == 1);
  glutDisplayFunc(display);
  glutKeyboardFunc(keyboard);
  CHECK(glutGet(GLUT_WINDOW_WIDTH) == 32 && glutGet(GLUT_WINDOW_HEIGHT) == 16);
  CHECK(glutGet(GLUT_WINDOW_DOUBLEBUFFER) == 1);
  CHECK(glutGet(GLUT_WINDOW_DEPTH_SIZE) >= 16);
  CHECK(glutGet(GLUT_ELAPSED_TIME) == 0);

  CHECK(glewInit() == GLEW_OK);
  CHECK(GLEW_VERSION_1_1 && GLEW_VERSION_1_3 && GLEW_VERSION_1_5 && !GLEW_VERSION_2_0);
  CHECK(glewIsSupported("GL_VERSION_1_4 GL_VERSION_1_5"));
  CHECK(!glewIsSupported("GL_VERSION_2_0"));
  CHECK(!glewIsSupported("GL_NV_no_such_extension"));
  {
    const char* ext = (const char*)glGetString(GL_EXTENSIONS);
    CHECK(ext != NULL);
    CHECK(!!GLEW_ARB_multitexture == (strstr(ext, "GL_ARB_multitexture") != NULL));
    CHECK(!!GLEW_ARB_transpose_matrix == glutExtensionSupported("GL_ARB_transpose_matrix"));
    CHECK(!!GLEW_EXT_texture3D == glutExtensionSupported("GL_EXT_texture3D"));
    CHECK(glutExtensionSupported("GL_ARB") == 0); /* a prefix is not an extension */
  }

  /* Fonts: the X11 fonts' metrics. */
  CHECK(glutBitmapWidth(GLUT_BITMAP_8_BY_13, 'A') == 8);
  CHECK(glutBitmapWidth(GLUT_BITMAP_9_BY_15, 'W') == 9);
  CHECK(glutBitmapLength(GLUT_BITMAP_8_BY_13, (const unsigned char*)"hello") == 40);
  CHECK(glutBitmapLength(GLUT_BITMAP_8_BY_13, (const unsigned char*)"ab\nlonger") == 48);
  CHECK(glutBitmapWidth(GLUT_BITMAP_HELVETICA_12, 'A') == 8 || glutBitmapWidth(GLUT_BITMAP_HELVETICA_12, 'A') == 9);
  CHECK(glutBitmapWidth(GLUT_BITMAP_TIMES_ROMAN_24, 'M') > glutBitmapWidth(GLUT_BITMAP_TIMES_ROMAN_10, 'M'));
  CHECK(glutBitmapHeight(GLUT_BITMAP_8_BY_13) == 14 && glutBitmapHeight(GLUT_BITMAP_HELVETICA_18) == 23);
  CHECK(glutBitmapWidth((void*)0, 'A') == 0);
  CHECK(glutStrokeHeight(GLUT_STROKE_ROMAN) > 152.0f && glutStrokeHeight(GLUT_STROKE_ROMAN) < 153.0f);
  /* Stroke fonts: Mono Roman's fixed 104.76 cell; Roman's proportional advances. */
  CHECK(glutStrokeWidthf(GLUT_STROKE_MONO_ROMAN, 'i') > 104.7f && glutStrokeWidthf(GLUT_STROKE_MONO_ROMAN, 'i') < 104.8f);
  CHECK(glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, 'W') == 105);
  CHECK(glutStrokeWidth(GLUT_STROKE_ROMAN, 'W') > glutStrokeWidth(GLUT_STROKE_ROMAN, 'i'));
  CHECK(glutStrokeLength(GLUT_STROKE_ROMAN, (const unsigned char*)"iW") ==
        (int)(glutStrokeWidthf(GLUT_STROKE_ROMAN, 'i') + glutStrokeWidthf(GLUT_STROKE_ROMAN, 'W') + 0.5f));

  glutDestroyWindow(1);
  CHECK(glutGetWindow() == 0);
  if (failures) fprintf(stderr, "%d check(s) failed\n", failures);
  return failures ? 1 : 0;
}
