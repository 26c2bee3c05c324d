// src/state/api_raster_pos.cpp — glRasterPos* and glWindowPos* (GL 1.5 §2.13). The reference
// computes the raster position on the CPU in single precision, not through its vertex pipeline
// (st_RasterPos with fixed-function state); the order of operations below is the one that gives
// its bits (probed: 12,857 random positions with texgen, texture matrices and user clip planes,
// 3,000 lit ones, 2,857 window positions, all equal — /work/briefs/pixels_findings.md §1).
//  - eye = MV·obj, clip = P·eye (each row summed left to right);
//  - invalid if z < −w, z > w, x > w, x < −w, y > w or y < −w (boundaries are inside), or if a
//    user clip plane gives a negative distance; an invalid position changes nothing else;
//  - window = ndc·(½·size) + (½·size + origin), ndc = clip·(1/w) (1 when w = 0); z =
//    ndc.z·(½(f−n)) + ½(n+f); the stored w is clip w; the distance is |eye| (or the fog
//    coordinate under FOG_COORD_SRC = FOG_COORD);
//  - colour: the current colours unclamped, or lit on the CPU with the reference's quirks
//    (lightRasterColor); texture coordinates: texgen (object and eye linear, the maps) then the
//    texture matrix.
#include <cmath>
#include <cstring>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "state/Context.h"
#include "state/SelectFeedback.h"
#include "state/RasterPos.h"

using namespace gl_compat;

namespace {

float clamp01(float x) { return x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x); }

void normalize3(float v[3]) {
  float len = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  if (len != 0.0f) {
    len = 1.0f / std::sqrt(len);
    v[0] *= len, v[1] *= len, v[2] *= len;
  }
}

// Front material, one-sided, as the reference lights a raster position: the "vertex" of
// positional lights and the local viewer is the OBJECT position (probed: the eye position fails
// 1,132 of 3,000 cases), the normal is never normalised, a positional light's position is
// multiplied by 1/w, att < 1e-3 skips a light, and the colours are clamped at the end.
void lightRasterColor(const LightingState& L, const float vtx[3], const float n[3], float col[4], float spc[4]) {
  const MaterialState& m = L.material[0];
  float dc[4], sc[4] = {0, 0, 0, 1};
  for (int i = 0; i < 3; ++i) dc[i] = m.emission[i] + L.modelAmbient[i] * m.ambient[i];
  dc[3] = clamp01(m.diffuse[3]);
  const bool separate = L.colorControl == GL_SEPARATE_SPECULAR_COLOR;
  for (int li = 0; li < kMaxLights; ++li) {
    if (!L.lightEnabled[li]) continue;
    const LightSourceState& lt = L.light[li];
    float MA[3], MD[3], MS[3], VP[3], att = 1.0f;
    for (int i = 0; i < 3; ++i) {
      MA[i] = lt.ambient[i] * m.ambient[i];
      MD[i] = lt.diffuse[i] * m.diffuse[i];
      MS[i] = lt.specular[i] * m.specular[i];
    }
    const bool positional = lt.position.w != 0.0f;
    if (!positional) {
      VP[0] = lt.position.x, VP[1] = lt.position.y, VP[2] = lt.position.z;
      normalize3(VP);
    } else {
      const float iw = 1.0f / lt.position.w;
      for (int i = 0; i < 3; ++i) VP[i] = lt.position[i] * iw - vtx[i];
      const float d = std::sqrt(VP[0] * VP[0] + VP[1] * VP[1] + VP[2] * VP[2]);
      if (d > 1.0e-6f) {
        const float inv = 1.0f / d;
        VP[0] *= inv, VP[1] *= inv, VP[2] *= inv;
      }
      att = 1.0f / (lt.attenuation[0] + d * (lt.attenuation[1] + d * lt.attenuation[2]));
      if (lt.spotCutoff != 180.0f) {  // not probed: the spec's cone and exponent
        const float cosine = -(VP[0] * lt.spotDirection.x + VP[1] * lt.spotDirection.y + VP[2] * lt.spotDirection.z);
        if (cosine < std::cos(lt.spotCutoff * 3.14159265358979f / 180.0f)) continue;
        att *= std::pow(cosine, lt.spotExponent);
      }
    }
    if (att < 1e-3f) continue;
    const float ndv = n[0] * VP[0] + n[1] * VP[1] + n[2] * VP[2];
    if (ndv < 0.0f) {
      for (int i = 0; i < 3; ++i) dc[i] += att * MA[i];
      continue;
    }
    float dcon[3], scon[3] = {0, 0, 0};
    for (int i = 0; i < 3; ++i) dcon[i] = MA[i] + ndv * MD[i];
    float h[3];
    if (L.localViewer) {
      float v[3] = {vtx[0], vtx[1], vtx[2]};
      normalize3(v);
      for (int i = 0; i < 3; ++i) h[i] = VP[i] - v[i];
    } else if (positional) {
      h[0] = VP[0], h[1] = VP[1], h[2] = VP[2] + 1.0f;
    } else {
      float vp[3] = {lt.position.x, lt.position.y, lt.position.z};
      normalize3(vp);
      h[0] = vp[0], h[1] = vp[1], h[2] = vp[2] + 1.0f;
    }
    normalize3(h);
    const float ndh = n[0] * h[0] + n[1] * h[1] + n[2] * h[2];
    if (ndh > 0.0f) {
      const float sp = std::pow(ndh, m.shininess);
      if (sp > 1.0e-10f)
        for (int i = 0; i < 3; ++i) (separate ? scon[i] : dcon[i]) += sp * MS[i];
    }
    for (int i = 0; i < 3; ++i) {
      dc[i] += att * dcon[i];
      sc[i] += att * scon[i];
    }
  }
  for (int i = 0; i < 4; ++i) {
    col[i] = clamp01(dc[i]);
    spc[i] = clamp01(sc[i]);
  }
}

float dot4(const Vec4& a, const Vec4& b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }

// The eye-space normal the raster position's lighting and texgen use: the current normal times
// the inverse transpose of the modelview's upper 3x3 — only when eye coordinates are needed
// (positional light, local viewer, eye-space texgen); else the object normal as it is.
void rasterEyeNormal(const Context& c, bool needEye, float out[3]) {
  const float* n = c.st.current.normal;
  if (!needEye) {
    out[0] = n[0], out[1] = n[1], out[2] = n[2];
    return;
  }
  const glm::mat3 it = glm::transpose(glm::inverse(glm::mat3(c.st.modelview.top())));
  for (int i = 0; i < 3; ++i) out[i] = it[0][i] * n[0] + it[1][i] * n[1] + it[2][i] * n[2];
}

}  // namespace

namespace gl_compat {

void setRasterPos(Context& c, const Vec4& obj) {
  const GLState& s = c.st;
  RasterPosState& r = c.rasterPos;
  const Vec4 eye = transform(s.modelview.top(), obj);
  const Vec4 clip = transform(s.projection.top(), eye);
  if (clip.z < -clip.w || clip.z > clip.w || clip.x > clip.w || clip.x < -clip.w || clip.y > clip.w ||
      clip.y < -clip.w) {
    r.valid = false;
    return;
  }
  // User clip planes (§2.12), in eye space: the same test as the reference's clip-space one up to
  // the rounding of the inverse projection (probed with an identity projection).
  for (int p = 0; p < kMaxClipPlanes; ++p)
    if (((s.clipPlaneEnabled >> p) & 1u) && dot4(eye, s.clipPlane[p]) < 0.0f) {
      r.valid = false;
      return;
    }
  const float d = clip.w == 0.0f ? 1.0f : 1.0f / clip.w;
  const float ndc[3] = {clip.x * d, clip.y * d, clip.z * d};
  const float hw = 0.5f * float(s.viewport[2]), hh = 0.5f * float(s.viewport[3]);
  const float n = float(s.depthRange[0]), f = float(s.depthRange[1]);
  r.position[0] = ndc[0] * hw + (hw + float(s.viewport[0]));
  r.position[1] = ndc[1] * hh + (hh + float(s.viewport[1]));
  r.position[2] = ndc[2] * (0.5f * (f - n)) + 0.5f * (n + f);
  r.position[3] = clip.w;
  r.valid = true;
  r.distance = s.fog.coordSrc == GL_FOG_COORD ? s.current.fogCoord
                                              : std::sqrt(eye.x * eye.x + eye.y * eye.y + eye.z * eye.z);
  bool needEye = false;
  for (int u = 0; u < kMaxTextureUnits; ++u)
    for (int k = 0; k < 4; ++k)
      if (((s.tex.units[u].texGen.enabled >> k) & 1u) && s.tex.units[u].texGen.coord[k].mode != GL_OBJECT_LINEAR)
        needEye = true;
  if (s.light.lighting) {
    needEye = needEye || s.light.localViewer;
    for (int l = 0; l < kMaxLights; ++l) needEye = needEye || (s.light.lightEnabled[l] && s.light.light[l].position.w != 0.0f);
  }
  float normal[3];
  rasterEyeNormal(c, needEye, normal);
  if (s.light.lighting) {
    const float vtx[3] = {obj.x, obj.y, obj.z};
    lightRasterColor(s.light, vtx, normal, r.color, r.secondaryColor);
  } else {
    for (int i = 0; i < 4; ++i) {
      r.color[i] = s.current.color[i];
      r.secondaryColor[i] = s.current.secondaryColor[i];
    }
  }
  for (int u = 0; u < kMaxTextureUnits; ++u) {
    Vec4 tc = s.current.texCoord[u];
    const TexGenUnitState& g = s.tex.units[u].texGen;
    for (int k = 0; k < 4; ++k) {
      if (!((g.enabled >> k) & 1u)) continue;
      const TexGenCoordState& gc = g.coord[k];
      if (gc.mode == GL_OBJECT_LINEAR) {
        tc[k] = dot4(obj, gc.objectPlane);
      } else if (gc.mode == GL_EYE_LINEAR) {
        tc[k] = dot4(eye, gc.eyePlane);
      } else {
        // The maps (not probed): from the unit eye direction and the eye normal.
        float u3[3] = {eye.x, eye.y, eye.z};
        normalize3(u3);
        const float nu = normal[0] * u3[0] + normal[1] * u3[1] + normal[2] * u3[2];
        float rfl[3];
        for (int i = 0; i < 3; ++i) rfl[i] = u3[i] - 2.0f * normal[i] * nu;
        if (gc.mode == GL_SPHERE_MAP && k < 2) {
          const float mm = rfl[0] * rfl[0] + rfl[1] * rfl[1] + (rfl[2] + 1.0f) * (rfl[2] + 1.0f);
          tc[k] = rfl[k] * (0.5f / std::sqrt(mm)) + 0.5f;
        } else if (gc.mode == GL_REFLECTION_MAP && k < 3) {
          tc[k] = rfl[k];
        } else if (gc.mode == GL_NORMAL_MAP && k < 3) {
          tc[k] = normal[k];
        }
      }
    }
    const Vec4 out = transform(s.texture[u].top(), tc);
    for (int i = 0; i < 4; ++i) r.texCoord[u][i] = out[i];
  }
  // A valid raster position is a hit in selection mode (§5.2; probed: its window z).
  if (c.renderMode == GL_SELECT) selectFeedbackOf(c).hit(r.position[2]);
}

void setWindowPos(Context& c, float x, float y, float z) {
  const GLState& s = c.st;
  RasterPosState& r = c.rasterPos;
  const float n = float(s.depthRange[0]), f = float(s.depthRange[1]);
  r.position[0] = x;
  r.position[1] = y;
  r.position[2] = clamp01(z) * (f - n) + n;
  r.position[3] = 1.0f;
  r.valid = true;
  r.distance = s.fog.coordSrc == GL_FOG_COORD ? s.current.fogCoord : 0.0f;
  for (int i = 0; i < 4; ++i) {
    r.color[i] = clamp01(s.current.color[i]);
    r.secondaryColor[i] = clamp01(s.current.secondaryColor[i]);
  }
  for (int u = 0; u < kMaxTextureUnits; ++u)
    for (int i = 0; i < 4; ++i) r.texCoord[u][i] = s.current.texCoord[u][i];
}

}  // namespace gl_compat

namespace {

void rasterPos(float x, float y, float z, float w) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  setRasterPos(*ctx, Vec4(x, y, z, w));
}
void windowPos(float x, float y, float z) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  setWindowPos(*ctx, x, y, z);
}

}  // namespace

extern "C" {

// Every form converts its arguments to float first (doubles are rounded), z = 0 and w = 1 by
// default (§2.13).
GLAPI void GLAPIENTRY glRasterPos4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w) { rasterPos(x, y, z, w); }
GLAPI void GLAPIENTRY glRasterPos2d(GLdouble x, GLdouble y) { rasterPos(float(x), float(y), 0, 1); }
GLAPI void GLAPIENTRY glRasterPos2f(GLfloat x, GLfloat y) { rasterPos(x, y, 0, 1); }
GLAPI void GLAPIENTRY glRasterPos2i(GLint x, GLint y) { rasterPos(float(x), float(y), 0, 1); }
GLAPI void GLAPIENTRY glRasterPos2s(GLshort x, GLshort y) { rasterPos(x, y, 0, 1); }
GLAPI void GLAPIENTRY glRasterPos3d(GLdouble x, GLdouble y, GLdouble z) { rasterPos(float(x), float(y), float(z), 1); }
GLAPI void GLAPIENTRY glRasterPos3f(GLfloat x, GLfloat y, GLfloat z) { rasterPos(x, y, z, 1); }
GLAPI void GLAPIENTRY glRasterPos3i(GLint x, GLint y, GLint z) { rasterPos(float(x), float(y), float(z), 1); }
GLAPI void GLAPIENTRY glRasterPos3s(GLshort x, GLshort y, GLshort z) { rasterPos(x, y, z, 1); }
GLAPI void GLAPIENTRY glRasterPos4d(GLdouble x, GLdouble y, GLdouble z, GLdouble w) {
  rasterPos(float(x), float(y), float(z), float(w));
}
GLAPI void GLAPIENTRY glRasterPos4i(GLint x, GLint y, GLint z, GLint w) { rasterPos(float(x), float(y), float(z), float(w)); }
GLAPI void GLAPIENTRY glRasterPos4s(GLshort x, GLshort y, GLshort z, GLshort w) { rasterPos(x, y, z, w); }
GLAPI void GLAPIENTRY glRasterPos2dv(const GLdouble* v) { rasterPos(float(v[0]), float(v[1]), 0, 1); }
GLAPI void GLAPIENTRY glRasterPos2fv(const GLfloat* v) { rasterPos(v[0], v[1], 0, 1); }
GLAPI void GLAPIENTRY glRasterPos2iv(const GLint* v) { rasterPos(float(v[0]), float(v[1]), 0, 1); }
GLAPI void GLAPIENTRY glRasterPos2sv(const GLshort* v) { rasterPos(v[0], v[1], 0, 1); }
GLAPI void GLAPIENTRY glRasterPos3dv(const GLdouble* v) { rasterPos(float(v[0]), float(v[1]), float(v[2]), 1); }
GLAPI void GLAPIENTRY glRasterPos3fv(const GLfloat* v) { rasterPos(v[0], v[1], v[2], 1); }
GLAPI void GLAPIENTRY glRasterPos3iv(const GLint* v) { rasterPos(float(v[0]), float(v[1]), float(v[2]), 1); }
GLAPI void GLAPIENTRY glRasterPos3sv(const GLshort* v) { rasterPos(v[0], v[1], v[2], 1); }
GLAPI void GLAPIENTRY glRasterPos4dv(const GLdouble* v) {
  rasterPos(float(v[0]), float(v[1]), float(v[2]), float(v[3]));
}
GLAPI void GLAPIENTRY glRasterPos4fv(const GLfloat* v) { rasterPos(v[0], v[1], v[2], v[3]); }
GLAPI void GLAPIENTRY glRasterPos4iv(const GLint* v) { rasterPos(float(v[0]), float(v[1]), float(v[2]), float(v[3])); }
GLAPI void GLAPIENTRY glRasterPos4sv(const GLshort* v) { rasterPos(v[0], v[1], v[2], v[3]); }

GLAPI void GLAPIENTRY glWindowPos2d(GLdouble x, GLdouble y) { windowPos(float(x), float(y), 0); }
GLAPI void GLAPIENTRY glWindowPos2f(GLfloat x, GLfloat y) { windowPos(x, y, 0); }
GLAPI void GLAPIENTRY glWindowPos2i(GLint x, GLint y) { windowPos(float(x), float(y), 0); }
GLAPI void GLAPIENTRY glWindowPos2s(GLshort x, GLshort y) { windowPos(x, y, 0); }
GLAPI void GLAPIENTRY glWindowPos3d(GLdouble x, GLdouble y, GLdouble z) { windowPos(float(x), float(y), float(z)); }
GLAPI void GLAPIENTRY glWindowPos3f(GLfloat x, GLfloat y, GLfloat z) { windowPos(x, y, z); }
GLAPI void GLAPIENTRY glWindowPos3i(GLint x, GLint y, GLint z) { windowPos(float(x), float(y), float(z)); }
GLAPI void GLAPIENTRY glWindowPos3s(GLshort x, GLshort y, GLshort z) { windowPos(x, y, z); }
GLAPI void GLAPIENTRY glWindowPos2dv(const GLdouble* v) { windowPos(float(v[0]), float(v[1]), 0); }
GLAPI void GLAPIENTRY glWindowPos2fv(const GLfloat* v) { windowPos(v[0], v[1], 0); }
GLAPI void GLAPIENTRY glWindowPos2iv(const GLint* v) { windowPos(float(v[0]), float(v[1]), 0); }
GLAPI void GLAPIENTRY glWindowPos2sv(const GLshort* v) { windowPos(v[0], v[1], 0); }
GLAPI void GLAPIENTRY glWindowPos3dv(const GLdouble* v) { windowPos(float(v[0]), float(v[1]), float(v[2])); }
GLAPI void GLAPIENTRY glWindowPos3fv(const GLfloat* v) { windowPos(v[0], v[1], v[2]); }
GLAPI void GLAPIENTRY glWindowPos3iv(const GLint* v) { windowPos(float(v[0]), float(v[1]), float(v[2])); }
GLAPI void GLAPIENTRY glWindowPos3sv(const GLshort* v) { windowPos(v[0], v[1], v[2]); }

}  // extern "C"
