// tests/glu/TessTrace.cpp — the GLU tessellator against Debian's (SGI's) libGLU. Built twice:
// with our src/glu/GluTess*.cpp and with -lGLU alone; each build runs ~40 polygons (convex,
// concave, holes, nested holes, self-intersecting bow-tie and pentagram under every winding rule,
// coincident and collinear vertices, 3D planes, normals, boundary-only, edge flags, the GLU 1.1
// API, calls out of order, bad properties, ~100 random self-intersecting polygons) and records
// every callback. Triangles may differ
// (the algorithms differ), so `--compare ours ref` compares what must be equal:
//  - the errors reported, in order, and which primitive types appear where GLU fixes them
//    (GL_TRIANGLES only with an edge-flag callback, GL_LINE_LOOP in boundary-only mode);
//  - the covered region: 512x512 sample points (192x192 for the random polygons) at irrational offsets over the polygon's box are
//    covered (by any triangle) in both or in neither, no triangle of ours overlaps another (each
//    point covered at most once) and the covered areas agree to 1e-9;
//  - triangle orientation: the set of signs of the triangles' areas about the normal;
//  - boundary-only loops: equal as a multiset of cyclic sequences of vertex positions;
//  - edge flags: the total length of edges flagged as boundary;
//  - combine calls: the same set of distinct positions, each within 1e-9.
// The GL entry points GLU could call for tessellation are defined here too (libGLU is linked
// without a GL), and recorded: with no callbacks set, neither GLU makes GL calls.
#include <GL/glu.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <string>
#include <vector>

namespace {
FILE* out = stdout;
}

extern "C" {
void glBegin(GLenum m) { std::fprintf(out, "GL glBegin %u\n", m); }
void glEnd(void) { std::fprintf(out, "GL glEnd\n"); }
void glVertex3f(GLfloat, GLfloat, GLfloat) { std::fprintf(out, "GL glVertex3f\n"); }
void glVertex2f(GLfloat, GLfloat) { std::fprintf(out, "GL glVertex2f\n"); }
void glVertex3fv(const GLfloat*) { std::fprintf(out, "GL glVertex3fv\n"); }
void glVertex3dv(const GLdouble*) { std::fprintf(out, "GL glVertex3dv\n"); }
void glEdgeFlag(GLboolean) { std::fprintf(out, "GL glEdgeFlag\n"); }
void glNormal3f(GLfloat, GLfloat, GLfloat) { std::fprintf(out, "GL glNormal3f\n"); }
void glNormal3fv(const GLfloat*) { std::fprintf(out, "GL glNormal3fv\n"); }
void glTexCoord2f(GLfloat, GLfloat) { std::fprintf(out, "GL glTexCoord2f\n"); }
}

namespace {

// ---------------------------------------------------------------- recording

struct Vtx {
  double c[3];
};
std::deque<Vtx> pool;  // stable addresses: vertex data handed to GLU
int polygonTag = 0;    // the polygon data of the _DATA callbacks points here

void GLAPIENTRY onBegin(GLenum m) { std::fprintf(out, "B %u\n", m); }
void GLAPIENTRY onVertex(void* d) {
  const Vtx* v = static_cast<const Vtx*>(d);
  if (!v) std::fprintf(out, "V null\n");
  else std::fprintf(out, "V %.17g %.17g %.17g\n", v->c[0], v->c[1], v->c[2]);
}
void GLAPIENTRY onEnd() { std::fprintf(out, "E\n"); }
void GLAPIENTRY onEdge(GLboolean f) { std::fprintf(out, "F %d\n", f ? 1 : 0); }
void GLAPIENTRY onError(GLenum e) { std::fprintf(out, "ERR %u\n", e); }
void GLAPIENTRY onCombine(GLdouble c[3], void* d[4], GLfloat w[4], void** result) {
  (void)d;
  std::fprintf(out, "C %.17g %.17g %.17g w %.9g %.9g %.9g %.9g\n", c[0], c[1], c[2], w[0], w[1], w[2], w[3]);
  pool.push_back(Vtx{{c[0], c[1], c[2]}});
  *result = &pool.back();
}
void checkTag(void* p) {
  if (p != &polygonTag) std::fprintf(out, "WRONG_POLYGON_DATA\n");
}
void GLAPIENTRY onBeginData(GLenum m, void* p) { checkTag(p), onBegin(m); }
void GLAPIENTRY onVertexData(void* d, void* p) { checkTag(p), onVertex(d); }
void GLAPIENTRY onEndData(void* p) { checkTag(p), onEnd(); }
void GLAPIENTRY onEdgeData(GLboolean f, void* p) { checkTag(p), onEdge(f); }
void GLAPIENTRY onErrorData(GLenum e, void* p) { checkTag(p), onError(e); }
void GLAPIENTRY onCombineData(GLdouble c[3], void* d[4], GLfloat w[4], void** r, void* p) {
  checkTag(p), onCombine(c, d, w, r);
}

template <class F>
_GLUfuncptr fn(F f) {
  return reinterpret_cast<_GLUfuncptr>(f);
}

enum Flags { kNone = 0, kEdgeFlags = 1, kNoCombine = 2, kDataCallbacks = 4, kNoCallbacks = 8 };

GLUtesselator* makeTess(int flags) {
  GLUtesselator* t = gluNewTess();
  if (flags & kNoCallbacks) return t;
  if (flags & kDataCallbacks) {
    gluTessCallback(t, GLU_TESS_BEGIN_DATA, fn(&onBeginData));
    gluTessCallback(t, GLU_TESS_VERTEX_DATA, fn(&onVertexData));
    gluTessCallback(t, GLU_TESS_END_DATA, fn(&onEndData));
    gluTessCallback(t, GLU_TESS_ERROR_DATA, fn(&onErrorData));
    if (!(flags & kNoCombine)) gluTessCallback(t, GLU_TESS_COMBINE_DATA, fn(&onCombineData));
    if (flags & kEdgeFlags) gluTessCallback(t, GLU_TESS_EDGE_FLAG_DATA, fn(&onEdgeData));
  } else {
    gluTessCallback(t, GLU_TESS_BEGIN, fn(&onBegin));
    gluTessCallback(t, GLU_TESS_VERTEX, fn(&onVertex));
    gluTessCallback(t, GLU_TESS_END, fn(&onEnd));
    gluTessCallback(t, GLU_TESS_ERROR, fn(&onError));
    if (!(flags & kNoCombine)) gluTessCallback(t, GLU_TESS_COMBINE, fn(&onCombine));
    if (flags & kEdgeFlags) gluTessCallback(t, GLU_TESS_EDGE_FLAG, fn(&onEdge));
  }
  return t;
}

using Contour = std::vector<std::vector<double>>;  // points of 2 or 3 coordinates

const GLenum kRules[] = {GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
                         GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO};
const char* ruleName(GLenum r) {
  switch (r) {
    case GLU_TESS_WINDING_ODD: return "odd";
    case GLU_TESS_WINDING_NONZERO: return "nonzero";
    case GLU_TESS_WINDING_POSITIVE: return "positive";
    case GLU_TESS_WINDING_NEGATIVE: return "negative";
    default: return "absgeq2";
  }
}

struct Options {
  GLenum rule = GLU_TESS_WINDING_ODD;
  bool boundary = false;
  int flags = kNone;
  double normal[3] = {0, 0, 0};
  int dropAxis = 2;  // the axis the comparison projects away
};

void header(const std::string& name, const Options& o) {
  std::fprintf(out, "# %s axis %d\n", name.c_str(), o.dropAxis);
}

void tessellate(const std::string& name, const std::vector<Contour>& contours, const Options& o) {
  header(name, o);
  GLUtesselator* t = makeTess(o.flags);
  gluTessProperty(t, GLU_TESS_WINDING_RULE, o.rule);
  gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, o.boundary ? GL_TRUE : GL_FALSE);
  gluTessNormal(t, o.normal[0], o.normal[1], o.normal[2]);
  gluTessBeginPolygon(t, &polygonTag);
  for (const Contour& c : contours) {
    gluTessBeginContour(t);
    for (const std::vector<double>& p : c) {
      pool.push_back(Vtx{{p[0], p[1], p.size() > 2 ? p[2] : 0.0}});
      gluTessVertex(t, pool.back().c, &pool.back());
    }
    gluTessEndContour(t);
  }
  gluTessEndPolygon(t);
  gluDeleteTess(t);
}

void everyRule(const std::string& name, const std::vector<Contour>& contours, Options o) {
  for (GLenum r : kRules) {
    o.rule = r;
    tessellate(name + "_" + ruleName(r), contours, o);
  }
}

Contour regular(int n, double r, double cx, double cy, int step = 1, bool cw = false) {
  Contour c;
  for (int i = 0; i < n; ++i) {
    const int k = (i * step) % n;
    const double a = 2 * 3.14159265358979323846 * k / n * (cw ? -1 : 1) + 0.1;
    c.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return c;
}

Contour square(double x0, double y0, double x1, double y1, bool cw = false) {
  Contour c = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  if (cw) std::reverse(c.begin(), c.end());
  return c;
}

Contour star(int points, double rOut, double rIn, double cx, double cy) {
  Contour c;
  for (int i = 0; i < 2 * points; ++i) {
    const double a = 3.14159265358979323846 * i / points + 0.05;
    const double r = (i & 1) ? rIn : rOut;
    c.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return c;
}

void runCases() {
  Options o;
  // Convex and simple concave shapes.
  tessellate("square", {square(0, 0, 4, 3)}, o);
  tessellate("hexagon_cw", {regular(6, 2, 1, 1, 1, true)}, o);
  tessellate("circle_150", {regular(150, 3, 0, 0)}, o);  // beyond the 100-vertex fast path
  tessellate("l_shape", {{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}}, o);
  tessellate("star_concave", {star(7, 3, 1.2, 0, 0)}, o);
  tessellate("comb", {{{0, 0}, {5, 0}, {5, 3}, {4, 3}, {4, 1}, {3, 1}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}}, o);
  tessellate("spiral", {{{0, 0}, {6, 0}, {6, 6}, {1, 6}, {1, 2}, {4, 2}, {4, 4}, {3, 4}, {3, 3}, {2, 3}, {2, 5}, {5, 5}, {5, 1}, {0, 1}}}, o);
  // Holes: opposite orientation (the usual way), same orientation, nested, several.
  const Contour outerSq = square(0, 0, 10, 10), hole = square(3, 3, 7, 7, true), holeSame = square(3, 3, 7, 7);
  everyRule("hole_reversed", {outerSq, hole}, o);
  everyRule("hole_same", {outerSq, holeSame}, o);
  everyRule("nested3", {square(0, 0, 12, 12), square(2, 2, 10, 10), square(4, 4, 8, 8)}, o);
  tessellate("holes_many", {square(0, 0, 12, 6), square(1, 1, 3, 5, true), square(4, 1, 6, 3, true), square(4, 4, 6, 5, true),
                            regular(9, 1.5, 9, 3, 1, true)}, o);
  tessellate("letter_b", {{{0, 0}, {5, 0}, {6, 1}, {6, 3}, {5, 4}, {6, 5}, {6, 7}, {5, 8}, {0, 8}},
                          {{1, 1}, {1, 3.5}, {4.5, 3.5}, {5, 2.5}, {5, 1.5}, {4.5, 1}},
                          {{1, 4.5}, {1, 7}, {4.5, 7}, {5, 6.5}, {5, 5.5}, {4.5, 4.5}}}, o);
  // Self-intersections: combine callback at every crossing.
  everyRule("bowtie", {{{0, 0}, {4, 4}, {4, 0}, {0, 4}}}, o);
  everyRule("pentagram", {regular(5, 3, 0, 0, 2)}, o);
  everyRule("squares_overlap", {square(0, 0, 4, 4), square(2, 1, 6, 5)}, o);
  everyRule("squares_overlap_opposite", {square(0, 0, 4, 4), square(2, 1, 6, 5, true)}, o);
  tessellate("heptagram_3", {regular(7, 3, 0, 0, 3)}, o);
  {
    Options n = o;
    n.rule = GLU_TESS_WINDING_NONZERO;
    tessellate("heptagram_3_nonzero", {regular(7, 3, 0, 0, 3)}, n);
  }
  // Coincident vertices and collinear runs.
  tessellate("touching_triangles", {{{0, 0}, {2, 0}, {1, 1}}, {{1, 1}, {2, 2}, {0, 2}}}, o);
  tessellate("dup_vertex_concave", {{{0, 0}, {4, 0}, {4, 0}, {4, 4}, {2, 1}, {2, 1}, {0, 4}}}, o);
  tessellate("collinear_runs", {{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {0, 1}}}, o);
  tessellate("shared_edge_squares", {square(0, 0, 2, 2), square(2, 0, 4, 2)}, o);
  tessellate("t_junction", {square(0, 0, 4, 4), {{4, 1}, {6, 1}, {6, 3}, {4, 3}}}, o);
  tessellate("degenerate_line", {{{0, 0}, {1, 1}, {2, 2}, {3, 3}}}, o);
  tessellate("degenerate_two_points", {{{0, 0}, {1, 1}}}, o);
  tessellate("empty_contours", {{}, {}, square(0, 0, 1, 1), {}}, o);
  tessellate("back_and_forth", {{{0, 0}, {4, 0}, {4, 4}, {2, 4}, {2, 6}, {2, 4}, {0, 4}}}, o);
  // Other planes and explicit normals.
  {
    Options p = o;
    p.dropAxis = 0;
    tessellate("plane_x", {{{2, 0, 0}, {2, 4, 0}, {2, 4, 4}, {2, 2, 1}, {2, 0, 4}}}, p);
    p.dropAxis = 1;
    tessellate("plane_y_hole", {{{0, 1, 0}, {0, 1, 6}, {6, 1, 6}, {6, 1, 0}}, {{2, 1, 2}, {4, 1, 2}, {4, 1, 4}, {2, 1, 4}}}, p);
    Options n = o;
    n.normal[2] = -1;
    everyRule("normal_minus_z_hole", {outerSq, hole}, n);
    n.normal[2] = 1;
    everyRule("normal_plus_z_cw_pentagon", {regular(5, 2, 0, 0, 1, true)}, n);
    everyRule("normal_plus_z_pentagram", {regular(5, 3, 0, 0, 2)}, n);
  }
  // Boundary only.
  {
    Options b = o;
    b.boundary = true;
    tessellate("boundary_square", {square(0, 0, 4, 3)}, b);
    tessellate("boundary_hole", {outerSq, hole}, b);
    tessellate("boundary_star", {star(6, 3, 1, 0, 0)}, b);
    everyRule("boundary_pentagram", {regular(5, 3, 0, 0, 2)}, b);
    everyRule("boundary_squares_overlap", {square(0, 0, 4, 4), square(2, 1, 6, 5)}, b);
    tessellate("boundary_letter_b", {{{0, 0}, {5, 0}, {6, 1}, {6, 3}, {5, 4}, {6, 5}, {6, 7}, {5, 8}, {0, 8}},
                                     {{1, 1}, {1, 3.5}, {4.5, 3.5}, {5, 2.5}, {5, 1.5}, {4.5, 1}},
                                     {{1, 4.5}, {1, 7}, {4.5, 7}, {5, 6.5}, {5, 5.5}, {4.5, 4.5}}}, b);
    b.normal[2] = -1;
    tessellate("boundary_hole_minus_z", {outerSq, hole}, b);
  }
  // Edge flags (GL_TRIANGLES only) and the _DATA callbacks.
  {
    Options e = o;
    e.flags = kEdgeFlags;
    tessellate("flags_square", {square(0, 0, 4, 3)}, e);
    tessellate("flags_star", {star(5, 3, 1.2, 0, 0)}, e);
    tessellate("flags_hole", {outerSq, hole}, e);
    e.rule = GLU_TESS_WINDING_NONZERO;
    tessellate("flags_squares_overlap_nonzero", {square(0, 0, 4, 4), square(2, 1, 6, 5)}, e);
    e.flags = kEdgeFlags | kDataCallbacks;
    e.rule = GLU_TESS_WINDING_ODD;
    tessellate("data_flags_pentagram", {regular(5, 3, 0, 0, 2)}, e);
    e.flags = kDataCallbacks;
    tessellate("data_hole", {outerSq, hole}, e);
    tessellate("data_square", {square(0, 0, 1, 1)}, e);
  }
  // Missing combine callback: the error, and nothing drawn. No callbacks at all: no GL calls.
  {
    Options c = o;
    c.flags = kNoCombine;
    tessellate("no_combine_bowtie", {{{0, 0}, {4, 4}, {4, 0}, {0, 4}}}, c);
    tessellate("no_combine_touching", {{{0, 0}, {2, 0}, {1, 1}}, {{1, 1}, {2, 2}, {0, 2}}}, c);
    c.flags = kNoCallbacks;
    tessellate("no_callbacks_hole", {outerSq, hole}, c);
    tessellate("no_callbacks_square", {square(0, 0, 1, 1)}, c);
  }
  // GLU 1.1.
  {
    header("glu11_hole", o);
    GLUtesselator* t = makeTess(kNone);
    gluBeginPolygon(t);
    double pts[8][3] = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}, {3, 3, 0}, {3, 7, 0}, {7, 7, 0}, {7, 3, 0}};
    for (int i = 0; i < 4; ++i) gluTessVertex(t, pts[i], pts[i]);
    gluNextContour(t, GLU_INTERIOR);
    for (int i = 4; i < 8; ++i) gluTessVertex(t, pts[i], pts[i]);
    gluEndPolygon(t);
    gluDeleteTess(t);
  }
  // Calls out of order, bad properties and callbacks, huge coordinates.
  {
    header("errors_order", o);
    GLUtesselator* t = makeTess(kNone);
    double v[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    gluTessVertex(t, v[0], v[0]);  // no polygon, no contour
    gluTessVertex(t, v[1], v[1]);
    gluTessVertex(t, v[2], v[2]);
    gluTessEndPolygon(t);  // contour still open: drawn after the error
    gluTessBeginPolygon(t, nullptr);
    gluTessBeginPolygon(t, nullptr);  // polygon still open: discarded
    gluTessEndContour(t);             // no contour
    gluTessBeginContour(t);
    gluTessBeginContour(t);  // contour still open
    gluTessVertex(t, v[0], v[0]);
    gluTessVertex(t, v[1], v[1]);
    gluTessVertex(t, v[3], v[3]);
    gluTessEndPolygon(t);
    gluTessBeginPolygon(t, nullptr);
    gluTessBeginContour(t);
    gluDeleteTess(t);  // open contour and polygon
  }
  {
    header("errors_properties", o);
    GLUtesselator* t = makeTess(kNone);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, 5);  // an integer: ignored
    gluTessProperty(t, GLU_TESS_WINDING_RULE, -3);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD + 0.5);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE);
    gluTessProperty(t, GLU_TESS_TOLERANCE, 2.0);
    gluTessProperty(t, GLU_TESS_TOLERANCE, -1.0);
    gluTessProperty(t, GLU_TESS_TOLERANCE, 0.25);
    gluTessProperty(t, 12345, 0);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, 7);
    double d = -1;
    gluGetTessProperty(t, GLU_TESS_WINDING_RULE, &d);
    std::fprintf(out, "P rule %g\n", d);
    gluGetTessProperty(t, GLU_TESS_TOLERANCE, &d);
    std::fprintf(out, "P tolerance %g\n", d);
    gluGetTessProperty(t, GLU_TESS_BOUNDARY_ONLY, &d);
    std::fprintf(out, "P boundary %g\n", d);
    gluGetTessProperty(t, 12345, &d);
    std::fprintf(out, "P bad %g\n", d);
    gluTessCallback(t, 12345, fn(&onError));
    gluTessCallback(t, GLU_TESS_EDGE_FLAG, fn(&onEdge));
    gluTessCallback(t, GLU_TESS_EDGE_FLAG, nullptr);  // flags off again: fan allowed
    gluTessCallback(t, GLU_TESS_BOUNDARY_ONLY, nullptr);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, 0);
    double sq[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    gluTessBeginPolygon(t, nullptr);
    gluTessBeginContour(t);
    for (auto& p : sq) gluTessVertex(t, p, p);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    gluDeleteTess(t);
  }
  // Random self-intersecting polygons (a fixed LCG): single contours, several contours, and
  // boundary-only, under every rule.
  unsigned seed = 12345;
  auto rnd = [&seed]() {
    seed = seed * 1103515245u + 12345u;
    return double((seed >> 8) & 0xffff) / 65536.0 * 10.0 + double((seed >> 4) & 15) / 7919.0;
  };
  for (int k = 0; k < 8; ++k) {
    Contour c;
    const int n = 5 + k;
    for (int i = 0; i < n; ++i) c.push_back({rnd(), rnd()});
    everyRule("random_single_" + std::to_string(k), {c}, o);
  }
  for (int k = 0; k < 6; ++k) {
    std::vector<Contour> cs(3);
    for (Contour& c : cs)
      for (int i = 0; i < 4 + k % 3; ++i) c.push_back({rnd(), rnd()});
    everyRule("random_multi_" + std::to_string(k), cs, o);
    Options b = o;
    b.boundary = true;
    b.rule = GLU_TESS_WINDING_NONZERO;
    tessellate("boundary_random_multi_" + std::to_string(k), cs, b);
  }
  tessellate("coord_too_large", {{{1e151, 0}, {1e150, 1e150}, {0, 1e150}, {-3e160, -1}}}, o);
}

// ---------------------------------------------------------------- comparison

struct P3 {
  double c[3];
};

struct Primitive {
  unsigned mode;
  std::vector<P3> v;
  std::vector<int> flag;  // edge flag in force at each vertex (-1: none sent yet)
};

struct CaseTrace {
  int axis = 2;
  std::vector<std::string> errors;
  std::vector<std::string> other;  // GL calls, wrong polygon data, property values
  std::vector<Primitive> prims;
  std::vector<P3> combines;
  bool sawFlag = false;
};

std::map<std::string, CaseTrace> readTrace(const char* path, std::vector<std::string>& order) {
  std::map<std::string, CaseTrace> cases;
  FILE* f = std::fopen(path, "r");
  if (!f) {
    std::fprintf(stderr, "cannot read %s\n", path);
    std::exit(2);
  }
  char line[1024];
  CaseTrace* cur = nullptr;
  int flag = -1;
  while (std::fgets(line, sizeof line, f)) {
    line[std::strcspn(line, "\n")] = 0;
    char name[256];
    int axis = 2;
    if (std::sscanf(line, "# %255s axis %d", name, &axis) == 2) {
      order.push_back(name);
      cur = &cases[name];
      cur->axis = axis;
      flag = -1;
      continue;
    }
    if (!cur) continue;
    P3 p{};
    unsigned u = 0;
    int k = 0;
    if (std::sscanf(line, "B %u", &u) == 1) {
      cur->prims.push_back(Primitive{u, {}, {}});
    } else if (std::sscanf(line, "V %lf %lf %lf", &p.c[0], &p.c[1], &p.c[2]) == 3 && !cur->prims.empty()) {
      cur->prims.back().v.push_back(p);
      cur->prims.back().flag.push_back(flag);
    } else if (std::sscanf(line, "F %d", &k) == 1) {
      flag = k;
      cur->sawFlag = true;
    } else if (std::sscanf(line, "C %lf %lf %lf", &p.c[0], &p.c[1], &p.c[2]) == 3) {
      cur->combines.push_back(p);
    } else if (std::strncmp(line, "ERR", 3) == 0) {
      cur->errors.push_back(line);
    } else if (line[0] != 'E' && line[0] != 'V') {
      cur->other.push_back(line);
    }
  }
  std::fclose(f);
  return cases;
}

struct Tri {
  double x[3], y[3];
  double area() const { return 0.5 * ((x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0])); }
  bool contains(double px, double py) const {
    const double d0 = (x[1] - x[0]) * (py - y[0]) - (y[1] - y[0]) * (px - x[0]);
    const double d1 = (x[2] - x[1]) * (py - y[1]) - (y[2] - y[1]) * (px - x[1]);
    const double d2 = (x[0] - x[2]) * (py - y[2]) - (y[0] - y[2]) * (px - x[2]);
    return (d0 >= 0 && d1 >= 0 && d2 >= 0) || (d0 <= 0 && d1 <= 0 && d2 <= 0);
  }
};

// (s, t) as the tessellator projects: the dropped axis' two successors in cyclic order.
void project(const P3& p, int axis, double& s, double& t) {
  s = p.c[(axis + 1) % 3];
  t = p.c[(axis + 2) % 3];
}

std::vector<Tri> triangles(const CaseTrace& c, std::vector<std::pair<double, int>>* flaggedLen) {
  std::vector<Tri> tris;
  auto make = [&](const Primitive& pr, int i, int j, int k) {
    Tri t{};
    const int idx[3] = {i, j, k};
    for (int n = 0; n < 3; ++n) project(pr.v[idx[n]], c.axis, t.x[n], t.y[n]);
    tris.push_back(t);
    if (flaggedLen)
      for (int n = 0; n < 3; ++n) {
        const int m = (n + 1) % 3;
        flaggedLen->push_back({std::hypot(t.x[m] - t.x[n], t.y[m] - t.y[n]), pr.flag[idx[n]]});
      }
  };
  for (const Primitive& pr : c.prims) {
    const int n = int(pr.v.size());
    if (pr.mode == GL_TRIANGLES)
      for (int i = 0; i + 2 < n; i += 3) make(pr, i, i + 1, i + 2);
    else if (pr.mode == GL_TRIANGLE_FAN)
      for (int i = 1; i + 1 < n; ++i) make(pr, 0, i, i + 1);
    else if (pr.mode == GL_TRIANGLE_STRIP)
      for (int i = 0; i + 2 < n; ++i) (i & 1) ? make(pr, i + 1, i, i + 2) : make(pr, i, i + 1, i + 2);
  }
  return tris;
}

using Loop = std::vector<P3>;
bool sameCyclic(const Loop& a, const Loop& b) {
  if (a.size() != b.size()) return false;
  const size_t n = a.size();
  auto eq = [](const P3& p, const P3& q) {
    return std::fabs(p.c[0] - q.c[0]) <= 1e-9 && std::fabs(p.c[1] - q.c[1]) <= 1e-9 && std::fabs(p.c[2] - q.c[2]) <= 1e-9;
  };
  for (size_t r = 0; r < n; ++r) {
    size_t k = 0;
    while (k < n && eq(a[k], b[(k + r) % n])) ++k;
    if (k == n) return true;
  }
  return n == 0;
}

// Combine positions depend on the float rounding of GLU's weights and on which piece of a crossed
// edge they are weighed on (1.5e-8 apart on the pentagram when weighed on whole edges); ours
// follow the reference's sweep order and agree to rounding.
constexpr double kCombineTolerance = 1e-9;

int compare(const char* oursPath, const char* refPath) {
  std::vector<std::string> order, refOrder;
  const std::map<std::string, CaseTrace> ours = readTrace(oursPath, order);
  const std::map<std::string, CaseTrace> ref = readTrace(refPath, refOrder);
  if (order != refOrder) {
    std::printf("FAIL: the two traces hold different cases\n");
    return 1;
  }
  int failures = 0;
  double worstCombine = 0;
  for (const std::string& name : order) {
    const CaseTrace& o = ours.at(name);
    const CaseTrace& r = ref.at(name);
    std::vector<std::string> why;
    if (o.errors != r.errors) why.push_back("errors differ");
    if (o.other != r.other) why.push_back("GL calls / properties / polygon data differ");
    // Primitive types GLU fixes.
    auto modes = [](const CaseTrace& c) {
      std::vector<unsigned> m;
      for (const Primitive& p : c.prims)
        if (std::find(m.begin(), m.end(), p.mode) == m.end()) m.push_back(p.mode);
      std::sort(m.begin(), m.end());
      return m;
    };
    const bool boundary = name.rfind("boundary", 0) == 0;
    if (boundary || o.sawFlag || r.sawFlag) {
      if (modes(o) != modes(r)) why.push_back("primitive types differ");
    }
    if (o.prims.empty() != r.prims.empty()) why.push_back("one draws, the other does not");
    if (boundary) {
      std::vector<Loop> lo, lr;
      for (const Primitive& p : o.prims) lo.push_back(p.v);
      for (const Primitive& p : r.prims) lr.push_back(p.v);
      std::vector<bool> matched(lr.size(), false);
      bool ok = lo.size() == lr.size();
      for (const Loop& l : lo) {
        bool found = false;
        for (size_t k = 0; k < lr.size() && !found; ++k)
          if (!matched[k] && sameCyclic(l, lr[k])) matched[k] = found = true;
        ok = ok && found;
      }
      if (!ok) why.push_back("boundary loops differ");
    } else {
      std::vector<std::pair<double, int>> fo, fr;
      const std::vector<Tri> to = triangles(o, &fo), tr = triangles(r, &fr);
      double minX = INFINITY, maxX = -INFINITY, minY = INFINITY, maxY = -INFINITY;
      double areaO = 0, areaR = 0;
      int signsO = 0, signsR = 0;  // bit 0: a positive triangle, bit 1: a negative one
      for (const Tri& t : to) areaO += std::fabs(t.area()), signsO |= t.area() > 0 ? 1 : t.area() < 0 ? 2 : 0;
      for (const Tri& t : tr) areaR += std::fabs(t.area()), signsR |= t.area() > 0 ? 1 : t.area() < 0 ? 2 : 0;
      for (const std::vector<Tri>* set : {&to, &tr})
        for (const Tri& t : *set)
          for (int k = 0; k < 3; ++k)
            minX = std::min(minX, t.x[k]), maxX = std::max(maxX, t.x[k]), minY = std::min(minY, t.y[k]),
            maxY = std::max(maxY, t.y[k]);
      if (std::fabs(areaO - areaR) > 1e-9 * std::max(1.0, areaR)) why.push_back("covered areas differ");
      if (signsO != signsR) why.push_back("triangle orientations differ");
      if (!to.empty() || !tr.empty()) {
        const int N = name.find("random") != std::string::npos ? 192 : 512;
        int mismatches = 0, overlaps = 0;
        for (int j = 0; j < N; ++j)
          for (int i = 0; i < N; ++i) {
            const double px = minX + (maxX - minX) * (i + 0.31830988618) / N;
            const double py = minY + (maxY - minY) * (j + 0.57721566490) / N;
            int co = 0, cr = 0;
            for (const Tri& t : to) co += t.contains(px, py);
            for (const Tri& t : tr) cr += t.contains(px, py);
            if ((co > 0) != (cr > 0)) ++mismatches;
            if (co > 1 && cr <= 1) ++overlaps;
          }
        if (mismatches) why.push_back("coverage differs at " + std::to_string(mismatches) + " sample points");
        if (overlaps) why.push_back("our triangles overlap at " + std::to_string(overlaps) + " sample points");
      }
      if (o.sawFlag || r.sawFlag) {
        double lo = 0, lr = 0;
        for (auto& [len, f] : fo) lo += f == 1 ? len : 0;
        for (auto& [len, f] : fr) lr += f == 1 ? len : 0;
        if (std::fabs(lo - lr) > 1e-9 * std::max(1.0, lr)) why.push_back("boundary edge lengths differ");
      }
    }
    // Combine positions: the same set of distinct places.
    auto distinct = [](const std::vector<P3>& v) {
      std::vector<P3> d;
      for (const P3& p : v) {
        bool seen = false;
        for (const P3& q : d)
          seen = seen || (std::fabs(p.c[0] - q.c[0]) <= kCombineTolerance && std::fabs(p.c[1] - q.c[1]) <= kCombineTolerance &&
                          std::fabs(p.c[2] - q.c[2]) <= kCombineTolerance);
        if (!seen) d.push_back(p);
      }
      return d;
    };
    const std::vector<P3> co = distinct(o.combines), cr = distinct(r.combines);
    bool combinesOk = co.size() == cr.size();
    double worst = 0;
    for (const P3& p : co) {
      double best = INFINITY;
      for (const P3& q : cr)
        best = std::min(best, std::max({std::fabs(p.c[0] - q.c[0]), std::fabs(p.c[1] - q.c[1]), std::fabs(p.c[2] - q.c[2])}));
      worst = std::max(worst, best);
    }
    worstCombine = std::max(worstCombine, worst);
    if (worst > kCombineTolerance) combinesOk = false;
    if (!combinesOk) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "combine positions differ (ours %zu, ref %zu distinct, worst %.3g)", co.size(), cr.size(), worst);
      why.push_back(buf);
    }
    if (!why.empty()) {
      ++failures;
      std::printf("FAIL %s:", name.c_str());
      for (const std::string& w : why) std::printf(" %s;", w.c_str());
      std::printf("\n");
    }
  }
  std::printf("%zu cases, %d differ; combine positions within %.3g of the reference\n", order.size(), failures, worstCombine);
  return failures ? 1 : 0;
}

// ---------------------------------------------------------------- bad input

void GLAPIENTRY quietVertex(void* d) {
  if (d) pool.front().c[0] += 0 * static_cast<const Vtx*>(d)->c[0];  // reads the vertex
}
void GLAPIENTRY quietCombine(GLdouble c[3], void*[4], GLfloat[4], void** result) {
  pool.push_back(Vtx{{c[0], c[1], c[2]}});
  *result = &pool.back();
}
void GLAPIENTRY quiet() {}
void GLAPIENTRY quietEnum(GLenum) {}
void GLAPIENTRY quietFlag(GLboolean) {}

// `--fuzz N`: N random polygons of degenerate input — vertices on small integer grids (coincident
// points, collinear overlapping edges, crossings at vertices), nearly collinear points, and
// extreme values (±1e150, 1e-300, NaN, infinities) — with random rules, modes, normals and
// callbacks. Passing means finishing: no crash, hang or (under the sanitizer build) bad access.
int fuzz(int iterations) {
  unsigned seed = 7;
  auto r = [&seed]() {
    seed = seed * 1664525u + 1013904223u;
    return seed >> 8;
  };
  pool.push_back(Vtx{{0, 0, 0}});
  long polygons = 0;
  for (int it = 0; it < iterations; ++it) {
    GLUtesselator* t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN, fn(&quietEnum));
    gluTessCallback(t, GLU_TESS_VERTEX, fn(&quietVertex));
    gluTessCallback(t, GLU_TESS_END, fn(&quiet));
    gluTessCallback(t, GLU_TESS_ERROR, fn(&quietEnum));
    if (r() % 4) gluTessCallback(t, GLU_TESS_COMBINE, fn(&quietCombine));
    if (r() % 3 == 0) gluTessCallback(t, GLU_TESS_EDGE_FLAG, fn(&quietFlag));
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD + r() % 5);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, r() % 4 == 0);
    if (r() % 5 == 0) gluTessNormal(t, int(r() % 3) - 1, int(r() % 3) - 1, int(r() % 3) - 1);
    const unsigned mode = r() % 4, grid = 2 + r() % 6;
    gluTessBeginPolygon(t, nullptr);
    const unsigned contours = 1 + r() % 4;
    for (unsigned c = 0; c < contours; ++c) {
      gluTessBeginContour(t);
      const unsigned n = r() % 12;
      for (unsigned i = 0; i < n; ++i) {
        Vtx v{};
        if (mode == 0) {
          v = Vtx{{double(r() % grid), double(r() % grid), 0}};
        } else if (mode == 1) {
          v = Vtx{{(r() % 1000) / 100.0, (r() % 1000) / 100.0, (r() % grid) * 0.01}};
        } else if (mode == 2) {
          const double a = (r() % grid) * 0.7;
          v = Vtx{{a, a * 2 + (r() % 2) * 1e-12, double(r() % 2)}};
        } else {
          const double k[] = {0, 1e150, -1e150, 1e-300, NAN, INFINITY, 3, 1e-9};
          v = Vtx{{k[r() % 8], k[r() % 8], k[r() % 8]}};
        }
        pool.push_back(v);
        gluTessVertex(t, pool.back().c, &pool.back());
      }
      gluTessEndContour(t);
    }
    gluTessEndPolygon(t);
    gluDeleteTess(t);
    ++polygons;
    if (pool.size() > 100000) pool.resize(1);
  }
  std::printf("%ld degenerate polygons tessellated\n", polygons);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::strcmp(argv[1], "--compare") == 0) return compare(argv[2], argv[3]);
  if (argc == 3 && std::strcmp(argv[1], "--fuzz") == 0) return fuzz(std::atoi(argv[2]));
  if (argc > 1 && !(out = std::fopen(argv[1], "w"))) return 2;
  runCases();
  if (out != stdout) std::fclose(out);
  return 0;
}
