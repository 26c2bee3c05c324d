// src/state/TextureState.h — the texture state of a context (GL 1.5 Tables 6.19–6.21): the
// texture objects and their name space (§3.8.12), the default objects (name 0, one per
// target), per-unit bindings (§3.8.15 / §2.7), the active and client-active units and
// the pixel-transfer scale/bias applied on upload (§3.6.5), and each unit's texture coordinate
// generation state (§2.10.4, state/TexGenState.h). Owned by GLState.
#pragma once
#include <GL/gl.h>

#include <array>
#include <memory>
#include <unordered_map>

#include "state/TexGenState.h"
#include "texture/TexEnv.h"
#include "texture/TextureObject.h"
#include "texture/Unpack.h"

namespace gl_compat {

inline constexpr int kTextureUnits = 8;  // = kMaxTextureUnits (GLState.h); Mesa's fixed-function count

struct TextureUnitState {
  std::array<TextureObject*, kTexTargetCount> bound{};  // never null once TextureState is built
  uint8_t enabled = 0;  // bit t: glEnable(GL_TEXTURE_1D/2D/3D/CUBE_MAP) for TexTarget t
  TexEnvState env;      // glTexEnv (texture/TexEnv.h)
  TexGenUnitState texGen;  // glTexGen and the TEXTURE_GEN_* enables (state/TexGenState.h)
};

struct TextureState {
  TextureState() {
    for (int t = 0; t < kTexTargetCount; ++t) {
      defaults[t].setTarget(TexTarget(t));
      for (auto& u : units) u.bound[t] = &defaults[t];
    }
  }
  TextureState(const TextureState&) = delete;
  TextureState& operator=(const TextureState&) = delete;

  std::array<TextureObject, kTexTargetCount> defaults;
  // Named objects. A name is "in use" once generated; the object behind it is created on
  // first bind (glIsTexture is false until then), as in the reference.
  std::unordered_map<GLuint, std::unique_ptr<TextureObject>> objects;
  std::unordered_map<GLuint, bool> generated;  // names generated and not deleted, not yet bound
  GLuint maxName = 0;  // the reference hands out max-ever + 1 (probed: bind 100 -> gen 101)
  std::array<TextureUnitState, kTextureUnits> units;
  GLuint clientActive = 0;  // GL_TEXTURE0 + this
  PixelTransfer transfer;
  // Proxy images (§3.8.1): only their level parameters exist. One object per proxy target
  // (indexed by TexTarget; the cube map proxy keeps its images as face 0).
  std::array<TextureObject, kTexTargetCount> proxies = [] {
    std::array<TextureObject, kTexTargetCount> p{};
    for (int t = 0; t < kTexTargetCount; ++t) p[t].setTarget(TexTarget(t));
    return p;
  }();
};

}  // namespace gl_compat
