// geom/ops2d.cpp — 2D booleans, offset, hull and projection (OpenSCAD 2021.01 GeometryEvaluator
// + ClipperUtils semantics, on the same Clipper 1 library).
#include "geom/ops2d.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "geom/clipper_bridge.h"
#include "geom/predicates.h"

namespace bspcsg::geom {
namespace {
constexpr double kMiterLimit = 1000000.0;  // OpenSCAD's offset(delta=) miter limit
const char* kRangeError = "2D coordinates out of range (limit kMaxClipperCoord)";
}  // namespace

static Result<Polygon2d> Boolean2dImpl(Op2d op, const std::vector<Polygon2d>& shapes) {
  if (shapes.empty()) return Success(Polygon2d{});
  if (shapes.size() == 1) return Success(shapes[0]);  // OpenSCAD passes a lone child through
  std::vector<ClipperLib::Paths> all(shapes.size());
  for (size_t i = 0; i < shapes.size(); ++i)
    if (!clip::SanitizedPaths(shapes[i], &all[i])) return Result<Polygon2d>::Fail(kRangeError);
  ClipperLib::Clipper clipper;
  ClipperLib::PolyTree result;
  if (op == Op2d::kIntersection) {
    ClipperLib::Paths source = all[0];
    for (size_t i = 1; i < all.size(); ++i) {
      clipper.AddPaths(source, ClipperLib::ptSubject, true);
      clipper.AddPaths(all[i], ClipperLib::ptClip, true);
      clipper.Execute(ClipperLib::ctIntersection, result, ClipperLib::pftNonZero,
                      ClipperLib::pftNonZero);
      if (i + 1 != all.size()) {
        ClipperLib::PolyTreeToPaths(result, source);
        clipper.Clear();
      }
    }
    return Success(clip::FromTree(result));
  }
  if (op == Op2d::kUnion) return Success(clip::UnionPaths(all));
  for (size_t i = 0; i < all.size(); ++i)
    clipper.AddPaths(all[i], i == 0 ? ClipperLib::ptSubject : ClipperLib::ptClip, true);
  clipper.Execute(ClipperLib::ctDifference, result, ClipperLib::pftNonZero,
                  ClipperLib::pftNonZero);
  return Success(clip::FromTree(result));
}

static Result<Polygon2d> OffsetImpl(const Polygon2d& shape, const OffsetParams& p) {
  if (!std::isfinite(p.amount)) return Result<Polygon2d>::Fail("amount must be finite");
  if (shape.Empty()) return Success(Polygon2d{});
  ClipperLib::JoinType join = p.round     ? ClipperLib::jtRound
                              : p.chamfer ? ClipperLib::jtSquare
                                          : ClipperLib::jtMiter;
  double arcTolerance = 0;
  if (p.round) {
    Result<int> n = Fragments(std::fabs(p.amount), p.fp);
    if (!n.Ok()) return Result<Polygon2d>::Fail(n.error);
    arcTolerance = std::fabs(p.amount) * (1 - CosDeg(180.0 / n.value));
  }
  ClipperLib::Paths paths;
  if (!clip::ToPaths(shape, &paths)) return Result<Polygon2d>::Fail(kRangeError);
  if (p.round) {
    // Clipper's round joins (ClipperOffset::DoOffset/OffsetPoint/DoRound): steps = π /
    // acos(1 − tol/|δ|) per turn (at most |δ|·π); a vertex turning away from δ gets 3 points,
    // one turning by less than 1/|δ| toward it 1, else max(1, round(steps/2π · |angle|)) + 1.
    double delta = std::fabs(p.amount) * kClipperScale;
    double tol = std::min(arcTolerance * kClipperScale, delta * 0.25);
    if (!(tol > 0)) tol = 0.25;
    double steps = std::min(M_PI / std::acos(1 - tol / delta), delta * M_PI);
    double perRad = steps / (2 * M_PI), points = 0, sign = p.amount < 0 ? -1 : 1;
    for (const ClipperLib::Path& path : paths)
      for (size_t i = 0, n = path.size(); i < n; ++i) {
        const ClipperLib::IntPoint &a = path[(i + n - 1) % n], &b = path[i], &c = path[(i + 1) % n];
        double ux = double(b.X - a.X), uy = double(b.Y - a.Y);
        double vx = double(c.X - b.X), vy = double(c.Y - b.Y);
        double lu = std::hypot(ux, uy), lv = std::hypot(vx, vy);
        if (!(lu > 0 && lv > 0)) continue;
        // Outer outlines are CCW, holes CW: a left turn is convex for δ > 0 in both.
        double sinA = (ux * vy - uy * vx) / (lu * lv), cosA = (ux * vx + uy * vy) / (lu * lv);
        if (std::fabs(sinA * delta) < 1 && cosA > 0) {
          points += 1;
        } else if (sinA * sign < 0) {
          points += 3;
        } else {
          points += std::max(1.0, std::round(perRad * std::fabs(std::atan2(sinA, cosA)))) + 1;
        }
      }
    if (!(points <= kMaxOffsetVertices)) {
      char buf[200];
      snprintf(buf, sizeof buf,
               "too many vertices in the rounded result (about %.4g; limit kMaxOffsetVertices = "
               "%.4g): use a smaller $fn or fewer corners",
               points, kMaxOffsetVertices);
      return Result<Polygon2d>::Fail(buf);
    }
  }
  ClipperLib::ClipperOffset co(join == ClipperLib::jtMiter ? kMiterLimit : 2.0,
                               p.round ? arcTolerance * kClipperScale : 0.25);
  co.AddPaths(paths, join, ClipperLib::etClosedPolygon);
  ClipperLib::PolyTree tree;
  co.Execute(tree, p.amount * kClipperScale);
  return Success(clip::FromTree(tree));
}

Result<Polygon2d> Hull2d(const std::vector<Polygon2d>& shapes) {
  std::vector<Vec2> pts;
  for (const Polygon2d& s : shapes)
    for (const Outline2d& o : s.outlines)
      for (const Vec2& v : o.vertices) {
        if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
          return Result<Polygon2d>::Fail("non-finite 2D point");
        pts.push_back(v);
      }
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  Polygon2d out;
  if (pts.size() < 3) return Success(out);
  // Andrew's monotone chain, exact turns; collinear points dropped. Starts at the
  // lexicographically smallest point, counter-clockwise (CGAL's convex_hull_2 order).
  std::vector<Vec2> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && pred::Orient2d(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && pred::Orient2d(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  if (h.size() < 3) return Success(out);
  out.outlines.push_back({h, true});
  return Success(out);
}

namespace {
using ClipperLib::IntPoint;
using ClipperLib::Path;
using ClipperLib::Paths;

// Twice the signed area of triangle (o, a, b), exact: coordinates are below kMaxClipperCoord.
__int128 Cross(const IntPoint& o, const IntPoint& a, const IntPoint& b) {
  return __int128(a.X - o.X) * (b.Y - o.Y) - __int128(a.Y - o.Y) * (b.X - o.X);
}

// Convex hull (CCW, collinear points dropped) of integer points, Andrew's monotone chain.
Path Hull(Path pts) {
  std::sort(pts.begin(), pts.end(), [](const IntPoint& a, const IntPoint& b) {
    return a.X != b.X ? a.X < b.X : a.Y < b.Y;
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return {};
  Path h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && Cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h.size() >= 3 ? h : Path{};
}

// Twice the signed area of a closed path.
__int128 TwiceArea(const Path& p) {
  __int128 a = 0;
  for (size_t i = 0, n = p.size(); i < n; ++i)
    a += __int128(p[i].X) * p[(i + 1) % n].Y - __int128(p[(i + 1) % n].X) * p[i].Y;
  return a;
}

// The hull of a shape that is one convex outline up to the truncation of its vertices to
// Clipper's grid (a circle's 2^-16 steps leave slightly concave triples): one path, and its
// area short of its hull's by at most one grid unit along the hull's perimeter. Empty otherwise.
Path SingleConvex(const Paths& paths) {
  const Path* only = nullptr;
  for (const Path& p : paths) {
    if (p.empty()) continue;
    if (only) return {};
    only = &p;
  }
  if (!only) return {};
  __int128 area = TwiceArea(*only);
  if (area <= 0) return {};
  Path h = Hull(*only);
  if (h.empty()) return {};
  double perimeter = 0;
  for (size_t i = 0, n = h.size(); i < n; ++i)
    perimeter += std::hypot(double(h[(i + 1) % n].X - h[i].X), double(h[(i + 1) % n].Y - h[i].Y));
  double deficit = double(TwiceArea(h) - area) / 2;
  return deficit <= perimeter ? h : Path{};
}

// a ⊕ b of two convex CCW paths: the hull of all vertex sums, from the edges merged by angle
// (O(|a| + |b|)), then cleaned by Hull.
Path ConvexSum(const Path& a, const Path& b) {
  auto lowest = [](const Path& p) {
    size_t best = 0;
    for (size_t i = 1; i < p.size(); ++i)
      if (p[i].Y < p[best].Y || (p[i].Y == p[best].Y && p[i].X < p[best].X)) best = i;
    return best;
  };
  size_t i0 = lowest(a), j0 = lowest(b), n = a.size(), m = b.size();
  Path out;
  out.reserve(n + m);
  size_t i = 0, j = 0;
  while (i < n || j < m) {
    const IntPoint &pa = a[(i0 + i) % n], &pb = b[(j0 + j) % m];
    out.push_back(IntPoint(pa.X + pb.X, pa.Y + pb.Y));
    const IntPoint &na = a[(i0 + i + 1) % n], &nb = b[(j0 + j + 1) % m];
    __int128 c = j >= m   ? 1
                 : i >= n ? -1
                          : __int128(na.X - pa.X) * (nb.Y - pb.Y) -
                                __int128(na.Y - pa.Y) * (nb.X - pb.X);
    if (c >= 0) ++i;
    if (c <= 0) ++j;
  }
  return Hull(std::move(out));
}

// The terms whose non-zero union is path ⊕ convex (one convex CCW path): for every edge pq of
// `path`, the hull of convex + p and convex + q. Their union is ∂path ⊕ convex.
void EdgeSweeps(const Path& convex, const Path& path, Paths* out) {
  size_t n = path.size();
  Path pts;
  for (size_t i = 0; i < n; ++i) {
    const IntPoint &p = path[i], &q = path[(i + 1) % n];
    pts.clear();
    for (const IntPoint& c : convex) {
      pts.push_back(IntPoint(c.X + p.X, c.Y + p.Y));
      if (!(p == q)) pts.push_back(IntPoint(c.X + q.X, c.Y + q.Y));
    }
    Path h = Hull(pts);
    if (!h.empty()) out->push_back(std::move(h));
  }
}

// The raw convolution quads of closed paths `pattern` and `path` (Clipper's internal Minkowski,
// which OpenSCAD calls without Clipper's own union): quad (i, j) joins pattern points j, j+1
// placed at path points i, i+1, turned counter-clockwise.
void ConvolutionQuads(const Path& pattern, const Path& path, Paths* out) {
  size_t m = pattern.size(), n = path.size();
  if (m == 0 || n == 0) return;
  auto at = [&](size_t i, size_t j) {
    return IntPoint(path[i % n].X + pattern[j % m].X, path[i % n].Y + pattern[j % m].Y);
  };
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < m; ++j) {
      Path quad = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      if (!ClipperLib::Orientation(quad)) std::reverse(quad.begin(), quad.end());
      out->push_back(std::move(quad));
    }
}

// Adds `a` translated by the first point of every positive path of `b`.
void FillInsides(const Paths& a, const Paths& b, Paths* out) {
  for (const auto& bp : b) {
    if (bp.empty() || !ClipperLib::Orientation(bp)) continue;
    for (const auto& ap : a) {
      Path moved = ap;
      for (auto& pt : moved) pt.X += bp[0].X, pt.Y += bp[0].Y;
      out->push_back(std::move(moved));
    }
  }
}

size_t VertexCount(const Paths& paths) {
  size_t n = 0;
  for (const Path& p : paths) n += p.size();
  return n;
}
}  // namespace

// Up to this many quads, OpenSCAD's convolution is used whatever the operands (2500 quads of a
// 50-spike star and its copy: 0.16 s): its outlines start at the same vertices as OpenSCAD's.
constexpr double kMinkowski2dQuadsAsOpenScad = 2500;

// One step of minkowski(): the terms whose non-zero union is lhs ⊕ rhs, or false when they
// would exceed kMaxMinkowski2dTerms vertices (sweeps) or kMaxMinkowski2dQuads quads (*count:
// the number that did).
enum class MinkowskiKind { kQuads, kSweeps, kConvex };
static bool MinkowskiTerms(const Paths& lhs, const Paths& rhs, Paths* terms, double* count,
                           MinkowskiKind* kind) {
  double nl = double(VertexCount(lhs)), nr = double(VertexCount(rhs));
  Path hl, hr;
  if (nl * nr > kMinkowski2dQuadsAsOpenScad) hl = SingleConvex(lhs), hr = SingleConvex(rhs);
  const Path* cl = hl.empty() ? nullptr : &hl;
  const Path* cr = hr.empty() ? nullptr : &hr;
  *kind = cl && cr ? MinkowskiKind::kConvex
          : cl || cr ? MinkowskiKind::kSweeps
                     : MinkowskiKind::kQuads;
  if (cl && cr) {  // convex ⊕ convex: one convex outline, linear time
    *count = nl + nr;
    terms->push_back(ConvexSum(*cl, *cr));
    return true;
  }
  // One convex operand (a circle, a square): one convex sweep per edge of the other, ~|edges|
  // × (|convex| + 2) vertices; else OpenSCAD's convolution quads, 4 vertices per pair of edges.
  // Clipper's union of overlapping terms grows faster than linearly (8000 quads: 3.4 s).
  if (cl || cr) {
    *count = (cl ? nr * (nl + 2) : nl * (nr + 2)) + nl + nr;  // with the fills
    if (*count > kMaxMinkowski2dTerms) return false;
  } else {
    *count = nl * nr;
    if (*count > kMaxMinkowski2dQuads) return false;
  }
  if (cl || cr) {
    const Path& convex = cl ? *cl : *cr;
    for (const Path& p : cl ? rhs : lhs) EdgeSweeps(convex, p, terms);
  } else {
    for (const auto& rp : rhs)
      for (const auto& lp : lhs) ConvolutionQuads(lp, rp, terms);
  }
  FillInsides(lhs, rhs, terms);
  FillInsides(rhs, lhs, terms);
  return true;
}

static Result<Polygon2d> Minkowski2dImpl(const std::vector<Polygon2d>& shapes) {
  if (shapes.empty()) return Success(Polygon2d{});
  if (shapes.size() == 1) return Success(shapes[0]);
  Paths lhs;
  if (!clip::ToPaths(shapes[0], &lhs)) return Result<Polygon2d>::Fail(kRangeError);
  ClipperLib::Clipper c;
  for (size_t i = 1; i < shapes.size(); ++i) {
    Paths rhs, terms;
    if (!clip::ToPaths(shapes[i], &rhs)) return Result<Polygon2d>::Fail(kRangeError);
    double count = 0;
    MinkowskiKind kind;
    if (!MinkowskiTerms(lhs, rhs, &terms, &count, &kind)) {
      bool quads = kind == MinkowskiKind::kQuads;
      char buf[240];
      snprintf(buf, sizeof buf,
               quads ? "too many edge pairs of two non-convex shapes (%.4g; limit "
                       "kMaxMinkowski2dQuads = %.4g): use fewer vertices in the operands"
                     : "too many vertices in the edge sweeps (%.4g; limit kMaxMinkowski2dTerms "
                       "= %.4g): use fewer vertices ($fn) in the operands",
               count, quads ? kMaxMinkowski2dQuads : kMaxMinkowski2dTerms);
      return Result<Polygon2d>::Fail(buf);
    }
    c.Clear();
    c.AddPaths(terms, ClipperLib::ptSubject, true);
    if (i + 1 != shapes.size())
      c.Execute(ClipperLib::ctUnion, lhs, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  }
  ClipperLib::PolyTree tree;
  c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return Success(clip::FromTree(tree));
}

namespace {
using Seg = std::pair<Vec2, Vec2>;

// Directed section segments of a closed triangle mesh with the plane z = 0, vertices at z = 0
// classified as above (`zeroAbove`) or below: the section just below (resp. above) the plane.
// With outward normals the segments run counter-clockwise around the solid's section.
std::vector<Seg> SectionSegments(const TriMesh& tm, bool zeroAbove) {
  auto above = [&](const Vec3& p) { return zeroAbove ? p[2] >= 0 : p[2] > 0; };
  std::vector<Seg> out;
  for (const auto& t : tm.triangles) {
    const Vec3* v[3] = {&tm.vertices[t[0]], &tm.vertices[t[1]], &tm.vertices[t[2]]};
    bool up[3] = {above(*v[0]), above(*v[1]), above(*v[2])};
    if (up[0] == up[1] && up[1] == up[2]) continue;
    Vec2 start{}, end{};
    for (int i = 0; i < 3; ++i) {
      const Vec3& a = *v[i];
      const Vec3& b = *v[(i + 1) % 3];
      if (up[i] == up[(i + 1) % 3]) continue;
      // The same edge in the neighbouring triangle must give the same bits: canonical order.
      const Vec3& p = a < b ? a : b;
      const Vec3& q = a < b ? b : a;
      double s = p[2] / (p[2] - q[2]);
      Vec2 x{p[0] + (q[0] - p[0]) * s, p[1] + (q[1] - p[1]) * s};
      if (up[i])
        start = x;
      else
        end = x;
    }
    if (start != end) out.push_back({start, end});
  }
  return out;
}

// Chains directed segments (bit-identical shared end points) into closed loops.
std::vector<std::vector<Vec2>> ChainSegments(const std::vector<Seg>& segs) {
  std::multimap<Vec2, size_t> byStart;
  for (size_t i = 0; i < segs.size(); ++i) byStart.insert({segs[i].first, i});
  std::vector<bool> used(segs.size(), false);
  std::vector<std::vector<Vec2>> loops;
  for (size_t i = 0; i < segs.size(); ++i) {
    if (used[i]) continue;
    std::vector<Vec2> loop;
    size_t cur = i;
    while (!used[cur]) {
      used[cur] = true;
      loop.push_back(segs[cur].first);
      auto range = byStart.equal_range(segs[cur].second);
      size_t next = cur;
      for (auto it = range.first; it != range.second; ++it)
        if (!used[it->second]) {
          next = it->second;
          break;
        }
      if (next == cur) break;
      cur = next;
    }
    if (loop.size() >= 3) loops.push_back(std::move(loop));
  }
  return loops;
}
// Drops loop vertices that lie on the line through their neighbours up to kCollinearTolerance
// × the coordinate magnitude: a triangulated planar face (a quad's diagonal) would otherwise
// leave a rounding-level extra vertex where OpenSCAD's Nef section has none.
void RemoveCollinear(std::vector<Vec2>* loop) {
  constexpr double kCollinearTolerance = 1e-11;
  bool changed = true;
  while (changed && loop->size() >= 3) {
    changed = false;
    for (size_t i = 0; i < loop->size() && loop->size() >= 3; ++i) {
      size_t n = loop->size();
      const Vec2& a = (*loop)[(i + n - 1) % n];
      const Vec2& b = (*loop)[i];
      const Vec2& c = (*loop)[(i + 1) % n];
      double dx = c[0] - a[0], dy = c[1] - a[1], len = std::hypot(dx, dy);
      double cross = dx * (b[1] - a[1]) - dy * (b[0] - a[0]);
      double mag =
          1 + std::max({std::fabs(a[0]), std::fabs(a[1]), std::fabs(c[0]), std::fabs(c[1])});
      if (std::fabs(cross) <= kCollinearTolerance * mag * len) {
        loop->erase(loop->begin() + i);
        changed = true;
      }
    }
  }
}
}  // namespace

namespace {
struct PointHash {
  size_t operator()(const ClipperLib::IntPoint& p) const {
    uint64_t h = uint64_t(p.X) * 0x9e3779b97f4a7c15ull ^ (uint64_t(p.Y) + 0x632be59bd9b4e019ull);
    return size_t(h ^ (h >> 29));
  }
};
struct EdgeHash {
  size_t operator()(const std::pair<ClipperLib::IntPoint, ClipperLib::IntPoint>& e) const {
    return PointHash()(e.first) * 31 + PointHash()(e.second);
  }
};

// The edges of every face projected (Clipper's grid) and turned up, opposite pairs cancelled,
// chained into closed loops: their winding number is the sum of the faces' everywhere.
ClipperLib::Paths ShadowLoops(const PolyMesh& mesh) {
  using ClipperLib::IntPoint;
  using Edge = std::pair<IntPoint, IntPoint>;
  std::unordered_map<Edge, uint32_t, EdgeHash> count;  // directed edge → multiplicity
  ClipperLib::Path p;
  for (const auto& f : mesh.faces) {
    Outline2d o;
    for (uint32_t i : f) o.vertices.push_back({mesh.vertices[i][0], mesh.vertices[i][1]});
    clip::ToPath(o, false, &p);
    for (size_t i = 0, n = p.size(); i < n; ++i) {
      const IntPoint &a = p[i], &b = p[(i + 1) % n];
      if (a == b) continue;
      auto back = count.find({b, a});
      if (back != count.end()) {
        if (--back->second == 0) count.erase(back);
      } else {
        ++count[{a, b}];
      }
    }
  }
  // Every point has as many edges in as out (a sum of cycles): a walk always closes its loop.
  // Deterministic: edges sorted, each loop started from the smallest unused edge.
  std::vector<Edge> edges;
  for (const auto& [e, k] : count) edges.insert(edges.end(), k, e);
  auto less = [](const IntPoint& a, const IntPoint& b) {
    return a.X != b.X ? a.X < b.X : a.Y < b.Y;
  };
  std::sort(edges.begin(), edges.end(), [&](const Edge& a, const Edge& b) {
    if (!(a.first == b.first)) return less(a.first, b.first);
    return less(a.second, b.second);
  });
  std::unordered_map<IntPoint, size_t, PointHash> firstOut;  // first edge that may be unused
  for (size_t i = edges.size(); i-- > 0;) firstOut[edges[i].first] = i;
  std::vector<bool> used(edges.size(), false);
  ClipperLib::Paths loops;
  for (size_t start = 0; start < edges.size(); ++start) {
    if (used[start]) continue;
    ClipperLib::Path loop;
    size_t cur = start;
    while (true) {
      used[cur] = true;
      loop.push_back(edges[cur].first);
      const IntPoint& to = edges[cur].second;
      if (to == edges[start].first) break;
      auto it = firstOut.find(to);
      if (it == firstOut.end()) break;  // unbalanced (cannot happen): the loop closes early
      size_t k = it->second;
      while (k < edges.size() && used[k] && edges[k].first == to) ++k;
      if (k >= edges.size() || !(edges[k].first == to)) break;
      it->second = k;
      cur = k;
    }
    if (loop.size() >= 2) loops.push_back(std::move(loop));
  }
  return loops;
}
}  // namespace

static Result<Polygon2d> ProjectionImpl(const PolyMesh& mesh, bool cut) {
  for (const Vec3& v : mesh.vertices)
    for (double c : v)
      if (!std::isfinite(c) || std::fabs(c) * kClipperScale > kMaxClipperCoord)
        return Result<Polygon2d>::Fail(std::string(kRangeError));
  ClipperLib::PolyTree tree;
  if (!cut) {
    // OpenSCAD: every face as an outline turned up, unioned (non-zero), then a second,
    // StrictlySimple union of that result.
    // The union's winding number is the sum of the faces' (each +1 inside, turned up): the
    // same sum comes from their edges once each pair a→b, b→a cancels, chained into loops.
    // Interior edges of the surface cancel, so Clipper sees about the silhouettes instead of
    // every face: projection() of sphere($fn=500) (250k faces) took 26 s in one union, 0.4 s.
    ClipperLib::Paths merged;
    ClipperLib::Paths faces = ShadowLoops(mesh);
    ClipperLib::Clipper first;
    first.AddPaths(faces, ClipperLib::ptSubject, true);
    first.Execute(ClipperLib::ctUnion, merged, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    ClipperLib::Clipper sum;
    sum.AddPaths(merged, ClipperLib::ptSubject, true);
    sum.StrictlySimple(true);
    sum.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    return Success(clip::FromTree(tree));
  }
  TriMesh tm = Triangulate(mesh);
  bool touches = false;
  for (const Vec3& v : tm.vertices) touches = touches || v[2] == 0;
  if (!touches) {
    // The plane meets no vertex: the section is exact (OpenSCAD's Nef section is not
    // quantised either). Loops start at their smallest vertex; outer CCW, holes CW.
    Polygon2d out;
    for (auto& loop : ChainSegments(SectionSegments(tm, true))) {
      RemoveCollinear(&loop);
      if (loop.size() < 3) continue;
      std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
      Outline2d o{std::move(loop), true};
      o.positive = SignedArea(o) > 0;
      out.outlines.push_back(std::move(o));
    }
    return Success(out);
  }
  // Faces in the plane: union of the sections just above and just below (quantised).
  ClipperLib::Clipper c;
  for (bool zeroAbove : {true, false})
    for (const auto& loop : ChainSegments(SectionSegments(tm, zeroAbove))) {
      ClipperLib::Path p;
      clip::ToPath(Outline2d{loop, true}, true, &p);
      c.AddPath(p, zeroAbove ? ClipperLib::ptSubject : ClipperLib::ptClip, true);
    }
  c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return Success(clip::FromTree(tree));
}

// Clipper throws (e.g. "Coordinate outside allowed range"); no exception leaves this library.
template <class F>
static Result<Polygon2d> Guarded(const char* what, F f) {
  try {
    return f();
  } catch (const std::exception& e) {
    return Result<Polygon2d>::Fail(std::string(what) + ": " + e.what());
  } catch (...) {
    return Result<Polygon2d>::Fail(std::string(what) + ": 2D geometry library failure");
  }
}

Result<Polygon2d> Boolean2d(Op2d op, const std::vector<Polygon2d>& shapes) {
  return Guarded("2D boolean", [&] { return Boolean2dImpl(op, shapes); });
}
Result<Polygon2d> Offset(const Polygon2d& shape, const OffsetParams& p) {
  if (std::fabs(p.amount) * kClipperScale > kMaxClipperCoord / 4)
    return Result<Polygon2d>::Fail("amount out of range (limit kMaxClipperCoord)");
  return Guarded("offset()", [&] { return OffsetImpl(shape, p); });
}
Result<Polygon2d> Minkowski2d(const std::vector<Polygon2d>& shapes) {
  return Guarded("minkowski()", [&] { return Minkowski2dImpl(shapes); });
}
Result<Polygon2d> Projection(const PolyMesh& mesh, bool cut) {
  return Guarded("projection()", [&] { return ProjectionImpl(mesh, cut); });
}

}  // namespace bspcsg::geom
