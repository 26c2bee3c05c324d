// src/texture/TextureFormat.cpp — the internal format table (GL 1.5 Table 3.16) and the client
// format/type facts the unpacker and the entry points share.
#include "texture/TextureFormat.h"

#include <GL/glext.h>

namespace gl_compat {

namespace {
InternalFormat make(GLenum base, int r, int g, int b, int a, GLenum reported) {
  InternalFormat f;
  f.base = base;
  f.bits[0] = uint8_t(r);
  f.bits[1] = uint8_t(g);
  f.bits[2] = uint8_t(b);
  f.bits[3] = uint8_t(a);
  f.reported = reported;
  return f;
}
}  // namespace

bool lookupInternalFormat(GLint fmt, InternalFormat* out) {
  const GLenum e = GLenum(fmt);
  switch (e) {
    case 1: case GL_LUMINANCE: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_LUMINANCE12:
    case GL_LUMINANCE16:
      *out = make(GL_LUMINANCE, 8, 0, 0, 0, e); return true;
    case GL_COMPRESSED_LUMINANCE: *out = make(GL_LUMINANCE, 8, 0, 0, 0, GL_LUMINANCE); return true;
    case 2: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE6_ALPHA2: case GL_LUMINANCE8_ALPHA8:
    case GL_LUMINANCE12_ALPHA4: case GL_LUMINANCE12_ALPHA12: case GL_LUMINANCE16_ALPHA16:
      *out = make(GL_LUMINANCE_ALPHA, 8, 0, 0, 8, e); return true;
    case GL_LUMINANCE4_ALPHA4: *out = make(GL_LUMINANCE_ALPHA, 4, 0, 0, 4, e); return true;
    case GL_COMPRESSED_LUMINANCE_ALPHA:
      *out = make(GL_LUMINANCE_ALPHA, 8, 0, 0, 8, GL_LUMINANCE_ALPHA); return true;
    case GL_ALPHA: case GL_ALPHA4: case GL_ALPHA8: case GL_ALPHA12: case GL_ALPHA16:
      *out = make(GL_ALPHA, 0, 0, 0, 8, e); return true;
    case GL_COMPRESSED_ALPHA: *out = make(GL_ALPHA, 0, 0, 0, 8, GL_ALPHA); return true;
    case GL_INTENSITY: case GL_INTENSITY4: case GL_INTENSITY8: case GL_INTENSITY12: case GL_INTENSITY16:
      *out = make(GL_INTENSITY, 8, 0, 0, 0, e); return true;
    case GL_COMPRESSED_INTENSITY: *out = make(GL_INTENSITY, 8, 0, 0, 0, GL_INTENSITY); return true;
    case 3: case GL_RGB: case GL_RGB8: case GL_RGB10: case GL_RGB12: case GL_RGB16:
      *out = make(GL_RGB, 8, 8, 8, 0, e); return true;
    case GL_COMPRESSED_RGB: *out = make(GL_RGB, 8, 8, 8, 0, GL_RGB); return true;
    case GL_R3_G3_B2: *out = make(GL_RGB, 3, 3, 2, 0, e); return true;
    case GL_RGB4: *out = make(GL_RGB, 4, 4, 4, 0, e); return true;
    case GL_RGB5: *out = make(GL_RGB, 5, 5, 5, 0, e); return true;
    case 4: case GL_RGBA: case GL_RGBA8: case GL_RGBA12: case GL_RGBA16:
      *out = make(GL_RGBA, 8, 8, 8, 8, e); return true;
    case GL_COMPRESSED_RGBA: *out = make(GL_RGBA, 8, 8, 8, 8, GL_RGBA); return true;
    case GL_RGB10_A2: *out = make(GL_RGBA, 8, 8, 8, 2, e); return true;
    case GL_RGBA2: case GL_RGBA4: *out = make(GL_RGBA, 4, 4, 4, 4, e); return true;
    case GL_RGB5_A1: *out = make(GL_RGBA, 5, 5, 5, 1, e); return true;
    case GL_DEPTH_COMPONENT: case GL_DEPTH_COMPONENT24:
      *out = make(GL_DEPTH_COMPONENT, 0, 0, 0, 0, e); out->depthBits = 24; return true;
    case GL_DEPTH_COMPONENT16:
      *out = make(GL_DEPTH_COMPONENT, 0, 0, 0, 0, e); out->depthBits = 16; return true;
    case GL_DEPTH_COMPONENT32:
      *out = make(GL_DEPTH_COMPONENT, 0, 0, 0, 0, e); out->depthBits = 32; return true;
    default: return false;
  }
}

int formatComponents(GLenum format) {
  switch (format) {
    case GL_RED: case GL_GREEN: case GL_BLUE: case GL_ALPHA: case GL_LUMINANCE: case GL_DEPTH_COMPONENT:
      return 1;
    case GL_LUMINANCE_ALPHA: return 2;
    case GL_RGB: case GL_BGR: return 3;
    case GL_RGBA: case GL_BGRA: return 4;
    default: return 0;
  }
}

bool isPackedType(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV: case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV:
    case GL_UNSIGNED_SHORT_5_5_5_1: case GL_UNSIGNED_SHORT_1_5_5_5_REV: case GL_UNSIGNED_INT_8_8_8_8:
    case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
      return true;
    default: return false;
  }
}

bool isPixelType(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_UNSIGNED_INT:
    case GL_INT: case GL_FLOAT: return true;
    default: return isPackedType(type);
  }
}

int typeElementBytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV:
      return 1;
    case GL_UNSIGNED_SHORT: case GL_SHORT: case GL_UNSIGNED_SHORT_5_6_5: case GL_UNSIGNED_SHORT_5_6_5_REV:
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: return 2;
    case GL_UNSIGNED_INT: case GL_INT: case GL_FLOAT: case GL_UNSIGNED_INT_8_8_8_8:
    case GL_UNSIGNED_INT_8_8_8_8_REV: case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
      return 4;
    default: return 0;
  }
}

bool packedTypeMatchesFormat(GLenum format, GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE_3_3_2: case GL_UNSIGNED_BYTE_2_3_3_REV: case GL_UNSIGNED_SHORT_5_6_5:
    case GL_UNSIGNED_SHORT_5_6_5_REV:
      return format == GL_RGB || format == GL_BGR;
    case GL_UNSIGNED_SHORT_4_4_4_4: case GL_UNSIGNED_SHORT_4_4_4_4_REV: case GL_UNSIGNED_SHORT_5_5_5_1:
    case GL_UNSIGNED_SHORT_1_5_5_5_REV: case GL_UNSIGNED_INT_8_8_8_8: case GL_UNSIGNED_INT_8_8_8_8_REV:
    case GL_UNSIGNED_INT_10_10_10_2: case GL_UNSIGNED_INT_2_10_10_10_REV:
      return format == GL_RGBA || format == GL_BGRA;
    default: return true;
  }
}

}  // namespace gl_compat
