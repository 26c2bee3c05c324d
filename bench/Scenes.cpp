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

template <class S>
std::unique_ptr<Scene> make(int size) {
  return std::make_unique<S>(size);
}

// The table. Textured scenes (bilinear quad, trilinear quad and ground plane, textured grid —
// DESIGN.md "Performance" anchors) join here.
constexpr std::array kScenes{
    SceneInfo{"quad", "full-screen smooth-shaded depth-tested quad", &make<FullScreenQuad>},
    SceneInfo{"tris8k", "8,192 small smooth-shaded depth-tested triangles (64x64 grid)",
              &make<TriangleGrid>},
};

}  // namespace

std::span<const SceneInfo> sceneTable() { return kScenes; }

const SceneInfo* findScene(std::string_view name) {
  for (const SceneInfo& s : kScenes)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace gl_compat::bench
