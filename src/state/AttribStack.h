// src/state/AttribStack.h — glPushAttrib / glPopAttrib (GL 1.5 §6.1.14, Table 6.x "attribute"
// column): what one push saves of each attribute group, and the restore of the groups its mask
// names. Groups of features that do not exist yet (line and point sizes, stipples) save the
// parts of their state that exist (e.g. the LINE_SMOOTH enable); whoever adds such a feature
// adds its state here too. ENABLE_BIT and EVAL_BIT both hold the evaluator map enables.
// The LIGHTi enables are restored by ENABLE_BIT as well as LIGHTING_BIT, as §6.1.14's table
// says; the reference (Mesa 22.3.6) restores them only with LIGHTING_BIT (probed: a bug).
// Other places where the reference's pop does not restore what the GL 1.5 tables put in a group
// (probed, 2026-12-25; gl_compat follows the tables, conformance/cases/push_pop.cpp avoids them):
// COLOR_SUM (fog/enable: neither FOG_BIT nor ENABLE_BIT), FOG_COORD_SRC (fog),
// GENERATE_MIPMAP_HINT (hint); and after a glPushAttrib(CURRENT_BIT) run from a
// COMPILE_AND_EXECUTE list, the pop restores what glGet reports but the reference keeps drawing
// with the colour set before the pop.
#pragma once
#include <GL/gl.h>

#include <array>

#include "eval/EvalState.h"
#include "state/GLState.h"
#include "state/RasterPos.h"

namespace gl_compat {

struct TextureUnitSnapshot {  // TEXTURE_BIT, per unit
  uint8_t enabled = 0;
  TexEnvState env;
  TexGenUnitState texGen;
  GLuint bound[kTexTargetCount] = {};        // names; 0 is the default object
  SamplerParams sampler[kTexTargetCount];    // the bound objects' parameters
  float priority[kTexTargetCount] = {};
};

struct AttribSnapshot {
  GLbitfield mask = 0;
  CurrentValues current;                             // CURRENT_BIT
  RasterPosState rasterPos;
  std::array<GLboolean, 32> enables{};               // ENABLE_BIT: kEnableCaps order (AttribStack.cpp)
  uint32_t clipPlaneEnabled = 0;                     // ENABLE_BIT, TRANSFORM_BIT
  std::array<uint8_t, kMaxTextureUnits> texEnabled{}, texGenEnabled{};  // ENABLE_BIT
  GLenum matrixMode = GL_MODELVIEW;                  // TRANSFORM_BIT
  Vec4 clipPlane[kMaxClipPlanes] = {};
  GLboolean normalize = GL_FALSE, rescaleNormal = GL_FALSE;
  GLint viewport[4] = {};                            // VIEWPORT_BIT
  double depthRange[2] = {0, 1};
  GLboolean cullFaceEnabled = GL_FALSE, polygonSmooth = GL_FALSE;  // POLYGON_BIT
  GLenum cullFace = GL_BACK, frontFace = GL_CCW, polygonMode[2] = {GL_FILL, GL_FILL};
  GLboolean scissorTest = GL_FALSE;                  // SCISSOR_BIT
  GLint scissor[4] = {};
  GLboolean depthTest = GL_FALSE, depthMask = GL_TRUE;  // DEPTH_BUFFER_BIT
  GLenum depthFunc = GL_LESS;
  double clearDepth = 1;
  GLboolean colorMask[4] = {};                       // COLOR_BUFFER_BIT
  float clearColor[4] = {};
  GLenum drawBuffer = GL_FRONT;
  GLboolean dither = GL_TRUE;
  GLboolean alphaTest = GL_FALSE, blendEnabled = GL_FALSE, colorLogicOp = GL_FALSE, indexLogicOp = GL_FALSE;
  GLenum alphaFunc = GL_ALWAYS, logicOp = GL_COPY;
  float alphaRef = 0;
  BlendState blend;
  GLint clearStencil = 0;                            // STENCIL_BUFFER_BIT
  StencilState stencil;
  FogState fog;                                      // FOG_BIT
  GLboolean colorSum = GL_FALSE;                     // FOG_BIT ("fog/enable", table 6.15)
  GLboolean lineSmooth = GL_FALSE, pointSmooth = GL_FALSE;  // LINE_BIT, POINT_BIT
  LinePointState lp;  // LINE_BIT, POINT_BIT, POLYGON_BIT, POLYGON_STIPPLE_BIT, ENABLE_BIT parts
  GLenum hints[7] = {};                              // HINT_BIT
  LightingState light;                               // LIGHTING_BIT
  GLenum shadeModel = GL_SMOOTH;
  GLenum readBuffer = GL_FRONT;                      // PIXEL_MODE_BIT
  PixelTransfer transfer;
  PixelModeState pixelMode;
  GLboolean multisample[5] = {};                     // MULTISAMPLE_BIT
  float sampleCoverageValue = 1;
  GLboolean sampleCoverageInvert = GL_FALSE;
  float accumClear[4] = {};                          // ACCUM_BUFFER_BIT
  EvalAttribs eval;                                  // EVAL_BIT
  GLuint listBase = 0;                               // LIST_BIT
  GLuint activeTexture = 0;                          // TEXTURE_BIT
  std::array<TextureUnitSnapshot, kMaxTextureUnits> units;
};

class Context;

// Saves the groups of `mask` (any bits; unknown ones are ignored, as the spec allows).
void saveAttribs(Context& c, GLbitfield mask, AttribSnapshot& out);
// Restores the groups the snapshot saved. A texture name deleted since the push is bound again
// as a new object with the saved parameters, as the reference does.
void restoreAttribs(Context& c, const AttribSnapshot& in);

}  // namespace gl_compat
