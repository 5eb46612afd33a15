// bench/bench_core.cpp — grid set-up, mesh import, sizes, membership and generated meshes for
// the benchmarks (see bench_core.h). The grid and box follow Kernel's constructor so trees built
// here are the trees the kernel would build from the same polygons.
#include "bench_core.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace bspcsg::bench {

using namespace kernel;

namespace {
constexpr int64_t kGridLimit = (int64_t(1) << (Kernel::kGridBits - 1)) - 8;  // as kernel.cpp
}  // namespace

BenchCore::BenchCore(const Box& bounds) {
  double m = 0;
  if (!bounds.Empty())
    for (int i = 0; i < 3; ++i)
      m = std::max({m, std::fabs(bounds.min[i]), std::fabs(bounds.max[i])});
  int e = -30;
  if (m > 0 && std::isfinite(m)) e = int(std::ceil(std::log2(m / double(kGridLimit - 8))));
  while (m / std::ldexp(1.0, e) > double(kGridLimit - 8)) ++e;
  step_ = std::ldexp(1.0, e);
  for (int k = 0; k < 3; ++k) {
    double a = bounds.Empty() ? 0 : bounds.min[k], b = bounds.Empty() ? 0 : bounds.max[k];
    lo_[k] = int64_t(std::floor(a / step_)) - 2;
    hi_[k] = int64_t(std::ceil(b / step_)) + 2;
    int64_t n[3] = {0, 0, 0};
    n[k] = 1;
    core_.box[2 * k] = core_.planes.Intern(n, -exact::Int128(hi_[k]));
    n[k] = -1;
    core_.box[2 * k + 1] = core_.planes.Intern(n, exact::Int128(lo_[k]));
    core_.boxCenter[k] = 0.5 * (double(lo_[k]) + double(hi_[k]));
    core_.scale = std::max(core_.scale, double(hi_[k] - lo_[k]));
  }
}

GridPoint BenchCore::ToGrid(const Vec3& p) const {
  return {int64_t(std::llround(p[0] / step_)), int64_t(std::llround(p[1] / step_)),
          int64_t(std::llround(p[2] / step_))};
}

bool BenchCore::Polygons(const PolyMesh& mesh, uint32_t tag, std::vector<Poly>* out) {
  std::vector<VertexId> ids(mesh.vertices.size());
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = core_.verts.AddGrid(ToGrid(mesh.vertices[i]));
  std::vector<std::vector<VertexId>> tris;  // fan triangles, as the meshes' faces may be polygons
  for (const auto& f : mesh.faces)
    for (size_t k = 2; k < f.size(); ++k) tris.push_back({ids[f[0]], ids[f[k - 1]], ids[f[k]]});
  std::vector<Poly> polys = FacePolygons(core_, tris, tag);
  out->insert(out->end(), std::make_move_iterator(polys.begin()), std::make_move_iterator(polys.end()));
  return !out->empty();
}

NodeId BenchCore::Build(const PolyMesh& mesh, Heuristic heuristic, uint32_t seed) {
  std::vector<Poly> polys;
  if (!Polygons(mesh, 0, &polys)) return kOut;
  return BuildBsp(core_, std::move(polys), heuristic, seed);
}

Membership ClassifyGrid(const Core& core, NodeId n, const GridPoint& g) {
  const double x[3] = {double(g[0]), double(g[1]), double(g[2])};  // exact: |g| < 2^25
  return kernel::ClassifyPoint(core, n, x);
}

PolyMesh BoxMesh(Vec3 lo, Vec3 hi) {
  PolyMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(
        {(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]});
  m.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return m;
}

PolyMesh RevolveMesh(const std::vector<std::array<double, 2>>& profile, int segments) {
  PolyMesh m;
  const size_t rings = profile.size() - 2;  // profile[0] and profile.back() are the poles
  m.vertices.push_back({0, 0, profile[0][1]});
  for (size_t k = 1; k <= rings; ++k)
    for (int j = 0; j < segments; ++j) {
      double t = 2 * M_PI * j / segments;
      m.vertices.push_back(
          {profile[k][0] * std::cos(t), profile[k][0] * std::sin(t), profile[k][1]});
    }
  const uint32_t top = uint32_t(m.vertices.size());
  m.vertices.push_back({0, 0, profile.back()[1]});
  auto at = [&](size_t ring, int j) {
    return uint32_t(1 + (ring - 1) * segments + (j % segments));
  };
  for (int j = 0; j < segments; ++j) {
    m.faces.push_back({0, at(1, j + 1), at(1, j)});
    for (size_t k = 1; k < rings; ++k)
      m.faces.push_back({at(k, j), at(k, j + 1), at(k + 1, j + 1), at(k + 1, j)});
    m.faces.push_back({top, at(rings, j), at(rings, j + 1)});
  }
  return m;
}

PolyMesh SphereMesh(Vec3 c, double r, int segments, int rings) {
  std::vector<std::array<double, 2>> profile;
  for (int i = 0; i <= rings; ++i) {
    double a = -M_PI / 2 + M_PI * i / rings;
    profile.push_back({i == 0 || i == rings ? 0 : r * std::cos(a), r * std::sin(a)});
  }
  PolyMesh m = RevolveMesh(profile, segments);
  for (auto& v : m.vertices)
    for (int k = 0; k < 3; ++k) v[k] += c[k];
  return m;
}

PolyMesh TorusMesh(Vec3 c, double major, double minor, int segments, int sides) {
  PolyMesh m;
  for (int u = 0; u < segments; ++u)
    for (int v = 0; v < sides; ++v) {
      double a = 2 * M_PI * u / segments, b = 2 * M_PI * v / sides;
      double r = major + minor * std::cos(b);
      m.vertices.push_back(
          {c[0] + r * std::cos(a), c[1] + r * std::sin(a), c[2] + minor * std::sin(b)});
    }
  auto at = [&](int u, int v) { return uint32_t((u % segments) * sides + (v % sides)); };
  for (int u = 0; u < segments; ++u)
    for (int v = 0; v < sides; ++v)
      m.faces.push_back({at(u, v), at(u + 1, v), at(u + 1, v + 1), at(u, v + 1)});
  return m;
}

PolyMesh MushroomMesh(Vec3 base, double height, int segments) {
  const double stem = 0.16 * height, cap = 0.5 * height, capBase = 0.55 * height;
  std::vector<std::array<double, 2>> profile = {{0, 0}, {stem, 0}, {stem, capBase}, {cap, capBase}};
  constexpr int kArc = 26;  // cap arc steps: about 1100 faces with 36 segments, like the paper's
  for (int i = 1; i < kArc; ++i) {
    double t = 0.5 * M_PI * i / kArc;
    profile.push_back({cap * std::cos(t), capBase + (height - capBase) * std::sin(t)});
  }
  profile.push_back({0, height});
  PolyMesh m = RevolveMesh(profile, segments);
  for (auto& v : m.vertices)
    for (int k = 0; k < 3; ++k) v[k] += base[k];
  return m;
}

void Normalize(PolyMesh* mesh, Vec3 center, double size) {
  Box b;
  for (const auto& v : mesh->vertices) b.Extend(v);
  double ext = std::max({b.max[0] - b.min[0], b.max[1] - b.min[1], b.max[2] - b.min[2]});
  double s = ext > 0 ? size / ext : 1;
  for (auto& v : mesh->vertices)
    for (int k = 0; k < 3; ++k) v[k] = center[k] + (v[k] - 0.5 * (b.min[k] + b.max[k])) * s;
}

}  // namespace bspcsg::bench
