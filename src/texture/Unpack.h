// src/texture/Unpack.h — client memory <-> texture images: unpacking for glTexImage* /
// glTexSubImage* / glCopyTex* (GL 1.5 §3.6.4, §3.8.1; SPEC_NOTES 4.2, 4.3) and packing for
// glGetTexImage (§6.1.4 with the pack rules of §4.3.2). The conversions follow the
// reference's (Mesa's format_utils.h): unorm -> unorm as (x*max_dst + half_src) / max_src,
// narrow -> wide by bit replication, float -> unorm as round-half-even(x * max) in float.
#pragma once
#include <GL/gl.h>

#include <cstddef>
#include <cstdint>

#include "texture/TextureObject.h"

namespace gl_compat {

struct PixelStoreModes;  // state/GLState.h (which includes this header through TextureState.h)

// glPixelTransfer scale and bias (Table 6.21), applied to colour and depth on upload.
struct PixelTransfer {
  float scale[4] = {1, 1, 1, 1}, bias[4] = {0, 0, 0, 0};  // R, G, B, A
  float depthScale = 1, depthBias = 0;
  bool colorIdentity() const {
    for (int i = 0; i < 4; ++i)
      if (scale[i] != 1.0f || bias[i] != 0.0f) return false;
    return true;
  }
  bool depthIdentity() const { return depthScale == 1.0f && depthBias == 0.0f; }
};

// Where the pixels of a w x h x d image lie in client memory under `modes` (§3.6.4): the
// byte offset of the first pixel (the skips applied), and the strides.
struct ClientLayout {
  size_t groupBytes = 0;   // one pixel
  size_t rowBytes = 0;     // row stride
  size_t imageBytes = 0;   // image stride (3D)
  size_t firstByte = 0;    // offset of pixel (0, 0, 0)
};
ClientLayout clientLayout(const PixelStoreModes& modes, int w, int h, GLenum format, GLenum type, bool threeD);

// Bytes a colour image needs when stored (for the size check before allocating).
inline size_t storedBytes(const InternalFormat& f, int w, int h, int d) {
  return size_t(w) * size_t(h) * size_t(d) * (f.isDepth() ? sizeof(float) : 4);
}

// Converts the w x h x d client pixels into `img` at (x0, y0, z0); img is already sized and
// has its format. `format`/`type` have been validated against img's format.
void unpackImage(const PixelStoreModes& modes, const PixelTransfer& transfer, GLenum format, GLenum type,
                 const void* pixels, int w, int h, int d, TexImage& img, int x0, int y0, int z0, bool threeD);

// Writes img (whole) into client memory as format/type under the pack modes.
void packImage(const PixelStoreModes& modes, const TexImage& img, GLenum format, GLenum type, void* pixels,
               bool threeD);

// Fills a freshly defined image whose pixels pointer was null: the spec leaves the contents
// undefined; they are zero (transparent black / depth 0) here.
void clearImage(TexImage& img);

// The fields of a packed pixel type (GL 1.2's UNSIGNED_SHORT_5_6_5 ...), in the order of the
// format's components (§3.6.4, Table 3.8); false for a type that is not packed.
struct PackedField {
  uint8_t shift, bits;
};
struct PackedLayout {
  int n;
  PackedField f[4];
};
bool packedLayout(GLenum type, PackedLayout* out);

// Mesa's integer conversions (format_utils.h), exposed for the tests.
uint32_t unormToUnorm(uint32_t x, int srcBits, int dstBits);

}  // namespace gl_compat
