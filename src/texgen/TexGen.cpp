// src/texgen/TexGen.cpp — texture coordinate generation formulas (GL 1.5 §2.10.4, SPEC_NOTES 1)
// and the normal transform (§2.10.3). See TexGen.h for the arithmetic the reference uses.
#include "texgen/TexGen.h"

#include <cmath>

#include <glm/glm.hpp>

namespace gl_compat {
namespace {

TexGenMode modeOf(GLenum m) {
  switch (m) {
    case GL_OBJECT_LINEAR: return TexGenMode::ObjectLinear;
    case GL_SPHERE_MAP: return TexGenMode::SphereMap;
    case GL_REFLECTION_MAP: return TexGenMode::ReflectionMap;
    case GL_NORMAL_MAP: return TexGenMode::NormalMap;
    default: return TexGenMode::EyeLinear;
  }
}

// The reference's RSQ takes |x| (ARB program semantics); 1/sqrt(0) = Inf.
inline float rsq(float x) { return 1.0f / std::sqrt(std::fabs(x)); }

inline float dot4(const Vec4& p, const Vec4& v) { return p.x * v.x + p.y * v.y + p.z * v.z + p.w * v.w; }

}  // namespace

bool TexGenUnit::needsEye() const {
  for (int c = 0; c < 4; ++c)
    if (((enabled >> c) & 1u) && (mode[c] == TexGenMode::EyeLinear || mode[c] == TexGenMode::SphereMap ||
                                  mode[c] == TexGenMode::ReflectionMap))
      return true;
  return false;
}

bool TexGenUnit::needsNormal() const {
  for (int c = 0; c < 4; ++c)
    if (((enabled >> c) & 1u) && (mode[c] == TexGenMode::SphereMap || mode[c] == TexGenMode::ReflectionMap ||
                                  mode[c] == TexGenMode::NormalMap))
      return true;
  return false;
}

TexGenUnit buildTexGenUnit(const TexGenUnitState& s) {
  TexGenUnit g;
  g.enabled = s.enabled & 0xFu;
  for (int c = 0; c < 4; ++c) {
    g.mode[c] = modeOf(s.coord[c].mode);
    g.plane[c] = g.mode[c] == TexGenMode::ObjectLinear ? s.coord[c].objectPlane : s.coord[c].eyePlane;
  }
  return g;
}

NormalTransform buildNormalTransform(const Mat4& modelview, bool normalize, bool rescale) {
  NormalTransform t;
  // The inverse in double, rounded once (the reference inverts in float; the two agree to an
  // ulp on the matrices glRotate/glScale/glTranslate build).
  const glm::dmat3 inv = glm::inverse(glm::dmat3(glm::dmat4(modelview)));
  // (M⁻¹)ᵀ: row i, column j is M⁻¹'s row j, column i = inv[i][j] (glm is column-major).
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.m[i][j] = std::isfinite(inv[i][j]) ? float(inv[i][j]) : 0.0f;
  t.normalize = normalize;
  t.rescale = !normalize && rescale;
  if (t.rescale) {
    // §2.10.3: f = 1/sqrt(m31² + m32² + m33²) over M⁻¹'s third row; the reference keeps 1 for
    // a length-preserving modelview and for a degenerate one (f < 1e-12).
    const double f = inv[0][2] * inv[0][2] + inv[1][2] * inv[1][2] + inv[2][2] * inv[2][2];
    t.scale = (!std::isfinite(f) || f < 1e-12 || std::fabs(f - 1.0) < 1e-6) ? 1.0f : float(1.0 / std::sqrt(f));
  }
  return t;
}

Vec3f eyeNormal(const NormalTransform& t, const Vec3f& n) {
  Vec3f e{t.m[0][0] * n.x + t.m[0][1] * n.y + t.m[0][2] * n.z, t.m[1][0] * n.x + t.m[1][1] * n.y + t.m[1][2] * n.z,
          t.m[2][0] * n.x + t.m[2][1] * n.y + t.m[2][2] * n.z};
  if (t.normalize) {
    const float k = rsq(e.x * e.x + e.y * e.y + e.z * e.z);  // zero length: NaN, as the reference
    e = {e.x * k, e.y * k, e.z * k};
  } else if (t.rescale) {
    e = {e.x * t.scale, e.y * t.scale, e.z * t.scale};
  }
  return e;
}

Vec3f reflectionVector(const Vec4& eye, const Vec3f& n) {
  // u = eye.xyz normalised; w is ignored (SPEC_NOTES 1).
  const float k = rsq(eye.x * eye.x + eye.y * eye.y + eye.z * eye.z);
  const Vec3f u{eye.x * k, eye.y * k, eye.z * k};
  float nu = n.x * u.x + n.y * u.y + n.z * u.z;
  nu = nu + nu;
  return {u.x - nu * n.x, u.y - nu * n.y, u.z - nu * n.z};
}

void sphereMapST(const Vec3f& r, float* s, float* t) {
  const float z1 = r.z + 1.0f;
  const float invM = rsq(r.x * r.x + r.y * r.y + z1 * z1) * 0.5f;  // 1/m = ½·rsq(...)
  *s = r.x * invM + 0.5f;
  *t = r.y * invM + 0.5f;
}

Vec4 generateTexCoords(const TexGenUnit& g, const Vec4& current, const Vec4& obj, const Vec4& eye,
                       const Vec3f& normal) {
  // The common environment-map setup, SPHERE_MAP on s and t alone: the same two formulas as the
  // loop below, without the per-coordinate dispatch (bench sphere_map: 155 -> fewer instructions
  // per vertex; same bits, the arithmetic is the same calls in the same order).
  if (g.enabled == 3u && g.mode[0] == TexGenMode::SphereMap && g.mode[1] == TexGenMode::SphereMap) {
    float s, t;
    sphereMapST(reflectionVector(eye, normal), &s, &t);
    return Vec4(s, t, current.z, current.w);
  }
  float out[4] = {current.x, current.y, current.z, current.w};
  bool haveR = false;
  Vec3f r{0, 0, 0};
  float sphere[2] = {0, 0};
  bool haveSphere = false;
  for (int c = 0; c < 4; ++c) {
    if (!((g.enabled >> c) & 1u)) continue;  // disabled: the current coordinate stays
    switch (g.mode[c]) {
      case TexGenMode::ObjectLinear: out[c] = dot4(g.plane[c], obj); break;
      case TexGenMode::EyeLinear: out[c] = dot4(g.plane[c], eye); break;
      case TexGenMode::SphereMap:  // s and t only (the API rejects it on r and q)
        if (!haveR) r = reflectionVector(eye, normal), haveR = true;
        if (!haveSphere) sphereMapST(r, &sphere[0], &sphere[1]), haveSphere = true;
        out[c] = c < 2 ? sphere[c] : out[c];
        break;
      case TexGenMode::ReflectionMap:  // s, t and r
        if (!haveR) r = reflectionVector(eye, normal), haveR = true;
        out[c] = c == 0 ? r.x : c == 1 ? r.y : c == 2 ? r.z : out[c];
        break;
      case TexGenMode::NormalMap:
        out[c] = c == 0 ? normal.x : c == 1 ? normal.y : c == 2 ? normal.z : out[c];
        break;
    }
  }
  return Vec4(out[0], out[1], out[2], out[3]);
}

}  // namespace gl_compat
