// conformance/cases/tex_projective.cpp — texture coordinates on their way to the sampler:
// perspective-correct interpolation of (s, t, r, q), the per-fragment divide by q (projective
// texturing, SPEC_NOTES 1), and the texture matrix stack of GL 1.5 §2.10.2 (glMatrixMode
// (GL_TEXTURE), applied to the full 4-vector, pushed and popped per unit).
//
// Textures are generated here: a 16x16 image whose texels all differ (so a wrong coordinate
// shows as a wrong colour, not as the same checker square), sampled NEAREST unless a case says
// otherwise, so the coordinate path, not filtering, is what is compared.
#include "CaseUtil.h"

namespace {

using conf::pixelOrtho;

constexpr int kTex = 16;

// A texel colour that differs from each neighbour in every channel.
void texelColor(int x, int y, unsigned char* p) {
  p[0] = (unsigned char)(x * 16 + 8);
  p[1] = (unsigned char)(y * 16 + 8);
  p[2] = (unsigned char)(((x ^ y) & 1) ? 230 : 40);
  p[3] = 255;
}

void uploadTexture(GLenum filter, GLenum wrap) {
  static unsigned char img[kTex * kTex * 4];
  for (int y = 0; y < kTex; ++y)
    for (int x = 0; x < kTex; ++x) texelColor(x, y, &img[(y * kTex + x) * 4]);
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, kTex, kTex, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
  glEnable(GL_TEXTURE_2D);
}

// A quad whose corners carry (s*q, t*q, 0, q): after the divide the image is a bilinear-free
// projective map of the texture onto the quad (the corners still land on (s, t)).
void projectiveQuad(const float xy[4][2], const float st[4][2], const float q[4]) {
  glBegin(GL_QUADS);
  for (int i = 0; i < 4; ++i) {
    glTexCoord4f(st[i][0] * q[i], st[i][1] * q[i], 0.0f, q[i]);
    glVertex2f(xy[i][0], xy[i][1]);
  }
  glEnd();
}

void screenQuad(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1) {
  glBegin(GL_QUADS);
  glTexCoord2f(s0, t0); glVertex2f(x0, y0);
  glTexCoord2f(s1, t0); glVertex2f(x1, y0);
  glTexCoord2f(s1, t1); glVertex2f(x1, y1);
  glTexCoord2f(s0, t1); glVertex2f(x0, y1);
  glEnd();
}

}  // namespace

// q grows from 1 on the left to 4 on the right: texels shrink towards the right edge the way a
// slide projector's image does on a slanted wall.
CONF_CASE(projective_q_gradient, "projective", 64, 64) {
  pixelOrtho(64, 64);
  uploadTexture(GL_NEAREST, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  const float xy[4][2] = {{4, 4}, {60, 4}, {60, 60}, {4, 60}};
  const float st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const float q[4] = {1, 4, 4, 1};
  projectiveQuad(xy, st, q);
}

// Different q at all four corners, texture repeated twice, modulated by a smooth colour.
CONF_CASE(projective_q_corners_modulate, "projective tex-env", 64, 64) {
  pixelOrtho(64, 64);
  uploadTexture(GL_NEAREST, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  const float xy[4][2] = {{2, 6}, {62, 2}, {58, 62}, {6, 58}};
  const float st[4][2] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  const float q[4] = {0.5f, 2.0f, 3.0f, 1.25f};
  glBegin(GL_QUADS);
  const float col[4][3] = {{1, 1, 1}, {1, 0.5f, 0.5f}, {0.5f, 1, 0.5f}, {0.5f, 0.5f, 1}};
  for (int i = 0; i < 4; ++i) {
    glColor3fv(col[i]);
    glTexCoord4f(st[i][0] * q[i], st[i][1] * q[i], 0.0f, q[i]);
    glVertex2f(xy[i][0], xy[i][1]);
  }
  glEnd();
}

// Projective coordinates with bilinear filtering: the divided coordinates feed the filter.
CONF_CASE(projective_q_linear, "projective tex-filter", 64, 64) {
  pixelOrtho(64, 64);
  uploadTexture(GL_LINEAR, GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  const float xy[4][2] = {{4, 4}, {60, 4}, {60, 60}, {4, 60}};
  const float st[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const float q[4] = {1, 1, 3, 3};
  projectiveQuad(xy, st, q);
}

// A quad in a perspective frustum, tilted away from the eye: perspective-correct interpolation
// of ordinary (q = 1) coordinates, the texture repeated 4 times.
CONF_CASE(projective_perspective_plane, "projective", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 20);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  uploadTexture(GL_NEAREST, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glTranslatef(0, -0.5f, -3);
  glRotatef(-60, 1, 0, 0);
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0); glVertex3f(-1.5f, -1.5f, 0);
  glTexCoord2f(4, 0); glVertex3f(1.5f, -1.5f, 0);
  glTexCoord2f(4, 4); glVertex3f(1.5f, 1.5f, 0);
  glTexCoord2f(0, 4); glVertex3f(-1.5f, 1.5f, 0);
  glEnd();
}

// Perspective geometry and q != 1 together, with a near-plane cut: the clipper lerps all four
// coordinates in clip space (SPEC_NOTES 5.7) before the per-fragment divide.
CONF_CASE(projective_perspective_clipped, "projective clip", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  uploadTexture(GL_NEAREST, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glBegin(GL_TRIANGLES);
  glTexCoord4f(0, 0, 0, 1); glVertex3f(-2, -1, -0.5f);   // in front of the near plane: clipped
  glTexCoord4f(6, 0, 0, 2); glVertex3f(2, -1, -4);
  glTexCoord4f(1.5f, 3, 0, 1.5f); glVertex3f(0, 2, -3);
  glEnd();
}

// The slide projector without texgen: each vertex's texture coordinate is its object position,
// and the texture matrix is bias * scale * projector frustum * projector view, so (s, t, q)
// come out of the texture matrix and the divide happens per fragment.
CONF_CASE(projective_texture_matrix_projector, "projective texture-matrix", 64, 64) {
  pixelOrtho(64, 64);
  uploadTexture(GL_NEAREST, GL_CLAMP_TO_EDGE);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glTranslatef(0.5f, 0.5f, 0);
  glScalef(0.5f, 0.5f, 1);
  glFrustum(-1, 1, -1, 1, 1, 10);
  gluLookAt(20, 32, 60, 36, 30, 0, 0, 1, 0);
  glMatrixMode(GL_MODELVIEW);
  const float pts[4][2] = {{4, 4}, {60, 4}, {60, 60}, {4, 60}};
  glBegin(GL_QUADS);
  for (const auto& p : pts) {
    glTexCoord4f(p[0], p[1], 0, 1);
    glVertex2f(p[0], p[1]);
  }
  glEnd();
}

// Translate and scale in the texture matrix: s' = 3s + 0.25, t' = 2t - 0.4 with REPEAT.
CONF_CASE(texture_matrix_translate_scale, "texture-matrix tex-wrap", 64, 64) {
  pixelOrtho(64, 64);
  uploadTexture(GL_NEAREST, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.25f, -0.4f, 0);
  glScalef(3, 2, 1);
  glMatrixMode(GL_MODELVIEW);
  screenQuad(4, 4, 60, 60, 0, 0, 1, 1);
}

// A rotation about the texture's centre.
CONF_CASE(texture_matrix_rotate, "texture-matrix", 64, 64) {
  pixelOrtho(64, 64);
  uploadTexture(GL_NEAREST, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.5f, 0.5f, 0);
  glRotatef(30, 0, 0, 1);
  glTranslatef(-0.5f, -0.5f, 0);
  glMatrixMode(GL_MODELVIEW);
  screenQuad(4, 4, 60, 60, 0, 0, 1, 1);
}

// glPushMatrix/glPopMatrix on the texture stack: the left quad is drawn under a pushed scale,
// the right one after the pop, under the matrix that was there before (a translation).
CONF_CASE(texture_matrix_push_pop, "texture-matrix", 64, 64) {
  pixelOrtho(64, 64);
  uploadTexture(GL_NEAREST, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.125f, 0, 0);
  glPushMatrix();
  glScalef(2, 2, 1);
  glMatrixMode(GL_MODELVIEW);
  screenQuad(2, 2, 31, 62, 0, 0, 1, 1);
  glMatrixMode(GL_TEXTURE);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  screenQuad(33, 2, 62, 62, 0, 0, 1, 1);
  GLint depth = 0;
  glGetIntegerv(GL_TEXTURE_STACK_DEPTH, &depth);
  conf::record("texture_stack_depth", depth);
  GLfloat m[16];
  glGetFloatv(GL_TEXTURE_MATRIX, m);
  conf::record("texture_matrix_after_pop_m12", m[12]);
}

// A texture matrix with a non-trivial last row makes q vary even for glTexCoord2f input.
CONF_CASE(texture_matrix_projective_row, "texture-matrix projective", 64, 64) {
  pixelOrtho(64, 64);
  uploadTexture(GL_NEAREST, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glMatrixMode(GL_TEXTURE);
  const GLfloat m[16] = {1, 0, 0, 0.75f,   // column 0: q += 0.75 s
                         0, 1, 0, 0.5f,    // column 1: q += 0.5 t
                         0, 0, 1, 0,
                         0, 0, 0, 1};
  glLoadMatrixf(m);
  glMatrixMode(GL_MODELVIEW);
  screenQuad(4, 4, 60, 60, 0, 0, 2, 2);
}

// As texture_matrix_push_pop, but the translation is current at a draw before the push (a small
// quad at the bottom), which makes the reference apply it again after the pop (see
// expected_failures.txt: texture_matrix_push_pop).
CONF_CASE(texture_matrix_push_pop_drawn, "texture-matrix", 64, 64) {
  pixelOrtho(64, 64);
  uploadTexture(GL_NEAREST, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.125f, 0, 0);
  glMatrixMode(GL_MODELVIEW);
  screenQuad(2, 2, 62, 10, 0, 0, 1, 1);
  glMatrixMode(GL_TEXTURE);
  glPushMatrix();
  glScalef(2, 2, 1);
  glMatrixMode(GL_MODELVIEW);
  screenQuad(2, 12, 31, 62, 0, 0, 1, 1);
  glMatrixMode(GL_TEXTURE);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  screenQuad(33, 12, 62, 62, 0, 0, 1, 1);
}
