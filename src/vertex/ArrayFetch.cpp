// src/vertex/ArrayFetch.cpp — the element fetch behind glArrayElement and the glDraw* commands
// (GL 1.5 §2.8). Conversions: floating types as they are; unnormalized integers as their value
// (vertices, texture coordinates, fog coordinates); normalized colours and normals by table 2.9
// for unsigned types (c / (2^b - 1)), and signed ones as the reference converts array data in
// its draws, max(c / (2^(b-1) - 1), -1) (probed: a GL_BYTE colour array of 50 and 1 draws 100
// and 2, where glColor3b(50, 1) draws 101 and 3) — but glArrayElement, which the reference
// runs through its immediate-mode commands, by table 2.9's (2c + 1) / (2^b - 1) (probed:
// CURRENT_COLOR after glArrayElement of a byte 50 reads 101/255).
#include "vertex/ArrayFetch.h"

#include <algorithm>
#include <cstring>

#include "state/Context.h"
#include "state/api_vertex_impl.h"

namespace gl_compat {
namespace {

template <typename T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);  // arrays need not be aligned
  return v;
}

float convert(const uint8_t* p, GLenum type, bool normalized, bool imm) {
  switch (type) {
    case GL_FLOAT: return load<float>(p);
    case GL_DOUBLE: return float(load<double>(p));
    case GL_UNSIGNED_BYTE: return normalized ? float(*p) / 255.0f : float(*p);
    case GL_BYTE: {
      const float c = float(int8_t(*p));
      if (normalized && imm) return (2.0f * c + 1.0f) / 255.0f;
      return normalized ? std::max(c / 127.0f, -1.0f) : c;
    }
    case GL_UNSIGNED_SHORT: {
      const float c = float(load<uint16_t>(p));
      return normalized ? c / 65535.0f : c;
    }
    case GL_SHORT: {
      const float c = float(load<int16_t>(p));
      if (normalized && imm) return (2.0f * c + 1.0f) / 65535.0f;
      return normalized ? std::max(c / 32767.0f, -1.0f) : c;
    }
    case GL_UNSIGNED_INT: {
      const uint32_t c = load<uint32_t>(p);
      return normalized ? float(double(c) / 4294967295.0) : float(c);
    }
    case GL_INT: {
      const int32_t c = load<int32_t>(p);
      if (normalized && imm) return float((2.0 * double(c) + 1.0) / 4294967295.0);
      return normalized ? float(std::max(double(c) / 2147483647.0, -1.0)) : float(c);
    }
    default: return 0.0f;
  }
}

// readElement with the common case inline: float data inside the array's extent is copied as
// it is (convert() returns a GL_FLOAT component unchanged), without a call and a type switch
// per component.
inline void fetch(const ResolvedArray& a, size_t i, float* v, bool imm = false) {
  if (a.type == GL_FLOAT && i < a.count) {
    // Fixed-size copies (inlined; a copy of size * 4 bytes was a memcpy call per element).
    const uint8_t* p = a.base + i * a.stride;
    switch (a.size) {
      case 4: std::memcpy(v, p, 16); return;
      case 3: std::memcpy(v, p, 12); return;
      case 2: std::memcpy(v, p, 8); return;
      default: std::memcpy(v, p, 4); return;  // size 1 (the pointer commands allow 1-4)
    }
  }
  readElement(a, i, v, imm);
}

}  // namespace

bool resolveArrays(const VertexArrayState& va, ResolvedArrays* out) {
  out->enabled = 0;
  for (int k = 0; k < kArrCount; ++k) {
    const ClientArray& c = va.arr[k];
    if (!c.enabled) continue;
    ResolvedArray& r = out->a[k];
    r.size = c.size;
    r.type = c.type;
    r.normalized = c.normalized != GL_FALSE;
    r.stride = effectiveStride(c);
    if (c.buffer) {
      if (c.buffer->mapped) return false;
      // Offsets as pointers (§2.9.1): the pointer is a byte offset into the data store.
      const size_t offset = reinterpret_cast<uintptr_t>(c.pointer);
      const size_t bytes = c.buffer->data.size();
      const size_t elem = size_t(c.size) * size_t(typeBytes(c.type));
      r.base = c.buffer->data.data() + std::min(offset, bytes);
      // Element i lies in the store when offset + i * stride + elem <= bytes.
      r.count = (offset > bytes || bytes - offset < elem) ? 0 : (bytes - offset - elem) / r.stride + 1;
    } else {
      r.base = static_cast<const uint8_t*>(c.pointer);
      r.count = r.base ? SIZE_MAX : 0;
    }
    out->enabled |= 1u << k;
  }
  return true;
}

void readElement(const ResolvedArray& a, size_t i, float* v, bool imm) {
  if (i >= a.count) {
    for (int c = 0; c < a.size; ++c) v[c] = 0.0f;
    return;
  }
  const uint8_t* p = a.base + i * a.stride;
  const int bytes = typeBytes(a.type);
  for (int c = 0; c < a.size; ++c) v[c] = convert(p + c * bytes, a.type, a.normalized, imm);
}

void arrayElement(Context& ctx, const ResolvedArrays& r, size_t i) {
  const uint32_t en = r.enabled;
  const bool imm = r.immediateConversion;
  CurrentValues& cur = ctx.st.current;
  float v[4];
  // §2.8: the attributes first, in any order, then the vertex.
  if (en & (1u << kArrEdgeFlag)) {
    const ResolvedArray& a = r.a[kArrEdgeFlag];
    cur.edgeFlag = (i < a.count && a.base[i * a.stride] != 0) ? GL_TRUE : GL_FALSE;
  }
  for (unsigned m = (en >> kArrTexCoord0); m; m &= m - 1) {
    const int u = __builtin_ctz(m);
    const ResolvedArray& a = r.a[kArrTexCoord0 + u];
    v[1] = 0.0f, v[2] = 0.0f, v[3] = 1.0f;
    fetch(a, i, v);
    cur.texCoord[u] = Vec4(v[0], v[1], v[2], v[3]);
  }
  if (en & (1u << kArrNormal)) {
    fetch(r.a[kArrNormal], i, v, imm);
    cur.normal[0] = v[0], cur.normal[1] = v[1], cur.normal[2] = v[2];
  }
  if (en & (1u << kArrColor)) {
    v[3] = 1.0f;
    fetch(r.a[kArrColor], i, v, imm);
    cur.color = Vec4(v[0], v[1], v[2], v[3]);
    if (ctx.st.light.colorMaterial) ctx.st.light.trackColor(cur.color);
  }
  // Secondary colour (alpha stays 1, GL 1.4 §2.7) and fog coordinate (§2.7, §3.10).
  if (en & (1u << kArrSecondaryColor)) {
    fetch(r.a[kArrSecondaryColor], i, v, imm);
    cur.secondaryColor = Vec4(v[0], v[1], v[2], 1.0f);
  }
  if (en & (1u << kArrFogCoord)) {
    fetch(r.a[kArrFogCoord], i, v);
    cur.fogCoord = v[0];
  }
  if (en & 1u) {
    v[1] = 0.0f, v[2] = 0.0f, v[3] = 1.0f;
    fetch(r.a[kArrVertex], i, v);
    if (ctx.inBeginEnd) emitVertex(ctx, v[0], v[1], v[2], v[3]);  // else no effect (§2.6.3)
  }
}

}  // namespace gl_compat
