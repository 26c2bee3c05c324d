// src/state/api_texture_image.cpp — texture images (GL 1.5 §3.8.1–3.8.3, §6.1.4):
// glTexImage1D/2D/3D, glTexSubImage1D/2D/3D, glCopyTexImage1D/2D, glCopyTexSubImage1D/2D/3D,
// glGetTexImage, glGetTexLevelParameter{i,f}v and the GL 1.3 compressed entry points (no
// specific compressed format is supported: NUM_COMPRESSED_TEXTURE_FORMATS is 0, and the
// generic COMPRESSED_* internal formats are stored uncompressed, as §3.8.1 allows).
// Errors and their order follow the reference (Mesa's texture_error_check), probed on OSMesa.
#include <GL/glext.h>

#include <algorithm>
#include <cstring>
#include <new>

#include "raster/Numeric.h"
#include "state/Context.h"
#include "state/TextureApi.h"
#include "texture/GenerateMipmap.h"
#include "texture/Unpack.h"
#include "texture/UnpackColorMap.h"

using namespace gl_compat;

namespace {

// ---- the reference's size limit, for proxies and GL_OUT_OF_MEMORY ---------------------------
// llvmpipe accepts a texture when its full mip chain (or level 0 alone when the object's
// MIN_FILTER needs no mipmaps), laid out with rows of align(w, 4) texels padded to 64 bytes
// and align(h, 4) rows (1 row for 1D), fits in 2^31 bytes. Measured: RGBA8 cubes up to 772^3,
// 2048x2048x112, L8 1216^3 — the model below reproduces all twelve probed maxima.
int referenceBytesPerTexel(GLint internalFormat) {
  switch (GLenum(internalFormat)) {
    case 1: case GL_LUMINANCE: case GL_LUMINANCE4: case GL_LUMINANCE8: case GL_ALPHA: case GL_ALPHA4:
    case GL_ALPHA8: case GL_INTENSITY: case GL_INTENSITY4: case GL_INTENSITY8: case GL_R3_G3_B2:
    case GL_COMPRESSED_ALPHA: case GL_COMPRESSED_INTENSITY: case GL_COMPRESSED_LUMINANCE:
    case GL_COMPRESSED_LUMINANCE_ALPHA: case GL_COMPRESSED_RGB: case GL_COMPRESSED_RGBA:
      return 1;
    case GL_LUMINANCE12: case GL_LUMINANCE16: case GL_ALPHA12: case GL_ALPHA16: case GL_INTENSITY12:
    case GL_INTENSITY16: case 2: case GL_LUMINANCE_ALPHA: case GL_LUMINANCE4_ALPHA4: case GL_LUMINANCE6_ALPHA2:
    case GL_LUMINANCE8_ALPHA8: case GL_RGBA4: case GL_RGBA2: case GL_RGB5_A1: case GL_RGB5: case GL_RGB4:
    case GL_DEPTH_COMPONENT16:
      return 2;
    case GL_RGB12: case GL_RGB16: case GL_RGBA12: case GL_RGBA16: return 8;
    default: return 4;
  }
}

// A cube map holds six faces of the chain (`layers` = 6: the reference lays them out as six
// layers of one resource).
bool referenceFits(int dims, int w, int h, int d, GLint internalFormat, bool singleLevel, int layers = 1) {
  const uint64_t bpp = uint64_t(referenceBytesPerTexel(internalFormat));
  auto al = [](uint64_t x, uint64_t a) { return (x + a - 1) / a * a; };
  uint64_t total = 0;
  uint64_t W = uint64_t(std::max(w, 1)), H = uint64_t(std::max(h, 1)), D = uint64_t(std::max(d, 1));
  for (;;) {
    const uint64_t row = al(al(W, 4) * bpp, 64);
    total += row * (dims == 1 ? 1 : al(H, 4)) * D * uint64_t(layers);
    if (total > (1ull << 31)) return false;
    if (singleLevel || (W == 1 && H == 1 && D == 1)) break;
    W = std::max<uint64_t>(1, W / 2);
    H = std::max<uint64_t>(1, H / 2);
    D = std::max<uint64_t>(1, D / 2);
  }
  return true;
}

// MAP_COLOR applies to texture images too (§3.8.1, texture/UnpackColorMap.h): the R, G, B, A
// maps in a row, or null when it is off.
const PixelMapTable* uploadColorMaps(const Context& c) {
  return c.st.pixelMode.mapColor ? &c.st.pixelMaps.maps[kMapRtoR] : nullptr;
}

bool needsMipmaps(GLenum minFilter) { return minFilter != GL_NEAREST && minFilter != GL_LINEAR; }

// ---- format / type checks (Mesa's _mesa_error_check_format_and_type) ------------------------
// GL_NO_ERROR, GL_INVALID_ENUM or GL_INVALID_OPERATION for a client format/type pair.
GLenum checkFormatType(GLenum format, GLenum type) {
  const bool knownFormat = formatComponents(format) > 0 || format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX;
  if (!knownFormat) return GL_INVALID_ENUM;
  if (type == GL_BITMAP) return format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX ? GL_NO_ERROR : GL_INVALID_ENUM;
  if (!isPixelType(type)) return GL_INVALID_ENUM;
  if (!packedTypeMatchesFormat(format, type)) return GL_INVALID_OPERATION;
  if (format == GL_DEPTH_COMPONENT && isPackedType(type)) return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

// Client format against the image's format: depth data only for depth images and back;
// stencil never (§3.8.1). COLOR_INDEX uploads go through pixel maps: not implemented.
GLenum checkFormatAgainstImage(Context& c, GLenum format, GLenum type, bool depthImage) {
  if (format == GL_STENCIL_INDEX) return GL_INVALID_OPERATION;
  if (format == GL_COLOR_INDEX) {
    (void)type;
    reportMissingOnce("texture uploads from GL_COLOR_INDEX data");
    (void)c;
    return GL_INVALID_OPERATION;
  }
  if ((format == GL_DEPTH_COMPONENT) != depthImage) return GL_INVALID_OPERATION;
  return GL_NO_ERROR;
}

// Legal sizes for a level (§3.8.1): border in {0, 1}; w - 2b in [0, max >> level]; 1D
// height and 1D/2D depth are 1.
bool legalDimensions(int dims, int level, int w, int h, int d, int border) {
  int maxSize = (dims == 3 ? kMax3DTextureSize : kMaxTextureSize) >> level;
  auto ok = [&](int s) { return s >= 2 * border && s - 2 * border <= maxSize; };
  if (!ok(w)) return false;
  if (dims >= 2 && !ok(h)) return false;
  if (dims == 3 && !ok(d)) return false;
  return true;
}

// Defines the image `dst` (a level of an object): allocates (GL_OUT_OF_MEMORY leaves everything
// as it was).
bool defineImage(Context& c, TexImage& dst, const InternalFormat& fmt, int w, int h, int d) {
  TexImage img;
  img.internalFormat = fmt.reported;
  img.fmt = fmt;
  img.width = w;
  img.height = h;
  img.depth = d;
  try {
    clearImage(img);
  } catch (const std::bad_alloc&) {
    c.recordError(GL_OUT_OF_MEMORY);
    return false;
  }
  dst = std::move(img);
  return true;
}

// GL_GENERATE_MIPMAP (§3.8.8): a change to the base level rebuilds the levels below it (of that
// face only, for a cube map).
void noteGenerateMipmap(Context& c, const ImageTarget& t, int level) {
  const SamplerParams& sp = t.obj->sampler;
  if (sp.generateMipmap && level == sp.baseLevel && sp.baseLevel < sp.maxLevel)
    if (!generateMipmaps(*t.obj, t.face, c.profile == GL_COMPAT_PROFILE_LLVMPIPE)) c.recordError(GL_OUT_OF_MEMORY);
}

// Cube map faces are square (§3.8.1: "width and height must be equal").
bool squareIfCube(const ImageTarget& t, int width, int height) { return !t.cube || width == height; }

void texImage(int dims, GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
              GLsizei depth, GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const ImageTarget t = imageTarget(*ctx, target, dims);
  TextureObject* obj = t.obj;
  const bool proxy = t.proxy;
  if (!obj) return ctx->recordError(GL_INVALID_ENUM);
  if (level < 0 || level >= maxLevels(dims)) return ctx->recordError(GL_INVALID_VALUE);
  if (border != 0 && border != 1) return ctx->recordError(GL_INVALID_VALUE);
  if (width < 0 || height < 0 || depth < 0) return ctx->recordError(GL_INVALID_VALUE);
  // A non-square face is an error; a non-square cube proxy is only "does not fit" (probed).
  if (!proxy && !squareIfCube(t, width, height)) return ctx->recordError(GL_INVALID_VALUE);
  if (GLenum e = checkFormatType(format, type)) return ctx->recordError(e);
  InternalFormat fmt;
  if (!lookupInternalFormat(internalFormat, &fmt)) return ctx->recordError(GL_INVALID_VALUE);
  if (fmt.isDepth() && dims == 3) return ctx->recordError(GL_INVALID_OPERATION);  // GL 1.4: 1D and 2D only
  if (GLenum e = checkFormatAgainstImage(*ctx, format, type, fmt.isDepth())) return ctx->recordError(e);
  const int b = border;
  const bool sizeOk = legalDimensions(dims, level, width, height, depth, b) && squareIfCube(t, width, height);
  const int w = width - 2 * b, h = dims >= 2 ? height - 2 * b : 1, d = dims == 3 ? depth - 2 * b : 1;
  const bool fits = sizeOk && referenceFits(dims, w, h, d, internalFormat,
                                            level == 0 && !needsMipmaps(obj->sampler.minFilter), t.cube ? 6 : 1);
  if (proxy) {
    // A proxy that would not fit clears the proxy level's state; nothing is an error (§3.8.1).
    TexImage img;
    if (sizeOk && fits) {
      img.internalFormat = fmt.reported;
      img.fmt = fmt;
      img.width = w;
      img.height = h;
      img.depth = d;
    }
    t.image(level) = std::move(img);
    return;
  }
  if (!sizeOk) return ctx->recordError(GL_INVALID_VALUE);
  if (!fits) return ctx->recordError(GL_OUT_OF_MEMORY);
  if (!defineImage(*ctx, t.image(level), fmt, w, h, d)) return;
  if (pixels && w > 0 && h > 0 && d > 0) {
    // The border texels are skipped: the reference drops them (SPEC_NOTES 0).
    PixelStoreModes m = ctx->st.unpack;
    if (b) {
      if (m.rowLength <= 0) m.rowLength = width;
      if (dims == 3 && m.imageHeight <= 0) m.imageHeight = height;
      m.skipPixels += b;
      if (dims >= 2) m.skipRows += b;
      if (dims == 3) m.skipImages += b;
    }
    unpackImageMapped(m, ctx->st.tex.transfer, uploadColorMaps(*ctx), format, type, pixels, w, h, d, t.image(level),
                      0, 0, 0, dims == 3);
  }
  noteGenerateMipmap(*ctx, t, level);
  ctx->markDirty(kDirtyTexture);
}

// The checks shared by glTexSubImage* and glCopyTexSubImage*: the target of the image to
// change, or a null object with the error recorded.
ImageTarget subImageTarget(Context& c, int dims, GLenum target, GLint level) {
  ImageTarget t = imageTarget(c, target, dims);
  if (!t.obj || t.proxy) return c.recordError(GL_INVALID_ENUM), ImageTarget{};
  if (level < 0 || level >= maxLevels(dims)) return c.recordError(GL_INVALID_VALUE), ImageTarget{};
  return t;
}

bool subRegionOk(const TexImage& img, int dims, int x, int y, int z, int w, int h, int d) {
  auto in = [](long long o, long long s, long long size) { return o >= 0 && o + s <= size; };
  if (!in(x, w, img.width)) return false;
  if (dims >= 2 && !in(y, h, img.height)) return false;
  if (dims == 3 && !in(z, d, img.depth)) return false;
  return true;
}

void texSubImage(int dims, GLenum target, GLint level, GLint x, GLint y, GLint z, GLsizei w, GLsizei h, GLsizei d,
                 GLenum format, GLenum type, const GLvoid* pixels) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const ImageTarget t = subImageTarget(*ctx, dims, target, level);
  if (!t.obj) return;
  TexImage* img = &t.image(level);
  if (GLenum e = checkFormatType(format, type)) return ctx->recordError(e);
  if (!img->fmt.base) return ctx->recordError(GL_INVALID_OPERATION);  // no image at this level
  if (w < 0 || h < 0 || d < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!subRegionOk(*img, dims, x, y, z, w, h, d)) return ctx->recordError(GL_INVALID_VALUE);
  if (GLenum e = checkFormatAgainstImage(*ctx, format, type, img->fmt.isDepth())) return ctx->recordError(e);
  if (!pixels || w == 0 || h == 0 || d == 0) return;
  unpackImageMapped(ctx->st.unpack, ctx->st.tex.transfer, uploadColorMaps(*ctx), format, type, pixels, w,
                    dims >= 2 ? h : 1, dims == 3 ? d : 1, *img, x, dims >= 2 ? y : 0, dims == 3 ? z : 0, dims == 3);
  noteGenerateMipmap(*ctx, t, level);
  ctx->markDirty(kDirtyTexture);
}

// ---- copies from the framebuffer -----------------------------------------------------------

// Reads the w x h rectangle at (x, y) of the colour (or depth) buffer into an RGBA8 (or
// float) array, row 0 at the bottom; pixels outside the framebuffer read 0 (undefined, §4.3.2).
// Calls f(out index, framebuffer index) for each pixel of the rectangle inside the framebuffer.
template <class F>
void forEachInside(const Framebuffer& fb, int x, int y, int w, int h, F f) {
  for (int j = 0; j < h; ++j) {
    const long long fy = (long long)y + j;
    if (fy < 0 || fy >= fb.height) continue;
    for (int i = 0; i < w; ++i) {
      const long long fx = (long long)x + i;
      if (fx < 0 || fx >= fb.width) continue;
      f(size_t(j) * size_t(w) + size_t(i), size_t(fy) * size_t(fb.width) + size_t(fx));
    }
  }
}

std::vector<uint8_t> readColorRect(const Framebuffer& fb, int x, int y, int w, int h) {
  std::vector<uint8_t> out(size_t(w) * size_t(h) * 4, 0);
  forEachInside(fb, x, y, w, h, [&](size_t o, size_t idx) { std::memcpy(&out[o * 4], &fb.color[idx], 4); });
  return out;
}

std::vector<float> readDepthRect(const Framebuffer& fb, int x, int y, int w, int h) {
  std::vector<float> out(size_t(w) * size_t(h), 0.0f);
  const double m = double(fb.depthMax());
  forEachInside(fb, x, y, w, h, [&](size_t o, size_t idx) {
    const uint32_t z = fb.depthBits == 16 ? fb.depth16[idx] : fb.depth32[idx];
    out[o] = float(double(z) / m);
  });
  return out;
}

// Copies the framebuffer rectangle into img at (x0, y0, z0), through the unpack path with
// default store modes (so pixel transfer applies, §3.8.2).
void copyRect(Context& c, TexImage& img, int fx, int fy, int w, int h, int x0, int y0, int z0) {
  PixelStoreModes m;
  m.alignment = 1;
  if (img.fmt.isDepth()) {
    const std::vector<float> src = readDepthRect(c.fb, fx, fy, w, h);
    unpackImage(m, c.st.tex.transfer, GL_DEPTH_COMPONENT, GL_FLOAT, src.data(), w, h, 1, img, x0, y0, z0, false);
  } else {
    const std::vector<uint8_t> src = readColorRect(c.fb, fx, fy, w, h);
    unpackImageMapped(m, c.st.tex.transfer, uploadColorMaps(c), GL_RGBA, GL_UNSIGNED_BYTE, src.data(), w, h, 1, img,
                      x0, y0, z0, false);
  }
}

// The read buffer must exist: NONE has none; depth copies need a depth buffer.
bool copySourceOk(Context& c, bool depth) {
  if (depth ? c.fb.depthBits == 0 : c.st.readBuffer == GL_NONE) return c.recordError(GL_INVALID_OPERATION), false;
  return true;
}

void copyTexImage(int dims, GLenum target, GLint level, GLenum internalFormat, GLint x, GLint y, GLsizei width,
                  GLsizei height, GLint border) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const ImageTarget t = imageTarget(*ctx, target, dims);
  TextureObject* obj = t.obj;
  if (!obj || t.proxy || dims == 3) return ctx->recordError(GL_INVALID_ENUM);
  if (level < 0 || level >= maxLevels(dims)) return ctx->recordError(GL_INVALID_VALUE);
  if (border != 0 && border != 1) return ctx->recordError(GL_INVALID_VALUE);
  if (width < 0 || height < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!squareIfCube(t, width, height)) return ctx->recordError(GL_INVALID_VALUE);
  InternalFormat fmt;
  // 1..4 are not accepted by glCopyTexImage (§3.8.2 names only the symbolic formats); the
  // reference reports a bad copy format as GL_INVALID_ENUM (probed with 4 and 7), not VALUE.
  if ((internalFormat >= 1 && internalFormat <= 4) || !lookupInternalFormat(GLint(internalFormat), &fmt))
    return ctx->recordError(GL_INVALID_ENUM);
  if (!copySourceOk(*ctx, fmt.isDepth())) return;
  const int b = border;
  if (!legalDimensions(dims, level, width, height, 1, b)) return ctx->recordError(GL_INVALID_VALUE);
  const int w = width - 2 * b, h = dims == 2 ? height - 2 * b : 1;
  if (!referenceFits(dims, w, h, 1, GLint(internalFormat), level == 0 && !needsMipmaps(obj->sampler.minFilter),
                     t.cube ? 6 : 1))
    return ctx->recordError(GL_OUT_OF_MEMORY);
  if (!defineImage(*ctx, t.image(level), fmt, w, h, 1)) return;
  // The border pixels of the rectangle are dropped with the border (SPEC_NOTES 0).
  if (w > 0 && h > 0) copyRect(*ctx, t.image(level), x + b, dims == 2 ? y + b : y, w, h, 0, 0, 0);
  noteGenerateMipmap(*ctx, t, level);
  ctx->markDirty(kDirtyTexture);
}

void copyTexSubImage(int dims, GLenum target, GLint level, GLint xoff, GLint yoff, GLint zoff, GLint x, GLint y,
                     GLsizei w, GLsizei h) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const ImageTarget t = subImageTarget(*ctx, dims, target, level);
  if (!t.obj) return;
  TexImage* img = &t.image(level);
  if (!img->fmt.base) return ctx->recordError(GL_INVALID_OPERATION);
  if (w < 0 || h < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!subRegionOk(*img, dims, xoff, yoff, zoff, w, dims >= 2 ? h : 1, 1)) return ctx->recordError(GL_INVALID_VALUE);
  if (!copySourceOk(*ctx, img->fmt.isDepth())) return;
  if (w == 0 || h == 0) return;
  copyRect(*ctx, *img, x, y, w, dims >= 2 ? h : 1, xoff, dims >= 2 ? yoff : 0, dims == 3 ? zoff : 0);
  noteGenerateMipmap(*ctx, t, level);
  ctx->markDirty(kDirtyTexture);
}

// ---- queries -----------------------------------------------------------------------------

bool levelParameter(GLenum target, GLint level, GLenum pname, double* out) {
  Context* ctx = Context::current();
  if (!ctx) return false;
  if (ctx->insideBeginEnd()) return ctx->recordError(GL_INVALID_OPERATION), false;
  bool proxy = false;
  const int dims = imageTargetDims(target, &proxy);
  if (!dims) return ctx->recordError(GL_INVALID_ENUM), false;
  if (level < 0 || level >= maxLevels(dims)) return ctx->recordError(GL_INVALID_VALUE), false;
  const TexImage& img = imageTarget(*ctx, target, dims).image(level);
  const InternalFormat& f = img.fmt;
  auto colorBits = [&](int c) { return f.bits[c]; };
  switch (pname) {
    case GL_TEXTURE_WIDTH: *out = img.width; return true;
    case GL_TEXTURE_HEIGHT: *out = img.height; return true;
    case GL_TEXTURE_DEPTH: *out = img.depth; return true;
    case GL_TEXTURE_INTERNAL_FORMAT: *out = img.internalFormat; return true;
    case GL_TEXTURE_BORDER: *out = 0; return true;  // the border is stripped (SPEC_NOTES 0)
    case GL_TEXTURE_RED_SIZE: *out = f.base == GL_RGB || f.base == GL_RGBA ? colorBits(0) : 0; return true;
    case GL_TEXTURE_GREEN_SIZE: *out = f.base == GL_RGB || f.base == GL_RGBA ? colorBits(1) : 0; return true;
    case GL_TEXTURE_BLUE_SIZE: *out = f.base == GL_RGB || f.base == GL_RGBA ? colorBits(2) : 0; return true;
    case GL_TEXTURE_ALPHA_SIZE: *out = colorBits(3); return true;
    case GL_TEXTURE_LUMINANCE_SIZE:
      *out = f.base == GL_LUMINANCE || f.base == GL_LUMINANCE_ALPHA ? colorBits(0) : 0;
      return true;
    case GL_TEXTURE_INTENSITY_SIZE: *out = f.base == GL_INTENSITY ? colorBits(0) : 0; return true;
    case GL_TEXTURE_DEPTH_SIZE: *out = f.depthBits; return true;
    case GL_TEXTURE_COMPRESSED: *out = 0; return true;
    case GL_TEXTURE_COMPRESSED_IMAGE_SIZE:  // no image is ever compressed
      return ctx->recordError(GL_INVALID_OPERATION), false;
    default: return ctx->recordError(GL_INVALID_ENUM), false;
  }
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glTexImage1D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLint border,
                                   GLenum format, GLenum type, const GLvoid* pixels) {
  texImage(1, target, level, internalFormat, width, 1, 1, border, format, type, pixels);
}
GLAPI void GLAPIENTRY glTexImage2D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                                   GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  texImage(2, target, level, internalFormat, width, height, 1, border, format, type, pixels);
}
GLAPI void GLAPIENTRY glTexImage3D(GLenum target, GLint level, GLint internalFormat, GLsizei width, GLsizei height,
                                   GLsizei depth, GLint border, GLenum format, GLenum type, const GLvoid* pixels) {
  texImage(3, target, level, internalFormat, width, height, depth, border, format, type, pixels);
}

GLAPI void GLAPIENTRY glTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLsizei width, GLenum format,
                                      GLenum type, const GLvoid* pixels) {
  texSubImage(1, target, level, xoffset, 0, 0, width, 1, 1, format, type, pixels);
}
GLAPI void GLAPIENTRY glTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLsizei width,
                                      GLsizei height, GLenum format, GLenum type, const GLvoid* pixels) {
  texSubImage(2, target, level, xoffset, yoffset, 0, width, height, 1, format, type, pixels);
}
GLAPI void GLAPIENTRY glTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                                      GLsizei width, GLsizei height, GLsizei depth, GLenum format, GLenum type,
                                      const GLvoid* pixels) {
  texSubImage(3, target, level, xoffset, yoffset, zoffset, width, height, depth, format, type, pixels);
}

GLAPI void GLAPIENTRY glCopyTexImage1D(GLenum target, GLint level, GLenum internalFormat, GLint x, GLint y,
                                       GLsizei width, GLint border) {
  copyTexImage(1, target, level, internalFormat, x, y, width, 1, border);
}
GLAPI void GLAPIENTRY glCopyTexImage2D(GLenum target, GLint level, GLenum internalFormat, GLint x, GLint y,
                                       GLsizei width, GLsizei height, GLint border) {
  copyTexImage(2, target, level, internalFormat, x, y, width, height, border);
}
GLAPI void GLAPIENTRY glCopyTexSubImage1D(GLenum target, GLint level, GLint xoffset, GLint x, GLint y, GLsizei width) {
  copyTexSubImage(1, target, level, xoffset, 0, 0, x, y, width, 1);
}
GLAPI void GLAPIENTRY glCopyTexSubImage2D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint x, GLint y,
                                          GLsizei width, GLsizei height) {
  copyTexSubImage(2, target, level, xoffset, yoffset, 0, x, y, width, height);
}
GLAPI void GLAPIENTRY glCopyTexSubImage3D(GLenum target, GLint level, GLint xoffset, GLint yoffset, GLint zoffset,
                                          GLint x, GLint y, GLsizei width, GLsizei height) {
  copyTexSubImage(3, target, level, xoffset, yoffset, zoffset, x, y, width, height);
}

GLAPI void GLAPIENTRY glGetTexImage(GLenum target, GLint level, GLenum format, GLenum type, GLvoid* pixels) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  bool proxy = false;
  const int dims = imageTargetDims(target, &proxy);
  if (!dims || proxy) return ctx->recordError(GL_INVALID_ENUM);
  if (level < 0 || level >= maxLevels(dims)) return ctx->recordError(GL_INVALID_VALUE);
  if (GLenum e = checkFormatType(format, type)) return ctx->recordError(e);
  if (format == GL_COLOR_INDEX || format == GL_STENCIL_INDEX || type == GL_BITMAP)
    return ctx->recordError(GL_INVALID_OPERATION);
  const TexImage& img = imageTarget(*ctx, target, dims).image(level);
  if (img.fmt.base && (format == GL_DEPTH_COMPONENT) != img.fmt.isDepth()) return ctx->recordError(GL_INVALID_OPERATION);
  if (!pixels || !img.defined()) return;
  packImage(ctx->st.pack, img, format, type, pixels, dims == 3);
}

GLAPI void GLAPIENTRY glGetTexLevelParameteriv(GLenum target, GLint level, GLenum pname, GLint* params) {
  double v;
  if (params && levelParameter(target, level, pname, &v)) params[0] = GLint(v);
}
GLAPI void GLAPIENTRY glGetTexLevelParameterfv(GLenum target, GLint level, GLenum pname, GLfloat* params) {
  double v;
  if (params && levelParameter(target, level, pname, &v)) params[0] = float(v);
}

// ---- GL 1.3 compressed textures: no specific compressed format is supported -------------------

GLAPI void GLAPIENTRY glCompressedTexImage1D(GLenum target, GLint level, GLenum, GLsizei, GLint, GLsizei,
                                             const GLvoid*) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  bool proxy;
  if (imageTargetDims(target, &proxy) != 1) return ctx->recordError(GL_INVALID_ENUM);
  if (level < 0 || level >= kMaxTextureLevels) return ctx->recordError(GL_INVALID_VALUE);
  ctx->recordError(GL_INVALID_ENUM);  // internalformat: not a supported compressed format
}
GLAPI void GLAPIENTRY glCompressedTexImage2D(GLenum target, GLint level, GLenum, GLsizei, GLsizei, GLint, GLsizei,
                                             const GLvoid*) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  bool proxy;
  if (imageTargetDims(target, &proxy) != 2) return ctx->recordError(GL_INVALID_ENUM);
  if (level < 0 || level >= kMaxTextureLevels) return ctx->recordError(GL_INVALID_VALUE);
  ctx->recordError(GL_INVALID_ENUM);
}
GLAPI void GLAPIENTRY glCompressedTexImage3D(GLenum target, GLint level, GLenum, GLsizei, GLsizei, GLsizei, GLint,
                                             GLsizei, const GLvoid*) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  bool proxy;
  if (imageTargetDims(target, &proxy) != 3) return ctx->recordError(GL_INVALID_ENUM);
  if (level < 0 || level >= kMax3DTextureLevels) return ctx->recordError(GL_INVALID_VALUE);
  ctx->recordError(GL_INVALID_ENUM);
}

namespace {
void compressedSubImage(int dims, GLenum target, GLint level) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  bool proxy;
  if (imageTargetDims(target, &proxy) != dims || proxy) return ctx->recordError(GL_INVALID_ENUM);
  if (level < 0 || level >= maxLevels(dims)) return ctx->recordError(GL_INVALID_VALUE);
  ctx->recordError(GL_INVALID_ENUM);  // format: not a supported compressed format
}
}  // namespace

GLAPI void GLAPIENTRY glCompressedTexSubImage1D(GLenum target, GLint level, GLint, GLsizei, GLenum, GLsizei,
                                                const GLvoid*) {
  compressedSubImage(1, target, level);
}
GLAPI void GLAPIENTRY glCompressedTexSubImage2D(GLenum target, GLint level, GLint, GLint, GLsizei, GLsizei, GLenum,
                                                GLsizei, const GLvoid*) {
  compressedSubImage(2, target, level);
}
GLAPI void GLAPIENTRY glCompressedTexSubImage3D(GLenum target, GLint level, GLint, GLint, GLint, GLsizei, GLsizei,
                                                GLsizei, GLenum, GLsizei, const GLvoid*) {
  compressedSubImage(3, target, level);
}

GLAPI void GLAPIENTRY glGetCompressedTexImage(GLenum target, GLint level, GLvoid*) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  bool proxy;
  const int dims = imageTargetDims(target, &proxy);
  if (!dims || proxy) return ctx->recordError(GL_INVALID_ENUM);
  if (level < 0 || level >= maxLevels(dims)) return ctx->recordError(GL_INVALID_VALUE);
  ctx->recordError(GL_INVALID_OPERATION);  // the image is not compressed (§6.1.4)
}

}  // extern "C"
