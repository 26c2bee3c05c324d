// tests/stress/DegenerateInputStressTest.cpp — input no rule makes sensible (issue 5): 1-pixel and
// 4096-pixel viewports and buffers, degenerate and zero-area triangles, NaN and Inf in positions,
// colours, texture coordinates, normals, clip and texgen planes and matrices. The bar: no crash,
// no byte written outside the colour buffer (GLTestUtil.h guard bytes), a context that still
// draws correctly afterwards, and where the rules still define something (the coverage of a
// triangle whose colour or texture coordinate is NaN) exactly that.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "StressUtil.h"

namespace {

using gltest::Rng;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

class DegenerateInput : public ::testing::TestWithParam<GLCompatProfile> {
 protected:
  static constexpr int kSize = 64;
  void SetUp() override {
    ctx = stress::begin(kSize, kSize, GetParam());
    ASSERT_TRUE(ctx->ok());
  }
  // After poison: sane state, one quad [8,40) x [16,48), exactly those 1024 pixels, in white.
  void expectStillDraws(const char* after) {
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    gltest::windowOrtho(kSize, kSize);
    glViewport(0, 0, kSize, kSize);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glRecti(8, 16, 40, 48);
    const auto img = ctx->read();
    int bad = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const bool in = x >= 8 && x < 40 && y >= 16 && y < 48;
        bad += img[size_t(y) * kSize + size_t(x)] != (in ? gltest::rgba(255, 255, 255) : 0u);
      }
    EXPECT_EQ(bad, 0) << "the context draws wrongly after " << after;
    EXPECT_TRUE(ctx->guardsIntact()) << after;
  }
  std::unique_ptr<gltest::Context> ctx;
};

// --- Viewports and buffers ----------------------------------------------------------------------

TEST_P(DegenerateInput, OnePixelBufferAndHugeViewports) {
  auto one = stress::begin(1, 1, GetParam());
  ASSERT_TRUE(one->ok());
  glColor3f(1, 0.5f, 0.25f);
  glBegin(GL_TRIANGLES);
  glVertex2f(-5, -5), glVertex2f(5, -5), glVertex2f(0, 5);
  glEnd();
  EXPECT_EQ(one->read()[0], gltest::rgba(255, 128, 64));
  // A 4096² viewport centred on the single pixel, and one far off it.
  for (const int off : {-2048, 1 << 20, -(1 << 20)}) {
    glViewport(off, off, 4096, 4096);
    glClear(GL_COLOR_BUFFER_BIT);
    glRectf(-1e6f, -1e6f, 1e6f, 1e6f);
    EXPECT_TRUE(one->guardsIntact()) << "viewport at " << off;
  }
  glViewport(-2048, -2048, 4096, 4096);
  glClear(GL_COLOR_BUFFER_BIT);
  glRectf(-1e6f, -1e6f, 1e6f, 1e6f);
  EXPECT_EQ(one->read()[0], gltest::rgba(255, 128, 64));
  EXPECT_TRUE(one->guardsIntact());
}

TEST_P(DegenerateInput, FourKBufferFullyCoveredOnce) {
  auto big = stress::begin(4096, 4096, GetParam());
  ASSERT_TRUE(big->ok());
  glColor3f(0.2f, 0.4f, 0.6f);
  glBegin(GL_QUADS);
  glVertex2f(-1e5f, -3), glVertex2f(4096.5f, -3), glVertex2f(4099, 4096), glVertex2f(-1e5f, 4100);
  glEnd();
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.fragmentsShaded, 4096ull * 4096ull);
  const auto img = big->read();
  EXPECT_EQ(stress::countNonZero(img), 4096LL * 4096);
  EXPECT_TRUE(big->guardsIntact());
}

// A 1 x 4096 and a 4096 x 1 buffer: a thin triangle along the whole line, drawn once.
TEST_P(DegenerateInput, OnePixelWideBuffers) {
  for (const auto& [w, h] : {std::pair{1, 4096}, std::pair{4096, 1}}) {
    auto line = stress::begin(w, h, GetParam());
    ASSERT_TRUE(line->ok());
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glVertex2f(-0.3f, -0.2f), glVertex2f(float(w) + 5, -0.1f), glVertex2f(-0.2f, float(h) + 5);
    glVertex2f(float(w) + 5, -0.1f), glVertex2f(float(w) + 5, float(h) + 5), glVertex2f(-0.2f, float(h) + 5);
    glEnd();
    const GLCompatStats s = gltest::stats();
    EXPECT_EQ(s.fragmentsShaded, 4096u) << w << "x" << h;
    EXPECT_EQ(stress::countNonZero(line->read()), 4096) << w << "x" << h;
    EXPECT_TRUE(line->guardsIntact());
  }
}

// --- Degenerate triangles ---------------------------------------------------------------------

TEST_P(DegenerateInput, ZeroAreaTrianglesDrawNothing) {
  glColor3f(1, 1, 1);
  glBegin(GL_TRIANGLES);
  const float tris[][6] = {
      {10.5f, 10.5f, 10.5f, 10.5f, 10.5f, 10.5f},  // one point, on a pixel centre
      {3, 7, 3, 7, 3, 7},                           // one point, on a pixel corner
      {0, 10.5f, 64, 10.5f, 32, 10.5f},             // horizontal, through centres
      {2.5f, 0, 2.5f, 64, 2.5f, 30},                // vertical, through centres
      {0.5f, 0.5f, 63.5f, 63.5f, 20.5f, 20.5f},     // diagonal, through centres
      {-1e9f, -1e9f, 1e9f, 1e9f, 0, 0},             // diagonal, huge
      {5, 5, 5, 5, 60, 33},                         // two equal vertices
  };
  for (const auto& t : tris)
    for (int k = 0; k < 3; ++k) glVertex2f(t[2 * k], t[2 * k + 1]);
  glEnd();
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.fragmentsShaded, 0u);
  EXPECT_EQ(stress::countNonZero(ctx->read()), 0);
  EXPECT_TRUE(ctx->guardsIntact());
}

// A strip joining two rows by repeated vertices (the classic degenerate join): the two rows
// exactly, the joins nothing.
TEST_P(DegenerateInput, StripWithDegenerateJoinsCoversItsRowsOnce) {
  glColor3f(1, 1, 1);
  glBegin(GL_TRIANGLE_STRIP);
  for (int x = 0; x <= 8; ++x) glVertex2i(4 + 4 * x, 10), glVertex2i(4 + 4 * x, 20);
  glVertex2i(36, 20), glVertex2i(4, 30);  // degenerate joins
  for (int x = 0; x <= 8; ++x) glVertex2i(4 + 4 * x, 30), glVertex2i(4 + 4 * x, 41);
  glEnd();
  const GLCompatStats s = gltest::stats();
  const long long drawn = stress::countNonZero(ctx->read());
  EXPECT_EQ(drawn, 32 * 10 + 32 * 11);
  EXPECT_EQ(s.fragmentsShaded, static_cast<unsigned long long>(drawn));
  EXPECT_TRUE(ctx->guardsIntact());
}

// --- NaN and Inf ------------------------------------------------------------------------------

// 400 random triangles over the viewport; `vertex(k, rng)` issues the k-th vertex's attributes
// (then the position, unless it returns true having issued it), with poison in some of them.
void randomTriangles(Rng& rng, const std::function<bool(int, Rng&)>& vertex) {
  glBegin(GL_TRIANGLES);
  for (int k = 0; k < 1200; ++k) {
    if (!vertex(k, rng)) glVertex3d(rng.uniform(-8, 72), rng.uniform(-8, 72), rng.uniform(-0.9, 0.9));
  }
  glEnd();
}

float poison(Rng& rng) {
  const float v[] = {kNaN, kInf, -kInf, 1e38f, -1e38f, 0.0f};
  return v[rng.below(6)];
}

TEST_P(DegenerateInput, NaNAndInfInPositions) {
  glColor3f(1, 1, 1);
  Rng rng(21);
  randomTriangles(rng, [](int k, Rng& r) {
    if (k % 3 != 1) return false;
    const float p[3] = {r.below(2) ? poison(r) : 30.0f, r.below(2) ? poison(r) : 30.0f, r.below(3) ? 0.0f : poison(r)};
    glVertex3fv(p);
    return true;
  });
  // And a w of NaN, Inf, 0 and negative through glVertex4f.
  glBegin(GL_TRIANGLES);
  for (float w : {kNaN, kInf, -kInf, 0.0f, -1.0f, 1e-38f}) {
    glVertex4f(10, 10, 0, w), glVertex4f(50, 12, 0, 1), glVertex4f(30, 50, 0, 1);
  }
  glEnd();
  glFinish();
  EXPECT_TRUE(ctx->guardsIntact());
  expectStillDraws("NaN/Inf positions");
}

// Poisoned colours and texture coordinates do not change which pixels are covered: the
// fragments shaded equal those of the same triangles drawn with sane attributes.
TEST_P(DegenerateInput, NaNAndInfInColoursAndTexCoordsKeepCoverage) {
  glShadeModel(GL_SMOOTH);
  std::vector<uint32_t> tex(16 * 16, gltest::rgba(90, 180, 30));
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGBA, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, tex.data());
  for (int mode = 0; mode < 2; ++mode) {
    if (mode) glEnable(GL_TEXTURE_2D);
    unsigned long long shaded[2] = {};
    for (int poisoned = 0; poisoned < 2; ++poisoned) {
      glClear(GL_COLOR_BUFFER_BIT);
      gl_compatResetStats();
      Rng rng(22), p(122);  // the same positions both times; poison from its own sequence
      randomTriangles(rng, [&](int, Rng&) {
        const float a = p.below(3) == 0 && poisoned ? poison(p) : 0.5f;
        const float b = p.below(3) == 0 && poisoned ? poison(p) : 0.25f;
        glColor4f(a, b, 1.0f, a);
        glTexCoord4f(b, a, a, p.below(4) == 0 && poisoned ? poison(p) : 1.0f);
        return false;
      });
      shaded[poisoned] = gltest::stats().fragmentsShaded;
      EXPECT_TRUE(ctx->guardsIntact());
    }
    EXPECT_EQ(shaded[1], shaded[0]) << (mode ? "textured" : "untextured") << ": coverage changed";
    EXPECT_GT(shaded[0], 1000u);
  }
  expectStillDraws("NaN/Inf colours and texture coordinates");
}

TEST_P(DegenerateInput, NaNAndInfInNormalsWithLighting) {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_NORMALIZE);
  const float pos[4] = {1, 2, 3, 0};
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30);
  const float spec[4] = {1, 1, 1, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
  unsigned long long shaded[2] = {};
  for (int poisoned = 0; poisoned < 2; ++poisoned) {
    gl_compatResetStats();
    Rng rng(23), p(123);
    randomTriangles(rng, [&](int, Rng&) {
      const float n[3] = {p.below(3) == 0 && poisoned ? poison(p) : 0.0f, 0.3f, p.below(4) == 0 && poisoned ? poison(p) : 1.0f};
      glNormal3fv(n);
      return false;
    });
    shaded[poisoned] = gltest::stats().fragmentsShaded;
  }
  EXPECT_EQ(shaded[1], shaded[0]) << "lit coverage changed with poisoned normals";
  // Poisoned light and material parameters as well.
  const float bad[4] = {kNaN, kInf, -kInf, kNaN};
  glLightfv(GL_LIGHT0, GL_POSITION, bad);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, bad);
  glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45);
  glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, bad);
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, bad);
  Rng rng(24);
  randomTriangles(rng, [](int, Rng&) {
    glNormal3f(0, 0, 1);
    return false;
  });
  glFinish();
  EXPECT_TRUE(ctx->guardsIntact());
  glLightfv(GL_LIGHT0, GL_POSITION, pos);
  expectStillDraws("NaN/Inf normals and lights");
}

TEST_P(DegenerateInput, NaNAndInfInClipAndTexGenPlanes) {
  const double planes[][4] = {{kNaN, 0, 0, 1}, {0, kInf, 0, 0}, {-kInf, kInf, 0, kNaN}, {0, 0, 0, 0}};
  glEnable(GL_CLIP_PLANE0);
  for (const auto& p : planes) {
    glClipPlane(GL_CLIP_PLANE0, p);
    Rng rng(25);
    randomTriangles(rng, [](int, Rng&) { return false; });
  }
  glDisable(GL_CLIP_PLANE0);
  std::vector<uint32_t> tex(8 * 8, gltest::rgba(9, 99, 199));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_TEXTURE_GEN_S);
  for (GLenum mode : {GL_OBJECT_LINEAR, GL_EYE_LINEAR}) {
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GLint(mode));
    for (const auto& p : planes) {
      const float pf[4] = {float(p[0]), float(p[1]), float(p[2]), float(p[3])};
      glTexGenfv(GL_S, mode == GL_OBJECT_LINEAR ? GL_OBJECT_PLANE : GL_EYE_PLANE, pf);
      Rng rng(26);
      randomTriangles(rng, [](int, Rng&) { return false; });
    }
  }
  glFinish();
  EXPECT_TRUE(ctx->guardsIntact());
  expectStillDraws("NaN/Inf clip and texgen planes");
}

TEST_P(DegenerateInput, NaNAndInfInMatrices) {
  const float poisons[] = {kNaN, kInf, -kInf, 1e38f, 0.0f};
  std::vector<uint32_t> tex(8 * 8, gltest::rgba(9, 99, 199));
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  for (GLenum which : {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE})
    for (float v : poisons)
      for (int slot : {0, 5, 12, 15, -1}) {  // one element, or all of them
        float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        if (which == GL_PROJECTION) {  // the window ortho, then poisoned
          m[0] = 2.0f / kSize, m[5] = 2.0f / kSize, m[10] = -1, m[12] = -1, m[13] = -1;
        }
        for (int i = 0; i < 16; ++i)
          if (slot < 0 || i == slot) m[i] = v;
        glMatrixMode(which);
        glLoadMatrixf(m);
        Rng rng(27);
        randomTriangles(rng, [](int, Rng& r) {
          glNormal3f(0, 0, 1);
          glTexCoord2f(float(r.uniform()), 0.5f);
          return false;
        });
        // Singular matrices through the helpers too (the inverse for normals and eye planes).
        glScalef(0, v, 1);
        glRotatef(v, 1, 1, 0);
        Rng rng2(28);
        randomTriangles(rng2, [](int, Rng&) {
          glNormal3f(0, 0, 1);
          return false;
        });
        glMatrixMode(which);
        glLoadIdentity();
        if (which == GL_PROJECTION) glOrtho(0, kSize, 0, kSize, -1, 1);
      }
  glFinish();
  EXPECT_TRUE(ctx->guardsIntact());
  expectStillDraws("NaN/Inf matrices");
}

TEST_P(DegenerateInput, NaNAndInfInViewportAndDepthRange) {
  glEnable(GL_DEPTH_TEST);
  for (double v : {double(kNaN), double(kInf), -double(kInf), 1e300}) {
    glDepthRange(v, 1.0);
    glDepthRange(0.0, v);
    Rng rng(29);
    randomTriangles(rng, [](int, Rng&) { return false; });
    glPolygonOffset(float(v), float(v));
    glEnable(GL_POLYGON_OFFSET_FILL);
    randomTriangles(rng, [](int, Rng&) { return false; });
    glDisable(GL_POLYGON_OFFSET_FILL);
  }
  glDepthRange(0, 1);
  glFinish();
  EXPECT_TRUE(ctx->guardsIntact());
  expectStillDraws("NaN/Inf depth range and polygon offset");
}

INSTANTIATE_TEST_SUITE_P(Profiles, DegenerateInput, gltest::kProfiles, gltest::profileName);

}  // namespace
