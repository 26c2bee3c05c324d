// tests/unit/ThreadsTest.cpp — GL_COMPAT_THREADS changes nothing but the speed (DESIGN.md
// Numerics: bit-identical whatever the thread count). Each scene is rendered in a fresh context
// with GL_COMPAT_THREADS=1 (the single-threaded path) and again with 2, 3 and 8, in both
// numerics profiles, into an even and an odd-sized buffer (odd widths put 2x2 quads across the
// right border, whose dead lanes must not reach into another tile); colour buffer, depth buffer
// and every stats counter must be identical. The scenes: a 100k-triangle jittered mesh with
// per-vertex depth (more triangles than the binner keeps at once), big overlapping triangles
// under several depth functions and masks, clipped perspective geometry with user clip planes
// and batched GL_QUADS, and flat shading with colour masks, scissor, strips, fans and
// polygons. Contexts rendering on several threads at once must not wait for each other.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "GLTestUtil.h"

namespace {

using gltest::Rng;

struct Frame {
  std::vector<uint32_t> color;
  std::vector<uint8_t> depth;
  GLCompatStats stats{};
};

// Sets GL_COMPAT_THREADS for the contexts created in its lifetime; restores it after.
struct ThreadsEnv : gltest::ScopedEnv {
  explicit ThreadsEnv(unsigned n) : ScopedEnv("GL_COMPAT_THREADS", std::to_string(n).c_str()) {}
};

using Scene = std::function<void(int w, int h)>;

// Renders a scene into a fresh context; GL_COMPAT_THREADS must already be set.
Frame renderHere(GLCompatProfile profile, int w, int h, int depthBits, const Scene& scene) {
  gltest::Context ctx(w, h, depthBits);
  EXPECT_TRUE(ctx.ok());
  Frame f;
  if (!ctx.ok()) return f;
  gl_compatSetProfile(profile);
  glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl_compatResetStats();
  scene(w, h);
  f.stats = gltest::stats();  // glFinish first
  f.color = ctx.read();
  GLint dw = 0, dh = 0, bpv = 0;
  void* d = nullptr;
  if (OSMesaGetDepthBuffer(ctx.handle(), &dw, &dh, &bpv, &d) && d) {
    const uint8_t* p = static_cast<const uint8_t*>(d);
    f.depth.assign(p, p + size_t(dw) * size_t(dh) * size_t(bpv));
  }
  EXPECT_TRUE(ctx.guardsIntact());
  return f;
}

Frame render(unsigned threads, GLCompatProfile profile, int w, int h, int depthBits, const Scene& scene) {
  ThreadsEnv env(threads);
  return renderHere(profile, w, h, depthBits, scene);
}

void expectSame(const Frame& ref, const Frame& got, const std::string& what) {
  ASSERT_EQ(ref.color.size(), got.color.size()) << what;
  size_t diff = 0, first = 0;
  for (size_t i = 0; i < ref.color.size(); ++i)
    if (ref.color[i] != got.color[i] && diff++ == 0) first = i;
  EXPECT_EQ(diff, 0u) << what << ": colour differs at " << diff << " pixels, first at index " << first;
  EXPECT_TRUE(ref.depth == got.depth) << what << ": depth buffer differs";
  EXPECT_EQ(std::memcmp(&ref.stats, &got.stats, sizeof(GLCompatStats)), 0)
      << what << ": stats differ (fragmentsShaded " << ref.stats.fragmentsShaded << " vs "
      << got.stats.fragmentsShaded << ", quadsShaded " << ref.stats.quadsShaded << " vs "
      << got.stats.quadsShaded << ")";
}

void randomColour(Rng& r) { glColor4f(float(r.uniform()), float(r.uniform()), float(r.uniform()), float(r.uniform())); }

// A jittered grid of cells x cells quads (2 triangles each) over the window, every vertex with
// its own colour and depth, as one GL_TRIANGLES draw; neighbouring triangles share vertices.
void jitteredMesh(int w, int h, int cells, uint64_t seed) {
  gltest::windowOrtho(w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glShadeModel(GL_SMOOTH);
  Rng rng(seed);
  struct V {
    float x, y, z, c[4];
  };
  std::vector<V> v(size_t(cells + 1) * size_t(cells + 1));
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) {
      V& p = v[size_t(j) * size_t(cells + 1) + size_t(i)];
      const double jx = (i > 0 && i < cells) ? rng.uniform(-0.4, 0.4) : 0.0;
      const double jy = (j > 0 && j < cells) ? rng.uniform(-0.4, 0.4) : 0.0;
      p.x = float((i + jx) * w / cells);
      p.y = float((j + jy) * h / cells);
      p.z = float(rng.uniform(-0.9, 0.9));
      for (float& c : p.c) c = float(rng.uniform());
    }
  auto emit = [&](int i, int j) {
    const V& p = v[size_t(j) * size_t(cells + 1) + size_t(i)];
    glColor4fv(p.c);
    glVertex3f(p.x, p.y, p.z);
  };
  glBegin(GL_TRIANGLES);
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      if (rng.below(2)) {
        emit(i, j), emit(i + 1, j), emit(i + 1, j + 1);
        emit(i, j), emit(i + 1, j + 1), emit(i, j + 1);
      } else {
        emit(i, j), emit(i + 1, j), emit(i, j + 1);
        emit(i + 1, j), emit(i + 1, j + 1), emit(i, j + 1);
      }
    }
  glEnd();
}

// Big random triangles reaching past the window, drawn over each other under several depth
// functions (specialised LESS/LEQUAL and generic GREATER/EQUAL/NOTEQUAL), with and without
// depth writes, smooth and flat: the order in which a pixel receives them decides its value.
void bigOverlapping(int w, int h) {
  gltest::windowOrtho(w, h);
  glEnable(GL_DEPTH_TEST);
  Rng rng(7);
  const GLenum funcs[] = {GL_LESS, GL_LEQUAL, GL_GREATER, GL_EQUAL, GL_NOTEQUAL, GL_ALWAYS, GL_GEQUAL};
  for (int draw = 0; draw < 28; ++draw) {
    glDepthFunc(funcs[draw % 7]);
    glDepthMask(draw % 5 != 3);
    glShadeModel(draw % 3 == 0 ? GL_FLAT : GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < 6; ++t)
      for (int k = 0; k < 3; ++k) {
        randomColour(rng);
        // Some depths repeat exactly, so EQUAL and LEQUAL ties happen.
        const float z = rng.below(4) == 0 ? 0.25f : float(rng.uniform(-1.0, 1.0));
        glVertex3f(float(rng.uniform(-0.3, 1.3) * w), float(rng.uniform(-0.3, 1.3) * h), z);
      }
    glEnd();
  }
  glDepthMask(GL_TRUE);
}

// Perspective geometry cut by the near plane, the frustum sides and a user clip plane; batched
// GL_QUADS (split v1-v3 once a vertex needs clipping), a strip and a fan.
void clippedPerspective(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  gluPerspective(60.0, double(w) / h, 0.5, 40.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(25.0f, 1.0f, 0.3f, 0.0f);
  glTranslatef(0.0f, -1.0f, -3.0f);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glShadeModel(GL_SMOOTH);
  Rng rng(11);
  // A ground plane of quads running from behind the eye to far away.
  for (int row = 0; row < 12; ++row) {
    glBegin(GL_QUADS);
    for (int i = -6; i < 6; ++i) {
      const float z0 = 4.0f - 3.0f * row, z1 = z0 - 3.0f;
      randomColour(rng);
      glVertex3f(float(i), 0.0f, z0);
      randomColour(rng);
      glVertex3f(float(i + 1), 0.0f, z0);
      randomColour(rng);
      glVertex3f(float(i + 1), 0.0f, z1);
      randomColour(rng);
      glVertex3f(float(i), 0.0f, z1);
    }
    glEnd();
  }
  const GLdouble plane[4] = {1.0, 0.2, 0.0, 0.5};
  glClipPlane(GL_CLIP_PLANE0, plane);
  glEnable(GL_CLIP_PLANE0);
  glBegin(GL_TRIANGLE_STRIP);
  for (int i = 0; i < 40; ++i) {
    randomColour(rng);
    glVertex3f(float(i - 20) * 0.3f, float(i & 1) * 1.5f, float(rng.uniform(-8.0, 2.5)));
  }
  glEnd();
  glDisable(GL_CLIP_PLANE0);
  glBegin(GL_TRIANGLE_FAN);
  glColor3f(1, 1, 1);
  glVertex3f(0.0f, 1.0f, -2.0f);
  for (int i = 0; i <= 24; ++i) {
    randomColour(rng);
    const float a = float(i) * 0.2618f;
    glVertex3f(3.0f * std::cos(a), 1.0f + 3.0f * std::sin(a), 1.5f);
  }
  glEnd();
}

// Flat shading, colour masks, an odd scissor rectangle, strips, fans and polygons.
void flatMaskScissor(int w, int h) {
  gltest::windowOrtho(w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  Rng rng(23);
  for (int pass = 0; pass < 6; ++pass) {
    glShadeModel(pass & 1 ? GL_FLAT : GL_SMOOTH);
    glColorMask(pass != 1, pass != 2, pass % 3 != 0, pass != 4);
    if (pass >= 2) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(w / 7 + pass, h / 9 + 1, w / 2 + 2 * pass + 1, h / 2 + 3);
    } else {
      glDisable(GL_SCISSOR_TEST);
    }
    const GLenum modes[] = {GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_POLYGON, GL_QUAD_STRIP};
    glBegin(modes[pass % 4]);
    for (int i = 0; i < 30; ++i) {
      randomColour(rng);
      glVertex3f(float(rng.uniform(0.0, w)), float(rng.uniform(0.0, h)), float(rng.uniform(-1.0, 1.0)));
    }
    glEnd();
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 300; ++i) {
      randomColour(rng);
      const float cx = float(rng.uniform(0.0, w)), cy = float(rng.uniform(0.0, h));
      glVertex3f(cx, cy, float(rng.uniform(-1.0, 1.0)));
      glVertex3f(cx + float(rng.uniform(-40.0, 40.0)), cy + float(rng.uniform(-40.0, 40.0)), 0.0f);
      glVertex3f(cx + float(rng.uniform(-40.0, 40.0)), cy + float(rng.uniform(-40.0, 40.0)), 0.5f);
    }
    glEnd();
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_SCISSOR_TEST);
}

// Textured: a mipmapped ground plane in perspective (trilinear, MODULATE) and random textured
// triangles on two units (ADD on unit 1), so the tile workers share the samplers and the counters
// of λ and mip levels add up.
void texturedPlaneAndUnits(int w, int h) {
  Rng rng(31);
  auto texture = [&](GLenum minFilter) {
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    for (int l = 0, s = 64; s >= 1; ++l, s /= 2) {
      std::vector<uint8_t> img(size_t(s) * size_t(s) * 4);
      for (uint8_t& b : img) b = uint8_t(rng.below(256));
      glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.data());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(minFilter));
    glEnable(GL_TEXTURE_2D);
  };
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.1, 0.1, -0.1 * h / w, 0.1 * h / w, 0.1, 100.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  texture(GL_LINEAR_MIPMAP_LINEAR);
  glBegin(GL_QUADS);
  glColor3f(1, 0.9f, 0.8f);
  glTexCoord2f(0, 0); glVertex3f(-20, -1, -0.2f);
  glTexCoord2f(16, 0); glVertex3f(20, -1, -0.2f);
  glTexCoord2f(16, 16); glVertex3f(20, -1, -90);
  glTexCoord2f(0, 16); glVertex3f(-20, -1, -90);
  glEnd();
  glActiveTexture(GL_TEXTURE1);
  texture(GL_NEAREST_MIPMAP_LINEAR);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  gltest::windowOrtho(w, h);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < 600; ++i) {
    randomColour(rng);
    glMultiTexCoord2f(GL_TEXTURE0, float(rng.uniform(-2, 2)), float(rng.uniform(-2, 2)));
    glMultiTexCoord4f(GL_TEXTURE1, float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)), 0, float(rng.uniform(0.5, 2)));
    glVertex3f(float(rng.uniform(-20.0, w + 20.0)), float(rng.uniform(-20.0, h + 20.0)), float(rng.uniform(-1.0, 1.0)));
  }
  glEnd();
  glDisable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_TEXTURE_2D);
}

struct Case {
  const char* name;
  Scene scene;
};

const Case kCases[] = {
    {"mesh100k", [](int w, int h) { jitteredMesh(w, h, 224, 3); }},  // 100,352 triangles
    {"bigOverlapping", bigOverlapping},
    {"clippedPerspective", clippedPerspective},
    {"flatMaskScissor", flatMaskScissor},
    {"texturedPlaneAndUnits", texturedPlaneAndUnits},
};

class ThreadsTest : public ::testing::TestWithParam<GLCompatProfile> {};

TEST_P(ThreadsTest, EveryThreadCountGivesTheSameBuffersAndStats) {
  struct Size {
    int w, h, depthBits;
  };
  const Size sizes[] = {{256, 256, 24}, {301, 203, 16}};
  for (const Case& c : kCases) {
    for (const Size& sz : sizes) {
      const Frame ref = render(1, GetParam(), sz.w, sz.h, sz.depthBits, c.scene);
      ASSERT_FALSE(ref.color.empty());
      EXPECT_GT(ref.stats.fragmentsWritten, 0u) << c.name;
      for (unsigned threads : {2u, 3u, 8u}) {
        const Frame got = render(threads, GetParam(), sz.w, sz.h, sz.depthBits, c.scene);
        expectSame(ref, got,
                   std::string(c.name) + " " + std::to_string(sz.w) + "x" + std::to_string(sz.h) +
                       " GL_COMPAT_THREADS=" + std::to_string(threads));
      }
    }
  }
}

// A full-screen draw over many tiles, in a buffer big enough that every worker gets tiles.
TEST_P(ThreadsTest, LargeBufferFewTriangles) {
  const Scene scene = [](int w, int h) {
    jitteredMesh(w, h, 3, 5);
    bigOverlapping(w, h);
  };
  const Frame ref = render(1, GetParam(), 1031, 777, 24, scene);
  for (unsigned threads : {2u, 8u})
    expectSame(ref, render(threads, GetParam(), 1031, 777, 24, scene),
               "large GL_COMPAT_THREADS=" + std::to_string(threads));
}

INSTANTIATE_TEST_SUITE_P(Profiles, ThreadsTest, gltest::kProfiles, gltest::profileName);

// Contexts current on different threads rasterize at the same time, each with its own workers;
// none waits for another, and each gets the single-threaded pixels.
TEST(ThreadsContexts, ConcurrentContextsOnSeveralThreads) {
  const Scene scene = [](int w, int h) { jitteredMesh(w, h, 64, 9); };
  const Frame ref = render(1, GL_COMPAT_PROFILE_EXACT, 320, 240, 24, scene);
  ThreadsEnv env(2);
  std::vector<Frame> got(3);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < got.size(); ++i)
    threads.emplace_back([&, i] { got[i] = renderHere(GL_COMPAT_PROFILE_EXACT, 320, 240, 24, scene); });
  for (std::thread& t : threads) t.join();
  for (const Frame& f : got) expectSame(ref, f, "concurrent context");
}

// A context that never draws enough to start its workers, and one that does, are both
// destroyed cleanly (the sanitizer build checks for leaked threads and memory).
TEST(ThreadsContexts, CreateAndDestroyWithAndWithoutWorkers) {
  ThreadsEnv env(4);
  for (int i = 0; i < 3; ++i) {
    gltest::Context idle(64, 64);
    ASSERT_TRUE(idle.ok());
    glClear(GL_COLOR_BUFFER_BIT);
  }
  for (int i = 0; i < 3; ++i) {
    gltest::Context busy(512, 512);
    ASSERT_TRUE(busy.ok());
    jitteredMesh(512, 512, 4, 1);
    glFinish();
  }
}

}  // namespace
