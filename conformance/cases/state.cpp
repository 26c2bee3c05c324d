// conformance/cases/state.cpp — probe cases: implementation limits, default state, matrix
// stacks and glGetError after invalid calls. They draw (almost) nothing and record values the
// library must reproduce exactly.
#include "Case.h"

#include <cstdio>

namespace {

void recInt(const char* key, GLenum pname) {
  GLint v = -12345;
  glGetIntegerv(pname, &v);
  conf::record(key, v);
}

void recInts(const char* key, GLenum pname, int n) {
  GLint v[16];
  for (int i = 0; i < 16; ++i) v[i] = -12345;
  glGetIntegerv(pname, v);
  for (int i = 0; i < n; ++i) {
    char k[64];
    std::snprintf(k, sizeof k, "%s_%d", key, i);
    conf::record(k, v[i]);
  }
}

void recFloats(const char* key, GLenum pname, int n) {
  GLfloat v[16];
  for (int i = 0; i < 16; ++i) v[i] = -12345;
  glGetFloatv(pname, v);
  for (int i = 0; i < n; ++i) {
    char k[64];
    std::snprintf(k, sizeof k, "%s_%d", key, i);
    conf::record(k, v[i] + 0.0f);  // + 0 turns -0 into 0: the sign of a zero is not compared
  }
}

// Records glGetError() under key, then that the error flag is clear again.
void recErr(const char* key) {
  conf::record(key, glGetError());
  char k[64];
  std::snprintf(k, sizeof k, "%s_then", key);
  conf::record(k, glGetError());
}

}  // namespace

// Implementation limits and buffer sizes of the RGBA 24/8 context.
CONF_CASE(state_limits, "state", 16, 16) {
  recInt("max_modelview_stack_depth", GL_MAX_MODELVIEW_STACK_DEPTH);
  recInt("max_projection_stack_depth", GL_MAX_PROJECTION_STACK_DEPTH);
  recInt("max_clip_planes", GL_MAX_CLIP_PLANES);
  recInts("max_viewport_dims", GL_MAX_VIEWPORT_DIMS, 2);
  recInt("depth_bits", GL_DEPTH_BITS);
  recInt("stencil_bits", GL_STENCIL_BITS);
  recInt("red_bits", GL_RED_BITS);
  recInt("green_bits", GL_GREEN_BITS);
  recInt("blue_bits", GL_BLUE_BITS);
  recInt("alpha_bits", GL_ALPHA_BITS);
}

// Default values of the state this issue implements (the harness set only the viewport and the
// clears; no clear values are queried here).
CONF_CASE(state_defaults, "state", 16, 16) {
  recInt("matrix_mode", GL_MATRIX_MODE);
  recInt("modelview_stack_depth", GL_MODELVIEW_STACK_DEPTH);
  recInt("projection_stack_depth", GL_PROJECTION_STACK_DEPTH);
  recInt("shade_model", GL_SHADE_MODEL);
  recInt("depth_func", GL_DEPTH_FUNC);
  recInt("depth_writemask", GL_DEPTH_WRITEMASK);
  recInt("cull_face_mode", GL_CULL_FACE_MODE);
  recInt("front_face", GL_FRONT_FACE);
  recFloats("depth_range", GL_DEPTH_RANGE, 2);
  recInts("color_writemask", GL_COLOR_WRITEMASK, 4);
  recFloats("current_color", GL_CURRENT_COLOR, 4);
  recFloats("modelview", GL_MODELVIEW_MATRIX, 16);
  const GLenum caps[] = {GL_DEPTH_TEST,   GL_CULL_FACE,    GL_SCISSOR_TEST, GL_CLIP_PLANE0,
                         GL_CLIP_PLANE1,  GL_CLIP_PLANE2,  GL_CLIP_PLANE3,  GL_CLIP_PLANE4,
                         GL_CLIP_PLANE5};
  for (unsigned i = 0; i < sizeof caps / sizeof caps[0]; ++i) {
    char k[32];
    std::snprintf(k, sizeof k, "enabled_0x%04x", caps[i]);
    conf::record(k, glIsEnabled(caps[i]));
  }
  GLdouble eq[4] = {9, 9, 9, 9};
  glGetClipPlane(GL_CLIP_PLANE3, eq);
  for (int i = 0; i < 4; ++i) {
    char k[32];
    std::snprintf(k, sizeof k, "clip_plane3_%d", i);
    conf::record(k, eq[i]);
  }
}

// glGetError after invalid calls: bad enums, a negative size, calls between glBegin and glEnd,
// glEnd without glBegin; one error is latched until read, and the call has no effect.
CONF_CASE(state_errors, "state", 16, 16) {
  recErr("no_error_at_start");
  glDepthFunc(0x1234);
  recErr("depth_func_bogus");
  recInt("depth_func_after_bogus", GL_DEPTH_FUNC);
  glMatrixMode(0x1234);
  recErr("matrix_mode_bogus");
  recInt("matrix_mode_after_bogus", GL_MATRIX_MODE);
  glCullFace(GL_LEFT);
  recErr("cull_face_bogus");
  glFrontFace(GL_FRONT);
  recErr("front_face_bogus");
  glShadeModel(GL_LINE);
  recErr("shade_model_bogus");
  recInt("shade_model_after_bogus", GL_SHADE_MODEL);
  glEnable(0x1234);
  recErr("enable_bogus");
  GLint maxPlanes = 0;
  glGetIntegerv(GL_MAX_CLIP_PLANES, &maxPlanes);
  const GLdouble eq[4] = {1, 0, 0, 0};
  glClipPlane(GL_CLIP_PLANE0 + maxPlanes, eq);
  recErr("clip_plane_past_max");
  glEnable(GL_CLIP_PLANE0 + maxPlanes);
  recErr("enable_clip_plane_past_max");
  glBegin(0x1234);
  recErr("begin_bogus");
  glClear(0x00000001);
  recErr("clear_bogus_bit");
  glClear(GL_COLOR_BUFFER_BIT | 0x00100000);
  recErr("clear_bogus_bit_with_valid");
  glEnd();
  recErr("end_without_begin");
  glBegin(GL_TRIANGLES);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnd();
  recErr("clear_inside_begin");
  glBegin(GL_TRIANGLES);
  glBegin(GL_TRIANGLES);
  glEnd();
  recErr("begin_inside_begin");
  glBegin(GL_TRIANGLES);
  glDepthFunc(GL_GREATER);
  glEnd();
  recErr("depth_func_inside_begin");
  recInt("depth_func_after_inside_begin", GL_DEPTH_FUNC);
  glBegin(GL_QUADS);
  glMatrixMode(GL_PROJECTION);
  glEnd();
  recErr("matrix_mode_inside_begin");
  glBegin(GL_TRIANGLES);
  glViewport(0, 0, 4, 4);
  glEnd();
  recErr("viewport_inside_begin");
  recInts("viewport_after_inside_begin", GL_VIEWPORT, 4);
  // Two errors in a row: the first is kept.
  glDepthFunc(0x1234);
  glViewport(0, 0, -1, -1);
  recErr("first_of_two_errors");
  glDepthRange(0.25, 0.75);
  recErr("depth_range_valid");
}

// Matrix stacks: push/pop depths, overflow and underflow errors on the modelview and
// projection stacks (the stack is unchanged by the failing call), and the current matrix.
CONF_CASE(state_matrix_stacks, "state", 16, 16) {
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  recErr("modelview_pop_underflow");
  recInt("modelview_depth_after_underflow", GL_MODELVIEW_STACK_DEPTH);
  GLint maxDepth = 0;
  glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &maxDepth);
  for (int i = 1; i < maxDepth; ++i) {
    glTranslatef(1, 0, 0);
    glPushMatrix();
  }
  recErr("modelview_push_to_max");
  recInt("modelview_depth_at_max", GL_MODELVIEW_STACK_DEPTH);
  glPushMatrix();
  recErr("modelview_push_overflow");
  recInt("modelview_depth_after_overflow", GL_MODELVIEW_STACK_DEPTH);
  recFloats("modelview_at_max", GL_MODELVIEW_MATRIX, 16);
  for (int i = 1; i < maxDepth; ++i) glPopMatrix();
  recInt("modelview_depth_popped", GL_MODELVIEW_STACK_DEPTH);
  recFloats("modelview_popped", GL_MODELVIEW_MATRIX, 16);

  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  recErr("projection_pop_underflow");
  glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &maxDepth);
  for (int i = 1; i < maxDepth; ++i) glPushMatrix();
  recInt("projection_depth_at_max", GL_PROJECTION_STACK_DEPTH);
  glPushMatrix();
  recErr("projection_push_overflow");
  for (int i = 1; i < maxDepth; ++i) glPopMatrix();
  recInt("projection_depth_popped", GL_PROJECTION_STACK_DEPTH);
  recInt("matrix_mode", GL_MATRIX_MODE);
  glMatrixMode(GL_MODELVIEW);
}

// Matrix values that are exact in binary: glOrtho, glFrustum, gluOrtho2D, glTranslate, glScale,
// glLoadMatrix, glMultMatrix and the transpose loads, read back (also transposed).
CONF_CASE(state_matrix_values, "state", 16, 16) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, 64, 0, 32, -1, 3);
  recFloats("ortho", GL_PROJECTION_MATRIX, 16);
  glLoadIdentity();
  glFrustum(-1, 1, -2, 2, 1, 3);
  recFloats("frustum", GL_PROJECTION_MATRIX, 16);
  glLoadIdentity();
  gluOrtho2D(-4, 4, 0, 8);
  recFloats("ortho2d", GL_PROJECTION_MATRIX, 16);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(1, 2, 3);
  glScalef(2, 0.5f, -4);
  glTranslated(0.25, -1, 0.5);
  recFloats("translate_scale", GL_MODELVIEW_MATRIX, 16);
  const GLfloat m[16] = {1, 2, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1};
  glMultMatrixf(m);
  recFloats("mult", GL_MODELVIEW_MATRIX, 16);
  recFloats("mult_transposed", GL_TRANSPOSE_MODELVIEW_MATRIX, 16);
  glLoadTransposeMatrixf(m);
  recFloats("load_transpose", GL_MODELVIEW_MATRIX, 16);
  const GLdouble md[16] = {0.5, 0, 0, 0, 0, 0.25, 0, 0, 0, 0, 2, 0, -1, 1, 0.5, 1};
  glLoadMatrixd(md);
  glMultTransposeMatrixf(m);
  recFloats("load_d_mult_transpose", GL_MODELVIEW_MATRIX, 16);
}

// glClipPlane equations are stored in eye space, transformed by the inverse of the modelview
// current at the call (exact values under translation and scaling).
CONF_CASE(state_clip_plane_eye_space, "state clip", 16, 16) {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslatef(2, 0, -1);
  glScalef(2, 4, 1);
  const GLdouble p[4] = {1, 1, 0, 1};
  glClipPlane(GL_CLIP_PLANE2, p);
  glLoadIdentity();
  GLdouble eq[4] = {9, 9, 9, 9};
  glGetClipPlane(GL_CLIP_PLANE2, eq);
  for (int i = 0; i < 4; ++i) {
    char k[32];
    std::snprintf(k, sizeof k, "plane2_%d", i);
    conf::record(k, eq[i]);
  }
  conf::record("plane2_enabled", glIsEnabled(GL_CLIP_PLANE2));
  glEnable(GL_CLIP_PLANE2);
  conf::record("plane2_enabled_after", glIsEnabled(GL_CLIP_PLANE2));
}
