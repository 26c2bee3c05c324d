// src/state/Unimplemented.h — what a declared entry point does before it is written: the
// generated stubs (build/src/generated/Dispatch.cpp, tools/gen_dispatch.py) call these.
#pragma once

namespace gl_compat {

// Records `error` on the current context, if there is one (GL 1.5 §2.5: the first error
// sticks until glGetError). Defined in src/state/Context.cpp.
void recordCurrentError(unsigned int error);

// A GL entry point that gl_compat declares but does not implement yet: records
// GL_INVALID_OPERATION on the current context and prints "gl_compat: <name> is not
// implemented" to stderr, once per process per name. Thread-safe.
void unimplemented(const char* name);

// The same for GLU: prints once per name; no GL error (GLU reports through return values:
// the stub returns GLU_INVALID_OPERATION or NULL).
void unimplementedGlu(const char* name);

}  // namespace gl_compat
