// bench/SceneDesc.h — the one description of every bench scene, read both by the GL drawing code
// (Scenes.cpp, built into bench_ours and bench_ref) and by the ground-truth evaluator
// (Truth.cpp, bench_truth). It holds no GL calls: camera and projection as the GL calls that
// build them, the primitives with their float attributes exactly as they are submitted, and the
// texture as two procedures — the texel bytes of the base level (what glTexImage2D receives) and,
// where the scene defines one, the continuous analytic pattern the texels sample. Because both
// sides read these numbers, the image we judge and the truth we judge it by cannot drift apart.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace gl_compat::bench {

// One vertex as submitted: glColor3fv(color), glNormal3fv(normal) (if the scene has normals),
// glTexCoord2fv(tex) (if textured without texgen), glVertex3fv(pos). Floats on purpose: the
// truth promotes the very same values to double.
struct DescVertex {
  float pos[3];
  float color[3];
  float normal[3];
  float tex[2];
};

enum class DescPrim { Triangles, Quads };
enum class DescProjection { Identity, Frustum };
enum class DescMinFilter { Linear, LinearMipmapLinear };

struct DescTexture {
  int size = 0;  // square, a power of two; 0: untextured
  DescMinFilter minFilter = DescMinFilter::Linear;
  // Base level texel (x, y) as RGBA bytes: what the GL side uploads (its mip levels are 2x2 box
  // averages of this, made in Scenes.cpp) and what the truth bilinearly reconstructs when the
  // scene has no analytic pattern. Wrap is GL_REPEAT on both axes, magnification GL_LINEAR.
  void (*texel)(int x, int y, uint8_t rgba[4]) = nullptr;
  // The continuous pattern at (s, t), RGB in [0, 1], periodic with period 1, or nullptr (then the
  // truth uses the bilinear reconstruction of the base level).
  void (*analytic)(double s, double t, double rgb[3]) = nullptr;
};

struct SceneDesc {
  int size = 0;  // size x size viewport
  DescProjection projection = DescProjection::Identity;
  double frustum[6] = {};       // glFrustum(l, r, b, t, n, f) when projection == Frustum
  double translate[3] = {};     // modelview: glTranslated(translate) (identity when all zero)
  bool normals = false;         // glNormal3fv per vertex
  bool sphereMap = false;       // GL_SPHERE_MAP texgen on S and T (texcoords then unused)
  DescPrim prim = DescPrim::Triangles;
  std::vector<DescVertex> verts;
  DescTexture texture;          // MODULATE with the vertex colour when size > 0
  // Always: depth test GL_LESS, smooth shading, no culling, no blending, cleared to black.
};

// Fills `out` with the scene called `name` for a size x size viewport; false if there is none.
bool describeScene(std::string_view name, int size, SceneDesc& out);

// A 64-bit digest of everything in the description that decides pixels (vertices, camera,
// texture texels and pattern at probe points): the ground-truth cache key beside name and size.
uint64_t describeDigest(const SceneDesc& d);

}  // namespace gl_compat::bench
