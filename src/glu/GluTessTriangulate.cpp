// src/glu/GluTessTriangulate.cpp — triangulation of one face of the tessellator's planar map
// (GLU 1.3 §5.5 asks only for triangles covering the selected regions): holes are joined to the
// outline by bridges (from each hole's rightmost vertex to a visible outline vertex, rightmost
// holes first), then ears are clipped. Faces come from GluTessMesh.cpp with every crossing
// split and no vertex inside an edge, so the outline is simple but for repeated vertices (a
// vertex where the face touches itself, and the bridges' two copies); points at the same vertex
// are told apart by id. Degenerate remains (collinear, zero area) are dropped; no input loops
// forever or reads outside the outline.
#include "glu/GluTess.h"

#include <algorithm>
#include <cmath>

namespace gl_compat::glu {
namespace {

struct Node {
  OutlinePoint p;
  int prev, next;
};

double cross(const OutlinePoint& a, const OutlinePoint& b, const OutlinePoint& c) {
  return (b.s - a.s) * (c.t - a.t) - (b.t - a.t) * (c.s - a.s);
}

class EarClipper {
 public:
  std::vector<Node> nodes;

  int addLoop(const std::vector<OutlinePoint>& loop) {
    const int first = int(nodes.size());
    const int n = int(loop.size());
    for (int k = 0; k < n; ++k) nodes.push_back(Node{loop[k], first + (k + n - 1) % n, first + (k + 1) % n});
    return first;
  }

  // Whether direction `to` from node a lies within the face's angle at a (interior on the left
  // of the outline).
  bool locallyInside(int a, const OutlinePoint& to) const {
    const OutlinePoint& pa = nodes[a].p;
    const OutlinePoint& pn = nodes[nodes[a].next].p;
    const OutlinePoint& pp = nodes[nodes[a].prev].p;
    if (cross(pp, pa, pn) > 0) return cross(pa, pn, to) > 0 && cross(pa, to, pp) > 0;
    return !(cross(pa, pp, to) > 0 && cross(pa, to, pn) > 0);
  }

  // Joins the hole starting at node `hole` into the outline containing node `outer`.
  void bridge(int outer, int hole) {
    int m = hole;
    for (int k = nodes[hole].next; k != hole; k = nodes[k].next)
      if (nodes[k].p.s > nodes[m].p.s) m = k;
    const OutlinePoint M = nodes[m].p;
    // The nearest outline edge hit by the ray from M towards +s.
    double bestX = INFINITY;
    int hitEdge = -1;
    int k = outer;
    do {
      const OutlinePoint& a = nodes[k].p;
      const OutlinePoint& b = nodes[nodes[k].next].p;
      if (a.t != b.t && std::min(a.t, b.t) <= M.t && M.t <= std::max(a.t, b.t)) {
        const double x = a.s + (M.t - a.t) * (b.s - a.s) / (b.t - a.t);
        if (x >= M.s && x < bestX) bestX = x, hitEdge = k;
      }
      k = nodes[k].next;
    } while (k != outer);
    int target = outer;
    if (hitEdge >= 0) {
      const int a = hitEdge, b = nodes[hitEdge].next;
      target = nodes[a].p.s > nodes[b].p.s ? a : b;
      if (nodes[a].p.t == M.t && nodes[a].p.s == bestX) target = a;
      else if (nodes[b].p.t == M.t && nodes[b].p.s == bestX) target = b;
      else {
        // A vertex inside the triangle (M, hit point, target) would block the bridge: take the
        // one closest in angle to the ray.
        const OutlinePoint I{bestX, M.t, -1, nullptr, false};
        const OutlinePoint P = nodes[target].p;
        const double orientation = cross(M, I, P);
        double bestTan = INFINITY, bestDist = INFINITY;
        k = outer;
        do {
          const OutlinePoint& q = nodes[k].p;
          if (q.id != P.id && q.s >= M.s) {
            const double c1 = cross(M, I, q), c2 = cross(I, P, q), c3 = cross(P, M, q);
            const bool in = orientation > 0 ? (c1 >= 0 && c2 >= 0 && c3 >= 0) : (c1 <= 0 && c2 <= 0 && c3 <= 0);
            if (in && q.s > M.s) {
              const double tanAngle = std::fabs(q.t - M.t) / (q.s - M.s);
              const double dist = q.s - M.s;
              if (tanAngle < bestTan || (tanAngle == bestTan && dist < bestDist)) {
                bestTan = tanAngle, bestDist = dist;
                target = k;
              }
            }
          }
          k = nodes[k].next;
        } while (k != outer);
      }
    }
    // Of several copies of the target vertex, the one whose angle the bridge enters.
    const int targetId = nodes[target].p.id;
    k = outer;
    do {
      if (nodes[k].p.id == targetId && locallyInside(k, M)) {
        target = k;
        break;
      }
      k = nodes[k].next;
    } while (k != outer);
    // target -> m ... (hole) ... -> m' -> target' -> old next of target.
    const int m2 = int(nodes.size());
    nodes.push_back(Node{nodes[m].p, nodes[m].prev, -1});
    const int t2 = int(nodes.size());
    nodes.push_back(Node{nodes[target].p, m2, nodes[target].next});
    nodes[m2].next = t2;
    nodes[m2].p.boundaryToNext = false;
    nodes[nodes[m].prev].next = m2;
    nodes[nodes[target].next].prev = t2;
    nodes[target].next = m;
    nodes[target].p.boundaryToNext = false;
    nodes[m].prev = target;
  }

  bool isEar(int b) const {
    const int a = nodes[b].prev, c = nodes[b].next;
    const OutlinePoint &pa = nodes[a].p, &pb = nodes[b].p, &pc = nodes[c].p;
    if (!(cross(pa, pb, pc) > 0)) return false;
    const double minS = std::min({pa.s, pb.s, pc.s}), maxS = std::max({pa.s, pb.s, pc.s});
    const double minT = std::min({pa.t, pb.t, pc.t}), maxT = std::max({pa.t, pb.t, pc.t});
    for (int k = nodes[c].next; k != a; k = nodes[k].next) {
      const OutlinePoint& q = nodes[k].p;
      if (q.id == pa.id || q.id == pb.id || q.id == pc.id) continue;
      if (q.s < minS || q.s > maxS || q.t < minT || q.t > maxT) continue;
      // Only a reflex point can block an ear: if a convex one lies inside, so does a reflex one.
      if (cross(nodes[nodes[k].prev].p, q, nodes[nodes[k].next].p) > 0) continue;
      if (cross(pa, pb, q) >= 0 && cross(pb, pc, q) >= 0 && cross(pc, pa, q) >= 0) return false;
    }
    return true;
  }

  void emit(int a, int b, int c, bool lastEdge, std::vector<TessTriangle>& out) const {
    const OutlinePoint &pa = nodes[a].p, &pb = nodes[b].p, &pc = nodes[c].p;
    if (!(cross(pa, pb, pc) > 0)) return;  // degenerate: covers nothing
    out.push_back(TessTriangle{{pa.data, pb.data, pc.data}, {pa.boundaryToNext, pb.boundaryToNext, lastEdge}});
  }

  void unlink(int b) {
    const int a = nodes[b].prev, c = nodes[b].next;
    nodes[a].next = c;
    nodes[c].prev = a;
  }

  void clip(int start, int count, std::vector<TessTriangle>& out) {
    int cur = start;
    int sinceLastEar = 0;
    while (count > 3) {
      const int a = nodes[cur].prev, c = nodes[cur].next;
      if (isEar(cur)) {
        emit(a, cur, c, false, out);
        unlink(cur);
        nodes[a].p.boundaryToNext = false;  // a -> c is a new interior edge
        --count;
        cur = c;
        sinceLastEar = 0;
        continue;
      }
      cur = c;
      if (++sinceLastEar < count) continue;
      // No ear in a full turn: numerically degenerate. Drop a vertex that adds no area (the
      // edge that replaces it keeps the boundary flag only if both were boundary), else clip
      // the first convex vertex regardless.
      int victim = -1;
      int k = cur;
      for (int i = 0; i < count; ++i, k = nodes[k].next)
        if (!(cross(nodes[nodes[k].prev].p, nodes[k].p, nodes[nodes[k].next].p) != 0)) {
          victim = k;
          break;
        }
      if (victim >= 0) {
        const int vp = nodes[victim].prev;
        nodes[vp].p.boundaryToNext = nodes[vp].p.boundaryToNext && nodes[victim].p.boundaryToNext;
        unlink(victim);
        cur = nodes[victim].next;
      } else {
        for (int i = 0; i < count; ++i, k = nodes[k].next)
          if (cross(nodes[nodes[k].prev].p, nodes[k].p, nodes[nodes[k].next].p) > 0) {
            victim = k;
            break;
          }
        if (victim < 0) return;  // nothing turns left: no area remains
        const int vp = nodes[victim].prev;
        emit(vp, victim, nodes[victim].next, false, out);
        unlink(victim);
        nodes[vp].p.boundaryToNext = false;
        cur = nodes[victim].next;
      }
      --count;
      sinceLastEar = 0;
    }
    if (count == 3) emit(nodes[cur].prev, cur, nodes[cur].next, nodes[nodes[cur].next].p.boundaryToNext, out);
  }
};

double maxS(const std::vector<OutlinePoint>& loop) {
  double m = -INFINITY;
  for (const OutlinePoint& p : loop) m = std::max(m, p.s);
  return m;
}

}  // namespace

void triangulateFace(const std::vector<OutlinePoint>& outer, const std::vector<std::vector<OutlinePoint>>& holes,
                     std::vector<TessTriangle>& out) {
  if (outer.size() < 3) return;
  EarClipper ec;
  size_t total = outer.size();
  for (const std::vector<OutlinePoint>& h : holes) total += h.size() + 2;
  ec.nodes.reserve(total);
  const int start = ec.addLoop(outer);
  std::vector<const std::vector<OutlinePoint>*> order;
  for (const std::vector<OutlinePoint>& h : holes)
    if (h.size() >= 2) order.push_back(&h);
  std::sort(order.begin(), order.end(), [](auto* x, auto* y) { return maxS(*x) > maxS(*y); });
  int count = int(outer.size());
  for (const std::vector<OutlinePoint>* h : order) {
    const int first = ec.addLoop(*h);
    ec.bridge(start, first);
    count += int(h->size()) + 2;
  }
  ec.clip(start, count, out);
}

}  // namespace gl_compat::glu
