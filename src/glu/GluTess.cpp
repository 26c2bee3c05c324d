// src/glu/GluTess.cpp — the tessellator's API (GLU 1.3 §5): gluNewTess, gluDeleteTess,
// gluTessCallback, gluTessProperty, gluGetTessProperty, gluTessNormal, gluTessBeginPolygon/
// BeginContour/Vertex/EndContour/EndPolygon, GLU 1.1's gluBeginPolygon/gluNextContour/
// gluEndPolygon, the recovery from calls out of order (GLU 1.3 §5.6's error codes), the
// single-convex-contour fast path, and the emission of the result through the callbacks.
//
// Behaviour measured on Debian's libGLU (tests/glu/TessTrace.cpp records both):
//  - calls out of order report the missing call's error and then behave as if it had been made
//    (a missing gluTessEndPolygon discards the polygon);
//  - callbacks left unset are not called; with none set nothing is drawn (libGLU makes no GL
//    calls for tessellation);
//  - a polygon whose vertices are all in one contour, at most 100 of them, with no edge-flag
//    callback, and whose fan from the first vertex turns one way only (about the given normal,
//    or the normal that fan yields) is drawn directly as one TRIANGLE_FAN (TRIANGLES for 3
//    vertices, LINE_LOOP in boundary-only mode) in the given order or reversed so that it is
//    counter-clockwise about the normal — no merging, no combine calls;
//  - GLU_TESS_TOLERANCE outside [0, 1] and a winding rule that is not an integer report
//    GLU_INVALID_VALUE; an integer that is not one of the five rules is ignored; an unknown
//    property reports GLU_INVALID_ENUM.
#include "glu/GluTess.h"

#include <cmath>
#include <new>

using namespace gl_compat::glu;

namespace {

// GLU 1.3 §5.6's recovery: walk the state machine one step at a time towards `target`,
// reporting each missing call and making it.
void beginPolygonImpl(GLUtesselator& t, void* data);
void makeDormant(GLUtesselator& t) {
  t.vertices.clear();
  t.contourStart.clear();
  t.state = TessState::Dormant;
}

void gotoState(GLUtesselator& t, TessState target) {
  while (t.state != target) {
    if (t.state < target) {
      if (t.state == TessState::Dormant) {
        t.reportError(GLU_TESS_MISSING_BEGIN_POLYGON);
        beginPolygonImpl(t, nullptr);
      } else {
        t.reportError(GLU_TESS_MISSING_BEGIN_CONTOUR);
        t.contourStart.push_back(t.vertices.size());
        t.state = TessState::InContour;
      }
    } else {
      if (t.state == TessState::InContour) {
        t.reportError(GLU_TESS_MISSING_END_CONTOUR);
        t.state = TessState::InPolygon;
      } else {
        t.reportError(GLU_TESS_MISSING_END_POLYGON);
        makeDormant(t);
      }
    }
  }
}

void beginPolygonImpl(GLUtesselator& t, void* data) {
  t.vertices.clear();
  t.contourStart.clear();
  t.polygonData = data;
  t.state = TessState::InPolygon;
}

// The fan from vertex 0 (SGI's cache test, measured): accumulates the normal when `norm` is to
// be computed, or reports the fan's orientation about `norm`: 1 all counter-clockwise (ignoring
// degenerate triangles), -1 all clockwise, 0 all degenerate, 2 mixed.
constexpr int kInconsistent = 2;
int fanOrientation(const std::vector<TessVertex>& v, double norm[3], bool check) {
  const size_t n = v.size();
  const double* v0 = v[0].coords;
  double xc[3] = {v[1].coords[0] - v0[0], v[1].coords[1] - v0[1], v[1].coords[2] - v0[2]};
  int sign = 0;
  for (size_t i = 2; i < n; ++i) {
    const double xp[3] = {xc[0], xc[1], xc[2]};
    for (int k = 0; k < 3; ++k) xc[k] = v[i].coords[k] - v0[k];
    const double c[3] = {xp[1] * xc[2] - xp[2] * xc[1], xp[2] * xc[0] - xp[0] * xc[2], xp[0] * xc[1] - xp[1] * xc[0]};
    const double dot = c[0] * norm[0] + c[1] * norm[1] + c[2] * norm[2];
    if (!check) {
      // A triangle turning against the sum so far is subtracted: a reasonable normal even for
      // self-intersecting fans.
      const double f = dot >= 0 ? 1.0 : -1.0;
      for (int k = 0; k < 3; ++k) norm[k] += f * c[k];
    } else if (dot != 0) {
      if (dot > 0) {
        if (sign < 0) return kInconsistent;
        sign = 1;
      } else {
        if (sign > 0) return kInconsistent;
        sign = -1;
      }
    }
  }
  return sign;
}

// The fast path for one convex contour. Returns false when the general path must run.
bool drawSingleFan(GLUtesselator& t) {
  if (t.flagBoundary || t.vertices.size() > 100) return false;
  int nonEmpty = 0;
  for (size_t c = 0; c < t.contourStart.size(); ++c) {
    const size_t endIdx = c + 1 < t.contourStart.size() ? t.contourStart[c + 1] : t.vertices.size();
    if (endIdx > t.contourStart[c]) ++nonEmpty;
  }
  if (nonEmpty > 1) return false;
  const std::vector<TessVertex>& v = t.vertices;
  if (v.size() < 3) return true;  // nothing to draw
  double norm[3] = {t.normal[0], t.normal[1], t.normal[2]};
  if (norm[0] == 0 && norm[1] == 0 && norm[2] == 0) fanOrientation(v, norm, false);
  const int sign = fanOrientation(v, norm, true);
  if (sign == kInconsistent) return false;
  if (sign == 0) return true;
  switch (t.windingRule) {
    case GLU_TESS_WINDING_ODD:
    case GLU_TESS_WINDING_NONZERO: break;
    case GLU_TESS_WINDING_POSITIVE:
      if (sign < 0) return true;
      break;
    case GLU_TESS_WINDING_NEGATIVE:
      if (sign > 0) return true;
      break;
    default: return true;  // ABS_GEQ_TWO: a simple contour has winding 1 at most
  }
  t.emitBegin(t.boundaryOnly ? GL_LINE_LOOP : v.size() > 3 ? GL_TRIANGLE_FAN : GL_TRIANGLES);
  t.emitVertex(v[0].data);
  if (sign > 0)
    for (size_t i = 1; i < v.size(); ++i) t.emitVertex(v[i].data);
  else
    for (size_t i = v.size() - 1; i > 0; --i) t.emitVertex(v[i].data);
  t.emitEnd();
  return true;
}

void emitOutput(GLUtesselator& t, const TessOutput& out) {
  if (t.boundaryOnly) {
    for (const std::vector<void*>& loop : out.loops) {
      t.emitBegin(GL_LINE_LOOP);
      for (void* d : loop) t.emitVertex(d);
      t.emitEnd();
    }
    return;
  }
  if (out.triangles.empty()) return;
  // GL_TRIANGLES in both modes; with an edge-flag callback, a flag precedes each vertex whose
  // edge's flag differs from the last one sent (GLU 1.3 §5.3).
  t.emitBegin(GL_TRIANGLES);
  int edgeState = -1;
  for (const TessTriangle& tri : out.triangles)
    for (int i = 0; i < 3; ++i) {
      if (t.flagBoundary && int(tri.boundary[i]) != edgeState) {
        edgeState = int(tri.boundary[i]);
        t.emitEdgeFlag(tri.boundary[i]);
      }
      t.emitVertex(tri.data[i]);
    }
  t.emitEnd();
}

}  // namespace

extern "C" {

GLAPI GLUtesselator* GLAPIENTRY gluNewTess(void) { return new (std::nothrow) GLUtesselator{}; }

GLAPI void GLAPIENTRY gluDeleteTess(GLUtesselator* tess) {
  if (!tess) return;
  gotoState(*tess, TessState::Dormant);
  delete tess;
}

GLAPI void GLAPIENTRY gluTessCallback(GLUtesselator* tess, GLenum which, _GLUfuncptr fn) {
  if (!tess) return;
  GLUtesselator& t = *tess;
  switch (which) {
    case GLU_TESS_BEGIN: t.begin = reinterpret_cast<GLUtesselator::BeginFn>(fn); return;
    case GLU_TESS_BEGIN_DATA: t.beginData = reinterpret_cast<GLUtesselator::BeginDataFn>(fn); return;
    case GLU_TESS_EDGE_FLAG:
      t.edgeFlag = reinterpret_cast<GLUtesselator::EdgeFlagFn>(fn);
      t.flagBoundary = fn != nullptr;
      return;
    case GLU_TESS_EDGE_FLAG_DATA:
      t.edgeFlagData = reinterpret_cast<GLUtesselator::EdgeFlagDataFn>(fn);
      t.flagBoundary = fn != nullptr;
      return;
    case GLU_TESS_VERTEX: t.vertex = reinterpret_cast<GLUtesselator::VertexFn>(fn); return;
    case GLU_TESS_VERTEX_DATA: t.vertexData = reinterpret_cast<GLUtesselator::VertexDataFn>(fn); return;
    case GLU_TESS_END: t.end = reinterpret_cast<GLUtesselator::EndFn>(fn); return;
    case GLU_TESS_END_DATA: t.endData = reinterpret_cast<GLUtesselator::EndDataFn>(fn); return;
    case GLU_TESS_ERROR: t.error = reinterpret_cast<GLUtesselator::ErrorFn>(fn); return;
    case GLU_TESS_ERROR_DATA: t.errorData = reinterpret_cast<GLUtesselator::ErrorDataFn>(fn); return;
    case GLU_TESS_COMBINE: t.combine = reinterpret_cast<GLUtesselator::CombineFn>(fn); return;
    case GLU_TESS_COMBINE_DATA: t.combineData = reinterpret_cast<GLUtesselator::CombineDataFn>(fn); return;
    default: t.reportError(GLU_INVALID_ENUM); return;
  }
}

GLAPI void GLAPIENTRY gluTessProperty(GLUtesselator* tess, GLenum which, GLdouble data) {
  if (!tess) return;
  switch (which) {
    case GLU_TESS_TOLERANCE:
      // Only exactly coincident vertices are merged (as the reference); the value is kept for
      // gluGetTessProperty.
      if (data >= 0.0 && data <= 1.0) tess->tolerance = data;
      else tess->reportError(GLU_INVALID_VALUE);
      return;
    case GLU_TESS_WINDING_RULE: {
      // Measured: a value that is not a GLenum reports GLU_INVALID_VALUE; a GLenum that is not a
      // winding rule is ignored silently.
      if (!(data >= 0.0 && data <= 4294967295.0) || data != std::floor(data)) {
        tess->reportError(GLU_INVALID_VALUE);
        return;
      }
      const GLenum r = GLenum(data);
      if (r == GLU_TESS_WINDING_ODD || r == GLU_TESS_WINDING_NONZERO || r == GLU_TESS_WINDING_POSITIVE ||
          r == GLU_TESS_WINDING_NEGATIVE || r == GLU_TESS_WINDING_ABS_GEQ_TWO)
        tess->windingRule = r;
      return;
    }
    case GLU_TESS_BOUNDARY_ONLY: tess->boundaryOnly = data != 0.0; return;
    default: tess->reportError(GLU_INVALID_ENUM); return;
  }
}

GLAPI void GLAPIENTRY gluGetTessProperty(GLUtesselator* tess, GLenum which, GLdouble* data) {
  if (!tess || !data) return;
  switch (which) {
    case GLU_TESS_TOLERANCE: *data = tess->tolerance; return;
    case GLU_TESS_WINDING_RULE: *data = tess->windingRule; return;
    case GLU_TESS_BOUNDARY_ONLY: *data = tess->boundaryOnly ? 1.0 : 0.0; return;
    default:
      *data = 0.0;
      tess->reportError(GLU_INVALID_ENUM);
      return;
  }
}

GLAPI void GLAPIENTRY gluTessNormal(GLUtesselator* tess, GLdouble x, GLdouble y, GLdouble z) {
  if (!tess) return;
  tess->normal[0] = x;
  tess->normal[1] = y;
  tess->normal[2] = z;
}

GLAPI void GLAPIENTRY gluTessBeginPolygon(GLUtesselator* tess, GLvoid* data) {
  if (!tess) return;
  gotoState(*tess, TessState::Dormant);
  beginPolygonImpl(*tess, data);
}

GLAPI void GLAPIENTRY gluTessBeginContour(GLUtesselator* tess) {
  if (!tess) return;
  gotoState(*tess, TessState::InPolygon);
  tess->contourStart.push_back(tess->vertices.size());
  tess->state = TessState::InContour;
}

GLAPI void GLAPIENTRY gluTessVertex(GLUtesselator* tess, GLdouble* location, GLvoid* data) {
  if (!tess) return;
  gotoState(*tess, TessState::InContour);
  if (!location) return;
  TessVertex v{};
  bool tooLarge = false;
  for (int i = 0; i < 3; ++i) {
    double x = location[i];
    // GLU 1.3 §5.6: coordinates beyond GLU_TESS_MAX_COORD are clamped, with an error. NaN is
    // treated as 0 so that the geometry stays finite.
    if (std::isnan(x)) x = 0.0;
    if (x < -GLU_TESS_MAX_COORD) x = -GLU_TESS_MAX_COORD, tooLarge = true;
    if (x > GLU_TESS_MAX_COORD) x = GLU_TESS_MAX_COORD, tooLarge = true;
    v.coords[i] = x;
  }
  v.data = data;
  if (tooLarge) tess->reportError(GLU_TESS_COORD_TOO_LARGE);
  tess->vertices.push_back(v);
}

GLAPI void GLAPIENTRY gluTessEndContour(GLUtesselator* tess) {
  if (!tess) return;
  gotoState(*tess, TessState::InContour);
  tess->state = TessState::InPolygon;
}

GLAPI void GLAPIENTRY gluTessEndPolygon(GLUtesselator* tess) {
  if (!tess) return;
  GLUtesselator& t = *tess;
  gotoState(t, TessState::InPolygon);
  t.state = TessState::Dormant;
  if (!drawSingleFan(t)) {
    TessOutput out;
    if (tessellatePolygon(t, out)) emitOutput(t, out);
  }
  t.vertices.clear();
  t.contourStart.clear();
}

// GLU 1.1 (GLU 1.3 §5.7): one polygon of contours separated by gluNextContour, whose type is
// ignored — the winding rule decides.
GLAPI void GLAPIENTRY gluBeginPolygon(GLUtesselator* tess) {
  gluTessBeginPolygon(tess, nullptr);
  gluTessBeginContour(tess);
}

GLAPI void GLAPIENTRY gluNextContour(GLUtesselator* tess, GLenum type) {
  (void)type;
  gluTessEndContour(tess);
  gluTessBeginContour(tess);
}

GLAPI void GLAPIENTRY gluEndPolygon(GLUtesselator* tess) {
  gluTessEndContour(tess);
  gluTessEndPolygon(tess);
}

}  // extern "C"
