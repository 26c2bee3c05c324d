// src/state/TexGenState.h — the texture coordinate generation state of one texture unit
// (GL 1.5 §2.10.4 / 2.11.4, Table 6.18): per coordinate S, T, R, Q its TEXTURE_GEN_MODE, its
// OBJECT_PLANE and its EYE_PLANE (stored already multiplied by the inverse of the modelview
// current when it was specified, as the reference stores and reads it back: SPEC_NOTES 1),
// and the TEXTURE_GEN_{S,T,R,Q} enables. Set by state/api_texgen.cpp, read at validation
// (texgen/TexGen.h).
#pragma once
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdint>

#include "state/Math.h"

namespace gl_compat {

struct TexGenCoordState {
  GLenum mode = GL_EYE_LINEAR;  // the spec's default for all four coordinates
  Vec4 objectPlane{0, 0, 0, 0};
  Vec4 eyePlane{0, 0, 0, 0};
};

struct TexGenUnitState {
  // Defaults (Table 6.18): S plane (1,0,0,0), T plane (0,1,0,0), R and Q zero.
  TexGenCoordState coord[4] = {{GL_EYE_LINEAR, {1, 0, 0, 0}, {1, 0, 0, 0}},
                               {GL_EYE_LINEAR, {0, 1, 0, 0}, {0, 1, 0, 0}},
                               {},
                               {}};
  uint8_t enabled = 0;  // bit c: GL_TEXTURE_GEN_S + c

  // Whether a generated coordinate of this unit needs the eye-space normal (sphere,
  // reflection and normal maps): decides whether glVertex records normals (Context::beginBatch).
  bool needsNormals() const {
    for (int c = 0; c < 4; ++c)
      if (((enabled >> c) & 1u) &&
          (coord[c].mode == GL_SPHERE_MAP || coord[c].mode == GL_REFLECTION_MAP || coord[c].mode == GL_NORMAL_MAP))
        return true;
    return false;
  }
};

}  // namespace gl_compat
