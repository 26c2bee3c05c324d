// src/glu/GluTessMesh.cpp — the general tessellation path (GLU 1.3 §5.4–5.5): projection onto
// the plane, merging of coincident vertices, splitting at every crossing (the combine callback
// creates the crossing vertices), the planar map of the resulting edges, winding numbers of its
// faces, the winding rule's selection, and the boundary loops or the faces to triangulate.
//
// Facts of the reference (Debian's SGI libGLU) that decide the output, measured or from the
// GLU 1.3 text:
//  - the projection is axis-aligned: the axis of the normal's largest component is dropped and
//    the other two, in cyclic order, become (s, t), t negated when that component is negative, so
//    that (s, t) is counter-clockwise about the normal. Without gluTessNormal the normal is that
//    of the largest triangle formed by the two extreme vertices along the widest axis and any
//    third vertex, and t is negated if the contours' total signed area is negative;
//  - vertices merge only when their projections are exactly equal; each merge calls combine with
//    two vertices (weights 0.5, 0.5) at the surviving vertex's coordinates; a contour left with
//    fewer than three vertices is dropped;
//  - a crossing calls combine with the four endpoints, weights per edge 0.5·(the other endpoint's
//    L1 distance)/(edge's L1 length) rounded to float, and coordinates Σ weight·coords; without a
//    vertex from the callback the error GLU_TESS_NEED_COMBINE_CALLBACK is reported and nothing is
//    drawn. A vertex lying on an edge splits it without a combine call.
#include "glu/GluTess.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <utility>

namespace gl_compat::glu {
namespace {

struct MeshVertex {
  double s, t;
  double coords[3];
  void* data;
};

double orient(const MeshVertex& a, const MeshVertex& b, const MeshVertex& c) {
  return (b.s - a.s) * (c.t - a.t) - (b.t - a.t) * (c.s - a.s);
}

double l1(const MeshVertex& a, const MeshVertex& b) { return std::fabs(a.s - b.s) + std::fabs(a.t - b.t); }

int longAxis(const double v[3]) {
  int i = 0;
  if (std::fabs(v[1]) > std::fabs(v[0])) i = 1;
  if (std::fabs(v[2]) > std::fabs(v[i])) i = 2;
  return i;
}

void computeNormal(const std::vector<TessVertex>& v, double norm[3]) {
  double minVal[3], maxVal[3];
  size_t minIdx[3] = {0, 0, 0}, maxIdx[3] = {0, 0, 0};
  for (int k = 0; k < 3; ++k) minVal[k] = maxVal[k] = v[0].coords[k];
  for (size_t i = 1; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      if (v[i].coords[k] < minVal[k]) minVal[k] = v[i].coords[k], minIdx[k] = i;
      if (v[i].coords[k] > maxVal[k]) maxVal[k] = v[i].coords[k], maxIdx[k] = i;
    }
  int i = 0;
  if (maxVal[1] - minVal[1] > maxVal[0] - minVal[0]) i = 1;
  if (maxVal[2] - minVal[2] > maxVal[i] - minVal[i]) i = 2;
  norm[0] = norm[1] = 0;
  norm[2] = 1;
  if (!(minVal[i] < maxVal[i])) return;  // all vertices coincide
  const double* v1 = v[minIdx[i]].coords;
  const double* v2 = v[maxIdx[i]].coords;
  const double d1[3] = {v1[0] - v2[0], v1[1] - v2[1], v1[2] - v2[2]};
  double maxLen2 = 0;
  for (const TessVertex& w : v) {
    const double d2[3] = {w.coords[0] - v2[0], w.coords[1] - v2[1], w.coords[2] - v2[2]};
    const double n[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
    const double len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (len2 > maxLen2) {
      maxLen2 = len2;
      norm[0] = n[0], norm[1] = n[1], norm[2] = n[2];
    }
  }
  if (!(maxLen2 > 0)) {  // collinear: nothing has area; any plane containing the line will do
    norm[0] = norm[1] = norm[2] = 0;
    norm[longAxis(d1)] = 1;
  }
}

struct Segment {
  int a, b;  // directed, a contour edge (or a piece of one) from a to b
};

class Mesh {
 public:
  explicit Mesh(GLUtesselator& t) : tess(t) {}

  bool build(TessOutput& out);

 private:
  GLUtesselator& tess;
  std::vector<MeshVertex> verts;
  std::map<std::pair<double, double>, int> byPosition;
  std::vector<Segment> segs;

  // Planar map: half-edge 2e runs edgeU[e] -> edgeV[e], 2e+1 back; net[e] counts contour edges
  // from U to V minus those from V to U.
  std::vector<int> edgeU, edgeV, net;
  std::vector<std::vector<int>> outgoing;  // per vertex, half-edges sorted by angle (CCW)
  std::vector<int> slot;                   // half-edge -> index in outgoing[origin]
  std::vector<int> faceOf;                 // half-edge -> face on its left (0: unbounded)
  std::vector<int> windingOf;              // per face

  int origin(int h) const { return (h & 1) ? edgeV[h >> 1] : edgeU[h >> 1]; }
  int netOf(int h) const { return (h & 1) ? -net[h >> 1] : net[h >> 1]; }
  int nextInFace(int h) const {
    const int v = origin(h ^ 1);
    const std::vector<int>& out = outgoing[v];
    const int k = slot[h ^ 1];
    return out[(k + int(out.size()) - 1) % int(out.size())];
  }
  bool inside(int face) const;

  bool addContours();
  int mergeOrAdd(const MeshVertex& v);
  bool splitCrossings();
  void buildMap();
  void traceFaces(std::vector<std::vector<int>>& faceLoops, std::vector<std::vector<int>>& holeLoops,
                  std::vector<int>& holeContainer);
  void computeWinding(int faceCount);
  void boundaryLoops(TessOutput& out);
  OutlinePoint outlinePoint(int h) const {
    const MeshVertex& v = verts[origin(h)];
    return OutlinePoint{v.s, v.t, origin(h), v.data, !inside(faceOf[h ^ 1])};
  }
};

bool Mesh::inside(int face) const {
  const int w = windingOf[face];
  switch (tess.windingRule) {
    case GLU_TESS_WINDING_ODD: return (w & 1) != 0;
    case GLU_TESS_WINDING_NONZERO: return w != 0;
    case GLU_TESS_WINDING_POSITIVE: return w > 0;
    case GLU_TESS_WINDING_NEGATIVE: return w < 0;
    default: return w >= 2 || w <= -2;
  }
}

// Adds a vertex, or merges it into an existing one at exactly the same (s, t) with a
// two-vertex combine (whose data, if any, replaces the survivor's).
void mergeVertexData(GLUtesselator& tess, MeshVertex& keep, void* other) {
  void* data[4] = {keep.data, other, nullptr, nullptr};
  const float weights[4] = {0.5f, 0.5f, 0.0f, 0.0f};
  if (void* d = tess.callCombine(keep.coords, data, weights)) keep.data = d;
}

int Mesh::mergeOrAdd(const MeshVertex& v) {
  auto [it, added] = byPosition.emplace(std::make_pair(v.s, v.t), int(verts.size()));
  if (added) {
    verts.push_back(v);
    return it->second;
  }
  mergeVertexData(tess, verts[it->second], v.data);
  return it->second;
}

bool Mesh::addContours() {
  double norm[3] = {tess.normal[0], tess.normal[1], tess.normal[2]};
  const bool computed = norm[0] == 0 && norm[1] == 0 && norm[2] == 0;
  if (tess.vertices.empty()) return false;
  if (computed) {
    // The reference visits each contour's vertices from the second, the first last (its mesh
    // inserts each new vertex before the contour's first); ties for the extremes go to the
    // first visited (measured on two opposite squares of zero total area).
    std::vector<TessVertex> visit;
    visit.reserve(tess.vertices.size());
    for (size_t c = 0; c < tess.contourStart.size(); ++c) {
      const size_t b = tess.contourStart[c];
      const size_t e = c + 1 < tess.contourStart.size() ? tess.contourStart[c + 1] : tess.vertices.size();
      if (e == b) continue;
      visit.insert(visit.end(), tess.vertices.begin() + long(b) + 1, tess.vertices.begin() + long(e));
      visit.push_back(tess.vertices[b]);
    }
    computeNormal(visit, norm);
  }
  const int i = longAxis(norm);
  const double tSign = norm[i] > 0 ? 1.0 : -1.0;
  std::vector<MeshVertex> projected(tess.vertices.size());
  for (size_t k = 0; k < projected.size(); ++k) {
    const TessVertex& tv = tess.vertices[k];
    MeshVertex& m = projected[k];
    m.s = tv.coords[(i + 1) % 3];
    m.t = tSign * tv.coords[(i + 2) % 3];
    std::copy(tv.coords, tv.coords + 3, m.coords);
    m.data = tv.data;
  }
  // Contours as index lists; consecutive coincident vertices merge (while 3 remain).
  std::vector<std::vector<size_t>> contours;
  for (size_t c = 0; c < tess.contourStart.size(); ++c) {
    const size_t b = tess.contourStart[c];
    const size_t e = c + 1 < tess.contourStart.size() ? tess.contourStart[c + 1] : tess.vertices.size();
    std::vector<size_t> idx(e - b);
    std::iota(idx.begin(), idx.end(), b);
    if (idx.size() < 3) continue;
    auto same = [&](size_t x, size_t y) { return projected[x].s == projected[y].s && projected[x].t == projected[y].t; };
    for (size_t k = 0; k < idx.size() && idx.size() >= 3;) {
      const size_t next = (k + 1) % idx.size();
      if (same(idx[k], idx[next])) {
        MeshVertex& keep = projected[idx[next]];
        mergeVertexData(tess, keep, projected[idx[k]].data);
        idx.erase(idx.begin() + long(k));
        if (k > 0) --k;
      } else {
        ++k;
      }
    }
    if (idx.size() >= 3) contours.push_back(std::move(idx));
  }
  if (computed) {
    double area = 0;
    for (const std::vector<size_t>& c : contours)
      for (size_t k = 0; k < c.size(); ++k) {
        const MeshVertex& a = projected[c[k]];
        const MeshVertex& b = projected[c[(k + 1) % c.size()]];
        area += a.s * b.t - b.s * a.t;
      }
    if (area < 0)
      for (MeshVertex& m : projected) m.t = -m.t;
  }
  for (const std::vector<size_t>& c : contours) {
    std::vector<int> ids;
    ids.reserve(c.size());
    for (size_t k : c) ids.push_back(mergeOrAdd(projected[k]));
    for (size_t k = 0; k < ids.size(); ++k) {
      const int a = ids[k], b = ids[(k + 1) % ids.size()];
      if (a != b) segs.push_back({a, b});
    }
  }
  return !segs.empty();
}

// Splits every segment where another crosses it (a new vertex from the combine callback) and
// where a vertex lies on it.
//
// Crossings are found by a left-to-right sweep over the vertices in (s, t) order, testing the
// edges that become neighbours on the sweep line, and each crossing splits the two edges at
// once: a later crossing on the same edge is weighed on the piece it lies in, whose ends may be
// earlier crossings. That is how the reference's sweep weighs them, so the combine positions
// agree to rounding rather than to the float weights' 1e-7 (measured on the pentagram).
bool Mesh::splitCrossings() {
  const size_t n = segs.size();
  auto before = [&](int a, int b) {
    const MeshVertex &A = verts[a], &B = verts[b];
    return A.s < B.s || (A.s == B.s && A.t < B.t);
  };
  struct Piece {
    size_t seg;
    int l, r;  // l before r in sweep order
  };
  std::vector<int> lo(n), hi(n);
  std::vector<std::vector<size_t>> startingAt(verts.size());
  std::vector<std::vector<int>> splits(n);
  auto cmp = [&](int a, int b) { return before(a, b); };
  std::set<int, decltype(cmp)> events(cmp);
  for (size_t k = 0; k < n; ++k) {
    lo[k] = before(segs[k].a, segs[k].b) ? segs[k].a : segs[k].b;
    hi[k] = lo[k] == segs[k].a ? segs[k].b : segs[k].a;
    startingAt[lo[k]].push_back(k);
    events.insert(lo[k]);
    events.insert(hi[k]);
  }
  auto nextStop = [&](size_t k, int v) {
    int best = hi[k];
    for (int x : splits[k])
      if (before(v, x) && before(x, best)) best = x;
    return best;
  };
  std::vector<Piece> active;  // bottom to top along the sweep line
  std::set<std::pair<size_t, size_t>> crossed;
  bool failed = false;
  // Tests two neighbouring pieces for a proper crossing beyond the current event.
  auto check = [&](size_t i, size_t j, int event) {
    Piece& U = active[i];
    Piece& W = active[j];
    if (U.l == W.l || U.r == W.r || U.l == W.r || U.r == W.l) return;
    const MeshVertex &u0 = verts[U.l], &u1 = verts[U.r], &w0 = verts[W.l], &w1 = verts[W.r];
    const double d1 = orient(w0, w1, u0), d2 = orient(w0, w1, u1);
    const double d3 = orient(u0, u1, w0), d4 = orient(u0, u1, w1);
    if (!((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0))) return;
    if (!((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return;
    // Two straight edges cross once: rounding must not make their pieces cross again (which
    // could go on without end on degenerate input).
    if (!crossed.insert({std::min(U.seg, W.seg), std::max(U.seg, W.seg)}).second) return;
    const double f = d1 / (d1 - d2);
    MeshVertex p{};
    p.s = std::clamp(u0.s + f * (u1.s - u0.s), std::max(std::min(u0.s, u1.s), std::min(w0.s, w1.s)),
                     std::min(std::max(u0.s, u1.s), std::max(w0.s, w1.s)));
    p.t = std::clamp(u0.t + f * (u1.t - u0.t), std::max(std::min(u0.t, u1.t), std::min(w0.t, w1.t)),
                     std::min(std::max(u0.t, u1.t), std::max(w0.t, w1.t)));
    int id = -1;
    auto found = byPosition.find({p.s, p.t});
    // A crossing at (or within rounding of) an end of either piece is that vertex: an edge
    // through a vertex is split there without a combine call.
    const double near = 1e-12 * (l1(u0, u1) + l1(w0, w1));
    const int ends[4] = {U.l, U.r, W.l, W.r};
    for (int e : ends)
      if (id < 0 && l1(p, verts[e]) <= near) id = e;
    if (id >= 0) {
    } else if (found != byPosition.end()) {
      id = found->second;  // the crossing is an existing vertex: a split, no combine
    } else {
      float w[4];
      auto edgeWeights = [&](const MeshVertex& o, const MeshVertex& d, float* out) {
        const double t1 = l1(p, o);
        const double t2 = l1(p, d);
        const double sum = t1 + t2;
        out[0] = sum > 0 ? float(0.5 * t2 / sum) : 0.25f;
        out[1] = sum > 0 ? float(0.5 * t1 / sum) : 0.25f;
      };
      edgeWeights(u0, u1, w);
      edgeWeights(w0, w1, w + 2);
      for (int k = 0; k < 3; ++k)
        p.coords[k] = (double(w[0]) * u0.coords[k] + double(w[1]) * u1.coords[k]) +
                      (double(w[2]) * w0.coords[k] + double(w[3]) * w1.coords[k]);
      void* data[4] = {u0.data, u1.data, w0.data, w1.data};
      p.data = tess.callCombine(p.coords, data, w);
      if (!p.data) {
        tess.reportError(GLU_TESS_NEED_COMBINE_CALLBACK);
        failed = true;
        return;
      }
      id = int(verts.size());
      byPosition.emplace(std::make_pair(p.s, p.t), id);
      verts.push_back(p);  // invalidates u0..w1: not used below
      startingAt.emplace_back();
    }
    if (!before(event, id)) return;  // rounding put it behind the sweep: leave the edges whole
    // Pieces lying on the same line as U or W (a contour edge drawn twice, overlapping collinear
    // edges) split there too, or they would cross the new edges without a vertex.
    const int ul = U.l, ur = U.r, wl = W.l, wr = W.r;
    for (Piece& V : active) {
      const bool onU = orient(verts[ul], verts[ur], verts[V.l]) == 0 && orient(verts[ul], verts[ur], verts[V.r]) == 0;
      const bool onW = orient(verts[wl], verts[wr], verts[V.l]) == 0 && orient(verts[wl], verts[wr], verts[V.r]) == 0;
      if ((onU || onW) && before(V.l, id) && before(id, V.r)) {
        splits[V.seg].push_back(id);
        V.r = id;
      }
    }
    splits[U.seg].push_back(id);
    splits[W.seg].push_back(id);
    U.r = id;
    W.r = id;
    events.insert(id);
  };
  while (!events.empty() && !failed) {
    const int v = *events.begin();
    events.erase(events.begin());
    const MeshVertex P = verts[v];
    // Pieces ending at v or passing exactly through it (which v splits, without a combine).
    std::vector<Piece> through;
    size_t pos = active.size();
    bool posKnown = false;
    for (size_t i = 0; i < active.size();) {
      Piece& e = active[i];
      const bool ends = e.r == v;
      // Through v, to rounding (the piece may end at an earlier crossing's inexact vertex).
      const double len = l1(verts[e.l], verts[e.r]);
      const bool passes = !ends && std::fabs(orient(verts[e.l], verts[e.r], P)) <= 1e-12 * len * len;
      if (ends || passes) {
        if (passes) splits[e.seg].push_back(v);
        through.push_back(e);
        if (!posKnown) pos = i, posKnown = true;
        active.erase(active.begin() + long(i));
        continue;
      }
      if (!posKnown && orient(verts[e.l], verts[e.r], P) < 0) pos = i, posKnown = true;
      ++i;
    }
    std::vector<Piece> outgoing;
    for (const Piece& e : through)
      if (hi[e.seg] != v) outgoing.push_back({e.seg, v, nextStop(e.seg, v)});
    for (size_t k : startingAt[v]) outgoing.push_back({k, v, nextStop(k, v)});
    std::sort(outgoing.begin(), outgoing.end(), [&](const Piece& x, const Piece& y) {
      return orient(P, verts[x.r], verts[y.r]) > 0;
    });
    active.insert(active.begin() + long(pos), outgoing.begin(), outgoing.end());
    const size_t k = outgoing.size();
    if (k == 0) {
      if (pos > 0 && pos < active.size()) check(pos - 1, pos, v);
    } else {
      if (pos > 0) check(pos - 1, pos, v);
      if (!failed && pos + k < active.size()) check(pos + k - 1, pos + k, v);
    }
  }
  if (failed) return false;
  // Vertices lying exactly inside a segment (T-junctions, overlapping collinear edges).
  std::vector<int> byS(verts.size());
  std::iota(byS.begin(), byS.end(), 0);
  std::sort(byS.begin(), byS.end(), [&](int p, int q) { return verts[p].s < verts[q].s; });
  for (size_t k = 0; k < n; ++k) {
    const MeshVertex& a = verts[segs[k].a];
    const MeshVertex& b = verts[segs[k].b];
    const double lo = std::min(a.s, b.s), hi = std::max(a.s, b.s);
    const double tLo = std::min(a.t, b.t), tHi = std::max(a.t, b.t);
    auto first = std::lower_bound(byS.begin(), byS.end(), lo, [&](int p, double s) { return verts[p].s < s; });
    for (auto it = first; it != byS.end() && verts[*it].s <= hi; ++it) {
      const int v = *it;
      if (v == segs[k].a || v == segs[k].b) continue;
      const MeshVertex& p = verts[v];
      if (p.t < tLo || p.t > tHi || orient(a, b, p) != 0) continue;
      splits[k].push_back(v);
    }
  }
  // Replace each segment by its pieces, ordered along it.
  std::vector<Segment> pieces;
  pieces.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    std::vector<int>& sp = splits[k];
    const Segment s = segs[k];
    if (sp.empty()) {
      pieces.push_back(s);
      continue;
    }
    const MeshVertex& a = verts[s.a];
    const double ds = verts[s.b].s - a.s, dt = verts[s.b].t - a.t;
    auto along = [&](int v) { return (verts[v].s - a.s) * ds + (verts[v].t - a.t) * dt; };
    std::sort(sp.begin(), sp.end(), [&](int p, int q) { return along(p) < along(q); });
    sp.erase(std::unique(sp.begin(), sp.end()), sp.end());
    int prev = s.a;
    for (int v : sp) {
      if (v != prev) pieces.push_back({prev, v});
      prev = v;
    }
    if (prev != s.b) pieces.push_back({prev, s.b});
  }
  segs = std::move(pieces);
  return true;
}

void Mesh::buildMap() {
  std::map<std::pair<int, int>, int> count;
  for (const Segment& s : segs) {
    if (s.a < s.b) ++count[{s.a, s.b}];
    else --count[{s.b, s.a}];
  }
  outgoing.assign(verts.size(), {});
  for (const auto& [key, c] : count) {
    if (c == 0) continue;  // edges that cancel change no winding number
    const int e = int(edgeU.size());
    edgeU.push_back(key.first);
    edgeV.push_back(key.second);
    net.push_back(c);
    outgoing[key.first].push_back(2 * e);
    outgoing[key.second].push_back(2 * e + 1);
  }
  slot.assign(2 * edgeU.size(), 0);
  for (size_t v = 0; v < verts.size(); ++v) {
    std::vector<int>& out = outgoing[v];
    std::vector<std::pair<double, int>> byAngle;
    byAngle.reserve(out.size());
    for (int h : out) {
      const MeshVertex& d = verts[origin(h ^ 1)];
      byAngle.push_back({std::atan2(d.t - verts[v].t, d.s - verts[v].s), h});
    }
    std::sort(byAngle.begin(), byAngle.end());
    for (size_t k = 0; k < out.size(); ++k) {
      out[k] = byAngle[k].second;
      slot[out[k]] = int(k);
    }
  }
}

double loopArea(const std::vector<MeshVertex>& verts, const std::vector<int>& loopOrigins) {
  double area = 0;
  for (size_t k = 0; k < loopOrigins.size(); ++k) {
    const MeshVertex& a = verts[loopOrigins[k]];
    const MeshVertex& b = verts[loopOrigins[(k + 1) % loopOrigins.size()]];
    area += a.s * b.t - b.s * a.t;
  }
  return 0.5 * area;
}

// Even-odd point-in-polygon of p against a closed loop of vertex ids.
bool pointInLoop(const std::vector<MeshVertex>& verts, const std::vector<int>& loopOrigins, const MeshVertex& p) {
  bool in = false;
  for (size_t k = 0, j = loopOrigins.size() - 1; k < loopOrigins.size(); j = k++) {
    const MeshVertex& a = verts[loopOrigins[k]];
    const MeshVertex& b = verts[loopOrigins[j]];
    if ((a.t > p.t) != (b.t > p.t)) {
      const double x = a.s + (p.t - a.t) * (b.s - a.s) / (b.t - a.t);
      if (p.s < x) in = !in;
    }
  }
  return in;
}

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Faces: counter-clockwise loops (positive area) are bounded faces 1..F; the others are the
// outer boundaries of connected components, each lying in the smallest face of another
// component that contains it (or the unbounded face 0).
void Mesh::traceFaces(std::vector<std::vector<int>>& faceLoops, std::vector<std::vector<int>>& holeLoops,
                      std::vector<int>& holeContainer) {
  const int halfEdges = int(slot.size());
  std::vector<int> loopOf(halfEdges, -1);
  std::vector<std::vector<int>> loops;
  for (int h = 0; h < halfEdges; ++h) {
    if (loopOf[h] >= 0) continue;
    std::vector<int> loop;
    for (int g = h; loopOf[g] < 0 && int(loop.size()) <= halfEdges; g = nextInFace(g)) {
      loopOf[g] = int(loops.size());
      loop.push_back(g);
    }
    loops.push_back(std::move(loop));
  }
  std::vector<int> parent(verts.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t e = 0; e < edgeU.size(); ++e) parent[findRoot(parent, edgeU[e])] = findRoot(parent, edgeV[e]);

  std::vector<std::vector<int>> origins(loops.size());
  std::vector<double> area(loops.size());
  std::vector<int> loopFace(loops.size(), -1);
  for (size_t l = 0; l < loops.size(); ++l) {
    for (int h : loops[l]) origins[l].push_back(origin(h));
    area[l] = loopArea(verts, origins[l]);
    if (area[l] > 0) {
      loopFace[l] = int(faceLoops.size()) + 1;
      faceLoops.push_back(loops[l]);
    }
  }
  for (size_t l = 0; l < loops.size(); ++l) {
    if (area[l] > 0) continue;
    const int comp = findRoot(parent, origins[l][0]);
    const MeshVertex& p = verts[origins[l][0]];
    int best = 0;
    double bestArea = 0;
    for (size_t f = 0; f < loops.size(); ++f) {
      if (!(area[f] > 0) || findRoot(parent, origins[f][0]) == comp) continue;
      if (best && area[f] >= bestArea) continue;
      if (!pointInLoop(verts, origins[f], p)) continue;
      best = loopFace[f];
      bestArea = area[f];
    }
    loopFace[l] = best;
    holeLoops.push_back(loops[l]);
    holeContainer.push_back(best);
  }
  faceOf.assign(halfEdges, 0);
  for (int h = 0; h < halfEdges; ++h) faceOf[h] = loopFace[loopOf[h]];
}

// Winding numbers from the unbounded face (0) across each edge: the face on an edge's left has
// the winding of the face on its right plus the edge's net count (GLU 1.3 §5.4).
void Mesh::computeWinding(int faceCount) {
  std::vector<std::vector<int>> edgesOfFace(faceCount + 1);
  for (int h = 0; h < int(faceOf.size()); ++h) edgesOfFace[faceOf[h]].push_back(h);
  windingOf.assign(faceCount + 1, 0);
  std::vector<bool> known(faceCount + 1, false);
  std::vector<int> queue{0};
  known[0] = true;
  for (size_t q = 0; q < queue.size(); ++q) {
    const int f = queue[q];
    for (int h : edgesOfFace[f]) {
      const int g = faceOf[h ^ 1];
      if (known[g]) continue;
      known[g] = true;
      windingOf[g] = windingOf[f] - netOf(h);
      queue.push_back(g);
    }
  }
}

// Boundary-only output: the edges with an interior face on the left and an exterior one on the
// right, linked into loops by turning clockwise at each vertex to the next such edge.
void Mesh::boundaryLoops(TessOutput& out) {
  const int halfEdges = int(slot.size());
  auto isBoundary = [&](int h) { return inside(faceOf[h]) && !inside(faceOf[h ^ 1]); };
  std::vector<bool> used(halfEdges, false);
  for (int h = 0; h < halfEdges; ++h) {
    if (used[h] || !isBoundary(h)) continue;
    std::vector<void*> loop;
    for (int g = h; !used[g];) {
      used[g] = true;
      loop.push_back(verts[origin(g)].data);
      const std::vector<int>& around = outgoing[origin(g ^ 1)];
      const int deg = int(around.size());
      int next = -1;
      for (int step = 1; step <= deg; ++step) {
        const int cand = around[(slot[g ^ 1] - step + deg * 2) % deg];
        if (isBoundary(cand)) {
          next = cand;
          break;
        }
      }
      if (next < 0) break;
      g = next;
    }
    out.loops.push_back(std::move(loop));
  }
}

bool Mesh::build(TessOutput& out) {
  if (!addContours()) return true;
  if (!splitCrossings()) return false;
  buildMap();
  std::vector<std::vector<int>> faceLoops, holeLoops;
  std::vector<int> holeContainer;
  traceFaces(faceLoops, holeLoops, holeContainer);
  computeWinding(int(faceLoops.size()));
  if (tess.boundaryOnly) {
    boundaryLoops(out);
    return true;
  }
  for (size_t f = 0; f < faceLoops.size(); ++f) {
    const int face = int(f) + 1;
    if (!inside(face)) continue;
    std::vector<OutlinePoint> outer;
    for (int h : faceLoops[f]) outer.push_back(outlinePoint(h));
    std::vector<std::vector<OutlinePoint>> holes;
    for (size_t l = 0; l < holeLoops.size(); ++l) {
      if (holeContainer[l] != face) continue;
      holes.emplace_back();
      for (int h : holeLoops[l]) holes.back().push_back(outlinePoint(h));
    }
    triangulateFace(outer, holes, out.triangles);
  }
  return true;
}

}  // namespace

bool tessellatePolygon(GLUtesselator& tess, TessOutput& out) {
  Mesh mesh(tess);
  return mesh.build(out);
}

}  // namespace gl_compat::glu
