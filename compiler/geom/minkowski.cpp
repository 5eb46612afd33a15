// geom/minkowski.cpp — Minkowski sums through exact convex hulls (see minkowski.h).
#include "geom/minkowski.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "geom/hull3d.h"
#include "geom/predicates.h"

namespace bspcsg::geom {

bool IsConvex(const PolyMesh& mesh) {
  TriMesh t = Triangulate(mesh);
  if (t.triangles.empty() || !CheckEdges(t).ClosedManifold()) return false;
  // Tessellated primitives have planar quads split in two whose four points are coplanar only
  // up to rounding, and a boolean's result was snapped to the kernel's grid (~2^-25 of the
  // model), which bends them by about a grid step; an exact test would call every such sphere
  // non-convex. A fold counts as concave when the far vertex rises above the triangle's plane
  // by more than kConvexTolerance × the mesh size (a grid-step-sized error in the hull of sums,
  // not a wrong shape): sphere($fn=40) cut by a cube's face ⊕ sphere($fn=16) is one hull in
  // milliseconds, not 1442 unioned pieces in 25 s (OpenSCAD 2021.01, decomposing, 0.3 s).
  constexpr double kConvexTolerance = 1e-7;
  Vec3 lo = t.vertices[0], hi = t.vertices[0];
  for (const Vec3& v : t.vertices)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
  double size = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  std::unordered_map<uint64_t, uint32_t> opposite;  // directed edge → opposite vertex
  for (const auto& tri : t.triangles)
    for (int e = 0; e < 3; ++e)
      opposite[uint64_t(tri[e]) << 32 | tri[(e + 1) % 3]] = tri[(e + 2) % 3];
  for (const auto& tri : t.triangles) {
    const Vec3 &a = t.vertices[tri[0]], &b = t.vertices[tri[1]], &c = t.vertices[tri[2]];
    double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
    double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
    double nlen = std::sqrt(nx * nx + ny * ny + nz * nz);
    for (int e = 0; e < 3; ++e) {
      uint32_t d = opposite[uint64_t(tri[(e + 1) % 3]) << 32 | tri[e]];
      const Vec3& p = t.vertices[d];
      if (pred::Orient3d(a, b, c, p) <= 0) continue;
      double h = (nx * (p[0] - a[0]) + ny * (p[1] - a[1]) + nz * (p[2] - a[2])) / nlen;
      if (!(nlen > 0) || h > kConvexTolerance * size) return false;
    }
  }
  return true;
}


namespace {
// The triangles of a closed mesh grouped into convex planar polygons (vertex loops): a seed
// grows across its boundary edges by coplanar neighbours while the loop stays convex. P ⊕ B of
// a convex polygon P is one hull, and P ⊕ B = ∪ (t ⊕ B) over its triangles t, so the pieces
// (and the booleans that union them) drop from one per triangle to one per patch: the flat
// faces of a drilled plate, split into dozens of triangles, become a few patches, and the two
// triangles of each quad of a sphere or cylinder one. Coplanar and convex up to kPatchTolerance
// × the mesh size: the kernel's output was snapped to its grid (~2^-25 of the model), which
// bends a tessellated quad by about a grid step; the hull of such a patch reaches at most that
// far beyond the pieces it replaces.
std::vector<std::vector<uint32_t>> ConvexPatches(const TriMesh& t) {
  constexpr double kPatchTolerance = 1e-7;
  const size_t nt = t.triangles.size();
  Vec3 lo = t.vertices.empty() ? Vec3{0, 0, 0} : t.vertices[0], hi = lo;
  for (const Vec3& v : t.vertices)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
  const double tol = kPatchTolerance * std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  auto sub = [](const Vec3& a, const Vec3& b) { return Vec3{a[0] - b[0], a[1] - b[1], a[2] - b[2]}; };
  auto cross = [](const Vec3& a, const Vec3& b) {
    return Vec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  auto dot = [](const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  std::vector<Vec3> normal(nt);
  for (size_t i = 0; i < nt; ++i) {
    const auto& tri = t.triangles[i];
    Vec3 n = cross(sub(t.vertices[tri[1]], t.vertices[tri[0]]), sub(t.vertices[tri[2]], t.vertices[tri[0]]));
    double len = std::sqrt(dot(n, n));
    normal[i] = len > 0 ? Vec3{n[0] / len, n[1] / len, n[2] / len} : Vec3{0, 0, 0};
  }
  std::unordered_map<uint64_t, uint32_t> byEdge;  // directed edge → triangle
  for (uint32_t i = 0; i < nt; ++i)
    for (int e = 0; e < 3; ++e)
      byEdge[uint64_t(t.triangles[i][e]) << 32 | t.triangles[i][(e + 1) % 3]] = i;
  std::vector<bool> used(nt, false);
  std::vector<std::vector<uint32_t>> patches;
  for (uint32_t seed = 0; seed < nt; ++seed) {
    if (used[seed]) continue;
    used[seed] = true;
    const Vec3 n = normal[seed];
    const Vec3& o = t.vertices[t.triangles[seed][0]];
    std::vector<uint32_t> loop(t.triangles[seed].begin(), t.triangles[seed].end());
    // Convex (or straight) at b, on the way a → b → c, seen along n.
    auto convexAt = [&](uint32_t a, uint32_t b, uint32_t c) {
      Vec3 u = sub(t.vertices[b], t.vertices[a]), w = sub(t.vertices[c], t.vertices[b]);
      const double turn = dot(cross(u, w), n);
      if (turn >= 0) return true;
      // Reflex by at most tol: c within tol of the line through a and b, and ahead of b. (A c
      // just behind b turns the loop back on itself: a hook of a grid step that let the loop go
      // on around a hole, and the piece's hull filled part of it.)
      return turn >= -tol * std::sqrt(dot(u, u)) && dot(u, w) > 0;
    };
    // r on the inner side of the line p → q, or within tol of it.
    auto inner = [&](uint32_t p, uint32_t q, uint32_t r) {
      const Vec3 u = sub(t.vertices[q], t.vertices[p]), w = sub(t.vertices[r], t.vertices[p]);
      return dot(cross(u, w), n) >= -tol * std::sqrt(dot(u, u));
    };
    // The loop with c between loop[i] and loop[i + 1] is convex within tol: c inside every
    // other edge's line, every vertex inside the two new edges' lines. (The three corners
    // alone do not show it where a sliver makes an edge a grid step long: its direction is
    // noise, and the loop turned back on itself around a hole.)
    auto convexWith = [&](size_t i, uint32_t c) {
      const size_t k = loop.size();
      const uint32_t a = loop[i], b = loop[(i + 1) % k];
      for (size_t j = 0; j < k; ++j) {
        const uint32_t p = loop[j], q = loop[(j + 1) % k];
        if (j != i && !inner(p, q, c)) return false;
        if (p != a && p != b && (!inner(a, c, p) || !inner(c, b, p))) return false;
      }
      return true;
    };
    bool grew = normal[seed][0] != 0 || normal[seed][1] != 0 || normal[seed][2] != 0;
    while (grew) {
      grew = false;
      for (size_t i = 0; i < loop.size() && !grew; ++i) {
        const uint32_t a = loop[i], b = loop[(i + 1) % loop.size()];
        auto it = byEdge.find(uint64_t(b) << 32 | a);
        if (it == byEdge.end() || used[it->second]) continue;
        const auto& nb = t.triangles[it->second];
        uint32_t c = nb[0] != a && nb[0] != b ? nb[0] : nb[1] != a && nb[1] != b ? nb[1] : nb[2];
        if (dot(normal[it->second], n) <= 0 || std::fabs(dot(sub(t.vertices[c], o), n)) > tol ||
            std::find(loop.begin(), loop.end(), c) != loop.end())  // closing around a vertex
          continue;
        const uint32_t before = loop[(i + loop.size() - 1) % loop.size()];
        const uint32_t after = loop[(i + 2) % loop.size()];
        if (!convexAt(before, a, c) || !convexAt(a, c, b) || !convexAt(c, b, after) ||
            !convexWith(i, c))
          continue;
        loop.insert(loop.begin() + long(i) + 1, c);
        used[it->second] = true;
        grew = true;
      }
    }
    patches.push_back(std::move(loop));
  }
  return patches;
}
}  // namespace

Result<std::vector<PolyMesh>> Minkowski(const PolyMesh& a, const PolyMesh& b) {
  using R = Result<std::vector<PolyMesh>>;
  if (a.faces.empty() || b.faces.empty()) return Success(std::vector<PolyMesh>{});
  bool ca = IsConvex(a), cb = IsConvex(b);
  if (!ca && !cb)
    return R::Fail(
        "both operands are non-convex (not supported: at least one "
        "operand must be convex)");
  const PolyMesh& shape = ca ? b : a;  // the possibly non-convex one
  const PolyMesh& convex = ca ? a : b;
  auto sums = [&](const std::vector<Vec3>& pts) {  // pts ⊕ convex operand's vertices
    std::vector<Vec3> out;
    out.reserve(pts.size() * convex.vertices.size());
    for (const Vec3& p : pts)
      for (const Vec3& q : convex.vertices) out.push_back({p[0] + q[0], p[1] + q[1], p[2] + q[2]});
    return out;
  };
  auto tooMany = [](double count) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "too many vertex sums (%.4g; limit kMaxMinkowskiSums = %.4g): use operands "
                  "with fewer vertices (a lower $fn)",
                  count, kMaxMinkowskiSums);
    return R::Fail(buf);
  };
  std::vector<PolyMesh> pieces;
  if (ca && cb) {
    double count = double(a.vertices.size()) * double(b.vertices.size());
    if (count > kMaxMinkowskiSums) return tooMany(count);
    Result<PolyMesh> h = Hull3D(sums(shape.vertices));  // shape = b, convex = a
    if (!h.Ok()) return R::Fail(h.error);
    pieces.push_back(std::move(h.value));
    return Success(std::move(pieces));
  }
  TriMesh t = Triangulate(shape);
  double count = 3.0 * double(t.triangles.size()) * double(convex.vertices.size());
  if (count > kMaxMinkowskiSums) return tooMany(count);
  const std::vector<std::vector<uint32_t>> patches = ConvexPatches(t);
  double pieceSums = 0;  // the vertex sums the pieces' hulls take
  for (const auto& patch : patches) pieceSums += double(patch.size()) * double(convex.vertices.size());
  if (pieceSums > kMaxMinkowskiPieceSums) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "too many vertex sums in the convex pieces of a non-convex operand (%.4g; "
                  "limit kMaxMinkowskiPieceSums = %.4g): use operands with fewer vertices (a "
                  "lower $fn)",
                  pieceSums, kMaxMinkowskiPieceSums);
    return R::Fail(buf);
  }
  for (const std::vector<uint32_t>& patch : patches) {
    std::vector<Vec3> pts;
    for (uint32_t v : patch) pts.push_back(t.vertices[v]);
    Result<PolyMesh> h = Hull3D(sums(pts));
    if (!h.Ok()) continue;  // flat piece (degenerate triangle and flat operand): no volume
    pieces.push_back(std::move(h.value));
  }
  PolyMesh moved = shape;
  const Vec3& q = convex.vertices[0];
  for (Vec3& v : moved.vertices) v = {v[0] + q[0], v[1] + q[1], v[2] + q[2]};
  pieces.push_back(std::move(moved));
  return Success(std::move(pieces));
}

}  // namespace bspcsg::geom
