// tests/unit/GenericPathTest.cpp — proves the generic (unspecialised) raster path and the
// specialised ones give bit-identical pixels (DESIGN.md "State, keys, uniforms"): one scene —
// smooth and flat, perspective and orthographic, depth off/LESS/LEQUAL/GREATER/EQUAL/... with
// and without depth writes, colour masks, scissor, every primitive mode, textured with every
// filter class, env modes, projective coordinates and two units — is rendered in a
// context created with GL_COMPAT_GENERIC=1 and in one created without it, and the colour and
// depth buffers are compared byte for byte. Also: genericPathDraws is > 0 with the switch and
// 0 without it for a key that is specialised (smooth, LESS, all colour bits), and it counts
// draws, as gl_compat.h documents.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "GLTestUtil.h"

namespace {

using gltest::Context;
using gltest::Rng;

constexpr int W = 97, H = 79;  // odd: quads on the right and top borders are partial

// GL_COMPAT_GENERIC for the contexts created in the object's lifetime.
struct GenericEnv : gltest::ScopedEnv {
  explicit GenericEnv(const char* value) : ScopedEnv("GL_COMPAT_GENERIC", value) {}
};

// A context whose GL_COMPAT_GENERIC setting is fixed when it is created (Context.cpp reads the
// environment in the constructor).
std::unique_ptr<Context> makeContext(const char* generic) {
  GenericEnv env(generic);
  return std::make_unique<Context>(W, H);
}

void randomTriangles(Rng& rng, int n, bool perspective, GLenum mode = GL_TRIANGLES, int texUnits = 0) {
  glBegin(mode);
  for (int i = 0; i < 3 * n; ++i) {
    glColor4d(rng.uniform(), rng.uniform(), rng.uniform(), rng.uniform());
    for (int u = 0; u < texUnits; ++u) {
      const double q = rng.uniform(0.5, 2.0);
      glMultiTexCoord4d(GL_TEXTURE0 + u, rng.uniform(-2, 3) * q, rng.uniform(-2, 3) * q, rng.uniform() * q, q);
    }
    if (perspective)
      glVertex3d(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-9, -1.5));
    else
      glVertex3d(rng.uniform(-10, W + 10), rng.uniform(-10, H + 10), rng.uniform(-0.9, 0.9));
  }
  glEnd();
}

void ortho() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, W, 0, H, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}
void perspective() {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-1, 1, -0.8, 0.8, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

// A random RGBA texture of 32x32 with its whole mip chain, bound to 2D on the active unit.
void randomTexture(Rng& rng, GLenum minFilter, GLenum magFilter, GLenum wrap) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  for (int l = 0, s = 32; s >= 1; ++l, s /= 2) {
    std::vector<uint8_t> img(size_t(s) * size_t(s) * 4);
    for (uint8_t& b : img) b = uint8_t(rng.below(256));
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(minFilter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(magFilter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(wrap));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(wrap));
}

// Texturing over the keys that have a specialisation with unit 0 (depth off/LESS/LEQUAL, smooth
// and flat, both projections) and some that do not (two units, GREATER): every filter, the env
// fast path (REPLACE, MODULATE) and the general one (DECAL, BLEND, ADD).
void texturedScene(Rng& rng) {
  const GLenum filters[][2] = {{GL_NEAREST, GL_NEAREST}, {GL_LINEAR, GL_LINEAR}, {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR},
                               {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR}, {GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST}};
  const GLenum envs[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD};
  const GLenum depthFuncs[] = {GL_LESS, GL_LEQUAL, GL_GREATER};
  glEnable(GL_TEXTURE_2D);
  int i = 0;
  for (int proj = 0; proj < 2; ++proj) {
    proj ? perspective() : ortho();
    for (const auto& f : filters) {
      randomTexture(rng, f[0], f[1], i % 2 ? GL_CLAMP_TO_EDGE : GL_REPEAT);
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLint(envs[i % 5]));
      glShadeModel(i % 3 == 2 ? GL_FLAT : GL_SMOOTH);
      if (i % 4 == 3) glDisable(GL_DEPTH_TEST);
      else glEnable(GL_DEPTH_TEST), glDepthFunc(depthFuncs[i % 3]);
      randomTriangles(rng, 5, proj, GL_TRIANGLES, 1);
      ++i;
    }
  }
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glActiveTexture(GL_TEXTURE1);
  randomTexture(rng, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  glEnable(GL_TEXTURE_2D);
  randomTriangles(rng, 5, true, GL_TRIANGLES, 2);
  glDisable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_TEXTURE_2D);
  glShadeModel(GL_SMOOTH);
}

// The scene: each block changes one or two keys and draws random triangles over the others.
void scene(bool textured) {
  Rng rng(99);
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const GLenum funcs[] = {GL_LESS, GL_LEQUAL, GL_GREATER, GL_GEQUAL, GL_EQUAL, GL_NOTEQUAL, GL_ALWAYS, GL_NEVER};
  for (int proj = 0; proj < 2; ++proj) {
    proj ? perspective() : ortho();
    for (GLenum shade : {GL_SMOOTH, GL_FLAT}) {
      glShadeModel(shade);
      glDisable(GL_DEPTH_TEST);
      randomTriangles(rng, 6, proj);
      glEnable(GL_DEPTH_TEST);
      for (GLenum f : funcs) {
        glDepthFunc(f);
        randomTriangles(rng, 6, proj);
        glDepthMask(GL_FALSE);
        randomTriangles(rng, 3, proj);
        glDepthMask(GL_TRUE);
      }
      // EQUAL against what is there: redraw the same triangles with LESS, then EQUAL.
      Rng again(1234 + proj);
      glDepthFunc(GL_LESS);
      randomTriangles(again, 4, proj);
      Rng again2(1234 + proj);
      glDepthFunc(GL_EQUAL);
      randomTriangles(again2, 4, proj);
      glDepthFunc(GL_LESS);
      for (int m = 0; m < 16; ++m) {
        glColorMask(m & 1, (m >> 1) & 1, (m >> 2) & 1, (m >> 3) & 1);
        randomTriangles(rng, 2, proj);
      }
      glColorMask(1, 1, 1, 1);
      glEnable(GL_SCISSOR_TEST);
      glScissor(7, 5, 41, 33);
      randomTriangles(rng, 5, proj);
      glDisable(GL_SCISSOR_TEST);
      for (GLenum mode : {GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON})
        randomTriangles(rng, 4, proj, mode);
    }
  }
  if (textured) texturedScene(rng);
  // A ground plane seen in perspective (large triangles, clipped by the near plane).
  perspective();
  glShadeModel(GL_SMOOTH);
  glDepthFunc(GL_LEQUAL);
  glBegin(GL_QUADS);
  glColor3f(1, 0, 0);
  glVertex3f(-20, -1, 0.5f);
  glColor3f(0, 1, 0);
  glVertex3f(20, -1, 0.5f);
  glColor3f(0, 0, 1);
  glVertex3f(20, -1, -30);
  glColor3f(1, 1, 1);
  glVertex3f(-20, -1, -30);
  glEnd();
}

struct Frame {
  std::vector<uint8_t> user;      // the caller's OSMesa buffer after glFinish
  std::vector<uint32_t> colour;   // glReadPixels
  std::vector<uint32_t> depth;    // OSMesaGetDepthBuffer, raw 24-bit values
  GLCompatStats stats{};
};

Frame render(const char* generic, GLCompatProfile profile, bool textured = true) {
  auto ctx = makeContext(generic);
  EXPECT_TRUE(ctx->ok());
  Frame f;
  if (!ctx->ok()) return f;
  gl_compatSetProfile(profile);
  EXPECT_EQ(gl_compatGetProfile(), profile);
  gl_compatResetStats();
  scene(textured);
  f.stats = gltest::stats();
  f.user.assign(ctx->pixels(), ctx->pixels() + size_t(W) * H * 4);
  f.colour = ctx->read();
  GLint w = 0, h = 0, bpv = 0;
  void* buf = nullptr;
  EXPECT_EQ(OSMesaGetDepthBuffer(ctx->handle(), &w, &h, &bpv, &buf), GL_TRUE);
  EXPECT_EQ(bpv, 4);
  if (buf && bpv == 4) f.depth.assign(static_cast<uint32_t*>(buf), static_cast<uint32_t*>(buf) + size_t(w) * size_t(h));
  return f;
}

class GenericPathProfiles : public ::testing::TestWithParam<GLCompatProfile> {};

TEST_P(GenericPathProfiles, BitIdenticalToSpecialisedPaths) {
  const Frame special = render(nullptr, GetParam());
  const Frame generic = render("1", GetParam());
  ASSERT_EQ(special.colour.size(), size_t(W) * H);
  ASSERT_EQ(generic.colour.size(), size_t(W) * H);
  int colourDiffs = 0, depthDiffs = 0;
  for (size_t i = 0; i < special.colour.size(); ++i) {
    if (special.colour[i] != generic.colour[i] && ++colourDiffs <= 5)
      ADD_FAILURE() << "colour differs at (" << i % W << "," << i / W << "): " << std::hex << special.colour[i]
                    << " vs " << generic.colour[i];
    if (special.depth[i] != generic.depth[i] && ++depthDiffs <= 5)
      ADD_FAILURE() << "depth differs at (" << i % W << "," << i / W << "): " << special.depth[i] << " vs "
                    << generic.depth[i];
  }
  EXPECT_EQ(colourDiffs, 0);
  EXPECT_EQ(depthDiffs, 0);
  EXPECT_EQ(special.user, generic.user);
  // The scene drew something substantial, and the same amount of work both ways.
  EXPECT_GT(special.stats.fragmentsWritten, 20000u);
  EXPECT_EQ(special.stats.fragmentsShaded, generic.stats.fragmentsShaded);
  EXPECT_EQ(special.stats.fragmentsWritten, generic.stats.fragmentsWritten);
  EXPECT_EQ(special.stats.depthTests, generic.stats.depthTests);
  EXPECT_EQ(special.stats.perspectiveQuads, generic.stats.perspectiveQuads);
  EXPECT_EQ(special.stats.trianglesRasterized, generic.stats.trianglesRasterized);
  EXPECT_GT(special.stats.texCoordQuads, 1000u);
  EXPECT_EQ(special.stats.texCoordQuads, generic.stats.texCoordQuads);
  EXPECT_EQ(special.stats.lodQuads, generic.stats.lodQuads);
  EXPECT_EQ(special.stats.mipQuads, generic.stats.mipQuads);
  // Forced: everything went through the generic path; not forced: the scene's specialised
  // keys (depth off/LESS/LEQUAL, full colour mask) did not.
  EXPECT_GT(generic.stats.genericPathDraws, 0u);
  EXPECT_GT(special.stats.genericPathDraws, 0u);  // GREATER, masks... have no specialisation
  EXPECT_LT(special.stats.genericPathDraws, generic.stats.genericPathDraws);
}

INSTANTIATE_TEST_SUITE_P(Profiles, GenericPathProfiles,
                         ::testing::Values(GL_COMPAT_PROFILE_EXACT, GL_COMPAT_PROFILE_LLVMPIPE),
                         [](const ::testing::TestParamInfo<GLCompatProfile>& i) {
                           return std::string(i.param == GL_COMPAT_PROFILE_EXACT ? "exact" : "llvmpipe");
                         });

TEST(GenericPath, ProfilesDrawTheSameSceneAlike) {
  // Not bit-identical by design, but the two numerics profiles must agree to a unorm step on
  // untextured colour (SPEC_NOTES "Suggested tolerance policy": ±1 for flat or untextured).
  const Frame exact = render(nullptr, GL_COMPAT_PROFILE_EXACT, false);
  const Frame llvm = render(nullptr, GL_COMPAT_PROFILE_LLVMPIPE, false);
  ASSERT_EQ(exact.colour.size(), llvm.colour.size());
  int far = 0;
  for (size_t i = 0; i < exact.colour.size(); ++i)
    for (int c = 0; c < 4; ++c)
      far += std::abs(int(gltest::channel(exact.colour[i], c)) - int(gltest::channel(llvm.colour[i], c))) > 1;
  // Coverage is the same rule in both; a few pixels may differ where depth ties decide.
  EXPECT_LT(far, int(exact.colour.size() / 500));  // measured: 0
}

// Draws a smooth, depth-LESS, full-colour-mask mesh (a specialised key), orthographic and
// perspective, and returns the statistics.
GLCompatStats drawSpecialisedKey() {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glShadeModel(GL_SMOOTH);
  gl_compatResetStats();
  Rng rng(5);
  ortho();
  randomTriangles(rng, 20, false);
  perspective();
  randomTriangles(rng, 20, true);
  return gltest::stats();
}

TEST(GenericPath, SpecialisedKeyRunsGenericOnlyWhenForced) {
  for (const char* value : {static_cast<const char*>(nullptr), "0", "1", "yes"}) {
    SCOPED_TRACE(value ? value : "(unset)");
    auto ctx = makeContext(value);
    ASSERT_TRUE(ctx->ok());
    const GLCompatStats s = drawSpecialisedKey();
    ASSERT_GT(s.trianglesRasterized, 10u);
    ASSERT_GT(s.perspectiveQuads, 0u);  // both the affine and the perspective variant ran
    const bool forced = value && std::strcmp(value, "0") != 0;
    if (forced) EXPECT_GT(s.genericPathDraws, 0u);
    else EXPECT_EQ(s.genericPathDraws, 0u);
  }
}

TEST(GenericPath, GenericPathDrawsCountsDrawsNotTriangles) {
  // gl_compat.h: "genericPathDraws: draws that ran the unspecialised path", beside "draws:
  // glEnd / array draws that reached the rasterizer". One glBegin/glEnd of 20 triangles is one
  // draw.
  auto ctx = makeContext("1");
  ASSERT_TRUE(ctx->ok());
  ortho();
  gl_compatResetStats();
  Rng rng(6);
  randomTriangles(rng, 20, false);
  const GLCompatStats s = gltest::stats();
  EXPECT_EQ(s.draws, 1u);
  EXPECT_GT(s.trianglesRasterized, 10u);
  EXPECT_EQ(s.genericPathDraws, 1u);
  EXPECT_LE(s.genericPathDraws, s.draws);
}

}  // namespace
