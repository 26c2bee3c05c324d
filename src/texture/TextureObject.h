// src/texture/TextureObject.h — a texture object (GL 1.5 §3.8.11): its target, its sampler
// parameters (§3.8.4, Table 6.19 defaults) and its per-level images (§3.8.1, Table 6.20).
//
// Storage layout, chosen for sampling:
// - colour images: 4 bytes per texel, R,G,B,A in memory order, texel (x, y, z) at
//   ((z * height + y) * width + x) * 4, row 0 the bottom row (t = 0). The components are
//   already expanded as the sampler returns them (Table 3.23): LUMINANCE (L,L,L,1),
//   INTENSITY (I,I,I,I), ALPHA (0,0,0,A), LUMINANCE_ALPHA (L,L,L,A), RGB (R,G,B,1).
//   A reduced-precision component of b bits is quantised to b bits and stored widened
//   back to 8 by bit replication (Mesa's _mesa_unorm_to_unorm), so q = (v*(2^b-1)+127)/255
//   recovers the stored value exactly (glGetTexImage into wider types needs it).
// - depth images: one float per texel in [0, 1], already quantised to the format's depth
//   bits as the reference stores them (16/24 bits truncate; 32 is float).
// Borders are stripped at upload, as the reference does (SPEC_NOTES 0): width/height/depth
// are the interior sizes and the border is never stored.
#pragma once
#include <GL/gl.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "texture/TextureFormat.h"

namespace gl_compat {

// Levels 0 .. kMaxTextureLevels-1 (log2 of MAX_TEXTURE_SIZE 16384, plus 1) and 0..11 for 3D
// (MAX_3D_TEXTURE_SIZE 2048): the reference's limits.
inline constexpr int kMaxTextureSize = 16384;
inline constexpr int kMax3DTextureSize = 2048;
inline constexpr int kMaxTextureLevels = 15;
inline constexpr int kMax3DTextureLevels = 12;
inline constexpr float kMaxTextureLodBias = 16.0f;

// Cube maps (GL 1.5 §3.8.1, §3.8.6): six square faces, each its own mip chain, in the order of
// the face targets (+X, −X, +Y, −Y, +Z, −Z = TEXTURE_CUBE_MAP_POSITIVE_X + face).
inline constexpr int kCubeFaces = 6;
inline constexpr int kMaxCubeMapTextureSize = 16384;

// Binding slots per unit.
enum TexTarget : uint8_t { kTex1D = 0, kTex2D = 1, kTex3D = 2, kTexCube = 3, kTexTargetCount = 4 };

struct SamplerParams {  // Table 6.19 defaults
  GLenum minFilter = GL_NEAREST_MIPMAP_LINEAR;
  GLenum magFilter = GL_LINEAR;
  GLenum wrapS = GL_REPEAT, wrapT = GL_REPEAT, wrapR = GL_REPEAT;
  float borderColor[4] = {0, 0, 0, 0};
  float minLod = -1000.0f, maxLod = 1000.0f;
  GLint baseLevel = 0, maxLevel = 1000;
  float lodBias = 0.0f;
  GLboolean generateMipmap = GL_FALSE;
  GLenum compareMode = GL_NONE;
  GLenum compareFunc = GL_LEQUAL;
  GLenum depthTextureMode = GL_LUMINANCE;
};

struct TexImage {
  bool defined() const { return width > 0; }  // a zero-sized image is "no image" (§3.8.10)
  GLint internalFormat = GL_RGBA;  // as reported (TEXTURE_INTERNAL_FORMAT); RGBA when unset, as the reference
  InternalFormat fmt{};            // fmt.base == 0: never specified
  int width = 0, height = 0, depth = 0;
  std::vector<uint8_t> texels;     // colour: RGBA8 as described above
  std::vector<float> depthTexels;  // depth formats
};

struct TextureObject {
  GLuint name = 0;
  TexTarget target = kTex2D;
  SamplerParams sampler;
  float priority = 1.0f;
  // Level images, face-major: image(face, level) = levels[face * kMaxTextureLevels + level];
  // one face unless the object is a cube map.
  std::vector<TexImage> levels = std::vector<TexImage>(kMaxTextureLevels);

  void setTarget(TexTarget t) {
    target = t;
    levels.resize(size_t(kMaxTextureLevels) * (t == kTexCube ? kCubeFaces : 1));
  }
  TexImage& image(int face, int level) { return levels[size_t(face) * kMaxTextureLevels + size_t(level)]; }
  const TexImage& image(int face, int level) const {
    return levels[size_t(face) * kMaxTextureLevels + size_t(level)];
  }
};

}  // namespace gl_compat
