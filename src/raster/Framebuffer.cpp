// src/raster/Framebuffer.cpp — buffer storage and the copy into the caller's OSMesa buffer.
#include "raster/Framebuffer.h"

#include <GL/osmesa.h>

#include <cstring>

namespace gl_compat {

void Framebuffer::resize(int w, int h) {
  if (w == width && h == height && !color.empty()) return;
  width = w;
  height = h;
  // One row and two pixels of padding: a 2x2 quad at the right or top border reads its dead
  // lanes' neighbours with vector loads (raster/Lanes.h loadQuad); nothing is stored there.
  const size_t n = size_t(w) * size_t(h) + size_t(w) + 2;
  color.assign(n, 0u);
  depth32.clear();
  depth16.clear();
  if (depthBits == 16) depth16.assign(n, 0xffff);
  else if (depthBits) depth32.assign(n, 0xffffff);
  stencil.assign(stencilBits ? n : 0, 0);
}

void Framebuffer::flushToUser() const {
  if (!user.pixels || width <= 0 || height <= 0) return;
  const int stride = user.rowLength > 0 ? user.rowLength : width;
  int bpp = 4;
  if (user.format == OSMESA_RGB || user.format == OSMESA_BGR) bpp = 3;
  if (user.format == OSMESA_RGB_565) bpp = 2;
  uint8_t* base = static_cast<uint8_t*>(user.pixels);
  for (int y = 0; y < height; ++y) {
    const int dstRow = user.yUp ? y : height - 1 - y;
    uint8_t* d = base + size_t(dstRow) * size_t(stride) * size_t(bpp);
    const uint32_t* s = color.data() + size_t(y) * size_t(width);
    switch (user.format) {
      case OSMESA_RGBA: std::memcpy(d, s, size_t(width) * 4); break;
      default:
        for (int x = 0; x < width; ++x) {
          uint8_t px[4];
          std::memcpy(px, &s[x], 4);
          const uint8_t r = px[0], g = px[1], b = px[2], a = px[3];
          switch (user.format) {
            case OSMESA_BGRA: d[0] = b; d[1] = g; d[2] = r; d[3] = a; d += 4; break;
            case OSMESA_ARGB: d[0] = a; d[1] = r; d[2] = g; d[3] = b; d += 4; break;
            case OSMESA_RGB: d[0] = r; d[1] = g; d[2] = b; d += 3; break;
            case OSMESA_BGR: d[0] = b; d[1] = g; d[2] = r; d += 3; break;
            case OSMESA_RGB_565: {
              // unorm8 -> unorm5/6 with rounding ((x * max + 127) / 255).
              const uint16_t v = uint16_t(((r * 31 + 127) / 255) << 11 | ((g * 63 + 127) / 255) << 5 |
                                          ((b * 31 + 127) / 255));
              std::memcpy(d, &v, 2);
              d += 2;
              break;
            }
            default: break;
          }
        }
    }
  }
}

}  // namespace gl_compat
