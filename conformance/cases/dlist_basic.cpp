// conformance/cases/dlist_basic.cpp — display lists (GL 1.5 §5.4) against the reference: nested
// lists, GL_COMPILE_AND_EXECUTE, lists that change state, matrix operations, glCallLists of
// "text" (one list per character drawing quads, glListBase), merged quads across glBegin/glEnd
// pairs in a list, and the name/error probes. Texture, array and lighting lists:
// dlist_content.cpp.
#include "CaseUtil.h"

namespace {

void quad(float x0, float y0, float x1, float y1) {
  glBegin(GL_QUADS);
  glVertex2f(x0, y0);
  glVertex2f(x1, y0);
  glVertex2f(x1, y1);
  glVertex2f(x0, y1);
  glEnd();
}

// A 5x7 pixel font for a few letters: each row a 5-bit mask, top row first.
const unsigned char kGlyphs[][7] = {
    {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11},  // A
    {0x1E, 0x11, 0x1E, 0x11, 0x11, 0x11, 0x1E},  // B
    {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E},  // C
    {0x1F, 0x10, 0x1E, 0x10, 0x10, 0x10, 0x1F},  // E
    {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11},  // H
    {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F},  // L
    {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E},  // O
};
const char kGlyphChars[] = "ABCEHLO";

}  // namespace

// Three levels: a tile list, a row calling it four times, a grid calling the row three times,
// each level changing colour and translating.
CONF_CASE(dlist_nested_three_levels, "lists", 64, 64) {
  conf::pixelOrtho(64, 64);
  const GLuint b = glGenLists(3);
  glNewList(b, GL_COMPILE);
  quad(1, 1, 13, 17);
  glTranslatef(15, 0, 0);
  glEndList();
  glNewList(b + 1, GL_COMPILE);
  glPushMatrix();
  for (int i = 0; i < 4; ++i) {
    glColor3f(0.2f + 0.2f * float(i), 0.5f, 1.0f - 0.25f * float(i));
    glCallList(b);
  }
  glPopMatrix();
  glTranslatef(0, 20, 0);
  glEndList();
  glNewList(b + 2, GL_COMPILE);
  glCallList(b + 1);
  glCallList(b + 1);
  glCallList(b + 1);
  glEndList();
  glTranslatef(0.5f, 1.25f, 0);
  glCallList(b + 2);
}

// COMPILE_AND_EXECUTE draws while compiling; the list is then called again, moved.
CONF_CASE(dlist_compile_and_execute, "lists", 64, 64) {
  conf::pixelOrtho(64, 64);
  glNewList(1, GL_COMPILE_AND_EXECUTE);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(2, 2);
  glColor3f(0, 1, 0);
  glVertex2f(30, 4);
  glColor3f(0, 0, 1);
  glVertex2f(12, 29);
  glEnd();
  glEndList();
  glTranslatef(31, 33, 0);
  glCallList(1);
  // A GL_COMPILE list is not drawn until called.
  glNewList(2, GL_COMPILE);
  glColor3f(1, 1, 1);
  quad(40, 2, 60, 20);
  glEndList();
  conf::record("list1", glIsList(1));
  conf::record("list2", glIsList(2));
  conf::record("error", glGetError());
}

// A list that changes state (depth test and function, shade model, polygon mode, cull face)
// for what follows it, outside the list.
CONF_CASE(dlist_state_changes, "lists", 64, 64) {
  conf::pixelOrtho(64, 64);
  glNewList(1, GL_COMPILE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glShadeModel(GL_FLAT);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glEndList();
  glCallList(1);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex3f(4, 4, 0.5f);
  glColor3f(0, 1, 0);
  glVertex3f(60, 8, 0.5f);
  glColor3f(0, 0, 1);
  glVertex3f(30, 60, -0.5f);
  // Back-facing: culled.
  glColor3f(1, 1, 1);
  glVertex3f(0, 0, 0.9f);
  glVertex3f(0, 64, 0.9f);
  glVertex3f(64, 0, 0.9f);
  glEnd();
  glBegin(GL_TRIANGLES);
  glColor3f(1, 1, 0);
  glVertex3f(10, 30, 0);
  glColor3f(0, 1, 1);
  glVertex3f(54, 30, 0);
  glColor3f(1, 0, 1);
  glVertex3f(32, 50, 0);
  glEnd();
}

// glPushMatrix / glRotatef / glScalef / glMultMatrixf / glPopMatrix inside a list, called at
// several places.
CONF_CASE(dlist_matrix_ops, "lists", 64, 64) {
  conf::pixelOrtho(64, 64);
  const GLfloat shear[16] = {1, 0, 0, 0, 0.3f, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  glNewList(1, GL_COMPILE);
  glPushMatrix();
  glRotatef(30, 0, 0, 1);
  glMultMatrixf(shear);
  glScalef(1.5f, 0.75f, 1);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 0.5f, 0);
  glVertex2f(0, 0);
  glColor3f(0, 0.5f, 1);
  glVertex2f(9, 0);
  glVertex2f(0, 9);
  glColor3f(0.3f, 1, 0.3f);
  glVertex2f(-9, 0);
  glVertex2f(0, -9);
  glVertex2f(9, 0);
  glEnd();
  glPopMatrix();
  glTranslatef(20, 0, 0);
  glEndList();
  glTranslatef(12, 14, 0);
  glCallList(1);
  glCallList(1);
  glLoadIdentity();
  glTranslatef(13.5f, 45.25f, 0);
  glCallList(1);
  glRotatef(-20, 0, 0, 1);
  glCallList(1);
}

// "Text": a list per character that draws its glyph as quads and advances, called with
// glCallLists on a string with glListBase; one line through GL_UNSIGNED_BYTE, one through
// GL_SHORT offsets relative to a shifted base.
CONF_CASE(dlist_calllists_text, "lists", 96, 40) {
  conf::pixelOrtho(96, 40);
  const GLuint base = glGenLists(128);
  for (int g = 0; kGlyphChars[g]; ++g) {
    glNewList(base + GLuint(kGlyphChars[g]), GL_COMPILE);
    glBegin(GL_QUADS);
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col)
        if (kGlyphs[g][row] & (0x10 >> col)) {
          const float x = float(col) * 2, y = float(6 - row) * 2;
          glVertex2f(x, y);
          glVertex2f(x + 2, y);
          glVertex2f(x + 2, y + 2);
          glVertex2f(x, y + 2);
        }
    glEnd();
    glTranslatef(12, 0, 0);
    glEndList();
  }
  glNewList(base + ' ', GL_COMPILE);
  glTranslatef(12, 0, 0);
  glEndList();
  glListBase(base);
  glColor3f(1, 1, 0.5f);
  glPushMatrix();
  glTranslatef(2, 22, 0);
  const char* hello = "HELLO ABC";
  glCallLists(9, GL_UNSIGNED_BYTE, hello);
  glPopMatrix();
  glColor3f(0.4f, 0.8f, 1);
  glTranslatef(2.5f, 3.5f, 0);
  glListBase(base + 'A');
  const GLshort offs[] = {'C' - 'A', 'O' - 'A', 'L' - 'A', 'E' - 'A', ' ' - 'A', 'B' - 'A'};
  glCallLists(6, GL_SHORT, offs);
  conf::record("error", glGetError());
}

// Many small quads in separate glBegin/glEnd pairs inside one list, some crossing the window
// edge (the quads' split follows the reference's merging of consecutive quads).
CONF_CASE(dlist_quads_merged_clipped, "lists", 64, 64) {
  conf::pixelOrtho(64, 64);
  glNewList(1, GL_COMPILE);
  for (int i = 0; i < 6; ++i) {
    glBegin(GL_QUADS);
    glColor3f(float(i) / 5.0f, 0.3f, 1.0f - float(i) / 5.0f);
    glVertex2f(-6.0f + float(i) * 12, 4.0f + float(i));
    glColor3f(1, 1, 0);
    glVertex2f(8.0f + float(i) * 12, 2.0f + float(i) * 3);
    glColor3f(0, 1, 0.5f);
    glVertex2f(10.0f + float(i) * 12, 40.0f + float(i) * 5);
    glColor3f(1, 0, 1);
    glVertex2f(-4.0f + float(i) * 12, 30.0f - float(i));
    glEnd();
  }
  glEndList();
  glCallList(1);
}

// Names and errors, recorded and compared with the reference's: generated names, the errors of
// glNewList/glEndList/glCallLists, a list calling itself, errors raised at execution.
CONF_CASE(dlist_names_and_errors, "lists", 8, 8) {
  conf::pixelOrtho(8, 8);
  conf::record("gen3", glGenLists(3));
  glDeleteLists(2, 1);
  conf::record("gen1_after_delete", glGenLists(1));
  conf::record("gen2_more", glGenLists(2));
  conf::record("is2", glIsList(2));
  conf::record("is3", glIsList(3));
  glNewList(0, GL_COMPILE);
  conf::record("newlist0", glGetError());
  glNewList(1, GL_RENDER);
  conf::record("newlist_badmode", glGetError());
  glEndList();
  conf::record("endlist_alone", glGetError());
  glNewList(1, GL_COMPILE);
  glNewList(2, GL_COMPILE);
  conf::record("newlist_nested", glGetError());
  glTranslatef(1, 0, 0);
  glCallList(1);  // itself
  glEnable(0x1234);
  glEndList();
  conf::record("after_compile", glGetError());
  glCallList(1);
  conf::record("after_call", glGetError());
  GLfloat m[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, m);
  conf::record("self_calls", m[12]);
  const GLubyte names[] = {1};
  glCallLists(-1, GL_UNSIGNED_BYTE, names);
  conf::record("calllists_negative", glGetError());
  glCallLists(1, GL_DOUBLE, names);
  conf::record("calllists_badtype", glGetError());
  glDeleteLists(1, -1);
  conf::record("delete_negative", glGetError());
  conf::record("max_nesting", [] { GLint v = 0; glGetIntegerv(GL_MAX_LIST_NESTING, &v); return double(v); }());
}
