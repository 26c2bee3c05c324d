// src/texture/UnpackColorMap.h — texture uploads with MAP_COLOR (GL 1.5 §3.8.1: a texture image
// goes through the pixel transfer operations of §3.6.5, "RGBA to RGBA lookup" included). Kept
// apart from Unpack.h, which every file includes through GLState.h, so that its callers
// (state/api_texture_image.cpp) are the only ones that see it.
#pragma once
#include <GL/gl.h>

#include "texture/Unpack.h"

namespace gl_compat {

struct PixelMapTable;  // state/PixelMapState.h

// unpackImage, then (colour images only) each of R, G, B, A, after scale, bias and the clamp to
// [0, 1], replaced by entry round-half-even(c · (size − 1)) of its map: rgbaMaps points to the
// PIXEL_MAP_R_TO_R, G_TO_G, B_TO_B, A_TO_A tables in a row; null means MAP_COLOR is off.
// The reference does this for glTexImage*, glTexSubImage* and glCopyTex* alike (probed).
void unpackImageMapped(const PixelStoreModes& modes, const PixelTransfer& transfer, const PixelMapTable* rgbaMaps,
                       GLenum format, GLenum type, const void* pixels, int w, int h, int d, TexImage& img, int x0,
                       int y0, int z0, bool threeD);

}  // namespace gl_compat
