/* tests/headers/HeadersCompile.c — proves the public headers work as legacy code uses them:
 * <GL/gl.h>, <GL/glext.h> and <GL/glu.h> compile as C99 and (copied to a .cpp) as C++20, with
 * and without GL_GLEXT_PROTOTYPES, and entry points are real functions whose addresses can be
 * taken and linked. Nothing is called. Exit status 0 when every address is non-null.
 * Built by tests/headers/HeadersCompile.cmake. */
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <gl_compat_texmap.h>

#include <stdio.h>

/* Features and extensions that must be declared (each macro is defined with its declarations). */
#if !defined(GL_VERSION_1_1) || !defined(GL_VERSION_1_3) || !defined(GL_VERSION_1_5)
#error "GL_VERSION_1_x missing"
#endif
#if !defined(GL_ARB_multitexture) || !defined(GL_ARB_imaging) || !defined(GL_ARB_vertex_buffer_object)
#error "ARB extensions missing"
#endif
#if !defined(GL_EXT_texture3D) || !defined(GL_EXT_texture_cube_map) || !defined(GL_SGIS_generate_mipmap)
#error "EXT/SGIS extensions missing"
#endif
#if !defined(GL_GLEXT_VERSION) || !defined(GLU_VERSION_1_3) || !defined(__gl_h_) || !defined(__GL_H__)
#error "version macros or include guards missing"
#endif

/* Tokens legacy code uses (a typo in a header would fail here). */
static const GLenum kTokens[] = {
    GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, GL_TEXTURE_CUBE_MAP_ARB, GL_TEXTURE_CUBE_MAP_EXT,
    GL_COMBINE_EXT, GL_COMBINE_ARB, GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, GL_GENERATE_MIPMAP_SGIS,
    GL_BGRA_EXT, GL_ABGR_EXT, GL_MIRRORED_REPEAT_IBM, GL_REFLECTION_MAP_NV, GL_ARRAY_BUFFER_ARB,
    GL_FUNC_ADD_EXT, GL_COLOR_TABLE, GL_TEXTURE_LOD_BIAS_EXT, GL_POINT_SPRITE_ARB,
    GLU_TESS_WINDING_ODD, GLU_INVALID_OPERATION};

/* Callback type of the GLU tessellator. */
static void GLAPIENTRY vertexCallback(void* data) { (void)data; }

int main(void) {
  int missing = 0;
  /* Core and ARB_multitexture entry points are always declared (gl.h). */
  void(GLAPIENTRY * begin)(GLenum) = glBegin;
  const GLubyte*(GLAPIENTRY * getString)(GLenum) = glGetString;
  PFNGLACTIVETEXTUREPROC activeTexture = glActiveTexture;
  PFNGLACTIVETEXTUREARBPROC activeTextureARB = glActiveTextureARB;
  PFNGLDRAWRANGEELEMENTSPROC drawRangeElements = glDrawRangeElements;
  void(GLAPIENTRY * colorTable)(GLenum, GLenum, GLsizei, GLenum, GLenum, const void*) = glColorTable;
  void(GLAPIENTRY * indexi)(GLint) = glIndexi;
  /* GLU */
  GLint(GLAPIENTRY * build2D)(GLenum, GLint, GLsizei, GLsizei, GLenum, GLenum, const void*) =
      gluBuild2DMipmaps;
  GLUquadric*(GLAPIENTRY * newQuadric)(void) = gluNewQuadric;
  void(GLAPIENTRY * tessCallback)(GLUtesselator*, GLenum, _GLUfuncptr) = gluTessCallback;
  _GLUfuncptr callback = (_GLUfuncptr)vertexCallback;
  /* PFN typedefs of glext.h exist with or without GL_GLEXT_PROTOTYPES. */
  PFNGLBINDBUFFERARBPROC bindBufferARB = 0;
  PFNGLWINDOWPOS2IPROC windowPos2i = 0;
  (void)bindBufferARB;
  (void)windowPos2i;
#define CHECK(p) \
  if (!(p)) { \
    fprintf(stderr, "null: %s\n", #p); \
    ++missing; \
  }
  CHECK(begin) CHECK(getString) CHECK(activeTexture) CHECK(activeTextureARB)
  CHECK(drawRangeElements) CHECK(colorTable) CHECK(indexi) CHECK(build2D) CHECK(newQuadric)
  CHECK(tessCallback) CHECK(callback)
#ifdef GL_GLEXT_PROTOTYPES
  {
    PFNGLBINDBUFFERPROC bindBuffer = glBindBuffer;
    PFNGLBINDBUFFERARBPROC bindBufferARB2 = glBindBufferARB;
    PFNGLWINDOWPOS2IARBPROC windowPos2iARB = glWindowPos2iARB;
    PFNGLTEXIMAGE3DEXTPROC texImage3DEXT = glTexImage3DEXT;
    PFNGLSECONDARYCOLOR3FEXTPROC secondaryColor3fEXT = glSecondaryColor3fEXT;
    PFNGLBLENDFUNCSEPARATEPROC blendFuncSeparate = glBlendFuncSeparate;
    CHECK(bindBuffer) CHECK(bindBufferARB2) CHECK(windowPos2iARB) CHECK(texImage3DEXT)
    CHECK(secondaryColor3fEXT) CHECK(blendFuncSeparate)
  }
#endif
  if (sizeof(kTokens) / sizeof(kTokens[0]) != 19) ++missing;
  return missing == 0 ? 0 : 1;
}
