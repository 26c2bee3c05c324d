// conformance/cases/dlist_content.cpp — what display lists hold (GL 1.5 §5.4) against the
// reference: texture uploads unpacked with the pixel store state of the compile time, texture
// binds and the texture matrix, gluBuild2DMipmaps recorded, vertex arrays dereferenced at
// compile time (glDrawArrays, glDrawElements, glArrayElement), and lighting state in a list.
#include <cmath>
#include <cstring>

#include "CaseUtil.h"

namespace {

void texQuad(float x0, float y0, float x1, float y1, float s1 = 1, float t1 = 1) {
  glBegin(GL_QUADS);
  glTexCoord2f(0, 0);
  glVertex2f(x0, y0);
  glTexCoord2f(s1, 0);
  glVertex2f(x1, y0);
  glTexCoord2f(s1, t1);
  glVertex2f(x1, y1);
  glTexCoord2f(0, t1);
  glVertex2f(x0, y1);
  glEnd();
}

// An 8x8 RGB image in a buffer with 11-pixel rows, starting at pixel (2, 1).
void fillImage(unsigned char* buf) {
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 11; ++x)
      for (int c = 0; c < 3; ++c) buf[(y * 11 + x) * 3 + c] = conf::hashedTexelByte(x, y, 0, c, 5);
}

}  // namespace

// glTexImage2D in a list under ROW_LENGTH / SKIP_PIXELS / SKIP_ROWS / ALIGNMENT: the image is
// the one of the compile time, whatever the buffer and the pixel store hold at execution.
CONF_CASE(dlist_texture_upload_unpack_state, "lists texture", 64, 64) {
  conf::pixelOrtho(64, 64);
  static unsigned char buf[11 * 9 * 3];
  fillImage(buf);
  GLuint tex;
  glGenTextures(1, &tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 11);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glNewList(1, GL_COMPILE);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, buf);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEndList();
  std::memset(buf, 0, sizeof buf);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glCallList(1);
  glEnable(GL_TEXTURE_2D);
  texQuad(0, 0, 64, 64);
  GLint align = 0;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &align);
  conf::record("unpack_alignment_after", align);
}

// A list with glTexSubImage2D (swapped 16-bit data) and one binding between two textures with a
// texture-matrix rotation.
CONF_CASE(dlist_texture_bind_subimage_matrix, "lists texture", 64, 64) {
  conf::pixelOrtho(64, 64);
  GLuint tex[2];
  glGenTextures(2, tex);
  unsigned char img[4 * 4 * 4];
  for (int i = 0; i < 16; ++i)
    for (int c = 0; c < 4; ++c) img[i * 4 + c] = conf::hashedTexelByte(i % 4, i / 4, 0, c, 9);
  for (int k = 0; k < 2; ++k) {
    glBindTexture(GL_TEXTURE_2D, tex[k]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  // 2x2 texels of 5_6_5 as bytes swapped (SWAP_BYTES at compile time).
  GLushort sub[4] = {0xF800, 0x07E0, 0x001F, 0xFFFF};
  for (GLushort& s : sub) s = GLushort((s >> 8) | (s << 8));
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  glNewList(1, GL_COMPILE);
  glBindTexture(GL_TEXTURE_2D, tex[1]);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 2, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, sub);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glTranslatef(0.5f, 0.5f, 0);
  glRotatef(90, 0, 0, 1);
  glTranslatef(-0.5f, -0.5f, 0);
  glMatrixMode(GL_MODELVIEW);
  glEndList();
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, tex[0]);
  texQuad(0, 0, 32, 64);
  glCallList(1);
  texQuad(32, 0, 64, 64);
}

// gluBuild2DMipmaps inside a list: its uploads are recorded; a minified, mipmapped quad.
CONF_CASE(dlist_glu_build_mipmaps, "lists texture", 64, 64) {
  conf::pixelOrtho(64, 64);
  static unsigned char img[32 * 32 * 3];
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      for (int c = 0; c < 3; ++c) img[(y * 32 + x) * 3 + c] = conf::hashedTexelByte(x / 4, y / 4, 0, c, 3);
  GLuint tex;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glNewList(1, GL_COMPILE);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 32, 32, GL_RGB, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEndList();
  std::memset(img, 0, sizeof img);
  glCallList(1);
  glEnable(GL_TEXTURE_2D);
  texQuad(2, 2, 18, 18);  // level 1
  texQuad(24, 4, 32, 12);  // level 2
  texQuad(36, 36, 62, 62, 2, 2);
}

// Vertex arrays in a list: glDrawArrays (strip), glDrawElements (triangles) and glArrayElement
// inside glBegin/glEnd; the arrays are overwritten and disabled before the list runs.
CONF_CASE(dlist_vertex_arrays, "lists arrays", 64, 64) {
  conf::pixelOrtho(64, 64);
  GLfloat v[12][2];
  GLubyte c[12][4];
  for (int i = 0; i < 12; ++i) {
    v[i][0] = 4.0f + float(i / 2) * 11.0f;
    v[i][1] = (i % 2) ? 28.0f : 4.0f + float(i % 3);
    c[i][0] = GLubyte(i * 20);
    c[i][1] = GLubyte(255 - i * 20);
    c[i][2] = GLubyte((i * 67) & 255);
    c[i][3] = 255;
  }
  const GLubyte idx[] = {0, 3, 5, 5, 7, 10};
  glVertexPointer(2, GL_FLOAT, 0, v);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glNewList(1, GL_COMPILE);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 12);
  glTranslatef(0, 32, 0);
  glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx);
  glTranslatef(0, 0, 0);
  glBegin(GL_TRIANGLES);
  glArrayElement(1);
  glArrayElement(8);
  glArrayElement(11);
  glEnd();
  glEndList();
  std::memset(v, 0, sizeof v);
  std::memset(c, 0, sizeof c);
  glDisableClientState(GL_COLOR_ARRAY);
  glCallList(1);
}

// Indexed quads from an array in a list (the reference splits indexed quads along v1-v3 when
// drawn directly; in a list its own rule applies), partly off-screen so clipping is involved.
CONF_CASE(dlist_array_quads_clipped, "lists arrays", 64, 64) {
  conf::pixelOrtho(64, 64);
  const GLfloat v[] = {-10, 4, 30, 2, 34, 30, 2, 26, 36, 36, 70, 34, 62, 62, 40, 58};
  const GLfloat c[] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 0, 0, 1, 1, 1, 0, 1, 1, 1, 1, 0.5f, 0.5f, 0};
  const GLushort idx[] = {0, 1, 2, 3, 4, 5, 6, 7};
  glVertexPointer(2, GL_FLOAT, 0, v);
  glColorPointer(3, GL_FLOAT, 0, c);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glNewList(1, GL_COMPILE);
  glDrawElements(GL_QUADS, 8, GL_UNSIGNED_SHORT, idx);
  glEndList();
  glCallList(1);
}

// Lighting set up and used inside a list: light and material vectors (copied at compile time),
// normals, and a lit fan; the vectors are changed afterwards.
CONF_CASE(dlist_lighting, "lists lighting", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 30);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  GLfloat pos[4] = {1, 1, 2, 0}, dif[4] = {1, 0.8f, 0.5f, 1}, spec[4] = {1, 1, 1, 1};
  GLfloat mat[4] = {0.7f, 0.7f, 1, 1};
  glNewList(1, GL_COMPILE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, dif);
  glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
  glMaterialfv(GL_FRONT, GL_DIFFUSE, mat);
  glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT, GL_SHININESS, 20);
  glTranslatef(0, 0, -3);
  // A dome of normals over a fan: the normal tilts with the vertex.
  glBegin(GL_TRIANGLE_FAN);
  glNormal3f(0, 0, 1);
  glVertex3f(0, 0, 0.3f);
  for (int i = 0; i <= 24; ++i) {
    const float a = float(i) * 6.2831853f / 24.0f;
    const float x = std::cos(a), y = std::sin(a);
    glNormal3f(0.8f * x, 0.8f * y, 0.6f);
    glVertex3f(1.2f * x, 1.2f * y, 0);
  }
  glEnd();
  glEndList();
  pos[0] = -5;
  dif[1] = 0;
  mat[0] = 0;
  glCallList(1);
}
