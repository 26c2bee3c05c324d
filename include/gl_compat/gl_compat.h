/* gl_compat.h — gl_compat's own extras beside the GL API: version, profile, per-draw
 * statistics and a debugging hook. C and C++ both compile it. */
#ifndef GL_COMPAT_H
#define GL_COMPAT_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

#define GL_COMPAT_VERSION_MAJOR 0
#define GL_COMPAT_VERSION_MINOR 1

/* Numerical profile (DESIGN.md "Numerics"). The environment variable GL_COMPAT_PROFILE
 * (exact|llvmpipe) sets the default for new contexts. */
typedef enum { GL_COMPAT_PROFILE_EXACT = 0, GL_COMPAT_PROFILE_LLVMPIPE = 1 } GLCompatProfile;
GLAPI void GLAPIENTRY gl_compatSetProfile(GLCompatProfile profile); /* current context */
GLAPI GLCompatProfile GLAPIENTRY gl_compatGetProfile(void);

/* What the rasterizer did, summed since the last reset, for the current context. A test or a
 * benchmark uses it to prove that a disabled stage cost nothing. */
typedef struct GLCompatStats {
  unsigned long long draws;              /* glEnd / array draws that reached the rasterizer */
  unsigned long long trianglesIn;        /* triangles assembled */
  unsigned long long trianglesClipped;   /* triangles that needed the clipper */
  unsigned long long trianglesCulled;    /* dropped by face culling */
  unsigned long long trianglesDegenerate;/* zero area after snapping, or NaN/Inf */
  unsigned long long trianglesRasterized;
  unsigned long long quadsShaded;        /* 2x2 quads with at least one covered pixel */
  unsigned long long fragmentsShaded;    /* covered pixels entering the fragment pipeline */
  unsigned long long fragmentsWritten;   /* pixels whose colour buffer was written */
  unsigned long long depthTests;         /* quads that ran the depth test */
  unsigned long long perspectiveQuads;   /* quads interpolated with a 1/w divide */
  unsigned long long genericPathDraws;   /* draws that ran the unspecialised path */
  unsigned long long texCoordQuads;      /* quads x texture units whose (s,t,r,q) were interpolated */
  unsigned long long lodQuads;           /* quads x units whose level of detail was computed */
  unsigned long long mipQuads;           /* quads x units that read a level other than the base */
  unsigned long long llvmpipeDraws;      /* draws rendered in the llvmpipe profile (the rest: exact) */
  unsigned long long texGenVertices;     /* vertices x texture units with a generated coordinate */
  unsigned long long eyePositionVertices;/* vertices whose eye position texgen or lighting computed */
  unsigned long long eyeNormalVertices;  /* vertices whose eye-space normal texgen or lighting computed */
  unsigned long long litVertices;        /* vertices lit (GL_LIGHTING) */
  unsigned long long litFastVertices;    /* lit vertices that took the cheap path: directional
                                            lights without spot cone, shininess 0 */
  unsigned long long lightTerms;         /* vertices x enabled lights x lit faces evaluated */
} GLCompatStats;
GLAPI void GLAPIENTRY gl_compatGetStats(GLCompatStats* out);
GLAPI void GLAPIENTRY gl_compatResetStats(void);

/* Called for every triangle that reaches the rasterizer (after clipping, division, viewport
 * and culling), with its three window-space vertices as (x0,y0,x1,y1,x2,y2) before
 * snapping. The conformance suite uses it to know which pixel centres lie within 1/256 px of
 * an edge. NULL removes the hook. Process-wide; set it before drawing. */
typedef void (*GLCompatTriangleHook)(void* user, const double xy[6]);
GLAPI void GLAPIENTRY gl_compatSetTriangleHook(GLCompatTriangleHook hook, void* user);

#ifdef __cplusplus
}
#endif
#endif /* GL_COMPAT_H */
