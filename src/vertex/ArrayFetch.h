// src/vertex/ArrayFetch.h — reading elements of the enabled vertex arrays (GL 1.5 §2.8) into
// the current values and the VertexBatch: every array type and size, the conversions of
// table 2.9, and the bounds of buffer-backed arrays.
#pragma once
#include <cstddef>
#include <cstdint>

#include "state/ArrayState.h"

namespace gl_compat {

class Context;

// One enabled array resolved for a draw: its first byte, its stride, and how many whole
// elements can be read (SIZE_MAX for client memory, whose extent the application vouches for).
struct ResolvedArray {
  const uint8_t* base = nullptr;
  size_t stride = 0;
  size_t count = SIZE_MAX;
  int size = 4;
  GLenum type = GL_FLOAT;
  bool normalized = false;
};

struct ResolvedArrays {
  uint32_t enabled = 0;  // bit ArrayIndex
  // glArrayElement converts signed normalized data as the immediate-mode commands do,
  // (2c + 1) / (2^b - 1); the glDraw* commands as the reference's vertex fetch does (probed,
  // ArrayFetch.cpp).
  bool immediateConversion = false;
  ResolvedArray a[kArrCount];
};

// Resolves the enabled arrays; false if one reads from a mapped buffer (the caller records
// INVALID_OPERATION, §2.9.3).
bool resolveArrays(const VertexArrayState& va, ResolvedArrays* out);

// Reads element i of an array into v[0..size-1] as float. An element outside a buffer's data
// store reads as zeros, as the reference's fetch does (probed: out-of-range indices give
// x = y = 0 with the missing components defaulted).
void readElement(const ResolvedArray& a, size_t i, float* v, bool immediateConversion = false);

// glArrayElement(i) (§2.8): the current values from each enabled array, then, when the vertex
// array is enabled, a vertex.
void arrayElement(Context& ctx, const ResolvedArrays& r, size_t i);

}  // namespace gl_compat
