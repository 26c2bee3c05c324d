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

// Cube map face of a face target (TEXTURE_CUBE_MAP_POSITIVE_X .. NEGATIVE_Z), or -1.
inline int cubeFace(GLenum target) {
  return target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z
             ? int(target - GL_TEXTURE_CUBE_MAP_POSITIVE_X)
             : -1;
}

// Dimensions of an image target: 1, 2 or 3 (proxies and cube map faces included: faces and the
// cube proxy are 2D images, §3.8.1), 0 for anything else.
inline int imageTargetDims(GLenum target, bool* proxy) {
  *proxy = false;
  if (cubeFace(target) >= 0) return 2;
  switch (target) {
    case GL_TEXTURE_1D: return 1;
    case GL_TEXTURE_2D: return 2;
    case GL_TEXTURE_3D: return 3;
    case GL_PROXY_TEXTURE_1D: *proxy = true; return 1;
    case GL_PROXY_TEXTURE_2D: *proxy = true; return 2;
    case GL_PROXY_TEXTURE_3D: *proxy = true; return 3;
    case GL_PROXY_TEXTURE_CUBE_MAP: *proxy = true; return 2;
    default: return 0;
  }
}

// An image target resolved on the active unit: the object whose images it names (the proxy
// object for proxies) and the face (0 unless a cube map face).
struct ImageTarget {
  TextureObject* obj = nullptr;  // null: not an image target of the entry point's dimensions
  int face = 0;
  bool proxy = false;
  bool cube = false;  // a face or the cube proxy: its images must be square (§3.8.1)
  TexImage& image(int level) const { return obj->image(face, level); }
};

inline ImageTarget imageTarget(Context& c, GLenum target, int dims) {
  ImageTarget t;
  if (imageTargetDims(target, &t.proxy) != dims) return t;
  const int face = cubeFace(target);
  t.cube = face >= 0 || target == GL_PROXY_TEXTURE_CUBE_MAP;
  t.face = face >= 0 ? face : 0;
  const int slot = t.cube ? kTexCube : dims - 1;
  t.obj = t.proxy ? &c.st.tex.proxies[slot] : c.st.tex.units[c.st.activeTexture].bound[slot];
  return t;
}

inline int maxLevels(int dims) { return dims == 3 ? kMax3DTextureLevels : kMaxTextureLevels; }

}  // namespace gl_compat
