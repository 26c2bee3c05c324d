// conformance/programs/GlInfo.cpp — conf_glinfo_ours / conf_glinfo_ref: prints what a GL program
// sees, for the runner's program mode (runner_programs.cpp), which needs both sides' GL_VERSION and
// GL_EXTENSIONS to build the reference's MESA_GL_VERSION_OVERRIDE and MESA_EXTENSION_OVERRIDE, and
// to check afterwards that the overrides took hold. The context is made the way the GLUT library
// makes a window's (OSMesaCreateContextExt, RGBA, depth and stencil), so a GLUT program sees the same.
//
// Output (stdout), one per line: version=..., renderer=..., extension=NAME for each extension.
// Exit status 3 when no context can be made current.
#include <GL/osmesa.h>

#include <cstdio>
#include <sstream>
#include <string>

int main() {
  unsigned char px[4 * 4 * 4];
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!ctx || !OSMesaMakeCurrent(ctx, px, GL_UNSIGNED_BYTE, 4, 4)) {
    std::fprintf(stderr, "conf_glinfo: cannot make an OSMesa context current\n");
    if (ctx) OSMesaDestroyContext(ctx);
    return 3;
  }
  auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
  };
  std::printf("version=%s\nrenderer=%s\n", str(GL_VERSION).c_str(), str(GL_RENDERER).c_str());
  std::istringstream in(str(GL_EXTENSIONS));
  for (std::string e; in >> e;) std::printf("extension=%s\n", e.c_str());
  OSMesaDestroyContext(ctx);
  return 0;
}
