// shapes.h — test solids generated in code: boxes, octahedra, tetrahedra, transformed meshes,
// and exact reference point-in-solid tests for them (shared by the kernel tests).
#pragma once
#include <gtest/gtest.h>
#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "bspcsg/kernel.h"
#include "bspcsg/mesh.h"

namespace bspcsg::testing {

inline PolyMesh BoxMesh(Vec3 lo, Vec3 hi) {
  PolyMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back({(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]});
  // Outward CCW quads.
  m.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return m;
}

// Octahedron with vertices c ± r_i e_i (convex for any positive radii).
inline PolyMesh OctaMesh(Vec3 c, Vec3 r) {
  PolyMesh m;
  m.vertices = {{c[0] + r[0], c[1], c[2]}, {c[0] - r[0], c[1], c[2]}, {c[0], c[1] + r[1], c[2]},
                {c[0], c[1] - r[1], c[2]}, {c[0], c[1], c[2] + r[2]}, {c[0], c[1], c[2] - r[2]}};
  m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

inline PolyMesh TetraMesh(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
  PolyMesh m;
  m.vertices = {a, b, c, d};
  // Orient so the volume is positive.
  auto sub = [](Vec3 x, Vec3 y) { return Vec3{x[0] - y[0], x[1] - y[1], x[2] - y[2]}; };
  Vec3 u = sub(b, a), v = sub(c, a), w = sub(d, a);
  double det = u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
               u[2] * (v[0] * w[1] - v[1] * w[0]);
  if (det > 0) m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  else m.faces = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  return m;
}

// m with `more`'s vertices and faces appended: one soup, whose shells may overlap or repeat.
inline PolyMesh Joined(PolyMesh m, const PolyMesh& more) {
  const uint32_t n = uint32_t(m.vertices.size());
  m.vertices.insert(m.vertices.end(), more.vertices.begin(), more.vertices.end());
  for (auto f : more.faces) {
    for (uint32_t& i : f) i += n;
    m.faces.push_back(f);
  }
  return m;
}

// A kernel output as a polygon soup, to read it back.
inline PolyMesh AsPolyMesh(const TriMesh& t) {
  PolyMesh m;
  m.vertices = t.vertices;
  for (const auto& tri : t.triangles) m.faces.push_back({tri[0], tri[1], tri[2]});
  return m;
}

inline double BoxVolume(Vec3 lo, Vec3 hi) {
  return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
}

inline void ExpectClosedManifold(const TriMesh& m) {
  EdgeReport r = CheckEdges(m);
  EXPECT_EQ(r.boundaryEdges, 0u);
  EXPECT_EQ(r.nonManifoldEdges, 0u);
  EXPECT_EQ(r.misorientedEdges, 0u);
  EXPECT_EQ(r.degenerateTriangles, 0u);
}

inline Box BoundsOf(const std::vector<const PolyMesh*>& ms) {
  Box b;
  for (auto* m : ms)
    for (auto& v : m->vertices) b.Extend(v);
  return b;
}

}  // namespace bspcsg::testing
