// tests/unit/TexEnvTest.cpp — the texture environment (GL 1.5 §3.8.13, SPEC_NOTES 2).
//
// Internal API (texture/TexEnv.h): every legacy mode × base format against the SPEC_NOTES 2
// table written out by hand, and against the bytes Debian's OSMesa (llvmpipe and softpipe
// agree) drew for the same inputs; every COMBINE function, operand, source (the crossbar
// included, and a TEXTUREn of an unusable unit), RGB_SCALE / ALPHA_SCALE and the clamps, on
// four lanes holding different values so a lane mix-up shows.
//
// Entry points (through our OSMesa context): Table 6.23 defaults, set/get round trips, the
// conversions and errors probed on the reference (see api_texture_env.cpp), per-unit state.
#include <gtest/gtest.h>

#include <GL/glext.h>

#include <array>
#include <climits>
#include <cmath>
#include <cstring>

#include "GLTestUtil.h"
#include "texture/TexEnv.h"

namespace {

using namespace gl_compat;

// ---------------------------------------------------------------------------------------
// Internal API helpers

struct Rgba {
  float r, g, b, a;
};

// A quad whose four lanes hold v, and v perturbed per lane (lane l: v + l * step, kept in
// [0, 1]), so every lane's result can be checked against its own inputs.
Quad4 quadOf(const Rgba (&lanes)[4]) {
  Quad4 q;
  for (int l = 0; l < 4; ++l) {
    q.v[0][l] = lanes[l].r;
    q.v[1][l] = lanes[l].g;
    q.v[2][l] = lanes[l].b;
    q.v[3][l] = lanes[l].a;
  }
  return q;
}
Quad4 splat(Rgba c) {
  const Rgba l[4] = {c, c, c, c};
  return quadOf(l);
}
Rgba lane(const Quad4& q, int l) { return {q.v[0][l], q.v[1][l], q.v[2][l], q.v[3][l]}; }

// Table 3.23's expansion of a texel (R, G, B, A) for a base format.
Rgba expand(GLenum base, Rgba t) {
  switch (base) {
    case GL_ALPHA: return {0, 0, 0, t.a};
    case GL_LUMINANCE: return {t.r, t.r, t.r, 1};
    case GL_LUMINANCE_ALPHA: return {t.r, t.r, t.r, t.a};
    case GL_INTENSITY: return {t.r, t.r, t.r, t.r};
    case GL_RGB: return {t.r, t.g, t.b, 1};
    default: return t;
  }
}

float sat(float x) { return x < 0 ? 0 : x > 1 ? 1 : x; }

// The SPEC_NOTES 2 table, written out row by row (p = previous, s = texture, c = env colour).
Rgba legacyExpected(GLenum mode, GLenum base, Rgba p, Rgba s, Rgba c) {
  auto mul = [](Rgba x, Rgba y) { return Rgba{x.r * y.r, x.g * y.g, x.b * y.b, 0}; };
  auto blend = [](float cp, float cs, float cc) { return cp * (1 - cs) + cc * cs; };
  Rgba r = p;
  const bool col = base != GL_ALPHA, alp = base != GL_LUMINANCE && base != GL_RGB;
  switch (mode) {
    case GL_REPLACE:
      if (col) r.r = s.r, r.g = s.g, r.b = s.b;
      if (alp) r.a = s.a;
      break;
    case GL_MODULATE:
      if (col) { Rgba m = mul(p, s); r.r = m.r, r.g = m.g, r.b = m.b; }
      if (alp) r.a = p.a * s.a;
      break;
    case GL_DECAL:
      if (base == GL_RGB) r.r = s.r, r.g = s.g, r.b = s.b;
      if (base == GL_RGBA) {
        r.r = p.r * (1 - s.a) + s.r * s.a;
        r.g = p.g * (1 - s.a) + s.g * s.a;
        r.b = p.b * (1 - s.a) + s.b * s.a;
      }
      break;
    case GL_BLEND:
      if (col) r.r = blend(p.r, s.r, c.r), r.g = blend(p.g, s.g, c.g), r.b = blend(p.b, s.b, c.b);
      if (base == GL_INTENSITY) r.a = blend(p.a, s.a, c.a);
      else if (alp) r.a = p.a * s.a;
      break;
    case GL_ADD:
      if (col) r.r = sat(p.r + s.r), r.g = sat(p.g + s.g), r.b = sat(p.b + s.b);
      if (base == GL_INTENSITY) r.a = sat(p.a + s.a);
      else if (alp) r.a = p.a * s.a;
      break;
  }
  return r;
}

constexpr GLenum kBases[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
constexpr const char* kBaseNames[6] = {"ALPHA", "LUMINANCE", "LUMINANCE_ALPHA", "INTENSITY", "RGB", "RGBA"};
constexpr GLenum kModes[5] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};
constexpr const char* kModeNames[5] = {"REPLACE", "MODULATE", "DECAL", "BLEND", "ADD"};

#define EXPECT_RGBA_NEAR(got, want, tol, what)                                             \
  do {                                                                                     \
    const Rgba g_ = (got), w_ = (want);                                                    \
    EXPECT_NEAR(g_.r, w_.r, tol) << what << " (red)";                                      \
    EXPECT_NEAR(g_.g, w_.g, tol) << what << " (green)";                                    \
    EXPECT_NEAR(g_.b, w_.b, tol) << what << " (blue)";                                     \
    EXPECT_NEAR(g_.a, w_.a, tol) << what << " (alpha)";                                    \
  } while (0)

// ---------------------------------------------------------------------------------------
// Legacy modes

TEST(TexEnvLegacy, EveryModeAndBaseFormatFollowsTheTable) {
  const Rgba texel[4] = {{0.8f, 0.6f, 0.4f, 0.3f}, {0.1f, 0.9f, 0.5f, 0.7f}, {1, 0, 0.25f, 1}, {0, 1, 0.75f, 0}};
  const Rgba prev[4] = {{0.2f, 0.4f, 0.6f, 0.8f}, {0.9f, 0.3f, 0.1f, 0.5f}, {0.5f, 0.5f, 0.5f, 0.5f}, {1, 0, 1, 1}};
  const Rgba color = {0.25f, 0.5f, 0.75f, 0.5f};
  for (int b = 0; b < 6; ++b) {
    for (int m = 0; m < 5; ++m) {
      TexEnvState env;
      env.mode = kModes[m];
      std::memcpy(env.color, &color, sizeof env.color);
      for (int unit : {0, 3}) {
        const EnvProgram p = buildEnvProgram(env, kBases[b], unit, 0xFF);
        Rgba ex[4];
        for (int l = 0; l < 4; ++l) ex[l] = expand(kBases[b], texel[l]);
        Quad4 tex[kEnvUnits];
        for (auto& t : tex) t = splat({9, 9, 9, 9});  // other units must not be read
        tex[unit] = quadOf(ex);
        Quad4 pr = quadOf(prev);
        const Quad4 primary = splat({7, 7, 7, 7});   // legacy modes never read PRIMARY_COLOR
        applyEnv(p, tex, primary, pr);
        for (int l = 0; l < 4; ++l)
          EXPECT_RGBA_NEAR(lane(pr, l), legacyExpected(kModes[m], kBases[b], prev[l], ex[l], color), 1e-6f,
                           kModeNames[m] << " on " << kBaseNames[b] << ", unit " << unit << ", lane " << l);
        // Only the unit's own texture is read, and only when the table uses it.
        const bool usesTexture = !(kModes[m] == GL_DECAL && kBases[b] != GL_RGB && kBases[b] != GL_RGBA);
        EXPECT_EQ(p.texturesRead, usesTexture ? uint8_t(1u << unit) : uint8_t(0))
            << kModeNames[m] << " on " << kBaseNames[b];
      }
    }
  }
}

// The bytes Debian's OSMesa drew (llvmpipe and softpipe identical) for texel bytes
// (204, 153, 102, 77), primary (0.2, 0.4, 0.6, 0.8), TEXTURE_ENV_COLOR (0.25, 0.5, 0.75, 0.5);
// ours in float, converted as the reference converts (round-half-even of v·255, SPEC_NOTES 0).
TEST(TexEnvLegacy, MatchesTheBytesTheReferenceDrew) {
  static const uint8_t kRef[6][5][4] = {
      {{51, 102, 153, 77}, {51, 102, 153, 62}, {51, 102, 153, 204}, {51, 102, 153, 62}, {51, 102, 153, 62}},
      {{204, 204, 204, 204}, {41, 82, 122, 204}, {51, 102, 153, 204}, {61, 122, 184, 204}, {255, 255, 255, 204}},
      {{204, 204, 204, 77}, {41, 82, 122, 62}, {51, 102, 153, 204}, {61, 122, 184, 62}, {255, 255, 255, 62}},
      {{204, 204, 204, 204}, {41, 82, 122, 163}, {51, 102, 153, 204}, {61, 122, 184, 143}, {255, 255, 255, 255}},
      {{204, 153, 102, 204}, {41, 61, 61, 204}, {204, 153, 102, 204}, {61, 117, 168, 204}, {255, 255, 255, 204}},
      {{204, 153, 102, 77}, {41, 61, 61, 62}, {97, 117, 138, 204}, {61, 117, 168, 62}, {255, 255, 255, 62}},
  };
  const Rgba t = {204 / 255.0f, 153 / 255.0f, 102 / 255.0f, 77 / 255.0f};
  for (int b = 0; b < 6; ++b) {
    for (int m = 0; m < 5; ++m) {
      TexEnvState env;
      env.mode = kModes[m];
      const float c[4] = {0.25f, 0.5f, 0.75f, 0.5f};
      std::memcpy(env.color, c, sizeof c);
      const EnvProgram p = buildEnvProgram(env, kBases[b], 0, 1);
      Quad4 tex[kEnvUnits] = {};
      tex[0] = splat(expand(kBases[b], t));
      Quad4 prev = splat({0.2f, 0.4f, 0.6f, 0.8f});
      applyEnv(p, tex, prev, prev);
      for (int ch = 0; ch < 4; ++ch)
        EXPECT_EQ(int(std::nearbyint(prev.v[ch][0] * 255.0f)), int(kRef[b][m][ch]))
            << kModeNames[m] << " on " << kBaseNames[b] << ", channel " << ch;
    }
  }
}

// ---------------------------------------------------------------------------------------
// COMBINE

// A program evaluated on four lanes of arguments. Sources: arg0 = TEXTURE (unit 0), arg1 =
// PREVIOUS, arg2 = CONSTANT unless a test changes them.
struct CombineCase {
  TexEnvState env;
  CombineCase() {
    env.mode = GL_COMBINE;
    env.combine.srcRgb[0] = env.combine.srcAlpha[0] = GL_TEXTURE;
    env.combine.srcRgb[1] = env.combine.srcAlpha[1] = GL_PREVIOUS;
    env.combine.srcRgb[2] = env.combine.srcAlpha[2] = GL_CONSTANT;
    for (int i = 0; i < 3; ++i) {
      env.combine.opRgb[i] = GL_SRC_COLOR;
      env.combine.opAlpha[i] = GL_SRC_ALPHA;
    }
  }
  CombineCase& func(GLenum rgb, GLenum alpha) {
    env.combine.rgbFunc = rgb;
    env.combine.alphaFunc = alpha;
    return *this;
  }
  // Runs with texture lanes t, previous lanes p, constant c, primary q; returns the result.
  Quad4 run(const Quad4& t, const Quad4& p, Rgba c, const Quad4& q, uint32_t usable = 0xFF, int unit = 0) const {
    TexEnvState e = env;
    std::memcpy(e.color, &c, sizeof e.color);
    const EnvProgram prog = buildEnvProgram(e, GL_RGBA, unit, usable);
    Quad4 tex[kEnvUnits];
    for (auto& x : tex) x = splat({0.5f, 0.5f, 0.5f, 0.5f});
    tex[unit] = t;
    Quad4 out = p;
    applyEnv(prog, tex, q, out);
    return out;
  }
};

const Rgba kT[4] = {{0.8f, 0.6f, 0.4f, 0.3f}, {0.1f, 0.9f, 0.5f, 0.7f}, {1, 0, 0.25f, 1}, {0.0f, 1, 0.75f, 0.2f}};
const Rgba kP[4] = {{0.2f, 0.4f, 0.6f, 0.8f}, {0.9f, 0.3f, 0.1f, 0.5f}, {0.5f, 0.5f, 0.5f, 0.5f}, {1, 0, 1, 0.9f}};
const Rgba kC = {0.25f, 0.5f, 0.75f, 0.4f};
const Rgba kQ[4] = {{0.3f, 0.3f, 0.9f, 0.6f}, {0.7f, 0.2f, 0.0f, 1.0f}, {0.1f, 0.8f, 0.4f, 0.3f}, {0.6f, 0.6f, 0.6f, 0.1f}};

float ch(Rgba v, int c) { return c == 0 ? v.r : c == 1 ? v.g : c == 2 ? v.b : v.a; }

// Checks every lane and channel of `got` against f(t, p, c, channel).
template <class F>
void expectLanes(const Quad4& got, F f, const char* what) {
  for (int l = 0; l < 4; ++l)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(got.v[c][l], f(kT[l], kP[l], kQ[l], c), 1e-6f) << what << ", lane " << l << ", channel " << c;
}

TEST(TexEnvCombine, EveryFunction) {
  const Quad4 t = quadOf(kT), p = quadOf(kP), q = quadOf(kQ);
  struct F {
    GLenum func;
    const char* name;
    float (*f)(float a0, float a1, float a2);
  };
  const F funcs[] = {
      {GL_REPLACE, "REPLACE", [](float a0, float, float) { return a0; }},
      {GL_MODULATE, "MODULATE", [](float a0, float a1, float) { return a0 * a1; }},
      {GL_ADD, "ADD", [](float a0, float a1, float) { return sat(a0 + a1); }},
      {GL_ADD_SIGNED, "ADD_SIGNED", [](float a0, float a1, float) { return sat(a0 + a1 - 0.5f); }},
      {GL_INTERPOLATE, "INTERPOLATE", [](float a0, float a1, float a2) { return a0 * a2 + a1 * (1 - a2); }},
      {GL_SUBTRACT, "SUBTRACT", [](float a0, float a1, float) { return sat(a0 - a1); }},
      {GL_MODULATE_ADD_ATI, "MODULATE_ADD_ATI", [](float a0, float a1, float a2) { return sat(a0 * a2 + a1); }},
      {GL_MODULATE_SIGNED_ADD_ATI, "MODULATE_SIGNED_ADD_ATI",
       [](float a0, float a1, float a2) { return sat(a0 * a2 + a1 - 0.5f); }},
      {GL_MODULATE_SUBTRACT_ATI, "MODULATE_SUBTRACT_ATI", [](float a0, float a1, float a2) { return sat(a0 * a2 - a1); }},
  };
  for (const F& fn : funcs) {
    // The same function on RGB and alpha, and RGB with REPLACE alpha to show they are separate.
    const Quad4 both = CombineCase().func(fn.func, fn.func).run(t, p, kC, q);
    expectLanes(both, [&](Rgba tt, Rgba pp, Rgba, int c) { return fn.f(ch(tt, c), ch(pp, c), ch(kC, c)); }, fn.name);
    const Quad4 rgbOnly = CombineCase().func(fn.func, GL_REPLACE).run(t, p, kC, q);
    expectLanes(rgbOnly,
                [&](Rgba tt, Rgba pp, Rgba, int c) { return c == 3 ? tt.a : fn.f(ch(tt, c), ch(pp, c), ch(kC, c)); },
                fn.name);
  }
}

TEST(TexEnvCombine, AddSignedAndSubtractClampAtZeroAddClampsAtOne) {
  const Quad4 t = splat({0.1f, 0.9f, 0.5f, 0.2f}), p = splat({0.2f, 0.8f, 0.5f, 0.1f}), q = splat({0, 0, 0, 0});
  Quad4 r = CombineCase().func(GL_ADD_SIGNED, GL_ADD_SIGNED).run(t, p, kC, q);
  EXPECT_FLOAT_EQ(r.v[0][2], 0.0f);  // 0.1 + 0.2 − 0.5 < 0
  EXPECT_FLOAT_EQ(r.v[1][0], 1.0f);  // 0.9 + 0.8 − 0.5 > 1
  EXPECT_FLOAT_EQ(r.v[2][1], 0.5f);
  EXPECT_FLOAT_EQ(r.v[3][3], 0.0f);
  r = CombineCase().func(GL_SUBTRACT, GL_SUBTRACT).run(t, p, kC, q);
  EXPECT_FLOAT_EQ(r.v[0][0], 0.0f);
  EXPECT_NEAR(r.v[1][0], 0.1f, 1e-6f);
  EXPECT_NEAR(r.v[3][0], 0.1f, 1e-6f);
  r = CombineCase().func(GL_ADD, GL_ADD).run(t, p, kC, q);
  EXPECT_FLOAT_EQ(r.v[1][0], 1.0f);
  EXPECT_FLOAT_EQ(r.v[2][0], 1.0f);
}

TEST(TexEnvCombine, Dot3RgbAndRgba) {
  // dot = 4·Σ(a0 − ½)(a1 − ½) over RGB, replicated; DOT3_RGBA puts it in alpha too.
  const Quad4 t = quadOf(kT), p = quadOf(kP), q = quadOf(kQ);
  auto dot = [](Rgba a, Rgba b) {
    return 4 * ((a.r - 0.5f) * (b.r - 0.5f) + (a.g - 0.5f) * (b.g - 0.5f) + (a.b - 0.5f) * (b.b - 0.5f));
  };
  for (float scale : {1.0f, 2.0f, 4.0f}) {
    CombineCase c;
    c.func(GL_DOT3_RGB, GL_REPLACE);
    c.env.combine.rgbScale = scale;
    expectLanes(c.run(t, p, kC, q),
                [&](Rgba tt, Rgba pp, Rgba, int ch) { return ch == 3 ? tt.a : sat(scale * dot(tt, pp)); }, "DOT3_RGB");
    c.func(GL_DOT3_RGBA, GL_REPLACE);  // COMBINE_ALPHA is ignored
    c.env.combine.alphaScale = 1.0f;
    expectLanes(c.run(t, p, kC, q), [&](Rgba tt, Rgba pp, Rgba, int ch) { return sat((ch == 3 ? 1 : scale) * dot(tt, pp)); },
                "DOT3_RGBA");
  }
  // The reference scales DOT3_RGBA's alpha by ALPHA_SCALE (probed: 13,13,13,51 with RGB_SCALE 1 /
  // ALPHA_SCALE 4 on a dot of 0.05).
  CombineCase c;
  c.func(GL_DOT3_RGBA, GL_SUBTRACT);
  c.env.combine.alphaScale = 4;
  const Quad4 pr = splat({0.6f, 0.55f, 0.5f, 0.3f});
  c.env.combine.srcRgb[0] = c.env.combine.srcRgb[1] = GL_PRIMARY_COLOR;
  Quad4 r = c.run(t, p, kC, pr);
  EXPECT_NEAR(r.v[0][1], 0.05f, 1e-6f);
  EXPECT_NEAR(r.v[3][1], 0.2f, 1e-6f);
  EXPECT_EQ(int(std::nearbyint(r.v[0][1] * 255)), 13);
  EXPECT_EQ(int(std::nearbyint(r.v[3][1] * 255)), 51);
}

TEST(TexEnvCombine, Dot3ExtIgnoresTheScales) {
  // EXT_texture_env_dot3, as probed: DOT3_RGBA_EXT ignores both scales; DOT3_RGB_EXT ignores
  // RGB_SCALE but its separate alpha still takes ALPHA_SCALE.
  const Quad4 pr = splat({0.6f, 0.55f, 0.5f, 0.3f});
  const Quad4 zero = splat({0, 0, 0, 0});
  CombineCase c;
  c.env.combine.srcRgb[0] = c.env.combine.srcRgb[1] = c.env.combine.srcAlpha[0] = GL_PRIMARY_COLOR;
  c.env.combine.rgbScale = 4;
  c.env.combine.alphaScale = 4;
  c.func(GL_DOT3_RGBA_EXT, GL_REPLACE);
  Quad4 r = c.run(zero, zero, kC, pr);
  EXPECT_NEAR(r.v[0][0], 0.05f, 1e-6f);
  EXPECT_NEAR(r.v[3][0], 0.05f, 1e-6f);
  c.func(GL_DOT3_RGB_EXT, GL_REPLACE);
  r = c.run(zero, zero, kC, pr);
  EXPECT_NEAR(r.v[2][0], 0.05f, 1e-6f);
  EXPECT_FLOAT_EQ(r.v[3][0], 1.0f);  // 0.3 · 4 clamped
}

TEST(TexEnvCombine, EveryOperand) {
  const Quad4 t = quadOf(kT), p = quadOf(kP), q = quadOf(kQ);
  const GLenum ops[4] = {GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA};
  auto take = [](GLenum op, Rgba v, int c) {
    switch (op) {
      case GL_SRC_COLOR: return ch(v, c);
      case GL_ONE_MINUS_SRC_COLOR: return 1 - ch(v, c);
      case GL_SRC_ALPHA: return v.a;
      default: return 1 - v.a;
    }
  };
  for (int arg = 0; arg < 3; ++arg) {
    for (GLenum op : ops) {
      // INTERPOLATE reads all three arguments; change one operand at a time.
      CombineCase c;
      c.func(GL_INTERPOLATE, GL_INTERPOLATE);
      c.env.combine.opRgb[arg] = op;
      const bool alphaOp = op == GL_SRC_ALPHA || op == GL_ONE_MINUS_SRC_ALPHA;
      if (alphaOp) c.env.combine.opAlpha[arg] = op;
      const Quad4 r = c.run(t, p, kC, q);
      expectLanes(
          r,
          [&](Rgba tt, Rgba pp, Rgba, int chn) {
            const Rgba src[3] = {tt, pp, kC};
            float a[3];
            for (int i = 0; i < 3; ++i) {
              const GLenum o = chn == 3 ? (i == arg && alphaOp ? op : GL_SRC_ALPHA) : (i == arg ? op : GL_SRC_COLOR);
              a[i] = take(o, src[i], chn);
            }
            return a[0] * a[2] + a[1] * (1 - a[2]);
          },
          "operand");
    }
  }
}

TEST(TexEnvCombine, EverySource) {
  const Quad4 t = quadOf(kT), p = quadOf(kP), q = quadOf(kQ);
  struct S {
    GLenum src;
    const char* name;
  };
  const S sources[] = {{GL_TEXTURE, "TEXTURE"}, {GL_CONSTANT, "CONSTANT"}, {GL_PRIMARY_COLOR, "PRIMARY_COLOR"},
                       {GL_PREVIOUS, "PREVIOUS"}, {GL_ZERO, "ZERO"}, {GL_ONE, "ONE"}, {GL_TEXTURE0, "TEXTURE0"}};
  for (const S& s : sources) {
    CombineCase c;
    c.func(GL_REPLACE, GL_REPLACE);
    c.env.combine.srcRgb[0] = c.env.combine.srcAlpha[0] = s.src;
    const Quad4 r = c.run(t, p, kC, q);
    expectLanes(
        r,
        [&](Rgba tt, Rgba pp, Rgba qq, int chn) {
          switch (s.src) {
            case GL_CONSTANT: return ch(kC, chn);
            case GL_PRIMARY_COLOR: return ch(qq, chn);
            case GL_PREVIOUS: return ch(pp, chn);
            case GL_ZERO: return 0.0f;
            case GL_ONE: return 1.0f;
            default: return ch(tt, chn);
          }
        },
        s.name);
  }
}

TEST(TexEnvCombine, CrossbarReadsTheNamedUnit) {
  // Unit 2 sampling with TEXTURE3 and TEXTURE0 as sources: each reads its own unit's colour.
  TexEnvState env;
  env.mode = GL_COMBINE;
  env.combine.rgbFunc = GL_MODULATE;
  env.combine.alphaFunc = GL_ADD;
  env.combine.srcRgb[0] = env.combine.srcAlpha[0] = GL_TEXTURE3;
  env.combine.srcRgb[1] = env.combine.srcAlpha[1] = GL_TEXTURE0;
  const EnvProgram prog = buildEnvProgram(env, GL_RGB, 2, 0x0F);
  EXPECT_EQ(prog.texturesRead, uint8_t(0x09));
  Quad4 tex[kEnvUnits];
  for (int u = 0; u < kEnvUnits; ++u) tex[u] = splat({0.1f * float(u + 1), 0.5f, 0.25f, 0.05f * float(u + 1)});
  Quad4 prev = splat({1, 1, 1, 1});
  applyEnv(prog, tex, prev, prev);
  EXPECT_NEAR(prev.v[0][3], 0.4f * 0.1f, 1e-6f);
  EXPECT_NEAR(prev.v[1][3], 0.25f, 1e-6f);
  EXPECT_NEAR(prev.v[3][3], 0.2f + 0.05f, 1e-6f);
}

TEST(TexEnvCombine, CrossbarToAnUnusableUnitReadsZero) {
  // The reference's TEXTUREn of a disabled or incomplete unit: red 0, the rest undefined
  // (mostly 0); ours is (0, 0, 0, 0) before the operand. The probes: REPLACE(T1) drew 0,0,0,0;
  // ADD(T1, PRIMARY) drew the primary colour; the chain went on.
  TexEnvState env;
  env.mode = GL_COMBINE;
  env.combine.rgbFunc = env.combine.alphaFunc = GL_ADD;
  env.combine.srcRgb[0] = env.combine.srcAlpha[0] = GL_TEXTURE1;
  env.combine.srcRgb[1] = env.combine.srcAlpha[1] = GL_PRIMARY_COLOR;
  const EnvProgram prog = buildEnvProgram(env, GL_RGBA, 0, 0x01);
  EXPECT_EQ(prog.texturesRead, uint8_t(0)) << "an unusable unit is never sampled";
  Quad4 tex[kEnvUnits];
  for (auto& x : tex) x = splat({0.9f, 0.9f, 0.9f, 0.9f});
  const Quad4 q = quadOf(kQ);
  Quad4 prev = quadOf(kP);
  applyEnv(prog, tex, q, prev);
  for (int l = 0; l < 4; ++l) EXPECT_RGBA_NEAR(lane(prev, l), kQ[l], 1e-6f, "lane " << l);
  // With a complement the red channel is 1, as on the reference.
  env.combine.opRgb[0] = GL_ONE_MINUS_SRC_COLOR;
  prev = quadOf(kP);
  applyEnv(buildEnvProgram(env, GL_RGBA, 0, 0x01), tex, q, prev);
  EXPECT_FLOAT_EQ(prev.v[0][0], 1.0f);
}

TEST(TexEnvCombine, ScalesMultiplyThenClamp) {
  const Quad4 t = quadOf(kT), p = quadOf(kP), q = quadOf(kQ);
  for (float rs : {1.0f, 2.0f, 4.0f}) {
    for (float as : {1.0f, 2.0f, 4.0f}) {
      CombineCase c;
      c.func(GL_MODULATE, GL_SUBTRACT);
      c.env.combine.rgbScale = rs;
      c.env.combine.alphaScale = as;
      expectLanes(c.run(t, p, kC, q),
                  [&](Rgba tt, Rgba pp, Rgba, int chn) {
                    return chn == 3 ? sat(as * (tt.a - pp.a)) : sat(rs * ch(tt, chn) * ch(pp, chn));
                  },
                  "scale");
    }
  }
}

TEST(TexEnvCombine, DefaultsAreTable623) {
  // Default COMBINE: MODULATE(TEXTURE, PREVIOUS) on both, scale 1.
  TexEnvState env;
  env.mode = GL_COMBINE;
  const EnvProgram prog = buildEnvProgram(env, GL_RGBA, 1, 0xFF);
  EXPECT_EQ(prog.rgbFunc, EnvFunc::Modulate);
  EXPECT_EQ(prog.alphaFunc, EnvFunc::Modulate);
  EXPECT_EQ(prog.rgb[0].src, EnvSource(1));
  EXPECT_EQ(prog.rgb[1].src, EnvSource::Previous);
  EXPECT_EQ(prog.rgb[2].src, EnvSource::Constant);
  EXPECT_EQ(prog.rgb[2].op, EnvOperand::Alpha);
  EXPECT_EQ(prog.alpha[0].op, EnvOperand::Alpha);
  EXPECT_EQ(prog.rgbArgs, 2);
  EXPECT_EQ(prog.texturesRead, uint8_t(0x02));
  EXPECT_FLOAT_EQ(prog.rgbScale, 1.0f);
}

TEST(TexEnvCombine, PreviousAsEveryArgumentIsReadBeforeItIsWritten) {
  CombineCase c;
  c.func(GL_INTERPOLATE, GL_INTERPOLATE);
  for (int i = 0; i < 3; ++i) c.env.combine.srcRgb[i] = c.env.combine.srcAlpha[i] = GL_PREVIOUS;
  const Quad4 t = quadOf(kT), q = quadOf(kQ);
  const Quad4 r = c.run(t, quadOf(kP), kC, q);
  expectLanes(r, [](Rgba, Rgba pp, Rgba, int chn) { const float v = ch(pp, chn); return v * v + v * (1 - v); },
              "previous");
}

TEST(TexEnvCombine, NonFiniteInputsGiveFiniteResults) {
  CombineCase c;
  c.func(GL_ADD, GL_MODULATE);
  const Quad4 bad = splat({NAN, INFINITY, -INFINITY, NAN});
  const Quad4 r = c.run(bad, bad, kC, bad);
  for (int chn = 0; chn < 4; ++chn)
    for (int l = 0; l < 4; ++l) {
      EXPECT_GE(r.v[chn][l], 0.0f);
      EXPECT_LE(r.v[chn][l], 1.0f);
    }
}

// ---------------------------------------------------------------------------------------
// Entry points

#define EXPECT_GL_ERROR(e) EXPECT_EQ(glGetError(), GLenum(e)) << "after line " << __LINE__

std::array<GLfloat, 4> envf(GLenum pname, GLenum target = GL_TEXTURE_ENV) {
  std::array<GLfloat, 4> v{-9, -9, -9, -9};
  glGetTexEnvfv(target, pname, v.data());
  return v;
}
std::array<GLint, 4> envi(GLenum pname, GLenum target = GL_TEXTURE_ENV) {
  std::array<GLint, 4> v{-9, -9, -9, -9};
  glGetTexEnviv(target, pname, v.data());
  return v;
}

class TexEnvApi : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ctx.ok());
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  }
  gltest::Context ctx{8, 8};
};

TEST_F(TexEnvApi, DefaultsAsTable623) {
  const struct {
    GLenum pname;
    GLint value;
  } enums[] = {
      {GL_TEXTURE_ENV_MODE, GL_MODULATE}, {GL_COMBINE_RGB, GL_MODULATE},      {GL_COMBINE_ALPHA, GL_MODULATE},
      {GL_SOURCE0_RGB, GL_TEXTURE},       {GL_SOURCE1_RGB, GL_PREVIOUS},      {GL_SOURCE2_RGB, GL_CONSTANT},
      {GL_SOURCE0_ALPHA, GL_TEXTURE},     {GL_SOURCE1_ALPHA, GL_PREVIOUS},    {GL_SOURCE2_ALPHA, GL_CONSTANT},
      {GL_OPERAND0_RGB, GL_SRC_COLOR},    {GL_OPERAND1_RGB, GL_SRC_COLOR},    {GL_OPERAND2_RGB, GL_SRC_ALPHA},
      {GL_OPERAND0_ALPHA, GL_SRC_ALPHA},  {GL_OPERAND1_ALPHA, GL_SRC_ALPHA},  {GL_OPERAND2_ALPHA, GL_SRC_ALPHA},
      {GL_RGB_SCALE, 1},                  {GL_ALPHA_SCALE, 1},
  };
  for (GLint u = 0; u < 8; ++u) {
    glActiveTexture(GLenum(GL_TEXTURE0 + u));
    for (const auto& e : enums) {
      EXPECT_EQ(envi(e.pname)[0], e.value) << "pname 0x" << std::hex << e.pname << " unit " << u;
      EXPECT_EQ(envf(e.pname)[0], GLfloat(e.value)) << "pname 0x" << std::hex << e.pname;
      EXPECT_EQ(envi(e.pname)[1], -9) << "one value only";
    }
    EXPECT_EQ(envf(GL_TEXTURE_ENV_COLOR), (std::array<GLfloat, 4>{0, 0, 0, 0}));
    EXPECT_EQ(envf(GL_TEXTURE_LOD_BIAS, GL_TEXTURE_FILTER_CONTROL)[0], 0.0f);
  }
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(TexEnvApi, EveryPnameRoundTrips) {
  struct Set {
    GLenum pname;
    GLenum value;
  };
  const Set sets[] = {
      {GL_TEXTURE_ENV_MODE, GL_REPLACE},      {GL_TEXTURE_ENV_MODE, GL_DECAL},
      {GL_TEXTURE_ENV_MODE, GL_BLEND},        {GL_TEXTURE_ENV_MODE, GL_ADD},
      {GL_TEXTURE_ENV_MODE, GL_COMBINE},      {GL_COMBINE_RGB, GL_REPLACE},
      {GL_COMBINE_RGB, GL_ADD_SIGNED},        {GL_COMBINE_RGB, GL_INTERPOLATE},
      {GL_COMBINE_RGB, GL_SUBTRACT},          {GL_COMBINE_RGB, GL_DOT3_RGB},
      {GL_COMBINE_RGB, GL_DOT3_RGBA},         {GL_COMBINE_RGB, GL_DOT3_RGBA_EXT},
      {GL_COMBINE_RGB, GL_MODULATE_ADD_ATI},  {GL_COMBINE_ALPHA, GL_SUBTRACT},
      {GL_COMBINE_ALPHA, GL_ADD},             {GL_COMBINE_ALPHA, GL_MODULATE_SUBTRACT_ATI},
      {GL_SOURCE0_RGB, GL_TEXTURE7},          {GL_SOURCE1_RGB, GL_PRIMARY_COLOR},
      {GL_SOURCE2_RGB, GL_ZERO},              {GL_SOURCE0_ALPHA, GL_ONE},
      {GL_SOURCE1_ALPHA, GL_TEXTURE2},        {GL_SOURCE2_ALPHA, GL_PREVIOUS},
      {GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_ALPHA}, {GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_COLOR},
      {GL_OPERAND2_RGB, GL_SRC_COLOR},        {GL_OPERAND0_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
      {GL_OPERAND1_ALPHA, GL_ONE_MINUS_SRC_ALPHA}, {GL_OPERAND2_ALPHA, GL_SRC_ALPHA},
  };
  for (int form = 0; form < 4; ++form) {
    for (const Set& s : sets) {
      const GLint iv[4] = {GLint(s.value), 0, 0, 0};
      const GLfloat fv[4] = {GLfloat(s.value), 0, 0, 0};
      switch (form) {
        case 0: glTexEnvi(GL_TEXTURE_ENV, s.pname, GLint(s.value)); break;
        case 1: glTexEnvf(GL_TEXTURE_ENV, s.pname, GLfloat(s.value)); break;
        case 2: glTexEnviv(GL_TEXTURE_ENV, s.pname, iv); break;
        default: glTexEnvfv(GL_TEXTURE_ENV, s.pname, fv); break;
      }
      EXPECT_GL_ERROR(GL_NO_ERROR);
      EXPECT_EQ(envi(s.pname)[0], GLint(s.value)) << "form " << form << " pname 0x" << std::hex << s.pname;
      EXPECT_EQ(envf(s.pname)[0], GLfloat(s.value));
    }
  }
  for (GLfloat scale : {2.0f, 4.0f, 1.0f}) {
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, scale);
    glTexEnvi(GL_TEXTURE_ENV, GL_ALPHA_SCALE, GLint(scale));
    EXPECT_GL_ERROR(GL_NO_ERROR);
    EXPECT_EQ(envf(GL_RGB_SCALE)[0], scale);
    EXPECT_EQ(envi(GL_ALPHA_SCALE)[0], GLint(scale));
  }
}

TEST_F(TexEnvApi, ColourIsClampedAndIntegerFormsConvertAsTheReference) {
  // Probed on the reference: (2, −1, 0.5, 0.25) reads (1, 0, 0.5, 0.25), as integers
  // (2147483647, 0, 1073741823, 536870911); 0.1 reads 214748367 (truncated 2147483647·v).
  const GLfloat c[4] = {2, -1, 0.5f, 0.25f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
  EXPECT_EQ(envf(GL_TEXTURE_ENV_COLOR), (std::array<GLfloat, 4>{1, 0, 0.5f, 0.25f}));
  EXPECT_EQ(envi(GL_TEXTURE_ENV_COLOR), (std::array<GLint, 4>{2147483647, 0, 1073741823, 536870911}));
  const GLfloat d[4] = {0.1f, 0.2f, 0.3f, 0.4f};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, d);
  EXPECT_EQ(envi(GL_TEXTURE_ENV_COLOR), (std::array<GLint, 4>{214748367, 429496735, 644245119, 858993471}));
  const GLfloat e[4] = {1.0f / 255, 0.5f, 127.0f / 255, 1};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, e);
  EXPECT_EQ(envi(GL_TEXTURE_ENV_COLOR), (std::array<GLint, 4>{8421504, 1073741823, 1069531071, 2147483647}));
  // glTexEnviv maps integers onto [−1, 1] as (2c + 1) / (2^32 − 1), then clamps.
  const GLint i4[4] = {INT_MAX, 0, INT_MAX / 2, -INT_MAX};
  glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, i4);
  auto f = envf(GL_TEXTURE_ENV_COLOR);
  EXPECT_EQ(f[0], 1.0f);
  EXPECT_FLOAT_EQ(f[1], float(1.0 / 4294967295.0));  // reads 2.32831e-10 on the reference
  EXPECT_FLOAT_EQ(f[2], 0.5f);
  EXPECT_EQ(f[3], 0.0f);
  EXPECT_EQ(envi(GL_TEXTURE_ENV_COLOR), (std::array<GLint, 4>{2147483647, 0, 1073741823, 0}));
  const GLint j4[4] = {1, -1, 1000, INT_MIN};
  glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, j4);
  EXPECT_EQ(envi(GL_TEXTURE_ENV_COLOR), (std::array<GLint, 4>{1, 0, 1000, 0}));
  // The scalar forms set (param, 0, 0, 0), glTexEnvi unnormalised (probed).
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 0.5f);
  EXPECT_EQ(envf(GL_TEXTURE_ENV_COLOR), (std::array<GLfloat, 4>{0.5f, 0, 0, 0}));
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 1);
  EXPECT_EQ(envf(GL_TEXTURE_ENV_COLOR), (std::array<GLfloat, 4>{1, 0, 0, 0}));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(TexEnvApi, FloatEnumsTruncate) {
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, 7681.7f);  // GL_REPLACE = 7681
  EXPECT_GL_ERROR(GL_NO_ERROR);
  EXPECT_EQ(envi(GL_TEXTURE_ENV_MODE)[0], GL_REPLACE);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, 8448.4f);
  EXPECT_EQ(envi(GL_TEXTURE_ENV_MODE)[0], GL_MODULATE);
  glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, NAN);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glTexEnvf(GL_TEXTURE_ENV, GL_SOURCE0_RGB, 1e30f);
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
}

TEST_F(TexEnvApi, LodBiasIsStoredAsGivenAndTruncatesAsAnInteger) {
  const struct {
    float set;
    GLint asInt;
  } cases[] = {{1.6f, 1}, {-1.5f, -1}, {0.5f, 0}, {-0.5f, 0}, {2.5f, 2}, {-2.7f, -2}, {100.0f, 100}};
  for (const auto& c : cases) {
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, c.set);
    EXPECT_EQ(envf(GL_TEXTURE_LOD_BIAS, GL_TEXTURE_FILTER_CONTROL)[0], c.set);
    EXPECT_EQ(envi(GL_TEXTURE_LOD_BIAS, GL_TEXTURE_FILTER_CONTROL)[0], c.asInt) << c.set;
  }
  glTexEnvi(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 3);
  EXPECT_EQ(envf(GL_TEXTURE_LOD_BIAS, GL_TEXTURE_FILTER_CONTROL)[0], 3.0f);
  const GLint big[1] = {INT_MAX};
  glTexEnviv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, big);  // not normalised
  EXPECT_EQ(envf(GL_TEXTURE_LOD_BIAS, GL_TEXTURE_FILTER_CONTROL)[0], float(INT_MAX));
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

TEST_F(TexEnvApi, StateIsPerUnit) {
  glActiveTexture(GL_TEXTURE2);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
  glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.25f);
  const GLfloat c[4] = {0.5f, 0.25f, 1, 1};
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
  glActiveTexture(GL_TEXTURE1);
  EXPECT_EQ(envi(GL_TEXTURE_ENV_MODE)[0], GL_MODULATE);
  EXPECT_EQ(envf(GL_TEXTURE_LOD_BIAS, GL_TEXTURE_FILTER_CONTROL)[0], 0.0f);
  EXPECT_EQ(envf(GL_TEXTURE_ENV_COLOR)[0], 0.0f);
  glActiveTexture(GL_TEXTURE2);
  EXPECT_EQ(envi(GL_TEXTURE_ENV_MODE)[0], GL_ADD);
  EXPECT_EQ(envf(GL_TEXTURE_LOD_BIAS, GL_TEXTURE_FILTER_CONTROL)[0], 1.25f);
  EXPECT_EQ(envf(GL_TEXTURE_ENV_COLOR)[1], 0.25f);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// Every error the reference gives, each leaving every piece of env state as it was (this
// test, run against Debian's OSMesa, passes there except for the two entries marked "ours").
TEST_F(TexEnvApi, ErrorsChangeNothing) {
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
  glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2);
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));
  auto snapshot = [] {
    std::array<GLint, 24> s{};
    const GLenum pn[] = {GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB,   GL_COMBINE_ALPHA,  GL_SOURCE0_RGB,   GL_SOURCE1_RGB,
                         GL_SOURCE2_RGB,      GL_SOURCE0_ALPHA, GL_SOURCE1_ALPHA,  GL_SOURCE2_ALPHA, GL_OPERAND0_RGB,
                         GL_OPERAND1_RGB,     GL_OPERAND2_RGB,  GL_OPERAND0_ALPHA, GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA,
                         GL_RGB_SCALE,        GL_ALPHA_SCALE};
    int k = 0;
    for (GLenum p : pn) s[k++] = envi(p)[0];
    const auto c = envi(GL_TEXTURE_ENV_COLOR);
    for (int i = 0; i < 4; ++i) s[k++] = c[i];
    s[k++] = GLint(envf(GL_TEXTURE_LOD_BIAS, GL_TEXTURE_FILTER_CONTROL)[0] * 1000);
    return s;
  };
  const auto before = snapshot();
  struct Bad {
    const char* what;
    GLenum error;
    void (*call)();
  };
  const Bad bad[] = {
      {"target TEXTURE_2D", GL_INVALID_ENUM, [] { glTexEnvi(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_ADD); }},
      // ours: the reference (GL 4.5) accepts point sprites and NV_texture_env_combine4
      // ARB_point_sprite: GL_COORD_REPLACE takes GL_TRUE/GL_FALSE, and is the target's only pname.
      {"POINT_SPRITE COORD_REPLACE not a boolean", GL_INVALID_VALUE, [] { glTexEnvi(0x8861, 0x8862, 7); }},
      {"POINT_SPRITE bad pname", GL_INVALID_ENUM, [] { glTexEnvi(0x8861, GL_TEXTURE_ENV_MODE, GL_REPLACE); }},
      {"pname MIN_FILTER", GL_INVALID_ENUM, [] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER, GL_NEAREST); }},
      {"LOD_BIAS on TEXTURE_ENV", GL_INVALID_ENUM, [] { glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, 1); }},
      {"MODE on FILTER_CONTROL", GL_INVALID_ENUM, [] { glTexEnvi(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, GL_ADD); }},
      {"mode SUBTRACT", GL_INVALID_ENUM, [] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_SUBTRACT); }},
      {"mode COMBINE4_NV", GL_INVALID_ENUM, [] { glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, 0x8503); }},
      {"combine rgb DECAL", GL_INVALID_ENUM, [] { glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DECAL); }},
      {"combine alpha DOT3_RGB", GL_INVALID_ENUM, [] { glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB); }},
      {"combine alpha DOT3_RGBA", GL_INVALID_ENUM, [] { glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGBA); }},
      {"source TEXTURE8", GL_INVALID_ENUM, [] { glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE0 + 8); }},
      {"source SRC_COLOR", GL_INVALID_ENUM, [] { glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_ALPHA, GL_SRC_COLOR); }},
      {"operand rgb ZERO", GL_INVALID_ENUM, [] { glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_ZERO); }},
      {"operand alpha SRC_COLOR", GL_INVALID_ENUM, [] { glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR); }},
      {"operand alpha 1-SRC_COLOR", GL_INVALID_ENUM,
       [] { glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_ALPHA, GL_ONE_MINUS_SRC_COLOR); }},
      {"rgb scale 3", GL_INVALID_VALUE, [] { glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3); }},
      {"rgb scale 2.5", GL_INVALID_VALUE, [] { glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.5f); }},
      {"rgb scale 4.0000005", GL_INVALID_VALUE, [] { glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0000005f); }},
      {"alpha scale 0", GL_INVALID_VALUE, [] { glTexEnvi(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 0); }},
      {"alpha scale NaN", GL_INVALID_VALUE, [] { glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, NAN); }},
      {"inside begin/end", GL_INVALID_OPERATION,
       [] {
         glBegin(GL_POINTS);
         glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
         glEnd();
       }},
      {"colour inside begin/end", GL_INVALID_OPERATION,
       [] {
         const GLfloat c[4] = {1, 1, 1, 1};
         glBegin(GL_TRIANGLES);
         glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
         glEnd();
       }},
      {"bias inside begin/end", GL_INVALID_OPERATION,
       [] {
         glBegin(GL_LINES);
         glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 2);
         glEnd();
       }},
  };
  for (const Bad& b : bad) {
    b.call();
    EXPECT_EQ(glGetError(), b.error) << b.what;
    EXPECT_EQ(snapshot(), before) << b.what << " changed state";
  }
}

TEST_F(TexEnvApi, QueryErrorsWriteNothing) {
  std::array<GLfloat, 4> f{-9, -9, -9, -9};
  glGetTexEnvfv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, f.data());
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, f.data());
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, f.data());
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER, f.data());
  EXPECT_GL_ERROR(GL_INVALID_ENUM);
  EXPECT_EQ(f, (std::array<GLfloat, 4>{-9, -9, -9, -9}));
  glBegin(GL_POINTS);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, f.data());
  glEnd();
  EXPECT_GL_ERROR(GL_INVALID_OPERATION);
  EXPECT_EQ(f[0], -9.0f);
  glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, nullptr);  // ignored, never a crash
  glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, nullptr);
  glTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, nullptr);
  EXPECT_GL_ERROR(GL_NO_ERROR);
}

// The inline fast path (applyEnvFast) runs exactly the programs it claims, with applyEnv's bits:
// every legacy mode on every base format and unit, plus combine programs that happen to be
// REPLACE/MODULATE of the texture and PREVIOUS, on random colours including values outside
// [0, 1] and NaN.
TEST(TexEnvFastPath, MatchesApplyEnvBitForBit) {
  const GLenum modes[] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE};
  const GLenum formats[] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
  gltest::Rng rng(7);
  int fastPrograms = 0;
  for (GLenum mode : modes)
    for (GLenum fmt : formats)
      for (int unit = 0; unit < 3; ++unit) {
        TexEnvState env;
        env.mode = mode;
        env.color[0] = 0.25f;
        env.color[3] = 0.75f;
        if (mode == GL_COMBINE) {
          env.combine.rgbFunc = unit == 1 ? GL_REPLACE : GL_MODULATE;
          env.combine.srcRgb[0] = unit == 2 ? GL_PREVIOUS : GL_TEXTURE;
          env.combine.srcRgb[1] = unit == 2 ? GL_TEXTURE : GL_PREVIOUS;
        }
        const EnvProgram p = buildEnvProgram(env, fmt, unit, 0x7);
        const bool expectFast = (mode == GL_REPLACE || mode == GL_MODULATE || mode == GL_COMBINE);
        if (expectFast) {
          EXPECT_TRUE(p.fast.on) << mode << " " << fmt << " unit " << unit;
        }
        if (!p.fast.on) continue;
        ++fastPrograms;
        for (int trial = 0; trial < 50; ++trial) {
          Quad4 tex[8], primary, prev;
          auto fill = [&](Quad4& q) {
            for (auto& ch : q.v)
              for (float& x : ch) x = float(rng.uniform(-0.25, 1.25));
          };
          for (auto& t : tex) fill(t);
          fill(primary);
          fill(prev);
          if (trial == 0) tex[unit].v[1][2] = std::nanf("");
          Quad4 a = prev, b = prev;
          applyEnv(p, tex, primary, a);
          applyEnvFast(p.fast, tex[unit], b);
          EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << mode << " " << fmt << " unit " << unit;
        }
      }
  EXPECT_GE(fastPrograms, 3 * 6 * 3);
}

}  // namespace
