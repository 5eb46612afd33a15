// test_meshes.cpp — the test meshes of test_meshes.h.
#include "test_meshes.h"

namespace bspcsg::backend::testing {

TriMesh TwoMaterialCube(double s, float sideAlpha) {
  TriMesh m;
  for (int i = 0; i < 8; ++i) {
    m.vertices.push_back({(i & 1) * s, ((i >> 1) & 1) * s, ((i >> 2) & 1) * s});
  }
  // Quads CCW seen from outside; side faces first so material 0 is used first.
  const uint32_t quads[6][4] = {{0, 1, 5, 4}, {1, 3, 7, 5}, {3, 2, 6, 7}, {2, 0, 4, 6},
                                {4, 5, 7, 6}, {0, 2, 3, 1}};
  for (int q = 0; q < 6; ++q) {
    const auto& v = quads[q];
    m.triangles.push_back({v[0], v[1], v[2]});
    m.triangles.push_back({v[0], v[2], v[3]});
    m.triangleMaterial.push_back(q < 4 ? 0 : 1);
    m.triangleMaterial.push_back(q < 4 ? 0 : 1);
  }
  m.materials = {Color{0.2f, 0.4f, 0.8f, sideAlpha}, Color{0.8f, 0.1f, 0.1f, 1.0f}};
  return m;
}

TriMesh Tetra() {
  TriMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return m;
}

TriMesh GridSlab(int n) {
  TriMesh m;
  auto top = [n](int i, int j) { return static_cast<uint32_t>(i * n + j); };
  auto bottom = [n](int i, int j) { return static_cast<uint32_t>(n * n + i * n + j); };
  for (int layer = 0; layer < 2; ++layer) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        m.vertices.push_back({static_cast<double>(i) / (n - 1), static_cast<double>(j) / (n - 1),
                              layer == 0 ? 0.1 : 0.0});
      }
    }
  }
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = 0; j + 1 < n; ++j) {
      m.triangles.push_back({top(i, j), top(i + 1, j), top(i + 1, j + 1)});
      m.triangles.push_back({top(i, j), top(i + 1, j + 1), top(i, j + 1)});
      m.triangles.push_back({bottom(i, j), bottom(i + 1, j + 1), bottom(i + 1, j)});
      m.triangles.push_back({bottom(i, j), bottom(i, j + 1), bottom(i + 1, j + 1)});
    }
  }
  // Boundary loop counter-clockwise seen from +z (x = i, y = j).
  std::vector<std::pair<int, int>> loop;
  for (int i = 0; i + 1 < n; ++i) loop.push_back({i, 0});
  for (int j = 0; j + 1 < n; ++j) loop.push_back({n - 1, j});
  for (int i = n - 1; i > 0; --i) loop.push_back({i, n - 1});
  for (int j = n - 1; j > 0; --j) loop.push_back({0, j});
  for (size_t k = 0; k < loop.size(); ++k) {
    const auto [ai, aj] = loop[k];
    const auto [bi, bj] = loop[(k + 1) % loop.size()];
    m.triangles.push_back({bottom(ai, aj), bottom(bi, bj), top(bi, bj)});
    m.triangles.push_back({bottom(ai, aj), top(bi, bj), top(ai, aj)});
  }
  return m;
}

}  // namespace bspcsg::backend::testing
