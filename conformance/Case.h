// conformance/Case.h — how a conformance case is declared.
//
// A case is one function issuing plain GL 1.x (+ GLU) calls. Every case source is compiled
// twice: into conf_ours (our headers, linked with gl_compat) and into conf_ref (Debian's
// headers, linked with -lOSMesa -lGLU only). Neither program knows which it is, except for
// the GL_COMPAT_OURS macro in the harness's main.
//
// Before draw() runs, the harness has made a fresh OSMesa RGBA context current on a
// width x height GL_UNSIGNED_BYTE buffer with 24 depth bits and 8 stencil bits, and cleared
// colour to the sentinel conf::kSentinel (so "drawn" pixels can be told from untouched ones),
// depth to 1.0 and stencil to 0. A case tagged "accum" also has a 16-bit accumulation buffer
// (OSMesaCreateContextExt's accumBits), whose contents are undefined until the case clears it.
// All other state is the GL default. After draw() the harness
// calls glFinish and records the buffer.
#pragma once
#include <GL/gl.h>
#include <GL/glu.h>

namespace conf {

struct Case {
  const char* name;   // unique, [a-z0-9_]
  const char* tags;   // space-separated feature tags, e.g. "fill-rule polygon-modes"
  int width, height;
  void (*draw)();
};

// The sentinel clear colour, as unorm8 RGBA.
inline constexpr unsigned char kSentinel[4] = {7, 11, 13, 127};

int registerCase(const Case& c);  // defined by the harness
// Records a named value (a queried integer, a glGetError result...) for the current case. The
// runner compares recorded values between the two programs exactly; a probe case may draw
// nothing and only record. Keys are unique within a case.
void record(const char* key, double value);
const Case* cases(int* count);    // all registered cases, in registration order

}  // namespace conf

#define CONF_CASE(NAME, TAGS, W, H)                                                   \
  static void NAME##_draw();                                                          \
  [[maybe_unused]] static const int NAME##_reg =                                      \
      ::conf::registerCase(::conf::Case{#NAME, TAGS, W, H, &NAME##_draw});            \
  static void NAME##_draw()
