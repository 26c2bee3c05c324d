// src/state/api_lighting.cpp — the lighting entry points (GL 1.5 §2.14.1–2.14.3, Tables
// 6.10–6.12): glLight{f,i}[v], glLightModel{f,i}[v], glMaterial{f,i}[v], glColorMaterial,
// glGetLight{f,i}v and glGetMaterial{f,i}v. State in state/LightingState.h; the per-vertex
// equations in lighting/Lighting.h.
//
// As the reference does (Debian 12 Mesa 22.3.6 OSMesa, probed):
// - every form funnels into one float-vector setter; a scalar form sets (param, 0, 0, 0), so
//   glLightf(GL_LIGHT0, GL_AMBIENT, 1) is accepted and sets the ambient colour (1, 0, 0, 0);
// - integer colours convert as (2c + 1) / (2^32 - 1) (§2.14.1 Table 2.7: 2^30 reads 0.5,
//   0 reads 2.3e-10); integer positions, directions and scalars convert plainly;
// - errors, changing nothing: an unknown light, face, pname or colour-material mode is
//   INVALID_ENUM; a spot exponent outside [0, 128], a cutoff outside [0, 90] other than 180,
//   a negative attenuation or a shininess outside [0, 128] is INVALID_VALUE;
// - glLight*, glLightModel*, glColorMaterial and the queries are INVALID_OPERATION between
//   glBegin and glEnd; glMaterial is allowed there (it is a vertex attribute) and applies
//   from the next vertex on;
// - glMaterial of a term COLOR_MATERIAL tracks, while it is on, is ignored;
// - integer queries of colours are (GLint)(2147483647 * c), truncated, unclamped (2.0 reads
//   INT_MIN, as the reference's conversion overflows); other values truncate (positions,
//   directions, exponent, cutoff, attenuation), except shininess and colour indexes, which
//   round (10.6 reads 11, 2.5 reads 3).
#include <cmath>
#include <type_traits>

#include "state/Context.h"

using namespace gl_compat;

namespace {

bool isColorPname(GLenum p) {
  return p == GL_AMBIENT || p == GL_DIFFUSE || p == GL_SPECULAR || p == GL_EMISSION ||
         p == GL_AMBIENT_AND_DIFFUSE || p == GL_LIGHT_MODEL_AMBIENT;
}

// Integer colour component → float (GL 1.5 Table 2.7).
float intColor(GLint c) { return float((2.0 * double(c) + 1.0) / 4294967295.0); }

// How many values a light pname reads; 0 if it is not a light pname.
int lightValueCount(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: return 4;
    case GL_SPOT_DIRECTION: return 3;
    case GL_SPOT_EXPONENT: case GL_SPOT_CUTOFF: case GL_CONSTANT_ATTENUATION:
    case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION: return 1;
    default: return 0;
  }
}

int materialValueCount(GLenum pname) {
  switch (pname) {
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_EMISSION: case GL_AMBIENT_AND_DIFFUSE: return 4;
    case GL_COLOR_INDEXES: return 3;
    case GL_SHININESS: return 1;
    default: return 0;
  }
}

int lightModelValueCount(GLenum pname) {
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: return 4;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: case GL_LIGHT_MODEL_TWO_SIDE: case GL_LIGHT_MODEL_COLOR_CONTROL: return 1;
    default: return 0;
  }
}

void setLight(GLenum light, GLenum pname, const float* p) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights) return ctx->recordError(GL_INVALID_ENUM);
  LightSourceState& l = ctx->st.light.light[light - GL_LIGHT0];
  switch (pname) {
    case GL_AMBIENT: l.ambient = Vec4(p[0], p[1], p[2], p[3]); break;
    case GL_DIFFUSE: l.diffuse = Vec4(p[0], p[1], p[2], p[3]); break;
    case GL_SPECULAR: l.specular = Vec4(p[0], p[1], p[2], p[3]); break;
    case GL_POSITION:
      // Into eye space now, by the modelview current (§2.14.1), in float in the order the
      // reference multiplies (state/Math.h transform): it reads back the product (probed).
      l.position = transform(ctx->st.modelview.top(), Vec4(p[0], p[1], p[2], p[3]));
      break;
    case GL_SPOT_DIRECTION: {
      // By the upper 3x3 of the modelview (§2.14.1; probed: the matrix itself, not its
      // inverse transpose).
      const Vec4 d = transform(ctx->st.modelview.top(), Vec4(p[0], p[1], p[2], 0.0f));
      l.spotDirection = Vec4(d.x, d.y, d.z, 0.0f);
      break;
    }
    case GL_SPOT_EXPONENT:
      if (!(p[0] >= 0.0f && p[0] <= 128.0f)) return ctx->recordError(GL_INVALID_VALUE);
      l.spotExponent = p[0];
      break;
    case GL_SPOT_CUTOFF:
      if (!((p[0] >= 0.0f && p[0] <= 90.0f) || p[0] == 180.0f)) return ctx->recordError(GL_INVALID_VALUE);
      l.spotCutoff = p[0];
      break;
    case GL_CONSTANT_ATTENUATION: case GL_LINEAR_ATTENUATION: case GL_QUADRATIC_ATTENUATION:
      if (!(p[0] >= 0.0f)) return ctx->recordError(GL_INVALID_VALUE);
      l.attenuation[pname - GL_CONSTANT_ATTENUATION] = p[0];
      break;
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
  ctx->markDirty(kDirtyLighting);
}

void setLightModel(GLenum pname, const float* p) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  LightingState& s = ctx->st.light;
  switch (pname) {
    case GL_LIGHT_MODEL_AMBIENT: s.modelAmbient = Vec4(p[0], p[1], p[2], p[3]); break;
    case GL_LIGHT_MODEL_LOCAL_VIEWER: s.localViewer = p[0] != 0.0f; break;
    case GL_LIGHT_MODEL_TWO_SIDE: s.twoSide = p[0] != 0.0f; break;
    case GL_LIGHT_MODEL_COLOR_CONTROL:
      if (p[0] == float(GL_SINGLE_COLOR)) s.colorControl = GL_SINGLE_COLOR;
      else if (p[0] == float(GL_SEPARATE_SPECULAR_COLOR)) s.colorControl = GL_SEPARATE_SPECULAR_COLOR;
      else return ctx->recordError(GL_INVALID_ENUM);
      break;
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
  ctx->markDirty(kDirtyLighting);
}

// glMaterial between glBegin and glEnd applies from the next vertex on (probed): the batch
// keeps snapshots of the materials and each vertex's snapshot (VertexBatch::materials).
void snapshotMaterials(Context& c, bool before) {
  VertexBatch& b = c.batch;
  const MaterialState* m = c.st.light.material;
  if (before) {
    if (!b.materials.empty()) return;
    b.materials.assign(m, m + 2);  // what the vertices so far were given
    b.materialOf.assign(b.pos.size(), 0);
    return;
  }
  // No vertex since the last snapshot (or no room for another index): replace it.
  const size_t last = b.materials.size() / 2 - 1;
  const bool used = !b.materialOf.empty() && b.materialOf.back() == last;
  if (!used || b.materials.size() / 2 >= 65535) {
    b.materials[2 * last] = m[0];
    b.materials[2 * last + 1] = m[1];
  } else {
    b.materials.insert(b.materials.end(), m, m + 2);
  }
}

void setMaterial(GLenum face, GLenum pname, const float* p) {
  GLC_CONTEXT_OR_RETURN();
  // Allowed between glBegin and glEnd (a vertex attribute).
  const bool inside = ctx->insideBeginEnd();
  if (!inside) ctx->flushVertices();
  LightingState& s = ctx->st.light;
  uint32_t faces = face == GL_FRONT ? 1u : face == GL_BACK ? 2u : face == GL_FRONT_AND_BACK ? 3u : 0u;
  if (!faces) return ctx->recordError(GL_INVALID_ENUM);
  uint32_t terms;
  switch (pname) {
    case GL_EMISSION: terms = kMatEmission; break;
    case GL_AMBIENT: terms = kMatAmbient; break;
    case GL_DIFFUSE: terms = kMatDiffuse; break;
    case GL_SPECULAR: terms = kMatSpecular; break;
    case GL_AMBIENT_AND_DIFFUSE: terms = kMatAmbient | kMatDiffuse; break;
    case GL_SHININESS:
      if (!(p[0] >= 0.0f && p[0] <= 128.0f)) return ctx->recordError(GL_INVALID_VALUE);
      terms = 0;
      break;
    case GL_COLOR_INDEXES: terms = 0; break;
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
  if (inside) snapshotMaterials(*ctx, true);
  const Vec4 v(p[0], p[1], p[2], p[3]);
  for (int f = 0; f < 2; ++f) {
    if (!((faces >> f) & 1u)) continue;
    MaterialState& m = s.material[f];
    // Tracked terms follow the colour while COLOR_MATERIAL is on (probed: ignored).
    const uint32_t t = s.colorMaterial && ((s.colorMaterialFaces() >> f) & 1u) ? terms & ~s.colorMaterialTerms() : terms;
    if (t & kMatEmission) m.emission = v;
    if (t & kMatAmbient) m.ambient = v;
    if (t & kMatDiffuse) m.diffuse = v;
    if (t & kMatSpecular) m.specular = v;
    if (pname == GL_SHININESS) m.shininess = p[0];
    if (pname == GL_COLOR_INDEXES)
      for (int k = 0; k < 3; ++k) m.colorIndexes[k] = p[k];
  }
  if (inside) snapshotMaterials(*ctx, false);
  ctx->markDirty(kDirtyLighting);
}

template <typename T>
void toFloats(GLenum pname, const T* params, int n, float* out) {
  for (int k = 0; k < n; ++k) {
    if constexpr (std::is_same_v<T, GLint>) out[k] = isColorPname(pname) ? intColor(params[k]) : float(params[k]);
    else out[k] = float(params[k]);
  }
}

// Vector forms read as many values as the pname takes (unknown pnames read none and get
// the setter's INVALID_ENUM); a null pointer is ignored.
template <typename T>
void lightv(GLenum light, GLenum pname, const T* params) {
  if (!params) return;
  float p[4] = {0, 0, 0, 0};
  toFloats(pname, params, lightValueCount(pname), p);
  setLight(light, pname, p);
}
template <typename T>
void lightModelv(GLenum pname, const T* params) {
  if (!params) return;
  float p[4] = {0, 0, 0, 0};
  toFloats(pname, params, lightModelValueCount(pname), p);
  setLightModel(pname, p);
}
template <typename T>
void materialv(GLenum face, GLenum pname, const T* params) {
  if (!params) return;
  float p[4] = {0, 0, 0, 0};
  toFloats(pname, params, materialValueCount(pname), p);
  setMaterial(face, pname, p);
}

// The value of (light, pname) as up to four floats; false (and the error) if not allowed.
bool getLight(GLenum light, GLenum pname, float* out, int* n) {
  GLC_CONTEXT_OR_RETURN(false);
  GLC_OUTSIDE_BEGIN_END(false);
  if (light < GL_LIGHT0 || light >= GL_LIGHT0 + kMaxLights || !lightValueCount(pname)) {
    ctx->recordError(GL_INVALID_ENUM);
    return false;
  }
  const LightSourceState& l = ctx->st.light.light[light - GL_LIGHT0];
  *n = lightValueCount(pname);
  const Vec4* v = nullptr;
  switch (pname) {
    case GL_AMBIENT: v = &l.ambient; break;
    case GL_DIFFUSE: v = &l.diffuse; break;
    case GL_SPECULAR: v = &l.specular; break;
    case GL_POSITION: v = &l.position; break;
    case GL_SPOT_DIRECTION: v = &l.spotDirection; break;
    case GL_SPOT_EXPONENT: out[0] = l.spotExponent; return true;
    case GL_SPOT_CUTOFF: out[0] = l.spotCutoff; return true;
    default: out[0] = l.attenuation[pname - GL_CONSTANT_ATTENUATION]; return true;
  }
  for (int k = 0; k < *n; ++k) out[k] = (*v)[k];
  return true;
}

bool getMaterial(GLenum face, GLenum pname, float* out, int* n) {
  GLC_CONTEXT_OR_RETURN(false);
  GLC_OUTSIDE_BEGIN_END(false);
  // One face only (FRONT_AND_BACK is INVALID_ENUM, probed); AMBIENT_AND_DIFFUSE is no query.
  const int f = face == GL_FRONT ? 0 : face == GL_BACK ? 1 : -1;
  if (f < 0 || !materialValueCount(pname) || pname == GL_AMBIENT_AND_DIFFUSE) {
    ctx->recordError(GL_INVALID_ENUM);
    return false;
  }
  const MaterialState& m = ctx->st.light.material[f];
  *n = materialValueCount(pname);
  const Vec4* v = nullptr;
  switch (pname) {
    case GL_AMBIENT: v = &m.ambient; break;
    case GL_DIFFUSE: v = &m.diffuse; break;
    case GL_SPECULAR: v = &m.specular; break;
    case GL_EMISSION: v = &m.emission; break;
    case GL_SHININESS: out[0] = m.shininess; return true;
    default:
      for (int k = 0; k < 3; ++k) out[k] = m.colorIndexes[k];
      return true;
  }
  for (int k = 0; k < 4; ++k) out[k] = (*v)[k];
  return true;
}

// (GLint)(2147483647 * c) truncated, as the reference converts colours; out of range reads
// INT_MIN (its conversion's overflow value on x86, probed with 2.0).
GLint colorToInt(float c) {
  const double v = 2147483647.0 * double(c);
  if (!(v > -2147483649.0 && v < 2147483648.0)) return GLint(-2147483647 - 1);
  return GLint(v);
}
// Truncation toward zero, saturating (and NaN reads 0).
GLint truncToInt(float v) {
  if (std::isnan(v)) return 0;
  if (v >= 2147483647.0f) return 2147483647;
  if (v <= -2147483648.0f) return GLint(-2147483647 - 1);
  return GLint(v);
}
GLint roundToInt(float v) { return truncToInt(std::round(v)); }

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glLightf(GLenum light, GLenum pname, GLfloat param) {
  const float p[4] = {param, 0, 0, 0};
  setLight(light, pname, p);
}
GLAPI void GLAPIENTRY glLighti(GLenum light, GLenum pname, GLint param) {
  const float p[4] = {float(param), 0, 0, 0};
  setLight(light, pname, p);
}
GLAPI void GLAPIENTRY glLightfv(GLenum light, GLenum pname, const GLfloat* params) { lightv(light, pname, params); }
GLAPI void GLAPIENTRY glLightiv(GLenum light, GLenum pname, const GLint* params) { lightv(light, pname, params); }

GLAPI void GLAPIENTRY glLightModelf(GLenum pname, GLfloat param) {
  const float p[4] = {param, 0, 0, 0};
  setLightModel(pname, p);
}
GLAPI void GLAPIENTRY glLightModeli(GLenum pname, GLint param) {
  const float p[4] = {float(param), 0, 0, 0};
  setLightModel(pname, p);
}
GLAPI void GLAPIENTRY glLightModelfv(GLenum pname, const GLfloat* params) { lightModelv(pname, params); }
GLAPI void GLAPIENTRY glLightModeliv(GLenum pname, const GLint* params) { lightModelv(pname, params); }

GLAPI void GLAPIENTRY glMaterialf(GLenum face, GLenum pname, GLfloat param) {
  const float p[4] = {param, 0, 0, 0};
  setMaterial(face, pname, p);
}
GLAPI void GLAPIENTRY glMateriali(GLenum face, GLenum pname, GLint param) {
  const float p[4] = {float(param), 0, 0, 0};
  setMaterial(face, pname, p);
}
GLAPI void GLAPIENTRY glMaterialfv(GLenum face, GLenum pname, const GLfloat* params) { materialv(face, pname, params); }
GLAPI void GLAPIENTRY glMaterialiv(GLenum face, GLenum pname, const GLint* params) { materialv(face, pname, params); }

GLAPI void GLAPIENTRY glColorMaterial(GLenum face, GLenum mode) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (face != GL_FRONT && face != GL_BACK && face != GL_FRONT_AND_BACK) return ctx->recordError(GL_INVALID_ENUM);
  if (mode != GL_EMISSION && mode != GL_AMBIENT && mode != GL_DIFFUSE && mode != GL_SPECULAR &&
      mode != GL_AMBIENT_AND_DIFFUSE)
    return ctx->recordError(GL_INVALID_ENUM);
  LightingState& s = ctx->st.light;
  s.colorMaterialFace = face;
  s.colorMaterialMode = mode;
  // The newly tracked terms take the current colour at once (probed); the ones no longer
  // tracked keep the last colour they tracked.
  if (s.colorMaterial) s.trackColor(ctx->st.current.color);
  ctx->markDirty(kDirtyLighting);
}

GLAPI void GLAPIENTRY glGetLightfv(GLenum light, GLenum pname, GLfloat* params) {
  float v[4];
  int n = 0;
  if (!getLight(light, pname, v, &n) || !params) return;
  for (int k = 0; k < n; ++k) params[k] = v[k];
}
GLAPI void GLAPIENTRY glGetLightiv(GLenum light, GLenum pname, GLint* params) {
  float v[4];
  int n = 0;
  if (!getLight(light, pname, v, &n) || !params) return;
  for (int k = 0; k < n; ++k) params[k] = isColorPname(pname) ? colorToInt(v[k]) : truncToInt(v[k]);
}
GLAPI void GLAPIENTRY glGetMaterialfv(GLenum face, GLenum pname, GLfloat* params) {
  float v[4];
  int n = 0;
  if (!getMaterial(face, pname, v, &n) || !params) return;
  for (int k = 0; k < n; ++k) params[k] = v[k];
}
GLAPI void GLAPIENTRY glGetMaterialiv(GLenum face, GLenum pname, GLint* params) {
  float v[4];
  int n = 0;
  if (!getMaterial(face, pname, v, &n) || !params) return;
  for (int k = 0; k < n; ++k) params[k] = isColorPname(pname) ? colorToInt(v[k]) : roundToInt(v[k]);
}

}  // extern "C"
