// geom/minkowski.cpp — Minkowski sums through exact convex hulls (see minkowski.h).
#include "geom/minkowski.h"

#include <unordered_map>

#include "geom/hull3d.h"
#include "geom/predicates.h"

namespace bspcsg::geom {

bool IsConvex(const PolyMesh& mesh) {
  TriMesh t = Triangulate(mesh);
  if (t.triangles.empty() || !CheckEdges(t).ClosedManifold()) return false;
  // For each directed edge, the vertex opposite to it in its triangle.
  std::unordered_map<uint64_t, uint32_t> opposite;
  for (const auto& tri : t.triangles)
    for (int e = 0; e < 3; ++e)
      opposite[uint64_t(tri[e]) << 32 | tri[(e + 1) % 3]] = tri[(e + 2) % 3];
  for (const auto& tri : t.triangles)
    for (int e = 0; e < 3; ++e) {
      uint32_t a = tri[e], b = tri[(e + 1) % 3];
      uint32_t d = opposite[uint64_t(b) << 32 | a];
      // The neighbour's far vertex must not lie above this triangle.
      if (pred::Orient3d(t.vertices[tri[0]], t.vertices[tri[1]], t.vertices[tri[2]],
                         t.vertices[d]) > 0)
        return false;
    }
  return true;
}

Result<std::vector<PolyMesh>> Minkowski(const PolyMesh& a, const PolyMesh& b) {
  using R = Result<std::vector<PolyMesh>>;
  if (a.faces.empty() || b.faces.empty()) return Success(std::vector<PolyMesh>{});
  bool ca = IsConvex(a), cb = IsConvex(b);
  if (!ca && !cb)
    return R::Fail("minkowski(): both operands are non-convex (not supported: at least one "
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
  std::vector<PolyMesh> pieces;
  if (ca && cb) {
    Result<PolyMesh> h = Hull3D(sums(shape.vertices));  // shape = b, convex = a
    if (!h.Ok()) return R::Fail("minkowski(): " + h.error);
    pieces.push_back(std::move(h.value));
    return Success(std::move(pieces));
  }
  TriMesh t = Triangulate(shape);
  for (const auto& tri : t.triangles) {
    Result<PolyMesh> h =
        Hull3D(sums({t.vertices[tri[0]], t.vertices[tri[1]], t.vertices[tri[2]]}));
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
