// src/texture/TextureFormat.h — the internal formats of GL 1.5 Table 3.16 (plus the generic
// compressed ones of GL 1.3 and the depth formats of GL 1.4): their base format (Table 3.15)
// and the bits each component keeps in storage. The reduced-precision formats keep their
// precision as the reference stores them (SPEC_NOTES 4.3: RGBA2/RGBA4 -> 4444, RGB5_A1 ->
// 5551, RGB5 -> 555, R3_G3_B2 -> 332, RGB4 -> 444, L4A4 -> 44); everything wider than 8 bits
// per component is stored at 8 (reported honestly as 8; the reference stores 16).
#pragma once
#include <GL/gl.h>

#include <cstdint>

namespace gl_compat {

struct InternalFormat {
  GLenum base = 0;        // GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB,
                          // GL_RGBA or GL_DEPTH_COMPONENT
  uint8_t bits[4] = {};   // stored bits of R, G, B, A (L and I are kept in R); 0 = absent
  uint8_t depthBits = 0;  // 16, 24 or 32 (float) for depth formats
  GLenum reported = 0;    // TEXTURE_INTERNAL_FORMAT: the format as given, except that a
                          // generic compressed format stored uncompressed reports its base
                          // format (as the reference does for COMPRESSED_ALPHA/INTENSITY)
  bool isDepth() const { return base == GL_DEPTH_COMPONENT; }
};

// False if `internalFormat` is not a GL 1.5 internal format this implementation accepts.
bool lookupInternalFormat(GLint internalFormat, InternalFormat* out);

// Components of a client pixel format (RED..LUMINANCE_ALPHA, BGR/BGRA, DEPTH_COMPONENT),
// 0 if the format is not one of them.
int formatComponents(GLenum format);
// True for the types of GL 1.5 Table 3.5 other than BITMAP.
bool isPixelType(GLenum type);
bool isPackedType(GLenum type);
// Bytes of one element: a component for the plain types, a whole pixel for packed ones.
int typeElementBytes(GLenum type);
// The packed types' rule (§3.6.4): 3_3_2 / 5_6_5 (and _REV) need RGB (or BGR); the 4- and
// 2-component packed types need RGBA or BGRA. False = INVALID_OPERATION.
bool packedTypeMatchesFormat(GLenum format, GLenum type);

}  // namespace gl_compat
