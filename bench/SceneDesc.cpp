// bench/SceneDesc.cpp — the geometry, camera and texture procedures of every bench scene (see
// SceneDesc.h). No GL here: Scenes.cpp turns a description into GL calls, Truth.cpp into the
// ground-truth image. The five original scenes (quad, tris8k, texquad, texquad_tri, plane)
// produce exactly the float values their earlier hand-written GL code submitted, so their images
// did not change when they moved here.
#include "SceneDesc.h"

#include <cmath>
#include <cstring>
#include <numbers>

namespace gl_compat::bench {
namespace {

DescVertex vtx(float x, float y, float z, float r = 1, float g = 1, float b = 1, float s = 0, float t = 0) {
  DescVertex v{};
  v.pos[0] = x, v.pos[1] = y, v.pos[2] = z;
  v.color[0] = r, v.color[1] = g, v.color[2] = b;
  v.tex[0] = s, v.tex[1] = t;
  return v;
}

// --- Texture procedures ---------------------------------------------------------------------

uint32_t hash2(uint32_t x, uint32_t y) {
  uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  return h;
}

// The issue-3 bench texture (256²): hashed texels over 16-texel checks, so no two neighbours
// are alike and a filter has real work. No analytic pattern: the truth is its bilinear base.
void hashedTexel(int x, int y, uint8_t p[4]) {
  const uint32_t h = hash2(static_cast<uint32_t>(x), static_cast<uint32_t>(y));
  const bool check = ((x >> 4) ^ (y >> 4)) & 1;
  p[0] = static_cast<uint8_t>(check ? 200 + (h & 31) : 40 + (h & 63));
  p[1] = static_cast<uint8_t>((h >> 8) & 0xff);
  p[2] = static_cast<uint8_t>(check ? 60 : 180 + ((h >> 16) & 63));
  p[3] = 255;
}

// The ideal checker: 8 x 8 checks per period, light and dark as the texel bytes say. The texels
// sample it at texel centres, which never lie on a check edge, so texels and pattern agree.
constexpr uint8_t kLight[3] = {230, 220, 90}, kDark[3] = {30, 50, 150};
void checkerColour(bool light, uint8_t p[4]) {
  for (int c = 0; c < 3; ++c) p[c] = light ? kLight[c] : kDark[c];
  p[3] = 255;
}
template <int kSize>
void checkerTexel(int x, int y, uint8_t p[4]) {
  constexpr int kShift = kSize == 64 ? 3 : 4;  // 8 checks per side
  checkerColour((((x >> kShift) ^ (y >> kShift)) & 1) != 0, p);
}
void checkerAnalytic(double s, double t, double rgb[3]) {
  const long long i = static_cast<long long>(std::floor(s * 8.0)), j = static_cast<long long>(std::floor(t * 8.0));
  const bool light = ((i ^ j) & 1) != 0;
  for (int c = 0; c < 3; ++c) rgb[c] = (light ? kLight[c] : kDark[c]) / 255.0;
}

// Cosine stripes: red varies with s (32 periods, 8 texels each at 256²), green with t
// (16 periods); texels are the pattern at their centres, rounded to bytes.
void stripesAnalytic(double s, double t, double rgb[3]) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  rgb[0] = (128.0 + 100.0 * std::cos(kTwoPi * 32.0 * s)) / 255.0;
  rgb[1] = (128.0 + 100.0 * std::cos(kTwoPi * 16.0 * t)) / 255.0;
  rgb[2] = 128.0 / 255.0;
}
void stripesTexel(int x, int y, uint8_t p[4]) {
  double rgb[3];
  stripesAnalytic((x + 0.5) / 256.0, (y + 0.5) / 256.0, rgb);
  for (int c = 0; c < 3; ++c) p[c] = static_cast<uint8_t>(std::lround(rgb[c] * 255.0));
  p[3] = 255;
}

// 16 x 16 hashed texels for the magnification scene: the truth is their bilinear reconstruction.
void smallTexel(int x, int y, uint8_t p[4]) {
  const uint32_t h = hash2(static_cast<uint32_t>(x) + 977u, static_cast<uint32_t>(y) + 131u);
  p[0] = static_cast<uint8_t>(h & 0xff);
  p[1] = static_cast<uint8_t>((h >> 8) & 0xff);
  p[2] = static_cast<uint8_t>((h >> 16) & 0xff);
  p[3] = 255;
}

// --- Scenes -----------------------------------------------------------------------------------

// quad: one full-screen, smooth-shaded quad with four distinct vertex colours (raw fill rate).
void fullScreenQuad(SceneDesc& d) {
  d.prim = DescPrim::Quads;
  d.verts = {vtx(-1.0f, -1.0f, 0.25f, 1.0f, 0.1f, 0.1f), vtx(1.0f, -1.0f, 0.0f, 0.1f, 1.0f, 0.1f),
             vtx(1.0f, 1.0f, -0.25f, 0.1f, 0.1f, 1.0f), vtx(-1.0f, 1.0f, 0.0f, 0.9f, 0.9f, 0.2f)};
}

// tris8k and the grid* scaling scenes: cells x cells grid over the viewport, two triangles per
// cell, colour and depth functions of the grid vertex (a small integer hash), so neighbouring
// triangles share them and the image is continuous.
void triangleGrid(SceneDesc& d, int cells) {
  auto gridVertex = [cells](int i, int j) {
    uint32_t h = (static_cast<uint32_t>(i) * 73856093u) ^ (static_cast<uint32_t>(j) * 19349663u);
    h ^= h >> 13;
    h *= 0x5bd1e995u;
    h ^= h >> 15;
    DescVertex v{};
    v.color[0] = 0.2f + 0.8f * static_cast<float>(h & 0xff) / 255.0f;
    v.color[1] = 0.2f + 0.8f * static_cast<float>((h >> 8) & 0xff) / 255.0f;
    v.color[2] = 0.2f + 0.8f * static_cast<float>((h >> 16) & 0xff) / 255.0f;
    v.pos[0] = -1.0f + 2.0f * static_cast<float>(i) / static_cast<float>(cells);
    v.pos[1] = -1.0f + 2.0f * static_cast<float>(j) / static_cast<float>(cells);
    v.pos[2] = -0.5f + static_cast<float>((h >> 24) & 0xff) / 255.0f;  // in [-0.5, 0.5]
    return v;
  };
  d.verts.reserve(static_cast<size_t>(cells) * cells * 6);
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      const DescVertex a = gridVertex(i, j), b = gridVertex(i + 1, j);
      const DescVertex c = gridVertex(i + 1, j + 1), e = gridVertex(i, j + 1);
      for (const DescVertex& v : {a, b, c, a, c, e}) d.verts.push_back(v);  // CCW, diagonal a–c
    }
}

// texquad / texquad_tri: a full-screen textured quad with coordinates 0..repeat (at 1024²,
// repeat 4 is one texel per pixel; repeat 6 gives λ = log2(1.5), two levels really blend).
void texturedQuad(SceneDesc& d, DescMinFilter filter, float repeat) {
  d.prim = DescPrim::Quads;
  d.texture = {256, filter, &hashedTexel, nullptr};
  d.verts = {vtx(-1, -1, 0.25f, 1, 1, 1, 0, 0), vtx(1, -1, 0.0f, 1, 1, 1, repeat, 0),
             vtx(1, 1, -0.25f, 1, 1, 1, repeat, repeat), vtx(-1, 1, 0.0f, 1, 1, 1, 0, repeat)};
}

// plane / checker_plane: the plane y = -1 seen from the origin looking down -z through
// glFrustum(-0.1, 0.1, -0.1, 0.1, 0.1, 1000); the far edge at z = -900 lies just below the
// horizon, the near edge at z = -0.1 below the bottom of the screen.
void groundPlane(SceneDesc& d, float sRepeat, float tRepeat) {
  d.projection = DescProjection::Frustum;
  const double f[6] = {-0.1, 0.1, -0.1, 0.1, 0.1, 1000.0};
  std::memcpy(d.frustum, f, sizeof f);
  d.prim = DescPrim::Quads;
  d.verts = {vtx(-100, -1, -0.1f, 1, 1, 1, 0, 0), vtx(100, -1, -0.1f, 1, 1, 1, sRepeat, 0),
             vtx(100, -1, -900, 1, 1, 1, sRepeat, tRepeat), vtx(-100, -1, -900, 1, 1, 1, 0, tRepeat)};
}

// sphere_map: a unit sphere (48 stacks x 96 slices, 9,216 triangles) at z = -3 through
// glFrustum(-0.4, 0.4, -0.4, 0.4, 1, 10), GL_SPHERE_MAP texgen on S and T, a trilinear checker.
// Normals are the unit positions (the modelview is a translation, so they stay unit).
void sphereMapped(SceneDesc& d) {
  d.projection = DescProjection::Frustum;
  const double f[6] = {-0.4, 0.4, -0.4, 0.4, 1.0, 10.0};
  std::memcpy(d.frustum, f, sizeof f);
  d.translate[2] = -3.0;
  d.normals = true;
  d.sphereMap = true;
  d.texture = {128, DescMinFilter::LinearMipmapLinear, &checkerTexel<128>, &checkerAnalytic};
  constexpr int kStacks = 48, kSlices = 96;
  auto at = [](int i, int j) {
    const double theta = std::numbers::pi * i / kStacks, phi = 2.0 * std::numbers::pi * j / kSlices;
    const float x = static_cast<float>(std::sin(theta) * std::cos(phi));
    const float y = static_cast<float>(std::cos(theta));
    const float z = static_cast<float>(std::sin(theta) * std::sin(phi));
    DescVertex v = vtx(x, y, z);
    v.normal[0] = x, v.normal[1] = y, v.normal[2] = z;
    return v;
  };
  for (int i = 0; i < kStacks; ++i)
    for (int j = 0; j < kSlices; ++j) {
      const DescVertex a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), e = at(i, j + 1);
      for (const DescVertex& v : {a, b, c, a, c, e}) d.verts.push_back(v);
    }
}

// rotated_hifreq: a square of half-side 0.7 rotated by 30° about the view axis, cosine stripes
// repeated 4 times across it, trilinear: at 512² about 2.9 texels and 0.36 stripe periods per
// pixel on s — near Nyquist, where box filtering and mipmapping part ways.
void rotatedStripes(SceneDesc& d) {
  d.prim = DescPrim::Quads;
  d.texture = {256, DescMinFilter::LinearMipmapLinear, &stripesTexel, &stripesAnalytic};
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  const double corners[4][2] = {{-0.7, -0.7}, {0.7, -0.7}, {0.7, 0.7}, {-0.7, 0.7}};
  const float st[4][2] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  for (int k = 0; k < 4; ++k) {
    const double x = c * corners[k][0] - s * corners[k][1], y = s * corners[k][0] + c * corners[k][1];
    d.verts.push_back(vtx(static_cast<float>(x), static_cast<float>(y), 0, 1, 1, 1, st[k][0], st[k][1]));
  }
}

// magnified: 16 x 16 hashed texels bilinearly magnified over the whole viewport (32 pixels per
// texel at 512²), the texture window shifted by a fraction of a texel so texel centres do not
// fall on pixel centres.
void magnified(SceneDesc& d) {
  d.prim = DescPrim::Quads;
  d.texture = {16, DescMinFilter::Linear, &smallTexel, nullptr};
  const float s0 = 0.013f, s1 = 0.913f, t0 = 0.041f, t1 = 0.977f;
  d.verts = {vtx(-1, -1, 0, 1, 1, 1, s0, t0), vtx(1, -1, 0, 1, 1, 1, s1, t0), vtx(1, 1, 0, 1, 1, 1, s1, t1),
             vtx(-1, 1, 0, 1, 1, 1, s0, t1)};
}

void fnv(uint64_t& h, const void* p, size_t n) {
  const auto* b = static_cast<const unsigned char*>(p);
  for (size_t i = 0; i < n; ++i) {
    h ^= b[i];
    h *= 1099511628211ull;
  }
}

}  // namespace

bool describeScene(std::string_view name, int size, SceneDesc& d) {
  d = SceneDesc{};
  d.size = size;
  if (name == "quad") fullScreenQuad(d);
  else if (name == "tris8k") triangleGrid(d, 64);
  else if (name == "grid1k") triangleGrid(d, 22);     //     968 triangles
  else if (name == "grid10k") triangleGrid(d, 71);    //  10,082
  else if (name == "grid100k") triangleGrid(d, 224);  // 100,352
  else if (name == "grid1m") triangleGrid(d, 707);    // 999,698
  else if (name == "texquad") texturedQuad(d, DescMinFilter::Linear, 4.0f);
  else if (name == "texquad_tri") texturedQuad(d, DescMinFilter::LinearMipmapLinear, 6.0f);
  else if (name == "plane") {
    groundPlane(d, 64, 64);
    d.texture = {256, DescMinFilter::LinearMipmapLinear, &hashedTexel, nullptr};
  } else if (name == "checker_plane") {
    // Texture coordinates are world x and z over 2: one check is 0.25 world units, 64 pixels
    // wide at the bottom of a 512² image, far below a pixel at the horizon.
    groundPlane(d, 100, 450);
    d.texture = {64, DescMinFilter::LinearMipmapLinear, &checkerTexel<64>, &checkerAnalytic};
  } else if (name == "sphere_map") sphereMapped(d);
  else if (name == "rotated_hifreq") rotatedStripes(d);
  else if (name == "magnified") magnified(d);
  else return false;
  return true;
}

uint64_t describeDigest(const SceneDesc& d) {
  uint64_t h = 1469598103934665603ull;
  fnv(h, &d.size, sizeof d.size);
  const int flags[5] = {static_cast<int>(d.projection), static_cast<int>(d.prim), d.normals, d.sphereMap,
                        static_cast<int>(d.texture.minFilter)};
  fnv(h, flags, sizeof flags);
  fnv(h, d.frustum, sizeof d.frustum);
  fnv(h, d.translate, sizeof d.translate);
  fnv(h, d.verts.data(), d.verts.size() * sizeof(DescVertex));
  fnv(h, &d.texture.size, sizeof d.texture.size);
  if (d.texture.texel)
    for (int y = 0; y < d.texture.size; ++y)
      for (int x = 0; x < d.texture.size; ++x) {
        uint8_t p[4];
        d.texture.texel(x, y, p);
        fnv(h, p, 4);
      }
  if (d.texture.analytic)
    for (int k = 0; k < 64; ++k) {
      double rgb[3];
      d.texture.analytic(0.0137 * k * k, 0.0291 * k, rgb);
      fnv(h, rgb, sizeof rgb);
    }
  return h;
}

}  // namespace gl_compat::bench
