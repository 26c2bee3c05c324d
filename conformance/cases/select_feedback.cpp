// conformance/cases/select_feedback.cpp — selection and feedback (GL 1.5 §5.2, §5.3): every
// value glRenderMode leaves in the buffers is recorded and compared exactly with the
// reference: hit records (name counts, depth ranges, names), feedback tokens and vertices
// (window coordinates, colours, texture coordinates), return values and errors. Each case also
// draws one triangle in GL_RENDER mode afterwards, so the image shows rendering resumed.
#include <cstdio>

#include "CaseUtil.h"

namespace {

void recordFeedback(const char* prefix, GLint n, const GLfloat* fb) {
  char key[64];
  std::snprintf(key, sizeof key, "%scount", prefix);
  conf::record(key, n);
  for (GLint i = 0; i < n; ++i) {
    std::snprintf(key, sizeof key, "%s%d", prefix, int(i));
    conf::record(key, fb[i]);
  }
}

void recordSelect(const char* prefix, GLint hits, const GLuint* sel, int words) {
  char key[64];
  std::snprintf(key, sizeof key, "%shits", prefix);
  conf::record(key, hits);
  for (int i = 0; i < words; ++i) {
    std::snprintf(key, sizeof key, "%s%d", prefix, i);
    conf::record(key, sel[i]);
  }
}

void recordError(const char* key) { conf::record(key, double(glGetError())); }

void tri(float z0, float z1, float z2) {
  glBegin(GL_TRIANGLES);
  glVertex3f(-0.5f, -0.5f, z0);
  glVertex3f(0.5f, -0.5f, z1);
  glVertex3f(0.0f, 0.5f, z2);
  glEnd();
}

void renderAfter() {
  glColor3f(0.2f, 0.7f, 0.4f);
  tri(0, 0, 0);
}

}  // namespace

// Triangles, a quad (split v1-v3), a polygon (fan with v0 last), glPassThrough, a clipped
// triangle (the clipped polygon's fan) and a culled one, in GL_3D.
CONF_CASE(feedback_polygons_3d, "feedback", 64, 48) {
  static GLfloat fb[512];
  glFeedbackBuffer(512, GL_3D, fb);
  glRenderMode(GL_FEEDBACK);
  tri(0.25f, 0.0f, -0.5f);
  glBegin(GL_QUADS);
  glVertex2f(-0.2f, -0.2f);
  glVertex2f(0.2f, -0.2f);
  glVertex2f(0.2f, 0.2f);
  glVertex2f(-0.2f, 0.2f);
  glEnd();
  glBegin(GL_POLYGON);
  glVertex2f(0, 0);
  glVertex2f(0.1f, 0);
  glVertex2f(0.15f, 0.1f);
  glVertex2f(0.05f, 0.2f);
  glVertex2f(-0.05f, 0.1f);
  glEnd();
  glPassThrough(7.5f);
  glBegin(GL_TRIANGLES);
  glVertex2f(-0.5f, -0.5f);
  glVertex2f(1.5f, -0.5f);
  glVertex2f(0, 0.5f);
  glEnd();
  glEnable(GL_CULL_FACE);
  glBegin(GL_TRIANGLES);  // clockwise: culled
  glVertex2f(-0.5f, -0.5f);
  glVertex2f(0, 0.5f);
  glVertex2f(0.5f, -0.5f);
  glEnd();
  glDisable(GL_CULL_FACE);
  const GLint n = glRenderMode(GL_RENDER);
  recordFeedback("f", n, fb);
  recordError("err");
  renderAfter();
}

// GL_3D_COLOR and GL_4D_COLOR_TEXTURE: two-sided lighting (a back face reports its back
// colour), flat shading (each vertex still reports its own colour), colours outside [0, 1]
// (clamped), texture coordinates from texgen and the texture matrix with texturing disabled,
// and w under a perspective projection.
CONF_CASE(feedback_color_texture, "feedback", 64, 48) {
  static GLfloat fb[1024];
  glFeedbackBuffer(1024, GL_3D_COLOR, fb);
  glRenderMode(GL_FEEDBACK);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
  const GLfloat back[4] = {0.9f, 0.1f, 0.1f, 1};
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
  glNormal3f(0, 0, 1);
  glBegin(GL_TRIANGLES);  // clockwise: its back shows
  glVertex2f(-0.5f, -0.5f);
  glVertex2f(0, 0.5f);
  glVertex2f(0.5f, -0.5f);
  glEnd();
  tri(0, 0, 0);
  glDisable(GL_LIGHTING);
  glShadeModel(GL_FLAT);
  glBegin(GL_TRIANGLES);
  glColor3f(1, 0, 0);
  glVertex2f(-0.5f, -0.5f);
  glColor3f(0, 1, 0);
  glVertex2f(0.5f, -0.5f);
  glColor4f(2.0f, -1.0f, 0.5f, 0.25f);
  glVertex2f(0, 0.5f);
  glEnd();
  glShadeModel(GL_SMOOTH);
  GLint n = glRenderMode(GL_RENDER);
  recordFeedback("c", n, fb);

  glFeedbackBuffer(1024, GL_4D_COLOR_TEXTURE, fb);
  glRenderMode(GL_FEEDBACK);
  glMatrixMode(GL_PROJECTION);
  glFrustum(-1, 1, -1, 1, 1, 10);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0.25f, 0.5f, 0);
  glMatrixMode(GL_MODELVIEW);
  glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
  const GLfloat plane[4] = {0.5f, 0.25f, 0, 0.125f};
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
  static const GLubyte texel[4] = {255, 255, 255, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  // Texturing off, then on: the texture matrix and texgen apply only to a unit that textures
  // (with it off the coordinates are reported as given).
  for (int on = 0; on < 2; ++on) {
    if (on) glEnable(GL_TEXTURE_2D);
    glBegin(GL_TRIANGLES);
    glTexCoord4f(0.1f, 0.2f, 0.3f, 2.0f);
    glVertex3f(-0.5f, -0.5f, -2);
    glTexCoord4f(1, 0, 0, 1);
    glVertex3f(0.5f, -0.5f, -3);
    glTexCoord4f(0, 1, 0.5f, 1);
    glVertex3f(0, 0.5f, -4);
    glEnd();
    glEnable(GL_TEXTURE_GEN_S);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0.5f, -0.5f, -2);
    glVertex3f(0, 0.5f, -2);
    glEnd();
    glDisable(GL_TEXTURE_GEN_S);
  }
  glDisable(GL_TEXTURE_2D);
  n = glRenderMode(GL_RENDER);
  recordFeedback("t", n, fb);
  recordError("err");
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  renderAfter();
}

// glBitmap reports a BITMAP_TOKEN with the raster position (before its move) and moves it;
// an invalid raster position reports nothing; glClear does nothing in feedback mode.
CONF_CASE(feedback_bitmap_tokens, "feedback", 64, 48) {
  static GLfloat fb[256];
  glClearColor(0, 0, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glFeedbackBuffer(256, GL_3D_COLOR_TEXTURE, fb);
  glRenderMode(GL_FEEDBACK);
  glClearColor(1, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  glColor3f(0.5f, 0.25f, 1);
  glTexCoord2f(0.5f, 0.75f);
  glRasterPos2f(0.25f, 0.25f);
  const GLubyte bm[4] = {0xff, 0xff, 0xff, 0xff};
  glBitmap(8, 4, 0, 0, 3, 0.5f, bm);
  glBitmap(8, 4, 0, 0, 3, 0, bm);
  glRasterPos2f(5, 5);  // invalid
  glBitmap(8, 4, 0, 0, 3, 0, bm);
  const GLint n = glRenderMode(GL_RENDER);
  recordFeedback("b", n, fb);
  GLfloat rp[4];
  glRasterPos2f(0.25f, 0.25f);
  glRenderMode(GL_FEEDBACK);
  glBitmap(8, 4, 0, 0, 3, 0.5f, bm);
  glRenderMode(GL_RENDER);
  glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
  for (int i = 0; i < 4; ++i) {
    char key[32];
    std::snprintf(key, sizeof key, "rp%d", i);
    conf::record(key, rp[i]);
  }
  recordError("err");
  renderAfter();
}

// Hit records: name changes write the pending record, depths as z·2^32 taken to 32 bits (z = 1
// wraps to 0), clipped triangles hit with their clipped depths, culled ones do not, zero-area
// ones do (culling them as back faces), a valid raster position is a hit, and a hit with no
// names is written at glRenderMode.
CONF_CASE(select_hit_records, "selection", 64, 48) {
  static GLuint sel[256];
  glSelectBuffer(256, sel);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(1);
  tri(0.25f, 0.0f, -0.5f);
  glLoadName(2);
  glBegin(GL_TRIANGLES);  // wholly outside: no hit
  glVertex3f(3, -0.5f, 0.25f);
  glVertex3f(4, -0.5f, 0);
  glVertex3f(3, 0.5f, -0.5f);
  glEnd();
  glLoadName(3);
  glPushName(30);
  glBegin(GL_TRIANGLES);  // clipped by x = 1 and z = 1
  glVertex3f(-0.5f, -0.5f, -1);
  glVertex3f(1.5f, -0.5f, 1);
  glVertex3f(0, 0.5f, 1.5f);
  glEnd();
  glPopName();
  glLoadName(5);
  glRasterPos3f(0, 0, 0.7f);
  glLoadName(6);
  glEnable(GL_CULL_FACE);
  glBegin(GL_TRIANGLES);  // clockwise: culled
  glVertex3f(-0.5f, -0.5f, 0.1f);
  glVertex3f(0, 0.5f, 0);
  glVertex3f(0.5f, -0.5f, 0);
  glEnd();
  glLoadName(7);
  glBegin(GL_TRIANGLES);  // zero area, CULL_FACE BACK: culled
  glVertex3f(-0.5f, -0.5f, 0.1f);
  glVertex3f(-0.5f, -0.5f, 0.1f);
  glVertex3f(0.5f, -0.5f, 0.1f);
  glEnd();
  glCullFace(GL_FRONT);
  glLoadName(8);
  glBegin(GL_TRIANGLES);  // zero area, CULL_FACE FRONT: a hit
  glVertex3f(-0.5f, -0.5f, 0.2f);
  glVertex3f(-0.5f, -0.5f, 0.2f);
  glVertex3f(0.5f, -0.5f, 0.2f);
  glEnd();
  glDisable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glLoadName(9);
  glBegin(GL_QUADS);
  glVertex3f(-0.5f, -0.5f, 0.6f);
  glVertex3f(0.5f, -0.5f, 0.3f);
  glVertex3f(0.5f, 0.5f, -0.1f);
  glVertex3f(-0.5f, 0.5f, 0.123456f);
  glEnd();
  glPopName();
  tri(0.1f, 0.1f, 0.1f);  // no names: its record is written by glRenderMode
  const GLint hits = glRenderMode(GL_RENDER);
  recordSelect("s", hits, sel, 48);
  recordError("err");
  renderAfter();
}

// The name stack's errors and limits, the buffers' errors, queries, and overflow (-1, with
// the records written up to the buffer's end).
CONF_CASE(select_feedback_errors, "selection", 32, 32) {
  static GLuint sel[64];
  static GLfloat fb[64];
  glRenderMode(GL_SELECT);  // no buffer yet: INVALID_OPERATION, and the mode changes anyway
  recordError("e_nobuffer");
  GLint v;
  glGetIntegerv(GL_RENDER_MODE, &v);
  conf::record("mode_nobuffer", v);
  conf::record("ret_nobuffer", glRenderMode(GL_RENDER));
  glRenderMode(0x1234);
  recordError("e_badmode");
  glFeedbackBuffer(10, 0x1234, fb);
  recordError("e_badtype");
  glFeedbackBuffer(-1, 0x1234, fb);
  recordError("e_negsize_badtype");
  glFeedbackBuffer(10, GL_3D, nullptr);
  recordError("e_null");
  glSelectBuffer(-1, sel);
  recordError("e_selneg");
  glPushName(3);  // RENDER mode: ignored
  recordError("e_push_render");
  glSelectBuffer(64, sel);
  glRenderMode(GL_SELECT);
  glPopName();
  recordError("e_pop_empty");
  glLoadName(1);
  recordError("e_load_empty");
  glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &v);
  conf::record("max_depth", v);
  for (int i = 0; i < 70; ++i) glPushName(GLuint(i));
  recordError("e_overflow");
  glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
  conf::record("depth", v);
  glSelectBuffer(10, sel);
  recordError("e_sel_in_select");
  glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &v);
  conf::record("sel_size", v);
  conf::record("ret_select", glRenderMode(GL_RENDER));
  glBegin(GL_TRIANGLES);
  glRenderMode(GL_SELECT);
  glEnd();
  recordError("e_inside_begin");
  // Overflow: three records of four words into six.
  glSelectBuffer(6, sel);
  glRenderMode(GL_SELECT);
  glInitNames();
  for (int k = 0; k < 3; ++k) {
    glPushName(GLuint(k));
    tri(0, 0, 0);
    glPopName();
  }
  recordSelect("ov", glRenderMode(GL_RENDER), sel, 6);
  glFeedbackBuffer(5, GL_3D, fb);
  glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, &v);
  conf::record("fb_size", v);
  glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
  conf::record("fb_type", v);
  glRenderMode(GL_FEEDBACK);
  glFeedbackBuffer(5, GL_3D, fb);
  recordError("e_fb_in_feedback");
  tri(0, 0, 0);
  const GLint n = glRenderMode(GL_RENDER);
  conf::record("fov_ret", n);
  for (int i = 0; i < 5; ++i) {
    char key[16];
    std::snprintf(key, sizeof key, "fov%d", i);
    conf::record(key, fb[i]);
  }
  recordError("err");
  renderAfter();
}

// Classic picking: gluPickMatrix around a few cursor positions over a 4 x 3 grid of named,
// depth-staggered quads drawn under a perspective projection; each pick's hit records are
// recorded field by field.
CONF_CASE(select_pick_grid, "selection", 64, 48) {
  static GLuint sel[512];
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  const double picks[4][2] = {{8, 8}, {33.5, 20}, {48, 40}, {2, 46}};
  for (int k = 0; k < 4; ++k) {
    glSelectBuffer(512, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPickMatrix(picks[k][0], picks[k][1], 9, 9, viewport);
    gluPerspective(50, 64.0 / 48.0, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -4);
    glRotatef(20, 1, 0, 0);
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) {
        glPushName(GLuint(j * 4 + i + 1));
        const float x = -2.0f + float(i), y = -1.5f + float(j), z = 0.3f * float((i + j) % 3);
        glBegin(GL_QUADS);
        glVertex3f(x, y, z);
        glVertex3f(x + 1.1f, y, z);
        glVertex3f(x + 1.1f, y + 1.1f, z - 0.2f);
        glVertex3f(x, y + 1.1f, z - 0.2f);
        glEnd();
        glPopName();
      }
    const GLint hits = glRenderMode(GL_RENDER);
    char prefix[16];
    std::snprintf(prefix, sizeof prefix, "p%d_", k);
    recordSelect(prefix, hits, sel, hits > 0 ? hits * 4 : 0);
  }
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  recordError("err");
  renderAfter();
}

// Lines and points: every segment of GL_LINES, strips and loops is a LINE_TOKEN (none is a
// LINE_RESET_TOKEN, stippled or not), whole and before stipple; a clipped line reports its
// clipped ends; a point outside the volume reports nothing.
CONF_CASE(feedback_lines_points, "feedback", 64, 48) {
  static GLfloat fb[1024];
  glFeedbackBuffer(1024, GL_3D_COLOR, fb);
  glRenderMode(GL_FEEDBACK);
  glBegin(GL_LINES);
  glColor3f(1, 0, 0);
  glVertex2f(0, 0);
  glColor3f(0, 1, 0);
  glVertex2f(0.5f, 0.5f);
  glVertex2f(-0.5f, 0);
  glVertex3f(-0.5f, 0.5f, 0.5f);
  glEnd();
  glBegin(GL_LINE_STRIP);
  glVertex2f(0, 0);
  glVertex2f(0.5f, 0);
  glVertex2f(0.5f, 0.5f);
  glEnd();
  glBegin(GL_LINE_LOOP);
  glVertex2f(0, 0);
  glVertex2f(0.5f, 0);
  glVertex2f(0.5f, 0.5f);
  glEnd();
  glBegin(GL_POINTS);
  glVertex2f(0.1f, 0.1f);
  glVertex2f(2, 2);
  glVertex3f(-0.25f, 0.3f, -0.75f);
  glEnd();
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(1, 0x00FF);
  glBegin(GL_LINE_STRIP);
  glVertex2f(0, 0);
  glVertex2f(0.5f, 0);
  glVertex2f(0.5f, 0.5f);
  glEnd();
  glDisable(GL_LINE_STIPPLE);
  glBegin(GL_LINES);  // clipped at x = 1
  glVertex2f(0.25f, -0.5f);
  glVertex2f(1.75f, 0.5f);
  glEnd();
  const GLint n = glRenderMode(GL_RENDER);
  recordFeedback("l", n, fb);
  recordError("err");
  renderAfter();
}

// glPolygonMode LINE and POINT in feedback: a triangle's edges in the reference's order with a
// LINE_RESET_TOKEN first, points at its vertices, culling before the mode.
CONF_CASE(feedback_polygon_mode, "feedback", 64, 48) {
  static GLfloat fb[1024];
  glFeedbackBuffer(1024, GL_3D, fb);
  glRenderMode(GL_FEEDBACK);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  tri(0, 0, 0);
  glEnable(GL_CULL_FACE);
  glBegin(GL_TRIANGLES);  // clockwise: culled
  glVertex2f(-0.5f, -0.5f);
  glVertex2f(0, 0.5f);
  glVertex2f(0.5f, -0.5f);
  glEnd();
  glDisable(GL_CULL_FACE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  tri(0.5f, 0.25f, 0);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  const GLint n = glRenderMode(GL_RENDER);
  recordFeedback("m", n, fb);
  recordError("err");
  renderAfter();
}

// glDrawPixels and glCopyPixels report DRAW_PIXEL_TOKEN / COPY_PIXEL_TOKEN with the raster
// position (nothing when it is invalid) and draw nothing; in selection mode they are no hits.
CONF_CASE(feedback_pixel_tokens, "feedback", 64, 48) {
  static GLfloat fb[256];
  static GLuint sel[64];
  static const GLubyte px[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
  glFeedbackBuffer(256, GL_4D_COLOR_TEXTURE, fb);
  glRenderMode(GL_FEEDBACK);
  glColor4f(0.25f, 0.5f, 0.75f, 1);
  glRasterPos3f(-0.25f, 0.25f, 0.5f);
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glCopyPixels(0, 0, 2, 2, GL_COLOR);
  glRasterPos2f(3, 3);  // invalid
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  const GLint n = glRenderMode(GL_RENDER);
  recordFeedback("p", n, fb);
  glSelectBuffer(64, sel);
  glRenderMode(GL_SELECT);
  glInitNames();
  glPushName(1);
  glRasterPos3f(-0.5f, -0.5f, 0.2f);
  glLoadName(2);
  glDrawPixels(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glLoadName(3);
  glBegin(GL_LINES);
  glVertex3f(0, 0, -1);
  glVertex3f(0.1f, 0, 0.3f);
  glEnd();
  glLoadName(4);
  glBegin(GL_POINTS);
  glVertex3f(0, 0, 0.4f);
  glEnd();
  const GLint hits = glRenderMode(GL_RENDER);
  recordSelect("s", hits, sel, hits > 0 ? hits * 4 : 0);
  recordError("err");
  renderAfter();
}
