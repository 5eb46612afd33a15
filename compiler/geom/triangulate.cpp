// geom/triangulate.cpp — hole bridging + ear clipping over a doubly linked vertex ring.
//
// Notation: a ring is a circular list of nodes, each naming a vertex index; the region lies on
// the left of every ring edge (outer CCW, holes CW). Bridging a hole splices it into the ring
// through two coincident copies of the bridge end points, giving one weakly simple ring.
#include "geom/triangulate.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "geom/predicates.h"

namespace bspcsg::geom {
namespace {

struct Ring {
  const std::vector<Vec2>* pts;
  std::vector<uint32_t> vert;  // node → vertex index
  std::vector<int> prev, next;

  const Vec2& P(int n) const { return (*pts)[vert[n]]; }
  int Add(uint32_t v) {
    vert.push_back(v);
    prev.push_back(-1);
    next.push_back(-1);
    return static_cast<int>(vert.size()) - 1;
  }
  // Builds a closed loop of new nodes over `ids` and returns its first node.
  int Loop(const std::vector<uint32_t>& ids) {
    int first = -1, last = -1;
    for (uint32_t v : ids) {
      int n = Add(v);
      if (first < 0)
        first = n;
      else
        next[last] = n, prev[n] = last;
      last = n;
    }
    next[last] = first;
    prev[first] = last;
    return first;
  }
};

bool Same(const Vec2& a, const Vec2& b) { return a[0] == b[0] && a[1] == b[1]; }

// Point strictly inside (+1), on the boundary (0) or outside (−1) of a closed outline.
int PointInOutline(const Vec2& p, const std::vector<Vec2>& poly) {
  bool inside = false;
  size_t n = poly.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = poly[j];
    const Vec2& b = poly[i];
    if ((a[1] > p[1]) != (b[1] > p[1])) {
      int o = pred::Orient2d(a, b, p);
      if (o == 0) return 0;
      // crossing to the right of p iff p is left of the upward edge
      if ((o > 0) == (b[1] > a[1])) inside = !inside;
    } else if (a[1] == p[1] && b[1] == p[1] && std::min(a[0], b[0]) <= p[0] &&
               p[0] <= std::max(a[0], b[0])) {
      return 0;
    } else if (Same(a, p)) {
      return 0;
    }
  }
  return inside ? 1 : -1;
}

// Do the closed segments ab and cd intersect (touching counts)?
bool SegmentsMeet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  int o1 = pred::Orient2d(a, b, c), o2 = pred::Orient2d(a, b, d);
  int o3 = pred::Orient2d(c, d, a), o4 = pred::Orient2d(c, d, b);
  if (o1 != o2 && o3 != o4 && o1 * o2 <= 0 && o3 * o4 <= 0) {
    if (o1 != 0 || o2 != 0) return true;
  }
  auto onSeg = [](const Vec2& p, const Vec2& q, const Vec2& r) {  // r on segment pq, collinear
    return std::min(p[0], q[0]) <= r[0] && r[0] <= std::max(p[0], q[0]) &&
           std::min(p[1], q[1]) <= r[1] && r[1] <= std::max(p[1], q[1]);
  };
  if (o1 == 0 && onSeg(a, b, c)) return true;
  if (o2 == 0 && onSeg(a, b, d)) return true;
  if (o3 == 0 && onSeg(c, d, a)) return true;
  if (o4 == 0 && onSeg(c, d, b)) return true;
  return false;
}

// Does the direction b→q leave node b into the region (inside b's interior wedge)?
bool InWedge(const Ring& r, int b, const Vec2& q) {
  const Vec2& pa = r.P(r.prev[b]);
  const Vec2& pb = r.P(b);
  const Vec2& pc = r.P(r.next[b]);
  int convex = pred::Orient2d(pa, pb, pc);
  int l1 = pred::Orient2d(pa, pb, q), l2 = pred::Orient2d(pb, pc, q);
  if (convex > 0) return l1 > 0 && l2 > 0;
  return l1 > 0 || l2 > 0;
}

// Splices the hole ring starting at node `h` into the ring containing node `o` via the bridge
// o → h: ... o, h, ..., h', o', ...
void Splice(Ring& r, int o, int h) {
  int o2 = r.Add(r.vert[o]);
  int h2 = r.Add(r.vert[h]);
  int on = r.next[o], hp = r.prev[h];
  r.next[o] = h;
  r.prev[h] = o;
  r.next[hp] = h2;
  r.prev[h2] = hp;
  r.next[h2] = o2;
  r.prev[o2] = h2;
  r.next[o2] = on;
  r.prev[on] = o2;
}

// Bridges the hole starting at `holeNode` (its leftmost vertex m) into the ring containing
// `outerStart`: the nearest ring vertex v with v.x ≤ m.x whose segment to m crosses no edge.
// Holes are bridged in order of their leftmost vertex, so every hole not yet bridged lies at
// x ≥ m.x and cannot be crossed (those touching x = m.x are passed in `pending` and checked).
void Bridge(Ring& r, int outerStart, int holeNode, const std::vector<int>& pending) {
  const Vec2 m = r.P(holeNode);
  std::vector<std::pair<int, int>> edges;  // every edge that could block the bridge
  std::vector<std::pair<double, int>> cand;
  int n = outerStart;
  do {
    edges.push_back({n, r.next[n]});
    const Vec2& p = r.P(n);
    if (p[0] <= m[0]) {
      double dx = p[0] - m[0], dy = p[1] - m[1];
      cand.push_back({dx * dx + dy * dy, n});
    }
    n = r.next[n];
  } while (n != outerStart);
  for (int start : pending) {
    n = start;
    do {
      edges.push_back({n, r.next[n]});
      n = r.next[n];
    } while (n != start);
  }
  std::stable_sort(cand.begin(), cand.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [dist, c] : cand) {
    const Vec2& v = r.P(c);
    if (Same(v, m)) {  // the hole touches the ring here: bridge at zero length
      if (InWedge(r, c, r.P(r.next[holeNode]))) {
        Splice(r, c, holeNode);
        return;
      }
      continue;
    }
    if (!InWedge(r, c, m) || !InWedge(r, holeNode, v)) continue;
    double loX = std::min(v[0], m[0]), hiX = std::max(v[0], m[0]);
    double loY = std::min(v[1], m[1]), hiY = std::max(v[1], m[1]);
    bool blocked = false;
    auto blocks = [&](int a, int b) {
      const Vec2& pa = r.P(a);
      const Vec2& pb = r.P(b);
      if (std::max(pa[0], pb[0]) < loX || std::min(pa[0], pb[0]) > hiX ||
          std::max(pa[1], pb[1]) < loY || std::min(pa[1], pb[1]) > hiY)
        return false;
      bool touchesV = Same(pa, v) || Same(pb, v), touchesM = Same(pa, m) || Same(pb, m);
      if (touchesV && touchesM) return false;  // an edge from v to m: the bridge runs along it
      if (touchesV || touchesM) {
        // Edges at an end point block only if they run along the bridge.
        const Vec2& other = touchesV ? (Same(pa, v) ? pb : pa) : (Same(pa, m) ? pb : pa);
        return pred::Orient2d(v, m, other) == 0 &&
               (other[0] - v[0]) * (m[0] - v[0]) + (other[1] - v[1]) * (m[1] - v[1]) > 0 &&
               (other[0] - m[0]) * (v[0] - m[0]) + (other[1] - m[1]) * (v[1] - m[1]) > 0;
      }
      return SegmentsMeet(v, m, pa, pb);
    };
    for (auto [a, b] : edges)
      if (blocks(a, b)) {
        blocked = true;
        break;
      }
    for (int k = holeNode; !blocked;) {  // the hole's own edges
      if (blocks(k, r.next[k])) blocked = true;
      k = r.next[k];
      if (k == holeNode) break;
    }
    if (!blocked) {
      Splice(r, c, holeNode);
      return;
    }
  }
  // No visible vertex (invalid input, e.g. a hole outside its outer): nearest one anyway.
  int nearest = outerStart;
  double best = INFINITY;
  n = outerStart;
  do {
    double dx = r.P(n)[0] - m[0], dy = r.P(n)[1] - m[1];
    if (dx * dx + dy * dy < best) best = dx * dx + dy * dy, nearest = n;
    n = r.next[n];
  } while (n != outerStart);
  Splice(r, nearest, holeNode);
}

bool InTriangle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p) {
  return pred::Orient2d(a, b, p) >= 0 && pred::Orient2d(b, c, p) >= 0 &&
         pred::Orient2d(c, a, p) >= 0;
}

void ClipEars(Ring& r, int start, std::vector<Tri>* out) {
  int count = 0;
  std::vector<int> reflex;  // candidates that may lie inside an ear (reflex or flat nodes)
  std::vector<char> removed(r.vert.size(), 0);
  auto turn = [&](int b) { return pred::Orient2d(r.P(r.prev[b]), r.P(b), r.P(r.next[b])); };
  int n = start;
  do {
    ++count;
    if (turn(n) <= 0) reflex.push_back(n);
    n = r.next[n];
  } while (n != start);
  // Sorted by x, so an ear test only visits the reflex nodes inside its x-range.
  std::sort(reflex.begin(), reflex.end(), [&](int u, int v) { return r.P(u) < r.P(v); });
  // Nodes sharing their point with another node (hole bridges' copies, a hole touching its
  // outer, pinches): the ear test skips points on the ear's corners, so these are checked
  // apart: the ring must not leave such a node into the ear's interior.
  std::vector<int> twins;
  {
    std::vector<int> all;
    n = start;
    do {
      all.push_back(n);
      n = r.next[n];
    } while (n != start);
    std::sort(all.begin(), all.end(), [&](int u, int v) { return r.P(u) < r.P(v); });
    for (size_t i = 0; i < all.size(); ++i)
      if ((i > 0 && Same(r.P(all[i]), r.P(all[i - 1]))) ||
          (i + 1 < all.size() && Same(r.P(all[i]), r.P(all[i + 1]))))
        twins.push_back(all[i]);
  }
  auto isEar = [&](int b) {
    int a = r.prev[b], c = r.next[b];
    const Vec2 &pa = r.P(a), &pb = r.P(b), &pc = r.P(c);
    if (pred::Orient2d(pa, pb, pc) <= 0) return false;
    double minX = std::min({pa[0], pb[0], pc[0]}), maxX = std::max({pa[0], pb[0], pc[0]});
    double minY = std::min({pa[1], pb[1], pc[1]}), maxY = std::max({pa[1], pb[1], pc[1]});
    auto first = std::lower_bound(reflex.begin(), reflex.end(), minX,
                                  [&](int u, double x) { return r.P(u)[0] < x; });
    for (auto it = first; it != reflex.end() && r.P(*it)[0] <= maxX; ++it) {
      int p = *it;
      if (removed[p] || p == a || p == b || p == c) continue;
      const Vec2& pp = r.P(p);
      if (pp[1] < minY || pp[1] > maxY) continue;
      if (Same(pp, pa) || Same(pp, pb) || Same(pp, pc)) continue;
      if (InTriangle(pa, pb, pc, pp)) return false;
    }
    // Strictly inside the ear's angle at corner x (between the edges to y and z, y → x → z
    // counter-clockwise)?
    auto intoAngle = [](const Vec2& y, const Vec2& x, const Vec2& z, const Vec2& q) {
      return pred::Orient2d(y, x, q) > 0 && pred::Orient2d(x, z, q) > 0;
    };
    const Vec2* corner[3][3] = {{&pc, &pa, &pb}, {&pa, &pb, &pc}, {&pb, &pc, &pa}};
    for (auto& k : corner) {
      // twins is sorted by point: visit only the nodes at this corner.
      auto lo = std::lower_bound(twins.begin(), twins.end(), *k[1],
                                 [&](int u, const Vec2& x) { return r.P(u) < x; });
      for (auto it = lo; it != twins.end() && Same(r.P(*it), *k[1]); ++it) {
        int p = *it;
        if (removed[p] || p == a || p == b || p == c) continue;
        for (int q : {r.prev[p], r.next[p]})
          if (intoAngle(*k[0], *k[1], *k[2], r.P(q))) return false;
      }
    }
    return true;
  };
  auto clip = [&](int b) {
    int a = r.prev[b], c = r.next[b];
    out->push_back({r.vert[a], r.vert[b], r.vert[c]});
    r.next[a] = c;
    r.prev[c] = a;
    removed[b] = 1;
    --count;
    return a;
  };
  int cur = start, stall = 0;
  while (count > 3) {
    if (isEar(cur)) {
      cur = clip(cur);  // the neighbours may have become ears
      stall = 0;
      continue;
    }
    cur = r.next[cur];
    if (++stall > count) {
      // No ear (degenerate input): clip the first non-reflex vertex to make progress.
      int b = cur;
      for (int k = 0; k < count; ++k, b = r.next[b])
        if (turn(b) >= 0) break;
      cur = clip(b);
      stall = 0;
    }
  }
  if (count == 3) out->push_back({r.vert[r.prev[cur]], r.vert[cur], r.vert[r.next[cur]]});
}


// Splits a ring that touches itself (two of its vertices coincide: a pinch, as Clipper emits
// for a pentagram's points or shapes meeting at a corner) into simple loops at the pinch
// points. Ear clipping assumes a simple ring: at a pinch the second copy of the vertex does
// not block an ear (coincident points are skipped for the hole bridges' copies), so the
// ring's leftover needles were clipped into a folded pair of triangles over the gap between
// the points (linear_extrude of a pentagram gained slivers of its bounding box).
double LoopArea(const std::vector<Vec2>& pts, const std::vector<uint32_t>& ring) {
  double a = 0;
  for (size_t i = 0, n = ring.size(); i < n; ++i) {
    const Vec2& p = pts[ring[i]];
    const Vec2& q = pts[ring[(i + 1) % n]];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return a / 2;
}

// Splits a ring that touches itself (two of its vertices coincide: a pinch, as Clipper emits
// for a pentagram's points or shapes meeting at a corner) into separate loops at the pinch
// points where both loops keep the ring's orientation (two outers meeting at a corner). Ear
// clipping assumes a simple ring: at such a pinch the ring's leftover needles were clipped
// into a folded pair of triangles over the gap between the points (linear_extrude of a
// pentagram gained slivers of its bounding box). A loop of the other orientation (a hole
// touching its outer at a corner) stays in the ring, which is then weakly simple, as after a
// hole bridge.
void SplitPinches(const std::vector<Vec2>& pts, std::vector<uint32_t> ring,
                  std::vector<std::vector<uint32_t>>* out) {
  // Positions in the ring sorted by point: equal points are adjacent (usually there are none).
  std::vector<size_t> order(ring.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t u, size_t v) {
    return pts[ring[u]] < pts[ring[v]] || (pts[ring[u]] == pts[ring[v]] && u < v);
  });
  double whole = 0;
  for (size_t g = 0; g < order.size();) {
    size_t e = g + 1;
    while (e < order.size() && Same(pts[ring[order[g]]], pts[ring[order[e]]])) ++e;
    for (size_t x = g; x < e; ++x)
      for (size_t y = x + 1; y < e; ++y) {
        size_t i = order[x], j = order[y];  // i < j
        if (whole == 0) whole = LoopArea(pts, ring);
        std::vector<uint32_t> inner(ring.begin() + i, ring.begin() + j);
        std::vector<uint32_t> rest(ring.begin(), ring.begin() + i);
        rest.insert(rest.end(), ring.begin() + j, ring.end());
        double ai = LoopArea(pts, inner), ar = LoopArea(pts, rest);
        if ((ai > 0) != (whole > 0) || (ar > 0) != (whole > 0) || ai == 0 || ar == 0) continue;
        SplitPinches(pts, std::move(inner), out);
        SplitPinches(pts, std::move(rest), out);
        return;
      }
    g = e;
  }
  out->push_back(std::move(ring));
}

}  // namespace

std::vector<Tri> TriangulateShape(const Polygon2d& shape) {
  std::vector<Vec2> pts;
  std::vector<std::vector<uint32_t>> ids;
  std::vector<double> area;
  std::vector<std::vector<Vec2>> loops;  // each loop's points (for the hole containment test)
  for (size_t o = 0; o < shape.outlines.size(); ++o) {
    std::vector<uint32_t> ring;
    for (const Vec2& v : shape.outlines[o].vertices) {
      ring.push_back(static_cast<uint32_t>(pts.size()));
      pts.push_back(v);
    }
    std::vector<std::vector<uint32_t>> parts;
    SplitPinches(pts, std::move(ring), &parts);
    for (auto& part : parts) {
      area.push_back(parts.size() == 1 ? SignedArea(shape.outlines[o]) : LoopArea(pts, part));
      std::vector<Vec2> lp;
      for (uint32_t v : part) lp.push_back(pts[v]);
      loops.push_back(std::move(lp));
      ids.push_back(std::move(part));
    }
  }
  std::vector<size_t> outers, holes;
  for (size_t o = 0; o < ids.size(); ++o) {
    if (ids[o].size() < 3 || area[o] == 0) continue;
    (area[o] > 0 ? outers : holes).push_back(o);
  }
  // Each hole belongs to the smallest outer that no hole vertex lies strictly outside of.
  std::vector<std::vector<size_t>> holesOf(ids.size());
  // Bounding boxes: an outer whose box does not hold the hole's box cannot hold the hole (text
  // has thousands of outlines; the point tests alone were quadratic in them).
  std::vector<std::array<double, 4>> box(loops.size());
  for (size_t o = 0; o < loops.size(); ++o) {
    box[o] = {INFINITY, INFINITY, -INFINITY, -INFINITY};
    for (const Vec2& v : loops[o]) {
      box[o][0] = std::min(box[o][0], v[0]);
      box[o][1] = std::min(box[o][1], v[1]);
      box[o][2] = std::max(box[o][2], v[0]);
      box[o][3] = std::max(box[o][3], v[1]);
    }
  }
  for (size_t h : holes) {
    size_t best = SIZE_MAX;
    for (size_t o : outers) {
      if (area[o] < -area[h]) continue;
      if (box[h][0] < box[o][0] || box[h][1] < box[o][1] || box[h][2] > box[o][2] ||
          box[h][3] > box[o][3])
        continue;
      const auto& poly = loops[o];
      bool inside = true;
      for (const Vec2& v : loops[h])
        if (PointInOutline(v, poly) < 0) {
          inside = false;
          break;
        }
      if (inside && (best == SIZE_MAX || area[o] < area[best])) best = o;
    }
    if (best != SIZE_MAX) holesOf[best].push_back(h);
  }
  std::vector<Tri> out;
  for (size_t o : outers) {
    Ring r;
    r.pts = &pts;
    int start = r.Loop(ids[o]);
    // Bridge holes in order of their leftmost vertex (leftmost first keeps bridges short).
    std::vector<std::pair<int, Vec2>> hs;
    for (size_t h : holesOf[o]) {
      int first = r.Loop(ids[h]);
      int best = first;
      for (int n = r.next[first]; n != first; n = r.next[n])
        if (r.P(n) < r.P(best)) best = n;
      hs.push_back({best, r.P(best)});
    }
    std::stable_sort(hs.begin(), hs.end(),
                     [](const auto& a, const auto& b) { return a.second < b.second; });
    for (size_t k = 0; k < hs.size(); ++k) {
      std::vector<int> pending;  // later holes whose leftmost vertex ties with this one's x
      for (size_t l = k + 1; l < hs.size() && hs[l].second[0] == hs[k].second[0]; ++l)
        pending.push_back(hs[l].first);
      Bridge(r, start, hs[k].first, pending);
    }
    ClipEars(r, start, &out);
  }
  return out;
}

}  // namespace bspcsg::geom
