// conformance/cases/tex_cube_combine.cpp — cube maps combined with the rest of the texture
// pipeline (tag cube-map): a 2D texture on another unit (multitexture, both orders), the texture
// matrix rotating the lookup direction (GL 1.5 §2.10.2: it applies to (s, t, r, q) before the
// lookup), the q coordinate (the lookup divides (s, t, r) by q, SPEC_NOTES 1 — a negative q
// turns the direction round), glTexSubImage2D / glCopyTexImage2D / glCopyTexSubImage2D on face
// targets, and the wrap modes (a cube map has S, T and R wrap state, §3.8.4, but each face is
// sampled clamped within the face: the reference's picture is what we match).
#include "CubeUtil.h"
#include "TexgenUtil.h"

namespace {

void setup(int w, int h) {
  conf::pixelOrtho(w, h);
  cube::replaceEnv();
}

// A tile on face `face` like CubeUtil's faceTile, its corners carrying (s, t, r, q) = d·q with
// q = qs[i] (so the divided direction is the same as the face grid's unless q < 0).
void qTile(int face, float x0, float y0, float size, float spread, const float (&qs)[4]) {
  float c[3], a[3], b[3];
  cube::faceAxes(face, c, a, b);
  const float px = 2 * spread / size;
  const float u0 = -spread + 0.3f * px, u1 = spread + 0.3f * px, v0 = -spread + 0.15f * px, v1 = spread + 0.15f * px;
  const float xs[4] = {x0, x0 + size, x0 + size, x0}, ys[4] = {y0, y0, y0 + size, y0 + size};
  const float us[4] = {u0, u1, u1, u0}, vs[4] = {v0, v0, v1, v1};
  glBegin(GL_QUADS);
  for (int i = 0; i < 4; ++i) {
    float d[3];
    for (int j = 0; j < 3; ++j) d[j] = c[j] + us[i] * a[j] + vs[i] * b[j];
    glTexCoord4f(d[0] * qs[i], d[1] * qs[i], d[2] * qs[i], qs[i]);
    glVertex2f(xs[i], ys[i]);
  }
  glEnd();
}

}  // namespace

// ---- multitexture ----

// The shiny textured ball: a 2D base texture on unit 0 (REPLACE, from per-vertex coordinates)
// and a reflection-mapped cube on unit 1, MODULATE.
CONF_CASE(tex_cube_multitexture_reflection, "cube-map multitexture texgen-reflection", 96, 96) {
  cube::camera();
  conf::texgenTexture2D(GL_REPEAT);  // unit 0
  glActiveTexture(GL_TEXTURE1);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  cube::patternedCube(16, GL_LINEAR, 3);
  cube::genSTR(GL_REFLECTION_MAP);
  glActiveTexture(GL_TEXTURE0);
  glTranslatef(0.15f, 0.07f, -3.5f);
  glRotatef(-30, 1, 0.5f, 0);
  cube::sphere(1.25f, 28, 18, true);
}

// Explicit coordinates on both units over a full-screen quad: left, the cube on unit 0 (sky-box
// directions, LINEAR, REPLACE) and a 2D texture on unit 1 MODULATEd; right, a 2D texture on
// unit 0 MODULATEd with a grey and the cube on unit 1 ADDed. Each unit reads its own
// coordinate set.
CONF_CASE(tex_cube_multitexture_explicit, "cube-map multitexture", 128, 64) {
  conf::pixelOrtho(128, 64);
  float r[9];
  cube::rotation(30, 0.2f, 1, 0.1f, r);
  for (int half = 0; half < 2; ++half) {
    const GLenum cubeUnit = half == 0 ? GL_TEXTURE0 : GL_TEXTURE1, flatUnit = half == 0 ? GL_TEXTURE1 : GL_TEXTURE0;
    glActiveTexture(flatUnit);
    glDisable(GL_TEXTURE_CUBE_MAP);
    conf::texgenTexture2D(GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(cubeUnit);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, half == 0 ? GL_REPLACE : GL_ADD);
    cube::patternedCube(8, GL_LINEAR);
    // Right half: the 2D texture modulated by this grey, the cube added on top.
    glColor4f(0.35f, 0.35f, 0.35f, 1);
    const float x0 = float(half) * 64;
    const float xs[4] = {x0, x0 + 64, x0 + 64, x0}, ys[4] = {0, 0, 64, 64};
    const float ex[4] = {-1.8f, 1.8f, 1.8f, -1.8f}, ey[4] = {-1.7f, -1.7f, 1.9f, 1.9f};
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; ++i) {
      const float e[3] = {ex[i], ey[i], -1};
      float d[3];
      for (int j = 0; j < 3; ++j) d[j] = r[j * 3] * e[0] + r[j * 3 + 1] * e[1] + r[j * 3 + 2] * e[2];
      glMultiTexCoord3fv(cubeUnit, d);
      glMultiTexCoord2f(flatUnit, 0.1f + 0.8f * float(i == 1 || i == 2), 0.05f + 0.9f * float(i >= 2));
      glVertex2f(xs[i], ys[i]);
    }
    glEnd();
  }
}

// ---- texture matrix and q ----

// The sky box with identity directions and the rotation in the texture matrix instead: left,
// a rotation; right, a rotation, a mirror in y and a translation (which moves the lookup
// direction by (0.3, 0, 0.2) q). NEAREST 8x8 faces.
CONF_CASE(tex_cube_texture_matrix, "cube-map texture-matrix", 128, 64) {
  cube::patternedCube(8, GL_NEAREST);
  cube::replaceEnv();
  const float id[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (int half = 0; half < 2; ++half) {
    glViewport(half * 64, 0, 64, 64);
    conf::pixelOrtho(64, 64);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    if (half == 1) {
      glTranslatef(0.3f, 0, 0.2f);
      glScalef(1, -1, 1);
    }
    glRotatef(half == 0 ? 48.0f : -33.0f, 0.4f, 1, 0.25f);
    glMatrixMode(GL_MODELVIEW);
    cube::skyQuad(64, 64, id, 1.9f, 1.9f);
  }
}

// q: the face grid with (s, t, r, q) = q·d: q = 2 and 0.25 (a scale: the same picture as the grid),
// q = −1 and −3 (the direction reversed: the opposite faces), q varying per vertex over
// 0.5 .. 3 (perspective-style interpolation of s, t, r and q) and over −0.5 .. −3. NEAREST.
CONF_CASE(tex_cube_q_coordinate, "cube-map projective", 192, 128) {
  setup(192, 128);
  cube::patternedCube(8, GL_NEAREST);
  const float qs[6][4] = {{2, 2, 2, 2},         {-1, -1, -1, -1},    {0.5f, 2, 1, 3},
                          {0.25f, 0.25f, 0.25f, 0.25f}, {-3, -3, -3, -3}, {-0.5f, -2, -1, -3}};
  for (int f = 0; f < 6; ++f) qTile(f, float(f % 3) * 64, float(f / 3) * 64, 64, 1.3f, qs[f]);
}

// ---- updating faces ----

// Faces changed after their upload: glTexSubImage2D on +Y (a 4x3 block) and −X (3x3 at the
// corner), glCopyTexImage2D of an 8x8 framebuffer block (four scissored clears) into −Z, and
// glCopyTexSubImage2D of its 4x4 centre into +Z at (2, 3); then the face grid, NEAREST.
CONF_CASE(tex_cube_subimage_copy, "cube-map teximage-update", 192, 128) {
  conf::pixelOrtho(192, 128);
  const GLuint t = cube::patternedCube(8, GL_NEAREST);
  // Texel j of the +Y block: yellow darkening to orange; of the −X corner: magenta to white.
  unsigned char sub[4 * 3 * 4], cor[3 * 3 * 4];
  for (int j = 0; j < 12; ++j) {
    unsigned char* p = &sub[j * 4];
    p[0] = (unsigned char)(250 - j * 5), p[1] = (unsigned char)(250 - j * 15), p[2] = (unsigned char)(40 + j * 3), p[3] = 255;
  }
  for (int j = 0; j < 9; ++j) {
    unsigned char* p = &cor[j * 4];
    p[0] = 255, p[1] = (unsigned char)(60 + j * 20), p[2] = (unsigned char)(200 + j * 6), p[3] = 255;
  }
  glTexSubImage2D(cube::faceTarget(2), 0, 2, 1, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, sub);
  glTexSubImage2D(cube::faceTarget(1), 0, 5, 5, 3, 3, GL_RGBA, GL_UNSIGNED_BYTE, cor);
  // The framebuffer block: four 4x4 quadrants of exact colours.
  glEnable(GL_SCISSOR_TEST);
  const float cols[4][3] = {{1, 0, 0}, {0, 1, 0}, {1, 1, 1}, {0.2f, 0.4f, 1}};
  for (int q = 0; q < 4; ++q) {
    glScissor((q & 1) * 4, (q >> 1) * 4, 4, 4);
    glClearColor(cols[q][0], cols[q][1], cols[q][2], 1);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glDisable(GL_SCISSOR_TEST);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t);
  glCopyTexImage2D(cube::faceTarget(5), 0, GL_RGBA, 0, 0, 8, 8, 0);
  glCopyTexSubImage2D(cube::faceTarget(4), 0, 2, 3, 2, 2, 4, 4);
  cube::replaceEnv();
  cube::faceGrid(64, 1.3f);  // covers the whole viewport, the copied block included
}

// ---- wrap modes ----

// Face +Z (4x4 texels, LINEAR) in every tile, its edges and neighbours in view, with the wrap
// modes (S, T and R alike) REPEAT, CLAMP, CLAMP_TO_BORDER (border colour magenta),
// MIRRORED_REPEAT, CLAMP_TO_EDGE, and REPEAT with NEAREST. Where a face would wrap or reach
// its border, the reference's image shows whether it honours the mode or clamps to the edge.
CONF_CASE(tex_cube_wrap_modes, "cube-map tex-wrap tex-filter", 192, 128) {
  setup(192, 128);
  const GLenum modes[6] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE, GL_REPEAT};
  const float border[4] = {1, 0, 1, 1};
  for (int k = 0; k < 6; ++k) {
    cube::patternedCube(4, k == 5 ? GL_NEAREST : GL_LINEAR);
    cube::wraps(modes[k]);
    glTexParameterfv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BORDER_COLOR, border);
    cube::faceTile(4, float(k % 3) * 64, float(k / 3) * 64, 64, 1.25f);
  }
}
