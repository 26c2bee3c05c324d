// src/state/TextureApi.h — what the texture entry points (api_texture_*.cpp) and the queries
// share: target decoding and the object a target names on the active unit.
#pragma once
#include <GL/gl.h>
#include <GL/glext.h>

#include "state/Context.h"

namespace gl_compat {

// Binding slot of a bindable target (TEXTURE_1D/2D/3D, CUBE_MAP), or -1.
inline int bindSlot(GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D: return kTex1D;
    case GL_TEXTURE_2D: return kTex2D;
    case GL_TEXTURE_3D: return kTex3D;
    case GL_TEXTURE_CUBE_MAP: return kTexCube;
    default: return -1;
  }
}

// Dimensions of an image target: 1, 2 or 3 (proxies included), 0 for anything else.
inline int imageTargetDims(GLenum target, bool* proxy) {
  *proxy = false;
  switch (target) {
    case GL_TEXTURE_1D: return 1;
    case GL_TEXTURE_2D: return 2;
    case GL_TEXTURE_3D: return 3;
    case GL_PROXY_TEXTURE_1D: *proxy = true; return 1;
    case GL_PROXY_TEXTURE_2D: *proxy = true; return 2;
    case GL_PROXY_TEXTURE_3D: *proxy = true; return 3;
    default: return 0;
  }
}

// The object bound to `target` on the active unit (or the proxy object), nullptr if the
// target is not an image target of `dims` dimensions.
inline TextureObject* imageTargetObject(Context& c, GLenum target, int dims, bool* proxy) {
  if (imageTargetDims(target, proxy) != dims) return nullptr;
  if (*proxy) return &c.st.tex.proxies[dims - 1];
  return c.st.tex.units[c.st.activeTexture].bound[dims - 1];
}

inline int maxLevels(int dims) { return dims == 3 ? kMax3DTextureLevels : kMaxTextureLevels; }

}  // namespace gl_compat
