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
  // up to rounding, so an exact test would call every sphere non-convex. A fold counts as
  // concave when the far vertex rises above the triangle's plane by more than
  // kConvexTolerance × the mesh size (a tiny error in the hull of sums, not a wrong shape).
  constexpr double kConvexTolerance = 1e-9;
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
  if (count > kMaxMinkowskiPieceSums) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "too many vertex sums in the convex pieces of a non-convex operand (%.4g; "
                  "limit kMaxMinkowskiPieceSums = %.4g): use operands with fewer vertices (a "
                  "lower $fn)",
                  count, kMaxMinkowskiPieceSums);
    return R::Fail(buf);
  }
  for (const auto& tri : t.triangles) {
    Result<PolyMesh> h = Hull3D(sums({t.vertices[tri[0]], t.vertices[tri[1]], t.vertices[tri[2]]}));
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
