// src/lighting/Lighting.h — per-vertex lighting (GL 1.5 §2.14.1, equations 2.4–2.6; SPEC_NOTES
// 2 for where the separate specular colour is summed, 5.5 for flat shading): validation (state/Context.cpp) turns the LightingState into a LightingSetup, the
// vertex stage (vertex/VertexStage.cpp) calls lightVertex for each vertex with its eye
// position, eye normal and colour, and the lit colours replace the vertex colour before
// clipping, clamped to [0, 1].
//
// Two formulations, one per profile:
// - exact: the spec's equation in float. att_i = 1 / (k0 + k1·d + k2·d²) for a positional
//   light, 1 for a directional one; spot_i = (-VP·ŝ)^e when -VP·ŝ >= cos(cutoff), else 0, 1
//   for cutoff 180; f_i = 1 when n·VP != 0 (the spec's rule); specular (n·ĥ ⊙ 0)^s, 0^0 = 1.
// - llvmpipe: the reference's fixed-function vertex program (Mesa main/ffvertex_prog.c,
//   translated to NIR and compiled by gallivm), operation by operation: VP = (P - V)·rsq(|P-V|²);
//   the distance attenuation as RCP(DP3(k, (d⁻¹·d, d, d²))) from the RSQ result; the spot
//   term SLT(cos cutoff, s)·POW(|s|, e) (strictly inside the cone); the half vector
//   normalize(VP - normalize(V)) for a local viewer, normalize(VP + (0,0,1)) for a
//   positional light and an infinite viewer, and the precomputed normalize(normalize(P) +
//   (0,0,1)) for a directional one; LIT's specular (n·VP > 0 ? max(n·ĥ, 0)^s : 0) with
//   pow = exp2(log2(x)·y); the sums as fused multiply-adds (MAD), the dot products unfused;
//   the light × material products, the scene colour and the normalised directions computed
//   once per draw in float, as Mesa's state code does. The spec's f_i differs from LIT only
//   where n·VP < 0 and n·ĥ > 0 (a highlight beyond the terminator: the spec lights it).
//   POW is gallivm's lp_build_pow: its polynomial log2 (degree 4 in y²) and exp2 (degree 5),
//   Mesa's coefficients. Which revision of them Mesa 22.3.6 carries (exp2's constant term
//   0.999999925 or 1.0, plain or fused polynomial steps) no probe could tell: every variant,
//   and libm's exp2/log2, give the same pixels on every lighting case (flat-shaded meshes
//   compare each vertex's lit colour unblended: identical).
//
// Skip what a scene does not need (issue 6): LightingSetup::fast is set when every enabled
// light is directional without a spot cone and the shininess of every lit face is 0 (the
// reference's "no attenuation, no specular" LIT-less code): no eye position, no half
// vector, no pow. Counters: GLCompatStats::litVertices, litFastVertices, lightTerms.
#pragma once
#include <cstdint>

#include "state/LightingState.h"
#include "state/Math.h"
#include "texgen/TexGen.h"

namespace gl_compat {

struct LitLight {
  bool positional = false;  // w != 0
  bool spot = false;        // cutoff != 180
  bool attenuated = false;  // positional and (k0, k1, k2) != (1, 0, 0)
  Vec3f position{0, 0, 0};  // eye space, divided by w (positional)
  Vec3f direction{0, 0, 1}; // normalised position (directional)
  Vec3f halfInf{0, 0, 1};   // normalize(direction + (0, 0, 1)) (directional, infinite viewer)
  Vec3f spotDir{0, 0, -1};  // normalised spot direction
  float cosCutoff = -1.0f, spotExponent = 0.0f;
  float k[3] = {1, 0, 0};
  Vec4 ambient{0}, diffuse{0}, specular{0};  // the light's colours (tracked material terms)
  Vec4 ambProd[2], diffProd[2], specProd[2];  // light × material per face (untracked terms)
};

struct LightingSetup {
  int numLights = 0;
  LitLight light[kMaxLights];
  bool twoSide = false, localViewer = false, separateSpecular = false;
  bool shininessZero = true;  // front (and back when two-sided) shininess is 0
  bool fast = false;          // see the file comment
  bool needEye = false;       // some light is positional, or the viewer is local
  bool llvmpipe = false;
  uint32_t tracked[2] = {0, 0};  // per face: the MaterialBits COLOR_MATERIAL takes from the colour
  Vec4 modelAmbient{0};
  Vec4 emission[2], ambient[2], diffuse[2];  // the material, for the scene colour when tracked
  Vec4 sceneColor[2];                        // e + a_cs·a_cm, alpha = d_cm alpha (untracked)
  float shininess[2] = {0, 0};
};

LightingSetup buildLighting(const LightingState& s, bool llvmpipe);

// Lights one vertex: front (and, when two-sided, back) colour, each clamped to [0, 1]. eye is
// read only when setup.needEye. color is the vertex's current colour (COLOR_MATERIAL).
// lightTerms counts light × face evaluations. frontSpec/backSpec (3 floats each, may be null):
// the secondary colour of the colour sum (GL 1.5 §3.9) — the specular part, clamped, with
// SEPARATE_SPECULAR_COLOR, else (0, 0, 0). Null with SEPARATE_SPECULAR_COLOR: the two are summed
// into the primary colour per vertex.
void lightVertex(const LightingSetup& setup, const Vec4& eye, const Vec3f& normal, const Vec4& color,
                 float* front, float* back, unsigned long long* lightTerms, float* frontSpec = nullptr,
                 float* backSpec = nullptr);

// The reference's pow (gallivm lp_build_pow): exp2(log2(x) · y) with gallivm's polynomial
// approximations; 0 for x <= 0.
float llvmpipePow(float x, float y);

}  // namespace gl_compat
