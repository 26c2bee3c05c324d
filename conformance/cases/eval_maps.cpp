// conformance/cases/eval_maps.cpp — evaluators (GL 1.5 §5.1): Bézier curves and surfaces with
// evaluated texture coordinates, colours and normals, AUTO_NORMAL on polynomial and rational
// patches, glEvalMesh2 in FILL mode over whole and partial grids, glEvalCoord/glEvalPoint
// mixed with plain vertices inside glBegin/glEnd (the evaluated values must not become current),
// and the state queries. Curves are drawn as triangle fans so they rasterize as triangles.
#include "Case.h"

namespace {

void evalTexture() {
  static unsigned char img[16 * 16 * 4];
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      unsigned char* p = &img[(y * 16 + x) * 4];
      p[0] = (unsigned char)(x * 15 + 25);
      p[1] = (unsigned char)(((x ^ y) & 1) ? 210 : 70);
      p[2] = (unsigned char)(y * 15 + 25);
      p[3] = 255;
    }
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

void camera() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.6, 0.6, -0.6, 0.6, 1, 30);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
}

void light() {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const float pos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  const float spec[4] = {0.6f, 0.6f, 0.6f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
}

// A bicubic patch: a 4x4 net over [-1, 1]² with a bump, u along x and v along y.
void bumpNet(float net[4][4][3]) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      net[i][j][0] = -1.0f + 2.0f * float(i) / 3.0f;
      net[i][j][1] = -1.0f + 2.0f * float(j) / 3.0f;
      net[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 1.2f : (i + j) % 3 == 0 ? -0.3f : 0.1f;
    }
}

const float kTexNet[2][2][2] = {{{0, 0}, {0, 1}}, {{1, 0}, {1, 1}}};

}  // namespace

// A cubic curve as a fan from a plain vertex: each evaluated point carries its evaluated colour
// and texture coordinate; the centre takes the current ones, which evaluation leaves alone.
// The current colour is given with four components: after glColor3f, the reference's vertices
// following an evaluated COLOR_4 get garbled colours (measured: alpha 0.74-0.99 and green/blue
// off by up to 67 along the fan's last edge; the spec and we keep the current colour).
CONF_CASE(eval_curve_fan_color_texcoord, "evaluators texture", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);
  evalTexture();
  const float curve[4][3] = {{-0.9f, -0.6f, 0}, {-0.5f, 1.4f, 0}, {0.4f, -1.2f, 0}, {0.9f, 0.7f, 0}};
  const float colors[3][4] = {{1, 0.2f, 0.2f, 1}, {0.2f, 1, 0.3f, 1}, {0.3f, 0.4f, 1, 1}};
  const float tex[3][2] = {{0, 0}, {1.5f, 0.5f}, {0.2f, 1.0f}};
  glMap1f(GL_MAP1_VERTEX_3, 0.25f, 1.75f, 3, 4, &curve[0][0]);
  glMap1f(GL_MAP1_COLOR_4, 0.25f, 1.75f, 4, 3, &colors[0][0]);
  glMap1f(GL_MAP1_TEXTURE_COORD_2, 0.25f, 1.75f, 2, 3, &tex[0][0]);
  glEnable(GL_MAP1_VERTEX_3);
  glEnable(GL_MAP1_COLOR_4);
  glEnable(GL_MAP1_TEXTURE_COORD_2);
  glColor4f(0.9f, 0.9f, 0.5f, 1.0f);
  glTexCoord2f(0.5f, 0.5f);
  glBegin(GL_TRIANGLE_FAN);
  glVertex2f(0.05f, -0.95f);
  for (int i = 0; i <= 24; ++i) glEvalCoord1f(0.25f + 1.5f * float(i) / 24.0f);
  glVertex2f(0.1f, -0.9f);  // after evaluations: still the current colour and coordinate
  glEnd();
}

// glEvalPoint1 over a grid, mixed with plain vertices: a triangle strip between the curve and
// a straight line, the curve's points from glMapGrid1d.
CONF_CASE(eval_curve_strip_evalpoint, "evaluators", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);
  const double curve[5][4] = {{-0.9, 0.2, 0, 1}, {-0.4, 0.9, 0, 1}, {0, -0.2, 0, 0.5}, {0.5, 0.9, 0, 1},
                              {0.9, 0.1, 0, 1}};
  glMap1d(GL_MAP1_VERTEX_4, -1.0, 3.0, 4, 5, &curve[0][0]);
  glEnable(GL_MAP1_VERTEX_4);
  glMapGrid1d(20, -1.0, 3.0);
  glShadeModel(GL_SMOOTH);
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i <= 20; ++i) {
    glColor3f(float(i) / 20.0f, 0.5f, 1.0f - float(i) / 20.0f);
    glEvalPoint1(i);
    glVertex2f(-0.9f + 1.8f * float(i) / 20.0f, -0.8f);
  }
  glEnd();
}

// A lit, textured bicubic patch: evaluated texture coordinates, AUTO_NORMAL normals (de
// Casteljau) and glEvalMesh2(GL_FILL) over the whole grid.
CONF_CASE(eval_surface_mesh_fill_autonormal_textured, "evaluators lighting texture", 64, 64) {
  camera();
  light();
  evalTexture();
  float net[4][4][3];
  bumpNet(net);
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 12, 4, 0, 1, 3, 4, &net[0][0][0]);
  glMap2f(GL_MAP2_TEXTURE_COORD_2, 0, 1, 4, 2, 0, 1, 2, 2, &kTexNet[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_TEXTURE_COORD_2);
  glEnable(GL_AUTO_NORMAL);
  glTranslatef(0, 0, -3.2f);
  glRotatef(-50, 1, 0, 0);
  glRotatef(20, 0, 0, 1);
  glMapGrid2f(16, 0.0f, 1.0f, 12, 0.0f, 1.0f);
  glEvalMesh2(GL_FILL, 0, 16, 0, 12);
}

// A rational patch (GL_MAP2_VERTEX_4, weights off 1): AUTO_NORMAL takes the derivative of the
// projected point; a partial grid with a reversed domain in v.
CONF_CASE(eval_surface_vertex4_autonormal_partial, "evaluators lighting", 64, 64) {
  camera();
  light();
  float net[3][3][4];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const float w = (i == 1 && j == 1) ? 2.0f : (i == 1 || j == 1) ? 0.7f : 1.0f;
      net[i][j][0] = (-1.0f + float(i)) * w;
      net[i][j][1] = (-1.0f + float(j)) * w;
      net[i][j][2] = ((i == 1 && j == 1) ? 1.0f : 0.0f) * w;
      net[i][j][3] = w;
    }
  glMap2f(GL_MAP2_VERTEX_4, -1, 1, 12, 3, 2, -2, 4, 3, &net[0][0][0]);
  glEnable(GL_MAP2_VERTEX_4);
  glEnable(GL_AUTO_NORMAL);
  const float diffuse[4] = {0.9f, 0.6f, 0.3f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glTranslatef(0, 0, -3.0f);
  glRotatef(-40, 1, 0, 0);
  glMapGrid2d(20, -1.0, 1.0, 20, 2.0, -2.0);
  glEvalMesh2(GL_FILL, 2, 18, 0, 17);
}

// MAP2_NORMAL and MAP2_COLOR_4 without AUTO_NORMAL, colour material tracking the evaluated
// colour, drawn with glEvalCoord2d inside quad strips (glMap2d with padded strides).
CONF_CASE(eval_surface_normal_color_maps, "evaluators lighting", 64, 64) {
  camera();
  light();
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  const double plane[2][2][4] = {{{-1, -1, 0, 9}, {-1, 1, 0, 9}}, {{1, -1, 0, 9}, {1, 1, 0, 9}}};
  glMap2d(GL_MAP2_VERTEX_3, 0, 1, 8, 2, 0, 1, 4, 2, &plane[0][0][0]);
  const double normals[3][2][3] = {{{-0.6, 0, 0.8}, {-0.6, 0.3, 0.75}}, {{0, -0.4, 0.9}, {0.2, 0.2, 0.95}},
                                   {{0.7, 0, 0.7}, {0.5, -0.5, 0.7}}};
  glMap2d(GL_MAP2_NORMAL, 0, 1, 6, 3, 0, 1, 3, 2, &normals[0][0][0]);
  const double colors[2][3][4] = {{{1, 0.3, 0.2, 1}, {0.9, 0.9, 0.2, 1}, {0.2, 1, 0.3, 1}},
                                  {{0.2, 0.4, 1, 1}, {0.8, 0.3, 0.9, 1}, {1, 1, 1, 1}}};
  glMap2d(GL_MAP2_COLOR_4, 0, 1, 12, 2, 0, 1, 4, 3, &colors[0][0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_NORMAL);
  glEnable(GL_MAP2_COLOR_4);
  glTranslatef(0, 0, -2.6f);
  glRotatef(-25, 1, 0, 0);
  for (int j = 0; j < 10; ++j) {
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 10; ++i) {
      glEvalCoord2d(i / 10.0, j / 10.0);
      glEvalCoord2d(i / 10.0, (j + 1) / 10.0);
    }
    glEnd();
  }
}

// glEvalMesh2 over a sub-grid next to glEvalPoint2 cells; a one-dimensional texture map
// (GL_MAP2_TEXTURE_COORD_1 gives t = 0) with a texture matrix spreading s.
CONF_CASE(eval_mesh2_subgrid_and_points, "evaluators texture", 64, 64) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-1, 1, -1, 1, -1, 1);
  evalTexture();
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  const float patch[2][2][3] = {{{-0.9f, -0.9f, 0}, {-0.9f, 0.9f, 0}}, {{0.9f, -0.9f, 0}, {0.9f, 0.9f, 0}}};
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &patch[0][0][0]);
  const float s[3][2] = {{0, 1}, {0.5f, -0.5f}, {1, 0.25f}};
  glMap2f(GL_MAP2_TEXTURE_COORD_1, 0, 1, 2, 3, 0, 1, 1, 2, &s[0][0]);
  glEnable(GL_MAP2_VERTEX_3);
  glEnable(GL_MAP2_TEXTURE_COORD_1);
  glMatrixMode(GL_TEXTURE);
  glTranslatef(0, 0.3f, 0);
  glMatrixMode(GL_MODELVIEW);
  glMapGrid2f(10, 0.0f, 1.0f, 10, 0.0f, 1.0f);
  glEvalMesh2(GL_FILL, 0, 6, 3, 10);
  glBegin(GL_QUADS);
  for (int j = 0; j < 3; ++j)
    for (int i = 6; i < 10; ++i) {
      glEvalPoint2(i, j);
      glEvalPoint2(i + 1, j);
      glEvalPoint2(i + 1, j + 1);
      glEvalPoint2(i, j + 1);
    }
  glEnd();
}

// State: glGetMap of orders, domains and coefficients (float and rounded integer), the enables,
// the grids, GL_MAX_EVAL_ORDER, and the errors, compared value by value.
CONF_CASE(eval_state_queries, "evaluators errors", 8, 8) {
  const float pts[3][2] = {{0.6f, 1.5f}, {-2.5f, 3.49f}, {0.5f, -0.5f}};
  glMap1f(GL_MAP1_TEXTURE_COORD_2, 0.4f, 2.6f, 2, 3, &pts[0][0]);
  GLint iv[8] = {};
  GLfloat fv[8] = {};
  glGetMapiv(GL_MAP1_TEXTURE_COORD_2, GL_COEFF, iv);
  for (int i = 0; i < 6; ++i) conf::record(i == 0 ? "coeff_i0" : i == 1 ? "coeff_i1" : i == 2 ? "coeff_i2" : i == 3 ? "coeff_i3" : i == 4 ? "coeff_i4" : "coeff_i5", iv[i]);
  glGetMapfv(GL_MAP1_TEXTURE_COORD_2, GL_DOMAIN, fv);
  conf::record("domain_u1", fv[0]);
  conf::record("domain_u2", fv[1]);
  glGetMapiv(GL_MAP1_TEXTURE_COORD_2, GL_DOMAIN, iv);
  conf::record("domain_i_u2", iv[1]);
  glGetMapiv(GL_MAP2_VERTEX_4, GL_ORDER, iv);
  conf::record("map2_order_u", iv[0]);
  conf::record("map2_order_v", iv[1]);
  glGetMapfv(GL_MAP2_COLOR_4, GL_COEFF, fv);
  conf::record("map2_color_default_a", fv[3]);
  glGetMapfv(GL_MAP1_NORMAL, GL_COEFF, fv);
  conf::record("map1_normal_default_z", fv[2]);
  glEnable(GL_MAP2_TEXTURE_COORD_3);
  glEnable(GL_AUTO_NORMAL);
  conf::record("enabled_map2_tc3", glIsEnabled(GL_MAP2_TEXTURE_COORD_3));
  conf::record("enabled_map1_tc3", glIsEnabled(GL_MAP1_TEXTURE_COORD_3));
  conf::record("enabled_auto_normal", glIsEnabled(GL_AUTO_NORMAL));
  GLboolean b = GL_FALSE;
  glGetBooleanv(GL_MAP2_TEXTURE_COORD_3, &b);
  conf::record("get_map2_tc3", b);
  glMapGrid2f(7, 0.25f, 0.75f, 3, 1.0f, -1.0f);
  glGetIntegerv(GL_MAP2_GRID_SEGMENTS, iv);
  conf::record("grid2_un", iv[0]);
  conf::record("grid2_vn", iv[1]);
  glGetFloatv(GL_MAP2_GRID_DOMAIN, fv);
  conf::record("grid2_u1", fv[0]);
  conf::record("grid2_v2", fv[3]);
  glGetIntegerv(GL_MAX_EVAL_ORDER, iv);
  conf::record("max_eval_order", iv[0]);
  conf::record("error_before", glGetError());
  glMap1f(GL_MAP1_VERTEX_3, 0, 0, 3, 2, &pts[0][0]);
  conf::record("error_u1_eq_u2", glGetError());
  glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 31, 0, 1, 3, 2, &pts[0][0]);
  conf::record("error_order_31", glGetError());
  glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, &pts[0][0]);
  conf::record("error_stride", glGetError());
  glMap1f(GL_TEXTURE_2D, 0, 1, 3, 2, &pts[0][0]);
  conf::record("error_target", glGetError());
  glEvalMesh1(GL_FILL, 0, 1);
  conf::record("error_mesh1_fill", glGetError());
  glMapGrid1f(0, 0, 1);
  conf::record("error_grid_zero", glGetError());
}
