// faces.cpp — the plane-based polygons of a mesh's faces: each face's support plane and one
// edge plane per edge, so that the polygon is the intersection of its support plane with the
// half-spaces behind its edge planes.
//
// Edge plane: the neighbouring face's support plane (the face across the edge) wherever it is
// not the face's own plane. Then a split of the edge is the same plane triple seen from both
// faces (one vertex, welded by identity) and lies on both faces' planes by definition, so the
// side tests against them never leave the float filter. Where there is no such neighbour
// (coplanar neighbours, boundary of a snapped mesh) the plane through the edge and the face's
// dominant normal axis serves.
#include "flat_map.h"
#include "internal.h"

#include <cstdlib>

namespace bspcsg::kernel {

std::vector<Poly> FacePolygons(Core& core, const std::vector<std::vector<VertexId>>& faces,
                               uint32_t tag) {
  constexpr HalfSpace kNoSupport = ~HalfSpace(0);
  auto grid = [&](VertexId v) -> const GridPoint& { return core.verts.Get(v).grid; };
  std::vector<HalfSpace> support(faces.size(), kNoSupport);
  FlatMap64<uint32_t> faceOfEdge(faces.size() * 3);  // directed edge → a face using it
  for (size_t fi = 0; fi < faces.size(); ++fi) {
    const auto& f = faces[fi];
    // Support plane from the first non-collinear triple; none: a face without area.
    bool ok = false;
    for (size_t k = 2; k < f.size() && !ok; ++k)
      ok = core.planes.FromPoints(grid(f[0]), grid(f[1]), grid(f[k]), &support[fi]);
    if (!ok) {
      support[fi] = kNoSupport;
      continue;
    }
    bool added;
    for (size_t i = 0; i < f.size(); ++i)
      faceOfEdge.Emplace(uint64_t(f[i]) << 32 | f[(i + 1) % f.size()], uint32_t(fi), &added);
  }
  // The side of the face's first vertex off h (0: all on h).
  auto sideOf = [&](const std::vector<VertexId>& f, HalfSpace h) {
    int side = 0;
    for (size_t k = 0; k < f.size() && side == 0; ++k) side = core.planes.SideOfGrid(h, grid(f[k]));
    return side;
  };
  std::vector<Poly> polys;
  polys.reserve(faces.size());
  for (size_t fi = 0; fi < faces.size(); ++fi) {
    const auto& f = faces[fi];
    if (support[fi] == kNoSupport) continue;
    Poly p;
    p.tag = tag;
    p.support = support[fi];
    const Plane& S = core.planes.Get(PlaneOf(p.support));
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (std::llabs(S.n[a]) > std::llabs(S.n[axis])) axis = a;
    const size_t n = f.size();
    for (VertexId v : f) p.v.push_back(v);
    for (size_t i = 0; i < n; ++i) {
      const uint32_t* nb = faceOfEdge.Find(uint64_t(f[(i + 1) % n]) << 32 | f[i]);
      if (nb && support[*nb] != kNoSupport && PlaneOf(support[*nb]) != PlaneOf(p.support)) {
        const HalfSpace h = support[*nb];
        if (int side = sideOf(f, h); side != 0) {
          p.e.push_back(side > 0 ? Flip(h) : h);  // the polygon lies behind its edge planes
          continue;
        }
      }
      const GridPoint& a = grid(f[i]);
      const GridPoint& b = grid(f[(i + 1) % n]);
      const int64_t d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      int64_t e[3] = {0, 0, 0};
      e[axis] = 1;  // not parallel to the face
      const int64_t m[3] = {d[1] * e[2] - d[2] * e[1], d[2] * e[0] - d[0] * e[2],
                            d[0] * e[1] - d[1] * e[0]};
      const exact::Int128 off =
          -(exact::Int128(m[0]) * a[0] + exact::Int128(m[1]) * a[1] + exact::Int128(m[2]) * a[2]);
      HalfSpace h = core.planes.Intern(m, off);
      p.e.push_back(sideOf(f, h) > 0 ? Flip(h) : h);
    }
    polys.push_back(std::move(p));
  }
  return polys;
}

}  // namespace bspcsg::kernel
