// src/texture/TexEnv.h — the texture environment of a unit (GL 1.5 §3.8.13, Tables 3.22/3.23,
// COMBINE of GL 1.3 with the GL 1.4 crossbar; SPEC_NOTES 2): its state (glTexEnv, Table 6.23
// defaults) and the validated form the fragment pipeline runs. As Mesa does, the legacy modes
// (REPLACE, MODULATE, DECAL, BLEND, ADD) are turned into COMBINE programs for the texture's
// base format when the draw is validated, so both share one evaluator and one arithmetic.
#pragma once
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdint>

// ATI_texture_env_combine3 (the reference accepts it; our glext.h does not list it yet).
#ifndef GL_MODULATE_ADD_ATI
#define GL_MODULATE_ADD_ATI 0x8744
#define GL_MODULATE_SIGNED_ADD_ATI 0x8745
#define GL_MODULATE_SUBTRACT_ATI 0x8746
#endif

namespace gl_compat {

inline constexpr int kEnvUnits = 8;  // = kMaxTextureUnits (state/GLState.h)

struct CombineState {  // Table 6.23 defaults (SPEC_NOTES 2)
  GLenum rgbFunc = GL_MODULATE, alphaFunc = GL_MODULATE;
  GLenum srcRgb[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  GLenum srcAlpha[3] = {GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT};
  GLenum opRgb[3] = {GL_SRC_COLOR, GL_SRC_COLOR, GL_SRC_ALPHA};
  GLenum opAlpha[3] = {GL_SRC_ALPHA, GL_SRC_ALPHA, GL_SRC_ALPHA};
  float rgbScale = 1.0f, alphaScale = 1.0f;
};

struct TexEnvState {
  GLenum mode = GL_MODULATE;         // TEXTURE_ENV_MODE
  float color[4] = {0, 0, 0, 0};     // TEXTURE_ENV_COLOR, clamped when set
  CombineState combine;
  float lodBias = 0.0f;              // TEXTURE_FILTER_CONTROL / TEXTURE_LOD_BIAS (GL 1.4)
};

// One operand of a validated program: where it comes from and how it is taken.
// Zero and One are ATI_texture_env_combine3's GL_ZERO / GL_ONE sources, which the reference
// accepts (probed); Zero also stands for a TEXTUREn source naming an unusable unit.
enum class EnvSource : uint8_t { Texture0 = 0 /* .. Texture7 */, Constant = 8, Primary, Previous, Zero, One };
enum class EnvOperand : uint8_t { Color, OneMinusColor, Alpha, OneMinusAlpha };
// The last three are ATI_texture_env_combine3 (a0·a2 + a1, a0·a2 + a1 − ½, a0·a2 − a1), also
// accepted by the reference. EXT_texture_env_dot3's DOT3_RGB(A)_EXT become Dot3Rgb(a) with the
// scale forced to 1, as the reference does.
enum class EnvFunc : uint8_t {
  Replace, Modulate, Add, AddSigned, Interpolate, Subtract, Dot3Rgb, Dot3Rgba,
  ModulateAdd, ModulateSignedAdd, ModulateSubtract
};

struct EnvArg {
  EnvSource src = EnvSource::Previous;
  EnvOperand op = EnvOperand::Color;
};

// The programs most scenes run — each of RGB and alpha is the unit's texel, the previous colour,
// or their product (the legacy REPLACE and MODULATE on every base format) — recognised when the
// program is built, so the fragment pipeline can run them inline (applyEnvFast) with exactly
// applyEnv's arithmetic.
enum class EnvTerm : uint8_t { Texture, Previous, TextureTimesPrevious };
struct EnvFastPath {
  bool on = false;
  EnvTerm rgb = EnvTerm::TextureTimesPrevious, alpha = EnvTerm::TextureTimesPrevious;
};

// A unit's environment, validated for the base format of the texture it samples.
struct EnvProgram {
  EnvFunc rgbFunc = EnvFunc::Modulate, alphaFunc = EnvFunc::Modulate;
  EnvArg rgb[3], alpha[3];
  int rgbArgs = 2, alphaArgs = 2;  // operands the functions read
  float rgbScale = 1, alphaScale = 1;
  float constant[4] = {0, 0, 0, 0};
  bool dot3Alpha = false;          // DOT3_RGBA: the dot product replaces alpha too (then
                                   // scaled by alphaScale, as the reference does)
  // Which sources are read, so the pipeline samples a TEXTUREn crossbar source only once.
  uint8_t texturesRead = 0;        // bit n: TEXTUREn (GL_TEXTURE itself included)
  EnvFastPath fast;                // set when the program is one applyEnvFast runs
};

// The unit's program for a texture of `baseFormat` (ALPHA, LUMINANCE, LUMINANCE_ALPHA,
// INTENSITY, RGB, RGBA), as unit `unit` (GL_TEXTURE in a combine source means TEXTURE<unit>).
// `unitsUsable`: bit n set when unit n is enabled and complete. A TEXTUREn crossbar source
// naming any other unit makes the result undefined by the spec (GL 1.5 §3.8.13); the
// reference reads such a source as a vector whose red is 0 and whose other channels are
// undefined (LLVM folds them, mostly to 0; probed), so we read it as (0, 0, 0, 0): it becomes
// EnvSource::Zero before the operand is applied. The chain itself goes on normally. GL_TEXTURE
// always reads TEXTURE<unit>: the caller builds programs only for usable units.
EnvProgram buildEnvProgram(const TexEnvState& env, GLenum baseFormat, int unit, uint32_t unitsUsable);

// Four lanes of RGBA, channel-major: v[c][lane].
struct Quad4 {
  float v[4][4];
};

// Applies one unit's program: prev = f(textures, primary, prev). textures[n] is unit n's
// sampled colour (only the ones the program reads are looked at). Every stage's result is
// clamped to [0, 1] (SPEC_NOTES 2).
void applyEnv(const EnvProgram& p, const Quad4* textures, const Quad4& primary, Quad4& prev);

// applyEnv for a program with fast.on, given the unit's own texel: the same operations in the
// same order (a product, or a copy, then the clamp), so the same bits.
// The clamp in two steps, each the pattern x86 max/min instructions implement (NaN -> 0, as
// applyEnv's clamp), so the loops below vectorise.
inline float envClamp01(float x) {
  const float m = x > 0.0f ? x : 0.0f;
  return m < 1.0f ? m : 1.0f;
}
template <int First, int Count>
inline void applyEnvTerm(EnvTerm t, const Quad4& tex, Quad4& prev) {
  float* __restrict p = &prev.v[First][0];
  const float* __restrict s = &tex.v[First][0];
  switch (t) {
    case EnvTerm::Texture:
      for (int i = 0; i < Count * 4; ++i) p[i] = envClamp01(s[i]);
      break;
    case EnvTerm::Previous:
      for (int i = 0; i < Count * 4; ++i) p[i] = envClamp01(p[i]);
      break;
    case EnvTerm::TextureTimesPrevious:
      for (int i = 0; i < Count * 4; ++i) p[i] = envClamp01(s[i] * p[i]);
      break;
  }
}
inline void applyEnvFast(const EnvFastPath& f, const Quad4& tex, Quad4& prev) {
  applyEnvTerm<0, 3>(f.rgb, tex, prev);
  applyEnvTerm<3, 1>(f.alpha, tex, prev);
}

}  // namespace gl_compat
