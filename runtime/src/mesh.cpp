// mesh.cpp — checks on mesh types: edge manifoldness, signed volume, fan triangulation.
#include "bspcsg/mesh.h"

#include <algorithm>
#include <array>

#include "flat_map.h"

namespace bspcsg {

EdgeReport CheckEdges(const TriMesh& mesh) {
  EdgeReport r;
  // key: (min, max) vertex; value: count forward (min→max) and backward.
  kernel::FlatMap64<std::array<uint32_t, 2>> uses(mesh.triangles.size() * 2);
  for (const auto& t : mesh.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++r.degenerateTriangles;
      continue;
    }
    for (int i = 0; i < 3; ++i) {
      uint32_t a = t[i], b = t[(i + 1) % 3];
      bool forward = a < b;
      uint64_t key = forward ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a);
      ++uses[key][forward ? 0 : 1];
    }
  }
  r.edges = uses.Size();
  uses.ForEach([&](uint64_t, const std::array<uint32_t, 2>& c) {
    uint32_t total = c[0] + c[1];
    if (total == 1) ++r.boundaryEdges;
    else if (total > 2) ++r.nonManifoldEdges;
    else if (c[0] != 1) ++r.misorientedEdges;
  });
  return r;
}

double SignedVolume(const TriMesh& mesh) {
  double v = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6.0;
}

double SignedVolume(const PolyMesh& mesh) {
  if (mesh.faces.empty() || mesh.faces[0].empty()) return 0;
  const Vec3& o = mesh.vertices[mesh.faces[0][0]];
  double v = 0;
  for (const auto& f : mesh.faces)
    for (size_t k = 1; k + 1 < f.size(); ++k) {
      const Vec3 &a = mesh.vertices[f[0]], &b = mesh.vertices[f[k]], &c = mesh.vertices[f[k + 1]];
      double u[3], p[3], q[3];
      for (int j = 0; j < 3; ++j) u[j] = a[j] - o[j], p[j] = b[j] - o[j], q[j] = c[j] - o[j];
      v += u[0] * (p[1] * q[2] - p[2] * q[1]) - u[1] * (p[0] * q[2] - p[2] * q[0]) +
           u[2] * (p[0] * q[1] - p[1] * q[0]);
    }
  return v / 6.0;
}

TriMesh Triangulate(const PolyMesh& mesh) {
  TriMesh t;
  t.vertices = mesh.vertices;
  for (const auto& f : mesh.faces)
    for (size_t i = 2; i < f.size(); ++i) t.triangles.push_back({f[0], f[i - 1], f[i]});
  return t;
}

}  // namespace bspcsg
