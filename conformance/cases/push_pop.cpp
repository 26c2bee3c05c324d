// conformance/cases/push_pop.cpp — glPushAttrib / glPopAttrib and glPushClientAttrib /
// glPopClientAttrib (GL 1.5 §6.1.14, the "attribute" column of tables 6.5-6.40). Each case sets
// non-default state, pushes its group(s), changes that state (and state outside the group),
// pops, then records the state values (compared exactly) and draws something whose pixels depend
// on the restored state. Together the cases cover every server group of GL 1.5, the client
// groups, nesting, STACK_OVERFLOW / STACK_UNDERFLOW at the queried depths, what ENABLE_BIT and
// TEXTURE_BIT do not hold, and push/pop inside display lists (§5.4: glPushAttrib is compiled,
// glPushClientAttrib is executed immediately).
#define GL_GLEXT_PROTOTYPES 1  // GL 1.3-1.5 entry points (glext.h) in both builds
#include <cstdio>

#include "CaseUtil.h"

namespace {

void recI(const char* key, GLenum pname, int n = 1) {
  GLint v[16];
  for (int i = 0; i < 16; ++i) v[i] = -12345;
  glGetIntegerv(pname, v);
  if (n == 1) return conf::record(key, v[0]);
  for (int i = 0; i < n; ++i) {
    char k[64];
    std::snprintf(k, sizeof k, "%s_%d", key, i);
    conf::record(k, v[i]);
  }
}

void recF(const char* key, GLenum pname, int n = 1) {
  GLfloat v[16];
  for (int i = 0; i < 16; ++i) v[i] = -12345;
  glGetFloatv(pname, v);
  for (int i = 0; i < n; ++i) {
    char k[64];
    std::snprintf(k, sizeof k, n == 1 ? "%s" : "%s_%d", key, i);
    conf::record(k, v[i] + 0.0f);  // + 0: the sign of a zero is not compared
  }
}

void recVec(const char* key, const GLfloat* v, int n) {
  for (int i = 0; i < n; ++i) {
    char k[64];
    std::snprintf(k, sizeof k, "%s_%d", key, i);
    conf::record(k, v[i] + 0.0f);
  }
}

void recOn(const char* key, GLenum cap) { conf::record(key, glIsEnabled(cap)); }

void recErr(const char* key) { conf::record(key, glGetError()); }

using conf::rect;

// A rectangle with texture coordinates 0..1 on unit 0 and unit 1.
void texRect(float x0, float y0, float x1, float y1) {
  glBegin(GL_QUADS);
  glMultiTexCoord2f(GL_TEXTURE0, 0, 0);
  glMultiTexCoord2f(GL_TEXTURE1, 0, 0);
  glVertex2f(x0, y0);
  glMultiTexCoord2f(GL_TEXTURE0, 1, 0);
  glMultiTexCoord2f(GL_TEXTURE1, 1, 0);
  glVertex2f(x1, y0);
  glMultiTexCoord2f(GL_TEXTURE0, 1, 1);
  glMultiTexCoord2f(GL_TEXTURE1, 1, 1);
  glVertex2f(x1, y1);
  glMultiTexCoord2f(GL_TEXTURE0, 0, 1);
  glMultiTexCoord2f(GL_TEXTURE1, 0, 1);
  glVertex2f(x0, y1);
  glEnd();
}

}  // namespace

// CURRENT_BIT (table 6.5: colour, secondary colour, normal, texture coordinates of each unit, fog
// coordinate, edge flag, the raster position and its colour), POINT_BIT (size, smooth, the point
// parameters, sprites) and LINE_BIT (width, smooth, stipple). After the pop a point, a stippled
// wide line and a bitmap are drawn with the restored values.
CONF_CASE(push_pop_current_point_line, "push-pop lines points", 64, 64) {
  conf::pixelOrtho(64, 64);
  glColor4f(0.8f, 0.2f, 0.1f, 1.0f);
  glSecondaryColor3f(0.1f, 0.2f, 0.3f);
  glNormal3f(0.0f, 0.6f, 0.8f);
  glMultiTexCoord4f(GL_TEXTURE1, 0.25f, 0.5f, 0.75f, 2.0f);
  glTexCoord2f(0.125f, 0.375f);
  glFogCoordf(2.5f);
  glEdgeFlag(GL_FALSE);
  glRasterPos2f(40, 8);
  glColor4f(0.8f, 0.2f, 0.1f, 1.0f);
  glPointSize(5);
  glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
  glPointParameterf(GL_POINT_SIZE_MAX, 40.0f);
  glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 3.0f);
  glLineWidth(3);
  glLineStipple(2, 0x0F0F);
  glEnable(GL_LINE_STIPPLE);
  glPushAttrib(GL_CURRENT_BIT | GL_POINT_BIT | GL_LINE_BIT);
  glColor3f(0, 1, 0);
  glSecondaryColor3f(0.9f, 0.9f, 0.9f);
  glNormal3f(1, 0, 0);
  glMultiTexCoord4f(GL_TEXTURE1, 1, 1, 1, 1);
  glTexCoord2f(0.5f, 0.5f);
  glFogCoordf(7.0f);
  glEdgeFlag(GL_TRUE);
  glRasterPos2f(4, 50);
  glPointSize(11);
  glEnable(GL_POINT_SMOOTH);
  const GLfloat att[3] = {1.0f, 0.5f, 0.25f};
  glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
  glPointParameterf(GL_POINT_SIZE_MIN, 1.0f);
  glPointParameterf(GL_POINT_SIZE_MAX, 20.0f);
  glLineWidth(6);
  glLineStipple(1, 0xFFFF);
  glDisable(GL_LINE_STIPPLE);
  glEnable(GL_LINE_SMOOTH);
  glBegin(GL_POINTS);  // drawn with the pushed-over state
  glVertex2f(56, 56);
  glEnd();
  glPopAttrib();
  recErr("error");
  recF("color", GL_CURRENT_COLOR, 4);
  recF("secondary", GL_CURRENT_SECONDARY_COLOR, 3);
  recF("normal", GL_CURRENT_NORMAL, 3);
  recF("texcoord0", GL_CURRENT_TEXTURE_COORDS, 4);
  glActiveTexture(GL_TEXTURE1);
  recF("texcoord1", GL_CURRENT_TEXTURE_COORDS, 4);
  glActiveTexture(GL_TEXTURE0);
  recF("fogcoord", GL_CURRENT_FOG_COORD);
  recI("edge_flag", GL_EDGE_FLAG);
  recF("raster_pos", GL_CURRENT_RASTER_POSITION, 4);
  recF("raster_color", GL_CURRENT_RASTER_COLOR, 4);
  recI("raster_valid", GL_CURRENT_RASTER_POSITION_VALID);
  recF("point_size", GL_POINT_SIZE);
  recOn("point_smooth", GL_POINT_SMOOTH);
  recF("point_min", GL_POINT_SIZE_MIN);
  recF("point_max", GL_POINT_SIZE_MAX);
  recF("point_fade", GL_POINT_FADE_THRESHOLD_SIZE);
  recF("point_atten", GL_POINT_DISTANCE_ATTENUATION, 3);
  recF("line_width", GL_LINE_WIDTH);
  recOn("line_smooth", GL_LINE_SMOOTH);
  recOn("line_stipple", GL_LINE_STIPPLE);
  recI("stipple_pattern", GL_LINE_STIPPLE_PATTERN);
  recI("stipple_repeat", GL_LINE_STIPPLE_REPEAT);
  // Drawn with the restored current colour, point size and line stipple / width.
  glBegin(GL_POINTS);
  glVertex2f(10, 10);
  glEnd();
  glBegin(GL_LINES);
  glVertex2f(2, 30);
  glVertex2f(62, 34);
  glEnd();
  const GLubyte bits[8] = {0xFF, 0x81, 0xBD, 0xA5, 0xA5, 0xBD, 0x81, 0xFF};
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows of one byte
  glBitmap(8, 8, 0, 0, 0, 0, bits);  // at the restored raster position, in its colour
  recErr("final_error");
}

// POLYGON_BIT (cull enable and face, front face, polygon modes, offset factor, units and enables,
// smooth, the stipple enable) and POLYGON_STIPPLE_BIT (the pattern, read back). After the pop a
// counter-clockwise and a clockwise triangle show the restored culling, front face and modes.
CONF_CASE(push_pop_polygon, "push-pop polygon-modes", 64, 64) {
  conf::pixelOrtho(64, 64);
  GLubyte pat1[128], pat2[128];
  for (int i = 0; i < 128; ++i) {
    pat1[i] = GLubyte(i * 37 + 5);
    pat2[i] = GLubyte(0xA5 ^ i);
  }
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT);
  glFrontFace(GL_CW);
  glPolygonMode(GL_FRONT, GL_POINT);
  glPolygonMode(GL_BACK, GL_LINE);
  glPolygonOffset(1.0f, 2.0f);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonStipple(pat1);
  glPushAttrib(GL_POLYGON_BIT | GL_POLYGON_STIPPLE_BIT);
  glDisable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glPolygonOffset(-3.0f, 5.0f);
  glDisable(GL_POLYGON_OFFSET_LINE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glEnable(GL_POLYGON_OFFSET_POINT);
  glEnable(GL_POLYGON_SMOOTH);
  glEnable(GL_POLYGON_STIPPLE);
  glPolygonStipple(pat2);
  glPopAttrib();
  recErr("error");
  recOn("cull", GL_CULL_FACE);
  recI("cull_mode", GL_CULL_FACE_MODE);
  recI("front_face", GL_FRONT_FACE);
  recI("polygon_mode", GL_POLYGON_MODE, 2);
  recF("offset_factor", GL_POLYGON_OFFSET_FACTOR);
  recF("offset_units", GL_POLYGON_OFFSET_UNITS);
  recOn("offset_fill", GL_POLYGON_OFFSET_FILL);
  recOn("offset_line", GL_POLYGON_OFFSET_LINE);
  recOn("offset_point", GL_POLYGON_OFFSET_POINT);
  recOn("polygon_smooth", GL_POLYGON_SMOOTH);
  recOn("polygon_stipple", GL_POLYGON_STIPPLE);
  GLubyte got[128] = {};
  glGetPolygonStipple(got);
  for (int r = 0; r < 32; ++r) {
    char k[32];
    std::snprintf(k, sizeof k, "stipple_row_%d", r);
    conf::record(k, double(got[4 * r] << 24 | got[4 * r + 1] << 16 | got[4 * r + 2] << 8 | got[4 * r + 3]));
  }
  // Window-CCW is back-facing under FRONT_FACE CW: drawn as lines. The CW one is culled.
  glColor3f(1, 1, 0);
  glBegin(GL_TRIANGLES);
  glVertex2f(4, 4);
  glVertex2f(40, 8);
  glVertex2f(12, 44);
  glEnd();
  glColor3f(0, 1, 1);
  glBegin(GL_TRIANGLES);
  glVertex2f(60, 60);
  glVertex2f(60, 20);
  glVertex2f(20, 60);
  glEnd();
  recErr("final_error");
}

// PIXEL_MODE_BIT (zoom, transfer scales and biases, MAP_COLOR, the read buffer), HINT_BIT and
// LIST_BIT (the list base). glDrawPixels and glCallLists after the pop use the restored values.
CONF_CASE(push_pop_pixel_mode_hint_list, "push-pop draw-pixels display-lists", 64, 64) {
  conf::pixelOrtho(64, 64);
  const GLuint lists = glGenLists(4);
  glNewList(lists + 1, GL_COMPILE);
  glColor3f(1, 0, 0);
  rect(40, 40, 60, 60);
  glEndList();
  glNewList(lists + 2, GL_COMPILE);
  glColor3f(0, 0, 1);
  rect(40, 40, 60, 60);
  glEndList();
  glListBase(lists);
  glPixelZoom(2.0f, 3.0f);
  glPixelTransferf(GL_RED_SCALE, 0.5f);
  glPixelTransferf(GL_GREEN_BIAS, 0.25f);
  glPixelTransferf(GL_DEPTH_SCALE, 2.0f);
  glPixelTransferi(GL_INDEX_SHIFT, 2);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
  glHint(GL_FOG_HINT, GL_FASTEST);
  glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
  glHint(GL_GENERATE_MIPMAP_HINT, GL_FASTEST);
  glPushAttrib(GL_PIXEL_MODE_BIT | GL_HINT_BIT | GL_LIST_BIT);
  glListBase(lists + 1);
  glPixelZoom(1.0f, -1.0f);
  glPixelTransferf(GL_RED_SCALE, 1.0f);
  glPixelTransferf(GL_GREEN_BIAS, 0.0f);
  glPixelTransferf(GL_BLUE_BIAS, 0.5f);
  glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
  glPixelTransferi(GL_INDEX_SHIFT, 0);
  glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
  glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_FASTEST);
  glHint(GL_FOG_HINT, GL_NICEST);
  glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE);
  glHint(GL_POINT_SMOOTH_HINT, GL_NICEST);
  glHint(GL_POLYGON_SMOOTH_HINT, GL_FASTEST);
  // GENERATE_MIPMAP_HINT is left alone: the reference does not restore it (AttribStack.h).
  glHint(GL_TEXTURE_COMPRESSION_HINT, GL_NICEST);
  glPopAttrib();
  recErr("error");
  recF("zoom_x", GL_ZOOM_X);
  recF("zoom_y", GL_ZOOM_Y);
  recF("red_scale", GL_RED_SCALE);
  recF("green_bias", GL_GREEN_BIAS);
  recF("blue_bias", GL_BLUE_BIAS);
  recF("depth_scale", GL_DEPTH_SCALE);
  recI("index_shift", GL_INDEX_SHIFT);
  recI("map_color", GL_MAP_COLOR);
  recI("read_buffer", GL_READ_BUFFER);
  recI("hint_perspective", GL_PERSPECTIVE_CORRECTION_HINT);
  recI("hint_fog", GL_FOG_HINT);
  recI("hint_line", GL_LINE_SMOOTH_HINT);
  recI("hint_point", GL_POINT_SMOOTH_HINT);
  recI("hint_polygon", GL_POLYGON_SMOOTH_HINT);
  recI("hint_mipmap", GL_GENERATE_MIPMAP_HINT);
  recI("hint_compression", GL_TEXTURE_COMPRESSION_HINT);
  recI("list_base_offset", GL_LIST_BASE);
  conf::record("list_base_is_saved", GLuint([] { GLint b = 0; glGetIntegerv(GL_LIST_BASE, &b); return b; }()) == lists);
  // Zoom 2 x 3, red halved, green + 0.25.
  GLubyte img[4 * 4 * 4];
  for (int i = 0; i < 16; ++i) {
    img[4 * i + 0] = GLubyte(40 + 12 * i);
    img[4 * i + 1] = GLubyte(200 - 11 * i);
    img[4 * i + 2] = GLubyte(17 * i);
    img[4 * i + 3] = 255;
  }
  glRasterPos2f(4, 4);
  glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img);
  const GLubyte one = 1;
  glCallLists(1, GL_UNSIGNED_BYTE, &one);  // lists + 1 under the restored base: red
  recErr("final_error");
}

// LIGHTING_BIT (the lights, their enables, materials, the light model, COLOR_MATERIAL, shade
// model) and FOG_BIT (enable, mode, colour, density, start, end, coordinate source). A lit, fogged
// quad after the pop shows the restored values.
CONF_CASE(push_pop_lighting_fog, "push-pop lighting fog", 64, 64) {
  conf::pixelOrtho(64, 64);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat dif0[4] = {1.0f, 0.5f, 0.25f, 1.0f}, pos0[4] = {0, 0, 1, 0};
  glLightfv(GL_LIGHT0, GL_DIFFUSE, dif0);
  glLightfv(GL_LIGHT0, GL_POSITION, pos0);
  const GLfloat matDif[4] = {0.8f, 0.8f, 0.6f, 1.0f}, ambient[4] = {0.1f, 0.1f, 0.2f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, matDif);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glShadeModel(GL_FLAT);
  glColorMaterial(GL_FRONT, GL_SPECULAR);
  glEnable(GL_FOG);
  glFogi(GL_FOG_MODE, GL_LINEAR);
  glFogf(GL_FOG_START, 0.0f);
  glFogf(GL_FOG_END, 4.0f);
  const GLfloat fogColor[4] = {0.0f, 0.2f, 0.6f, 1.0f};
  glFogfv(GL_FOG_COLOR, fogColor);
  glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
  glPushAttrib(GL_LIGHTING_BIT | GL_FOG_BIT);
  const GLfloat dif0b[4] = {0.0f, 1.0f, 0.0f, 1.0f}, pos0b[4] = {1, 1, 1, 1};
  glLightfv(GL_LIGHT0, GL_DIFFUSE, dif0b);
  glLightfv(GL_LIGHT0, GL_POSITION, pos0b);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
  glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 2.0f);
  glDisable(GL_LIGHT0);
  glEnable(GL_LIGHT3);
  const GLfloat matDifB[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  glMaterialfv(GL_FRONT, GL_DIFFUSE, matDifB);
  glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
  glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
  glColorMaterial(GL_BACK, GL_EMISSION);
  glEnable(GL_COLOR_MATERIAL);
  glShadeModel(GL_SMOOTH);
  glDisable(GL_LIGHTING);
  glFogi(GL_FOG_MODE, GL_EXP2);
  glFogf(GL_FOG_DENSITY, 0.5f);
  glFogf(GL_FOG_START, 1.0f);
  glFogf(GL_FOG_END, 2.0f);
  const GLfloat fogColorB[4] = {1, 1, 1, 1};
  glFogfv(GL_FOG_COLOR, fogColorB);
  // FOG_COORD_SRC is left alone: the reference does not restore it (AttribStack.h).
  glDisable(GL_FOG);
  glPopAttrib();
  recErr("error");
  recOn("lighting", GL_LIGHTING);
  recOn("light0", GL_LIGHT0);
  recOn("light3", GL_LIGHT3);
  GLfloat v[4];
  glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v);
  recVec("light0_diffuse", v, 4);
  glGetLightfv(GL_LIGHT0, GL_POSITION, v);
  recVec("light0_position", v, 4);
  glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF, v);
  recVec("light0_cutoff", v, 1);
  glGetLightfv(GL_LIGHT0, GL_LINEAR_ATTENUATION, v);
  recVec("light0_linear", v, 1);
  glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
  recVec("mat_diffuse", v, 4);
  glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
  recVec("mat_shininess", v, 1);
  recF("model_ambient", GL_LIGHT_MODEL_AMBIENT, 4);
  recI("two_side", GL_LIGHT_MODEL_TWO_SIDE);
  recI("local_viewer", GL_LIGHT_MODEL_LOCAL_VIEWER);
  recI("color_control", GL_LIGHT_MODEL_COLOR_CONTROL);
  recOn("color_material", GL_COLOR_MATERIAL);
  recI("color_material_face", GL_COLOR_MATERIAL_FACE);
  recI("color_material_param", GL_COLOR_MATERIAL_PARAMETER);
  recI("shade_model", GL_SHADE_MODEL);
  recOn("fog", GL_FOG);
  recI("fog_mode", GL_FOG_MODE);
  recF("fog_density", GL_FOG_DENSITY);
  recF("fog_start", GL_FOG_START);
  recF("fog_end", GL_FOG_END);
  recF("fog_color", GL_FOG_COLOR, 4);
  recI("fog_coord_src", GL_FOG_COORD_SRC);
  // Flat-shaded, lit by the restored light 0, fogged by the per-vertex fog coordinate.
  glNormal3f(0, 0, 1);
  glBegin(GL_QUADS);
  glFogCoordf(0.5f);
  glVertex2f(4, 4);
  glFogCoordf(3.0f);
  glVertex2f(60, 4);
  glFogCoordf(3.5f);
  glVertex2f(60, 60);
  glFogCoordf(1.0f);
  glVertex2f(4, 60);
  glEnd();
  recErr("final_error");
}

// DEPTH_BUFFER_BIT, STENCIL_BUFFER_BIT, ACCUM_BUFFER_BIT and COLOR_BUFFER_BIT (colour mask, clear
// colour, alpha test, blending, logic op, dither). After the pop: clears of each buffer with the
// restored clear values, an accumulation return, and quads through the restored tests and blend.
CONF_CASE(push_pop_buffers, "push-pop accum blend stencil depth", 64, 64) {
  conf::pixelOrtho(64, 64);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glClearDepth(0.5);
  glEnable(GL_STENCIL_TEST);
  glStencilFunc(GL_NOTEQUAL, 1, 0x3f);
  glStencilOp(GL_KEEP, GL_INCR, GL_REPLACE);
  glStencilMask(0x0f);
  glClearStencil(1);
  glClearAccum(0.1f, 0.2f, 0.3f, 0.4f);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_ALPHA_TEST);
  glAlphaFunc(GL_GREATER, 0.25f);
  glColorMask(GL_TRUE, GL_TRUE, GL_FALSE, GL_TRUE);
  glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
  glLogicOp(GL_XOR);
  glDisable(GL_DITHER);
  glPushAttrib(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_FALSE);
  glClearDepth(0.25);
  glDisable(GL_STENCIL_TEST);
  glStencilFunc(GL_ALWAYS, 7, 0xff);
  glStencilOp(GL_ZERO, GL_DECR, GL_INVERT);
  glStencilMask(0xff);
  glClearStencil(5);
  glClearAccum(0.9f, 0.8f, 0.7f, 0.6f);
  glDisable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glBlendEquation(GL_FUNC_SUBTRACT);
  glBlendColor(0.5f, 0.5f, 0.5f, 0.5f);
  glDisable(GL_ALPHA_TEST);
  glAlphaFunc(GL_LESS, 0.75f);
  glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_FALSE);
  glClearColor(1, 1, 1, 1);
  glEnable(GL_COLOR_LOGIC_OP);
  glLogicOp(GL_AND);
  glEnable(GL_DITHER);
  glPopAttrib();
  recErr("error");
  recOn("depth_test", GL_DEPTH_TEST);
  recI("depth_func", GL_DEPTH_FUNC);
  recI("depth_mask", GL_DEPTH_WRITEMASK);
  recF("clear_depth", GL_DEPTH_CLEAR_VALUE);
  recOn("stencil_test", GL_STENCIL_TEST);
  recI("stencil_func", GL_STENCIL_FUNC);
  recI("stencil_ref", GL_STENCIL_REF);
  recI("stencil_value_mask", GL_STENCIL_VALUE_MASK);
  recI("stencil_fail", GL_STENCIL_FAIL);
  recI("stencil_zfail", GL_STENCIL_PASS_DEPTH_FAIL);
  recI("stencil_zpass", GL_STENCIL_PASS_DEPTH_PASS);
  recI("stencil_writemask", GL_STENCIL_WRITEMASK);
  recI("clear_stencil", GL_STENCIL_CLEAR_VALUE);
  recF("clear_accum", GL_ACCUM_CLEAR_VALUE, 4);
  recOn("blend", GL_BLEND);
  recI("blend_src", GL_BLEND_SRC);
  recI("blend_dst", GL_BLEND_DST);
  recI("blend_equation", GL_BLEND_EQUATION);
  recF("blend_color", GL_BLEND_COLOR, 4);
  recOn("alpha_test", GL_ALPHA_TEST);
  recI("alpha_func", GL_ALPHA_TEST_FUNC);
  recF("alpha_ref", GL_ALPHA_TEST_REF);
  recI("color_mask", GL_COLOR_WRITEMASK, 4);
  recF("clear_color", GL_COLOR_CLEAR_VALUE, 4);
  recOn("logic_op", GL_COLOR_LOGIC_OP);
  recI("logic_op_mode", GL_LOGIC_OP_MODE);
  recOn("dither", GL_DITHER);
  recI("draw_buffer", GL_DRAW_BUFFER);
  // Clears with the restored values (colour mask without blue), an accumulation return in the
  // top band, then quads through the restored depth, stencil, alpha and blend state.
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 64, 48);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  glScissor(0, 48, 64, 16);
  glClear(GL_ACCUM_BUFFER_BIT);
  glAccum(GL_RETURN, 1.0f);
  glDisable(GL_SCISSOR_TEST);
  // Cleared depth 0.5 and stencil 1 (write mask 0x0f). Red fails NOTEQUAL 1: nothing.
  glColor4f(1, 0, 0, 0.5f);
  rect(4, 4, 30, 44, 0.0f);
  glDisable(GL_STENCIL_TEST);
  glColor4f(0, 1, 0, 0.75f);
  rect(20, 4, 60, 30, 0.0f);    // depth 0.5 passes LEQUAL: green blended over the clear colour
  glColor4f(0, 0, 1, 0.2f);
  rect(34, 24, 60, 44, -0.5f);  // alpha 0.2 fails GREATER 0.25
  glColor4f(1, 1, 1, 1.0f);
  rect(4, 34, 28, 44, 0.2f);    // depth 0.4
  rect(40, 34, 60, 44, 0.5f);   // depth 0.25
  glColor4f(1, 0, 1, 1.0f);
  rect(8, 36, 60, 40, 0.0f);    // depth 0.5: hidden by both white quads, drawn between them
  recErr("final_error");
}

// VIEWPORT_BIT (viewport, depth range), TRANSFORM_BIT (matrix mode, clip planes and their enables,
// NORMALIZE, RESCALE_NORMAL) and SCISSOR_BIT. The matrices themselves are not pushed by any group:
// a glLoadMatrix inside the push stays. A full-window quad after the pop is cut by the restored
// viewport, clip plane and scissor box.
CONF_CASE(push_pop_viewport_transform_scissor, "push-pop clip scissor viewport", 64, 64) {
  conf::pixelOrtho(64, 64);
  glViewport(4, 6, 56, 50);
  glDepthRange(0.2, 0.7);
  const GLdouble plane0[4] = {1, 0, 0, -16};  // x >= 16 (eye = object here)
  glClipPlane(GL_CLIP_PLANE0, plane0);
  glEnable(GL_CLIP_PLANE0);
  glEnable(GL_NORMALIZE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(2, 10, 50, 44);
  glMatrixMode(GL_PROJECTION);
  glPushAttrib(GL_VIEWPORT_BIT | GL_TRANSFORM_BIT | GL_SCISSOR_BIT);
  glViewport(0, 0, 64, 64);
  glDepthRange(1.0, 0.0);
  glMatrixMode(GL_MODELVIEW);
  glTranslatef(3.0f, 2.0f, 0.0f);  // the modelview matrix is not pushed: stays translated
  const GLdouble plane0b[4] = {0, 1, 0, 0};
  glClipPlane(GL_CLIP_PLANE0, plane0b);
  glDisable(GL_CLIP_PLANE0);
  const GLdouble plane2[4] = {0, -1, 0, 30};
  glClipPlane(GL_CLIP_PLANE2, plane2);
  glEnable(GL_CLIP_PLANE2);
  glDisable(GL_NORMALIZE);
  glEnable(GL_RESCALE_NORMAL);
  glDisable(GL_SCISSOR_TEST);
  glScissor(0, 0, 8, 8);
  glPopAttrib();
  recErr("error");
  recI("viewport", GL_VIEWPORT, 4);
  recF("depth_range", GL_DEPTH_RANGE, 2);
  recI("matrix_mode", GL_MATRIX_MODE);
  GLdouble eq[4];
  for (int p = 0; p < 3; p += 2) {
    glGetClipPlane(GLenum(GL_CLIP_PLANE0 + p), eq);
    for (int i = 0; i < 4; ++i) {
      char k[32];
      std::snprintf(k, sizeof k, "plane%d_%d", p, i);
      conf::record(k, eq[i] + 0.0);
    }
  }
  recOn("clip0", GL_CLIP_PLANE0);
  recOn("clip2", GL_CLIP_PLANE2);
  recOn("normalize", GL_NORMALIZE);
  recOn("rescale_normal", GL_RESCALE_NORMAL);
  recOn("scissor_test", GL_SCISSOR_TEST);
  recI("scissor_box", GL_SCISSOR_BOX, 4);
  GLfloat mv[16];
  glGetFloatv(GL_MODELVIEW_MATRIX, mv);
  conf::record("modelview_tx", mv[12]);
  conf::record("modelview_ty", mv[13]);
  // The restored matrix mode is PROJECTION: this reloads the projection, not the modelview.
  glLoadIdentity();
  glOrtho(0, 64, 0, 64, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glBegin(GL_QUADS);  // a depth ramp, so the depth range shows in the stored depth (read below)
  glColor3f(1, 0.5f, 0);
  glVertex3f(0, 0, -1);
  glColor3f(0, 0.5f, 1);
  glVertex3f(64, 0, -1);
  glColor3f(0, 1, 0.5f);
  glVertex3f(64, 64, 1);
  glColor3f(1, 1, 1);
  glVertex3f(0, 64, 1);
  glEnd();
  GLuint d[3] = {};
  glReadPixels(20, 12, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &d[0]);
  glReadPixels(30, 30, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &d[1]);
  glReadPixels(40, 50, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &d[2]);
  conf::record("depth_a", d[0] >> 8);
  conf::record("depth_b", d[1] >> 8);
  conf::record("depth_c", d[2] >> 8);
  recErr("final_error");
}

// ENABLE_BIT holds every enable of the server (table 6.x entries with "enable" in the attribute
// column), including the texture targets and TEXTURE_GEN_x of each unit, the clip planes, the
// evaluator maps and AUTO_NORMAL, line stipple, polygon offset, sprites; but none of the values
// those enables switch (depth function, blend factors, the current colour) and no client state
// (the vertex array enables). A glEvalMesh1 after the pop draws only because MAP1_VERTEX_3 came
// back; the blended quad uses the restored BLEND with the blend function changed inside the push.
CONF_CASE(push_pop_enable_bit, "push-pop eval blend", 64, 64) {
  conf::pixelOrtho(64, 64);
  const GLfloat ctrl[3][3] = {{4, 8, 0}, {32, 62, 0}, {60, 8, 0}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 3, &ctrl[0][0]);
  glMapGrid1f(16, 0, 1);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ZERO);
  glDepthFunc(GL_ALWAYS);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_NORMALIZE);
  glEnable(GL_CLIP_PLANE1);
  glEnable(GL_LINE_STIPPLE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glActiveTexture(GL_TEXTURE1);
  glEnable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_1D);
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_TEXTURE_3D);
  glColor3f(0.25f, 0.5f, 0.75f);
  glPushAttrib(GL_ENABLE_BIT);
  glDisable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP2_COLOR_4);
  glEnable(GL_MAP1_TEXTURE_COORD_2);
  glDisable(GL_AUTO_NORMAL);
  glDisable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE);  // not in ENABLE_BIT
  glDepthFunc(GL_NEVER);              // not in ENABLE_BIT
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_NORMALIZE);
  glEnable(GL_RESCALE_NORMAL);
  glDisable(GL_CLIP_PLANE1);
  glEnable(GL_CLIP_PLANE4);
  glDisable(GL_LINE_STIPPLE);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glEnable(GL_POLYGON_OFFSET_LINE);
  // COLOR_SUM (and LIGHTi) are left alone: the reference's ENABLE_BIT does not restore them
  // (AttribStack.h).
  glEnable(GL_CULL_FACE);
  glEnable(GL_ALPHA_TEST);
  glEnable(GL_STENCIL_TEST);
  glEnable(GL_FOG);
  glEnable(GL_LIGHTING);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_SCISSOR_TEST);
  glDisable(GL_DITHER);
  glEnable(GL_COLOR_LOGIC_OP);
  glEnable(GL_POINT_SMOOTH);
  glEnable(GL_LINE_SMOOTH);
  glEnable(GL_POLYGON_SMOOTH);
  glEnable(GL_POLYGON_STIPPLE);
  glEnable(GL_SAMPLE_COVERAGE);
  glActiveTexture(GL_TEXTURE1);
  glDisable(GL_TEXTURE_GEN_S);
  glEnable(GL_TEXTURE_GEN_Q);
  glDisable(GL_TEXTURE_1D);
  glEnable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_TEXTURE_3D);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glEnableClientState(GL_VERTEX_ARRAY);  // client state: not in ENABLE_BIT
  glColor3f(1, 1, 1);                    // current state: not in ENABLE_BIT
  glPopAttrib();
  recErr("error");
  const struct {
    const char* key;
    GLenum cap;
  } caps[] = {{"map1_vertex3", GL_MAP1_VERTEX_3}, {"map2_color4", GL_MAP2_COLOR_4},
              {"map1_tex2", GL_MAP1_TEXTURE_COORD_2}, {"auto_normal", GL_AUTO_NORMAL},
              {"blend", GL_BLEND}, {"depth_test", GL_DEPTH_TEST}, {"normalize", GL_NORMALIZE},
              {"rescale_normal", GL_RESCALE_NORMAL}, {"clip1", GL_CLIP_PLANE1}, {"clip4", GL_CLIP_PLANE4},
              {"line_stipple", GL_LINE_STIPPLE}, {"offset_fill", GL_POLYGON_OFFSET_FILL},
              {"offset_line", GL_POLYGON_OFFSET_LINE}, {"color_sum", GL_COLOR_SUM},
              {"cull", GL_CULL_FACE}, {"alpha_test", GL_ALPHA_TEST}, {"stencil", GL_STENCIL_TEST},
              {"fog", GL_FOG}, {"lighting", GL_LIGHTING}, {"color_material", GL_COLOR_MATERIAL},
              {"scissor", GL_SCISSOR_TEST}, {"dither", GL_DITHER}, {"logic_op", GL_COLOR_LOGIC_OP},
              {"point_smooth", GL_POINT_SMOOTH}, {"line_smooth", GL_LINE_SMOOTH},
              {"polygon_smooth", GL_POLYGON_SMOOTH}, {"polygon_stipple", GL_POLYGON_STIPPLE},
              {"sample_coverage", GL_SAMPLE_COVERAGE}, {"tex3d_unit0", GL_TEXTURE_3D},
              {"cube_unit0", GL_TEXTURE_CUBE_MAP}, {"vertex_array", GL_VERTEX_ARRAY}};
  for (const auto& c : caps) recOn(c.key, c.cap);
  glActiveTexture(GL_TEXTURE1);
  recOn("gen_s_unit1", GL_TEXTURE_GEN_S);
  recOn("gen_q_unit1", GL_TEXTURE_GEN_Q);
  recOn("tex1d_unit1", GL_TEXTURE_1D);
  recOn("tex2d_unit1", GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0);
  recI("blend_src", GL_BLEND_SRC);
  recI("blend_dst", GL_BLEND_DST);
  recI("depth_func", GL_DEPTH_FUNC);
  recF("color", GL_CURRENT_COLOR, 4);
  // Draw with only what this picture needs left on. The restored DEPTH_TEST with the NEVER
  // set inside the push would reject everything: ALWAYS.
  glDepthFunc(GL_ALWAYS);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_CLIP_PLANE1);
  glDisable(GL_TEXTURE_3D);
  glDisable(GL_LINE_STIPPLE);
  glActiveTexture(GL_TEXTURE1);
  glDisable(GL_TEXTURE_GEN_S);
  glDisable(GL_TEXTURE_1D);
  glActiveTexture(GL_TEXTURE0);
  glEvalMesh1(GL_LINE, 0, 16);  // MAP1_VERTEX_3 restored: the curve, white (current colour)
  glColor4f(0.8f, 0.4f, 0.2f, 0.5f);
  rect(8, 40, 56, 56);  // BLEND restored with SRC_ALPHA, ONE
  recErr("final_error");
}

// TEXTURE_BIT: per unit the enables, the environment, texgen, and the binding of each target
// with the bound objects' parameters; the active unit. Not held: the texture images (a glTexImage
// inside the push stays) and the parameters of an object not bound at the push. Two units are
// drawn after the pop with the restored bindings, parameters and environments.
CONF_CASE(push_pop_texture, "push-pop multitexture tex-env", 64, 64) {
  conf::pixelOrtho(64, 64);
  GLuint t[3];
  glGenTextures(3, t);
  const GLubyte imgA[4 * 4] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
  const GLubyte imgB[4 * 4] = {255, 255, 255, 255, 64, 64, 64, 255, 128, 128, 128, 255, 32, 200, 32, 255};
  const GLubyte imgC[4 * 4] = {0, 128, 255, 255, 255, 128, 0, 255, 90, 90, 90, 255, 10, 20, 30, 255};
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, t[0]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, imgA);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, t[1]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, imgB);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  const GLfloat envColor[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColor);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  const GLfloat planeS[4] = {1.0f / 64, 0, 0, 0};
  glTexGenfv(GL_S, GL_OBJECT_PLANE, planeS);
  glEnable(GL_TEXTURE_GEN_S);
  glBindTexture(GL_TEXTURE_2D, t[2]);  // C: not bound at the push, its parameters are not saved
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, imgC);
  glBindTexture(GL_TEXTURE_2D, t[1]);
  glPushAttrib(GL_TEXTURE_BIT);
  glActiveTexture(GL_TEXTURE0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);  // A's parameter: restored
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  const GLfloat border[4] = {1, 0, 1, 1};
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  const GLubyte imgA2[4 * 4] = {0, 0, 0, 255, 255, 255, 255, 255, 255, 0, 255, 255, 0, 255, 255, 255};
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, imgA2);  // stays
  glBindTexture(GL_TEXTURE_2D, t[2]);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // C's: not restored
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glDisable(GL_TEXTURE_2D);
  glEnable(GL_TEXTURE_1D);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, 0);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
  const GLfloat envColor2[4] = {1, 1, 1, 1};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envColor2);
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.5f);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
  const GLfloat planeS2[4] = {0, 1, 0, 0};
  glTexGenfv(GL_S, GL_OBJECT_PLANE, planeS2);
  glDisable(GL_TEXTURE_GEN_S);
  glMatrixMode(GL_TEXTURE);  // the texture matrix is not in TEXTURE_BIT: stays scaled
  glScalef(2.0f, 1.0f, 1.0f);
  glMatrixMode(GL_MODELVIEW);
  glActiveTexture(GL_TEXTURE0);
  glPopAttrib();
  recErr("error");
  recI("active_texture", GL_ACTIVE_TEXTURE);
  for (int u = 0; u < 2; ++u) {
    glActiveTexture(GLenum(GL_TEXTURE0 + u));
    char k[48];
    GLint b = -1;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
    std::snprintf(k, sizeof k, "unit%d_binding_index", u);
    conf::record(k, b == GLint(t[0]) ? 0 : b == GLint(t[1]) ? 1 : b == GLint(t[2]) ? 2 : -1);
    std::snprintf(k, sizeof k, "unit%d_tex2d", u);
    recOn(k, GL_TEXTURE_2D);
    std::snprintf(k, sizeof k, "unit%d_tex1d", u);
    recOn(k, GL_TEXTURE_1D);
    std::snprintf(k, sizeof k, "unit%d_gen_s", u);
    recOn(k, GL_TEXTURE_GEN_S);
    GLint e = 0;
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &e);
    std::snprintf(k, sizeof k, "unit%d_env_mode", u);
    conf::record(k, e);
    GLfloat c[4];
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
    std::snprintf(k, sizeof k, "unit%d_env_color", u);
    recVec(k, c, 4);
    glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, c);
    std::snprintf(k, sizeof k, "unit%d_lod_bias", u);
    recVec(k, c, 1);
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &e);
    std::snprintf(k, sizeof k, "unit%d_gen_mode", u);
    conf::record(k, e);
    glGetTexGenfv(GL_S, GL_OBJECT_PLANE, c);
    std::snprintf(k, sizeof k, "unit%d_obj_plane", u);
    recVec(k, c, 4);
    GLfloat m[16];
    glGetFloatv(GL_TEXTURE_MATRIX, m);
    std::snprintf(k, sizeof k, "unit%d_texmatrix_sx", u);
    conf::record(k, m[0]);
  }
  glActiveTexture(GL_TEXTURE0);
  for (int i = 0; i < 3; ++i) {
    glBindTexture(GL_TEXTURE_2D, t[i]);
    GLint p[3];
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, &p[0]);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, &p[1]);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &p[2]);
    GLfloat bc[4];
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
    char k[48];
    std::snprintf(k, sizeof k, "tex%d_min", i);
    conf::record(k, p[0]);
    std::snprintf(k, sizeof k, "tex%d_mag", i);
    conf::record(k, p[1]);
    std::snprintf(k, sizeof k, "tex%d_wrap_s", i);
    conf::record(k, p[2]);
    std::snprintf(k, sizeof k, "tex%d_border", i);
    recVec(k, bc, 4);
  }
  glBindTexture(GL_TEXTURE_2D, t[0]);
  // Unit 0: A (its new image, nearest) modulating the colour; unit 1: B added, s from texgen.
  glActiveTexture(GL_TEXTURE1);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glActiveTexture(GL_TEXTURE0);
  glColor3f(0.75f, 0.75f, 0.75f);
  texRect(4, 4, 60, 60);
  recErr("final_error");
}

// EVAL_BIT (map enables, AUTO_NORMAL, both grids; not the maps' control points) and
// MULTISAMPLE_BIT (the MULTISAMPLE and SAMPLE_* enables and the coverage value and invert). A
// glEvalMesh1 after the pop uses the restored grid over the map set inside the push.
CONF_CASE(push_pop_eval_multisample, "push-pop eval", 64, 64) {
  conf::pixelOrtho(64, 64);
  const GLfloat ctrl[3][3] = {{4, 4, 0}, {32, 70, 0}, {60, 4, 0}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 3, &ctrl[0][0]);
  glMapGrid1f(12, 0.0f, 1.0f);
  glMapGrid2f(5, 0.0f, 0.5f, 7, 0.25f, 1.0f);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_AUTO_NORMAL);
  glSampleCoverage(0.75f, GL_TRUE);
  glEnable(GL_SAMPLE_ALPHA_TO_ONE);
  glPushAttrib(GL_EVAL_BIT | GL_MULTISAMPLE_BIT);
  glMapGrid1f(3, 0.0f, 0.5f);
  glMapGrid2f(2, 1.0f, 0.0f, 3, 0.0f, 2.0f);
  glDisable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP2_VERTEX_4);
  glDisable(GL_AUTO_NORMAL);
  const GLfloat ctrl2[3][3] = {{4, 60, 0}, {32, 0, 0}, {60, 60, 0}};
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 3, &ctrl2[0][0]);  // the map is not in EVAL_BIT: stays
  glSampleCoverage(0.25f, GL_FALSE);
  glDisable(GL_SAMPLE_ALPHA_TO_ONE);
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glDisable(GL_MULTISAMPLE);
  glEnable(GL_SAMPLE_COVERAGE);
  glPopAttrib();
  recErr("error");
  recI("grid1_segments", GL_MAP1_GRID_SEGMENTS);
  recF("grid1_domain", GL_MAP1_GRID_DOMAIN, 2);
  recI("grid2_segments", GL_MAP2_GRID_SEGMENTS, 2);
  recF("grid2_domain", GL_MAP2_GRID_DOMAIN, 4);
  recOn("map1_vertex3", GL_MAP1_VERTEX_3);
  recOn("map2_vertex4", GL_MAP2_VERTEX_4);
  recOn("auto_normal", GL_AUTO_NORMAL);
  GLfloat pts[9];
  glGetMapfv(GL_MAP1_VERTEX_3, GL_COEFF, pts);
  recVec("map1_coeff", pts, 9);
  recOn("multisample", GL_MULTISAMPLE);
  recOn("alpha_to_coverage", GL_SAMPLE_ALPHA_TO_COVERAGE);
  recOn("alpha_to_one", GL_SAMPLE_ALPHA_TO_ONE);
  recOn("sample_coverage", GL_SAMPLE_COVERAGE);
  recF("coverage_value", GL_SAMPLE_COVERAGE_VALUE);
  recI("coverage_invert", GL_SAMPLE_COVERAGE_INVERT);
  glColor3f(1, 0.8f, 0.2f);
  glEvalMesh1(GL_LINE, 0, 12);  // the inverted arch, 12 segments
  glColor3f(0.2f, 0.8f, 1);
  glEvalMesh1(GL_POINT, 0, 12);
  recErr("final_error");
}

// ALL_ATTRIB_BITS and nesting: each level restores only what its own push saved; the stack
// depth (queried limit) with STACK_OVERFLOW and STACK_UNDERFLOW, which change nothing, and
// INVALID_OPERATION between glBegin and glEnd. Quads drawn between the pops show each level.
CONF_CASE(push_pop_all_nested_errors, "push-pop state", 64, 64) {
  conf::pixelOrtho(64, 64);
  GLint maxDepth = 0;
  glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH, &maxDepth);
  conf::record("max_depth", maxDepth);
  recI("depth_0", GL_ATTRIB_STACK_DEPTH);
  glPopAttrib();
  recErr("underflow_empty");
  glColor3f(1, 0, 0);
  glEnable(GL_DEPTH_TEST);
  glPushAttrib(GL_ALL_ATTRIB_BITS);  // level 1
  glColor3f(0, 1, 0);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glLineWidth(4);
  glViewport(10, 10, 20, 20);
  glPushAttrib(GL_CURRENT_BIT);  // level 2: only the colour
  glColor3f(0, 0, 1);
  glDisable(GL_BLEND);
  glPushAttrib(GL_COLOR_BUFFER_BIT);  // level 3
  glEnable(GL_BLEND);
  glColorMask(GL_FALSE, GL_TRUE, GL_TRUE, GL_TRUE);
  recI("depth_3", GL_ATTRIB_STACK_DEPTH);
  glPopAttrib();  // level 3 gone: blend off again, mask back
  recOn("l3_blend", GL_BLEND);
  recI("l3_mask", GL_COLOR_WRITEMASK, 4);
  recF("l3_color", GL_CURRENT_COLOR, 4);
  glPopAttrib();  // level 2 gone: green, blend still off (CURRENT_BIT does not hold it)
  recOn("l2_blend", GL_BLEND);
  recF("l2_color", GL_CURRENT_COLOR, 4);
  recI("l2_viewport", GL_VIEWPORT, 4);
  conf::pixelOrtho(64, 64);
  rect(0, 0, 64, 64);  // green, in the 20x20 viewport, no blending
  glPopAttrib();  // level 1 gone: red, depth test on, full viewport, line width 1
  recF("l1_color", GL_CURRENT_COLOR, 4);
  recOn("l1_depth_test", GL_DEPTH_TEST);
  recOn("l1_blend", GL_BLEND);
  recF("l1_line_width", GL_LINE_WIDTH);
  recI("l1_viewport", GL_VIEWPORT, 4);
  recI("depth_after", GL_ATTRIB_STACK_DEPTH);
  recErr("nested_error");
  rect(40, 40, 60, 60, 0.5f);  // red, depth tested
  // Fill the stack to its queried depth; one push more overflows and saves nothing.
  for (int i = 0; i < maxDepth; ++i) glPushAttrib(GL_CURRENT_BIT);
  recErr("fill_error");
  recI("depth_full", GL_ATTRIB_STACK_DEPTH);
  glColor3f(1, 1, 0);
  glPushAttrib(GL_CURRENT_BIT);
  recErr("overflow");
  recI("depth_overflow", GL_ATTRIB_STACK_DEPTH);
  glColor3f(0, 1, 1);
  glPopAttrib();  // the top saved red, not yellow: the overflowing push saved nothing
  recF("after_overflow_pop", GL_CURRENT_COLOR, 4);
  for (int i = 1; i < maxDepth; ++i) glPopAttrib();
  recErr("drain_error");
  glPopAttrib();
  recErr("underflow");
  recI("depth_end", GL_ATTRIB_STACK_DEPTH);
  // Between glBegin and glEnd both are INVALID_OPERATION (§2.6.3) and change nothing.
  glBegin(GL_TRIANGLES);
  glPushAttrib(GL_CURRENT_BIT);
  glEnd();
  recErr("push_in_begin");
  recI("depth_after_begin", GL_ATTRIB_STACK_DEPTH);
  glBegin(GL_TRIANGLES);
  glPopAttrib();
  glEnd();
  recErr("pop_in_begin");
  glColor3f(1, 0, 1);
  rect(4, 44, 24, 60, 0.0f);
}

// glPushClientAttrib: CLIENT_PIXEL_STORE_BIT (pack and unpack modes), CLIENT_VERTEX_ARRAY_BIT
// (array enables, pointers, strides, the client active unit, the ARRAY_BUFFER binding) and
// CLIENT_ALL_ATTRIB_BITS; a PIXEL_STORE-only push does not restore arrays; the queried depth
// with STACK_OVERFLOW / STACK_UNDERFLOW. glDrawArrays and glDrawPixels after the pops use the
// restored arrays and unpack modes.
CONF_CASE(push_pop_client_attrib, "push-pop arrays draw-pixels", 64, 64) {
  conf::pixelOrtho(64, 64);
  static const GLfloat posA[] = {4, 4, 30, 4, 30, 30, 4, 30};
  static const GLubyte colA[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
  static const GLfloat posB[] = {40, 40, 60, 40, 60, 60, 40, 60};
  glVertexPointer(2, GL_FLOAT, 0, posA);
  glColorPointer(4, GL_UNSIGNED_BYTE, 0, colA);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glClientActiveTexture(GL_TEXTURE1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 6);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
  glPixelStorei(GL_PACK_ALIGNMENT, 2);
  glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
  GLint maxDepth = 0;
  glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, &maxDepth);
  conf::record("max_depth", maxDepth);
  GLuint buf = 0;
  glGenBuffers(1, &buf);
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  recI("depth_1", GL_CLIENT_ATTRIB_STACK_DEPTH);
  glBindBuffer(GL_ARRAY_BUFFER, buf);
  glBufferData(GL_ARRAY_BUFFER, sizeof posB, posB, GL_STATIC_DRAW);
  glVertexPointer(3, GL_FLOAT, 12, nullptr);
  glDisableClientState(GL_COLOR_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glClientActiveTexture(GL_TEXTURE0);
  glEnableClientState(GL_TEXTURE_COORD_ARRAY);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_TRUE);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 9);
  glPixelStorei(GL_PACK_LSB_FIRST, GL_FALSE);
  glPopClientAttrib();
  recErr("error");
  recI("unpack_alignment", GL_UNPACK_ALIGNMENT);
  recI("unpack_row_length", GL_UNPACK_ROW_LENGTH);
  recI("unpack_skip_pixels", GL_UNPACK_SKIP_PIXELS);
  recI("unpack_skip_rows", GL_UNPACK_SKIP_ROWS);
  recI("unpack_swap", GL_UNPACK_SWAP_BYTES);
  recI("pack_alignment", GL_PACK_ALIGNMENT);
  recI("pack_row_length", GL_PACK_ROW_LENGTH);
  recI("pack_lsb", GL_PACK_LSB_FIRST);
  recOn("vertex_array", GL_VERTEX_ARRAY);
  recOn("color_array", GL_COLOR_ARRAY);
  recOn("normal_array", GL_NORMAL_ARRAY);
  recI("vertex_size", GL_VERTEX_ARRAY_SIZE);
  recI("vertex_stride", GL_VERTEX_ARRAY_STRIDE);
  recI("array_buffer_is_zero", GL_ARRAY_BUFFER_BINDING);
  recI("client_active", GL_CLIENT_ACTIVE_TEXTURE);
  GLvoid* p = nullptr;
  glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
  conf::record("vertex_pointer_is_a", p == posA);
  recOn("texcoord_array_unit1", GL_TEXTURE_COORD_ARRAY);
  glClientActiveTexture(GL_TEXTURE0);
  recOn("texcoord_array_unit0", GL_TEXTURE_COORD_ARRAY);
  glClientActiveTexture(GL_TEXTURE1);
  // A PIXEL_STORE-only push: the vertex array changes inside it stay after the pop.
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glDisableClientState(GL_COLOR_ARRAY);
  glPopClientAttrib();
  recI("ps_unpack_alignment", GL_UNPACK_ALIGNMENT);
  recOn("ps_color_array", GL_COLOR_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glDrawArrays(GL_QUADS, 0, 4);  // restored arrays: the colour square at bottom left
  // The restored unpack modes pick a 3x3 block out of a 6-wide image.
  GLubyte img[6 * 5 * 3];
  for (int i = 0; i < 6 * 5 * 3; ++i) img[i] = GLubyte(i * 9);
  glDisableClientState(GL_COLOR_ARRAY);
  glRasterPos2i(40, 8);
  glPixelZoom(4, 4);
  glDrawPixels(3, 3, GL_RGB, GL_UNSIGNED_BYTE, img);
  glPixelZoom(1, 1);
  // Depth: fill to the queried limit, overflow, drain, underflow.
  for (int i = 0; i < maxDepth; ++i) glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  recErr("fill_error");
  recI("depth_full", GL_CLIENT_ATTRIB_STACK_DEPTH);
  glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
  recErr("overflow");
  for (int i = 0; i < maxDepth; ++i) glPopClientAttrib();
  recErr("drain_error");
  glPopClientAttrib();
  recErr("underflow");
  recI("depth_end", GL_CLIENT_ATTRIB_STACK_DEPTH);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDeleteBuffers(1, &buf);
}

// Display lists (§5.4): glPushAttrib / glPopAttrib are compiled (GL_COMPILE does not execute
// them), glPushClientAttrib / glPopClientAttrib are executed at once and not compiled. A list
// may push without popping: the stack depth after glCallList shows it, and a pop from a list on
// an empty stack is STACK_UNDERFLOW when the list executes.
CONF_CASE(push_pop_display_list, "push-pop display-lists", 64, 64) {
  conf::pixelOrtho(64, 64);
  const GLuint l = glGenLists(3);
  glNewList(l, GL_COMPILE);
  glPushAttrib(GL_CURRENT_BIT | GL_ENABLE_BIT);
  glColor3f(0, 1, 0);
  glEnable(GL_BLEND);
  rect(4, 4, 28, 28);
  glPopAttrib();
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);  // runs now, not compiled
  glEndList();
  recI("compile_attrib_depth", GL_ATTRIB_STACK_DEPTH);
  recI("compile_client_depth", GL_CLIENT_ATTRIB_STACK_DEPTH);
  recErr("compile_error");
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glNewList(l + 1, GL_COMPILE);
  glPopClientAttrib();  // runs now: unpack alignment back to 4
  glPushAttrib(GL_COLOR_BUFFER_BIT);  // compiled; left pushed by the list
  glBlendFunc(GL_ONE, GL_ONE);
  glEnable(GL_BLEND);
  glEndList();
  recI("compile2_client_depth", GL_CLIENT_ATTRIB_STACK_DEPTH);
  recI("compile2_unpack_alignment", GL_UNPACK_ALIGNMENT);
  recOn("compile2_blend", GL_BLEND);
  glNewList(l + 2, GL_COMPILE);
  glPopAttrib();
  glEndList();
  glColor3f(1, 0, 0);
  glCallList(l);  // green square, then red and no blending again
  recF("after_list_color", GL_CURRENT_COLOR, 4);
  recOn("after_list_blend", GL_BLEND);
  recI("after_list_depth", GL_ATTRIB_STACK_DEPTH);
  rect(34, 4, 60, 28);  // red
  glCallList(l + 1);  // pushes COLOR_BUFFER_BIT and turns additive blending on
  recI("after_list2_depth", GL_ATTRIB_STACK_DEPTH);
  recOn("after_list2_blend", GL_BLEND);
  glColor3f(0, 0, 0.75f);
  rect(20, 20, 44, 44);  // blue added over red / green / the sentinel
  glCallList(l + 2);  // the pop from a list
  recI("after_list3_depth", GL_ATTRIB_STACK_DEPTH);
  recOn("after_list3_blend", GL_BLEND);
  recI("after_list3_blend_dst", GL_BLEND_DST);
  glCallList(l + 2);  // nothing left to pop
  recErr("list_underflow");
  // GL_COMPILE_AND_EXECUTE runs the push as it records it. (ENABLE_BIT, not CURRENT_BIT: after
  // such a push the reference draws with the colour set before the pop, though glGet reports
  // the restored one; AttribStack.h.)
  glNewList(l + 2, GL_COMPILE_AND_EXECUTE);
  glPushAttrib(GL_ENABLE_BIT);
  glEndList();
  recI("compile_execute_depth", GL_ATTRIB_STACK_DEPTH);
  glEnable(GL_BLEND);
  glPopAttrib();
  recOn("compile_execute_blend", GL_BLEND);
  rect(24, 48, 40, 60);  // blue, not blended
  recErr("final_error");
}

// TEXTURE_BIT with the other targets and object parameters: a 3D binding on unit 1 and a cube
// map binding on unit 2, the LOD range, base and max level, priority, GENERATE_MIPMAP, wrap R,
// compare mode and depth mode of the bound objects; a texture deleted between push and pop is
// bound again by name with its saved parameters (the reference makes it a new, empty object).
CONF_CASE(push_pop_texture_objects, "push-pop tex-cube tex-state", 64, 64) {
  conf::pixelOrtho(64, 64);
  GLuint t[4];
  glGenTextures(4, t);
  GLubyte texels[2 * 2 * 2 * 4];
  for (int i = 0; i < 32; ++i) texels[i] = GLubyte(i * 8 + 3);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_3D, t[0]);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glTexParameterf(GL_TEXTURE_3D, GL_TEXTURE_MIN_LOD, -2.0f);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, 3);
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_CUBE_MAP, t[1]);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameterf(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_PRIORITY, 0.25f);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, t[2]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 5.0f);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  glPushAttrib(GL_TEXTURE_BIT);
  glActiveTexture(GL_TEXTURE1);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT);
  glTexParameterf(GL_TEXTURE_3D, GL_TEXTURE_MIN_LOD, 1.0f);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, 7);
  glBindTexture(GL_TEXTURE_3D, t[3]);
  glActiveTexture(GL_TEXTURE2);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameterf(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_PRIORITY, 0.75f);
  glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
  glActiveTexture(GL_TEXTURE0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
  glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 2.0f);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
  glDeleteTextures(1, &t[1]);  // the cube map bound on unit 2 at the push
  conf::record("cube_deleted_is_texture", glIsTexture(t[1]));
  glPopAttrib();
  recErr("error");
  conf::record("cube_after_pop_is_texture", glIsTexture(t[1]));
  GLint v = -1;
  GLfloat f = -1;
  glActiveTexture(GL_TEXTURE1);
  glGetIntegerv(GL_TEXTURE_BINDING_3D, &v);
  conf::record("unit1_binding_3d_is_t0", v == GLint(t[0]));
  glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, &v);
  conf::record("t0_wrap_r", v);
  glGetTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_MIN_LOD, &f);
  conf::record("t0_min_lod", f);
  glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, &v);
  conf::record("t0_max_level", v);
  glBindTexture(GL_TEXTURE_3D, t[3]);
  glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, &v);
  conf::record("t3_max_level", v);  // bound only inside the push: untouched by the pop
  glBindTexture(GL_TEXTURE_3D, t[0]);
  glActiveTexture(GL_TEXTURE2);
  glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v);
  conf::record("unit2_binding_cube_is_t1", v == GLint(t[1]));
  glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, &v);
  conf::record("t1_mag", v);
  glGetTexParameterfv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_PRIORITY, &f);
  conf::record("t1_priority", f);
  glActiveTexture(GL_TEXTURE0);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, &v);
  conf::record("t2_base_level", v);
  glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, &f);
  conf::record("t2_max_lod", f);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, &v);
  conf::record("t2_generate_mipmap", v);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &v);
  conf::record("t2_compare_mode", v);
  glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &v);
  conf::record("t2_depth_mode", v);
  // BASE_LEVEL back to 0 keeps the 2x2 image complete: drawn nearest, replaced.
  texRect(8, 8, 56, 56);
  recErr("final_error");
  glDeleteTextures(4, t);
}

// Bad use of the client stack: glPushClientAttrib / glPopClientAttrib between glBegin and glEnd
// are INVALID_OPERATION and change nothing; a push of mask 0 (client or server) still takes a
// level; pops met while compiling a list run at once (§5.4), so the third of three on a stack of
// two is STACK_UNDERFLOW at compile time, while a compiled glPopAttrib raises nothing until run.
CONF_CASE(push_pop_client_errors, "push-pop state display-lists", 8, 8) {
  glBegin(GL_TRIANGLES);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glEnd();
  recErr("push_in_begin");
  recI("depth_after_push_in_begin", GL_CLIENT_ATTRIB_STACK_DEPTH);
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glBegin(GL_TRIANGLES);
  glPopClientAttrib();
  glEnd();
  recErr("pop_in_begin");
  recI("depth_after_pop_in_begin", GL_CLIENT_ATTRIB_STACK_DEPTH);
  glPushClientAttrib(0);
  recErr("push_zero_error");
  recI("depth_after_push_zero", GL_CLIENT_ATTRIB_STACK_DEPTH);
  glPushAttrib(0);
  recErr("push_attrib_zero_error");
  recI("attrib_depth_after_push_zero", GL_ATTRIB_STACK_DEPTH);
  glPopAttrib();
  recI("attrib_depth_after_pop", GL_ATTRIB_STACK_DEPTH);
  const GLuint l = glGenLists(1);
  glNewList(l, GL_COMPILE);
  glPopAttrib();  // compiled: no error yet
  glEndList();
  recErr("compile_pop_attrib");
  glNewList(l, GL_COMPILE);
  glPopClientAttrib();
  glPopClientAttrib();
  glPopClientAttrib();  // executed now, on an empty stack
  glEndList();
  recErr("compile_pop_client");
  recI("client_depth_end", GL_CLIENT_ATTRIB_STACK_DEPTH);
  glCallList(l);  // the list was recompiled without the client pops: it holds nothing
  recErr("call_after_recompile");
}
