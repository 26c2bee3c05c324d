// src/glu/GluMipmap.h — what the GLU mipmap files (GluMipmap*.cpp) share: the client
// format/type facts of SGI's GLU, its pixel-store snapshot, the packed-pixel extract/shove
// rules, the 16-bit working images (gluScaleImage, 1D, bitmap and 3D rescaling) and the typed
// box filters. Byte-exact with SGI's GLU as Debian ships it (SPEC_NOTES 4.1): every float
// and double step, every truncating conversion (x86-64 semantics, written out explicitly so
// no C++ undefined behaviour is involved) and the summation order are the reference's.
// Reads of client or scratch memory go through bounds-checked spans: where the reference
// would read past a buffer (it does in a few corner cases), we read zeros instead.
#pragma once
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gl_compat::glu {

// The pixel-store state GLU snapshots with glGetIntegerv before it works.
struct StoreModes {
  GLint packAlignment = 4, packRowLength = 0, packSkipRows = 0, packSkipPixels = 0, packLsbFirst = 0,
        packSwapBytes = 0, packSkipImages = 0, packImageHeight = 0;
  GLint unpackAlignment = 4, unpackRowLength = 0, unpackSkipRows = 0, unpackSkipPixels = 0,
        unpackLsbFirst = 0, unpackSwapBytes = 0, unpackSkipImages = 0, unpackImageHeight = 0;
};
StoreModes retrieveStoreModes();                      // reads the current context
void restoreUnpackModes(const StoreModes& m, bool threeD);  // puts the client's UNPACK_* back

// A read-only byte range; reads outside it return zero bytes.
struct Span {
  const uint8_t* p = nullptr;
  size_t n = 0;
  void read(ptrdiff_t off, void* out, size_t bytes) const;
  uint8_t u8(ptrdiff_t off) const { uint8_t v; read(off, &v, 1); return v; }
  uint16_t u16(ptrdiff_t off) const { uint16_t v; read(off, &v, 2); return v; }
  uint32_t u32(ptrdiff_t off) const { uint32_t v; read(off, &v, 4); return v; }
};
// The span of `bytes` client bytes at `data` (client memory the caller promises is readable).
inline Span clientSpan(const void* data, size_t bytes) { return Span{static_cast<const uint8_t*>(data), bytes}; }

// ---- format / type facts (mipmap.c's legalFormat, legalType, elements_per_group ...) -------
bool legalFormat(GLenum format);
bool legalType(GLenum type);
bool isPackedType(GLenum type);
bool packedTypeMatches(GLenum format, GLenum type);  // GLU's own table: 3_3_2/5_6_5 need RGB
int elementsPerGroup(GLenum format, GLenum type);    // 1 for packed types
double bytesPerElement(GLenum type);                 // 1/8 for BITMAP
bool isIndexFormat(GLenum format);
// image_size(): bytes of a tight w x h image (int arithmetic as GLU does it).
long long imageSize(int w, int h, GLenum format, GLenum type);

// ---- x86-64 conversions the reference's compiler emits -------------------------------------
int32_t cvtt32(double v);   // cvttsd2si 32: truncation, INT32_MIN when out of range / NaN
int64_t cvtt64(double v);   // cvttsd2si 64
inline uint8_t toU8(double v) { return uint8_t(uint32_t(cvtt32(v))); }
inline int8_t toS8(double v) { return int8_t(uint8_t(uint32_t(cvtt32(v)))); }
inline uint16_t toU16(double v) { return uint16_t(uint32_t(cvtt32(v))); }
inline int16_t toS16(double v) { return int16_t(uint16_t(uint32_t(cvtt32(v)))); }
inline uint32_t toU32(double v) { return uint32_t(uint64_t(cvtt64(v))); }

// ---- packed pixel types ------------------------------------------------------------------
// Components of a packed pixel as GLU's extractXXX computes them (field / max in double,
// stored as float), and back (shoveXXX: (field)(c * max + 0.5), with the multiply in float or
// double exactly as each routine writes it). Pixels are read in native byte order: GLU's
// swap macros are no-ops on a little-endian machine.
int packedComponents(GLenum type);
void extractPacked(GLenum type, uint32_t pixel, float out[4]);
uint32_t shovePacked(GLenum type, const float c[4]);
int packedBytes(GLenum type);  // 1, 2 or 4

// ---- 16-bit working images ---------------------------------------------------------------
// fill_image / fillImage3D: client pixels (unpack modes of `m`) to GLushort components;
// empty_image / emptyImage3D: back, with the pack modes. `threeD` adds SKIP_IMAGES and
// IMAGE_HEIGHT. BITMAP is handled for 2D only (as in GLU).
void fillImage(const StoreModes& m, int w, int h, int d, GLenum format, GLenum type, Span data,
               uint16_t* out, bool threeD);
void emptyImage(const StoreModes& m, int w, int h, int d, GLenum format, GLenum type, const uint16_t* in,
                uint8_t* out, size_t outBytes, bool threeD);
// scale_internal / scaleInternal3D: the rounding box filter on 16-bit images.
void scaleInternal(int comps, int wIn, int hIn, const uint16_t* in, int wOut, int hOut, uint16_t* out);
void scaleInternal3D(int comps, int wIn, int hIn, int dIn, const uint16_t* in, int wOut, int hOut, int dOut,
                     uint16_t* out);

// ---- typed filters (the client's own type, SPEC_NOTES 4.1) ---------------------------------
// One image in the client's type: rows of `rowBytes`, components of `elemBytes`.
struct TypedImage {
  Span src;
  int width = 0, height = 0;
  int elemBytes = 0, groupBytes = 0, rowBytes = 0;
};
// scale_internal_<type> / scaleInternalPackedPixel: the truncating area-weighted box to
// wOut x hOut (tight rows); `swap` selects the reference's summation order where it differs.
void scaleTyped(GLenum type, int comps, const TypedImage& in, int wOut, int hOut, uint8_t* out, bool swap);
// halveImage_<type> / halveImagePackedPixel (with their 1D variants): w x h -> w/2 x h/2.
void halveTyped(GLenum type, int comps, const TypedImage& in, uint8_t* out, bool swap);
// halveImage3D / halveImagePackedPixel3D: w x h x d (d > 1 unless packed) -> halves, images
// of `imageBytes`.
void halveTyped3D(GLenum type, int comps, const TypedImage& in, int depth, int imageBytes, uint8_t* out, bool swap);

}  // namespace gl_compat::glu
