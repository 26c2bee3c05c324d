// src/state/Unimplemented.cpp — the behaviour of not-yet-implemented entry points: one line on
// stderr per name per process, and GL_INVALID_OPERATION for GL calls (Unimplemented.h).
#include "state/Unimplemented.h"

#include <GL/gl.h>

#include <cstdio>
#include <mutex>
#include <set>
#include <string>
#include <string_view>

namespace gl_compat {
namespace {

// Returns true the first time it sees `name`. The set is the one piece of process-wide mutable
// state besides the current-context pointer: "printed once per process" is what it records.
bool firstTime(const char* name) {
  static std::mutex mutex;
  // Never destroyed: a stub may still run from another thread or an atexit handler.
  static auto* seen = new std::set<std::string, std::less<>>;
  std::lock_guard<std::mutex> lock(mutex);
  if (seen->find(std::string_view(name)) != seen->end()) return false;
  seen->emplace(name);
  return true;
}

void report(const char* name) {
  if (!name) name = "(null)";
  if (firstTime(name)) std::fprintf(stderr, "gl_compat: %s is not implemented\n", name);
}

}  // namespace

void unimplemented(const char* name) {
  report(name);
  recordCurrentError(GL_INVALID_OPERATION);
}

void unimplementedGlu(const char* name) { report(name); }

}  // namespace gl_compat
