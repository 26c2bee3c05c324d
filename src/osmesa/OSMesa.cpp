// src/osmesa/OSMesa.cpp — the OSMesa context API on gl_compat contexts, with Mesa's semantics
// (SPEC_NOTES 0) except where Mesa is plainly broken:
//  - Debian's Mesa creates an OSMESA_BGR context but then fails OSMesaMakeCurrent on it; here
//    BGR works like RGB with the bytes swapped.
//  - Mesa's OSMesaGetProcAddress returns non-NULL for any gl-prefixed name; here it returns
//    NULL for names gl_compat does not implement, so feature checks tell the truth.
// A sharelist context shares its display-list name space (GL 1.5 §5.4, state/dlist/); texture
// objects are not shared yet.
#include <GL/osmesa.h>

#include <cstdio>

#include "state/Context.h"
#include "state/ProcTable.h"
#include "state/dlist/ListBuilder.h"

using namespace gl_compat;

namespace {

Context* fromHandle(OSMesaContext c) { return reinterpret_cast<Context*>(c); }
OSMesaContext toHandle(Context* c) { return reinterpret_cast<OSMesaContext>(c); }

bool validFormat(GLenum f) {
  return f == OSMESA_RGBA || f == OSMESA_BGRA || f == OSMESA_ARGB || f == OSMESA_RGB || f == OSMESA_BGR ||
         f == OSMESA_RGB_565;
}

OSMesaContext create(GLenum format, int depthBits, int stencilBits, int accumBits, OSMesaContext share) {
  if (!validFormat(format)) return nullptr;  // colour index is not supported, as on Mesa 22
  if (depthBits < 0 || stencilBits < 0 || accumBits < 0) return nullptr;
  // Depth 0/16/24; anything above 16 gives 24 (a request for 32 gives 24, as on Mesa).
  const int depth = depthBits == 0 ? 0 : depthBits <= 16 ? 16 : 24;
  const int stencil = stencilBits > 0 ? 8 : 0;
  const int accum = accumBits > 0 ? 16 : 0;
  Context* c = new Context(depth, stencil, accum, format);
  if (share) shareLists(*c, *fromHandle(share));
  return toHandle(c);
}

}  // namespace

extern "C" {

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContext(GLenum format, OSMesaContext sharelist) {
  return create(format, 24, 8, 0, sharelist);  // Mesa's defaults: DEFAULT_SOFTWARE_DEPTH_BITS, 8 stencil
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                                                      GLint accumBits, OSMesaContext sharelist) {
  return create(format, depthBits, stencilBits, accumBits, sharelist);
}

GLAPI OSMesaContext GLAPIENTRY OSMesaCreateContextAttribs(const int* attribs, OSMesaContext sharelist) {
  GLenum format = OSMESA_RGBA;
  int depth = 24, stencil = 8, accum = 0, profile = OSMESA_COMPAT_PROFILE, major = 1, minor = 0;
  for (int i = 0; attribs && attribs[i]; i += 2) {
    const int v = attribs[i + 1];
    switch (attribs[i]) {
      case OSMESA_FORMAT: format = GLenum(v); break;
      case OSMESA_DEPTH_BITS: depth = v; break;
      case OSMESA_STENCIL_BITS: stencil = v; break;
      case OSMESA_ACCUM_BITS: accum = v; break;
      case OSMESA_PROFILE: profile = v; break;
      case OSMESA_CONTEXT_MAJOR_VERSION: major = v; break;
      case OSMESA_CONTEXT_MINOR_VERSION: minor = v; break;
      default: return nullptr;
    }
  }
  // Only a compatibility context of a version we provide can be had.
  if (profile != OSMESA_COMPAT_PROFILE) return nullptr;
  if (major > 1 || (major == 1 && minor > 5)) return nullptr;
  return create(format, depth, stencil, accum, sharelist);
}

GLAPI void GLAPIENTRY OSMesaDestroyContext(OSMesaContext handle) {
  Context* c = fromHandle(handle);
  if (!c) return;
  if (Context::current() == c) Context::setCurrent(nullptr);
  delete c;
}

GLAPI GLboolean GLAPIENTRY OSMesaMakeCurrent(OSMesaContext handle, void* buffer, GLenum type, GLsizei width,
                                             GLsizei height) {
  Context* c = fromHandle(handle);
  if (!c) {  // OSMesaMakeCurrent(NULL, ...) releases the current context
    if (Context* old = Context::current()) old->flushToUser();
    Context::setCurrent(nullptr);
    return GL_TRUE;
  }
  if (!buffer || width < 1 || height < 1 || width > kMaxFramebufferDim || height > kMaxFramebufferDim)
    return GL_FALSE;
  const bool is565 = c->osmesaFormat == OSMESA_RGB_565;
  if (is565 ? type != GL_UNSIGNED_SHORT_5_6_5 : type != GL_UNSIGNED_BYTE) {
    if (type == GL_FLOAT || type == GL_UNSIGNED_SHORT)
      reportMissingOnce("OSMesaMakeCurrent with a GL_FLOAT or GL_UNSIGNED_SHORT buffer");
    return GL_FALSE;
  }
  if (Context* old = Context::current(); old && old != c) old->flushToUser();
  c->flushVertices();  // draws held back for the old buffer go to the old buffer
  c->fb.user.pixels = buffer;
  c->fb.user.format = c->osmesaFormat;
  c->fb.user.type = type;
  c->fb.resize(width, height);
  c->markDirty(kDirtyAll);
  Context::setCurrent(c);
  if (!c->everCurrent) {
    // The first time a context is made current, viewport and scissor take the buffer's size
    // (GL 1.5 §2.11.1, §4.1.2).
    c->everCurrent = true;
    c->st.viewport[0] = c->st.viewport[1] = 0;
    c->st.viewport[2] = width;
    c->st.viewport[3] = height;
    c->st.scissor[0] = c->st.scissor[1] = 0;
    c->st.scissor[2] = width;
    c->st.scissor[3] = height;
  }
  return GL_TRUE;
}

GLAPI OSMesaContext GLAPIENTRY OSMesaGetCurrentContext(void) { return toHandle(Context::current()); }

GLAPI void GLAPIENTRY OSMesaPixelStore(GLint pname, GLint value) {
  Context* c = Context::current();
  if (!c) return;
  switch (pname) {
    case OSMESA_ROW_LENGTH:
      if (value < 0) return c->recordError(GL_INVALID_VALUE);
      c->fb.user.rowLength = value;
      break;
    case OSMESA_Y_UP: c->fb.user.yUp = value != 0; break;
    default: c->recordError(GL_INVALID_ENUM); break;
  }
}

GLAPI void GLAPIENTRY OSMesaGetIntegerv(GLint pname, GLint* value) {
  Context* c = Context::current();
  if (!c || !value) return;
  switch (pname) {
    case OSMESA_WIDTH: *value = c->fb.width; break;
    case OSMESA_HEIGHT: *value = c->fb.height; break;
    case OSMESA_FORMAT: *value = GLint(c->osmesaFormat); break;
    case OSMESA_TYPE: *value = GLint(c->fb.user.type); break;
    case OSMESA_ROW_LENGTH: *value = c->fb.user.rowLength; break;
    case OSMESA_Y_UP: *value = c->fb.user.yUp ? 1 : 0; break;
    case OSMESA_MAX_WIDTH: *value = kMaxFramebufferDim; break;
    case OSMESA_MAX_HEIGHT: *value = kMaxFramebufferDim; break;
    default: c->recordError(GL_INVALID_ENUM); break;
  }
}

GLAPI GLboolean GLAPIENTRY OSMesaGetDepthBuffer(OSMesaContext handle, GLint* width, GLint* height,
                                                GLint* bytesPerValue, void** buffer) {
  Context* c = fromHandle(handle);
  if (!c || !c->fb.depthBits || c->fb.width == 0) {
    if (width) *width = 0;
    if (height) *height = 0;
    if (bytesPerValue) *bytesPerValue = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  }
  if (width) *width = c->fb.width;
  if (height) *height = c->fb.height;
  // 16-bit depth: 2 bytes a value; 24-bit: 4 bytes, depth in the low 24 bits. Row 0 is the
  // bottom row.
  if (bytesPerValue) *bytesPerValue = c->fb.depthBits == 16 ? 2 : 4;
  if (buffer)
    *buffer = c->fb.depthBits == 16 ? static_cast<void*>(c->fb.depth16.data())
                                    : static_cast<void*>(c->fb.depth32.data());
  return GL_TRUE;
}

GLAPI GLboolean GLAPIENTRY OSMesaGetColorBuffer(OSMesaContext handle, GLint* width, GLint* height, GLint* format,
                                                void** buffer) {
  Context* c = fromHandle(handle);
  if (!c || !c->fb.user.pixels) {
    if (width) *width = 0;
    if (height) *height = 0;
    if (format) *format = 0;
    if (buffer) *buffer = nullptr;
    return GL_FALSE;
  }
  c->flushToUser();  // the caller reads its buffer: bring it up to date
  if (width) *width = c->fb.width;
  if (height) *height = c->fb.height;
  if (format) *format = GLint(c->osmesaFormat);
  if (buffer) *buffer = c->fb.user.pixels;
  return GL_TRUE;
}

GLAPI OSMESAproc GLAPIENTRY OSMesaGetProcAddress(const char* name) {
  if (!name) return nullptr;
  return reinterpret_cast<OSMESAproc>(lookupProc(name));
}

GLAPI void GLAPIENTRY OSMesaColorClamp(GLboolean) {
  // Colours are always clamped in a unorm8 buffer; the call is accepted (Mesa: a no-op here too).
}

GLAPI void GLAPIENTRY OSMesaPostprocess(OSMesaContext, const char*, GLuint) {
  reportMissingOnce("OSMesaPostprocess");
}

}  // extern "C"
