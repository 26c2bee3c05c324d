// src/state/PixelMapState.h — the pixel-mode state that glDrawPixels and glCopyPixels read
// besides the scale/bias (PixelTransfer, texture/Unpack.h): the pixel zoom (GL 1.5 §3.6.5,
// glPixelZoom), MAP_COLOR / MAP_STENCIL / INDEX_SHIFT / INDEX_OFFSET (Table 3.2) and the ten
// pixel maps (§3.6.3, glPixelMap, Table 6.22). The first are PIXEL_MODE_BIT (Table 6.22) and live
// in GLState::pixelMode, the maps in GLState::pixelMaps. Set by api_pixel_map.cpp, api_pixel_transfer.cpp and api_draw_pixels.cpp.
#pragma once
#include <GL/gl.h>

#include <cstdint>

namespace gl_compat {

class Context;

// GL_MAX_PIXEL_MAP_TABLE: the reference's 256 (/work/briefs/pixels_findings.md §5).
inline constexpr int kMaxPixelMapTable = 256;
inline constexpr int kPixelMapCount = 10;

// The maps in the order of their enums, GL_PIXEL_MAP_I_TO_I (0x0C70) .. GL_PIXEL_MAP_A_TO_A (0x0C79).
enum PixelMapIndex : uint8_t {
  kMapItoI = 0, kMapStoS, kMapItoR, kMapItoG, kMapItoB, kMapItoA, kMapRtoR, kMapGtoG, kMapBtoB, kMapAtoA
};

struct PixelMapTable {
  int size = 1;                           // every map starts with one entry, 0.0 (Table 6.22)
  float v[kMaxPixelMapTable] = {};
};

// PIXEL_MODE_BIT's values. The maps are kept apart (GLState::pixelMaps): the reference's
// glPushAttrib(PIXEL_MODE_BIT) does not save them (probed: a map set between push and pop keeps
// its size after the pop), and neither does gl_compat's.
struct PixelModeState {
  float zoomX = 1.0f, zoomY = 1.0f;       // glPixelZoom (Table 6.21)
  GLboolean mapColor = GL_FALSE, mapStencil = GL_FALSE;
  GLint indexShift = 0, indexOffset = 0;
};
struct PixelMaps {
  PixelMapTable maps[kPixelMapCount];
};

// Index of a GL_PIXEL_MAP_* enum, or -1.
inline int pixelMapIndex(GLenum map) {
  return map >= GL_PIXEL_MAP_I_TO_I && map <= GL_PIXEL_MAP_A_TO_A ? int(map - GL_PIXEL_MAP_I_TO_I) : -1;
}

// glGet of the pixel-mode state (ZOOM_X/Y, MAP_COLOR, MAP_STENCIL, INDEX_SHIFT/OFFSET,
// PIXEL_MAP_*_SIZE, MAX_PIXEL_MAP_TABLE): kind 1 Bool, 2 Float, else Int; false for another pname.
// Defined in api_pixel_map.cpp, called by api_get.cpp.
bool pixelModeQuery(Context& c, GLenum pname, double* v, int* n, int* kind);

}  // namespace gl_compat
