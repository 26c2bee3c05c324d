// src/glut/Glew.cpp — the GLEW front (include/gl_compat/GL/glew.h). Nothing is loaded: every
// entry point is gl_compat's own. glewInit reads glGetString(GL_EXTENSIONS) of the current
// context and sets each flag to whether the list names it; the GL version flags follow
// glGetString(GL_VERSION) (gl_compat: 1.5).
#include <GL/glew.h>

#include <cstdio>
#include <cstring>
#include <string>

extern "C" {
#define GL_COMPAT_GLEW_DEFINE(name) GLboolean __GLEW_##name = GL_FALSE;
GL_COMPAT_GLEW_EXTENSIONS(GL_COMPAT_GLEW_DEFINE)
#undef GL_COMPAT_GLEW_DEFINE
GLboolean __GLEW_VERSION_1_1 = GL_FALSE;
GLboolean __GLEW_VERSION_1_2 = GL_FALSE;
GLboolean __GLEW_VERSION_1_2_1 = GL_FALSE;
GLboolean __GLEW_VERSION_1_3 = GL_FALSE;
GLboolean __GLEW_VERSION_1_4 = GL_FALSE;
GLboolean __GLEW_VERSION_1_5 = GL_FALSE;
GLboolean __GLEW_VERSION_2_0 = GL_FALSE;
GLboolean __GLEW_VERSION_2_1 = GL_FALSE;
GLboolean __GLEW_VERSION_3_0 = GL_FALSE;
GLboolean glewExperimental = GL_FALSE;
}

namespace {

bool listed(const char* list, const char* name) {
  if (!list || !name || !*name) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// 15 (GL 1.5) with a current context, 0 without one.
int glVersion() { return glGetString(GL_VERSION) ? 15 : 0; }

bool versionSupported(const char* name, int version) {
  int major = 0, minor = 0;
  if (std::sscanf(name, "GL_VERSION_%d_%d", &major, &minor) != 2) return false;
  return major * 10 + minor <= version;
}

}  // namespace

extern "C" {

GLenum glewInit(void) {
  const char* ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  const int v = glVersion();
  // GLEW needs a current context to answer; without one it reports GLEW_ERROR_NO_GL_VERSION.
  if (v == 0) return GLEW_ERROR_NO_GL_VERSION;
#define GL_COMPAT_GLEW_SET(name) __GLEW_##name = listed(ext, "GL_" #name) ? GL_TRUE : GL_FALSE;
  GL_COMPAT_GLEW_EXTENSIONS(GL_COMPAT_GLEW_SET)
#undef GL_COMPAT_GLEW_SET
  __GLEW_VERSION_1_1 = v >= 11;
  __GLEW_VERSION_1_2 = __GLEW_VERSION_1_2_1 = v >= 12;
  __GLEW_VERSION_1_3 = v >= 13;
  __GLEW_VERSION_1_4 = v >= 14;
  __GLEW_VERSION_1_5 = v >= 15;
  __GLEW_VERSION_2_0 = v >= 20;
  __GLEW_VERSION_2_1 = v >= 21;
  __GLEW_VERSION_3_0 = v >= 30;
  return GLEW_OK;
}

GLboolean glewGetExtension(const char* name) {
  return listed(reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS)), name) ? GL_TRUE : GL_FALSE;
}

GLboolean glewIsSupported(const char* names) {
  if (!names) return GL_FALSE;
  const int v = glVersion();
  const char* ext = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  bool any = false;
  for (const char* p = names; *p;) {
    while (*p == ' ') ++p;
    const char* e = p;
    while (*e && *e != ' ') ++e;
    if (e == p) break;
    const std::string one(p, e);
    any = true;
    if (one.rfind("GL_VERSION_", 0) == 0 ? !versionSupported(one.c_str(), v) : !listed(ext, one.c_str()))
      return GL_FALSE;
    p = e;
  }
  return any ? GL_TRUE : GL_FALSE;
}

const GLubyte* glewGetErrorString(GLenum error) {
  switch (error) {
    case GLEW_OK: return reinterpret_cast<const GLubyte*>("No error");
    case GLEW_ERROR_NO_GL_VERSION: return reinterpret_cast<const GLubyte*>("Missing GL version");
    case GLEW_ERROR_GL_VERSION_10_ONLY: return reinterpret_cast<const GLubyte*>("GL 1.1 and up are not supported");
    case GLEW_ERROR_GLX_VERSION_11_ONLY: return reinterpret_cast<const GLubyte*>("GLX 1.2 and up are not supported");
    default: return reinterpret_cast<const GLubyte*>("Unknown error");
  }
}

const GLubyte* glewGetString(GLenum name) {
  return name == GLEW_VERSION ? reinterpret_cast<const GLubyte*>("2.2.0") : nullptr;
}

}  // extern "C"
