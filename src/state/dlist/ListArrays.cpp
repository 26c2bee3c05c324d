// src/state/dlist/ListArrays.cpp — vertex array commands inside a display list (GL 1.5 §5.4:
// "the client's array data is dereferenced at compile time"). glArrayElement is recorded as the
// immediate-mode commands it stands for (§2.8); each glDrawArrays / glDrawElements /
// glDrawRangeElements / glMultiDraw* primitive as one ArrayDraw opcode holding its vertices'
// attributes, replayed as one batch exactly as api_arrays.cpp draws arrays (indexed flag, the
// current values restored afterwards). The validation errors are recorded and raised when the
// list executes; the arrays of the compile time are the ones read.
#include <algorithm>
#include <cstring>

#include "generated/ListOps.h"
#include "state/api_vertex_impl.h"
#include "state/dlist/ListBuilder.h"
#include "vertex/ArrayFetch.h"

namespace gl_compat::dlist {
namespace {

// Attribute bits of an ArrayDraw record (the ResolvedArrays bits that feed a vertex).
constexpr uint32_t kFeeds = (1u << kArrVertex) | (1u << kArrNormal) | (1u << kArrColor) | (1u << kArrEdgeFlag) |
                            (((1u << kMaxTextureUnits) - 1u) << kArrTexCoord0);

void recordError(ListBuilder& b, GLenum e) {
  b.op(Op::Error);
  b.put<GLenum>(e);
}

bool validMode(GLenum mode) { return mode <= GL_POLYGON; }

size_t indexBytes(GLenum type) {
  return type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : type == GL_UNSIGNED_INT ? 4 : 0;
}

// Writes the attributes of element i of the enabled arrays, in bit order of `feeds`.
void putElement(ListBuilder& b, const ResolvedArrays& r, uint32_t feeds, size_t i) {
  float v[4];
  if (feeds & (1u << kArrEdgeFlag)) {
    const ResolvedArray& a = r.a[kArrEdgeFlag];
    b.put<float>((i < a.count && a.base[i * a.stride] != 0) ? 1.0f : 0.0f);
  }
  for (unsigned m = feeds >> kArrTexCoord0; m; m &= m - 1) {
    v[1] = 0.0f, v[2] = 0.0f, v[3] = 1.0f;
    readElement(r.a[kArrTexCoord0 + __builtin_ctz(m)], i, v);
    for (int k = 0; k < 4; ++k) b.put<float>(v[k]);
  }
  if (feeds & (1u << kArrNormal)) {
    readElement(r.a[kArrNormal], i, v);
    for (int k = 0; k < 3; ++k) b.put<float>(v[k]);
  }
  if (feeds & (1u << kArrColor)) {
    v[3] = 1.0f;
    readElement(r.a[kArrColor], i, v);
    for (int k = 0; k < 4; ++k) b.put<float>(v[k]);
  }
  v[1] = 0.0f, v[2] = 0.0f, v[3] = 1.0f;
  readElement(r.a[kArrVertex], i, v);
  for (int k = 0; k < 4; ++k) b.put<float>(v[k]);
}

// Resolves the arrays for a draw, or records the error the draw raises.
bool resolve(ListBuilder& b, ResolvedArrays* r) {
  Context* ctx = Context::current();
  if (!ctx || !resolveArrays(ctx->arrays.va, r)) {
    recordError(b, GL_INVALID_OPERATION);  // an array in a mapped buffer (§2.9.3)
    return false;
  }
  return true;
}

template <typename IndexAt>
void putDraw(ListBuilder& b, const ResolvedArrays& r, GLenum mode, bool indexed, size_t count, IndexAt indexAt) {
  if (!(r.enabled & 1u) || count == 0) return;  // no vertex array: no vertices (§2.8)
  const uint32_t feeds = r.enabled & kFeeds;
  b.op(Op::ArrayDraw);
  b.put<uint32_t>(mode);
  b.put<uint32_t>(feeds | (indexed ? 0x80000000u : 0u));
  b.put<uint32_t>(uint32_t(count));
  for (size_t j = 0; j < count; ++j) putElement(b, r, feeds, indexAt(j));
}

void putDrawArrays(ListBuilder& b, const ResolvedArrays& r, GLenum mode, GLint first, GLsizei count) {
  if (first < 0) return;  // as api_arrays.cpp: nothing drawn
  putDraw(b, r, mode, false, size_t(count), [first](size_t j) { return size_t(first) + j; });
}

// The indices from client memory or the element array buffer, bounded as api_arrays.cpp bounds
// them (nothing read past the buffer's store).
void putDrawElements(ListBuilder& b, const ResolvedArrays& r, GLenum mode, GLsizei count, GLenum type,
                     const void* indices) {
  Context* ctx = Context::current();
  const size_t ib = indexBytes(type);
  const uint8_t* base = static_cast<const uint8_t*>(indices);
  size_t n = size_t(count);
  if (const auto& eb = ctx->arrays.va.elementBuffer) {
    const size_t off = reinterpret_cast<uintptr_t>(indices), bytes = eb->data.size();
    n = off >= bytes ? 0 : std::min(n, (bytes - off) / ib);
    base = eb->data.data() + std::min(off, bytes);
  } else if (!base) {
    n = 0;
  }
  putDraw(b, r, mode, true, n, [&](size_t j) {
    uint32_t v = 0;
    std::memcpy(&v, base + ib * j, ib);  // little-endian: the low bytes
    return size_t(v);
  });
}

// Errors common to glDrawElements and glDrawRangeElements, in api_arrays.cpp's order.
bool drawElementsValid(ListBuilder& b, GLenum mode, GLsizei count, GLenum type) {
  Context* ctx = Context::current();
  if (count < 0) return recordError(b, GL_INVALID_VALUE), false;
  if (!validMode(mode)) return recordError(b, GL_INVALID_ENUM), false;
  if (!indexBytes(type)) return recordError(b, GL_INVALID_ENUM), false;
  const auto& eb = ctx->arrays.va.elementBuffer;
  if (eb && eb->mapped) return recordError(b, GL_INVALID_OPERATION), false;
  return true;
}

}  // namespace

void compile_glArrayElement(ListBuilder& b, GLint a0) {
  ResolvedArrays r;
  if (!resolve(b, &r)) return;
  if (a0 < 0) return;
  const size_t i = size_t(a0);
  float v[4];
  if (r.enabled & (1u << kArrEdgeFlag)) {
    const ResolvedArray& a = r.a[kArrEdgeFlag];
    rec_glEdgeFlag(b, (i < a.count && a.base[i * a.stride] != 0) ? GL_TRUE : GL_FALSE);
  }
  for (unsigned m = r.enabled >> kArrTexCoord0; m; m &= m - 1) {
    const int u = __builtin_ctz(m);
    v[1] = 0.0f, v[2] = 0.0f, v[3] = 1.0f;
    readElement(r.a[kArrTexCoord0 + u], i, v);
    rec_glMultiTexCoord4f(b, GLenum(GL_TEXTURE0 + u), v[0], v[1], v[2], v[3]);
  }
  // glArrayElement converts signed normalized data as the immediate-mode commands do.
  if (r.enabled & (1u << kArrNormal)) {
    readElement(r.a[kArrNormal], i, v, true);
    rec_glNormal3f(b, v[0], v[1], v[2]);
  }
  if (r.enabled & (1u << kArrColor)) {
    v[3] = 1.0f;
    readElement(r.a[kArrColor], i, v, true);
    rec_glColor4f(b, v[0], v[1], v[2], v[3]);
  }
  if (r.enabled & 1u) {
    v[1] = 0.0f, v[2] = 0.0f, v[3] = 1.0f;
    readElement(r.a[kArrVertex], i, v);
    rec_glVertex4f(b, v[0], v[1], v[2], v[3]);
  }
}
void replay_glArrayElement(ListReader&, int) {}  // never recorded as itself

void compile_glDrawArrays(ListBuilder& b, GLenum a0, GLint a1, GLsizei a2) {
  if (a2 < 0) return recordError(b, GL_INVALID_VALUE);
  if (!validMode(a0)) return recordError(b, GL_INVALID_ENUM);
  ResolvedArrays r;
  if (!resolve(b, &r)) return;
  putDrawArrays(b, r, a0, a1, a2);
}
void replay_glDrawArrays(ListReader&, int) {}

void compile_glDrawElements(ListBuilder& b, GLenum a0, GLsizei a1, GLenum a2, const void* a3) {
  if (!drawElementsValid(b, a0, a1, a2)) return;
  ResolvedArrays r;
  if (!resolve(b, &r)) return;
  putDrawElements(b, r, a0, a1, a2, a3);
}
void replay_glDrawElements(ListReader&, int) {}

void compile_glDrawRangeElements(ListBuilder& b, GLenum a0, GLuint a1, GLuint a2, GLsizei a3, GLenum a4, const void* a5) {
  if (a2 < a1) return recordError(b, GL_INVALID_VALUE);
  compile_glDrawElements(b, a0, a3, a4, a5);
}
void replay_glDrawRangeElements(ListReader&, int) {}

void compile_glMultiDrawArrays(ListBuilder& b, GLenum a0, const GLint* a1, const GLsizei* a2, GLsizei a3) {
  if (a3 < 0) return recordError(b, GL_INVALID_VALUE);
  if (!validMode(a0)) return recordError(b, GL_INVALID_ENUM);
  if (a3 > 0 && (!a1 || !a2)) return;
  for (GLsizei i = 0; i < a3; ++i)
    if (a2[i] < 0) return recordError(b, GL_INVALID_VALUE);
  ResolvedArrays r;
  if (!resolve(b, &r)) return;
  for (GLsizei i = 0; i < a3; ++i) putDrawArrays(b, r, a0, a1[i], a2[i]);
}
void replay_glMultiDrawArrays(ListReader&, int) {}

void compile_glMultiDrawElements(ListBuilder& b, GLenum a0, const GLsizei* a1, GLenum a2, const void* const* a3, GLsizei a4) {
  if (a4 < 0) return recordError(b, GL_INVALID_VALUE);
  if (!validMode(a0) || !indexBytes(a2)) return recordError(b, GL_INVALID_ENUM);
  if (a4 > 0 && (!a1 || !a3)) return;
  for (GLsizei i = 0; i < a4; ++i)
    if (a1[i] < 0) return recordError(b, GL_INVALID_VALUE);
  for (GLsizei i = 0; i < a4; ++i) compile_glDrawElements(b, a0, a1[i], a2, a3[i]);
}
void replay_glMultiDrawElements(ListReader&, int) {}

// One recorded primitive: api_arrays.cpp's ArrayDraw::run on recorded attributes.
void replay_ArrayDraw(ListReader& r, int) {
  const GLenum mode = r.get<uint32_t>();
  const uint32_t bits = r.get<uint32_t>();
  const uint32_t count = r.get<uint32_t>();
  const uint32_t feeds = bits & ~0x80000000u;
  const int units = __builtin_popcount(feeds >> kArrTexCoord0);
  const size_t floats = ((feeds >> kArrEdgeFlag) & 1u) + 4u * unsigned(units) + ((feeds >> kArrNormal) & 1u) * 3u +
                        ((feeds >> kArrColor) & 1u) * 4u + 4u;
  const uint8_t* data = r.p;
  r.p += size_t(count) * floats * sizeof(float);
  Context* ctx = Context::current();
  if (!ctx) return;
  if (ctx->insideBeginEnd()) return ctx->recordError(GL_INVALID_OPERATION);
  const CurrentValues saved = ctx->st.current;
  const MaterialState savedMat[2] = {ctx->st.light.material[0], ctx->st.light.material[1]};
  ctx->flushVertices();
  ctx->inBeginEnd = true;
  ctx->beginBatch(mode);
  ctx->batch.indexed = (bits & 0x80000000u) != 0;
  ctx->batch.pos.reserve(count);
  CurrentValues& cur = ctx->st.current;
  auto next = [&data]() {
    float f;
    std::memcpy(&f, data, 4);
    data += 4;
    return f;
  };
  for (uint32_t j = 0; j < count; ++j) {
    if (feeds & (1u << kArrEdgeFlag)) cur.edgeFlag = next() != 0.0f ? GL_TRUE : GL_FALSE;
    for (unsigned m = feeds >> kArrTexCoord0; m; m &= m - 1) {
      const int u = __builtin_ctz(m);
      const float s = next(), t = next(), q = next(), w = next();
      cur.texCoord[u] = Vec4(s, t, q, w);
    }
    if (feeds & (1u << kArrNormal)) {
      const float x = next(), y = next(), z = next();
      cur.normal[0] = x, cur.normal[1] = y, cur.normal[2] = z;
    }
    if (feeds & (1u << kArrColor)) {
      const float cr = next(), cg = next(), cb = next(), ca = next();
      cur.color = Vec4(cr, cg, cb, ca);
      if (ctx->st.light.colorMaterial) ctx->st.light.trackColor(cur.color);
    }
    const float x = next(), y = next(), z = next(), w = next();
    emitVertex(*ctx, x, y, z, w);  // inside the batch begun above
  }
  ctx->inBeginEnd = false;
  ctx->flushBatch();
  ctx->flushVertices();
  ctx->batch.clear();
  ctx->st.current = saved;
  ctx->st.light.material[0] = savedMat[0];
  ctx->st.light.material[1] = savedMat[1];
}

}  // namespace gl_compat::dlist
