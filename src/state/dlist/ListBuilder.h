// src/state/dlist/ListBuilder.h — display lists as compact command streams (GL 1.5 §5.4): the
// list being compiled (ListBuilder), a compiled list (DisplayList), the name space shared by
// OSMesa share contexts (DisplayLists), and the reader replay walks a stream with.
//
// A stream is bytes: a 16-bit opcode (generated/ListOps.h, from tools/list_commands.txt), then
// the arguments by value, in order, unaligned (memcpy). A pointer argument is copied at compile
// time as a 32-bit element count (kNullArray for a null pointer) followed, at the next 8-byte
// offset, by the elements: replay passes the command a pointer into the stream, aligned for any
// GL type. One contiguous buffer per list, no per-command heap objects.
#pragma once
#include <GL/gl.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <unordered_map>
#include <vector>

#include "state/Context.h"

namespace gl_compat {

inline constexpr uint32_t kNullArray = 0xffffffffu;

struct DisplayList {
  std::vector<uint8_t> code;  // the command stream
};

// The list name space (§5.4): names in use map to their list. glGenLists makes empty lists, as
// the reference does (glIsList is true for a generated name before any glNewList).
struct ListNames {
  std::unordered_map<GLuint, std::shared_ptr<const DisplayList>> lists;
};

// A context's display-list state (Context::lists): the name space, shared with OSMesa share
// contexts, and the context's own list base (glListBase, table 6.36), which is not shared.
struct DisplayLists {
  std::shared_ptr<ListNames> names = std::make_shared<ListNames>();
  GLuint base = 0;
};

// The list between glNewList and glEndList. It becomes the named list at glEndList only, so a
// list being replaced stays callable while its successor compiles.
struct ListBuilder {
  GLuint name = 0;
  bool execute = false;  // GL_COMPILE_AND_EXECUTE
  std::vector<uint8_t> code;

  template <typename O>
  void op(O o) {
    put<uint16_t>(uint16_t(o));
  }
  template <typename T>
  void put(T v) {
    const size_t at = code.size();
    code.resize(at + sizeof(T));
    std::memcpy(code.data() + at, &v, sizeof(T));
  }
  // n elements from p (none read when p is null), zero-padded to `pad` elements so a command
  // reading more than the caller gave (an unknown pname) stays inside the stream.
  template <typename T>
  void putArray(const T* p, size_t n, size_t pad) {
    if (!p) return put<uint32_t>(kNullArray);
    const size_t stored = n > pad ? n : pad;
    put<uint32_t>(uint32_t(stored));
    size_t at = (code.size() + 7) & ~size_t(7);
    code.resize(at + stored * sizeof(T), 0);
    if (n) std::memcpy(code.data() + at, p, n * sizeof(T));
  }
};

// Walks a stream written by ListBuilder; `code` is 8-byte aligned (operator new's alignment).
struct ListReader {
  const uint8_t* base;
  const uint8_t* p;
  const uint8_t* end;
  explicit ListReader(const DisplayList& l)
      : base(l.code.data()), p(l.code.data()), end(l.code.data() + l.code.size()) {}
  bool atEnd() const { return p >= end; }
  template <typename O>
  O op() {
    return O(get<uint16_t>());
  }
  template <typename T>
  T get() {
    T v;
    std::memcpy(&v, p, sizeof(T));
    p += sizeof(T);
    return v;
  }
  template <typename T>
  const T* getArray() {
    const uint32_t n = get<uint32_t>();
    if (n == kNullArray) return nullptr;
    const size_t at = (size_t(p - base) + 7) & ~size_t(7);
    const T* a = reinterpret_cast<const T*>(base + at);
    p = base + at + size_t(n) * sizeof(T);
    return a;
  }
  uint32_t peekCount() const {  // the element count of the next getArray
    uint32_t n;
    std::memcpy(&n, p, 4);
    return n == kNullArray ? 0 : n;
  }
};

// api_lists.cpp: the context's list state (made on first use), glGet of LIST_INDEX, LIST_MODE,
// LIST_BASE and MAX_LIST_NESTING (false for any other pname), and OSMesa's sharelist.
DisplayLists& listsOf(Context& ctx);
bool listStateQuery(Context& ctx, GLenum pname, double* out);
void shareLists(Context& ctx, Context& share);

namespace dlist {

// The list the current context is compiling, or null: the only check an entry point makes
// outside glNewList/glEndList.
inline ListBuilder* compilingList() {
  Context* c = Context::current();
  return c ? c->compiling.get() : nullptr;
}

// Executes a list at nesting depth `depth` (1 for a list called by the application); beyond
// GL_MAX_LIST_NESTING the call does nothing (§5.4). Defined in api_lists.cpp.
void callList(Context& ctx, GLuint name, int depth);
// glCallLists' name arithmetic: element i of `lists` as `type` (§5.4), or false for a bad type.
bool listOffset(GLenum type, const void* lists, size_t i, GLuint* out);
// Bytes per element of a glCallLists type, 0 if the type is not one.
size_t callListsTypeBytes(GLenum type);

}  // namespace dlist
}  // namespace gl_compat
