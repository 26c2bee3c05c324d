// src/state/api_pixel_map.cpp — glPixelMap{f,ui,us}v and glGetPixelMap{f,ui,us}v (GL 1.5 §3.6.3,
// §6.1.3) and the glGet of the pixel-mode state (PixelMapState.h), with the reference's limits
// and conversions (/work/briefs/pixels_findings.md §5, probed on Mesa 22.3.6):
//  - MAX_PIXEL_MAP_TABLE 256; every map starts as one entry 0.0;
//  - size < 1 or > 256: INVALID_VALUE; a power of two is required for S_TO_S and I_TO_R/G/B/A
//    (the reference checks S_TO_S .. I_TO_A; R_TO_R of size 3 is accepted); a bad map INVALID_ENUM;
//  - colour maps are clamped to [0, 1] when set; index maps (I_TO_I, S_TO_S) keep the value;
//  - ui input u/(2^32 − 1) in float, us input u/65535; for index maps the integer itself;
//  - glGetPixelMapuiv of a colour map (GLuint)(v·(2^32 − 1)) truncated, usv round(v·65535); index
//    maps read back their integer value (the reference returns float bits for S_TO_S and
//    overflows for I_TO_I there, findings §5: a bug this follows the spec for).
#include <GL/glext.h>

#include <algorithm>
#include <cmath>

#include "state/Context.h"
#include "state/PixelMapState.h"

using namespace gl_compat;

namespace {

bool isIndexMap(int m) { return m == kMapItoI || m == kMapStoS; }

// Validates and returns the map to set, or null with the error recorded.
PixelMapTable* mapToSet(Context& c, GLenum map, GLsizei size) {
  if (size < 1 || size > kMaxPixelMapTable) {
    c.recordError(GL_INVALID_VALUE);
    return nullptr;
  }
  const int m = pixelMapIndex(map);
  if (map >= GL_PIXEL_MAP_S_TO_S && map <= GL_PIXEL_MAP_I_TO_A && (size & (size - 1)) != 0) {
    c.recordError(GL_INVALID_VALUE);
    return nullptr;
  }
  if (m < 0) {
    c.recordError(GL_INVALID_ENUM);
    return nullptr;
  }
  return &c.st.pixelMaps.maps[m];
}

template <typename T, typename Conv>
void pixelMap(GLenum map, GLsizei size, const T* values, Conv toFloat) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  PixelMapTable* t = mapToSet(*ctx, map, size);
  if (!t || !values) return;
  const bool index = isIndexMap(pixelMapIndex(map));
  t->size = size;
  for (int i = 0; i < size; ++i) {
    const float v = index ? float(values[i]) : toFloat(values[i]);
    // Colour maps are clamped when set (NaN -> 0); index maps keep their values.
    t->v[i] = index ? v : v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
  }
}

template <typename T, typename Conv>
void getPixelMap(GLenum map, T* values, Conv fromFloat) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const int m = pixelMapIndex(map);
  if (m < 0) return ctx->recordError(GL_INVALID_ENUM);
  if (!values) return;
  const PixelMapTable& t = ctx->st.pixelMaps.maps[m];
  for (int i = 0; i < t.size; ++i) values[i] = fromFloat(t.v[i], isIndexMap(m));
}

}  // namespace

namespace gl_compat {

bool pixelModeQuery(Context& c, GLenum pname, double* v, int* n, int* kind) {
  const PixelModeState& p = c.st.pixelMode;
  *n = 1;
  *kind = 0;
  if (pname >= GL_PIXEL_MAP_I_TO_I_SIZE && pname <= GL_PIXEL_MAP_A_TO_A_SIZE) {
    v[0] = c.st.pixelMaps.maps[pname - GL_PIXEL_MAP_I_TO_I_SIZE].size;
    return true;
  }
  switch (pname) {
    case GL_ZOOM_X: v[0] = p.zoomX; *kind = 2; return true;
    case GL_ZOOM_Y: v[0] = p.zoomY; *kind = 2; return true;
    case GL_MAP_COLOR: v[0] = p.mapColor; *kind = 1; return true;
    case GL_MAP_STENCIL: v[0] = p.mapStencil; *kind = 1; return true;
    case GL_INDEX_SHIFT: v[0] = p.indexShift; return true;
    case GL_INDEX_OFFSET: v[0] = p.indexOffset; return true;
    case GL_MAX_PIXEL_MAP_TABLE: v[0] = kMaxPixelMapTable; return true;
    default: return false;
  }
}

}  // namespace gl_compat

extern "C" {

GLAPI void GLAPIENTRY glPixelMapfv(GLenum map, GLsizei mapsize, const GLfloat* values) {
  pixelMap(map, mapsize, values, [](GLfloat f) { return f; });
}
GLAPI void GLAPIENTRY glPixelMapuiv(GLenum map, GLsizei mapsize, const GLuint* values) {
  pixelMap(map, mapsize, values, [](GLuint u) { return float(double(u) / 4294967295.0); });
}
GLAPI void GLAPIENTRY glPixelMapusv(GLenum map, GLsizei mapsize, const GLushort* values) {
  pixelMap(map, mapsize, values, [](GLushort u) { return float(u) / 65535.0f; });
}

GLAPI void GLAPIENTRY glGetPixelMapfv(GLenum map, GLfloat* values) {
  getPixelMap(map, values, [](float v, bool) { return v; });
}
GLAPI void GLAPIENTRY glGetPixelMapuiv(GLenum map, GLuint* values) {
  getPixelMap(map, values, [](float v, bool index) {
    if (index) return v > 0.0f ? GLuint(std::min(double(v), 4294967295.0)) : GLuint(0);
    return GLuint(double(v) * 4294967295.0);
  });
}
GLAPI void GLAPIENTRY glGetPixelMapusv(GLenum map, GLushort* values) {
  getPixelMap(map, values, [](float v, bool index) {
    if (index) return v > 0.0f ? GLushort(std::min(v, 65535.0f)) : GLushort(0);
    return GLushort(std::nearbyint(double(v) * 65535.0));
  });
}

}  // extern "C"
