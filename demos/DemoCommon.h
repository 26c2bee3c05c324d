/* demos/DemoCommon.h — what the six texture demos share: the help line (GLUT bitmap text drawn
 * over the scene in window coordinates), the animation clock and a deterministic integer hash for
 * the procedural textures. Header-only (static functions), plain C99, so each demo stays one
 * classic GLUT program that builds against gl_compat::glut and against the reference GLUT
 * (OSMesa + libGLU) alike.
 *
 * Animation reads glutGet(GLUT_ELAPSED_TIME) only: headless, that clock advances a fixed step per
 * frame (GL_COMPAT_CLOCK_MS), so every frame is the same on every run and on both builds. */
#ifndef DEMOS_DEMO_COMMON_H
#define DEMOS_DEMO_COMMON_H

#include <GL/freeglut.h>

#include <stdlib.h>

/* Seconds since glutInit (the virtual clock when headless). */
static inline double demoSeconds(void) { return glutGet(GLUT_ELAPSED_TIME) / 1000.0; }

/* The animation clock, frozen while paused (the space key in every demo). */
static int demoPaused = 0;
static double demoPausedAt = 0.0, demoPauseOffset = 0.0;
static inline double demoTime(void) { return (demoPaused ? demoPausedAt : demoSeconds()) - demoPauseOffset; }
static inline void demoTogglePause(void) {
  if (demoPaused) demoPauseOffset += demoSeconds() - demoPausedAt;
  else demoPausedAt = demoSeconds();
  demoPaused = !demoPaused;
}

/* A small integer hash (deterministic on every platform): texture noise without rand(). */
static inline unsigned demoHash(unsigned x, unsigned y, unsigned seed) {
  unsigned h = x * 374761393u + y * 668265263u + seed * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return h ^ (h >> 16);
}

/* Draws lines of help text from the top-left corner with GLUT_BITMAP_8_BY_13 (glBitmap: no lines
 * or points needed), white over a one-pixel dark shadow so it reads over any scene. Saves and
 * restores everything it changes. */
static inline void demoHelp(const char* const* lines, int count) {
  const int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
  int i, pass;
  glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT | GL_TRANSFORM_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_TEXTURE_CUBE_MAP);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_GEN_T);
  glDisable(GL_TEXTURE_GEN_R);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_FOG);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadIdentity();
  glOrtho(0, w, 0, h, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadIdentity();
  for (pass = 0; pass < 2; ++pass) {
    if (pass == 0) glColor3f(0.0f, 0.0f, 0.0f);
    else glColor3f(1.0f, 1.0f, 0.85f);
    for (i = 0; i < count; ++i) {
      /* Whole-pixel raster positions: the glyphs land on the same pixels on every implementation. */
      glRasterPos2i(4 + (pass == 0), h - 13 * (i + 1) - (pass == 0));
      glutBitmapString(GLUT_BITMAP_8_BY_13, (const unsigned char*)lines[i]);
    }
  }
  glPopMatrix();
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glPopAttrib();
}

/* The usual perspective reshape: 45 degrees, near 0.5, far 60. */
static inline void demoReshape(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(45.0, h > 0 ? (double)w / h : 1.0, 0.5, 60.0);
  glMatrixMode(GL_MODELVIEW);
}

/* Esc and q quit, in every demo. */
static inline int demoQuitKey(unsigned char key) {
  if (key == 27 || key == 'q') exit(0);
  return 0;
}

#endif
