// src/glu/GluMipmapFilters.cpp — the box filters of SGI's GLU (SPEC_NOTES 4.1):
// scale_internal / scaleInternal3D on 16-bit images (round: (sum + 0.5) / area), the typed
// area-weighted box filter that makes level 0 (truncating), and the typed halvings: 2x2
// (a+b+c+d+2)/4 for the integer types, (a+b)/2 once a side is 1, and the 3D averages of 8.
// Every arithmetic step is the reference's, in its precision and order, including its
// quirks (a 16-bit/32-bit "swap" that is a no-op on little-endian machines, the column
// pointer that drifts by one group per row in the typed filter, packed 3D slices that step by
// two images); comments name them where they are not obvious. Our own code.
#include <cmath>
#include <cstring>

#include "glu/GluMipmap.h"

namespace gl_compat::glu {

namespace {

// Raw component reads in native order (the reference's swap macros are identities here).
int64_t readInt(GLenum type, const Span& s, long long off) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return s.u8(off);
    case GL_BYTE: return int8_t(s.u8(off));
    case GL_UNSIGNED_SHORT: return s.u16(off);
    case GL_SHORT: return int16_t(s.u16(off));
    case GL_UNSIGNED_INT: return s.u32(off);
    case GL_INT: return int32_t(s.u32(off));
    default: return 0;
  }
}
float readFloat(const Span& s, long long off) {
  const uint32_t u = s.u32(off);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}
// A component as the typed scale filter sees it: the value converted to float.
float readAsFloat(GLenum type, const Span& s, long long off) {
  if (type == GL_FLOAT) return readFloat(s, off);
  return float(readInt(type, s, off));
}

int elemBytesOf(GLenum type) { return isPackedType(type) ? packedBytes(type) : int(bytesPerElement(type)); }

void writeElem(uint8_t* out, size_t byteOff, GLenum type, const void* v) {
  std::memcpy(out + byteOff, v, size_t(elemBytesOf(type)));
}

// Stores the float result q of the typed scale filter (dataout[i] = totals / area).
void storeScaled(GLenum type, uint8_t* out, size_t idx, float q) {
  const size_t off = idx * size_t(elemBytesOf(type));
  switch (type) {
    case GL_UNSIGNED_BYTE: { const uint8_t v = toU8(q); writeElem(out, off, type, &v); break; }
    case GL_BYTE: { const int8_t v = toS8(q); writeElem(out, off, type, &v); break; }
    case GL_UNSIGNED_SHORT: { const uint16_t v = toU16(q); writeElem(out, off, type, &v); break; }
    case GL_SHORT: { const int16_t v = toS16(q); writeElem(out, off, type, &v); break; }
    case GL_UNSIGNED_INT: {  // clamped at UINT_MAX ("need '='")
      const uint32_t v = q >= float(UINT32_MAX) ? UINT32_MAX : toU32(q);
      writeElem(out, off, type, &v);
      break;
    }
    case GL_INT: { const int32_t v = cvtt32(q); writeElem(out, off, type, &v); break; }
    case GL_FLOAT: writeElem(out, off, type, &q); break;
    default: break;
  }
}

void storePacked(GLenum type, uint8_t* out, size_t pixel, const float c[4]) {
  const uint32_t v = shovePacked(type, c);
  const int bytes = packedBytes(type);
  if (bytes == 1) out[pixel] = uint8_t(v);
  else if (bytes == 2) { const uint16_t s = uint16_t(v); std::memcpy(out + pixel * 2, &s, 2); }
  else std::memcpy(out + pixel * 4, &v, 4);
}

// One pixel's components as floats (packed: extracted; others: each component's value).
void readPixel(GLenum type, int comps, const TypedImage& im, long long off, float v[4]) {
  if (isPackedType(type)) {
    const int b = packedBytes(type);
    const uint32_t px = b == 1 ? im.src.u8(off) : b == 2 ? im.src.u16(off) : im.src.u32(off);
    extractPacked(type, px, v);
    return;
  }
  for (int k = 0; k < comps; ++k) v[k] = readAsFloat(type, im.src, off + (long long)k * im.elemBytes);
}

}  // namespace

// ---- 16-bit images ---------------------------------------------------------------------------

void scaleInternal(int comps, int wIn, int hIn, const uint16_t* in, int wOut, int hOut, uint16_t* out) {
  const size_t inCount = size_t(wIn) * size_t(hIn) * size_t(comps);
  if (wIn == wOut * 2 && hIn == hOut * 2) {  // halveImage: (a + b + c + d + 2) / 4
    const size_t delta = size_t(wIn) * size_t(comps);
    size_t t = 0, s = 0;
    for (int i = 0; i < hOut; ++i) {
      for (int j = 0; j < wOut; ++j) {
        for (int k = 0; k < comps; ++k, ++t)
          out[s++] = uint16_t((in[t] + in[t + size_t(comps)] + in[t + delta] + in[t + delta + size_t(comps)] + 2) / 4);
        t += size_t(comps);
      }
      t += delta;
    }
    return;
  }
  const float convy = float(hIn) / float(hOut), convx = float(wIn) / float(wOut);
  const float halfconvx = convx / 2, halfconvy = convy / 2;
  for (int i = 0; i < hOut; ++i) {
    const float yc = float(double(convy) * (i + 0.5));
    float highy, lowy;
    if (hIn > hOut) { highy = yc + halfconvy; lowy = yc - halfconvy; }
    else { highy = float(double(yc) + 0.5); lowy = float(double(yc) - 0.5); }
    for (int j = 0; j < wOut; ++j) {
      const float xc = float(double(convx) * (j + 0.5));
      float highx, lowx;
      if (wIn > wOut) { highx = xc + halfconvx; lowx = xc - halfconvx; }
      else { highx = float(double(xc) + 0.5); lowx = float(double(xc) - 0.5); }
      float totals[4] = {0, 0, 0, 0}, area = 0;
      float y = lowy;
      int yint = int(std::floor(double(y)));
      while (y < highy) {
        const int yindex = (yint + hIn) % hIn;
        const float ypercent = highy < float(yint + 1) ? highy - y : float(yint + 1) - y;
        float x = lowx;
        int xint = int(std::floor(double(x)));
        while (x < highx) {
          const int xindex = (xint + wIn) % wIn;
          const float xpercent = highx < float(xint + 1) ? highx - x : float(xint + 1) - x;
          const float percent = xpercent * ypercent;
          area += percent;
          const long long temp = ((long long)xindex + (long long)yindex * wIn) * comps;
          for (int k = 0; k < comps; ++k) {
            const long long idx = temp + k;
            const float v = idx >= 0 && size_t(idx) < inCount ? float(in[idx]) : 0.0f;
            totals[k] += v * percent;
          }
          ++xint;
          x = float(xint);
        }
        ++yint;
        y = float(yint);
      }
      const size_t o = (size_t(j) + size_t(i) * size_t(wOut)) * size_t(comps);
      for (int k = 0; k < comps; ++k) out[o + size_t(k)] = toU16((double(totals[k]) + 0.5) / double(area));
    }
  }
}

void scaleInternal3D(int comps, int wIn, int hIn, int dIn, const uint16_t* in, int wOut, int hOut, int dOut,
                     uint16_t* out) {
  const size_t inCount = size_t(wIn) * size_t(hIn) * size_t(dIn) * size_t(comps);
  const float convz = float(dIn) / float(dOut), convy = float(hIn) / float(hOut), convx = float(wIn) / float(wOut);
  const float halfconvx = convx / 2, halfconvy = convy / 2, halfconvz = convz / 2;
  auto range = [](float conv, float half, int n, int nOut, int i, float* lo, float* hi) {
    const float c = float(double(conv) * (i + 0.5));
    if (n > nOut) { *hi = c + half; *lo = c - half; }
    else { *hi = float(double(c) + 0.5); *lo = float(double(c) - 0.5); }
  };
  auto pct = [](float hi, float v, int vint) { return hi < float(vint + 1) ? hi - v : float(vint + 1) - v; };
  for (int d = 0; d < dOut; ++d) {
    float lowz, highz;
    range(convz, halfconvz, dIn, dOut, d, &lowz, &highz);
    for (int i = 0; i < hOut; ++i) {
      float lowy, highy;
      range(convy, halfconvy, hIn, hOut, i, &lowy, &highy);
      for (int j = 0; j < wOut; ++j) {
        float lowx, highx;
        range(convx, halfconvx, wIn, wOut, j, &lowx, &highx);
        float totals[4] = {0, 0, 0, 0}, volume = 0;
        float z = lowz;
        int zint = int(std::floor(double(z)));
        while (z < highz) {
          const int zindex = (zint + dIn) % dIn;
          const float zpercent = pct(highz, z, zint);
          float y = lowy;
          int yint = int(std::floor(double(y)));
          while (y < highy) {
            const int yindex = (yint + hIn) % hIn;
            const float ypercent = pct(highy, y, yint);
            float x = lowx;
            int xint = int(std::floor(double(x)));
            while (x < highx) {
              const int xindex = (xint + wIn) % wIn;
              const float xpercent = pct(highx, x, xint);
              const float percent = xpercent * ypercent * zpercent;
              volume += percent;
              const long long temp =
                  ((long long)xindex + (long long)yindex * wIn + (long long)zindex * wIn * hIn) * comps;
              for (int k = 0; k < comps; ++k) {
                const long long idx = temp + k;
                totals[k] += (idx >= 0 && size_t(idx) < inCount ? float(in[idx]) : 0.0f) * percent;
              }
              ++xint;
              x = float(xint);
            }
            ++yint;
            y = float(yint);
          }
          ++zint;
          z = float(zint);
        }
        const size_t o = (size_t(j) + size_t(i) * size_t(wOut) + size_t(d) * size_t(wOut) * size_t(hOut)) * size_t(comps);
        for (int k = 0; k < comps; ++k) out[o + size_t(k)] = toU16((double(totals[k]) + 0.5) / double(volume));
      }
    }
  }
}

// ---- typed images ------------------------------------------------------------------------------

void scaleTyped(GLenum type, int comps, const TypedImage& im, int wOut, int hOut, uint8_t* out, bool swap) {
  const int wIn = im.width, hIn = im.height;
  if (wIn == wOut * 2 && hIn == hOut * 2) return halveTyped(type, comps, im, out, swap);
  const bool packed = isPackedType(type);
  const int n = packed ? packedComponents(type) : comps;
  // The reference adds the two column terms separately (rounding after each) for SHORT, INT
  // and FLOAT when SWAP_BYTES is set, and as one sum everywhere else.
  const bool splitColumns = swap && (type == GL_SHORT || type == GL_INT || type == GL_FLOAT);
  const long long group = im.groupBytes, row = im.rowBytes;
  const float convy = float(hIn) / float(hOut), convx = float(wIn) / float(wOut);
  const int convyInt = int(std::floor(double(convy))), convxInt = int(std::floor(double(convx)));
  const float convyFloat = convy - float(convyInt), convxFloat = convx - float(convxInt);
  const float area = convx * convy;
  int lowyInt = 0, highyInt = convyInt;
  float lowyFloat = 0, highyFloat = convyFloat;
  for (int i = 0; i < hOut; ++i) {
    if (!packed && highyInt >= hIn) highyInt = hIn - 1;  // the typed filters clamp; the packed one doesn't
    int lowxInt = 0, highxInt = convxInt;
    float lowxFloat = 0, highxFloat = convxFloat;
    for (int j = 0; j < wOut; ++j) {
      float totals[4] = {0, 0, 0, 0};
      float v[4], v2[4];
      auto add = [&](long long off, float w) {
        readPixel(type, comps, im, off, v);
        for (int k = 0; k < n; ++k) totals[k] += v[k] * w;
      };
      const long long xindex = (long long)lowxInt * group;
      if (highyInt > lowyInt && highxInt > lowxInt) {
        float yPercent = 1 - lowyFloat;
        long long temp = xindex + (long long)lowyInt * row;
        add(temp, yPercent * (1 - lowxFloat));
        long long left = temp;
        for (int l = lowxInt + 1; l < highxInt; ++l) add(temp += group, yPercent);
        temp += group;
        long long right = temp;
        add(temp, yPercent * highxFloat);
        yPercent = highyFloat;
        temp = xindex + (long long)highyInt * row;
        add(temp, yPercent * (1 - lowxFloat));
        for (int l = lowxInt + 1; l < highxInt; ++l) add(temp += group, yPercent);
        temp += group;
        add(temp, yPercent * highxFloat);
        for (int m = lowyInt + 1; m < highyInt; ++m) {
          left += row;
          right += row;
          readPixel(type, comps, im, left, v);
          readPixel(type, comps, im, right, v2);
          for (int k = 0; k < n; ++k) {
            if (splitColumns) {
              totals[k] += v[k] * (1 - lowxFloat);
              totals[k] += v2[k] * highxFloat;
            } else {
              totals[k] += v[k] * (1 - lowxFloat) + v2[k] * highxFloat;
            }
          }
          // The typed filters step left/right by one element per component and never step
          // back: each further row reads one group further right (the packed one doesn't).
          if (!packed) {
            left += group;
            right += group;
          }
        }
      } else if (highyInt > lowyInt) {
        const float xPercent = highxFloat - lowxFloat;
        long long temp = xindex + (long long)lowyInt * row;
        add(temp, (1 - lowyFloat) * xPercent);
        for (int m = lowyInt + 1; m < highyInt; ++m) add(temp += row, xPercent);
        temp += row;
        add(temp, xPercent * highyFloat);
      } else if (highxInt > lowxInt) {
        const float yPercent = highyFloat - lowyFloat;
        long long temp = xindex + (long long)lowyInt * row;
        add(temp, (1 - lowxFloat) * yPercent);
        for (int l = lowxInt + 1; l < highxInt; ++l) add(temp += group, yPercent);
        temp += group;
        add(temp, yPercent * highxFloat);
      } else {
        add(xindex + (long long)lowyInt * row, (highyFloat - lowyFloat) * (highxFloat - lowxFloat));
      }
      // The body: weight 1.
      long long temp0 = xindex + group + (long long)(lowyInt + 1) * row;
      for (int m = lowyInt + 1; m < highyInt; ++m, temp0 += row) {
        long long temp = temp0;
        for (int l = lowxInt + 1; l < highxInt; ++l, temp += group) {
          readPixel(type, comps, im, temp, v);
          for (int k = 0; k < n; ++k) totals[k] += v[k];
        }
      }
      const size_t outIndex = size_t(j) + size_t(i) * size_t(wOut);
      float q[4] = {0, 0, 0, 0};
      for (int k = 0; k < n; ++k) q[k] = totals[k] / area;
      if (packed) storePacked(type, out, outIndex, q);
      else for (int k = 0; k < n; ++k) storeScaled(type, out, outIndex * size_t(n) + size_t(k), q[k]);
      lowxInt = highxInt;
      lowxFloat = highxFloat;
      highxInt += convxInt;
      highxFloat += convxFloat;
      if (highxFloat > 1) {
        highxFloat = float(double(highxFloat) - 1.0);
        ++highxInt;
      }
    }
    lowyInt = highyInt;
    lowyFloat = highyFloat;
    highyInt += convyInt;
    highyFloat += convyFloat;
    if (highyFloat > 1) {
      highyFloat = float(double(highyFloat) - 1.0);
      ++highyInt;
    }
  }
}

namespace {

// halveImage_<type>'s average of four components (a, b in the row, c, d in the next row).
void average4(GLenum type, const Span& s, long long a, long long b, long long c, long long d, uint8_t* out, size_t idx) {
  const size_t off = idx * size_t(elemBytesOf(type));
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: case GL_UNSIGNED_SHORT: case GL_SHORT: {
      const int64_t r = (readInt(type, s, a) + readInt(type, s, b) + readInt(type, s, c) + readInt(type, s, d) + 2) / 4;
      const int64_t rr = r;
      if (type == GL_UNSIGNED_BYTE || type == GL_BYTE) { const uint8_t v = uint8_t(rr); writeElem(out, off, type, &v); }
      else { const uint16_t v = uint16_t(rr); writeElem(out, off, type, &v); }
      break;
    }
    case GL_UNSIGNED_INT: {
      const double sum = double(readInt(type, s, a)) + double(readInt(type, s, b)) + double(readInt(type, s, c)) +
                         double(readInt(type, s, d));
      const uint32_t v = toU32(sum / 4 + 0.5);
      writeElem(out, off, type, &v);
      break;
    }
    case GL_INT: {  // summed in float, as the reference does
      float sum = float(readInt(type, s, a)) + float(readInt(type, s, b));
      sum += float(readInt(type, s, c));
      sum += float(readInt(type, s, d));
      const int32_t v = cvtt32(double(sum / 4) + 0.5);
      writeElem(out, off, type, &v);
      break;
    }
    case GL_FLOAT: {
      float sum = readFloat(s, a) + readFloat(s, b);
      sum += readFloat(s, c);
      sum += readFloat(s, d);
      const float v = sum / 4;
      writeElem(out, off, type, &v);
      break;
    }
    default: break;
  }
}

// halve1Dimage_<type>'s average of two components.
void average2(GLenum type, const Span& s, long long a, long long b, uint8_t* out, size_t idx, bool swap) {
  const size_t off = idx * size_t(elemBytesOf(type));
  switch (type) {
    case GL_UNSIGNED_BYTE: case GL_BYTE: { const uint8_t v = uint8_t((readInt(type, s, a) + readInt(type, s, b)) / 2); writeElem(out, off, type, &v); break; }
    case GL_UNSIGNED_SHORT: case GL_SHORT: { const uint16_t v = uint16_t((readInt(type, s, a) + readInt(type, s, b)) / 2); writeElem(out, off, type, &v); break; }
    case GL_UNSIGNED_INT: {
      const uint32_t v = toU32((double(s.u32(a)) + double(s.u32(b))) / 2.0);
      writeElem(out, off, type, &v);
      break;
    }
    case GL_INT: {  // halve1Dimage_int reads GLuint and averages in float
      const int32_t v = cvtt32(double(float(s.u32(a)) + float(s.u32(b))) / 2.0);
      writeElem(out, off, type, &v);
      break;
    }
    case GL_FLOAT: {
      // With SWAP_BYTES the reference converts the (unswapped) bits numerically to float.
      const float fa = swap ? float(s.u32(a)) : readFloat(s, a);
      const float fb = swap ? float(s.u32(b)) : readFloat(s, b);
      const float v = float(double(fa + fb) / 2.0);
      writeElem(out, off, type, &v);
      break;
    }
    default: break;
  }
}

void packedAverage(GLenum type, const TypedImage& im, const long long* offs, int count, uint8_t* out, size_t pixel) {
  float e[8][4];
  for (int i = 0; i < count; ++i) readPixel(type, 0, im, offs[i], e[i]);
  float totals[4] = {0, 0, 0, 0};
  for (int c = 0; c < packedComponents(type); ++c) {
    for (int i = 0; i < count; ++i) totals[c] += e[i][c];
    totals[c] /= float(count);
  }
  storePacked(type, out, pixel, totals);
}

}  // namespace

void halveTyped(GLenum type, int comps, const TypedImage& im, uint8_t* out, bool swap) {
  const int w = im.width, h = im.height;
  const long long group = im.groupBytes, row = im.rowBytes, elem = im.elemBytes;
  const bool packed = isPackedType(type);
  size_t o = 0;
  if (w == 1 || h == 1) {  // halve1Dimage: (a + b) / 2
    if (w == 1 && h == 1) return;
    long long src = 0;
    if (h == 1) {
      for (int jj = 0; jj < w / 2; ++jj) {
        if (packed) {
          const long long offs[2] = {src, src + group};
          packedAverage(type, im, offs, 2, out, o++);
          src += group;  // two pixels per output pixel
        } else {
          for (int k = 0; k < comps; ++k, src += elem) average2(type, im.src, src, src + group, out, o++, swap);
        }
        src += group;
      }
    } else {
      const long long pad = row - group;
      for (int jj = 0; jj < h / 2; ++jj) {
        if (packed) {
          const long long offs[2] = {src, src + row};
          packedAverage(type, im, offs, 2, out, o++);
          src += 2 * row;
        } else {
          for (int k = 0; k < comps; ++k, src += elem) average2(type, im.src, src, src + row, out, o++, swap);
          src += pad + row;
        }
      }
    }
    return;
  }
  const long long pad = row - (long long)w * group;
  long long t = 0;
  for (int i = 0; i < h / 2; ++i) {
    for (int j = 0; j < w / 2; ++j) {
      if (packed) {
        const long long offs[4] = {t, t + group, t + row, t + row + group};
        packedAverage(type, im, offs, 4, out, o++);
        t += 2 * group;
      } else {
        for (int k = 0; k < comps; ++k, t += elem) average4(type, im.src, t, t + group, t + row, t + row + group, out, o++);
        t += group;
      }
    }
    t += pad + row;
  }
}

namespace {
double extract3D(GLenum type, const Span& s, long long off, bool swap) {
  if (type == GL_FLOAT) return swap ? double(float(s.u32(off))) : double(readFloat(s, off));
  return double(readInt(type, s, off));
}
void shove3D(GLenum type, double v, uint8_t* out, size_t idx) {
  const size_t off = idx * size_t(elemBytesOf(type));
  switch (type) {
    case GL_UNSIGNED_BYTE: { const uint8_t x = toU8(v); writeElem(out, off, type, &x); break; }
    case GL_BYTE: { const int8_t x = toS8(v); writeElem(out, off, type, &x); break; }
    case GL_UNSIGNED_SHORT: { const uint16_t x = toU16(v); writeElem(out, off, type, &x); break; }
    case GL_SHORT: { const int16_t x = toS16(v); writeElem(out, off, type, &x); break; }
    case GL_UNSIGNED_INT: { const uint32_t x = toU32(v); writeElem(out, off, type, &x); break; }
    case GL_INT: { const int32_t x = cvtt32(v); writeElem(out, off, type, &x); break; }
    case GL_FLOAT: { const float x = float(v); writeElem(out, off, type, &x); break; }
    default: break;
  }
}
}  // namespace

void halveTyped3D(GLenum type, int comps, const TypedImage& im, int depth, int imageBytes, uint8_t* out, bool swap) {
  const int w = im.width, h = im.height;
  const long long group = im.groupBytes, row = im.rowBytes, elem = im.elemBytes, img = imageBytes;
  const long long rowPad = row - (long long)w * group, imagePad = img - (long long)w * h * group;
  size_t o = 0;
  long long src = 0;
  if (isPackedType(type)) {  // halveImagePackedPixel3D
    if (depth == 1) return halveTyped(type, comps, im, out, swap);
    if (w == 1 && h == 1) {
      for (int ii = 0; ii < depth / 2; ++ii, src += 2 * img) {
        const long long offs[2] = {src, src + img};
        packedAverage(type, im, offs, 2, out, o++);
      }
    } else if (w == 1 || h == 1) {
      const long long step = h == 1 ? group : row;  // the second sample: next pixel or next row
      const int n = h == 1 ? w / 2 : h / 2;
      for (int ii = 0; ii < depth / 2; ++ii)
        for (int jj = 0; jj < n; ++jj, src += 2 * img) {  // the reference steps two images here
          const long long offs[4] = {src, src + step, src + img, src + img + step};
          packedAverage(type, im, offs, 4, out, o++);
        }
    } else {
      for (int dd = 0; dd < depth / 2; ++dd) {
        for (int ii = 0; ii < h / 2; ++ii) {
          for (int jj = 0; jj < w / 2; ++jj, src += 2 * group) {
            const long long offs[8] = {src,       src + group,       src + row,       src + row + group,
                                       src + img, src + group + img, src + row + img, src + row + group + img};
            packedAverage(type, im, offs, 8, out, o++);
          }
          src += rowPad + row;
        }
        src += img;
      }
    }
    return;
  }
  auto avg = [&](const long long* offs, int count) {
    double totals = 0.0;
    for (int i = 0; i < count; ++i) totals += extract3D(type, im.src, offs[i], swap);
    totals /= double(count);
    shove3D(type, totals, out, o++);
  };
  if (w == 1 && h == 1) {
    for (int ii = 0; ii < depth / 2; ++ii) {
      for (int cc = 0; cc < comps; ++cc, src += elem) {
        const long long offs[2] = {src, src + img};
        avg(offs, 2);
      }
      src += row;
    }
  } else if (h == 1) {
    for (int ii = 0; ii < depth / 2; ++ii) {
      for (int jj = 0; jj < w / 2; ++jj) {
        for (int cc = 0; cc < comps; ++cc, src += elem) {
          const long long offs[4] = {src, src + group, src + img, src + img + group};
          avg(offs, 4);
        }
        src += group;
      }
      src += rowPad + row;
    }
  } else if (w == 1) {
    for (int ii = 0; ii < depth / 2; ++ii) {
      for (int jj = 0; jj < h / 2; ++jj) {
        for (int cc = 0; cc < comps; ++cc, src += elem) {
          const long long offs[4] = {src, src + row, src + img, src + img + row};
          avg(offs, 4);
        }
        src += rowPad + row;
      }
      src += imagePad + img;
    }
  } else {
    for (int dd = 0; dd < depth / 2; ++dd) {
      for (int ii = 0; ii < h / 2; ++ii) {
        for (int jj = 0; jj < w / 2; ++jj) {
          for (int cc = 0; cc < comps; ++cc, src += elem) {
            const long long offs[8] = {src,       src + group,       src + row,       src + row + group,
                                       src + img, src + group + img, src + row + img, src + row + group + img};
            avg(offs, 8);
          }
          src += group;
        }
        src += rowPad + row;
      }
      src += imagePad + img;
    }
  }
}

}  // namespace gl_compat::glu
