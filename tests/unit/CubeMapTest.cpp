// tests/unit/CubeMapTest.cpp — cube maps through the GL API (GL 1.5 §3.8.1, §3.8.6, §3.8.10,
// §3.8.15): the face targets' errors and queries, cube completeness, the target priority with
// its fallback, face selection as drawn, GL_GENERATE_MIPMAP per face, and the q rule of each
// profile. The expectations marked "probed" were measured on Mesa 22.3.6 (llvmpipe) with the
// probes of /work/briefs/cube_findings.md.
#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "GLTestUtil.h"

namespace {

using gltest::Context;

#define EXPECT_GL_ERROR(e) EXPECT_EQ(glGetError(), GLenum(e)) << "after line " << __LINE__

constexpr GLenum kFace0 = GL_TEXTURE_CUBE_MAP_POSITIVE_X;

// One colour per face, distinguishable in every channel.
constexpr uint8_t kFaceColor[6][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 0}, {0, 255, 255}, {255, 0, 255}};

// Defines level `level` of `face` as an n x n image of one colour.
void faceImage(int face, int level, int n, const uint8_t (&c)[3], GLenum internal = GL_RGBA8) {
  std::vector<uint8_t> px(size_t(n) * size_t(n) * 4);
  for (size_t i = 0; i < px.size(); i += 4) px[i] = c[0], px[i + 1] = c[1], px[i + 2] = c[2], px[i + 3] = 255;
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GLenum(kFace0 + face), level, GLint(internal), n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
}

class CubeMap : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  void TearDown() override { glDeleteTextures(1, &tex); }
  void sixFaces(int n = 4) {
    for (int f = 0; f < 6; ++f) faceImage(f, 0, n, kFaceColor[f]);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  // Draws a 16x16 quad with one direction (s, t, r, q) at every vertex; returns pixel (8, 8).
  uint32_t drawDirection(float s, float t, float r, float q = 1.0f) {
    gltest::windowOrtho(16, 16);
    glColor3f(0.2f, 0.4f, 0.6f);
    glBegin(GL_QUADS);
    const float xy[4][2] = {{0, 0}, {16, 0}, {16, 16}, {0, 16}};
    for (const auto& p : xy) {
      glTexCoord4f(s, t, r, q);
      glVertex2f(p[0], p[1]);
    }
    glEnd();
    return ctx.read()[8 * 16 + 8];
  }
  Context ctx{16, 16};
  GLuint tex = 0;
};

uint32_t faceRGBA(int f) { return gltest::rgba(kFaceColor[f][0], kFaceColor[f][1], kFaceColor[f][2]); }
const uint32_t kVertexColor = gltest::rgba(51, 102, 153);

// ---- errors and queries (probed) -----------------------------------------------------------

TEST_F(CubeMap, FaceTargetErrors) {
  std::vector<uint8_t> px(64 * 4, 0);
  glTexImage2D(kFace0, 0, GL_RGBA8, 4, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  EXPECT_GL_ERROR(GL_INVALID_VALUE);  // faces are square
  glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  EXPECT_GL_ERROR(GL_INVALID_ENUM);  // the cube map itself is not an image target
  glTexImage1D(kFace0, 0, GL_RGBA8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glTexImage3D(kFace0, 0, GL_RGBA8, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glTexImage2D(kFace0 + 3, 0, GL_RGBA8, 6, 6, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  EXPECT_GL_ERROR(GL_NO_ERROR);  // NPOT faces are fine
  glTexSubImage2D(kFace0 + 3, 0, 1, 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glTexSubImage2D(GL_TEXTURE_CUBE_MAP, 0, 1, 1, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glCopyTexImage2D(kFace0, 0, GL_RGBA8, 0, 0, 4, 2, 0);
  EXPECT_GL_ERROR(GL_INVALID_VALUE);
  glCopyTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA8, 0, 0, 4, 4, 0);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glCopyTexImage2D(kFace0 + 5, 0, GL_RGBA8, 0, 0, 4, 4, 0);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glTexParameteri(kFace0, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);  // parameters belong to the cube map, not a face
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glEnable(kFace0);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glBindTexture(kFace0, tex);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glBindTexture(GL_TEXTURE_2D, tex);
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);  // already a cube map
}

TEST_F(CubeMap, Queries) {
  GLint v = -1;
  glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &v);
  EXPECT_EQ(v, 16384);
  glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v);
  EXPECT_EQ(GLuint(v), tex);
  EXPECT_FALSE(glIsEnabled(GL_TEXTURE_CUBE_MAP));
  glEnable(GL_TEXTURE_CUBE_MAP);
  EXPECT_TRUE(glIsEnabled(GL_TEXTURE_CUBE_MAP));
  EXPECT_GL_ERROR(GL_NO_ERROR);

  faceImage(2, 0, 4, kFaceColor[2]);
  v = -1;
  glGetTexLevelParameteriv(kFace0 + 2, 0, GL_TEXTURE_WIDTH, &v);
  EXPECT_EQ(v, 4);
  glGetTexLevelParameteriv(kFace0 + 2, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
  EXPECT_EQ(v, GL_RGBA8);
  glGetTexLevelParameteriv(kFace0 + 1, 0, GL_TEXTURE_WIDTH, &v);
  EXPECT_EQ(v, 0);  // another face: not defined
  v = -7;
  glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(v, -7);
  GLint p = -7;
  glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, &p);
  EXPECT_EQ(p, GL_NEAREST_MIPMAP_LINEAR);
  p = -7;
  glGetTexParameteriv(kFace0, GL_TEXTURE_MIN_FILTER, &p);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(p, -7);

  // Read back a face.
  std::vector<uint8_t> out(64, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(kFace0 + 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(out[0], kFaceColor[2][0]);
  EXPECT_EQ(out[2], kFaceColor[2][2]);
  glGetTexImage(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
}

TEST_F(CubeMap, Proxy) {
  GLint w = -1;
  glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA8, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &w);
  EXPECT_EQ(w, 64);
  glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA8, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_GL_ERROR(GL_NO_ERROR);  // not square: the proxy does not fit, no error
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &w);
  EXPECT_EQ(w, 0);
  glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA8, 65536, 65536, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  EXPECT_GL_ERROR(GL_NO_ERROR);
  glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &w);
  EXPECT_EQ(w, 0);
}

// ---- drawing -------------------------------------------------------------------------------

TEST_F(CubeMap, EachAxisSelectsItsFace) {
  sixFaces();
  glEnable(GL_TEXTURE_CUBE_MAP);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  const float dir[6][3] = {{1, 0.1f, 0.2f}, {-1, 0.1f, 0.2f}, {0.1f, 1, 0.2f}, {0.1f, -1, 0.2f}, {0.1f, 0.2f, 1}, {0.1f, 0.2f, -1}};
  for (int f = 0; f < 6; ++f) EXPECT_EQ(drawDirection(dir[f][0], dir[f][1], dir[f][2]), faceRGBA(f)) << "face " << f;
  // Ties as the reference: (1,1,0) → +Y, (1,0,1) → +Z, (1,1,1) → +Z.
  EXPECT_EQ(drawDirection(1, 1, 0), faceRGBA(2));
  EXPECT_EQ(drawDirection(1, 0, 1), faceRGBA(4));
  EXPECT_EQ(drawDirection(1, 1, 1), faceRGBA(4));
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_TRUE(ctx.guardsIntact());
}

// Texels inside a face: +Z's texel (i, j) is at s = (i + ½)/n, t = (j + ½)/n, s = x/(2z) + ½,
// t = −y/(2z) + ½, row 0 the first row uploaded.
TEST_F(CubeMap, TexelsWithinAFace) {
  sixFaces();
  const int n = 4;
  std::vector<uint8_t> px(size_t(n) * n * 4);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      uint8_t* p = &px[size_t(j * n + i) * 4];
      p[0] = uint8_t(i * 60), p[1] = uint8_t(j * 60), p[2] = 7, p[3] = 255;
    }
  glTexImage2D(kFace0 + 4, 0, GL_RGBA8, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glEnable(GL_TEXTURE_CUBE_MAP);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float s = (i + 0.5f) / n, t = (j + 0.5f) / n;
      const float x = (s - 0.5f) * 2.0f, y = -(t - 0.5f) * 2.0f;
      EXPECT_EQ(drawDirection(x, y, 1.0f), gltest::rgba(uint8_t(i * 60), uint8_t(j * 60), 7)) << i << "," << j;
    }
}

// An incomplete cube map disables the unit (the fragment keeps its colour, probed), and a
// complete 2D texture enabled beside it takes over (probed: the reference falls back).
TEST_F(CubeMap, IncompleteDisablesOrFallsBack) {
  for (int f = 0; f < 5; ++f) faceImage(f, 0, 4, kFaceColor[f]);  // −Z missing
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  EXPECT_EQ(drawDirection(0.1f, 0.2f, 1), kVertexColor);
  faceImage(5, 0, 8, kFaceColor[5]);  // another size
  EXPECT_EQ(drawDirection(0.1f, 0.2f, 1), kVertexColor);
  faceImage(5, 0, 4, kFaceColor[5], GL_RGB8);  // another internal format
  EXPECT_EQ(drawDirection(0.1f, 0.2f, 1), kVertexColor);
  faceImage(5, 0, 4, kFaceColor[5]);
  EXPECT_EQ(drawDirection(0.1f, 0.2f, 1), faceRGBA(4));  // complete now

  faceImage(5, 0, 8, kFaceColor[5]);  // incomplete again: the enabled 2D texture is used
  GLuint t2 = 0;
  glGenTextures(1, &t2);
  glBindTexture(GL_TEXTURE_2D, t2);
  const uint8_t grey[4] = {222, 111, 0, 255};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, grey);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  EXPECT_EQ(drawDirection(0.1f, 0.2f, 1), gltest::rgba(222, 111, 0));
  faceImage(5, 0, 4, kFaceColor[5]);  // complete: the cube map has priority over 2D
  EXPECT_EQ(drawDirection(0.1f, 0.2f, 1), faceRGBA(4));
  glDeleteTextures(1, &t2);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Mipmapped faces: completeness per face; the level read follows λ.
TEST_F(CubeMap, MipmapCompletenessPerFace) {
  for (int f = 0; f < 6; ++f)
    for (int l = 0; l < 3; ++l) faceImage(f, l, 4 >> l, kFaceColor[(f + l) % 6]);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  EXPECT_EQ(drawDirection(0.1f, 0.2f, 1), faceRGBA(4));  // one direction everywhere: λ < 0, level 0
  glTexImage2D(kFace0 + 5, 2, GL_RGBA8, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);  // −Z level 2 gone
  EXPECT_EQ(drawDirection(0.1f, 0.2f, 1), kVertexColor);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, 1);
  EXPECT_EQ(drawDirection(0.1f, 0.2f, 1), faceRGBA(4));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// GL_GENERATE_MIPMAP rebuilds the chain of the face that changed, and only that one (probed).
TEST_F(CubeMap, GenerateMipmapPerFace) {
  for (int f = 0; f < 6; ++f)
    for (int l = 0; l < 3; ++l) faceImage(f, l, 4 >> l, kFaceColor[f]);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_GENERATE_MIPMAP, GL_TRUE);
  const uint8_t white[3] = {255, 255, 255};
  faceImage(2, 0, 4, white);
  std::array<uint8_t, 16> l1{};
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTexImage(kFace0 + 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, l1.data());
  EXPECT_EQ(l1[0], 255);
  EXPECT_EQ(l1[1], 255);
  glGetTexImage(kFace0 + 3, 1, GL_RGBA, GL_UNSIGNED_BYTE, l1.data());
  EXPECT_EQ(l1[0], kFaceColor[3][0]);
  EXPECT_EQ(l1[2], kFaceColor[3][2]);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// q: the reference divides (s, t, r) by q (probed: q = −1 flips the face); the spec's cube map
// lookup uses (s, t, r) alone, which the exact profile follows.
TEST_F(CubeMap, QRuleOfEachProfile) {
  sixFaces();
  glEnable(GL_TEXTURE_CUBE_MAP);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  EXPECT_EQ(drawDirection(0.3f, 0.2f, 1, 2.0f), faceRGBA(4));
  const uint32_t flipped = drawDirection(0.3f, 0.2f, 1, -1.0f);
  if (gl_compatGetProfile() == GL_COMPAT_PROFILE_LLVMPIPE) EXPECT_EQ(flipped, faceRGBA(5));
  else EXPECT_EQ(flipped, faceRGBA(4));
}

// Non-finite directions (NaN, ±inf, q = 0) with every kind of filter: some colour, no error,
// nothing written outside the buffer, in either profile.
TEST_F(CubeMap, NonFiniteDirectionsAreDefined) {
  for (int f = 0; f < 6; ++f)
    for (int l = 0; l < 3; ++l) faceImage(f, l, 4 >> l, kFaceColor[f]);
  glEnable(GL_TEXTURE_CUBE_MAP);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  const float nan = std::nanf(""), inf = HUGE_VALF;
  const GLenum mins[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
  const GLenum wraps[] = {GL_REPEAT, GL_CLAMP_TO_BORDER, GL_MIRRORED_REPEAT};
  for (GLenum w : wraps)
    for (GLenum m : mins) {
      glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GLint(m));
      glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GLint(w));
      glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GLint(w));
      drawDirection(nan, 0, 0);
      drawDirection(0, 0, 0);
      drawDirection(inf, -inf, 1);
      drawDirection(nan, nan, nan);
      drawDirection(1, 2, 3, 0.0f);
      drawDirection(1e38f, 1e-38f, -1e38f);
    }
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_TRUE(ctx.guardsIntact());
}

}  // namespace
