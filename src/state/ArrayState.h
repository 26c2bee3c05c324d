// src/state/ArrayState.h — client vertex arrays (GL 1.5 §2.8, table 6.6-6.7), buffer objects and
// their name space (§2.9, table 6.8), and the client attribute stack (§6.1.14, table 6.40).
#pragma once
#include <GL/gl.h>

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "state/GLState.h"

namespace gl_compat {

// A buffer object (§2.9): its data store and the state of table 6.8.
struct BufferObject {
  GLuint name = 0;
  std::vector<uint8_t> data;
  GLenum usage = GL_STATIC_DRAW;
  GLenum access = GL_READ_WRITE;
  bool mapped = false;
  bool deleted = false;  // its name was deleted while an array still points into it
};

// One vertex array (§2.8): the pointer is a client address, or an offset into `buffer` when
// the array was specified with a buffer bound to ARRAY_BUFFER (§2.9.1). Deleting the buffer
// resets the array's binding to 0 (§2.9, probed on the reference: COLOR_ARRAY_BUFFER_BINDING
// reads 0), which would turn the offset into a client pointer — the reference then reads
// address `offset` and crashes. Here the array keeps the storage (BufferObject::deleted) and
// keeps reading inside it, so bad input never reads outside memory.
struct ClientArray {
  GLboolean enabled = GL_FALSE;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;  // as specified (0 = tightly packed)
  const void* pointer = nullptr;
  std::shared_ptr<BufferObject> buffer;  // null: client memory
  GLboolean normalized = GL_FALSE;       // colours and normals of integer types (§2.8)
};

enum ArrayIndex : int {
  kArrVertex = 0,
  kArrNormal,
  kArrColor,
  kArrSecondaryColor,
  kArrFogCoord,
  kArrEdgeFlag,
  kArrIndex,
  kArrTexCoord0,  // + unit
  kArrCount = kArrTexCoord0 + kMaxTextureUnits,
};

// Client-side vertex array state: what CLIENT_VERTEX_ARRAY_BIT saves (§6.1.14).
struct VertexArrayState {
  ClientArray arr[kArrCount];
  GLuint clientActive = 0;  // glClientActiveTexture (saved with the arrays, probed)
  std::shared_ptr<BufferObject> arrayBuffer, elementBuffer;
  VertexArrayState() {
    arr[kArrNormal].size = 3;
    arr[kArrNormal].normalized = GL_TRUE;
    arr[kArrColor].normalized = GL_TRUE;
    arr[kArrSecondaryColor].size = 3;
    arr[kArrSecondaryColor].normalized = GL_TRUE;
    arr[kArrFogCoord].size = 1;
    arr[kArrEdgeFlag].size = 1;
    arr[kArrEdgeFlag].type = GL_UNSIGNED_BYTE;
    arr[kArrIndex].size = 1;
  }
};

inline constexpr int kMaxClientAttribDepth = 16;  // the reference's MAX_CLIENT_ATTRIB_STACK_DEPTH

struct ClientAttribEntry {
  GLbitfield mask = 0;
  PixelStoreModes pack, unpack;
  VertexArrayState arrays;
};

struct ArrayState {
  VertexArrayState va;
  // Buffer object names (§2.9): glGenBuffers reserves names, an object is created at first
  // bind. A reserved name without an object is mapped to null.
  std::map<GLuint, std::shared_ptr<BufferObject>> buffers;
  GLuint nextBufferName = 1;
  bool locked = false;  // EXT_compiled_vertex_array: a hint only
  GLint lockFirst = 0, lockCount = 0;
  std::vector<ClientAttribEntry> clientStack;
};

// Bytes of one element of a type, or 0 for a type no array accepts.
inline int typeBytes(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: return 4;
    case GL_DOUBLE: return 8;
    default: return 0;
  }
}

// The distance between consecutive elements (§2.8: stride 0 means tightly packed).
inline size_t effectiveStride(const ClientArray& a) {
  return a.stride ? size_t(a.stride) : size_t(a.size) * size_t(typeBytes(a.type));
}

}  // namespace gl_compat
