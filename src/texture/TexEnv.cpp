// src/texture/TexEnv.cpp — the texture environment's validation and arithmetic: the legacy
// modes (REPLACE, MODULATE, DECAL, BLEND, ADD) rewritten as COMBINE programs per base format
// (SPEC_NOTES 2 table; GL 1.5 §3.8.13 Tables 3.22/3.23), COMBINE itself with the GL 1.4
// crossbar, and applyEnv(), which evaluates a program on a 2×2 quad in float, as both
// reference drivers do in their generated fragment shaders.
//
// applyEnv is channel-major and branch-free per lane: the source, operand and function
// switches run once per call, and every inner loop is a fixed 4- or 12-float loop the
// compiler turns into vector code.
#include "texture/TexEnv.h"

namespace gl_compat {

namespace {

// ---------------------------------------------------------------------------------------
// Validation

EnvOperand operandOf(GLenum op) {
  switch (op) {
    case GL_ONE_MINUS_SRC_COLOR: return EnvOperand::OneMinusColor;
    case GL_SRC_ALPHA: return EnvOperand::Alpha;
    case GL_ONE_MINUS_SRC_ALPHA: return EnvOperand::OneMinusAlpha;
    default: return EnvOperand::Color;
  }
}

// An alpha operand is SRC_ALPHA or ONE_MINUS_SRC_ALPHA (the entry point rejects the others).
EnvOperand alphaOperandOf(GLenum op) {
  return op == GL_ONE_MINUS_SRC_ALPHA ? EnvOperand::OneMinusAlpha : EnvOperand::Alpha;
}

// A combine source; TEXTUREn of a unit that is not usable reads zero (TexEnv.h).
EnvSource sourceOf(GLenum src, int unit, uint32_t unitsUsable) {
  switch (src) {
    case GL_TEXTURE: return EnvSource(unit);
    case GL_CONSTANT: return EnvSource::Constant;
    case GL_PRIMARY_COLOR: return EnvSource::Primary;
    case GL_PREVIOUS: return EnvSource::Previous;
    case GL_ZERO: return EnvSource::Zero;
    case GL_ONE: return EnvSource::One;
    default:
      if (src >= GL_TEXTURE0 && src < GL_TEXTURE0 + unsigned(kEnvUnits)) {
        const int n = int(src - GL_TEXTURE0);
        return (unitsUsable >> n) & 1u ? EnvSource(n) : EnvSource::Zero;
      }
      return EnvSource::Previous;  // unreachable: the entry point validates sources
  }
}

// Function and number of arguments it reads. Dot3 EXT variants are flagged in *ext.
EnvFunc funcOf(GLenum f, int* args, bool* ext) {
  *ext = false;
  switch (f) {
    case GL_REPLACE: *args = 1; return EnvFunc::Replace;
    case GL_ADD: *args = 2; return EnvFunc::Add;
    case GL_ADD_SIGNED: *args = 2; return EnvFunc::AddSigned;
    case GL_INTERPOLATE: *args = 3; return EnvFunc::Interpolate;
    case GL_SUBTRACT: *args = 2; return EnvFunc::Subtract;
    case GL_DOT3_RGB_EXT: *ext = true; [[fallthrough]];
    case GL_DOT3_RGB: *args = 2; return EnvFunc::Dot3Rgb;
    case GL_DOT3_RGBA_EXT: *ext = true; [[fallthrough]];
    case GL_DOT3_RGBA: *args = 2; return EnvFunc::Dot3Rgba;
    case GL_MODULATE_ADD_ATI: *args = 3; return EnvFunc::ModulateAdd;
    case GL_MODULATE_SIGNED_ADD_ATI: *args = 3; return EnvFunc::ModulateSignedAdd;
    case GL_MODULATE_SUBTRACT_ATI: *args = 3; return EnvFunc::ModulateSubtract;
    default: *args = 2; return EnvFunc::Modulate;
  }
}

// Helpers for the legacy-mode table: one stage function with its arguments.
struct Stage {
  EnvFunc func;
  int args;
  EnvArg a[3];
};
constexpr EnvArg kTexC{EnvSource::Texture0, EnvOperand::Color};  // source fixed up per unit
constexpr EnvArg kTexA{EnvSource::Texture0, EnvOperand::Alpha};
constexpr EnvArg kPrevC{EnvSource::Previous, EnvOperand::Color};
constexpr EnvArg kPrevA{EnvSource::Previous, EnvOperand::Alpha};
constexpr EnvArg kConstC{EnvSource::Constant, EnvOperand::Color};
constexpr EnvArg kConstA{EnvSource::Constant, EnvOperand::Alpha};
constexpr Stage kPassC{EnvFunc::Replace, 1, {kPrevC, kPrevC, kPrevC}};
constexpr Stage kPassA{EnvFunc::Replace, 1, {kPrevA, kPrevA, kPrevA}};

enum class Fmt { Alpha, Lum, LumAlpha, Intensity, Rgb, Rgba };

Fmt fmtOf(GLenum base) {
  switch (base) {
    case GL_ALPHA: return Fmt::Alpha;
    case GL_LUMINANCE: return Fmt::Lum;
    case GL_LUMINANCE_ALPHA: return Fmt::LumAlpha;
    case GL_INTENSITY: return Fmt::Intensity;
    case GL_RGB: return Fmt::Rgb;
    default: return Fmt::Rgba;
  }
}

// The SPEC_NOTES 2 table, one row per (mode, format): the RGB stage and the alpha stage.
// Where a format has no colour (ALPHA) or no alpha (L, RGB) the stage passes PREVIOUS on.
// DECAL on ALPHA/L/LA/I is undefined by the spec; the reference passes (Cp, Ap) (SPEC_NOTES 0).
void legacyStages(GLenum mode, Fmt f, Stage* rgb, Stage* alpha) {
  const bool hasColor = f != Fmt::Alpha;
  const bool hasAlpha = f != Fmt::Lum && f != Fmt::Rgb;
  *rgb = kPassC;
  *alpha = kPassA;
  switch (mode) {
    case GL_REPLACE:
      if (hasColor) *rgb = {EnvFunc::Replace, 1, {kTexC, kTexC, kTexC}};
      if (hasAlpha) *alpha = {EnvFunc::Replace, 1, {kTexA, kTexA, kTexA}};
      break;
    case GL_DECAL:
      if (f == Fmt::Rgb) *rgb = {EnvFunc::Replace, 1, {kTexC, kTexC, kTexC}};
      // Cp(1 − As) + Cs·As = INTERPOLATE(Cs, Cp, As).
      if (f == Fmt::Rgba) *rgb = {EnvFunc::Interpolate, 3, {kTexC, kPrevC, kTexA}};
      break;
    case GL_BLEND:
      // Cp(1 − Cs) + Cc·Cs = INTERPOLATE(Cc, Cp, Cs); INTENSITY blends alpha the same way.
      if (hasColor) *rgb = {EnvFunc::Interpolate, 3, {kConstC, kPrevC, kTexC}};
      if (f == Fmt::Intensity)
        *alpha = {EnvFunc::Interpolate, 3, {kConstA, kPrevA, kTexA}};
      else if (hasAlpha)
        *alpha = {EnvFunc::Modulate, 2, {kTexA, kPrevA, kPrevA}};
      break;
    case GL_ADD:
      if (hasColor) *rgb = {EnvFunc::Add, 2, {kTexC, kPrevC, kPrevC}};
      if (f == Fmt::Intensity)
        *alpha = {EnvFunc::Add, 2, {kTexA, kPrevA, kPrevA}};
      else if (hasAlpha)
        *alpha = {EnvFunc::Modulate, 2, {kTexA, kPrevA, kPrevA}};
      break;
    default:  // GL_MODULATE
      if (hasColor) *rgb = {EnvFunc::Modulate, 2, {kTexC, kPrevC, kPrevC}};
      if (hasAlpha) *alpha = {EnvFunc::Modulate, 2, {kTexA, kPrevA, kPrevA}};
      break;
  }
}

uint8_t textureBits(const EnvArg* a, int n) {
  uint8_t bits = 0;
  for (int i = 0; i < n; ++i)
    if (uint8_t(a[i].src) < uint8_t(kEnvUnits)) bits = uint8_t(bits | (1u << uint8_t(a[i].src)));
  return bits;
}

// ---------------------------------------------------------------------------------------
// Evaluation

inline float clamp01(float x) { return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f; }  // NaN -> 0

// Where an argument's values come from: a quad (its first 12 floats are R, G, B lanes, v[3]
// alpha), or the broadcast constant / zero / one, for which a quad is built only when read.
struct Sources {
  Sources(const EnvProgram& prog, const Quad4* t, const Quad4& pri, const Quad4& pre)
      : textures(t), primary(&pri), prev(&pre), p(&prog) {}
  const Quad4* textures;
  const Quad4* primary;
  const Quad4* prev;
  const EnvProgram* p;
  Quad4 broadcast[3];  // Constant, Zero, One; left unset (no per-call zeroing), filled on use
  bool built[3] = {false, false, false};

  const Quad4& quad(EnvSource s) {
    switch (s) {
      case EnvSource::Primary: return *primary;
      case EnvSource::Previous: return *prev;
      case EnvSource::Constant: return fill(0, p->constant);
      case EnvSource::Zero: { static constexpr float z[4] = {0, 0, 0, 0}; return fill(1, z); }
      case EnvSource::One: { static constexpr float o[4] = {1, 1, 1, 1}; return fill(2, o); }
      default: return textures[uint8_t(s) & (kEnvUnits - 1)];
    }
  }
  const Quad4& fill(int k, const float* c) {
    if (!built[k]) {
      for (int ch = 0; ch < 4; ++ch)
        for (int l = 0; l < 4; ++l) broadcast[k].v[ch][l] = c[ch];
      built[k] = true;
    }
    return broadcast[k];
  }
};

// One RGB argument as its operand takes it, channel-major (c * 4 + lane): a pointer straight
// into the source for SRC_COLOR, else into `tmp`.
const float* rgbArgument(const Quad4& q, EnvOperand op, float (&tmp)[12]) {
  const float* rgb = &q.v[0][0];  // R, G, B lanes are the first 12 floats of the quad
  const float* a = q.v[3];
  switch (op) {
    case EnvOperand::Color: return rgb;
    case EnvOperand::OneMinusColor:
      for (int i = 0; i < 12; ++i) tmp[i] = 1.0f - rgb[i];
      break;
    case EnvOperand::Alpha:
      for (int c = 0; c < 3; ++c)
        for (int l = 0; l < 4; ++l) tmp[c * 4 + l] = a[l];
      break;
    case EnvOperand::OneMinusAlpha:
      for (int c = 0; c < 3; ++c)
        for (int l = 0; l < 4; ++l) tmp[c * 4 + l] = 1.0f - a[l];
      break;
  }
  return tmp;
}

const float* alphaArgument(const Quad4& q, EnvOperand op, float (&tmp)[4]) {
  if (op == EnvOperand::OneMinusColor || op == EnvOperand::OneMinusAlpha) {
    for (int l = 0; l < 4; ++l) tmp[l] = 1.0f - q.v[3][l];
    return tmp;
  }
  return q.v[3];
}

// r = f(a0, a1, a2) over N floats. The formulas and their evaluation order are the reference's
// (GL 1.5 §3.8.13 Table 3.24; Mesa writes ADD_SIGNED as (a0 + a1) + (−½) and INTERPOLATE as
// a0·a2 + a1·(1 − a2)). DOT3 is handled by the caller. r never aliases an argument.
template <int N>
void evalFunc(EnvFunc f, const float* __restrict a0, const float* __restrict a1, const float* __restrict a2,
              float (&r)[N]) {
  switch (f) {
    case EnvFunc::Replace:
      for (int i = 0; i < N; ++i) r[i] = a0[i];
      break;
    case EnvFunc::Modulate:
      for (int i = 0; i < N; ++i) r[i] = a0[i] * a1[i];
      break;
    case EnvFunc::Add:
      for (int i = 0; i < N; ++i) r[i] = a0[i] + a1[i];
      break;
    case EnvFunc::AddSigned:
      for (int i = 0; i < N; ++i) r[i] = (a0[i] + a1[i]) + -0.5f;
      break;
    case EnvFunc::Interpolate:
      for (int i = 0; i < N; ++i) r[i] = a0[i] * a2[i] + a1[i] * (1.0f - a2[i]);
      break;
    case EnvFunc::Subtract:
      for (int i = 0; i < N; ++i) r[i] = a0[i] - a1[i];
      break;
    case EnvFunc::ModulateAdd:
      for (int i = 0; i < N; ++i) r[i] = a0[i] * a2[i] + a1[i];
      break;
    case EnvFunc::ModulateSignedAdd:
      for (int i = 0; i < N; ++i) r[i] = (a0[i] * a2[i] + a1[i]) + -0.5f;
      break;
    case EnvFunc::ModulateSubtract:
      for (int i = 0; i < N; ++i) r[i] = a0[i] * a2[i] - a1[i];
      break;
    case EnvFunc::Dot3Rgb:
    case EnvFunc::Dot3Rgba:
      for (int i = 0; i < N; ++i) r[i] = a0[i];  // not reached (alpha never holds a DOT3)
      break;
  }
}

// 4·Σ(a0 − ½)(a1 − ½), written as the reference does: dot(2·a0 − 1, 2·a1 − 1) over R, G, B.
void dot3(const float* a0, const float* a1, float (&d)[4]) {
  for (int l = 0; l < 4; ++l) {
    float s = (a0[l] * 2.0f + -1.0f) * (a1[l] * 2.0f + -1.0f);
    s = s + (a0[4 + l] * 2.0f + -1.0f) * (a1[4 + l] * 2.0f + -1.0f);
    d[l] = s + (a0[8 + l] * 2.0f + -1.0f) * (a1[8 + l] * 2.0f + -1.0f);
  }
}

}  // namespace

namespace {
// Whether p is one applyEnvFast runs (TexEnv.h): per half, REPLACE of this unit's texture or of
// PREVIOUS, or MODULATE of the two, with the plain operand (colour for RGB, alpha for alpha)
// and no scale.
bool fastTerm(EnvFunc f, const EnvArg* a, int nargs, EnvOperand plain, EnvSource own, EnvTerm* out) {
  auto is = [&](const EnvArg& x, EnvSource s) { return x.src == s && x.op == plain; };
  if (f == EnvFunc::Replace && nargs >= 1) {
    if (is(a[0], own)) return *out = EnvTerm::Texture, true;
    if (is(a[0], EnvSource::Previous)) return *out = EnvTerm::Previous, true;
    return false;
  }
  if (f == EnvFunc::Modulate && nargs >= 2 &&
      ((is(a[0], own) && is(a[1], EnvSource::Previous)) || (is(a[0], EnvSource::Previous) && is(a[1], own))))
    return *out = EnvTerm::TextureTimesPrevious, true;
  return false;
}
EnvFastPath fastPathOf(const EnvProgram& p, int unit) {
  EnvFastPath f;
  const EnvSource own = EnvSource(int(EnvSource::Texture0) + unit);
  f.on = p.rgbScale == 1.0f && p.alphaScale == 1.0f && !p.dot3Alpha &&
         fastTerm(p.rgbFunc, p.rgb, p.rgbArgs, EnvOperand::Color, own, &f.rgb) &&
         fastTerm(p.alphaFunc, p.alpha, p.alphaArgs, EnvOperand::Alpha, own, &f.alpha);
  return f;
}
}  // namespace

EnvProgram buildEnvProgram(const TexEnvState& env, GLenum baseFormat, int unit, uint32_t unitsUsable) {
  EnvProgram p;
  if (unit < 0 || unit >= kEnvUnits) unit = 0;  // defensive: never index outside the units
  for (int c = 0; c < 4; ++c) p.constant[c] = env.color[c];

  if (env.mode != GL_COMBINE) {
    Stage rgb, alpha;
    legacyStages(env.mode, fmtOf(baseFormat), &rgb, &alpha);
    p.rgbFunc = rgb.func;
    p.alphaFunc = alpha.func;
    p.rgbArgs = rgb.args;
    p.alphaArgs = alpha.args;
    for (int i = 0; i < 3; ++i) {
      p.rgb[i] = rgb.a[i];
      p.alpha[i] = alpha.a[i];
      if (p.rgb[i].src == EnvSource::Texture0) p.rgb[i].src = EnvSource(unit);
      if (p.alpha[i].src == EnvSource::Texture0) p.alpha[i].src = EnvSource(unit);
    }
  } else {
    const CombineState& cs = env.combine;
    bool rgbExt = false, alphaExt = false;
    p.rgbFunc = funcOf(cs.rgbFunc, &p.rgbArgs, &rgbExt);
    p.alphaFunc = funcOf(cs.alphaFunc, &p.alphaArgs, &alphaExt);
    if (p.alphaFunc == EnvFunc::Dot3Rgb || p.alphaFunc == EnvFunc::Dot3Rgba) {
      p.alphaFunc = EnvFunc::Modulate;  // unreachable: COMBINE_ALPHA rejects DOT3
      p.alphaArgs = 2;
    }
    for (int i = 0; i < 3; ++i) {
      p.rgb[i] = {sourceOf(cs.srcRgb[i], unit, unitsUsable), operandOf(cs.opRgb[i])};
      p.alpha[i] = {sourceOf(cs.srcAlpha[i], unit, unitsUsable), alphaOperandOf(cs.opAlpha[i])};
    }
    p.rgbScale = cs.rgbScale;
    p.alphaScale = cs.alphaScale;
    // DOT3_RGBA: the dot product is alpha too and COMBINE_ALPHA is ignored (§3.8.13).
    p.dot3Alpha = p.rgbFunc == EnvFunc::Dot3Rgba;
    if (p.dot3Alpha) p.alphaArgs = 0;
    // EXT_texture_env_dot3 ignores RGB_SCALE; DOT3_RGBA_EXT ignores ALPHA_SCALE as well
    // (probed: DOT3_RGBA_EXT with scales 4/4 gives the unscaled dot product in all four).
    if (rgbExt) {
      p.rgbScale = 1.0f;
      if (p.dot3Alpha) p.alphaScale = 1.0f;
    }
  }
  p.texturesRead = uint8_t(textureBits(p.rgb, p.rgbArgs) | textureBits(p.alpha, p.alphaArgs));
  p.fast = fastPathOf(p, unit);
  return p;
}

void applyEnv(const EnvProgram& p, const Quad4* textures, const Quad4& primary, Quad4& prev) {
  Sources src(p, textures, primary, prev);
  // Every argument is read (into rr / ar) before prev is written: PREVIOUS may be any of them.
  float rtmp[3][12], atmp[3][4];
  const float* ra[3];
  const float* aa[3];
  static constexpr float kUnread[12] = {};  // arguments the function does not read
  for (int i = 0; i < 3; ++i) {
    ra[i] = i < p.rgbArgs ? rgbArgument(src.quad(p.rgb[i].src), p.rgb[i].op, rtmp[i]) : kUnread;
    aa[i] = i < p.alphaArgs ? alphaArgument(src.quad(p.alpha[i].src), p.alpha[i].op, atmp[i]) : kUnread;
  }
  float rr[12], ar[4];
  if (p.rgbFunc == EnvFunc::Dot3Rgb || p.rgbFunc == EnvFunc::Dot3Rgba) {
    float d[4];
    dot3(ra[0], ra[1], d);
    for (int c = 0; c < 3; ++c)
      for (int l = 0; l < 4; ++l) rr[c * 4 + l] = d[l];
    if (p.dot3Alpha)
      for (int l = 0; l < 4; ++l) ar[l] = d[l];
  } else {
    evalFunc<12>(p.rgbFunc, ra[0], ra[1], ra[2], rr);
  }
  if (!p.dot3Alpha) evalFunc<4>(p.alphaFunc, aa[0], aa[1], aa[2], ar);

  // Scale, then clamp once (SPEC_NOTES 2: clamping before a positive scale as well changes
  // nothing, so one clamp at the end is the reference's result).
  const float rs = p.rgbScale, as = p.alphaScale;
  float* out = &prev.v[0][0];
  for (int i = 0; i < 12; ++i) out[i] = clamp01(rr[i] * rs);
  for (int l = 0; l < 4; ++l) prev.v[3][l] = clamp01(ar[l] * as);
}

}  // namespace gl_compat
