// src/state/dlist/ListCalls.cpp — the hand-written recorders and replayers of
// tools/list_commands.txt's custom and internal commands that are about lists themselves:
// glCallList and glCallLists inside a list (nesting depth, GL_MAX_LIST_NESTING, §5.4), the
// deferred error opcode, and the element counts of the pname-taking vector commands.
#include "generated/ListOps.h"
#include "state/dlist/ListBuilder.h"

namespace gl_compat::dlist {

size_t pnameCount(GLenum pname) {
  switch (pname) {
    // glLight / glMaterial (tables 2.10, 2.11)
    case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE: return 4;
    case GL_SPOT_DIRECTION: case GL_COLOR_INDEXES: return 3;
    case GL_LIGHT_MODEL_AMBIENT: return 4;               // glLightModel
    case GL_TEXTURE_ENV_COLOR: return 4;                 // glTexEnv
    case GL_OBJECT_PLANE: case GL_EYE_PLANE: return 4;   // glTexGen
    case GL_TEXTURE_BORDER_COLOR: return 4;              // glTexParameter
    case GL_FOG_COLOR: return 4;                         // glFog
    case GL_POINT_DISTANCE_ATTENUATION: return 3;        // glPointParameter
    default: return 1;  // one value; the stream pads to 16 whatever the command reads
  }
}

// glCallList inside a list: replayed one level deeper (§5.4: a list calling itself ends at the
// nesting limit).
void compile_glCallList(ListBuilder& b, GLuint a0) {
  b.op(Op::glCallList);
  b.put<GLuint>(a0);
}
void replay_glCallList(ListReader& r, int depth) {
  const GLuint name = r.get<GLuint>();
  if (Context* ctx = Context::current()) callList(*ctx, name, depth + 1);
}

// glCallLists inside a list: the names are copied at compile time; n and type are checked when
// the list executes (§5.4: errors of compiled commands happen at execution). The base is the
// one current at execution (glListBase is itself compiled).
void compile_glCallLists(ListBuilder& b, GLsizei a0, GLenum a1, const void* a2) {
  b.op(Op::glCallLists);
  b.put<GLsizei>(a0);
  b.put<GLenum>(a1);
  const size_t bytes = a0 > 0 ? size_t(a0) * callListsTypeBytes(a1) : 0;
  b.putArray<uint8_t>(static_cast<const uint8_t*>(a2), a2 ? bytes : 0, 0);
}
void replay_glCallLists(ListReader& r, int depth) {
  const GLsizei n = r.get<GLsizei>();
  const GLenum type = r.get<GLenum>();
  const uint8_t* names = r.getArray<uint8_t>();
  Context* ctx = Context::current();
  if (!ctx) return;
  if (n < 0) return ctx->recordError(GL_INVALID_VALUE);
  if (!callListsTypeBytes(type)) return ctx->recordError(GL_INVALID_ENUM);
  if (!names) return;
  for (GLsizei i = 0; i < n; ++i) {
    GLuint off;
    listOffset(type, names, size_t(i), &off);
    callList(*ctx, listsOf(*ctx).base + off, depth + 1);
  }
}

void replay_Error(ListReader& r, int /*depth*/) {
  const GLenum e = r.get<GLenum>();
  if (Context* ctx = Context::current()) ctx->recordError(e);
}

}  // namespace gl_compat::dlist
