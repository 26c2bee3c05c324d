// src/state/api_arrays.cpp — vertex arrays (GL 1.5 §2.8): the gl*Pointer commands,
// glInterleavedArrays (table 2.5), glEnable/DisableClientState, glArrayElement, glDrawArrays,
// glDrawElements, glDrawRangeElements, glMultiDraw*, glLockArraysEXT (a hint), glGetPointerv,
// and the array state queries (§6.1.11, tables 6.6–6.8). Errors and their behaviour inside
// glBegin/glEnd follow the reference (probed: every client-array command there is
// INVALID_OPERATION except glArrayElement).
#include <cstring>

#include "state/ArrayState.h"
#include "state/Context.h"
#include "state/SelectFeedback.h"
#include "state/api_vertex_impl.h"
#include "vertex/ArrayFetch.h"

using namespace gl_compat;

namespace gl_compat {
namespace {

// Table 2.4: the sizes and types each array accepts.
bool typeAllowed(int k, GLenum t) {
  const bool fl = t == GL_FLOAT || t == GL_DOUBLE;
  switch (k) {
    case kArrVertex: return fl || t == GL_SHORT || t == GL_INT;
    case kArrNormal: return fl || t == GL_BYTE || t == GL_SHORT || t == GL_INT;
    case kArrColor:
    case kArrSecondaryColor: return typeBytes(t) != 0;
    case kArrFogCoord: return fl;
    case kArrIndex: return fl || t == GL_UNSIGNED_BYTE || t == GL_SHORT || t == GL_INT;
    default: return fl || t == GL_SHORT || t == GL_INT;  // texture coordinates
  }
}
bool sizeAllowed(int k, GLint s) {
  switch (k) {
    case kArrVertex: return s >= 2 && s <= 4;
    case kArrNormal:
    case kArrSecondaryColor: return s == 3;
    case kArrColor: return s == 3 || s == 4;
    case kArrFogCoord:
    case kArrEdgeFlag:
    case kArrIndex: return s == 1;
    default: return s >= 1 && s <= 4;
  }
}

// Every error leaves the array as it was (§2.5).
void setPointer(int k, GLint size, GLenum type, GLsizei stride, const void* ptr) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!sizeAllowed(k, size) || stride < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!typeAllowed(k, type)) return ctx->recordError(GL_INVALID_ENUM);
  VertexArrayState& va = ctx->arrays.va;
  ClientArray& a = va.arr[k];
  a.size = size;
  a.type = type;
  a.stride = stride;
  a.pointer = ptr;
  a.buffer = va.arrayBuffer;  // §2.9.1: the binding at the time of the call
}

int clientStateIndex(Context& ctx, GLenum cap) {
  switch (cap) {
    case GL_VERTEX_ARRAY: return kArrVertex;
    case GL_NORMAL_ARRAY: return kArrNormal;
    case GL_COLOR_ARRAY: return kArrColor;
    case GL_SECONDARY_COLOR_ARRAY: return kArrSecondaryColor;
    case GL_FOG_COORD_ARRAY: return kArrFogCoord;
    case GL_EDGE_FLAG_ARRAY: return kArrEdgeFlag;
    case GL_INDEX_ARRAY: return kArrIndex;
    case GL_TEXTURE_COORD_ARRAY: return kArrTexCoord0 + int(ctx.st.tex.clientActive);
    default: return -1;
  }
}

void setClientState(GLenum cap, GLboolean on) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  const int k = clientStateIndex(*ctx, cap);
  if (k < 0) return ctx->recordError(GL_INVALID_ENUM);
  ctx->arrays.va.arr[k].enabled = on;
}

bool validMode(GLenum mode) { return mode <= GL_POLYGON; }

// The common part of every glDraw*: errors, then §2.8's glBegin / glArrayElement... / glEnd
// through the same VertexBatch as immediate mode. The current values the arrays set are
// restored afterwards, as the reference leaves them (probed: CURRENT_COLOR and a COLOR_MATERIAL
// tracked diffuse read the values from before glDrawArrays).
class ArrayDraw {
 public:
  explicit ArrayDraw(Context& c) : ctx(c) {}
  // False (with the error recorded) if the draw must not happen.
  bool begin(GLenum mode) {
    if (ctx.insideBeginEnd()) return ctx.recordError(GL_INVALID_OPERATION), false;
    if (!validMode(mode)) return ctx.recordError(GL_INVALID_ENUM), false;
    if (!resolveArrays(ctx.arrays.va, &r)) return ctx.recordError(GL_INVALID_OPERATION), false;
    this->mode = mode;
    return true;
  }
  template <typename IndexAt>
  void run(size_t count, IndexAt indexAt) {
    if (!(r.enabled & 1u) || count == 0) return;  // no vertex array: no vertices (§2.8)
    const CurrentValues saved = ctx.st.current;
    const MaterialState savedMat[2] = {ctx.st.light.material[0], ctx.st.light.material[1]};
    // One draw of its own: the reference never merges a glDraw* with immediate-mode quads, so
    // its quads split by their own clipping (Context::flushBatch, SPEC_NOTES 0).
    ctx.flushVertices();
    ctx.inBeginEnd = true;
    ctx.beginBatch(mode);
    ctx.batch.indexed = indexed;
    ctx.batch.pos.reserve(count);
    for (size_t j = 0; j < count; ++j) arrayElement(ctx, r, indexAt(j));
    ctx.inBeginEnd = false;
    ctx.flushBatch();
    ctx.flushVertices();
    ctx.batch.clear();
    ctx.st.current = saved;
    ctx.st.light.material[0] = savedMat[0];
    ctx.st.light.material[1] = savedMat[1];
  }

 private:
  Context& ctx;
  ResolvedArrays r;
  GLenum mode = GL_POINTS;

 public:
  bool indexed = false;  // glDrawElements & co (VertexBatch::indexed)
};

int indexBytes(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE: return 1;
    case GL_UNSIGNED_SHORT: return 2;
    case GL_UNSIGNED_INT: return 4;
    default: return 0;
  }
}

// The indices of a glDrawElements: from client memory, or from the element array buffer at
// offset `indices` (§2.9.2). Indices past the buffer's end are not read: the draw uses the
// whole indices the store holds (nothing outside memory).
void drawElements(Context& ctx, GLenum mode, GLsizei count, GLenum type, const void* indices) {
  ArrayDraw d(ctx);
  if (ctx.insideBeginEnd()) return ctx.recordError(GL_INVALID_OPERATION);
  if (count < 0) return ctx.recordError(GL_INVALID_VALUE);
  if (!validMode(mode)) return ctx.recordError(GL_INVALID_ENUM);
  const int ib = indexBytes(type);
  if (!ib) return ctx.recordError(GL_INVALID_ENUM);
  const uint8_t* base = static_cast<const uint8_t*>(indices);
  size_t n = size_t(count);
  if (const auto& eb = ctx.arrays.va.elementBuffer) {
    if (eb->mapped) return ctx.recordError(GL_INVALID_OPERATION);
    const size_t off = reinterpret_cast<uintptr_t>(indices), bytes = eb->data.size();
    n = off >= bytes ? 0 : std::min(n, (bytes - off) / size_t(ib));
    base = eb->data.data() + std::min(off, bytes);
  } else if (!base) {
    n = 0;
  }
  if (!d.begin(mode)) return;
  d.indexed = true;
  switch (type) {
    case GL_UNSIGNED_BYTE: d.run(n, [&](size_t j) { return size_t(base[j]); }); break;
    case GL_UNSIGNED_SHORT:
      d.run(n, [&](size_t j) { uint16_t v; std::memcpy(&v, base + 2 * j, 2); return size_t(v); });
      break;
    default:
      d.run(n, [&](size_t j) { uint32_t v; std::memcpy(&v, base + 4 * j, 4); return size_t(v); });
      break;
  }
}

void drawArrays(Context& ctx, GLenum mode, GLint first, GLsizei count) {
  if (ctx.insideBeginEnd()) return ctx.recordError(GL_INVALID_OPERATION);
  if (count < 0) return ctx.recordError(GL_INVALID_VALUE);
  ArrayDraw d(ctx);
  if (!d.begin(mode)) return;
  // A negative first is no error in GL 1.5 nor on the reference; its elements would lie before
  // the array, so nothing is drawn.
  if (first < 0) return;
  d.run(size_t(count), [first](size_t j) { return size_t(first) + j; });
}

}  // namespace

// glIsEnabled of a client state: 1/0, or -1 when cap is no client array.
int clientStateEnabled(Context& ctx, GLenum cap) {
  const int k = clientStateIndex(ctx, cap);
  return k < 0 ? -1 : ctx.arrays.va.arr[k].enabled ? 1 : 0;
}

GLuint bufferNameOf(const std::shared_ptr<BufferObject>& b) { return b && !b->deleted ? b->name : 0; }

// Array state for glGet (tables 6.6–6.8); false if pname is not array state. kind: 0 int,
// 1 bool.
bool arrayQuery(Context& ctx, GLenum pname, double* v, int* n, int* kind) {
  const VertexArrayState& va = ctx.arrays.va;
  const ClientArray& tc = va.arr[kArrTexCoord0 + ctx.st.tex.clientActive];
  *n = 1;
  *kind = 0;
  if (const int e = clientStateEnabled(ctx, pname); e >= 0) {
    *kind = 1;
    v[0] = e;
    return true;
  }
  const ClientArray* a = nullptr;
  enum { Size, Type, Stride, Binding } what;
  switch (pname) {
    case GL_VERTEX_ARRAY_SIZE: a = &va.arr[kArrVertex], what = Size; break;
    case GL_VERTEX_ARRAY_TYPE: a = &va.arr[kArrVertex], what = Type; break;
    case GL_VERTEX_ARRAY_STRIDE: a = &va.arr[kArrVertex], what = Stride; break;
    case GL_VERTEX_ARRAY_BUFFER_BINDING: a = &va.arr[kArrVertex], what = Binding; break;
    case GL_NORMAL_ARRAY_TYPE: a = &va.arr[kArrNormal], what = Type; break;
    case GL_NORMAL_ARRAY_STRIDE: a = &va.arr[kArrNormal], what = Stride; break;
    case GL_NORMAL_ARRAY_BUFFER_BINDING: a = &va.arr[kArrNormal], what = Binding; break;
    case GL_COLOR_ARRAY_SIZE: a = &va.arr[kArrColor], what = Size; break;
    case GL_COLOR_ARRAY_TYPE: a = &va.arr[kArrColor], what = Type; break;
    case GL_COLOR_ARRAY_STRIDE: a = &va.arr[kArrColor], what = Stride; break;
    case GL_COLOR_ARRAY_BUFFER_BINDING: a = &va.arr[kArrColor], what = Binding; break;
    case GL_SECONDARY_COLOR_ARRAY_SIZE: a = &va.arr[kArrSecondaryColor], what = Size; break;
    case GL_SECONDARY_COLOR_ARRAY_TYPE: a = &va.arr[kArrSecondaryColor], what = Type; break;
    case GL_SECONDARY_COLOR_ARRAY_STRIDE: a = &va.arr[kArrSecondaryColor], what = Stride; break;
    case GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING: a = &va.arr[kArrSecondaryColor], what = Binding; break;
    case GL_FOG_COORD_ARRAY_TYPE: a = &va.arr[kArrFogCoord], what = Type; break;
    case GL_FOG_COORD_ARRAY_STRIDE: a = &va.arr[kArrFogCoord], what = Stride; break;
    case GL_FOG_COORD_ARRAY_BUFFER_BINDING: a = &va.arr[kArrFogCoord], what = Binding; break;
    case GL_EDGE_FLAG_ARRAY_STRIDE: a = &va.arr[kArrEdgeFlag], what = Stride; break;
    case GL_EDGE_FLAG_ARRAY_BUFFER_BINDING: a = &va.arr[kArrEdgeFlag], what = Binding; break;
    case GL_INDEX_ARRAY_TYPE: a = &va.arr[kArrIndex], what = Type; break;
    case GL_INDEX_ARRAY_STRIDE: a = &va.arr[kArrIndex], what = Stride; break;
    case GL_INDEX_ARRAY_BUFFER_BINDING: a = &va.arr[kArrIndex], what = Binding; break;
    case GL_TEXTURE_COORD_ARRAY_SIZE: a = &tc, what = Size; break;
    case GL_TEXTURE_COORD_ARRAY_TYPE: a = &tc, what = Type; break;
    case GL_TEXTURE_COORD_ARRAY_STRIDE: a = &tc, what = Stride; break;
    case GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: a = &tc, what = Binding; break;
    case GL_ARRAY_BUFFER_BINDING: v[0] = bufferNameOf(va.arrayBuffer); return true;
    case GL_ELEMENT_ARRAY_BUFFER_BINDING: v[0] = bufferNameOf(va.elementBuffer); return true;
    case GL_CLIENT_ATTRIB_STACK_DEPTH: v[0] = double(ctx.arrays.clientStack.size()); return true;
    case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: v[0] = kMaxClientAttribDepth; return true;
    default: return false;
  }
  switch (what) {
    case Size: v[0] = a->size; break;
    case Type: v[0] = a->type; break;
    case Stride: v[0] = a->stride; break;
    case Binding: v[0] = bufferNameOf(a->buffer); break;
  }
  return true;
}

}  // namespace gl_compat

extern "C" {

GLAPI void GLAPIENTRY glVertexPointer(GLint size, GLenum type, GLsizei stride, const void* p) { setPointer(kArrVertex, size, type, stride, p); }
GLAPI void GLAPIENTRY glNormalPointer(GLenum type, GLsizei stride, const void* p) { setPointer(kArrNormal, 3, type, stride, p); }
GLAPI void GLAPIENTRY glColorPointer(GLint size, GLenum type, GLsizei stride, const void* p) { setPointer(kArrColor, size, type, stride, p); }
GLAPI void GLAPIENTRY glSecondaryColorPointer(GLint size, GLenum type, GLsizei stride, const void* p) { setPointer(kArrSecondaryColor, size, type, stride, p); }
GLAPI void GLAPIENTRY glFogCoordPointer(GLenum type, GLsizei stride, const void* p) { setPointer(kArrFogCoord, 1, type, stride, p); }
GLAPI void GLAPIENTRY glIndexPointer(GLenum type, GLsizei stride, const void* p) { setPointer(kArrIndex, 1, type, stride, p); }
GLAPI void GLAPIENTRY glEdgeFlagPointer(GLsizei stride, const void* p) { setPointer(kArrEdgeFlag, 1, GL_UNSIGNED_BYTE, stride, p); }
GLAPI void GLAPIENTRY glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const void* p) {
  GLC_CONTEXT_OR_RETURN();
  setPointer(kArrTexCoord0 + int(ctx->st.tex.clientActive), size, type, stride, p);
}

GLAPI void GLAPIENTRY glEnableClientState(GLenum cap) { setClientState(cap, GL_TRUE); }
GLAPI void GLAPIENTRY glDisableClientState(GLenum cap) { setClientState(cap, GL_FALSE); }

// Table 2.5. Sizes in bytes with f = sizeof(float) and c = 4 unsigned bytes (one float's size).
GLAPI void GLAPIENTRY glInterleavedArrays(GLenum format, GLsizei stride, const void* pointer) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  struct Fmt {
    GLenum f;
    int st, sc, sv;  // sizes (0: array disabled)
    GLenum tc;       // colour type
    bool en;
    int pc, pn, pv, s;  // offsets and stride, in floats (c = 1 float)
  };
  static constexpr Fmt kFormats[] = {
      {GL_V2F, 0, 0, 2, 0, false, 0, 0, 0, 2},
      {GL_V3F, 0, 0, 3, 0, false, 0, 0, 0, 3},
      {GL_C4UB_V2F, 0, 4, 2, GL_UNSIGNED_BYTE, false, 0, 0, 1, 3},
      {GL_C4UB_V3F, 0, 4, 3, GL_UNSIGNED_BYTE, false, 0, 0, 1, 4},
      {GL_C3F_V3F, 0, 3, 3, GL_FLOAT, false, 0, 0, 3, 6},
      {GL_N3F_V3F, 0, 0, 3, 0, true, 0, 0, 3, 6},
      {GL_C4F_N3F_V3F, 0, 4, 3, GL_FLOAT, true, 0, 4, 7, 10},
      {GL_T2F_V3F, 2, 0, 3, 0, false, 0, 0, 2, 5},
      {GL_T4F_V4F, 4, 0, 4, 0, false, 0, 0, 4, 8},
      {GL_T2F_C4UB_V3F, 2, 4, 3, GL_UNSIGNED_BYTE, false, 2, 0, 3, 6},
      {GL_T2F_C3F_V3F, 2, 3, 3, GL_FLOAT, false, 2, 0, 5, 8},
      {GL_T2F_N3F_V3F, 2, 0, 3, 0, true, 0, 2, 5, 8},
      {GL_T2F_C4F_N3F_V3F, 2, 4, 3, GL_FLOAT, true, 2, 6, 9, 12},
      {GL_T4F_C4F_N3F_V4F, 4, 4, 4, GL_FLOAT, true, 4, 8, 11, 15},
  };
  const Fmt* f = nullptr;
  for (const Fmt& k : kFormats)
    if (k.f == format) f = &k;
  if (!f) return ctx->recordError(GL_INVALID_ENUM);
  if (stride < 0) return ctx->recordError(GL_INVALID_VALUE);
  const GLsizei s = stride ? stride : GLsizei(f->s * sizeof(float));
  const uint8_t* p = static_cast<const uint8_t*>(pointer);
  VertexArrayState& va = ctx->arrays.va;
  auto set = [&](int k, int size, GLenum type, int offsetFloats) {
    ClientArray& a = va.arr[k];
    a.enabled = GL_TRUE;
    a.size = size;
    a.type = type;
    a.stride = s;
    a.pointer = p + offsetFloats * sizeof(float);
    a.buffer = va.arrayBuffer;
  };
  va.arr[kArrEdgeFlag].enabled = va.arr[kArrIndex].enabled = GL_FALSE;
  va.arr[kArrSecondaryColor].enabled = va.arr[kArrFogCoord].enabled = GL_FALSE;
  const int tcu = kArrTexCoord0 + int(ctx->st.tex.clientActive);
  if (f->st) set(tcu, f->st, GL_FLOAT, 0); else va.arr[tcu].enabled = GL_FALSE;
  if (f->sc) set(kArrColor, f->sc, f->tc, f->pc); else va.arr[kArrColor].enabled = GL_FALSE;
  if (f->en) set(kArrNormal, 3, GL_FLOAT, f->pn); else va.arr[kArrNormal].enabled = GL_FALSE;
  set(kArrVertex, f->sv, GL_FLOAT, f->pv);
}

GLAPI void GLAPIENTRY glArrayElement(GLint i) {
  GLC_CONTEXT_OR_RETURN();
  ResolvedArrays r;
  if (!resolveArrays(ctx->arrays.va, &r)) return ctx->recordError(GL_INVALID_OPERATION);
  if (i < 0) return;  // before the array: nothing to read
  r.immediateConversion = true;
  arrayElement(*ctx, r, size_t(i));
}

GLAPI void GLAPIENTRY glDrawArrays(GLenum mode, GLint first, GLsizei count) {
  GLC_CONTEXT_OR_RETURN();
  drawArrays(*ctx, mode, first, count);
}

GLAPI void GLAPIENTRY glDrawElements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
  GLC_CONTEXT_OR_RETURN();
  drawElements(*ctx, mode, count, type, indices);
}

// §2.8: start..end is a promise about the indices; the draw is DrawElements'. end < start is
// INVALID_VALUE. Indices outside the range are still drawn (the reference does not clip them).
GLAPI void GLAPIENTRY glDrawRangeElements(GLenum mode, GLuint start, GLuint end, GLsizei count, GLenum type, const void* indices) {
  GLC_CONTEXT_OR_RETURN();
  if (ctx->insideBeginEnd()) return ctx->recordError(GL_INVALID_OPERATION);
  if (end < start) return ctx->recordError(GL_INVALID_VALUE);
  drawElements(*ctx, mode, count, type, indices);
}

GLAPI void GLAPIENTRY glMultiDrawArrays(GLenum mode, const GLint* first, const GLsizei* count, GLsizei primcount) {
  GLC_CONTEXT_OR_RETURN();
  if (ctx->insideBeginEnd()) return ctx->recordError(GL_INVALID_OPERATION);
  if (primcount < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!validMode(mode)) return ctx->recordError(GL_INVALID_ENUM);
  if (primcount > 0 && (!first || !count)) return;
  for (GLsizei i = 0; i < primcount; ++i)
    if (count[i] < 0) return ctx->recordError(GL_INVALID_VALUE);  // checked before any draw
  for (GLsizei i = 0; i < primcount; ++i) drawArrays(*ctx, mode, first[i], count[i]);
}

GLAPI void GLAPIENTRY glMultiDrawElements(GLenum mode, const GLsizei* count, GLenum type, const void* const* indices, GLsizei primcount) {
  GLC_CONTEXT_OR_RETURN();
  if (ctx->insideBeginEnd()) return ctx->recordError(GL_INVALID_OPERATION);
  if (primcount < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!validMode(mode) || !indexBytes(type)) return ctx->recordError(GL_INVALID_ENUM);
  if (primcount > 0 && (!count || !indices)) return;
  for (GLsizei i = 0; i < primcount; ++i)
    if (count[i] < 0) return ctx->recordError(GL_INVALID_VALUE);
  for (GLsizei i = 0; i < primcount; ++i) drawElements(*ctx, mode, count[i], type, indices[i]);
}

// EXT_compiled_vertex_array: a hint; the errors are the reference's (probed: count < 0 or
// first < 0 INVALID_VALUE, lock while locked and unlock while unlocked INVALID_OPERATION).
GLAPI void GLAPIENTRY glLockArraysEXT(GLint first, GLsizei count) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (first < 0 || count <= 0) return ctx->recordError(GL_INVALID_VALUE);
  if (ctx->arrays.locked) return ctx->recordError(GL_INVALID_OPERATION);
  ctx->arrays.locked = true;
  ctx->arrays.lockFirst = first;
  ctx->arrays.lockCount = count;
}

GLAPI void GLAPIENTRY glUnlockArraysEXT(void) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!ctx->arrays.locked) return ctx->recordError(GL_INVALID_OPERATION);
  ctx->arrays.locked = false;
  ctx->arrays.lockFirst = ctx->arrays.lockCount = 0;
}

GLAPI void GLAPIENTRY glGetPointerv(GLenum pname, void** params) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!params) return;
  const VertexArrayState& va = ctx->arrays.va;
  int k;
  switch (pname) {
    case GL_VERTEX_ARRAY_POINTER: k = kArrVertex; break;
    case GL_NORMAL_ARRAY_POINTER: k = kArrNormal; break;
    case GL_COLOR_ARRAY_POINTER: k = kArrColor; break;
    case GL_SECONDARY_COLOR_ARRAY_POINTER: k = kArrSecondaryColor; break;
    case GL_FOG_COORD_ARRAY_POINTER: k = kArrFogCoord; break;
    case GL_EDGE_FLAG_ARRAY_POINTER: k = kArrEdgeFlag; break;
    case GL_INDEX_ARRAY_POINTER: k = kArrIndex; break;
    case GL_TEXTURE_COORD_ARRAY_POINTER: k = kArrTexCoord0 + int(ctx->st.tex.clientActive); break;
    case GL_FEEDBACK_BUFFER_POINTER:
    case GL_SELECTION_BUFFER_POINTER: *params = selectFeedbackPointer(*ctx, pname); return;
    default: return ctx->recordError(GL_INVALID_ENUM);
  }
  *params = const_cast<void*>(va.arr[k].pointer);
}

}  // extern "C"
