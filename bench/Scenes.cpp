// bench/Scenes.cpp — the scenes the benchmark times: plain GL 1.x immediate mode, identical for
// gl_compat and the OSMesa reference. Each scene sets its state once in its constructor; draw()
// only issues primitives, so a frame measures rasterization and not state validation.
#include "Scenes.h"

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <vector>

namespace gl_compat::bench {
namespace {

// Identity matrices, depth test GL_LESS, smooth shading: the common state of the untextured
// scenes. Vertices are then given directly in normalized device coordinates.
void setupFlatNdc(int size) {
  glViewport(0, 0, size, size);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glShadeModel(GL_SMOOTH);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_TEXTURE_2D);
}

// quad: one full-screen, smooth-shaded, depth-tested quad with four distinct vertex colours.
// Measures raw fill rate: every pixel covered exactly once.
class FullScreenQuad final : public Scene {
 public:
  explicit FullScreenQuad(int size) { setupFlatNdc(size); }
  void draw() override {
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.1f, 0.1f);
    glVertex3f(-1.0f, -1.0f, 0.25f);
    glColor3f(0.1f, 1.0f, 0.1f);
    glVertex3f(1.0f, -1.0f, 0.0f);
    glColor3f(0.1f, 0.1f, 1.0f);
    glVertex3f(1.0f, 1.0f, -0.25f);
    glColor3f(0.9f, 0.9f, 0.2f);
    glVertex3f(-1.0f, 1.0f, 0.0f);
    glEnd();
  }
  long long trianglesPerFrame() const override { return 2; }
};

// tris8k: a 64×64 grid of cells over the whole viewport, two triangles per cell (8,192), all
// smooth-shaded and depth-tested. At 1024×1024 a triangle covers 128 pixels, so per-triangle
// setup cost shows. The vertex data is precomputed; draw() is one glBegin/glEnd of
// glColor3fv/glVertex3fv pairs, the way legacy programs feed small geometry.
class TriangleGrid final : public Scene {
 public:
  static constexpr int kCells = 64;

  explicit TriangleGrid(int size) {
    setupFlatNdc(size);
    // Colour and depth are functions of the grid vertex, so neighbouring triangles share them
    // and the image is continuous; a small integer hash gives varied colours without libm.
    auto gridVertex = [](int i, int j) {
      Vertex v{};
      uint32_t h = (static_cast<uint32_t>(i) * 73856093u) ^ (static_cast<uint32_t>(j) * 19349663u);
      h ^= h >> 13;
      h *= 0x5bd1e995u;
      h ^= h >> 15;
      v.color[0] = 0.2f + 0.8f * static_cast<float>(h & 0xff) / 255.0f;
      v.color[1] = 0.2f + 0.8f * static_cast<float>((h >> 8) & 0xff) / 255.0f;
      v.color[2] = 0.2f + 0.8f * static_cast<float>((h >> 16) & 0xff) / 255.0f;
      v.pos[0] = -1.0f + 2.0f * static_cast<float>(i) / kCells;
      v.pos[1] = -1.0f + 2.0f * static_cast<float>(j) / kCells;
      v.pos[2] = -0.5f + static_cast<float>((h >> 24) & 0xff) / 255.0f;  // in [-0.5, 0.5]
      return v;
    };
    verts_.reserve(static_cast<size_t>(kCells) * kCells * 6);
    for (int j = 0; j < kCells; ++j) {
      for (int i = 0; i < kCells; ++i) {
        const Vertex a = gridVertex(i, j), b = gridVertex(i + 1, j);
        const Vertex c = gridVertex(i + 1, j + 1), d = gridVertex(i, j + 1);
        // Counter-clockwise, split along the a–c diagonal.
        for (const Vertex& v : {a, b, c, a, c, d}) verts_.push_back(v);
      }
    }
  }

  void draw() override {
    glBegin(GL_TRIANGLES);
    for (const Vertex& v : verts_) {
      glColor3fv(v.color);
      glVertex3fv(v.pos);
    }
    glEnd();
  }
  long long trianglesPerFrame() const override {
    return static_cast<long long>(verts_.size() / 3);
  }

 private:
  struct Vertex {
    GLfloat color[3];
    GLfloat pos[3];
  };
  std::vector<Vertex> verts_;
};

// --- Textured scenes (issue 3 bench): 256x256 RGBA8 texture, MODULATE with a white vertex
// colour, depth test on. The texture is a hashed pattern (no two neighbouring texels alike, so a
// filter has real work) with its mip chain made here by a 2x2 box, identically for both sides.
constexpr int kTexSize = 256;

uint32_t hash2(uint32_t x, uint32_t y) {
  uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  return h;
}

// Uploads the pattern to the bound GL_TEXTURE_2D with every mip level when `mipmaps`.
void uploadPattern(bool mipmaps) {
  std::vector<uint8_t> level(static_cast<size_t>(kTexSize) * kTexSize * 4);
  for (int y = 0; y < kTexSize; ++y)
    for (int x = 0; x < kTexSize; ++x) {
      const uint32_t h = hash2(static_cast<uint32_t>(x), static_cast<uint32_t>(y));
      uint8_t* p = &level[(static_cast<size_t>(y) * kTexSize + x) * 4];
      const bool check = ((x >> 4) ^ (y >> 4)) & 1;
      p[0] = static_cast<uint8_t>(check ? 200 + (h & 31) : 40 + (h & 63));
      p[1] = static_cast<uint8_t>((h >> 8) & 0xff);
      p[2] = static_cast<uint8_t>(check ? 60 : 180 + ((h >> 16) & 63));
      p[3] = 255;
    }
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, kTexSize, kTexSize, 0, GL_RGBA, GL_UNSIGNED_BYTE, level.data());
  if (!mipmaps) return;
  int size = kTexSize;
  for (int l = 1; size > 1; ++l) {
    const int half = size / 2;
    std::vector<uint8_t> next(static_cast<size_t>(half) * half * 4);
    for (int y = 0; y < half; ++y)
      for (int x = 0; x < half; ++x)
        for (int c = 0; c < 4; ++c) {
          auto at = [&](int xx, int yy) { return level[(static_cast<size_t>(yy) * size + xx) * 4 + c]; };
          next[(static_cast<size_t>(y) * half + x) * 4 + c] = static_cast<uint8_t>(
              (at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) + at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1) + 2) / 4);
        }
    level.swap(next);
    size = half;
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE, level.data());
  }
}

void setupTextured(int size, GLenum minFilter) {
  setupFlatNdc(size);
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  uploadPattern(minFilter != GL_LINEAR && minFilter != GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(minFilter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glEnable(GL_TEXTURE_2D);
}

// texquad / texquad_tri: a full-screen textured quad with coordinates 0..repeat. At 1024x1024,
// repeat 4 is one texel per pixel (bilinear); repeat 6 gives λ = log2(1.5) ≈ 0.58, so two
// levels really blend (trilinear).
class TexturedQuad final : public Scene {
 public:
  TexturedQuad(int size, GLenum minFilter, float repeat) : repeat_(repeat) { setupTextured(size, minFilter); }
  void draw() override {
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1);
    glTexCoord2f(0, 0);
    glVertex3f(-1, -1, 0.25f);
    glTexCoord2f(repeat_, 0);
    glVertex3f(1, -1, 0.0f);
    glTexCoord2f(repeat_, repeat_);
    glVertex3f(1, 1, -0.25f);
    glTexCoord2f(0, repeat_);
    glVertex3f(-1, 1, 0.0f);
    glEnd();
  }
  long long trianglesPerFrame() const override { return 2; }

 private:
  float repeat_;
};

// plane: a trilinear ground plane from the bottom of the screen to the horizon, in perspective,
// the texture repeated 64 times along it: every level of the chain is used.
class GroundPlane final : public Scene {
 public:
  explicit GroundPlane(int size) {
    setupTextured(size, GL_LINEAR_MIPMAP_LINEAR);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.1, 0.1, -0.1, 0.1, 0.1, 1000.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
  }
  void draw() override {
    // The plane y = -1 seen from the origin looking down -z; the far edge at z = -900 lies just
    // below the horizon, the near edge at z = -0.1 below the bottom of the screen.
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1);
    glTexCoord2f(0, 0);
    glVertex3f(-100, -1, -0.1f);
    glTexCoord2f(64, 0);
    glVertex3f(100, -1, -0.1f);
    glTexCoord2f(64, 64);
    glVertex3f(100, -1, -900);
    glTexCoord2f(0, 64);
    glVertex3f(-100, -1, -900);
    glEnd();
  }
  long long trianglesPerFrame() const override { return 2; }
};

std::unique_ptr<Scene> makeTexQuadBilinear(int size) {
  return std::make_unique<TexturedQuad>(size, GL_LINEAR, 4.0f);
}
std::unique_ptr<Scene> makeTexQuadTrilinear(int size) {
  return std::make_unique<TexturedQuad>(size, GL_LINEAR_MIPMAP_LINEAR, 6.0f);
}

template <class S>
std::unique_ptr<Scene> make(int size) {
  return std::make_unique<S>(size);
}

// The table (DESIGN.md "Performance" anchors).
constexpr std::array kScenes{
    SceneInfo{"quad", "full-screen smooth-shaded depth-tested quad", &make<FullScreenQuad>},
    SceneInfo{"tris8k", "8,192 small smooth-shaded depth-tested triangles (64x64 grid)",
              &make<TriangleGrid>},
    SceneInfo{"texquad", "full-screen bilinear textured quad, 256² RGBA8, s,t 0..4, MODULATE",
              &makeTexQuadBilinear},
    SceneInfo{"texquad_tri", "full-screen trilinear textured quad, 256² RGBA8 mipmapped, s,t 0..6 (λ≈0.58)",
              &makeTexQuadTrilinear},
    SceneInfo{"plane", "trilinear ground plane to the horizon, 256² RGBA8 mipmapped, MODULATE",
              &make<GroundPlane>},
};

}  // namespace

std::span<const SceneInfo> sceneTable() { return kScenes; }

const SceneInfo* findScene(std::string_view name) {
  for (const SceneInfo& s : kScenes)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace gl_compat::bench
