// src/lighting/Lighting.cpp — the lighting equation per vertex (GL 1.5 §2.14.1) in the two
// formulations Lighting.h describes, and the per-draw setup (Mesa's state-derived values:
// normalised directions, the infinite half vector, light × material products, scene colour).
#include "lighting/Lighting.h"

#include <cmath>
#include <cstring>

namespace gl_compat {
namespace {

#if defined(__x86_64__) && defined(__GNUC__)
#define GL_COMPAT_LIGHT_FMA_CLONES [[gnu::target_clones("fma", "default")]]
#else
#define GL_COMPAT_LIGHT_FMA_CLONES
#endif

inline float dot3(const Vec3f& a, const Vec3f& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3f scale3(const Vec3f& v, float k) { return {v.x * k, v.y * k, v.z * k}; }
inline Vec3f sub3(const Vec3f& a, const Vec3f& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
// RSQ as the reference's program runs it: 1/sqrt(|x|) (0 gives Inf).
inline float rsq(float x) { return 1.0f / std::sqrt(std::fabs(x)); }
// Mesa's NORMALIZE_3FV (state-derived vectors): a zero vector stays zero.
inline Vec3f normalized(Vec3f v) {
  float len = dot3(v, v);
  if (len != 0.0f) v = scale3(v, 1.0f / std::sqrt(len));
  return v;
}
inline Vec4 mul4(const Vec4& a, const Vec4& b) { return Vec4(a.x * b.x, a.y * b.y, a.z * b.z, a.w * b.w); }

struct Color3 {
  float r = 0, g = 0, b = 0;
};

// One colour accumulation step: c += k · v, fused in the llvmpipe profile (the program's MAD).
template <bool Lp>
inline void mad(Color3& c, float k, const Vec4& v) {
  if constexpr (Lp) {
    c.r = std::fma(k, v.x, c.r);
    c.g = std::fma(k, v.y, c.g);
    c.b = std::fma(k, v.z, c.b);
  } else {
    c.r = c.r + k * v.x;
    c.g = c.g + k * v.y;
    c.b = c.b + k * v.z;
  }
}
inline void add(Color3& c, const Vec4& v) {
  c.r = v.x + c.r;
  c.g = v.y + c.g;
  c.b = v.z + c.b;
}

// Per-vertex material term of face f: the vertex colour when COLOR_MATERIAL tracks it.
struct FaceTerms {
  bool amb, diff, spec;
};

template <bool Lp, bool Fast>
GL_COMPAT_LIGHT_FMA_CLONES void lightT(const LightingSetup& s, const Vec4& eye, const Vec3f& n, const Vec4& color,
                                       float* front, float* back, float* frontSpec, float* backSpec,
                                       unsigned long long* terms) {
  const int faces = s.twoSide ? 2 : 1;
  Color3 col[2], spc[2];
  FaceTerms tr[2];
  for (int f = 0; f < faces; ++f) {
    const uint32_t t = s.tracked[f];
    tr[f] = {(t & kMatAmbient) != 0, (t & kMatDiffuse) != 0, (t & kMatSpecular) != 0};
    if (t & (kMatEmission | kMatAmbient | kMatDiffuse)) {
      // The program computes the scene colour itself when a term of it varies (MAD).
      const Vec4& e = (t & kMatEmission) ? color : s.emission[f];
      const Vec4& a = (t & kMatAmbient) ? color : s.ambient[f];
      if constexpr (Lp) {
        col[f] = {std::fma(s.modelAmbient.x, a.x, e.x), std::fma(s.modelAmbient.y, a.y, e.y),
                  std::fma(s.modelAmbient.z, a.z, e.z)};
      } else {
        col[f] = {s.modelAmbient.x * a.x + e.x, s.modelAmbient.y * a.y + e.y, s.modelAmbient.z * a.z + e.z};
      }
    } else {
      col[f] = {s.sceneColor[f].x, s.sceneColor[f].y, s.sceneColor[f].z};
    }
  }
  Vec3f eyeHat{0, 0, 0};
  const Vec3f V{eye.x, eye.y, eye.z};
  if (!Fast && s.localViewer && !s.shininessZero) eyeHat = scale3(V, rsq(dot3(V, V)));
  for (int i = 0; i < s.numLights; ++i) {
    const LitLight& L = s.light[i];
    Vec3f VP = L.direction;
    float att = 1.0f;
    bool hasAtt = false;
    Vec3f h = L.halfInf;
    if constexpr (!Fast) {
      float dist = 0.0f;  // |P - V| (exact) or its reciprocal square root (llvmpipe)
      if (L.positional) {
        const Vec3f d = sub3(L.position, V);
        const float dd = dot3(d, d);
        if constexpr (Lp) {
          dist = rsq(dd);
          VP = scale3(d, dist);
        } else {
          dist = std::sqrt(dd);
          VP = scale3(d, 1.0f / dist);
        }
      }
      if (L.spot) {
        const float sd = -dot3(VP, L.spotDir);
        if constexpr (Lp) {
          att = (L.cosCutoff < sd ? 1.0f : 0.0f) * llvmpipePow(std::fabs(sd), L.spotExponent);
        } else {
          att = sd >= L.cosCutoff ? std::pow(std::fmax(sd, 0.0f), L.spotExponent) : 0.0f;
        }
        hasAtt = true;
      }
      if (L.attenuated) {
        float q;
        if constexpr (Lp) {
          const float d = 1.0f / dist;  // RCP of the RSQ: (d⁻¹·d, d, d²) · k
          q = L.k[0] * (dist * d) + L.k[1] * d + L.k[2] * (d * d);
          const float da = 1.0f / q;
          att = hasAtt ? da * att : da;
        } else {
          q = L.k[0] + L.k[1] * dist + L.k[2] * (dist * dist);
          att = (1.0f / q) * att;
        }
        hasAtt = true;
      }
      if (!s.shininessZero) {
        if (s.localViewer) h = sub3(VP, eyeHat);
        else if (L.positional) h = Vec3f{VP.x, VP.y, VP.z + 1.0f};
        if (s.localViewer || L.positional) h = scale3(h, rsq(dot3(h, h)));
      }
    }
    const float nl = dot3(n, VP);
    const float nh = Fast || s.shininessZero ? 0.0f : dot3(n, h);
    for (int f = 0; f < faces; ++f) {
      ++*terms;
      // The back face lights the negated normal (§2.14.1): the dot products change sign.
      const float dl = f ? -nl : nl, dh = f ? -nh : nh;
      float litY = dl > 0.0f ? dl : 0.0f, litZ;
      if (Fast || s.shininessZero) {
        // Shininess 0: the specular factor is 1 wherever the light counts (0^0 = 1).
        litZ = Lp ? (0.0f < dl ? 1.0f : 0.0f) : (dl != 0.0f ? 1.0f : 0.0f);
      } else if constexpr (Lp) {
        const float e = std::fmin(std::fmax(s.shininess[f], -128.0f), 128.0f);  // LIT clamps
        litZ = dl > 0.0f ? llvmpipePow(dh > 0.0f ? dh : 0.0f, e) : 0.0f;
      } else {
        litZ = dl != 0.0f ? std::pow(dh > 0.0f ? dh : 0.0f, s.shininess[f]) : 0.0f;
      }
      const Vec4& amb = tr[f].amb ? mul4(L.ambient, color) : L.ambProd[f];
      const Vec4& dif = tr[f].diff ? mul4(L.diffuse, color) : L.diffProd[f];
      const Vec4& spe = tr[f].spec ? mul4(L.specular, color) : L.specProd[f];
      Color3& c = col[f];
      if (hasAtt) {
        litY *= att;
        litZ *= att;
        mad<Lp>(c, att, amb);
      } else {
        add(c, amb);
      }
      mad<Lp>(c, litY, dif);
      mad<Lp>(s.separateSpecular ? spc[f] : c, litZ, spe);
    }
  }
  for (int f = 0; f < faces; ++f) {
    float* out = f ? back : front;
    const Color3& c = col[f];
    float* spec = f ? backSpec : frontSpec;
    if (s.separateSpecular && spec) {
      // The secondary colour, clamped (§2.14.6), goes to the colour sum after texturing (§3.9).
      const Color3& p = spc[f];
      out[0] = clamp01(c.r);
      out[1] = clamp01(c.g);
      out[2] = clamp01(c.b);
      spec[0] = clamp01(p.r);
      spec[1] = clamp01(p.g);
      spec[2] = clamp01(p.b);
    } else if (s.separateSpecular) {
      // No room for a secondary colour: primary and secondary, each clamped, summed per vertex.
      const Color3& p = spc[f];
      out[0] = clamp01(clamp01(c.r) + clamp01(p.r));
      out[1] = clamp01(clamp01(c.g) + clamp01(p.g));
      out[2] = clamp01(clamp01(c.b) + clamp01(p.b));
    } else {
      out[0] = clamp01(c.r);
      out[1] = clamp01(c.g);
      out[2] = clamp01(c.b);
      if (spec) spec[0] = spec[1] = spec[2] = 0.0f;  // lit without SEPARATE_SPECULAR: (0, 0, 0)
    }
    // Alpha is the material's diffuse alpha (§2.14.1).
    out[3] = clamp01(tr[f].diff ? color.w : s.diffuse[f].w);
  }
}

}  // namespace

namespace {

// gallivm's polynomial evaluation (lp_build_polynomial): even and odd coefficients in two
// Horner chains on x², joined as odd·x + even; plain multiplies and adds.
float gallivmPolynomial(float x, const float* c, int n) {
  const float x2 = x * x;
  float even = 0.0f, odd = 0.0f;
  bool haveEven = false, haveOdd = false;
  for (int i = n; i--;) {
    if (i % 2 == 0) {
      even = haveEven ? c[i] + x2 * even : c[i];
      haveEven = true;
    } else {
      odd = haveOdd ? c[i] + x2 * odd : c[i];
      haveOdd = true;
    }
  }
  return haveOdd ? odd * x + even : even;
}

// log2 as gallivm approximates it (lp_build_log2_approx, LOG_POLY_DEGREE 4): exponent plus
// y·P(y²), y = (m − 1)/(m + 1) for the mantissa m in [1, 2). x > 0 here.
float gallivmLog2(float x) {
  uint32_t bits;
  std::memcpy(&bits, &x, 4);
  const float logexp = float(int32_t((bits & 0x7f800000u) >> 23) - 127);
  const uint32_t mbits = (bits & 0x007fffffu) | 0x3f800000u;
  float m;
  std::memcpy(&m, &mbits, 4);
  const float y = (m - 1.0f) / (m + 1.0f);
  static const float kLog2Poly[] = {2.88539009343309178325f, 0.961791550404184197881f, 0.577440339438736392009f,
                                    0.403343858251329912514f, 0.406718052498846252698f};
  return y * gallivmPolynomial(y * y, kLog2Poly, 5) + logexp;
}

// exp2 as gallivm approximates it (lp_build_exp2, EXP_POLY_DEGREE 5): x clamped to
// [−126.99999, 128], 2^floor(x) from the exponent bits times a minimax polynomial of the
// fraction.
float gallivmExp2(float x) {
  x = std::fmax(-126.99999f, std::fmin(128.0f, x));
  const float ip = std::floor(x);
  const uint32_t ebits = uint32_t(int32_t(ip) + 127) << 23;
  float e;
  std::memcpy(&e, &ebits, 4);
  static const float kExp2Poly[] = {0.999999925063526176901f, 0.693153073200168932794f, 0.240153617044375388211f,
                                    0.0558263180532956664775f, 0.00898934009049466391101f, 0.00187757667519147912699f};
  return e * gallivmPolynomial(x - ip, kExp2Poly, 6);
}

}  // namespace

float llvmpipePow(float x, float y) {
  if (!(x > 0.0f)) return 0.0f;  // lp_build_pow selects 0 for x == 0
  if (std::isinf(x)) return y > 0.0f ? x : y < 0.0f ? 0.0f : 1.0f;
  return gallivmExp2(gallivmLog2(x) * y);
}

LightingSetup buildLighting(const LightingState& st, bool llvmpipe) {
  LightingSetup s;
  s.llvmpipe = llvmpipe;
  s.twoSide = st.twoSide;
  s.localViewer = st.localViewer;
  s.separateSpecular = st.colorControl == GL_SEPARATE_SPECULAR_COLOR;
  s.modelAmbient = st.modelAmbient;
  if (st.colorMaterial)
    for (int f = 0; f < 2; ++f)
      if ((st.colorMaterialFaces() >> f) & 1u) s.tracked[f] = st.colorMaterialTerms();
  for (int f = 0; f < 2; ++f) {
    const MaterialState& m = st.material[f];
    s.emission[f] = m.emission;
    s.ambient[f] = m.ambient;
    s.diffuse[f] = m.diffuse;
    s.shininess[f] = m.shininess;
    s.sceneColor[f] = Vec4(st.modelAmbient.x * m.ambient.x + m.emission.x, st.modelAmbient.y * m.ambient.y + m.emission.y,
                           st.modelAmbient.z * m.ambient.z + m.emission.z, m.diffuse.w);
  }
  s.shininessZero = st.material[0].shininess == 0.0f && (!st.twoSide || st.material[1].shininess == 0.0f);
  bool anyPositional = false, anySpot = false;
  for (int i = 0; i < kMaxLights; ++i) {
    if (!st.lightEnabled[i]) continue;
    const LightSourceState& l = st.light[i];
    LitLight& L = s.light[s.numLights++];
    L.positional = l.position.w != 0.0f;
    if (L.positional) {
      const float inv = 1.0f / l.position.w;  // a homogeneous position, divided by w
      L.position = {l.position.x * inv, l.position.y * inv, l.position.z * inv};
    } else {
      L.direction = normalized({l.position.x, l.position.y, l.position.z});
      L.halfInf = normalized({L.direction.x, L.direction.y, L.direction.z + 1.0f});
    }
    L.spot = l.spotCutoff != 180.0f;
    L.spotDir = normalized({l.spotDirection.x, l.spotDirection.y, l.spotDirection.z});
    L.cosCutoff = float(std::cos(double(l.spotCutoff) * 3.14159265358979323846 / 180.0));
    if (L.cosCutoff < 0.0f) L.cosCutoff = 0.0f;
    L.spotExponent = l.spotExponent;
    for (int k = 0; k < 3; ++k) L.k[k] = l.attenuation[k];
    L.attenuated = L.positional && (l.attenuation[0] != 1.0f || l.attenuation[1] != 0.0f || l.attenuation[2] != 0.0f);
    L.ambient = l.ambient;
    L.diffuse = l.diffuse;
    L.specular = l.specular;
    for (int f = 0; f < 2; ++f) {
      L.ambProd[f] = mul4(l.ambient, st.material[f].ambient);
      L.diffProd[f] = mul4(l.diffuse, st.material[f].diffuse);
      L.specProd[f] = mul4(l.specular, st.material[f].specular);
    }
    anyPositional |= L.positional;
    anySpot |= L.spot;
  }
  s.fast = !anyPositional && !anySpot && s.shininessZero;
  s.needEye = !s.fast && (anyPositional || (s.localViewer && !s.shininessZero));
  return s;
}

void lightVertex(const LightingSetup& s, const Vec4& eye, const Vec3f& normal, const Vec4& color, float* front,
                 float* back, unsigned long long* lightTerms, float* frontSpec, float* backSpec) {
  if (s.llvmpipe) {
    if (s.fast) lightT<true, true>(s, eye, normal, color, front, back, frontSpec, backSpec, lightTerms);
    else lightT<true, false>(s, eye, normal, color, front, back, frontSpec, backSpec, lightTerms);
  } else {
    if (s.fast) lightT<false, true>(s, eye, normal, color, front, back, frontSpec, backSpec, lightTerms);
    else lightT<false, false>(s, eye, normal, color, front, back, frontSpec, backSpec, lightTerms);
  }
}

}  // namespace gl_compat
