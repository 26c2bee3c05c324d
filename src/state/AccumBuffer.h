// src/state/AccumBuffer.h — the accumulation buffer (GL 1.5 §4.2.4): its clear value and its
// storage, 16-bit signed normalized RGBA as the reference keeps it (probed: ACCUM_RED_BITS 16,
// and every LOAD/ACCUM/ADD/MULT/RETURN result over 80k values matches the arithmetic of
// api_accum.cpp on snorm16 storage). Allocated on first use for a context created with
// accumulation bits, at the framebuffer's size.
#pragma once
#include <cstdint>
#include <vector>

namespace gl_compat {

struct AccumBuffer {
  float clearValue[4] = {0, 0, 0, 0};  // GL_ACCUM_CLEAR_VALUE, clamped to [-1, 1] when set
  int width = 0, height = 0;
  std::vector<int16_t> rgba;           // 4 per pixel, row 0 at the bottom; value = s / 32767

  // Sizes the storage to w x h; contents are undefined after a size change (zero here).
  void fit(int w, int h) {
    if (w == width && h == height && !rgba.empty()) return;
    width = w;
    height = h;
    rgba.assign(size_t(w) * size_t(h) * 4, 0);
  }
};

class Context;
// glClear(GL_ACCUM_BUFFER_BIT) on a context with an accumulation buffer (api_accum.cpp).
void clearAccumBuffer(Context& c);

}  // namespace gl_compat
