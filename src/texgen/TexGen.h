// src/texgen/TexGen.h — per-vertex texture coordinate generation (GL 1.5 §2.10.4, SPEC_NOTES 1)
// and the eye-space normal it needs (§2.10.3: normal matrix, NORMALIZE, RESCALE_NORMAL).
// Validation (state/Context.cpp) turns each unit's TexGenUnitState into a TexGenUnit; the
// vertex stage (vertex/VertexStage.cpp) computes the eye position and eye normal only when a
// unit's modes need them and calls generateTexCoords before the texture matrix.
//
// Arithmetic follows the reference's vertex program (Mesa ffvertex_prog.c, run by llvmpipe):
// float throughout, DP3/DP4 as plain multiply-adds (probed: the eye position and the plane
// dot products feeding EYE_LINEAR are not fused on the reference, unlike the clip position),
// normalisation as v * rsq(|v·v|). A zero-length normal under NORMALIZE, or a vertex at the
// eye for SPHERE_MAP / REFLECTION_MAP, gives 0 · Inf = NaN exactly as on the reference, which
// samples such a coordinate as texel 0 (probed); the sampler reads NaN as 0
// (texture/SampleWrap.h), so nothing downstream misbehaves.
#pragma once
#include <cstdint>

#include "state/Math.h"
#include "state/TexGenState.h"

namespace gl_compat {

enum class TexGenMode : uint8_t { ObjectLinear, EyeLinear, SphereMap, ReflectionMap, NormalMap };

// One unit's validated texgen: which coordinates are generated and how.
struct TexGenUnit {
  uint8_t enabled = 0;  // bit c: coordinate c (s, t, r, q) is generated
  TexGenMode mode[4] = {};
  Vec4 plane[4] = {};  // the object plane (OBJECT_LINEAR) or eye plane (EYE_LINEAR)
  bool needsEye() const;     // EYE_LINEAR, SPHERE_MAP or REFLECTION_MAP on some coordinate
  bool needsNormal() const;  // SPHERE_MAP, REFLECTION_MAP or NORMAL_MAP on some coordinate
};

TexGenUnit buildTexGenUnit(const TexGenUnitState& s);

// Object normal → eye normal (§2.10.3): n_e = (M⁻¹)ᵀ n for the upper 3×3 of the modelview,
// then normalised (NORMALIZE), or else scaled by 1/|third row of M⁻¹| (RESCALE_NORMAL).
struct NormalTransform {
  float m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // row-major: n_e[i] = Σ_j m[i][j] n[j]
  bool normalize = false;
  bool rescale = false;  // only when normalize is off (the reference tests normalize first)
  float scale = 1.0f;
};
NormalTransform buildNormalTransform(const Mat4& modelview, bool normalize, bool rescale);

struct Vec3f {
  float x, y, z;
};
Vec3f eyeNormal(const NormalTransform& t, const Vec3f& n);

// The unit's (s, t, r, q) before the texture matrix: generated coordinates replace the
// current ones (current = the glTexCoord value recorded with the vertex); eye and normal
// are read only when the unit needs them.
Vec4 generateTexCoords(const TexGenUnit& g, const Vec4& current, const Vec4& obj, const Vec4& eye,
                       const Vec3f& normal);

// The reflection vector r = u − 2n(n·u), u the unit vector from the eye to the vertex.
Vec3f reflectionVector(const Vec4& eye, const Vec3f& normal);
// SPHERE_MAP's (s, t) from r: r / m + ½ with m = 2·sqrt(rx² + ry² + (rz+1)²).
void sphereMapST(const Vec3f& r, float* s, float* t);

}  // namespace gl_compat
