// tests/unit/LinesPointsTest.cpp — points, lines and their state (GL 1.5 §3.3-3.5): errors of the
// setters, queries and their initial values, push/pop of LINE_BIT / POINT_BIT / POLYGON_BIT /
// POLYGON_STIPPLE_BIT / ENABLE_BIT, and pixels of the measured rules
// (/work/briefs/lines_points_findings.md) in both profiles: diamond-exit end pixels, 45° lines,
// strips and loops, wide lines, stipple, point sizes, clipping, and a polygon stipple round trip.
#define GL_GLEXT_PROTOTYPES
#include <GL/glext.h>

#include <cmath>

#include "GLTestUtil.h"

#ifndef GL_POINT_SPRITE_COORD_ORIGIN
#define GL_POINT_SPRITE_COORD_ORIGIN 0x8CA0
#define GL_UPPER_LEFT 0x8CA2
#endif
#ifndef GL_POINT_SPRITE
#define GL_POINT_SPRITE 0x8861
#endif

namespace {

#define EXPECT_GL_ERROR(e) EXPECT_EQ(glGetError(), GLenum(e))

class LinesPoints : public ::testing::TestWithParam<GLCompatProfile> {
 protected:
  LinesPoints()
      : env_("GL_COMPAT_PROFILE", GetParam() == GL_COMPAT_PROFILE_LLVMPIPE ? "llvmpipe" : nullptr), ctx_(32, 32) {}
  void SetUp() override {
    ASSERT_TRUE(ctx_.ok());
    gltest::windowOrtho(32, 32);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  // Lit pixels of row y (GL rows), as a string of '#' and '.'.
  std::string row(int y) {
    const auto px = ctx_.read();
    std::string s;
    for (int x = 0; x < 32; ++x) s += gltest::channel(px[size_t(y) * 32 + size_t(x)], 0) ? '#' : '.';
    return s;
  }
  int lit() {
    int n = 0;
    for (uint32_t p : ctx_.read()) n += gltest::channel(p, 0) != 0;
    return n;
  }
  gltest::ScopedEnv env_;
  gltest::Context ctx_;
};

float getf(GLenum p) {
  GLfloat v[4] = {-1, -1, -1, -1};
  glGetFloatv(p, v);
  return v[0];
}
GLint geti(GLenum p) {
  GLint v[4] = {-1, -1, -1, -1};
  glGetIntegerv(p, v);
  return v[0];
}

void line(float x0, float y0, float x1, float y1) {
  glBegin(GL_LINES);
  glVertex2f(x0, y0);
  glVertex2f(x1, y1);
  glEnd();
}

TEST_P(LinesPoints, SetterErrors) {
  glLineWidth(0.0f);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glLineWidth(-2.0f);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  EXPECT_EQ(getf(GL_LINE_WIDTH), 1.0f);
  glPointSize(0.0f);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glPointSize(-1.0f);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  EXPECT_EQ(getf(GL_POINT_SIZE), 1.0f);
  glPolygonMode(GL_FRONT, GL_FRONT);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glPolygonMode(GL_LINE, GL_LINE);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glPointParameterf(GL_POINT_SIZE_MIN, -1.0f);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1.0f);  // a vector parameter
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_FRONT);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glBegin(GL_LINES);
  glLineWidth(2.0f);
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(getf(GL_LINE_WIDTH), 1.0f);
}

TEST_P(LinesPoints, QueriesAndClamps) {
  GLfloat r[2];
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, r);
  EXPECT_EQ(r[0], 1.0f);
  EXPECT_EQ(r[1], 255.0f);
  glGetFloatv(GL_POINT_SIZE_RANGE, r);
  EXPECT_EQ(r[1], 255.0f);
  EXPECT_FLOAT_EQ(getf(GL_LINE_WIDTH_GRANULARITY), 0.1f);
  EXPECT_EQ(geti(GL_LINE_STIPPLE_PATTERN), 0xFFFF);
  EXPECT_EQ(geti(GL_LINE_STIPPLE_REPEAT), 1);
  glLineStipple(0, 0x00F0);
  EXPECT_EQ(geti(GL_LINE_STIPPLE_REPEAT), 1);
  glLineStipple(999, 0x00F0);
  EXPECT_EQ(geti(GL_LINE_STIPPLE_REPEAT), 256);
  EXPECT_EQ(geti(GL_LINE_STIPPLE_PATTERN), 0x00F0);
  glLineWidth(300.0f);  // stored as given
  EXPECT_EQ(getf(GL_LINE_WIDTH), 300.0f);
  glPolygonOffset(2.5f, -3.0f);
  EXPECT_EQ(getf(GL_POLYGON_OFFSET_FACTOR), 2.5f);
  EXPECT_EQ(getf(GL_POLYGON_OFFSET_UNITS), -3.0f);
  EXPECT_EQ(getf(GL_POINT_SIZE_MAX), 255.0f);
  EXPECT_EQ(geti(GL_POINT_SPRITE_COORD_ORIGIN), GL_UPPER_LEFT);
  for (GLenum cap : {GL_LINE_STIPPLE, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT,
                     GL_POLYGON_STIPPLE, GL_POINT_SPRITE}) {
    EXPECT_FALSE(glIsEnabled(cap));
    glEnable(cap);
    EXPECT_TRUE(glIsEnabled(cap));
    GLboolean b = GL_FALSE;
    glGetBooleanv(cap, &b);
    EXPECT_TRUE(b);
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_P(LinesPoints, PushPopGroups) {
  glLineWidth(3.0f);
  glLineStipple(4, 0x1234);
  glPointSize(5.0f);
  glPolygonOffset(1.0f, 2.0f);
  glPushAttrib(GL_LINE_BIT | GL_POINT_BIT | GL_POLYGON_BIT | GL_POLYGON_STIPPLE_BIT);
  glLineWidth(1.5f);
  glLineStipple(2, 0x00FF);
  glEnable(GL_LINE_STIPPLE);
  glPointSize(2.0f);
  glPolygonOffset(0.0f, 0.0f);
  glEnable(GL_POLYGON_OFFSET_FILL);
  GLubyte m[128];
  for (int i = 0; i < 128; ++i) m[i] = GLubyte(i);
  glPolygonStipple(m);
  glPopAttrib();
  EXPECT_EQ(getf(GL_LINE_WIDTH), 3.0f);
  EXPECT_EQ(geti(GL_LINE_STIPPLE_REPEAT), 4);
  EXPECT_EQ(geti(GL_LINE_STIPPLE_PATTERN), 0x1234);
  EXPECT_FALSE(glIsEnabled(GL_LINE_STIPPLE));
  EXPECT_EQ(getf(GL_POINT_SIZE), 5.0f);
  EXPECT_EQ(getf(GL_POLYGON_OFFSET_UNITS), 2.0f);
  EXPECT_FALSE(glIsEnabled(GL_POLYGON_OFFSET_FILL));
  GLubyte back[128];
  glGetPolygonStipple(back);
  for (int i = 0; i < 128; ++i) ASSERT_EQ(back[i], 0xFF) << i;
  // ENABLE_BIT alone restores the enables but not the values.
  glPushAttrib(GL_ENABLE_BIT);
  glEnable(GL_POINT_SPRITE);
  glLineWidth(7.0f);
  glPopAttrib();
  EXPECT_FALSE(glIsEnabled(GL_POINT_SPRITE));
  EXPECT_EQ(getf(GL_LINE_WIDTH), 7.0f);
}

TEST_P(LinesPoints, PolygonStippleRoundTrip) {
  GLubyte m[128], back[128];
  for (int i = 0; i < 128; ++i) m[i] = GLubyte(i * 37 + 1);
  glPolygonStipple(m);
  glGetPolygonStipple(back);
  for (int i = 0; i < 128; ++i) ASSERT_EQ(back[i], m[i]) << i;
  glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);  // packed with the pack modes
  glGetPolygonStipple(back);
  EXPECT_EQ(back[1], 0x64);  // m[1] = 0x26 reversed
}

// In a display list the pattern is unpacked at compile time (§5.4): the unpack modes of the
// glCallList moment do not matter.
TEST_P(LinesPoints, PolygonStippleInDisplayList) {
  GLubyte m[128], back[128];
  for (int i = 0; i < 128; ++i) m[i] = GLubyte(i * 11 + 3);
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
  const GLuint list = glGenLists(1);
  glNewList(list, GL_COMPILE);
  glPolygonStipple(m);
  glEndList();
  glGetPolygonStipple(back);
  EXPECT_EQ(back[0], 0xFF);  // compiled, not executed
  glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
  glCallList(list);
  glPixelStorei(GL_PACK_LSB_FIRST, GL_TRUE);
  glGetPolygonStipple(back);  // packed as it was unpacked: the original bytes
  for (int i = 0; i < 128; ++i) ASSERT_EQ(back[i], m[i]) << i;
  glDeleteLists(list, 1);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Horizontal line through pixel centres: the first pixel is drawn, the last is not; reversed,
// the other way round (findings §1.2).
TEST_P(LinesPoints, HorizontalEndsFollowTheDiamondRule) {
  glColor3f(1, 1, 1);
  line(10.5f, 10.5f, 20.5f, 10.5f);
  EXPECT_EQ(row(10), "..........##########............");
  glClear(GL_COLOR_BUFFER_BIT);
  line(20.5f, 10.5f, 10.5f, 10.5f);
  EXPECT_EQ(row(10), "...........##########...........");
  // A line exactly on GL y = 10.0 lands on row 9.
  glClear(GL_COLOR_BUFFER_BIT);
  line(4.0f, 10.0f, 8.0f, 10.0f);
  EXPECT_EQ(row(9), "....####........................");
  EXPECT_EQ(lit(), 4);
}

TEST_P(LinesPoints, DiagonalAndVertical) {
  glColor3f(1, 1, 1);
  line(2.5f, 2.5f, 12.5f, 12.5f);  // 45°: one pixel per column, 10 of them
  EXPECT_EQ(lit(), 10);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(row(2 + i)[size_t(2 + i)], '#') << i;
  glClear(GL_COLOR_BUFFER_BIT);
  line(20.5f, 2.5f, 20.5f, 30.5f);
  EXPECT_EQ(lit(), 28);
}

TEST_P(LinesPoints, StripsShareEndsAndLoopsClose) {
  glColor3f(1, 1, 1);
  glBegin(GL_LINE_STRIP);
  glVertex2f(2.5f, 5.5f);
  glVertex2f(12.5f, 5.5f);
  glVertex2f(22.5f, 5.5f);
  glEnd();
  EXPECT_EQ(row(5), "..####################..........");
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_LINE_LOOP);  // a square: every side drawn once, 4 x 10 pixels
  glVertex2f(5.5f, 5.5f);
  glVertex2f(15.5f, 5.5f);
  glVertex2f(15.5f, 15.5f);
  glVertex2f(5.5f, 15.5f);
  glEnd();
  EXPECT_EQ(lit(), 40);
}

TEST_P(LinesPoints, WideLinesRoundTheWidthHalfAway) {
  glColor3f(1, 1, 1);
  glLineWidth(2.5f);  // 3 rows
  line(4.5f, 10.5f, 24.5f, 10.5f);
  EXPECT_EQ(lit(), 60);
  EXPECT_EQ(row(9)[10], '#');
  EXPECT_EQ(row(11)[10], '#');
  glClear(GL_COLOR_BUFFER_BIT);
  glLineWidth(2.0f);  // rows 9 and 10 (GL): the line's row and the one below
  line(4.5f, 10.5f, 24.5f, 10.5f);
  EXPECT_EQ(lit(), 40);
  EXPECT_EQ(row(9)[10], '#');
  EXPECT_EQ(row(10)[10], '#');
}

TEST_P(LinesPoints, StippleCutsPieces) {
  glColor3f(1, 1, 1);
  glEnable(GL_LINE_STIPPLE);
  glLineStipple(2, 0x0F0F);  // 8 on, 8 off
  line(0.5f, 3.5f, 31.5f, 3.5f);
  EXPECT_EQ(row(3), "########........########........");
}

TEST_P(LinesPoints, PointSizesAndClipping) {
  glColor3f(1, 1, 1);
  glPointSize(1.0f);
  glBegin(GL_POINTS);
  glVertex2f(10.5f, 10.5f);
  glEnd();
  EXPECT_EQ(lit(), 1);
  EXPECT_EQ(row(10)[10], '#');
  glClear(GL_COLOR_BUFFER_BIT);
  glPointSize(2.5f);  // halves go down: 2x2
  glBegin(GL_POINTS);
  glVertex2f(10.5f, 10.5f);
  glEnd();
  EXPECT_EQ(lit(), 4);
  glClear(GL_COLOR_BUFFER_BIT);
  glPointSize(5.0f);
  glBegin(GL_POINTS);
  glVertex2f(0.5f, 16.5f);   // centre inside: drawn, cut by the framebuffer (3 x 5)
  glVertex2f(-0.5f, 26.5f);  // centre outside: nothing
  glEnd();
  EXPECT_EQ(lit(), 15);
  EXPECT_TRUE(ctx_.guardsIntact());
}

TEST_P(LinesPoints, BadInputDrawsNothingAndStaysInside) {
  glColor3f(1, 1, 1);
  glLineWidth(255.0f);
  glPointSize(1e30f);
  glBegin(GL_LINES);
  glVertex2f(1e30f, 3);
  glVertex2f(-1e30f, 5);
  glVertex2f(NAN, 1);
  glVertex2f(4, 4);
  glEnd();
  glBegin(GL_POINTS);
  glVertex2f(16, 16);
  glVertex2f(INFINITY, 2);
  glEnd();
  EXPECT_TRUE(ctx_.guardsIntact());
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// glPolygonMode LINE: a quad's outline only (its v1-v3 diagonal is never drawn), POINT: its
// corners; culling still applies to the face.
TEST_P(LinesPoints, PolygonModeLineAndPoint) {
  glColor3f(1, 1, 1);
  auto quad = [] {
    glBegin(GL_QUADS);
    glVertex2f(5.5f, 5.5f);
    glVertex2f(15.5f, 5.5f);
    glVertex2f(15.5f, 15.5f);
    glVertex2f(5.5f, 15.5f);
    glEnd();
  };
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  quad();
  EXPECT_EQ(lit(), 40);
  EXPECT_EQ(row(10)[10], '.');
  glClear(GL_COLOR_BUFFER_BIT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
  quad();
  EXPECT_EQ(lit(), 4);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_CULL_FACE);  // the quad is front-facing: culled
  glCullFace(GL_FRONT);
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  quad();
  EXPECT_EQ(lit(), 0);
}

INSTANTIATE_TEST_SUITE_P(Profiles, LinesPoints, gltest::kProfiles, gltest::profileName);

}  // namespace
