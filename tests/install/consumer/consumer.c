/* tests/install/consumer/consumer.c — an installed-package consumer, as a legacy OSMesa program
 * would be written: plain C, <GL/gl.h> + <GL/glu.h> + <GL/osmesa.h>. It proves that the headers
 * found are gl_compat's (not Debian's /usr/include/GL), that it links and runs against gl_compat,
 * and that a triangle drawn through gluPerspective/gluLookAt lands where it should.
 * Exit status 0 on success; each failure prints one line. Built by tests/install/run_install_test.cmake
 * through CMake (find_package), pkg-config, and statically. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <GL/osmesa.h>
#include <gl_compat.h> /* exists only in gl_compat's include directory */

#include <stdio.h>
#include <string.h>

#ifndef GL_COMPAT_H
#error "<gl_compat.h> is not gl_compat's"
#endif
/* Mesa's gl.h (the Debian one) defines these; ours does not, and defines __GL_H__ instead. */
#if defined(GL_MESA_packed_depth_stencil) || defined(GL_OES_EGL_image) || !defined(__GL_H__)
#error "<GL/gl.h> resolved to Debian's /usr/include/GL/gl.h, not gl_compat's"
#endif

enum { W = 64, H = 64 };
static unsigned char pixels[W * H * 4];

static int failures = 0;
#define EXPECT(cond, ...)                  \
  do {                                     \
    if (!(cond)) {                         \
      fprintf(stderr, "consumer: ");       \
      fprintf(stderr, __VA_ARGS__);        \
      fprintf(stderr, "\n");               \
      ++failures;                          \
    }                                      \
  } while (0)

int main(void) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, W, H)) {
    fprintf(stderr, "consumer: could not create or bind an OSMesa context\n");
    return 1;
  }
  const char* vendor = (const char*)glGetString(GL_VENDOR);
  EXPECT(vendor && strcmp(vendor, "gl_compat") == 0, "GL_VENDOR is '%s', want 'gl_compat'",
         vendor ? vendor : "(null)");

  gl_compatResetStats();
  glViewport(0, 0, W, H);
  glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, (double)W / H, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  gluLookAt(0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
  glColor3f(1.0f, 0.0f, 0.0f);
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.8f, -0.6f, 0.0f);
  glVertex3f(0.8f, -0.6f, 0.0f);
  glVertex3f(0.0f, 0.8f, 0.0f);
  glEnd();
  glFinish();
  EXPECT(glGetError() == GL_NO_ERROR, "a GL error was recorded");

  unsigned char centre[4] = {0, 0, 0, 0}, corner[4] = {0, 0, 0, 0};
  glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, centre);
  glReadPixels(1, H - 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, corner);
  EXPECT(centre[0] == 255 && centre[1] == 0 && centre[2] == 0 && centre[3] == 255,
         "centre pixel is %d,%d,%d,%d, want the red triangle 255,0,0,255", centre[0], centre[1],
         centre[2], centre[3]);
  EXPECT(corner[0] == 0 && corner[1] == 0 && corner[2] == 255,
         "corner pixel is %d,%d,%d, want the clear colour 0,0,255", corner[0], corner[1], corner[2]);
  /* OSMesa renders into the caller's buffer (rows bottom-up by default). */
  const unsigned char* p = pixels + ((H / 2) * W + W / 2) * 4;
  EXPECT(memcmp(p, centre, 4) == 0, "the caller's buffer disagrees with glReadPixels");

  GLCompatStats stats;
  memset(&stats, 0, sizeof stats);
  gl_compatGetStats(&stats);
  EXPECT(stats.trianglesRasterized >= 1, "gl_compat's stats saw %llu triangles rasterized",
         stats.trianglesRasterized);

  OSMesaDestroyContext(ctx);
  if (failures) return 1;
  printf("consumer: ok (%s, centre %d,%d,%d)\n", vendor, centre[0], centre[1], centre[2]);
  return 0;
}
