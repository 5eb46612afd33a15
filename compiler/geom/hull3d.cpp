// geom/hull3d.cpp — Quickhull (Barber, Dobkin & Huhdanpaa) on exact predicates.
//
// A face is removed for apex p when p lies strictly above it or in its plane (weak visibility);
// with at least one strictly visible face this yields the strict hull without degenerate
// triangles: a point collinear with an edge lies in the planes of both faces at that edge.
#include "geom/hull3d.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "geom/polygon2d.h"
#include "geom/predicates.h"

namespace bspcsg::geom {
namespace {

struct Face {
  uint32_t v[3];
  bool alive = true;
  std::vector<uint32_t> outside;  // points strictly above this face
};

uint64_t EdgeKey(uint32_t a, uint32_t b) { return uint64_t(a) << 32 | b; }

bool Collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  return pred::Orient2d({a[0], a[1]}, {b[0], b[1]}, {c[0], c[1]}) == 0 &&
         pred::Orient2d({a[1], a[2]}, {b[1], b[2]}, {c[1], c[2]}) == 0 &&
         pred::Orient2d({a[0], a[2]}, {b[0], b[2]}, {c[0], c[2]}) == 0;
}

// Approximate height of p above face (for choosing the farthest point only).
double Height(const std::vector<Vec3>& P, const Face& f, const Vec3& p) {
  const Vec3 &a = P[f.v[0]], &b = P[f.v[1]], &c = P[f.v[2]];
  double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
  double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
  double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
  return nx * (p[0] - a[0]) + ny * (p[1] - a[1]) + nz * (p[2] - a[2]);
}

}  // namespace

Result<PolyMesh> Hull3D(const std::vector<Vec3>& input) {
  std::vector<Vec3> P;
  for (const Vec3& v : input) {
    if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      return Result<PolyMesh>::Fail("non-finite point");
    P.push_back({v[0] + 0.0, v[1] + 0.0, v[2] + 0.0});
  }
  std::sort(P.begin(), P.end());
  P.erase(std::unique(P.begin(), P.end()), P.end());
  // No volume (fewer than four points, or all coplanar): the empty solid, as OpenSCAD renders
  // nothing for such a hull.
  auto noVolume = Success(PolyMesh{});
  if (P.size() < 4) return noVolume;
  // Initial tetrahedron: extreme point, a distinct one, a non-collinear one, a non-coplanar one.
  uint32_t i0 = 0, i1 = static_cast<uint32_t>(P.size() - 1), i2 = UINT32_MAX, i3 = UINT32_MAX;
  for (uint32_t i = 0; i < P.size(); ++i)
    if (!Collinear(P[i0], P[i1], P[i])) {
      i2 = i;
      break;
    }
  if (i2 == UINT32_MAX) return noVolume;
  int side = 0;
  for (uint32_t i = 0; i < P.size(); ++i)
    if ((side = pred::Orient3d(P[i0], P[i1], P[i2], P[i])) != 0) {
      i3 = i;
      break;
    }
  if (i3 == UINT32_MAX) return noVolume;
  if (side > 0) std::swap(i1, i2);  // make (i0, i1, i2) face away from i3

  std::vector<Face> faces;
  std::unordered_map<uint64_t, uint32_t> edgeFace;  // directed edge → face holding it
  auto addFace = [&](uint32_t a, uint32_t b, uint32_t c) {
    Face f;
    f.v[0] = a, f.v[1] = b, f.v[2] = c;
    uint32_t id = static_cast<uint32_t>(faces.size());
    faces.push_back(std::move(f));
    edgeFace[EdgeKey(a, b)] = id;
    edgeFace[EdgeKey(b, c)] = id;
    edgeFace[EdgeKey(c, a)] = id;
    return id;
  };
  auto above = [&](const Face& f, uint32_t p) {
    return pred::Orient3d(P[f.v[0]], P[f.v[1]], P[f.v[2]], P[p]);
  };
  std::vector<uint32_t> first = {addFace(i0, i1, i2), addFace(i0, i3, i1), addFace(i1, i3, i2),
                                 addFace(i2, i3, i0)};
  for (uint32_t i = 0; i < P.size(); ++i) {
    if (i == i0 || i == i1 || i == i2 || i == i3) continue;
    for (uint32_t f : first)
      if (above(faces[f], i) > 0) {
        faces[f].outside.push_back(i);
        break;
      }
  }
  std::vector<uint32_t> stack(first.begin(), first.end());
  std::vector<uint32_t> visible, horizonA, horizonB, orphans;
  // Per-iteration marks by generation stamp (no O(faces) reset per apex): visible = 2g+1,
  // known hidden = 2g+2.
  std::vector<uint64_t> mark;
  uint64_t gen = 0;
  while (!stack.empty()) {
    uint32_t fi = stack.back();
    stack.pop_back();
    if (!faces[fi].alive || faces[fi].outside.empty()) continue;
    // Apex: the farthest outside point (approximately; any outside point is correct).
    uint32_t apex = faces[fi].outside[0];
    double best = -1;
    for (uint32_t p : faces[fi].outside) {
      double h = Height(P, faces[fi], P[p]);
      if (h > best) best = h, apex = p;
    }
    // Weakly visible region: flood from fi over faces with the apex above or in their plane.
    ++gen;
    const uint64_t kVisible = 2 * gen + 1, kHidden = 2 * gen + 2;
    mark.resize(faces.size(), 0);
    visible.clear();
    visible.push_back(fi);
    mark[fi] = kVisible;
    for (size_t k = 0; k < visible.size(); ++k) {
      const Face& f = faces[visible[k]];
      for (int e = 0; e < 3; ++e) {
        uint32_t nb = edgeFace[EdgeKey(f.v[(e + 1) % 3], f.v[e])];
        if (mark[nb] == kVisible || mark[nb] == kHidden) continue;
        if (above(faces[nb], apex) >= 0) {
          mark[nb] = kVisible;
          visible.push_back(nb);
        } else {
          mark[nb] = kHidden;
        }
      }
    }
    horizonA.clear();
    horizonB.clear();
    orphans.clear();
    for (uint32_t vf : visible) {
      Face& f = faces[vf];
      for (int e = 0; e < 3; ++e) {
        uint32_t a = f.v[e], b = f.v[(e + 1) % 3];
        uint32_t nb = edgeFace[EdgeKey(b, a)];
        if (mark[nb] != kVisible) horizonA.push_back(a), horizonB.push_back(b);
      }
      for (uint32_t p : f.outside)
        if (p != apex) orphans.push_back(p);
      f.alive = false;
      f.outside.clear();
      f.outside.shrink_to_fit();
    }
    for (uint32_t vf : visible)
      for (int e = 0; e < 3; ++e) {
        uint64_t k = EdgeKey(faces[vf].v[e], faces[vf].v[(e + 1) % 3]);
        auto it = edgeFace.find(k);
        if (it != edgeFace.end() && it->second == vf) edgeFace.erase(it);
      }
    std::vector<uint32_t> created;
    for (size_t h = 0; h < horizonA.size(); ++h)
      created.push_back(addFace(horizonA[h], horizonB[h], apex));
    for (uint32_t p : orphans)
      for (uint32_t nf : created)
        if (above(faces[nf], p) > 0) {
          faces[nf].outside.push_back(p);
          break;
        }
    for (uint32_t nf : created) stack.push_back(nf);
  }
  // Collect live faces; renumber used vertices in order of first use.
  PolyMesh mesh;
  std::vector<uint32_t> remap(P.size(), UINT32_MAX);
  for (const Face& f : faces) {
    if (!f.alive) continue;
    std::vector<uint32_t> ids;
    for (uint32_t v : f.v) {
      if (remap[v] == UINT32_MAX) {
        remap[v] = static_cast<uint32_t>(mesh.vertices.size());
        mesh.vertices.push_back(P[v]);
      }
      ids.push_back(remap[v]);
    }
    mesh.faces.push_back(std::move(ids));
  }
  return Success(mesh);
}

}  // namespace bspcsg::geom
