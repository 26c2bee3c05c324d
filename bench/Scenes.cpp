// bench/Scenes.cpp — the scenes the benchmark times, as GL 1.x immediate mode identical for
// gl_compat and the OSMesa reference. Every scene is a SceneDesc (SceneDesc.cpp: the one place
// holding geometry, camera and texture procedures, which the ground truth reads too); this file
// only turns a description into GL calls. State is set once in the constructor; draw() only
// issues primitives, so a frame measures rasterization and not state validation.
#include "Scenes.h"

#include <GL/gl.h>

#include <array>
#include <cstdint>
#include <vector>

#include "SceneDesc.h"

namespace gl_compat::bench {
namespace {

// Uploads the description's texture to the bound GL_TEXTURE_2D: the base level from the texel
// procedure and, for a mipmapped filter, every level below as 2x2 box averages (rounded),
// identically for both sides.
void uploadTexture(const DescTexture& t) {
  const int n = t.size;
  std::vector<uint8_t> level(static_cast<size_t>(n) * n * 4);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) t.texel(x, y, &level[(static_cast<size_t>(y) * n + x) * 4]);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, level.data());
  if (t.minFilter != DescMinFilter::LinearMipmapLinear) return;
  int size = n;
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

class DescribedScene final : public Scene {
 public:
  explicit DescribedScene(SceneDesc desc) : d_(std::move(desc)) {
    glViewport(0, 0, d_.size, d_.size);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (d_.projection == DescProjection::Frustum)
      glFrustum(d_.frustum[0], d_.frustum[1], d_.frustum[2], d_.frustum[3], d_.frustum[4], d_.frustum[5]);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    if (d_.translate[0] != 0 || d_.translate[1] != 0 || d_.translate[2] != 0)
      glTranslated(d_.translate[0], d_.translate[1], d_.translate[2]);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
    if (d_.texture.size > 0) {
      GLuint tex = 0;
      glGenTextures(1, &tex);
      glBindTexture(GL_TEXTURE_2D, tex);
      uploadTexture(d_.texture);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                      d_.texture.minFilter == DescMinFilter::Linear ? GL_LINEAR : GL_LINEAR_MIPMAP_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
      glEnable(GL_TEXTURE_2D);
    }
    if (d_.sphereMap) {
      glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
      glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
      glEnable(GL_TEXTURE_GEN_S);
      glEnable(GL_TEXTURE_GEN_T);
    }
  }

  void draw() override {
    const bool tex = d_.texture.size > 0 && !d_.sphereMap;
    glBegin(d_.prim == DescPrim::Quads ? GL_QUADS : GL_TRIANGLES);
    for (const DescVertex& v : d_.verts) {
      glColor3fv(v.color);
      if (d_.normals) glNormal3fv(v.normal);
      if (tex) glTexCoord2fv(v.tex);
      glVertex3fv(v.pos);
    }
    glEnd();
  }
  long long trianglesPerFrame() const override {
    const auto n = static_cast<long long>(d_.verts.size());
    return d_.prim == DescPrim::Quads ? n / 2 : n / 3;
  }

 private:
  SceneDesc d_;
};

template <const char* kName>
std::unique_ptr<Scene> make(int size) {
  SceneDesc d;
  describeScene(kName, size, d);
  return std::make_unique<DescribedScene>(std::move(d));
}

constexpr char kQuad[] = "quad", kTris8k[] = "tris8k", kTexQuad[] = "texquad", kTexQuadTri[] = "texquad_tri",
               kPlane[] = "plane", kCheckerPlane[] = "checker_plane", kSphereMap[] = "sphere_map",
               kRotated[] = "rotated_hifreq", kMagnified[] = "magnified", kGrid1k[] = "grid1k",
               kGrid10k[] = "grid10k", kGrid100k[] = "grid100k", kGrid1m[] = "grid1m";

// The table (DESIGN.md "Performance" anchors). Summaries starting with "[scaling]" mark the
// triangle-count series: run_bench.py times them for the scaling curve only, without truth.
constexpr std::array kScenes{
    SceneInfo{"quad", "full-screen smooth-shaded depth-tested quad", &make<kQuad>},
    SceneInfo{"tris8k", "8,192 small smooth-shaded depth-tested triangles (64x64 grid)", &make<kTris8k>},
    SceneInfo{"texquad", "full-screen bilinear textured quad, 256² RGBA8, s,t 0..4, MODULATE", &make<kTexQuad>},
    SceneInfo{"texquad_tri", "full-screen trilinear textured quad, 256² RGBA8 mipmapped, s,t 0..6 (λ≈0.58)",
              &make<kTexQuadTri>},
    SceneInfo{"plane", "trilinear ground plane to the horizon, 256² RGBA8 mipmapped, MODULATE", &make<kPlane>},
    SceneInfo{"checker_plane", "trilinear GL_REPEAT checkerboard ground plane to the horizon (ideal checker)",
              &make<kCheckerPlane>},
    SceneInfo{"sphere_map", "sphere-mapped sphere (SPHERE_MAP texgen, 9,216 triangles), trilinear checker",
              &make<kSphereMap>},
    SceneInfo{"rotated_hifreq", "quad rotated 30°, trilinear cosine stripes near Nyquist", &make<kRotated>},
    SceneInfo{"magnified", "16² texture bilinearly magnified to the full screen", &make<kMagnified>},
    SceneInfo{"grid1k", "[scaling] 968 smooth-shaded triangles (22x22 grid)", &make<kGrid1k>},
    SceneInfo{"grid10k", "[scaling] 10,082 smooth-shaded triangles (71x71 grid)", &make<kGrid10k>},
    SceneInfo{"grid100k", "[scaling] 100,352 smooth-shaded triangles (224x224 grid)", &make<kGrid100k>},
    SceneInfo{"grid1m", "[scaling] 999,698 smooth-shaded triangles (707x707 grid)", &make<kGrid1m>},
};

}  // namespace

std::span<const SceneInfo> sceneTable() { return kScenes; }

const SceneInfo* findScene(std::string_view name) {
  for (const SceneInfo& s : kScenes)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace gl_compat::bench
