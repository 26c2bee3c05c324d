// src/raster/Framebuffer.h — the buffers a context draws into: colour (RGBA8), depth (16 or
// 24 bits) and stencil (8 bits), with row 0 at the bottom (GL window coordinates). The
// caller's OSMesa buffer is a copy target: flushToUser() converts into its format and
// orientation at glFinish/glFlush, as Mesa's OSMesa copies its render target back.
#pragma once
#include <GL/gl.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gl_compat {

struct UserBuffer {
  void* pixels = nullptr;
  GLenum format = 0;  // OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB, OSMESA_BGR, OSMESA_RGB_565
  GLenum type = GL_UNSIGNED_BYTE;
  int rowLength = 0;  // pixels per row in the caller's memory; 0 = width
  bool yUp = true;    // row 0 of the caller's memory is the bottom row
};

class Framebuffer {
 public:
  int width = 0, height = 0;
  int depthBits = 0, stencilBits = 0, accumBits = 0;
  std::vector<uint32_t> color;     // bytes R,G,B,A in memory order
  std::vector<uint32_t> depth32;   // depthBits 24: values 0 .. 2^24-1
  std::vector<uint16_t> depth16;   // depthBits 16
  std::vector<uint8_t> stencil;
  UserBuffer user;

  void configure(int depth, int stencilB, int accum) {
    depthBits = depth;
    stencilBits = stencilB;
    accumBits = accum;
  }
  void resize(int w, int h);
  uint32_t depthMax() const { return depthBits == 16 ? 0xffffu : depthBits ? 0xffffffu : 0u; }
  uint32_t* colorRow(int y) { return color.data() + size_t(y) * size_t(width); }

  // Copies the colour buffer into the caller's memory in its format (OSMesa semantics).
  void flushToUser() const;
};

}  // namespace gl_compat
