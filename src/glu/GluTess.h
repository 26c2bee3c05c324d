// src/glu/GluTess.h — the GLU tessellator object (GLU 1.3 §5): its state machine, properties,
// callbacks and the vertices of the polygon being defined, plus the internal interface between
// the API (GluTess.cpp), the planar arrangement and winding numbers (GluTessMesh.cpp) and the
// triangulation of the selected regions (GluTessTriangulate.cpp).
//
// Semantics follow GLU 1.3 and were checked against Debian's (SGI's) libGLU by recording its
// callbacks (tests/glu/TessTrace.cpp): the algorithm is our own (exact vertex merging, all edge
// crossings split with the combine callback, faces of the resulting planar map with winding
// numbers, ear clipping of the selected faces), not SGI's sweep.
#pragma once
#include <GL/glu.h>

#include <cstddef>
#include <vector>

namespace gl_compat::glu {

// GLU 1.3 §5.1: a polygon's state while it is being described.
enum class TessState { Dormant, InPolygon, InContour };

struct TessVertex {
  double coords[3];
  void* data;
};

// A triangle of the output, counter-clockwise about the polygon normal, with GLU's edge flag
// per edge (edge i runs from vertex i to vertex i+1): true where the edge separates an interior
// region from an exterior one (GLU 1.3 §5.3, GLU_TESS_EDGE_FLAG).
struct TessTriangle {
  void* data[3];
  bool boundary[3];
};

// What a tessellation produces: triangles, or in boundary-only mode closed loops (interior on
// their left).
struct TessOutput {
  std::vector<TessTriangle> triangles;
  std::vector<std::vector<void*>> loops;
};

}  // namespace gl_compat::glu

struct GLUtesselator {
  using BeginFn = void(GLAPIENTRYP)(GLenum);
  using BeginDataFn = void(GLAPIENTRYP)(GLenum, void*);
  using EdgeFlagFn = void(GLAPIENTRYP)(GLboolean);
  using EdgeFlagDataFn = void(GLAPIENTRYP)(GLboolean, void*);
  using VertexFn = void(GLAPIENTRYP)(void*);
  using VertexDataFn = void(GLAPIENTRYP)(void*, void*);
  using EndFn = void(GLAPIENTRYP)(void);
  using EndDataFn = void(GLAPIENTRYP)(void*);
  using ErrorFn = void(GLAPIENTRYP)(GLenum);
  using ErrorDataFn = void(GLAPIENTRYP)(GLenum, void*);
  using CombineFn = void(GLAPIENTRYP)(GLdouble[3], void*[4], GLfloat[4], void**);
  using CombineDataFn = void(GLAPIENTRYP)(GLdouble[3], void*[4], GLfloat[4], void**, void*);

  gl_compat::glu::TessState state = gl_compat::glu::TessState::Dormant;
  GLenum windingRule = GLU_TESS_WINDING_ODD;
  bool boundaryOnly = false;
  double tolerance = 0.0;
  double normal[3] = {0.0, 0.0, 0.0};
  void* polygonData = nullptr;

  // Callbacks; unset ones are not called (GLU 1.3 §5.3). A _DATA variant wins over the plain one.
  BeginFn begin = nullptr;
  BeginDataFn beginData = nullptr;
  EdgeFlagFn edgeFlag = nullptr;
  EdgeFlagDataFn edgeFlagData = nullptr;
  bool flagBoundary = false;  // the last edge-flag callback set was non-null: GL_TRIANGLES only
  VertexFn vertex = nullptr;
  VertexDataFn vertexData = nullptr;
  EndFn end = nullptr;
  EndDataFn endData = nullptr;
  ErrorFn error = nullptr;
  ErrorDataFn errorData = nullptr;
  CombineFn combine = nullptr;
  CombineDataFn combineData = nullptr;

  // The polygon: every vertex given, and where each contour's vertices start.
  std::vector<gl_compat::glu::TessVertex> vertices;
  std::vector<std::size_t> contourStart;

  void reportError(GLenum code) {
    if (errorData) errorData(code, polygonData);
    else if (error) error(code);
  }
  // Returns the combine callback's new vertex data, or null when there is no callback or it
  // gave none.
  void* callCombine(const double coords[3], void* data[4], const float weights[4]) {
    GLdouble c[3] = {coords[0], coords[1], coords[2]};
    GLfloat w[4] = {weights[0], weights[1], weights[2], weights[3]};
    void* out = nullptr;
    if (combineData) combineData(c, data, w, &out, polygonData);
    else if (combine) combine(c, data, w, &out);
    return out;
  }
  void emitBegin(GLenum mode) {
    if (beginData) beginData(mode, polygonData);
    else if (begin) begin(mode);
  }
  void emitEdgeFlag(bool flag) {
    if (edgeFlagData) edgeFlagData(flag ? GL_TRUE : GL_FALSE, polygonData);
    else if (edgeFlag) edgeFlag(flag ? GL_TRUE : GL_FALSE);
  }
  void emitVertex(void* data) {
    if (vertexData) vertexData(data, polygonData);
    else if (vertex) vertex(data);
  }
  void emitEnd() {
    if (endData) endData(polygonData);
    else if (end) end();
  }
};

namespace gl_compat::glu {

// Tessellates tess.vertices/contourStart by the general path: projection, merging, crossings
// (combine callback), winding numbers, region selection, then loops or triangles. Returns false
// when a crossing needed a combine callback that gave no vertex (GLU_TESS_NEED_COMBINE_CALLBACK
// has been reported; nothing is to be drawn).
bool tessellatePolygon(GLUtesselator& tess, TessOutput& out);

// A point of a region's outline for triangulation: projected position, the vertex's data, and
// whether the edge to the next point of the outline is a region boundary.
struct OutlinePoint {
  double s, t;
  int id;  // the merged vertex: points with equal ids are the same place
  void* data;
  bool boundaryToNext;
};

// Triangulates one face: `outer` counter-clockwise, each of `holes` clockwise and inside it,
// none crossing (GluTessTriangulate.cpp). Appends counter-clockwise triangles.
void triangulateFace(const std::vector<OutlinePoint>& outer, const std::vector<std::vector<OutlinePoint>>& holes,
                     std::vector<TessTriangle>& out);

}  // namespace gl_compat::glu
