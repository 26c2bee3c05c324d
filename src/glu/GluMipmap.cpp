// src/glu/GluMipmap.cpp — the GLU 1.3 mipmap entry points (GLU 1.3 §3.1–3.2): gluScaleImage,
// gluBuild1D/2D/3DMipmaps, gluBuild1D/2D/3DMipmapLevels and gluCheckExtension (§2.2), byte-
// exact with SGI's GLU as Debian ships it (SPEC_NOTES 4.1): nearestPower target sizes halved
// until a proxy at level 1 fits, level 0 through the truncating typed box filter when the size
// changes, (a+b+c+d+2)/4 halving, (a+b)/2 once a side is 1; 1D and bitmap images through the
// 16-bit rounding path; the client's UNPACK_* honoured and restored around GLU's own
// glTexImage calls; the same GLU_INVALID_VALUE/ENUM/OPERATION returns. Only GL entry points
// are called, so this runs against any GL. Facts from Mesa's src/glu/sgi/libutil/mipmap.c.
#include <GL/glu.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>
#include <vector>

#include "glu/GluMipmap.h"

using namespace gl_compat::glu;

namespace {

int checkMipmapArgs(GLenum format, GLenum type) {
  if (!legalFormat(format) || !legalType(type)) return GLU_INVALID_ENUM;
  if (format == GL_STENCIL_INDEX) return GLU_INVALID_ENUM;
  if (!packedTypeMatches(format, type)) return GLU_INVALID_OPERATION;
  return 0;
}

bool isLegalLevels(GLint userLevel, GLint baseLevel, GLint maxLevel, GLint totalLevels) {
  return !(baseLevel < 0 || baseLevel < userLevel || maxLevel < baseLevel || totalLevels < maxLevel);
}

// log2 of a power of two; -1 otherwise (computeLog).
int computeLog(GLuint v) {
  if (v == 0) return -1;
  for (int i = 0;; ++i, v >>= 1)
    if (v & 1) return v == 1 ? i : -1;
}

// The nearest power of two by the top two bits: "11" rounds up (nearestPower).
int nearestPower(GLuint v) {
  if (v == 0) return -1;
  int i = 1;
  for (;; v >>= 1, i *= 2) {
    if (v == 1) return i;
    if (v == 3) return i * 4;
  }
}

bool versionAtLeast11() {
  const GLubyte* v = glGetString(GL_VERSION);
  return v && std::strtod(reinterpret_cast<const char*>(v), nullptr) >= 1.1;
}

// closestFit: halve the nearest-power sizes until a proxy of level 1 fits.
void closestFit(GLenum target, GLint w, GLint h, GLint internalFormat, GLenum format, GLenum type, GLint* nw, GLint* nh) {
  if (versionAtLeast11()) {
    GLint wp = nearestPower(GLuint(w)), hp = nearestPower(GLuint(h));
    for (;;) {
      const GLint w1 = wp > 1 ? wp >> 1 : wp, h1 = hp > 1 ? hp >> 1 : hp;
      GLenum proxy;
      if (target == GL_TEXTURE_2D || target == GL_PROXY_TEXTURE_2D) {
        proxy = GL_PROXY_TEXTURE_2D;
        glTexImage2D(proxy, 1, internalFormat, w1, h1, 0, format, type, nullptr);
      } else if (target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z) {
        proxy = GL_PROXY_TEXTURE_CUBE_MAP;
        glTexImage2D(proxy, 1, internalFormat, w1, h1, 0, format, type, nullptr);
      } else {
        proxy = GL_PROXY_TEXTURE_1D;
        glTexImage1D(proxy, 1, internalFormat, w1, 0, format, type, nullptr);
      }
      GLint proxyWidth = 0;
      glGetTexLevelParameteriv(proxy, 1, GL_TEXTURE_WIDTH, &proxyWidth);
      if (proxyWidth != 0) {
        *nw = wp;
        *nh = hp;
        return;
      }
      if (wp == 1 && hp == 1) break;  // "this should never happen": fall back to MAX_TEXTURE_SIZE
      wp = w1;
      hp = h1;
    }
  }
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  *nw = std::min(nearestPower(GLuint(w)), maxSize);
  *nh = std::min(nearestPower(GLuint(h)), maxSize);
}

void closestFit3D(GLint w, GLint h, GLint d, GLint internalFormat, GLenum format, GLenum type, GLint* nw, GLint* nh,
                  GLint* nd) {
  GLint wp = nearestPower(GLuint(w)), hp = nearestPower(GLuint(h)), dp = nearestPower(GLuint(d));
  for (;;) {
    const GLint w1 = wp > 1 ? wp >> 1 : wp, h1 = hp > 1 ? hp >> 1 : hp, d1 = dp > 1 ? dp >> 1 : dp;
    glTexImage3D(GL_PROXY_TEXTURE_3D, 1, internalFormat, w1, h1, d1, 0, format, type, nullptr);
    GLint proxyWidth = 0;
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 1, GL_TEXTURE_WIDTH, &proxyWidth);
    if (proxyWidth != 0) break;
    if (wp == 1 && hp == 1 && dp == 1) {
      *nw = *nh = *nd = 1;
      return;
    }
    wp = w1;
    hp = h1;
    dp = d1;
  }
  *nw = wp;
  *nh = hp;
  *nd = dp;
}

// Scratch images: zeroed, with slack so that a GL read with the client's alignment past a
// tight row (the reference does that in a few corner cases) stays inside the allocation.
std::vector<uint8_t> scratch(long long bytes, long long rows) {
  return std::vector<uint8_t>(size_t(std::max(bytes, 0LL)) + size_t(std::max(rows, 1LL)) * 8 + 64, 0);
}

// Bytes from `data` that an image of w x h x d under these unpack-like modes spans.
long long clientExtent(GLint alignment, GLint rowLength, GLint skipRows, GLint skipPixels, GLint skipImages,
                       GLint imageHeight, int w, int h, int d, GLenum format, GLenum type, bool threeD) {
  const long long comps = elementsPerGroup(format, type);
  const long long perLine = rowLength > 0 ? rowLength : w;
  long long row, start, last;
  if (type == GL_BITMAP) {
    row = (perLine * comps + 7) / 8;
    if (const long long pad = row % alignment) row += alignment - pad;
    start = skipRows * row + skipPixels * comps / 8;
    last = (w * comps + 7) / 8 + 1;
  } else {
    const long long group = (long long)bytesPerElement(type) * comps;
    row = perLine * group;
    if (const long long pad = row % alignment) row += alignment - pad;
    start = skipRows * row + skipPixels * group;
    last = w * group;
  }
  const long long image = (threeD && imageHeight > 0 ? imageHeight : h) * row;
  if (threeD) start += skipImages * image;
  return start + (long long)(d - 1) * image + (long long)(h - 1) * row + last;
}

// ---- 1D and bitmap: the 16-bit path ----------------------------------------------------------

int build16Core(int dims, GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei newW,
                GLsizei newH, GLenum format, GLenum type, GLint userLevel, GLint baseLevel, GLint maxLevel,
                const void* data) {
  int levels = computeLog(GLuint(newW));
  if (dims == 2) levels = std::max(levels, computeLog(GLuint(newH)));
  if (dims == 1) levels += userLevel;
  const StoreModes psm = retrieveStoreModes();
  const long long inBytes = imageSize(width, height, format, GL_UNSIGNED_SHORT);
  std::vector<uint16_t> image(size_t(inBytes) / 2 + 4), other;
  const Span src = clientSpan(data, data ? size_t(clientExtent(psm.unpackAlignment, psm.unpackRowLength,
                                                                psm.unpackSkipRows, psm.unpackSkipPixels, 0, 0,
                                                                width, height, 1, format, type, false))
                                         : 0);
  fillImage(psm, width, height, 1, format, type, src, image.data(), false);
  const int cmpts = elementsPerGroup(format, type);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);  // fill_image has swapped already
  int imgW = width, imgH = height;
  for (int level = dims == 1 ? userLevel : 0; level <= levels; ++level) {
    if (!(imgW == newW && imgH == newH)) {
      if (other.empty()) other.assign(size_t(imageSize(newW, newH, format, GL_UNSIGNED_SHORT)) / 2 + 4, 0);
      scaleInternal(cmpts, imgW, imgH, image.data(), newW, newH, other.data());
      std::swap(image, other);
      imgW = newW;
      imgH = newH;
    }
    if (dims == 2) glTexImage2D(target, level, internalFormat, imgW, imgH, 0, format, GL_UNSIGNED_SHORT, image.data());
    else if (baseLevel <= level && level <= maxLevel)
      glTexImage1D(target, level, internalFormat, imgW, 0, format, GL_UNSIGNED_SHORT, image.data());
    if (newW > 1) newW /= 2;
    if (dims == 2 && newH > 1) newH /= 2;
  }
  restoreUnpackModes(psm, false);
  return 0;
}

// ---- 2D: the typed path --------------------------------------------------------------------

int build2DCore(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei newW, GLsizei newH,
                GLenum format, GLenum type, GLint userLevel, GLint baseLevel, GLint maxLevel, const void* data) {
  if (type == GL_BITMAP)
    return build16Core(2, target, internalFormat, width, height, newW, newH, format, type, 0, 0, 0, data);
  int levels = std::max(computeLog(GLuint(newW)), computeLog(GLuint(newH))) + userLevel;
  const StoreModes psm = retrieveStoreModes();
  bool swap = psm.unpackSwapBytes != 0;
  const int cmpts = elementsPerGroup(format, type);
  const int groupsPerLine = psm.unpackRowLength > 0 ? psm.unpackRowLength : width;
  const int elem = int(bytesPerElement(type));
  const int group = elem * cmpts;
  if (elem == 1) swap = false;
  int rowsize = groupsPerLine * group;
  if (const int pad = rowsize % psm.unpackAlignment) rowsize += psm.unpackAlignment - pad;
  const uint8_t* users = data ? static_cast<const uint8_t*>(data) + (long long)psm.unpackSkipRows * rowsize +
                                    (long long)psm.unpackSkipPixels * group
                              : nullptr;
  const Span userSpan = clientSpan(users, users ? size_t((long long)(height - 1) * rowsize + (long long)width * group) : 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  std::vector<uint8_t> srcImage, dstImage;
  int level = userLevel;
  if (width == newW && height == newH) {
    // Already the target size: the client's image is level userLevel as it is.
    if (baseLevel <= level && level <= maxLevel) {
      glPixelStorei(GL_UNPACK_ROW_LENGTH, psm.unpackRowLength);
      glTexImage2D(target, level, internalFormat, width, height, 0, format, type, users);
    }
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    if (levels == 0) {
      restoreUnpackModes(psm, false);
      return 0;
    }
    const int nextW = std::max(newW / 2, 1), nextH = std::max(newH / 2, 1);
    dstImage = scratch(imageSize(nextW, nextH, format, type), nextH);
    halveTyped(type, cmpts, TypedImage{userSpan, width, height, elem, group, rowsize}, dstImage.data(), swap);
    newW = std::max(width / 2, 1);
    newH = std::max(height / 2, 1);
    swap = false;
    rowsize = newW * group;
    std::swap(srcImage, dstImage);
    dstImage = scratch(imageSize(newW, newH, format, type), newH);
    level = userLevel + 1;
  } else {
    dstImage = scratch(imageSize(newW, newH, format, type), newH);
    scaleTyped(type, cmpts, TypedImage{userSpan, width, height, elem, group, rowsize}, newW, newH, dstImage.data(), swap);
    swap = false;
    rowsize = newW * group;
    std::swap(srcImage, dstImage);
    if (levels != 0) {
      const int nextW = std::max(newW / 2, 1), nextH = std::max(newH / 2, 1);
      dstImage = scratch(imageSize(nextW, nextH, format, type), nextH);
    }
  }
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  if (baseLevel <= level && level <= maxLevel)
    glTexImage2D(target, level, internalFormat, newW, newH, 0, format, type, srcImage.data());
  for (++level; level <= levels; ++level) {
    halveTyped(type, cmpts, TypedImage{Span{srcImage.data(), srcImage.size()}, newW, newH, elem, group, rowsize},
               dstImage.data(), swap);
    std::swap(srcImage, dstImage);
    if (newW > 1) {
      newW /= 2;
      rowsize /= 2;
    }
    if (newH > 1) newH /= 2;
    const int rowPad = rowsize % psm.unpackAlignment;
    if (!(baseLevel <= level && level <= maxLevel)) continue;
    if (rowPad == 0) {
      glTexImage2D(target, level, internalFormat, newW, newH, 0, format, type, srcImage.data());
    } else {
      // Rows padded to the client's alignment, which is still in effect.
      const int padded = rowsize + psm.unpackAlignment - rowPad;
      std::vector<uint8_t> copy(size_t(padded) * size_t(newH) + 8, 0);
      for (int r = 0; r < newH; ++r)
        std::memcpy(copy.data() + size_t(r) * size_t(padded), srcImage.data() + size_t(r) * size_t(rowsize), size_t(rowsize));
      glTexImage2D(target, level, internalFormat, newW, newH, 0, format, type, copy.data());
    }
  }
  restoreUnpackModes(psm, false);
  return 0;
}

// ---- 3D ------------------------------------------------------------------------------------

// gluScaleImage3D as the 3D builder uses it: through 16 bits, with the modes now in effect.
int scaleImage3D(GLenum format, int wIn, int hIn, int dIn, GLenum typeIn, Span in, int wOut, int hOut, int dOut,
                 GLenum typeOut, uint8_t* out, size_t outBytes) {
  const StoreModes m = retrieveStoreModes();
  std::vector<uint16_t> before(size_t(imageSize(wIn, hIn, format, GL_UNSIGNED_SHORT)) * size_t(dIn) / 2 + 4);
  std::vector<uint16_t> after(size_t(imageSize(wOut, hOut, format, GL_UNSIGNED_SHORT)) * size_t(dOut) / 2 + 4);
  fillImage(m, wIn, hIn, dIn, format, typeIn, in, before.data(), true);
  scaleInternal3D(elementsPerGroup(format, 0), wIn, hIn, dIn, before.data(), wOut, hOut, dOut, after.data());
  emptyImage(m, wOut, hOut, dOut, format, typeOut, after.data(), out, outBytes, true);
  return 0;
}

int build3DCore(GLenum target, GLint internalFormat, GLsizei width, GLsizei height, GLsizei depth, GLsizei newW,
                GLsizei newH, GLsizei newD, GLenum format, GLenum type, GLint userLevel, GLint baseLevel,
                GLint maxLevel, const void* data) {
  int levels = std::max({computeLog(GLuint(newW)), computeLog(GLuint(newH)), computeLog(GLuint(newD))}) + userLevel;
  const StoreModes psm = retrieveStoreModes();
  bool swap = psm.unpackSwapBytes != 0;
  const int cmpts = elementsPerGroup(format, type);
  const int groupsPerLine = psm.unpackRowLength > 0 ? psm.unpackRowLength : width;
  const int elem = int(bytesPerElement(type));
  const int group = elem * cmpts;
  if (elem == 1) swap = false;
  const int rowsPerImage = psm.unpackImageHeight > 0 ? psm.unpackImageHeight : height;
  int rowSize = groupsPerLine * group;
  if (const int pad = rowSize % psm.unpackAlignment) rowSize += psm.unpackAlignment - pad;
  int imgSize = rowsPerImage * rowSize;
  const uint8_t* users = data ? static_cast<const uint8_t*>(data) + (long long)psm.unpackSkipRows * rowSize +
                                    (long long)psm.unpackSkipPixels * group + (long long)psm.unpackSkipImages * imgSize
                              : nullptr;
  const Span userSpan = clientSpan(
      users, users ? size_t((long long)(depth - 1) * imgSize + (long long)(height - 1) * rowSize + (long long)width * group) : 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
  auto size3 = [&](int w, int h, int d) { return imageSize(w, h, format, type) * d; };
  std::vector<uint8_t> srcImage, dstImage;
  auto halve = [&](const TypedImage& im, int d, int image) {
    if (isPackedType(type) || d > 1) halveTyped3D(type, cmpts, im, d, image, dstImage.data(), swap);
    else halveTyped(type, cmpts, im, dstImage.data(), swap);
  };
  int level = userLevel;
  if (width == newW && height == newH && depth == newD) {
    if (baseLevel <= level && level <= maxLevel)
      glTexImage3D(target, level, internalFormat, width, height, depth, 0, format, type, users);
    if (levels == 0) {
      restoreUnpackModes(psm, true);
      return 0;
    }
    const int nw = std::max(newW / 2, 1), nh = std::max(newH / 2, 1), nd = std::max(newD / 2, 1);
    dstImage = scratch(size3(nw, nh, nd), (long long)nh * nd);
    halve(TypedImage{userSpan, width, height, elem, group, rowSize}, depth, imgSize);
    newW = std::max(width / 2, 1);
    newH = std::max(height / 2, 1);
    newD = std::max(depth / 2, 1);
    swap = false;
    rowSize = newW * group;
    imgSize = rowSize * newH;
    std::swap(srcImage, dstImage);
    dstImage = scratch(size3(newW, newH, newD), (long long)newH * newD);
    level = userLevel + 1;
  } else {
    dstImage = scratch(size3(newW, newH, newD), (long long)newH * newD);
    scaleImage3D(format, width, height, depth, type, userSpan, newW, newH, newD, type, dstImage.data(), dstImage.size());
    swap = false;
    rowSize = newW * group;
    imgSize = rowSize * newH;
    std::swap(srcImage, dstImage);
    if (levels != 0) {
      const int nw = std::max(newW / 2, 1), nh = std::max(newH / 2, 1), nd = std::max(newD / 2, 1);
      dstImage = scratch(size3(nw, nh, nd), (long long)nh * nd);
    }
  }
  glPixelStorei(GL_UNPACK_SWAP_BYTES, GL_FALSE);
  if (baseLevel <= level && level <= maxLevel)
    glTexImage3D(target, level, internalFormat, newW, newH, newD, 0, format, type, srcImage.data());
  for (++level; level <= levels; ++level) {
    halve(TypedImage{Span{srcImage.data(), srcImage.size()}, newW, newH, elem, group, rowSize}, newD, imgSize);
    std::swap(srcImage, dstImage);
    if (newW > 1) {
      newW /= 2;
      rowSize /= 2;
    }
    if (newH > 1) {  // the image stride follows only when the height halves, as in the reference
      newH /= 2;
      imgSize = rowSize * newH;
    }
    if (newD > 1) newD /= 2;
    if (baseLevel <= level && level <= maxLevel)
      glTexImage3D(target, level, internalFormat, newW, newH, newD, 0, format, type, srcImage.data());
  }
  restoreUnpackModes(psm, true);
  return 0;
}

template <class F>
GLint guarded(F&& f) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    return GLU_OUT_OF_MEMORY;
  } catch (const std::length_error&) {
    return GLU_OUT_OF_MEMORY;
  }
}

}  // namespace

extern "C" {

GLAPI GLint GLAPIENTRY gluScaleImage(GLenum format, GLsizei wIn, GLsizei hIn, GLenum typeIn, const void* dataIn,
                                     GLsizei wOut, GLsizei hOut, GLenum typeOut, GLvoid* dataOut) {
  if (wIn == 0 || hIn == 0 || wOut == 0 || hOut == 0) return 0;
  if (wIn < 0 || hIn < 0 || wOut < 0 || hOut < 0) return GLU_INVALID_VALUE;
  if (!legalFormat(format) || !legalType(typeIn) || !legalType(typeOut)) return GLU_INVALID_ENUM;
  if (!packedTypeMatches(format, typeIn) || !packedTypeMatches(format, typeOut)) return GLU_INVALID_OPERATION;
  return guarded([&]() -> GLint {
    std::vector<uint16_t> before(size_t(imageSize(wIn, hIn, format, GL_UNSIGNED_SHORT)) / 2 + 4);
    std::vector<uint16_t> after(size_t(imageSize(wOut, hOut, format, GL_UNSIGNED_SHORT)) / 2 + 4);
    const StoreModes m = retrieveStoreModes();
    const long long inBytes = clientExtent(m.unpackAlignment, m.unpackRowLength, m.unpackSkipRows, m.unpackSkipPixels,
                                           0, 0, wIn, hIn, 1, format, typeIn, false);
    const long long outBytes = clientExtent(m.packAlignment, m.packRowLength, m.packSkipRows, m.packSkipPixels, 0, 0,
                                            wOut, hOut, 1, format, typeOut, false);
    fillImage(m, wIn, hIn, 1, format, typeIn, clientSpan(dataIn, dataIn ? size_t(inBytes) : 0), before.data(), false);
    scaleInternal(elementsPerGroup(format, 0), wIn, hIn, before.data(), wOut, hOut, after.data());
    if (dataOut)
      emptyImage(m, wOut, hOut, 1, format, typeOut, after.data(), static_cast<uint8_t*>(dataOut), size_t(outBytes), false);
    return 0;
  });
}

GLAPI GLint GLAPIENTRY gluBuild1DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLenum format,
                                              GLenum type, GLint level, GLint base, GLint max, const void* data) {
  if (int rc = checkMipmapArgs(format, type)) return rc;
  if (width < 1) return GLU_INVALID_VALUE;
  const int levels = computeLog(GLuint(width)) + level;
  if (!isLegalLevels(level, base, max, levels)) return GLU_INVALID_VALUE;
  return guarded([&] { return build16Core(1, target, internalFormat, width, 1, width, 1, format, type, level, base, max, data); });
}

GLAPI GLint GLAPIENTRY gluBuild1DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLenum format, GLenum type,
                                         const void* data) {
  if (int rc = checkMipmapArgs(format, type)) return rc;
  if (width < 1) return GLU_INVALID_VALUE;
  GLint w2 = 1, dummy = 1;
  closestFit(target, width, 1, internalFormat, format, type, &w2, &dummy);
  const int levels = computeLog(GLuint(w2));
  return guarded([&] { return build16Core(1, target, internalFormat, width, 1, w2, 1, format, type, 0, 0, levels, data); });
}

GLAPI GLint GLAPIENTRY gluBuild2DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                              GLenum format, GLenum type, GLint level, GLint base, GLint max,
                                              const void* data) {
  if (int rc = checkMipmapArgs(format, type)) return rc;
  if (width < 1 || height < 1) return GLU_INVALID_VALUE;
  const int levels = std::max(computeLog(GLuint(width)), computeLog(GLuint(height))) + level;
  if (!isLegalLevels(level, base, max, levels)) return GLU_INVALID_VALUE;
  return guarded([&] {
    return build2DCore(target, internalFormat, width, height, width, height, format, type, level, base, max, data);
  });
}

GLAPI GLint GLAPIENTRY gluBuild2DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                         GLenum format, GLenum type, const void* data) {
  if (int rc = checkMipmapArgs(format, type)) return rc;
  if (width < 1 || height < 1) return GLU_INVALID_VALUE;
  GLint w2 = 1, h2 = 1;
  closestFit(target, width, height, internalFormat, format, type, &w2, &h2);
  const int levels = std::max(computeLog(GLuint(w2)), computeLog(GLuint(h2)));
  return guarded([&] {
    return build2DCore(target, internalFormat, width, height, w2, h2, format, type, 0, 0, levels, data);
  });
}

GLAPI GLint GLAPIENTRY gluBuild3DMipmapLevels(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                              GLsizei depth, GLenum format, GLenum type, GLint level, GLint base,
                                              GLint max, const void* data) {
  if (int rc = checkMipmapArgs(format, type)) return rc;
  if (width < 1 || height < 1 || depth < 1) return GLU_INVALID_VALUE;
  if (type == GL_BITMAP) return GLU_INVALID_ENUM;
  const int levels =
      std::max({computeLog(GLuint(width)), computeLog(GLuint(height)), computeLog(GLuint(depth))}) + level;
  if (!isLegalLevels(level, base, max, levels)) return GLU_INVALID_VALUE;
  return guarded([&] {
    return build3DCore(target, internalFormat, width, height, depth, width, height, depth, format, type, level, base,
                       max, data);
  });
}

GLAPI GLint GLAPIENTRY gluBuild3DMipmaps(GLenum target, GLint internalFormat, GLsizei width, GLsizei height,
                                         GLsizei depth, GLenum format, GLenum type, const void* data) {
  if (int rc = checkMipmapArgs(format, type)) return rc;
  if (width < 1 || height < 1 || depth < 1) return GLU_INVALID_VALUE;
  if (type == GL_BITMAP) return GLU_INVALID_ENUM;
  GLint w2 = 1, h2 = 1, d2 = 1;
  closestFit3D(width, height, depth, internalFormat, format, type, &w2, &h2, &d2);
  const int levels = std::max({computeLog(GLuint(w2)), computeLog(GLuint(h2)), computeLog(GLuint(d2))});
  return guarded([&] {
    return build3DCore(target, internalFormat, width, height, depth, w2, h2, d2, format, type, 0, 0, levels, data);
  });
}

// GLU 1.3 §2.2: true if extName is one of the space-separated words of extString.
GLAPI GLboolean GLAPIENTRY gluCheckExtension(const GLubyte* extName, const GLubyte* extString) {
  if (!extName || !extString) return GL_FALSE;
  const char* s = reinterpret_cast<const char*>(extString);
  const char* name = reinterpret_cast<const char*>(extName);
  const size_t n = std::strlen(name);
  if (n == 0) return GL_FALSE;
  while (*s) {
    while (*s == ' ') ++s;
    const char* e = s;
    while (*e && *e != ' ') ++e;
    if (size_t(e - s) == n && std::strncmp(s, name, n) == 0) return GL_TRUE;
    s = e;
  }
  return GL_FALSE;
}

}  // extern "C"
