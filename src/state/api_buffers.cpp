// src/state/api_buffers.cpp — GL 1.5 buffer objects (§2.9): names, ARRAY_BUFFER and
// ELEMENT_ARRAY_BUFFER bindings, data stores, mapping, and their queries (§6.1.13, table 6.8).
// Names follow the reference (probed): glGenBuffers reserves names that glIsBuffer reports
// only once bound; new names continue after the highest name handed out.
#include <cstring>

#include "state/ArrayState.h"
#include "state/Context.h"

using namespace gl_compat;

namespace {

std::shared_ptr<BufferObject>* bindingOf(Context& ctx, GLenum target) {
  switch (target) {
    case GL_ARRAY_BUFFER: return &ctx.arrays.va.arrayBuffer;
    case GL_ELEMENT_ARRAY_BUFFER: return &ctx.arrays.va.elementBuffer;
    default: return nullptr;
  }
}

// The buffer bound to target, recording INVALID_ENUM for a bad target and INVALID_OPERATION
// when 0 is bound (§2.9); null on error.
BufferObject* boundBuffer(Context& ctx, GLenum target) {
  auto* b = bindingOf(ctx, target);
  if (!b) return ctx.recordError(GL_INVALID_ENUM), nullptr;
  if (!*b) return ctx.recordError(GL_INVALID_OPERATION), nullptr;
  return b->get();
}

bool validUsage(GLenum u) {
  switch (u) {
    case GL_STREAM_DRAW: case GL_STREAM_READ: case GL_STREAM_COPY:
    case GL_STATIC_DRAW: case GL_STATIC_READ: case GL_STATIC_COPY:
    case GL_DYNAMIC_DRAW: case GL_DYNAMIC_READ: case GL_DYNAMIC_COPY: return true;
    default: return false;
  }
}

// offset and size inside the store, without overflow.
bool rangeInside(const BufferObject& b, GLintptr offset, GLsizeiptr size) {
  return offset >= 0 && size >= 0 && size_t(offset) <= b.data.size() && size_t(size) <= b.data.size() - size_t(offset);
}

}  // namespace

extern "C" {

GLAPI void GLAPIENTRY glGenBuffers(GLsizei n, GLuint* buffers) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (n < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!buffers) return;
  ArrayState& as = ctx->arrays;
  for (GLsizei i = 0; i < n; ++i) {
    while (as.buffers.count(as.nextBufferName)) ++as.nextBufferName;
    buffers[i] = as.nextBufferName;
    as.buffers[as.nextBufferName++] = nullptr;  // reserved; the object comes at first bind
  }
}

GLAPI void GLAPIENTRY glDeleteBuffers(GLsizei n, const GLuint* buffers) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (n < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!buffers) return;
  VertexArrayState& va = ctx->arrays.va;
  for (GLsizei i = 0; i < n; ++i) {
    auto it = ctx->arrays.buffers.find(buffers[i]);
    if (buffers[i] == 0 || it == ctx->arrays.buffers.end()) continue;
    if (const auto& obj = it->second) {
      obj->deleted = true;  // arrays that point into it read 0 as their binding (ArrayState.h)
      obj->mapped = false;  // deleting a mapped buffer unmaps it (§2.9)
      if (va.arrayBuffer == obj) va.arrayBuffer.reset();
      if (va.elementBuffer == obj) va.elementBuffer.reset();
    }
    ctx->arrays.buffers.erase(it);
  }
}

GLAPI GLboolean GLAPIENTRY glIsBuffer(GLuint buffer) {
  GLC_CONTEXT_OR_RETURN(GL_FALSE);
  GLC_OUTSIDE_BEGIN_END(GL_FALSE);
  auto it = ctx->arrays.buffers.find(buffer);
  return it != ctx->arrays.buffers.end() && it->second ? GL_TRUE : GL_FALSE;
}

GLAPI void GLAPIENTRY glBindBuffer(GLenum target, GLuint buffer) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  auto* b = bindingOf(*ctx, target);
  if (!b) return ctx->recordError(GL_INVALID_ENUM);
  if (buffer == 0) return b->reset();
  auto& slot = ctx->arrays.buffers[buffer];  // binding an unused name creates it (§2.9)
  if (!slot) {
    slot = std::make_shared<BufferObject>();
    slot->name = buffer;
  }
  *b = slot;
}

GLAPI void GLAPIENTRY glBufferData(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!bindingOf(*ctx, target)) return ctx->recordError(GL_INVALID_ENUM);
  if (size < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!validUsage(usage)) return ctx->recordError(GL_INVALID_ENUM);
  BufferObject* b = boundBuffer(*ctx, target);
  if (!b) return;
  // A new store: any mapping ends (§2.9.1 "the previous contents are deleted"); the store is
  // zero-filled when no data is given, so a draw from it reads defined values.
  std::vector<uint8_t> store(size_t(size), 0);
  if (data && size) std::memcpy(store.data(), data, size_t(size));
  b->data.swap(store);
  b->usage = usage;
  b->mapped = false;
  b->access = GL_READ_WRITE;
}

GLAPI void GLAPIENTRY glBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  BufferObject* b = boundBuffer(*ctx, target);
  if (!b) return;
  if (!rangeInside(*b, offset, size)) return ctx->recordError(GL_INVALID_VALUE);
  if (b->mapped) return ctx->recordError(GL_INVALID_OPERATION);
  if (data && size) std::memcpy(b->data.data() + offset, data, size_t(size));
}

GLAPI void GLAPIENTRY glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  BufferObject* b = boundBuffer(*ctx, target);
  if (!b) return;
  if (!rangeInside(*b, offset, size)) return ctx->recordError(GL_INVALID_VALUE);
  if (b->mapped) return ctx->recordError(GL_INVALID_OPERATION);
  if (data && size) std::memcpy(data, b->data.data() + offset, size_t(size));
}

GLAPI void* GLAPIENTRY glMapBuffer(GLenum target, GLenum access) {
  GLC_CONTEXT_OR_RETURN(nullptr);
  GLC_OUTSIDE_BEGIN_END(nullptr);
  if (!bindingOf(*ctx, target)) return ctx->recordError(GL_INVALID_ENUM), nullptr;
  if (access != GL_READ_ONLY && access != GL_WRITE_ONLY && access != GL_READ_WRITE)
    return ctx->recordError(GL_INVALID_ENUM), nullptr;
  BufferObject* b = boundBuffer(*ctx, target);
  if (!b) return nullptr;
  if (b->mapped) return ctx->recordError(GL_INVALID_OPERATION), nullptr;
  b->mapped = true;
  b->access = access;
  // The store itself: it does not move while mapped (glBufferData, which would move it, ends
  // the mapping). An empty store maps to a valid pointer nobody may dereference.
  return b->data.data();
}

GLAPI GLboolean GLAPIENTRY glUnmapBuffer(GLenum target) {
  GLC_CONTEXT_OR_RETURN(GL_FALSE);
  GLC_OUTSIDE_BEGIN_END(GL_FALSE);
  BufferObject* b = boundBuffer(*ctx, target);
  if (!b) return GL_FALSE;
  if (!b->mapped) return ctx->recordError(GL_INVALID_OPERATION), GL_FALSE;
  b->mapped = false;
  return GL_TRUE;  // the store never becomes corrupt here
}

GLAPI void GLAPIENTRY glGetBufferParameteriv(GLenum target, GLenum pname, GLint* params) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!bindingOf(*ctx, target)) return ctx->recordError(GL_INVALID_ENUM);
  if (pname != GL_BUFFER_SIZE && pname != GL_BUFFER_USAGE && pname != GL_BUFFER_ACCESS && pname != GL_BUFFER_MAPPED)
    return ctx->recordError(GL_INVALID_ENUM);
  BufferObject* b = boundBuffer(*ctx, target);
  if (!b || !params) return;
  switch (pname) {
    case GL_BUFFER_SIZE: *params = GLint(b->data.size()); break;
    case GL_BUFFER_USAGE: *params = GLint(b->usage); break;
    case GL_BUFFER_ACCESS: *params = GLint(b->access); break;
    default: *params = b->mapped ? GL_TRUE : GL_FALSE; break;
  }
}

GLAPI void GLAPIENTRY glGetBufferPointerv(GLenum target, GLenum pname, void** params) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!bindingOf(*ctx, target) || pname != GL_BUFFER_MAP_POINTER) return ctx->recordError(GL_INVALID_ENUM);
  BufferObject* b = boundBuffer(*ctx, target);
  if (!b || !params) return;
  *params = b->mapped ? b->data.data() : nullptr;
}

}  // extern "C"
