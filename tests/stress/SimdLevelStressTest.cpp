// tests/stress/SimdLevelStressTest.cpp — output is bit-identical whatever SIMD level the
// library's hand-picked paths use (raster/SimdLevel.h; issue 5). Every bench scene (bench/Scenes.cpp,
// compiled in here: plain GL code), and a few stress scenes (far texture coordinates, LOD
// extremes, huge triangles, a projective two-unit draw), is rendered in both profiles at each
// level the CPU offers (sse4, fma, avx2: the same cap GL_COMPAT_SIMD sets) and compared byte for
// byte, colour and depth, with the sse4 render.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "GLTestUtil.h"
#include "Scenes.h"
#include "raster/SimdLevel.h"

namespace {

using gl_compat::SimdLevel;

constexpr int kSize = 128;

struct Render {
  std::vector<uint32_t> color, depth;
};

// Restores the cap the process had when the test ends.
struct CapGuard {
  SimdLevel saved = gl_compat::setSimdCap(SimdLevel::Avx2);
  ~CapGuard() { gl_compat::setSimdCap(saved); }
};

Render render(SimdLevel level, GLCompatProfile profile, const std::function<void()>& draw) {
  gl_compat::setSimdCap(level);
  gltest::Context ctx(kSize, kSize);
  EXPECT_TRUE(ctx.ok());
  gl_compatSetProfile(profile);
  glViewport(0, 0, kSize, kSize);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw();
  glFinish();
  Render r;
  r.color = ctx.read();
  r.depth.assign(size_t(kSize) * kSize, 0);
  glReadPixels(0, 0, kSize, kSize, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, r.depth.data());
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  return r;
}

std::vector<SimdLevel> levels() {
  CapGuard g;
  std::vector<SimdLevel> out;
  for (SimdLevel l : {SimdLevel::Sse4, SimdLevel::Fma, SimdLevel::Avx2}) {
    gl_compat::setSimdCap(l);
    if (gl_compat::simdLevel() == l) out.push_back(l);
  }
  return out;
}

// Renders `draw` at every level in both profiles and compares with the sse4 render.
void expectSameAtEveryLevel(const std::string& what, const std::function<void()>& draw) {
  CapGuard g;
  const std::vector<SimdLevel> ls = levels();
  for (GLCompatProfile p : {GL_COMPAT_PROFILE_EXACT, GL_COMPAT_PROFILE_LLVMPIPE}) {
    const Render base = render(SimdLevel::Sse4, p, draw);
    size_t drawn = 0;
    for (uint32_t c : base.color) drawn += c != 0;
    EXPECT_GT(drawn, base.color.size() / 8) << what << ": the scene must cover the image to prove anything";
    for (size_t i = 0; i < ls.size(); ++i) {
      const Render r = render(ls[i], p, draw);
      size_t diff = 0, first = 0;
      for (size_t k = 0; k < r.color.size(); ++k)
        if (r.color[k] != base.color[k] || r.depth[k] != base.depth[k]) {
          if (!diff) first = k;
          ++diff;
        }
      EXPECT_EQ(diff, 0u) << what << " at " << gl_compat::simdLevelName(ls[i]) << " ("
                          << (p == GL_COMPAT_PROFILE_EXACT ? "exact" : "llvmpipe") << "): " << diff
                          << " pixels differ from sse4, first at (" << first % kSize << ", " << first / kSize << ")";
    }
  }
}

TEST(SimdLevelStress, LevelsAreOrderedAndCapped) {
  CapGuard g;
  gl_compat::setSimdCap(SimdLevel::Sse4);
  EXPECT_EQ(gl_compat::simdLevel(), SimdLevel::Sse4);
  EXPECT_FALSE(gl_compat::simdAllows(SimdLevel::Fma));
  gl_compat::setSimdCap(SimdLevel::Avx2);
  EXPECT_TRUE(gl_compat::simdAllows(SimdLevel::Sse4));
  EXPECT_EQ(std::string(gl_compat::simdLevelName(SimdLevel::Fma)), "fma");
}

TEST(SimdLevelStress, BenchScenesBitIdentical) {
  for (const auto& info : gl_compat::bench::sceneTable()) {
    if (info.name == "grid1m" || info.name == "grid100k") continue;  // same code as grid10k, slower
    SCOPED_TRACE(std::string(info.name));
    expectSameAtEveryLevel(std::string(info.name), [&] {
      auto scene = info.create(kSize);
      scene->draw();
    });
  }
}

void texture2D(GLenum minFilter) {
  std::vector<uint8_t> px(64 * 64 * 4);
  for (size_t i = 0; i < px.size(); ++i) px[i] = uint8_t((i * 2654435761u) >> 13);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(minFilter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
}

TEST(SimdLevelStress, StressScenesBitIdentical) {
  // Texture coordinates near 2^20 under REPEAT, on a perspective quad: the fused and table
  // samplers' wrap arithmetic at the limit of float precision.
  expectSameAtEveryLevel("far texcoords", [] {
    texture2D(GL_LINEAR_MIPMAP_LINEAR);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-1, 1, -1, 1, 1, 100);
    glBegin(GL_QUADS);
    const float b = 1048576.0f;
    glTexCoord2f(b, b), glVertex3f(-3, -1, -1.5f);
    glTexCoord2f(b + 37, b), glVertex3f(3, -1, -1.5f);
    glTexCoord2f(b + 37, b + 91), glVertex3f(3, -1, -60);
    glTexCoord2f(b, b + 91), glVertex3f(-3, -1, -60);
    glEnd();
  });
  // λ from far below 0 to far above the last level, NEAREST_MIPMAP_LINEAR and LINEAR.
  expectSameAtEveryLevel("LOD extremes", [] {
    texture2D(GL_NEAREST_MIPMAP_LINEAR);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0, 0), glVertex2f(-1, -1);
    glTexCoord2f(0.01f, 0), glVertex2f(1, -1);
    glTexCoord2f(4000, 3000), glVertex2f(-1, 1);
    glEnd();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glColor4f(0.3f, 0.9f, 0.6f, 1);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(-500, 0), glVertex2f(1, 1);
    glTexCoord2f(500, 7), glVertex2f(-1, 1);
    glTexCoord2f(3, 900), glVertex2f(1, -1);
    glEnd();
  });
  // Vertices at ±10^7 window pixels, depth tested, smooth colour: setup at the edge of the
  // fixed-point range.
  expectSameAtEveryLevel("huge triangles", [] {
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0), glVertex3f(-1e5f, -1e5f, 0.5f);
    glColor3f(0, 1, 0), glVertex3f(1e5f, -3e4f, -0.2f);
    glColor3f(0, 0, 1), glVertex3f(0.1f, 1e5f, 0.1f);
    glEnd();
  });
  // Two units, the second projective (q varies), CLAMP_TO_EDGE with a non-power-of-two level.
  expectSameAtEveryLevel("projective two units", [] {
    texture2D(GL_LINEAR);
    glActiveTexture(GL_TEXTURE1);
    std::vector<uint8_t> px(24 * 40 * 3, 0);
    for (size_t i = 0; i < px.size(); ++i) px[i] = uint8_t(i * 7);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 24, 40, 0, GL_RGB, GL_UNSIGNED_BYTE, px.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glBegin(GL_QUADS);
    const float q[4] = {1, 2.5f, 0.7f, 1.9f};
    const float v[4][2] = {{-0.9f, -0.8f}, {0.9f, -0.9f}, {0.8f, 0.9f}, {-0.9f, 0.7f}};
    for (int i = 0; i < 4; ++i) {
      glMultiTexCoord2f(GL_TEXTURE0, v[i][0] * 3, v[i][1] * 2);
      glMultiTexCoord4f(GL_TEXTURE1, (v[i][0] + 1) * 0.6f * q[i], (v[i][1] + 1) * 0.5f * q[i], 0, q[i]);
      glVertex2fv(v[i]);
    }
    glEnd();
  });
}

}  // namespace
