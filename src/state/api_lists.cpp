// src/state/api_lists.cpp — display-list commands (GL 1.5 §5.4): glNewList, glEndList,
// glCallList, glCallLists, glListBase, glGenLists, glDeleteLists, glIsList, and their state for
// glGet (LIST_INDEX, LIST_MODE, LIST_BASE, MAX_LIST_NESTING; table 6.36). Which commands a list
// records is tools/list_commands.txt's business; the recording wrappers are generated
// (tools/gen_lists.py) and this file holds the hand-written side.
#include <algorithm>
#include <cstring>

#include "generated/ListOps.h"
#include "state/Context.h"
#include "state/dlist/ListBuilder.h"

using namespace gl_compat;

namespace gl_compat {

namespace {
}  // namespace

DisplayLists& listsOf(Context& ctx) {
  if (!ctx.lists) ctx.lists = std::make_shared<DisplayLists>();
  return *ctx.lists;
}

// glGet of the display-list state; false if pname is not one (api_get.cpp asks).
bool listStateQuery(Context& ctx, GLenum pname, double* out) {
  switch (pname) {
    case GL_LIST_INDEX: *out = ctx.compiling ? double(ctx.compiling->name) : 0.0; return true;
    case GL_LIST_MODE:
      // 0 outside glNewList/glEndList, as the reference reads it (Mesa: ListState.CurrentList ?
      // mode : 0).
      *out = !ctx.compiling ? 0.0 : ctx.compiling->execute ? double(GL_COMPILE_AND_EXECUTE) : double(GL_COMPILE);
      return true;
    case GL_LIST_BASE: *out = ctx.lists ? double(ctx.lists->base) : 0.0; return true;
    case GL_MAX_LIST_NESTING: *out = double(kMaxListNesting); return true;
    default: return false;
  }
}

// Makes `ctx` use the list name space of `share` (OSMesaCreateContext's sharelist); the list
// base stays the context's own.
void shareLists(Context& ctx, Context& share) { listsOf(ctx).names = listsOf(share).names; }

namespace dlist {

void callList(Context& ctx, GLuint name, int depth) {
  if (depth > kMaxListNesting) return;  // §5.4: deeper calls are ignored
  if (!ctx.lists) return;
  const auto& m = ctx.lists->names->lists;
  auto it = m.find(name);
  if (it == m.end()) return;
  // Holding the list: nothing a list records can delete it, but keep it alive regardless.
  const std::shared_ptr<const DisplayList> keep = it->second;
  ListReader r(*keep);
  replayStream(r, depth);
}

size_t callListsTypeBytes(GLenum type) {
  switch (type) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: case GL_2_BYTES: return type == GL_2_BYTES ? 2 : 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_3_BYTES: return 3;
    case GL_INT: case GL_UNSIGNED_INT: case GL_FLOAT: case GL_4_BYTES: return 4;
    default: return 0;
  }
}

// §5.4: the offset element i designates, before the list base is added.
bool listOffset(GLenum type, const void* lists, size_t i, GLuint* out) {
  const uint8_t* p = static_cast<const uint8_t*>(lists) + i * callListsTypeBytes(type);
  switch (type) {
    case GL_BYTE: { int8_t v; std::memcpy(&v, p, 1); *out = GLuint(GLint(v)); return true; }
    case GL_UNSIGNED_BYTE: *out = p[0]; return true;
    case GL_SHORT: { int16_t v; std::memcpy(&v, p, 2); *out = GLuint(GLint(v)); return true; }
    case GL_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); *out = v; return true; }
    case GL_INT: { int32_t v; std::memcpy(&v, p, 4); *out = GLuint(v); return true; }
    case GL_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); *out = v; return true; }
    case GL_FLOAT: { float v; std::memcpy(&v, p, 4); *out = GLuint(GLint(v)); return true; }
    // The n-byte types are big-endian byte sequences (§5.4).
    case GL_2_BYTES: *out = GLuint(p[0]) << 8 | p[1]; return true;
    case GL_3_BYTES: *out = GLuint(p[0]) << 16 | GLuint(p[1]) << 8 | p[2]; return true;
    case GL_4_BYTES: *out = GLuint(p[0]) << 24 | GLuint(p[1]) << 16 | GLuint(p[2]) << 8 | p[3]; return true;
    default: return false;
  }
}

}  // namespace dlist
}  // namespace gl_compat

extern "C" {

GLAPI void GLAPIENTRY glNewList(GLuint list, GLenum mode) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  // The reference's order of checks: name, mode, then a list already open.
  if (list == 0) return ctx->recordError(GL_INVALID_VALUE);
  if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE) return ctx->recordError(GL_INVALID_ENUM);
  if (ctx->compiling) return ctx->recordError(GL_INVALID_OPERATION);
  auto b = std::make_shared<ListBuilder>();
  b->name = list;
  b->execute = mode == GL_COMPILE_AND_EXECUTE;
  ctx->compiling = std::move(b);
}

GLAPI void GLAPIENTRY glEndList(void) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (!ctx->compiling) return ctx->recordError(GL_INVALID_OPERATION);
  auto l = std::make_shared<DisplayList>();
  l->code = std::move(ctx->compiling->code);
  l->code.shrink_to_fit();
  // Replaces a list of the same name only now (§5.4: "the new list replaces the old one at
  // EndList"); the old one lives until nobody replays it.
  listsOf(*ctx).names->lists[ctx->compiling->name] = std::move(l);
  ctx->compiling.reset();
}

// Executed (not compiled, see the generated wrapper): depth 1 for the application's call.
GLAPI void GLAPIENTRY glCallList(GLuint list) {
  GLC_CONTEXT_OR_RETURN();
  dlist::callList(*ctx, list, 1);
}

GLAPI void GLAPIENTRY glCallLists(GLsizei n, GLenum type, const void* lists) {
  GLC_CONTEXT_OR_RETURN();
  if (n < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!dlist::callListsTypeBytes(type)) return ctx->recordError(GL_INVALID_ENUM);
  if (!lists) return;
  for (GLsizei i = 0; i < n; ++i) {
    GLuint off;
    dlist::listOffset(type, lists, size_t(i), &off);
    // The base is read for every name: a called list may change it (§5.4).
    dlist::callList(*ctx, listsOf(*ctx).base + off, 1);
  }
}

GLAPI void GLAPIENTRY glListBase(GLuint base) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  listsOf(*ctx).base = base;
}

// §5.4: n contiguous unused names, each made an empty list; 0 when there is no such range.
GLAPI GLuint GLAPIENTRY glGenLists(GLsizei range) {
  GLC_CONTEXT_OR_RETURN(0);
  GLC_OUTSIDE_BEGIN_END(0);
  if (range < 0) return ctx->recordError(GL_INVALID_VALUE), 0;
  if (range == 0) return 0;
  ListNames& L = *listsOf(*ctx).names;
  // First fit above the highest name in use, then a scan from 1 for a gap.
  GLuint highest = 0;
  for (const auto& kv : L.lists) highest = std::max(highest, kv.first);
  GLuint first = 0;
  if (uint64_t(highest) + uint64_t(range) <= 0xffffffffull) {
    first = highest + 1;
  } else {
    uint64_t run = 0;
    for (uint64_t name = 1; name <= 0xffffffffull && !first; ++name) {
      run = L.lists.count(GLuint(name)) ? 0 : run + 1;
      if (run == uint64_t(range)) first = GLuint(name - run + 1);
    }
    if (!first) return 0;
  }
  const auto empty = std::make_shared<const DisplayList>();
  for (GLsizei i = 0; i < range; ++i) L.lists[first + GLuint(i)] = empty;
  return first;
}

GLAPI void GLAPIENTRY glDeleteLists(GLuint list, GLsizei range) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  if (range < 0) return ctx->recordError(GL_INVALID_VALUE);
  auto& m = listsOf(*ctx).names->lists;
  const uint64_t last = std::min<uint64_t>(uint64_t(list) + uint64_t(range), 0x100000000ull);
  if (uint64_t(range) > m.size()) {
    for (auto it = m.begin(); it != m.end();)
      it = (it->first >= list && it->first < last) ? m.erase(it) : std::next(it);
  } else {
    for (uint64_t name = list; name < last; ++name) m.erase(GLuint(name));
  }
}

GLAPI GLboolean GLAPIENTRY glIsList(GLuint list) {
  GLC_CONTEXT_OR_RETURN(GL_FALSE);
  GLC_OUTSIDE_BEGIN_END(GL_FALSE);
  return ctx->lists && ctx->lists->names->lists.count(list) ? GL_TRUE : GL_FALSE;
}

}  // extern "C"
