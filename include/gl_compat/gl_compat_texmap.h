/* gl_compat_texmap.h — two-part texture mapping (Bier and Sloan, "Two-Part Texture Mappings",
 * IEEE CG&A 1986), "beyond OpenGL": (u,v) per vertex for a mesh that has none. C99 and C++ both
 * compile it; nothing here needs a GL context, and every function is thread-safe (no state).
 *
 * The paper splits the mapping of a texture onto an object in two:
 *   S mapping (GLCompatTexMapSurface): the texture is first wrapped onto a simple intermediate
 *     surface — a plane, a cylinder, a sphere or a box — whose (u,v) is known in closed form;
 *   O mapping (GLCompatTexMapOMapping): each object point is then sent to a point of that
 *     surface, by a reflected ray, the object normal, a ray from the object centroid, or the
 *     intermediate surface's own normal (ISN).
 * (u,v) of a vertex = S(O(vertex)). The result is meant for glTexCoord2f / a texture coordinate
 * array, with GL_REPEAT wrapping on u for the cylinder and sphere.
 *
 * Frame of the intermediate surface (GLCompatTexMapParams): a centre c, a unit axis a and a
 * reference direction r orthogonalised against a. Local coordinates of a point q are
 *   x = (q-c)·r',  y = (q-c)·(a × r'),  z = (q-c)·a          (r' = r made perpendicular to a)
 * so the angle θ = atan2(y, x) grows counter-clockwise seen from the tip of the axis, and is 0
 * along r'.
 *
 * Output is always defined: no input (NaN, Inf, zero normals, points on the axis or the centre,
 * the eye on a vertex) makes these functions crash, read or write outside the arrays they are
 * given, or return a NaN (u,v). The rules for each degenerate case are given below. */
#ifndef GL_COMPAT_TEXMAP_H
#define GL_COMPAT_TEXMAP_H

#include <stddef.h>

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

/* S mapping: the intermediate surface and its (u,v). */
typedef enum GLCompatTexMapSurface {
  /* The plane through c with normal a. Planar (affine) mapping, the paper's "plane" S surface:
   *   u = 0.5 + x / (2·extent[0]),  v = 0.5 + y / (2·extent[1])
   * so the rectangle |x| <= extent[0], |y| <= extent[1] holds the texture once. */
  GL_COMPAT_TEXMAP_PLANE = 0,
  /* The infinite cylinder of radius `radius` around the axis through c. Cylindrical mapping:
   *   u = θ / 2π in [0,1),  v = 0.5 + z / (2·extent[2])
   * (extent[2] is the half-height: the texture covers |z| <= extent[2] once). u has a seam at
   * θ = 0 (see gl_compatTexMapIndexed). */
  GL_COMPAT_TEXMAP_CYLINDER = 1,
  /* The sphere of radius `radius` around c, poles on the axis. Spherical (latitude-longitude)
   * mapping, with φ the polar angle from +a:
   *   u = θ / 2π in [0,1),  v = 1 - φ / π   (v = 1 at the north pole c + radius·a, 0 at the south)
   * u has a seam at θ = 0 and is undefined at the poles (see gl_compatTexMapIndexed). */
  GL_COMPAT_TEXMAP_SPHERE = 2,
  /* The box |x| <= extent[0], |y| <= extent[1], |z| <= extent[2]. Each face holds one cell of a
   * 3 x 2 atlas; the face is chosen, and its (s,t) computed, exactly as a GL cube map selects a
   * face by the major axis of (x/extent[0], y/extent[1], z/extent[2]) (the (sc, tc, ma)
   * table of GL 1.5 §3.8.6: s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2). Face f (0..5 = +x, -x,
   * +y, -y, +z, -z) lands in column f % 3, row f / 3:  u = (f % 3 + s) / 3,  v = (f / 3 + t) / 2.
   * Ties of the major axis go to x, then y; a zero major coordinate counts as positive. */
  GL_COMPAT_TEXMAP_BOX = 3
} GLCompatTexMapSurface;

/* O mapping: from the object point to the intermediate surface. */
typedef enum GLCompatTexMapOMapping {
  /* Reflected ray (the paper's environment-map O mapping): the ray from the vertex p along
   * R = V - 2N(N·V), V = normalize(p - eye), N = normalize(normal) — the reflection formula of
   * GL's sphere/reflection texgen (GL 1.5 §2.10.4) — meets the surface. Needs normals and
   * params->eye. Never flipped (a reflection that looks into the object sees the far side of the
   * environment; flipping it would mirror the environment). */
  GL_COMPAT_TEXMAP_REFLECTED_RAY = 0,
  /* Object normal: the ray from p along its normal meets the surface. Needs normals. Subject
   * to the half-space flip (params->flipHalfSpace). */
  GL_COMPAT_TEXMAP_OBJECT_NORMAL = 1,
  /* Object centroid: the ray from the object's centroid through p meets the surface (the ray
   * starts at the centroid, not at p). The centroid is params->centroid, or the mean of the
   * finite positions when params->useMeshCentroid is set. Subject to the half-space flip. */
  GL_COMPAT_TEXMAP_OBJECT_CENTROID = 2,
  /* Intermediate surface normal (ISN): the surface point whose normal line passes through p,
   * on p's side of the surface — the orthogonal projection onto the plane, the radial
   * projection perpendicular to the cylinder's axis (z of p kept), the central projection onto
   * the sphere, and for the box the orthogonal projection onto the face chosen by the major
   * axis (clamped to that face). Depends on positions only: normals may be NULL. Also the
   * fallback of every other O mapping (below). */
  GL_COMPAT_TEXMAP_SURFACE_NORMAL = 3
} GLCompatTexMapOMapping;

/* Everything a mapping needs. Fill with gl_compatTexMapDefaults, then set what differs. */
typedef struct GLCompatTexMapParams {
  GLCompatTexMapSurface surface; /* S mapping. Default SPHERE. */
  GLCompatTexMapOMapping omap;   /* O mapping. Default OBJECT_CENTROID. */
  float center[3];    /* c: the surface's centre (plane: a point on it). Default (0,0,0). */
  float axis[3];      /* a: plane normal, cylinder axis, sphere pole, box z; any nonzero length
                       * (normalised here). Default (0,1,0). */
  float reference[3]; /* r: direction of θ = 0 / of the plane's and box's local x. Made
                       * perpendicular to a; when it is zero or parallel to a, the world axis
                       * least aligned with a is used instead. Default (0,0,1). */
  float radius;       /* cylinder and sphere radius, > 0. Default 1. */
  float extent[3];    /* half-sizes in local (x,y,z): plane uses [0],[1]; cylinder [2] (half-
                       * height); box all three; each used one must be > 0. Default (1,1,1). */
  float eye[3];       /* eye position for REFLECTED_RAY, in the positions' coordinates.
                       * Default (0,0,0): the eye of eye-space coordinates. */
  float centroid[3];  /* centroid for OBJECT_CENTROID when useMeshCentroid is 0. Default 0. */
  int useMeshCentroid;/* nonzero: OBJECT_CENTROID uses the mean of the finite input positions
                       * (of all `count` vertices, not area-weighted). Default 1. */
  int flipHalfSpace;  /* nonzero: the half-space flip. A ray of OBJECT_NORMAL or OBJECT_CENTROID
                       * whose direction d points away from the surface point nearest p —
                       * d·o < 0, o the ISN's outward normal at p (for the plane: the direction
                       * from p towards the plane) — is reversed. On a concave object (the inner
                       * ring of a torus inside a cylinder) the normal faces the axis and would
                       * cross it and land on the far side of the surface, half a turn away from
                       * its neighbours: the flip keeps it on p's side. Default 1. */
  int fixSeam;        /* nonzero: gl_compatTexMapIndexed unwraps u across the cylinder/sphere
                       * seam and fills in the poles' u (see there). Default 1. */
} GLCompatTexMapParams;

/* Result codes. On any error nothing is written to an output array. */
typedef enum GLCompatTexMapStatus {
  GL_COMPAT_TEXMAP_OK = 0,
  GL_COMPAT_TEXMAP_INVALID_ARGUMENT = 1, /* NULL params or a NULL array that is needed; an enum
                                          * out of range; a non-finite centre/axis/reference/eye/
                                          * centroid (eye and centroid only where used);
                                          * a zero axis; a radius or used extent that is not a
                                          * finite number > 0; an index >= vertexCount. */
  GL_COMPAT_TEXMAP_CAPACITY = 2,         /* gl_compatTexMapIndexed: uvCapacity is smaller than
                                          * *uvCount_out, which has been set (nothing else). */
  GL_COMPAT_TEXMAP_OUT_OF_MEMORY = 3     /* gl_compatTexMapIndexed: its scratch allocation failed */
} GLCompatTexMapStatus;

/* What happened, for tests and diagnostics. The `info` argument may be NULL; it is written
 * only when a call returns OK. */
typedef struct GLCompatTexMapInfo {
  size_t invalidVertices; /* non-finite position (or a result that overflowed): (u,v) = (0,0) */
  size_t fallbacks;       /* O mapping replaced by the ISN of p: zero or non-finite normal, the
                           * eye on the vertex, p on the centroid, or a ray that never meets the
                           * surface at t >= 0 (parallel to the plane or the cylinder's axis,
                           * leaving a sphere/box from outside) */
  size_t flipped;         /* rays reversed by the half-space flip */
  size_t singular;        /* u undefined (surface point on the cylinder/sphere axis): u = 0 */
  size_t seamTriangles;   /* Indexed: triangles whose u was unwrapped across the seam */
  size_t poleCorners;     /* Indexed: singular corners given the mean u of their triangle */
  size_t duplicated;      /* Indexed: vertices appended (uvCount - vertexCount) */
} GLCompatTexMapInfo;

/* Fills *params with the defaults given above. NULL is ignored. */
GLAPI void GLAPIENTRY gl_compatTexMapDefaults(GLCompatTexMapParams* params);

/* (u,v) of `count` vertices, per vertex, no seam handling.
 *   positions: 3·count floats (x,y,z per vertex); normals: 3·count floats, or NULL when the O
 *   mapping is OBJECT_CENTROID or SURFACE_NORMAL; uv_out: 2·count floats.
 * A vertex whose surface point is on the cylinder/sphere axis gets u = 0 (counted singular).
 * Returns OK or INVALID_ARGUMENT. count = 0 is OK and touches nothing. */
GLAPI GLCompatTexMapStatus GLAPIENTRY gl_compatTexMap(const float* positions,
                                                      const float* normals, size_t count,
                                                      const GLCompatTexMapParams* params,
                                                      float* uv_out, GLCompatTexMapInfo* info);

/* The largest *uvCount_out gl_compatTexMapIndexed can report: every vertex plus one copy per
 * triangle corner. */
#define GL_COMPAT_TEXMAP_MAX_UV_COUNT(vertexCount, triangleCount) \
  ((vertexCount) + 3 * (triangleCount))

/* (u,v) of an indexed triangle list, with the seam fix (cylinder and sphere, params->fixSeam):
 *   - Wrap-around: u lives on a circle, so the three corners of a triangle are placed on the
 *     shortest arc that holds them — the corners after the largest circular gap get u + 1
 *     (e.g. 0.95, 0.02, 0.97 becomes 0.95, 1.02, 0.97), and a triangle that straddles the seam
 *     no longer interpolates across the whole texture (|Δu| < 0.5 unless the triangle itself
 *     spans more than half a turn). Use GL_REPEAT on s.
 *   - Poles: a corner whose u is undefined (on the axis) takes the mean unwrapped u of the
 *     triangle's other corners, so the pole does not smear the texture into a fan.
 * A corner whose u changes this way cannot share its vertex with triangles that keep the old
 * u: the vertex is DUPLICATED. How the caller learns of it:
 *   *uvCount_out = vertexCount + number of copies (copies of one vertex with the same (u,v) are
 *   shared). uv_out[0 .. 2·vertexCount) is the per-vertex (u,v) of gl_compatTexMap; the copies
 *   follow. remap_out[i] (i < *uvCount_out) is the input vertex that vertex i copies
 *   (remap_out[i] = i for the originals): the caller appends positions[remap_out[i]],
 *   normals[remap_out[i]]... for i >= vertexCount. indices_out (3·triangleCount) is the
 *   triangle list over the new vertices; it may be the same array as indices (in place).
 * Sizes: call with uv_out = remap_out = NULL and uvCapacity = 0 to learn *uvCount_out (returns
 * CAPACITY, or OK when nothing needs copying and vertexCount = 0), or allocate
 * GL_COMPAT_TEXMAP_MAX_UV_COUNT(vertexCount, triangleCount) up front. uvCapacity counts
 * vertices (uv_out holds 2·uvCapacity floats, remap_out uvCapacity entries). uvCount_out may
 * not be NULL; remap_out may; uv_out and indices_out may be NULL only in the size query (a call
 * that returns CAPACITY), or when there is nothing to write (0 vertices / 0 triangles).
 * With fixSeam = 0, or for the plane and the box, no vertex is copied and indices_out is a copy
 * of indices (the box's atlas seams are face edges: split triangles that
 * cross them). Returns OK, CAPACITY, INVALID_ARGUMENT (also: more vertices than unsigned
 * indices can number) or OUT_OF_MEMORY. */
GLAPI GLCompatTexMapStatus GLAPIENTRY gl_compatTexMapIndexed(
    const float* positions, const float* normals, size_t vertexCount, const unsigned* indices,
    size_t triangleCount, const GLCompatTexMapParams* params, float* uv_out, size_t uvCapacity,
    unsigned* remap_out, unsigned* indices_out, size_t* uvCount_out, GLCompatTexMapInfo* info);

#ifdef __cplusplus
}
#endif
#endif /* GL_COMPAT_TEXMAP_H */
