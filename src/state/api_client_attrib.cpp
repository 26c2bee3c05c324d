// src/state/api_client_attrib.cpp — glPushClientAttrib / glPopClientAttrib (GL 1.5 §6.1.14,
// table 6.40): CLIENT_PIXEL_STORE_BIT saves the pack and unpack modes, CLIENT_VERTEX_ARRAY_BIT
// the vertex array state (enables, pointers, their buffer bindings, ARRAY_BUFFER and
// ELEMENT_ARRAY_BUFFER bindings, and the client active texture unit, as the reference saves
// it, probed). Depth 16 (the reference's MAX_CLIENT_ATTRIB_STACK_DEPTH, probed): the 17th push
// is STACK_OVERFLOW, a pop of an empty stack STACK_UNDERFLOW; both change nothing.
#include "state/ArrayState.h"
#include "state/Context.h"

using namespace gl_compat;

extern "C" {

GLAPI void GLAPIENTRY glPushClientAttrib(GLbitfield mask) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  ArrayState& as = ctx->arrays;
  if (as.clientStack.size() >= size_t(kMaxClientAttribDepth)) return ctx->recordError(GL_STACK_OVERFLOW);
  ClientAttribEntry e;
  e.mask = mask;
  if (mask & GL_CLIENT_PIXEL_STORE_BIT) {
    e.pack = ctx->st.pack;
    e.unpack = ctx->st.unpack;
  }
  if (mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
    e.arrays = as.va;
    e.arrays.clientActive = ctx->st.tex.clientActive;
  }
  as.clientStack.push_back(std::move(e));
}

GLAPI void GLAPIENTRY glPopClientAttrib(void) {
  GLC_CONTEXT_OR_RETURN();
  GLC_OUTSIDE_BEGIN_END();
  ArrayState& as = ctx->arrays;
  if (as.clientStack.empty()) return ctx->recordError(GL_STACK_UNDERFLOW);
  ClientAttribEntry& e = as.clientStack.back();
  if (e.mask & GL_CLIENT_PIXEL_STORE_BIT) {
    ctx->st.pack = e.pack;
    ctx->st.unpack = e.unpack;
  }
  if (e.mask & GL_CLIENT_VERTEX_ARRAY_BIT) {
    // A buffer deleted since the push is not brought back to life by the pop: the saved
    // bindings to it read 0 (BufferObject::deleted), and ARRAY/ELEMENT bindings to it are reset.
    as.va = std::move(e.arrays);
    if (as.va.arrayBuffer && as.va.arrayBuffer->deleted) as.va.arrayBuffer.reset();
    if (as.va.elementBuffer && as.va.elementBuffer->deleted) as.va.elementBuffer.reset();
    ctx->st.tex.clientActive = as.va.clientActive;
  }
  as.clientStack.pop_back();
}

}  // extern "C"
