// src/state/GLState.h — the GL state tables (GL 1.5 chapter 6, tables 6.5–6.33), named as the
// spec names them. Only state implemented so far lives here; each group has a dirty bit.
#pragma once
#include <GL/gl.h>

#include <array>
#include <map>
#include <cstdint>
#include <memory>
#include <vector>

#include "state/LightingState.h"
#include "state/LinePointState.h"
#include "state/Math.h"
#include "state/PixelMapState.h"
#include "state/TextureState.h"

namespace gl_compat {

// Implementation limits: Mesa's values, not the spec's minima (SPEC_NOTES section 0).
inline constexpr int kMaxModelviewDepth = 32;
inline constexpr int kMaxProjectionDepth = 32;
inline constexpr int kMaxTextureDepth = 10;
inline constexpr int kMaxAttribDepth = 16;
inline constexpr int kMaxNameDepth = 64;
inline constexpr int kMaxListNesting = 64;
inline constexpr int kMaxTextureUnits = 8;
inline constexpr int kMaxClipPlanes = 8;  // Mesa reports 8
inline constexpr int kMaxViewportDim = 16384;
inline constexpr int kMaxFramebufferDim = 16384;

enum DirtyBits : uint32_t {
  kDirtyTransform = 1u << 0,  // matrices, viewport, depth range, clip planes
  kDirtyRaster = 1u << 1,     // cull, shade model, polygon mode
  kDirtyFragment = 1u << 2,   // depth, scissor, colour mask
  kDirtyBuffer = 1u << 3,     // framebuffer bound or resized
  kDirtyTexture = 1u << 4,    // texture objects, images, parameters, bindings (TextureState.h)
  kDirtyLighting = 1u << 5,   // lights, light model, materials, colour material (LightingState.h)
  kDirtyFog = 1u << 6,        // fog, colour sum (FogState)
  kDirtyAll = 0xffffffffu,
};

struct MatrixStack {
  std::vector<Mat4> stack{Mat4(1.0f)};
  int maxDepth = 32;
  Mat4& top() { return stack.back(); }
  const Mat4& top() const { return stack.back(); }
};

struct PixelStoreModes {  // GL 1.5 §3.6.1 table 3.1 (and its PACK_ twin, §4.3.2)
  GLboolean swapBytes = GL_FALSE, lsbFirst = GL_FALSE;
  GLint rowLength = 0, imageHeight = 0, skipRows = 0, skipPixels = 0, skipImages = 0;
  GLint alignment = 4;
};

struct CurrentValues {  // GL 1.5 §2.7, table 6.5
  Vec4 color{1, 1, 1, 1};
  Vec4 texCoord[kMaxTextureUnits] = {{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1},
                                     {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}};
  float normal[3] = {0, 0, 1};
  GLboolean edgeFlag = GL_TRUE;
  Vec4 secondaryColor{0, 0, 0, 1};  // GL 1.4 §2.7: (0, 0, 0, 1) initially; alpha is not settable
  float fogCoord = 0.0f;
};

struct FogState {  // GL 1.5 §3.10, table 6.16
  GLboolean enabled = GL_FALSE;
  GLenum mode = GL_EXP;
  float density = 1.0f, start = 0.0f, end = 1.0f;
  float color[4] = {0, 0, 0, 0};  // clamped to [0, 1] when specified
  GLenum coordSrc = GL_FRAGMENT_DEPTH;
  float index = 0.0f;  // FOG_INDEX: colour-index state, kept for queries only
};

struct StencilState {  // GL 1.5 §4.1.5, table 6.17
  GLboolean enabled = GL_FALSE;
  GLenum func = GL_ALWAYS;
  GLint ref = 0;
  // The reference's initial masks are 0xff, not all ones (probed: both read back 255).
  GLuint valueMask = 0xffu, writeMask = 0xffu;
  GLenum fail = GL_KEEP, zfail = GL_KEEP, zpass = GL_KEEP;
};

struct BlendState {  // GL 1.5 §4.1.8, table 6.17
  GLboolean enabled = GL_FALSE;
  GLenum srcRGB = GL_ONE, dstRGB = GL_ZERO, srcA = GL_ONE, dstA = GL_ZERO;
  GLenum equation = GL_FUNC_ADD;  // one equation for RGB and alpha in GL 1.5
  float color[4] = {0, 0, 0, 0};  // BLEND_COLOR, clamped to [0, 1] when specified
};

struct GLState {
  // Transformation (table 6.6)
  GLenum matrixMode = GL_MODELVIEW;
  MatrixStack modelview{{Mat4(1.0f)}, kMaxModelviewDepth};
  MatrixStack projection{{Mat4(1.0f)}, kMaxProjectionDepth};
  std::array<MatrixStack, kMaxTextureUnits> texture = [] {
    std::array<MatrixStack, kMaxTextureUnits> a{};
    for (auto& s : a) s.maxDepth = kMaxTextureDepth;
    return a;
  }();
  GLuint activeTexture = 0;  // GL_TEXTURE0 + this
  GLint viewport[4] = {0, 0, 0, 0};
  double depthRange[2] = {0.0, 1.0};
  Vec4 clipPlane[kMaxClipPlanes] = {};  // eye space, p * M^-1 taken when specified (§2.11)
  uint32_t clipPlaneEnabled = 0;        // bit i = GL_CLIP_PLANEi
  GLboolean normalize = GL_FALSE, rescaleNormal = GL_FALSE;

  // Rasterization (tables 6.9–6.11)
  GLboolean cullFaceEnabled = GL_FALSE;
  GLenum cullFace = GL_BACK;
  GLenum frontFace = GL_CCW;
  GLenum polygonMode[2] = {GL_FILL, GL_FILL};  // front, back
  GLenum shadeModel = GL_SMOOTH;
  LinePointState lp;  // line width and stipple, point size and parameters, polygon offset and stipple

  // Pixel operations (table 6.17) and framebuffer control (table 6.18)
  GLboolean scissorTest = GL_FALSE;
  GLint scissor[4] = {0, 0, 0, 0};
  GLboolean depthTest = GL_FALSE;
  GLenum depthFunc = GL_LESS;
  GLboolean depthMask = GL_TRUE;
  GLboolean colorMask[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
  // Enables that are correct as state alone here: with SAMPLE_BUFFERS 0 multisample state has
  // no effect; polygon smoothing is drawn aliased, as the reference draws it.
  GLboolean multisample = GL_TRUE, sampleAlphaToCoverage = GL_FALSE, sampleAlphaToOne = GL_FALSE,
            sampleCoverage = GL_FALSE, pointSmooth = GL_FALSE, lineSmooth = GL_FALSE,
            polygonSmooth = GL_FALSE;
  float sampleCoverageValue = 1.0f;
  GLboolean sampleCoverageInvert = GL_FALSE;
  GLboolean alphaTest = GL_FALSE;  // §4.1.4
  GLenum alphaFunc = GL_ALWAYS;
  float alphaRef = 0.0f;           // clamped to [0, 1] when specified
  StencilState stencil;
  BlendState blend;
  GLboolean colorLogicOp = GL_FALSE, indexLogicOp = GL_FALSE;  // §4.1.10
  GLenum logicOp = GL_COPY;
  GLboolean dither = GL_TRUE;  // state only: Mesa's software paths never dither (SPEC_NOTES 6)
  float clearColor[4] = {0, 0, 0, 0};
  double clearDepth = 1.0;
  GLint clearStencil = 0;
  // Single-buffered: FRONT by default; BACK is accepted and read back as set (SPEC_NOTES 0).
  GLenum drawBuffer = GL_FRONT;
  GLenum readBuffer = GL_FRONT;

  // Pixels (table 6.20)
  PixelStoreModes pack, unpack;
  PixelModeState pixelMode;  // zoom, MAP_COLOR ... (PIXEL_MODE_BIT; state/PixelMapState.h)
  PixelMaps pixelMaps;       // glPixelMap tables (not pushed: state/PixelMapState.h)

  // Hints (table 6.31)
  GLenum hintPerspective = GL_DONT_CARE, hintPointSmooth = GL_DONT_CARE,
         hintLineSmooth = GL_DONT_CARE, hintPolygonSmooth = GL_DONT_CARE,
         hintFog = GL_DONT_CARE, hintGenerateMipmap = GL_DONT_CARE,
         hintTextureCompression = GL_DONT_CARE;

  CurrentValues current;

  // Colour sum (§3.9) and fog (§3.10)
  GLboolean colorSum = GL_FALSE;
  FogState fog;

  // Lighting (Tables 6.10–6.12): state/LightingState.h
  LightingState light;

  // Texture objects, units and bindings (Tables 6.19–6.21): state/TextureState.h
  TextureState tex;

  // Occlusion queries (GL 1.5 §4.1.7): objects by name (result, whether it is available) and
  // the active one, whose count starts at activeStart (RasterState::totals.samplesPassed).
  struct QueryObject {
    GLuint result = 0;
    bool everBegun = false;
  };
  std::map<GLuint, QueryObject> queries;  // generated names; everBegun once a query ran
  GLuint queryMaxName = 0;
  GLuint activeQuery = 0;
  uint64_t activeStart = 0;

  // glPushAttrib's server attribute stack (§6.1.14): state/AttribStack.h. shared_ptr so that
  // this header needs only the declaration.
  std::vector<std::shared_ptr<struct AttribSnapshot>> attribStack;
};

}  // namespace gl_compat
