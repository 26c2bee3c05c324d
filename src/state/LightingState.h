// src/state/LightingState.h — the lighting state of GL 1.5 §2.14.1–2.14.3 (Tables 6.10–6.12):
// eight light sources, the light model, the front and back materials, colour material and
// the LIGHTING / LIGHTi / COLOR_MATERIAL enables. Set by state/api_lighting.cpp, read at
// validation (lighting/Lighting.h).
//
// Positions and spot directions are stored in eye space, as the spec and the reference store
// and read them back (probed): the position times the modelview current when it was given,
// the spot direction times that modelview's upper 3x3. Values are kept unclamped (§2.14.1).
#pragma once
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdint>

#include "state/Math.h"

namespace gl_compat {

inline constexpr int kMaxLights = 8;

struct LightSourceState {  // Table 6.11
  Vec4 ambient{0, 0, 0, 1};
  Vec4 diffuse{0, 0, 0, 1};   // LIGHT0: (1, 1, 1, 1)
  Vec4 specular{0, 0, 0, 1};  // LIGHT0: (1, 1, 1, 1)
  Vec4 position{0, 0, 1, 0};  // eye space
  Vec4 spotDirection{0, 0, -1, 0};  // eye space, xyz only
  float spotExponent = 0.0f;
  float spotCutoff = 180.0f;
  float attenuation[3] = {1.0f, 0.0f, 0.0f};  // constant, linear, quadratic
};

struct MaterialState {  // Table 6.12, one face
  Vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
  Vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
  Vec4 specular{0, 0, 0, 1};
  Vec4 emission{0, 0, 0, 1};
  float shininess = 0.0f;
  float colorIndexes[3] = {0.0f, 1.0f, 1.0f};  // accepted and read back; colour index mode is absent
};

// The material terms GL_COLOR_MATERIAL can track, as bits (per face: bit << (5 * face)).
enum MaterialBit : uint32_t {
  kMatEmission = 1u << 0,
  kMatAmbient = 1u << 1,
  kMatDiffuse = 1u << 2,
  kMatSpecular = 1u << 3,
};

struct LightingState {
  GLboolean lighting = GL_FALSE;                 // GL_LIGHTING
  GLboolean lightEnabled[kMaxLights] = {};       // GL_LIGHTi
  GLboolean colorMaterial = GL_FALSE;            // GL_COLOR_MATERIAL
  LightSourceState light[kMaxLights] = {
      {{0, 0, 0, 1}, {1, 1, 1, 1}, {1, 1, 1, 1}}, {}, {}, {}, {}, {}, {}, {}};
  MaterialState material[2];  // front, back
  // Light model (Table 6.10)
  Vec4 modelAmbient{0.2f, 0.2f, 0.2f, 1.0f};
  GLboolean localViewer = GL_FALSE;
  GLboolean twoSide = GL_FALSE;
  GLenum colorControl = GL_SINGLE_COLOR;
  // glColorMaterial
  GLenum colorMaterialFace = GL_FRONT_AND_BACK;
  GLenum colorMaterialMode = GL_AMBIENT_AND_DIFFUSE;

  // The MaterialBit set glColorMaterial's mode names.
  uint32_t colorMaterialTerms() const {
    switch (colorMaterialMode) {
      case GL_EMISSION: return kMatEmission;
      case GL_AMBIENT: return kMatAmbient;
      case GL_DIFFUSE: return kMatDiffuse;
      case GL_SPECULAR: return kMatSpecular;
      default: return kMatAmbient | kMatDiffuse;  // AMBIENT_AND_DIFFUSE
    }
  }
  // Bit f: face f (0 front, 1 back) tracks the colour.
  uint32_t colorMaterialFaces() const {
    return colorMaterialFace == GL_FRONT ? 1u : colorMaterialFace == GL_BACK ? 2u : 3u;
  }
  // While COLOR_MATERIAL is on, the tracked terms follow the current colour (§2.14.3): Mesa
  // copies every glColor into them, so glGetMaterial reads the colour and a later glMaterial
  // of a tracked term is ignored (probed on the reference).
  void trackColor(const Vec4& c) {
    const uint32_t terms = colorMaterialTerms(), faces = colorMaterialFaces();
    for (int f = 0; f < 2; ++f) {
      if (!((faces >> f) & 1u)) continue;
      MaterialState& m = material[f];
      if (terms & kMatEmission) m.emission = c;
      if (terms & kMatAmbient) m.ambient = c;
      if (terms & kMatDiffuse) m.diffuse = c;
      if (terms & kMatSpecular) m.specular = c;
    }
  }
};

}  // namespace gl_compat
