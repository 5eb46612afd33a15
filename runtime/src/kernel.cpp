// kernel.cpp — the public API of bspcsg/kernel.h over the private core (internal.h):
// grid choice, mesh validation and import, booleans, point membership, sizes, cell volume.
#include "bspcsg/kernel.h"

#include <array>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <unordered_map>

#include "flat_map.h"
#include "internal.h"
#include "winding.h"

namespace bspcsg {

using namespace kernel;

struct Solid::Boundary {
  std::vector<Poly> faces;
  // The IN set lies within the box of the faces' vertices (false for a complement, whose IN
  // set is unbounded): then a boolean of two solids whose boxes an axis plane separates needs
  // no merge (Kernel::Boolean).
  bool bounded = false;
  // Box (grid units) of the faces' vertices, set once the faces are final (SetBox); a
  // boundary without it (no faces) never takes the box shortcuts.
  bool boxed = false;
  double lo[3], hi[3];

  // Sets the box around the faces' exact vertices (from the float filter's bounds: a hair
  // larger than the rounded coordinates' box, which every use allows); none without faces.
  void SetBox(const kernel::Core& core) {
    for (int k = 0; k < 3; ++k) lo[k] = INFINITY, hi[k] = -INFINITY;
    for (const kernel::Poly& f : faces)
      for (kernel::VertexId v : f.v) {
        double l[3], h[3];
        core.verts.Enclose(v, l, h);  // a box around the exact points: no exact arithmetic
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], l[k]), hi[k] = std::max(hi[k], h[k]);
      }
    boxed = !faces.empty();
  }
};

// Work on a solid's tree left for later; TreeOf does it once, when the tree is first needed.
//  kBuild: FromMesh's build of a clean mesh. A boolean whose result is only meshed clips the
//          other operand against a tree of this solid built only inside the operands' common
//          box (Kernel::Boolean), so the full tree is often never built.
//  kMerge: Boolean(..., ResultTree::kOnDemand)'s merge of its operands' trees.
//  kJoin:  the node (plane, A, B) of two operands an axis plane separates.
struct Solid::Pending {
  enum class Kind : uint8_t { kBuild, kMerge, kJoin };
  Kind kind = Kind::kMerge;
  bool done = false;
  // A mesh solid whose tree nobody has asked for yet: its faces alone stand for it.
  static bool Unbuilt(const Solid& s) {
    return s.pending_ && !s.pending_->done && s.pending_->kind == Kind::kBuild;
  }
  NodeId root = kOut;
  // kBuild: the solid's own boundary; the full build's check may replace its faces in place.
  std::shared_ptr<Solid::Boundary> boundary;
  // kMerge, kJoin: the operands (their own pending work is done first).
  std::shared_ptr<const Solid> a, b;
  OpTable table;        // kMerge
  HalfSpace plane = 0;  // kJoin: A lies behind it when aBelow
  bool aBelow = true;
};

struct Kernel::Impl {
  Core core;
  KernelOptions options;
  KernelStats stats;
  int exponent = 0;
  double step = 1;
  int64_t lo[3], hi[3];
};

namespace {
// Fans of convex grid polygons, in grid coordinates; false (and no triangles) when a vertex is
// not a grid point (the faces of a boolean's result).
bool GridTriangles(const Core& core, const std::vector<Poly>& polys,
                   std::vector<WindingOracle::Tri>* tris) {
  tris->clear();
  for (const Poly& p : polys) {
    for (VertexId v : p.v)
      if (!core.verts.Get(v).isGrid) return tris->clear(), false;
    for (size_t i = 2; i < p.v.size(); ++i)
      tris->push_back({core.verts.Get(p.v[0]).grid, core.verts.Get(p.v[i - 1]).grid,
                       core.verts.Get(p.v[i]).grid});
  }
  return true;
}

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
constexpr int kMaxSnapRepairPasses = 8;  // folded slivers rarely cascade further
constexpr double kSplinterSteps = 1.5;   // snapping moves a vertex by < 0.87 steps off its plane
constexpr int64_t kGridLimit = (int64_t(1) << (Kernel::kGridBits - 1)) - 8;  // box margin
constexpr int kMinGridExponent = -1020;  // grid step at least 2^-1020: a normal double

// The six half-spaces of the box lo <= x <= hi (integers, grid units) in Region's layout
// (box[2k]: x_k <= hi_k, box[2k+1]: x_k >= lo_k) and its centre.
void BoxPlanes(PlaneTable& planes, const int64_t lo[3], const int64_t hi[3],
               std::array<HalfSpace, 6>* box, double center[3]) {
  for (int k = 0; k < 3; ++k) {
    int64_t n[3] = {0, 0, 0};
    n[k] = 1;
    (*box)[2 * k] = planes.Intern(n, -exact::Int128(hi[k]));
    n[k] = -1;
    (*box)[2 * k + 1] = planes.Intern(n, exact::Int128(lo[k]));
    center[k] = 0.5 * (double(lo[k]) + double(hi[k]));
  }
}

}  // namespace

const char* ToString(Status s) {
  switch (s) {
    case Status::kOk:
      return "ok";
    case Status::kEmptyMesh:
      return "mesh has no faces";
    case Status::kNonFinite:
      return "non-finite vertex coordinate";
    case Status::kOutOfRange:
      return "vertex outside the kernel's bounding box";
    case Status::kOpenMesh:
      return "mesh is not closed";
    case Status::kNonManifold:
      return "mesh is not a consistently oriented manifold";
  }
  return "?";
}

Kernel::Kernel(const Box& bounds, KernelOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  double m = 0;
  if (!bounds.Empty())
    for (int i = 0; i < 3; ++i)
      m = std::max({m, std::fabs(bounds.min[i]), std::fabs(bounds.max[i])});
  int e = -30;
  if (m > 0 && std::isfinite(m)) {
    // A denormal box: m / limit underflows to 0 (log2 would be -inf); the step stays normal.
    const double r = m / double(kGridLimit - 8);
    e = r > 0 ? std::max(kMinGridExponent, int(std::ceil(std::log2(r)))) : kMinGridExponent;
    while (m / std::ldexp(1.0, e) > double(kGridLimit - 8)) ++e;
  }
  impl_->exponent = e;
  impl_->step = std::ldexp(1.0, e);
  Core& c = impl_->core;
  for (int k = 0; k < 3; ++k) {
    double a = bounds.Empty() ? 0 : bounds.min[k], b = bounds.Empty() ? 0 : bounds.max[k];
    impl_->lo[k] = int64_t(std::floor(a / impl_->step)) - 2;
    impl_->hi[k] = int64_t(std::ceil(b / impl_->step)) + 2;
    c.scale = std::max(c.scale, double(impl_->hi[k] - impl_->lo[k]));
  }
  BoxPlanes(c.planes, impl_->lo, impl_->hi, &c.box, c.boxCenter);
}

Kernel::~Kernel() = default;
double Kernel::GridStep() const { return impl_->step; }
int Kernel::GridExponent() const { return impl_->exponent; }
KernelStats& Kernel::Stats() {
  impl_->stats.exactFallbacks = impl_->core.verts.exactFallbacks;
  return impl_->stats;
}
size_t Kernel::DistinctNodes() const { return impl_->core.nodes.Size(); }
size_t Kernel::PlaneCount() const { return impl_->core.planes.Size(); }

std::array<int64_t, 3> Kernel::ToGrid(const Vec3& p) const {
  return {int64_t(std::llround(p[0] / impl_->step)), int64_t(std::llround(p[1] / impl_->step)),
          int64_t(std::llround(p[2] / impl_->step))};
}
Vec3 Kernel::FromGrid(const std::array<int64_t, 3>& g) const {
  return {double(g[0]) * impl_->step, double(g[1]) * impl_->step, double(g[2]) * impl_->step};
}

namespace {
using exact::Int128;

// Orientation of (a, b, c) projected by dropping axis `drop`, exact.
int Orient2(const GridPoint& a, const GridPoint& b, const GridPoint& c, int drop, bool flip) {
  int i = (drop + 1) % 3, j = (drop + 2) % 3;
  Int128 v = Int128(b[i] - a[i]) * (c[j] - a[j]) - Int128(b[j] - a[j]) * (c[i] - a[i]);
  int s = exact::Sign(v);
  return flip ? -s : s;
}

// Ear-clipping triangulation of a simple polygon by exact 2-D orientation.
void EarClip(const std::vector<GridPoint>& pts, const std::vector<VertexId>& ids,
             std::vector<std::array<VertexId, 3>>* tris) {
  // Newell normal for the projection axis and orientation.
  double nn[3] = {0, 0, 0};
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto& a = pts[i];
    const auto& b = pts[(i + 1) % pts.size()];
    nn[0] += double(a[1] - b[1]) * double(a[2] + b[2]);
    nn[1] += double(a[2] - b[2]) * double(a[0] + b[0]);
    nn[2] += double(a[0] - b[0]) * double(a[1] + b[1]);
  }
  int drop = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(nn[k]) > std::fabs(nn[drop])) drop = k;
  bool flip = nn[drop] < 0;
  std::vector<size_t> idx(pts.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  size_t guard = 0;
  while (idx.size() > 3 && guard < 4 * pts.size() * pts.size()) {
    ++guard;
    size_t n = idx.size();
    bool clipped = false;
    // Ears from the second corner on: a convex polygon becomes the fan from its first corner,
    // the usual reading of a non-planar face (trimesh, Manifold; 0.36 % of quadknot.obj's
    // volume lies between the two diagonals of its non-planar quads).
    for (size_t j = 0; j < n; ++j) {
      const size_t i = (j + 1) % n;
      size_t a = idx[(i + n - 1) % n], b = idx[i], c = idx[(i + 1) % n];
      if (Orient2(pts[a], pts[b], pts[c], drop, flip) <= 0) continue;
      bool inside = false;
      for (size_t k : idx) {
        if (k == a || k == b || k == c) continue;
        if (Orient2(pts[a], pts[b], pts[k], drop, flip) >= 0 &&
            Orient2(pts[b], pts[c], pts[k], drop, flip) >= 0 &&
            Orient2(pts[c], pts[a], pts[k], drop, flip) >= 0) {
          inside = true;
          break;
        }
      }
      if (inside) continue;
      tris->push_back({ids[a], ids[b], ids[c]});
      idx.erase(idx.begin() + i);
      clipped = true;
      break;
    }
    if (!clipped) break;
  }
  // Whatever is left (a triangle, or a degenerate remainder): fan it.
  for (size_t i = 2; i < idx.size(); ++i)
    tris->push_back({ids[idx[0]], ids[idx[i - 1]], ids[idx[i]]});
}
}  // namespace

namespace {
// True when some face repeats another exactly (the same corners in the same cyclic order, as
// in a shell given twice). Each copy lies on the other, so they pass every check of faces
// against their tree, yet the boundary of the space they wind around has them once.
template <class FaceT>
bool HasRepeatedFaces(const std::vector<FaceT>& faces) {
  auto start = [](const std::vector<VertexId>& v) {
    return size_t(std::min_element(v.begin(), v.end()) - v.begin());
  };
  FlatMap64<uint32_t> seen(faces.size());  // hash of the cycle from its least corner → face
  for (uint32_t i = 0; i < faces.size(); ++i) {
    const auto& v = faces[i].v;
    const size_t s0 = start(v);
    uint64_t h = v.size();
    for (size_t k = 0; k < v.size(); ++k) h = (h ^ v[(s0 + k) % v.size()]) * 0x9E3779B97F4A7C15ull;
    h >>= 1;  // never the map's empty key
    bool added;
    const uint32_t j = *seen.Emplace(h, i, &added);
    if (added) continue;
    const auto& w = faces[j].v;  // the same hash: the same cycle, unless a 64-bit collision
    if (w.size() != v.size()) continue;
    const size_t s1 = start(w);
    bool same = true;
    for (size_t k = 0; k < v.size() && same; ++k)
      same = v[(s0 + k) % v.size()] == w[(s1 + k) % w.size()];
    if (same) return true;
  }
  return false;
}

// Removes the edge-connected pieces of a closed mesh that enclose (next to) nothing on the
// grid: exactly zero volume (faces back to back, a flat fan, a solid thinner than the grid
// step snapped flat), or a mean thickness 2V/A under kFlatSteps grid steps. OpenSCAD drops
// them too (an empty Nef polyhedron); kept, their faces' planes would label large cells.
constexpr double kFlatSteps = 0.5;
template <class FaceT>
void DropFlatComponents(const Core& core, std::vector<FaceT>* faces) {
  const size_t n = faces->size();
  Dsu pieces(n);
  FlatMap64<uint32_t> byEdge(n * 2);
  for (size_t i = 0; i < n; ++i) {
    const auto& v = (*faces)[i].v;
    for (size_t k = 0; k < v.size(); ++k) {
      VertexId a = v[k], b = v[(k + 1) % v.size()];
      bool fresh;
      const uint32_t* other =
          byEdge.Emplace(a < b ? uint64_t(a) << 32 | b : uint64_t(b) << 32 | a, uint32_t(i), &fresh);
      if (!fresh) pieces.Join(uint32_t(i), *other);
    }
  }
  // Per piece (indexed by its representative face): 6V exact, area.
  std::vector<std::pair<exact::Int128, double>> piece(n, {0, 0.0});
  for (size_t i = 0; i < n; ++i) {
    const auto& v = (*faces)[i].v;
    auto& [vol6, area] = piece[pieces.Find(uint32_t(i))];
    const GridPoint& a = core.verts.Get(v[0]).grid;
    for (size_t k = 1; k + 1 < v.size(); ++k) {
      const GridPoint& b = core.verts.Get(v[k]).grid;
      const GridPoint& c = core.verts.Get(v[k + 1]).grid;
      // |coordinates| < 2^26: each product < 2^78, the sum fits 128 bits.
      vol6 += exact::Int128(a[0]) * (exact::Int128(b[1]) * c[2] - exact::Int128(b[2]) * c[1]) -
              exact::Int128(a[1]) * (exact::Int128(b[0]) * c[2] - exact::Int128(b[2]) * c[0]) +
              exact::Int128(a[2]) * (exact::Int128(b[0]) * c[1] - exact::Int128(b[1]) * c[0]);
      double u[3], w[3];
      for (int j = 0; j < 3; ++j) u[j] = double(b[j] - a[j]), w[j] = double(c[j] - a[j]);
      area += 0.5 * std::sqrt(std::pow(u[1] * w[2] - u[2] * w[1], 2) +
                              std::pow(u[2] * w[0] - u[0] * w[2], 2) +
                              std::pow(u[0] * w[1] - u[1] * w[0], 2));
    }
  }
  std::vector<FaceT> kept;
  kept.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const auto& [vol6, area] = piece[pieces.Find(uint32_t(i))];
    const double volume = std::fabs(double(vol6)) / 6;
    if (vol6 != 0 && 2 * volume >= kFlatSteps * area) kept.push_back(std::move((*faces)[i]));
  }
  faces->swap(kept);
}
}  // namespace

Status Kernel::FromMesh(const PolyMesh& mesh, uint32_t material, Solid* out, std::string* message) {
  double t0 = Now();
  Core& core = impl_->core;
  auto fail = [&](Status s, const std::string& m) {
    if (message) *message = m;
    return s;
  };
  std::vector<GridPoint> grid(mesh.vertices.size());
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(mesh.vertices[i][k]))
        return fail(Status::kNonFinite,
                    "non-finite vertex coordinate (vertex " + std::to_string(i) + ")");
    grid[i] = ToGrid(mesh.vertices[i]);
    for (int k = 0; k < 3; ++k)
      if (grid[i][k] <= impl_->lo[k] || grid[i][k] >= impl_->hi[k])
        return fail(Status::kOutOfRange,
                    "vertex " + std::to_string(i) + " lies outside the model bounds");
  }
  // Snapping can fold a sliver triangle over (its grid orientation opposes its float one) or
  // flatten it; a folded face makes the mesh self-intersecting. Each snap moves a vertex by at
  // most half a grid diagonal, so a folded triangle is either a needle (a short edge: collapse
  // it, its ends become one grid point) or a cap (its apex within a grid step of the long
  // edge's line: flip the long edge with the neighbour across it, which puts the apex into
  // that neighbour's corner, as the unsnapped surface had it). Both keep the surface closed.
  // Repeat until nothing is folded (bounded by kMaxSnapRepairPasses).
  std::vector<std::vector<uint32_t>> meshFaces = mesh.faces;
  bool snapChanged = false;  // snapping merged, folded or flattened something
  {
    Dsu rep(grid.size());
    for (const auto& f : meshFaces)
      for (uint32_t i : f)
        if (i >= grid.size()) return fail(Status::kNonManifold, "face index out of range");
    auto gridNormal = [&](uint32_t a, uint32_t b, uint32_t c, exact::Int128 n[3]) {
      const GridPoint &A = grid[a], &B = grid[b], &C = grid[c];
      exact::Int128 u[3], w[3];
      for (int k = 0; k < 3; ++k) u[k] = B[k] - A[k], w[k] = C[k] - A[k];
      n[0] = u[1] * w[2] - u[2] * w[1];
      n[1] = u[2] * w[0] - u[0] * w[2];
      n[2] = u[0] * w[1] - u[1] * w[0];
    };
    // Snapped orientation against the float one (flat: no snapped orientation at all).
    auto folded = [&](uint32_t a, uint32_t b, uint32_t c, bool* flat) {
      exact::Int128 n[3];
      gridNormal(a, b, c, n);
      const Vec3 &x = mesh.vertices[a], &y = mesh.vertices[b], &z = mesh.vertices[c];
      double p[3] = {y[0] - x[0], y[1] - x[1], y[2] - x[2]};
      double q[3] = {z[0] - x[0], z[1] - x[1], z[2] - x[2]};
      double m[3] = {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2],
                     p[0] * q[1] - p[1] * q[0]};
      double dot = double(n[0]) * m[0] + double(n[1]) * m[1] + double(n[2]) * m[2];
      *flat = n[0] == 0 && n[1] == 0 && n[2] == 0;
      return !*flat && !(dot > 0);
    };
    FlatMap64<uint32_t> byEdge(3 * meshFaces.size());  // directed edge of a triangle → triangle
    std::vector<uint32_t> touched(meshFaces.size(), UINT32_MAX);  // pass that last changed it
    int currentPass = 0;
    auto OpposedNeighbour = [&](uint32_t t, uint32_t a, uint32_t b, uint32_t c) {
      exact::Int128 n[3];
      gridNormal(a, b, c, n);  // |n_i| < 2^53: products below < 2^107
      const uint32_t v[3] = {a, b, c};
      for (int k = 0; k < 3; ++k) {
        const uint32_t* it = byEdge.Find(uint64_t(v[(k + 1) % 3]) << 32 | v[k]);
        if (!it || *it == t || touched[*it] == uint32_t(currentPass)) continue;
        const auto& g = meshFaces[*it];
        exact::Int128 m[3];
        gridNormal(rep.Find(g[0]), rep.Find(g[1]), rep.Find(g[2]), m);
        bool parallel =
            n[1] * m[2] == n[2] * m[1] && n[2] * m[0] == n[0] * m[2] && n[0] * m[1] == n[1] * m[0];
        exact::Int128 dot = n[0] * m[0] + n[1] * m[1] + n[2] * m[2];
        if (!parallel || dot >= 0) continue;
        double ln = 0, lm = 0;
        for (int i = 0; i < 3; ++i)
          ln += double(n[i]) * double(n[i]), lm += double(m[i]) * double(m[i]);
        if (ln < lm) return true;
      }
      return false;
    };
    auto len2 = [&](uint32_t i, uint32_t j) {
      double s = 0;
      for (int k = 0; k < 3; ++k)
        s += double(grid[i][k] - grid[j][k]) * double(grid[i][k] - grid[j][k]);
      return s;
    };
    constexpr double kNeedleEdge2 = 12;  // (2 * sqrt(3))^2 grid units: two snap displacements
    for (int pass = 0; pass < kMaxSnapRepairPasses; ++pass) {
      bool changed = false;
      currentPass = pass;
      byEdge.Clear();
      for (uint32_t t = 0; t < meshFaces.size(); ++t) {
        auto& f = meshFaces[t];
        if (f.size() != 3) continue;
        for (uint32_t& i : f) i = rep.Find(i);
        for (int k = 0; k < 3; ++k) byEdge[uint64_t(f[k]) << 32 | f[(k + 1) % 3]] = t;
      }
      for (uint32_t t = 0; t < meshFaces.size(); ++t) {
        auto& f = meshFaces[t];
        if (f.size() != 3 || touched[t] == uint32_t(pass)) continue;
        uint32_t a = rep.Find(f[0]), b = rep.Find(f[1]), c = rep.Find(f[2]);
        if (a == b || b == c || c == a) continue;
        bool flat;
        double ab = len2(a, b), bc = len2(b, c), ca = len2(c, a);
        double shortest = std::min({ab, bc, ca});
        // Folded: against its own float orientation, or (when the float triangle was a sliver
        // already turned over by rounding) exactly coplanar with a larger neighbour that faces
        // the other way — never so in a closed, consistently oriented surface.
        if (!folded(a, b, c, &flat) && (flat || !OpposedNeighbour(t, a, b, c))) continue;
        if (shortest > kNeedleEdge2) {
          // A cap: long edge p → q, apex r; the neighbour (q, p, s) becomes (p, s, r), (r, s, q).
          uint32_t p = a, q = b, r = c;
          if (bc >= ab && bc >= ca)
            p = b, q = c, r = a;
          else if (ca >= ab && ca >= bc)
            p = c, q = a, r = b;
          const uint32_t* it = byEdge.Find(uint64_t(q) << 32 | p);
          if (it && *it != t && touched[*it] != uint32_t(pass)) {
            const uint32_t other = *it;
            auto& g = meshFaces[other];
            uint32_t sv = UINT32_MAX;
            for (int k = 0; k < 3; ++k)
              if (rep.Find(g[k]) != p && rep.Find(g[k]) != q) sv = rep.Find(g[k]);
            if (sv != UINT32_MAX && sv != r && !byEdge.Contains(uint64_t(r) << 32 | sv) &&
                !byEdge.Contains(uint64_t(sv) << 32 | r)) {
              f = {p, sv, r};
              g = {r, sv, q};
              touched[t] = touched[other] = uint32_t(pass);
              changed = snapChanged = true;
              continue;
            }
          }
        }
        // A needle: collapse the shortest edge. A cap that cannot flip stays folded (collapsing
        // its long edges would move a vertex far: 0.33 units in a measured case); the build
        // below sees its faces disagree with the tree and labels the cells by the surface.
        if (shortest > kNeedleEdge2) {
          snapChanged = true;
          continue;
        }
        if (ab <= bc && ab <= ca)
          rep.Join(b, a);
        else if (bc <= ca)
          rep.Join(c, b);
        else
          rep.Join(a, c);
        touched[t] = uint32_t(pass);
        changed = snapChanged = true;
      }
      if (!changed) break;
    }
    for (auto& f : meshFaces)
      for (uint32_t& i : f) i = rep.Find(i);
    for (size_t i = 0; i < grid.size(); ++i) grid[i] = grid[rep.Find(uint32_t(i))];
  }
  // Faces → convex planar polygons (or triangles), on grid vertex ids.
  struct Face {
    std::vector<VertexId> v;
  };
  std::vector<Face> faces;
  faces.reserve(meshFaces.size());
  std::vector<VertexId> ids;  // one face's, reused
  std::vector<GridPoint> pts;
  for (const auto& f : meshFaces) {
    ids.clear();
    pts.clear();
    for (uint32_t i : f) {
      VertexId id = core.verts.AddGrid(grid[i]);
      if (!ids.empty() && ids.back() == id) {
        snapChanged = true;
        continue;
      }
      ids.push_back(id);
      pts.push_back(grid[i]);
    }
    while (ids.size() > 1 && ids.front() == ids.back()) ids.pop_back(), pts.pop_back();
    if (ids.size() < 3) {
      snapChanged = true;
      continue;
    }
    bool convexPlanar = false;
    if (ids.size() > 3) {
      HalfSpace h;
      size_t k = 2;
      while (k < pts.size() && !core.planes.FromPoints(pts[0], pts[1], pts[k], &h)) ++k;
      if (k < pts.size()) {
        convexPlanar = true;
        for (const auto& p : pts)
          if (core.planes.SideOfGrid(h, p) != 0) convexPlanar = false;
        const Plane& P = core.planes.Get(PlaneOf(h));
        int drop = 0;
        for (int a = 1; a < 3; ++a)
          if (std::llabs(P.n[a]) > std::llabs(P.n[drop])) drop = a;
        bool flipped = (P.n[drop] < 0) != IsFlipped(h);
        int positive = 0;
        for (size_t i = 0; convexPlanar && i < pts.size(); ++i) {
          int o = Orient2(pts[(i + pts.size() - 1) % pts.size()], pts[i], pts[(i + 1) % pts.size()],
                          drop, flipped);
          if (o < 0) convexPlanar = false;
          positive += o > 0;
        }
        if (positive < 3) convexPlanar = false;
      }
    }
    if (ids.size() == 3 || convexPlanar) {
      faces.push_back({ids});
    } else {
      std::vector<std::array<VertexId, 3>> tris;
      EarClip(pts, ids, &tris);
      for (auto& t : tris) faces.push_back({{t[0], t[1], t[2]}});
    }
  }
  // Closedness: every directed edge is matched by as many reverse uses.
  FlatMap64<std::array<int, 2>> balance(3 * faces.size());  // direction balance, total uses
  for (const Face& f : faces)
    for (size_t i = 0; i < f.v.size(); ++i) {
      VertexId a = f.v[i], b = f.v[(i + 1) % f.v.size()];
      auto& e = balance[a < b ? uint64_t(a) << 32 | b : uint64_t(b) << 32 | a];
      e[0] += a < b ? 1 : -1;
      ++e[1];
    }
  size_t open = 0, odd = 0, shared = 0;  // shared: edges in more than two faces
  balance.ForEach([&](uint64_t, const std::array<int, 2>& c) {
    open += c[0] != 0, odd += c[1] % 2, shared += c[1] > 2;
  });
  if (open && !odd)  // every edge has a partner, but some run the same way: a face turned over
    return fail(Status::kOpenMesh, "mesh faces are not consistently oriented (" +
                                       std::to_string(open) +
                                       " edges used twice in one direction)");
  if (open)
    return fail(Status::kOpenMesh,
                "mesh is not closed (" + std::to_string(open) + " unmatched edges)");
  DropFlatComponents(core, &faces);
  // Taken as a self-intersecting mesh. (A repeated face's edges are in four faces or more:
  // meshes without such edges, nearly all, skip the search.)
  const bool repeated = shared > 0 && HasRepeatedFaces(faces);
  if (faces.empty()) {  // every piece enclosed nothing on the grid: the empty solid
    *out = Solid();
    impl_->stats.secondsBuild += Now() - t0;
    return Status::kOk;
  }
  // Polygons with support and edge planes.
  std::vector<std::vector<VertexId>> faceVerts;
  faceVerts.reserve(faces.size());
  for (Face& f : faces) faceVerts.push_back(std::move(f.v));
  std::vector<Poly> polys = FacePolygons(core, faceVerts, material);
  if (polys.size() != faceVerts.size()) snapChanged = true;  // collinear faces were dropped
  if (polys.empty()) return fail(Status::kEmptyMesh, "mesh has no faces with area");
  Solid s;
  auto boundary = std::make_shared<Solid::Boundary>();
  boundary->bounded = true;
  if (!snapChanged && !repeated) {
    // A clean mesh: its tree is built when first needed (TreeOf), or only in part by a boolean
    // whose result is only meshed.
    boundary->faces = std::move(polys);
    boundary->SetBox(core);
    auto pending = std::make_shared<Solid::Pending>();
    pending->kind = Solid::Pending::Kind::kBuild;
    pending->boundary = boundary;
    s.pending_ = std::move(pending);
    s.boundary_ = std::move(boundary);
    *out = s;
    impl_->stats.secondsBuild += Now() - t0;
    return Status::kOk;
  }
  boundary->faces = polys;
  s.root_ = BuildBsp(core, std::move(polys), impl_->options.heuristic, impl_->options.seed);
  auto matches = [&] {
    return !repeated && CentroidsMatchTree(core, boundary->faces, s.root_) &&
           BoundaryMatchesTree(core, boundary->faces, s.root_);
  };
  bool ok = matches();
  if (!ok) {
    // Snapping crumpled faces across each other's planes. Build again, consuming the pieces
    // within kSplinterSteps of a face plane at its node: split on later, they label large
    // cells wrongly (a slab through the whole model, measured).
    s.root_ = BuildBsp(core, boundary->faces, impl_->options.heuristic, impl_->options.seed,
                       kSplinterSteps);
    ok = matches();
    if (!ok) {
      // The faces still disagree with the tree, so the tree's own boundary will be used, and
      // which cells its leaves call IN depends on the build's choices (a folded sliver's plane
      // can label a large cell). Label each cell by the snapped surface's winding number
      // instead: wrong then only in cells inside the folds themselves. (Before, up to 4 more
      // builds were tried, keeping the one nearest the file's volume: every model measured
      // came out the same or better with one build labelled this way, at a fraction of the
      // cost: `bspcsg diff` of a 55k-triangle float STL with itself took 68 s, now 23 s.)
      std::vector<WindingOracle::Tri> tris;
      GridTriangles(core, boundary->faces, &tris);  // imported: every vertex is a grid point
      s.root_ = RelabelCells(core, s.root_, impl_->lo, impl_->hi, WindingOracle(std::move(tris)));
    }
  }
  if (!ok) {
    // The mesh self-intersects once snapped: the tree is still a solid, but the faces are not
    // its boundary. Booleans need them to be: take the tree's own. (A clean mesh gets the
    // cheaper check of one point per face, in BuildChecked.)
    boundary->faces = ExtractBoundary(core, s.root_, boundary->faces);
    ++impl_->stats.boundaryFallbacks;
  }
  boundary->SetBox(core);
  s.boundary_ = std::move(boundary);
  *out = s;
  impl_->stats.secondsBuild += Now() - t0;
  return Status::kOk;
}

namespace {
// An axis plane x_k = c (integer c) with box A strictly on one side and box B strictly on the
// other, both by more than the margin (so the exact points are too); the widest gap wins.
bool SeparatingPlane(const double loA[3], const double hiA[3], const double loB[3],
                     const double hiB[3], int* axis, int64_t* c, bool* aBelow) {
  double best = 0;
  for (int k = 0; k < 3; ++k)
    for (int below = 0; below < 2; ++below) {
      double gapLo = below ? hiA[k] : hiB[k], gapHi = below ? loB[k] : loA[k];
      double mid = std::round((gapLo + gapHi) / 2);
      if (!(mid - kBoxMargin > gapLo && mid + kBoxMargin < gapHi)) continue;
      if (gapHi - gapLo <= best) continue;
      best = gapHi - gapLo, *axis = k, *c = int64_t(mid), *aBelow = below;
    }
  return best > 0;
}

// Merge of A and B where their boxes overlap, with the slabs outside the overlap box O taken
// whole from the solid present there. O = [max(lo), min(hi)] per axis, widened to integers by
// a margin: in the slab x_k < O.lo_k the solid with the larger lo_k is absent (all of its
// points lie at x_k > O.lo_k), so the result there is op(A, OUT) or op(OUT, B): A or B itself
// or OUT for the four ops. Only inside O does the merge run, its region starting as the box
// O, so neither tree is copied into the other's empty space far from the overlap (a row of
// overlapping parts cost a merge over every cell of the other half's outside before).
// O = [max(lo), min(hi)] per axis, widened to integers by a margin and kept within the
// kernel's bounds; false when the boxes (nearly) miss each other on an axis.
bool OverlapBox(const int64_t kLo[3], const int64_t kHi[3], const double loA[3],
                const double hiA[3], const double loB[3], const double hiB[3], int64_t lo[3],
                int64_t hi[3]) {
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::max(kLo[k], int64_t(std::floor(std::max(loA[k], loB[k]) - kBoxMargin)));
    hi[k] = std::min(kHi[k], int64_t(std::ceil(std::min(hiA[k], hiB[k]) + kBoxMargin)));
    if (hi[k] - lo[k] < 2) return false;
  }
  return true;
}

NodeId MergeInOverlap(Core& core, const int64_t kLo[3], const int64_t kHi[3], OpTable t, NodeId a,
                      NodeId b, const double loA[3], const double hiA[3], const double loB[3],
                      const double hiB[3], KernelStats* stats) {
  int64_t lo[3], hi[3];
  if (!OverlapBox(kLo, kHi, loA, hiA, loB, hiB, lo, hi))  // (nearly) apart: plain
    return MergeTrees(core, a, b, t, stats, nullptr, nullptr, Copies::kShare);
  std::array<HalfSpace, 6> box;
  double center[3];
  BoxPlanes(core.planes, lo, hi, &box, center);
  // The result where A (or B) is absent: a leaf, the other solid, or its complement.
  auto without = [&](bool aAbsent) {
    NodeId x = aAbsent ? b : a;
    NodeId r0 = Apply(t, kOut, kOut);
    NodeId r1 = aAbsent ? Apply(t, kOut, kIn) : Apply(t, kIn, kOut);
    if (r0 == r1) return r0;
    return r1 == kIn ? x : ComplementTree(core, x);
  };
  NodeId r = MergeTrees(core, a, b, t, stats, &box, center, Copies::kShare);
  for (int k = 2; k >= 0; --k) {
    // Innermost first: x_k <= hi_k, then x_k >= lo_k around it.
    // Beyond O's upper face the solid with the lower top is absent; below O, the higher bottom.
    if (hi[k] < kHi[k]) r = core.nodes.MakeNode(box[2 * k], r, without(hiA[k] <= hiB[k]));
    if (lo[k] > kLo[k]) r = core.nodes.MakeNode(box[2 * k + 1], r, without(loA[k] >= loB[k]));
  }
  return r;
}
}  // namespace

namespace {
bool HasBox(const Solid::Boundary* b) { return b && b->bounded && b->boxed; }

// The tree of a mesh solid's faces, checked against them: one point per face must lie between
// OUT in front and IN behind. Where it does not (the mesh self-intersects), the faces are
// replaced in place by the tree's own boundary.
NodeId BuildChecked(Kernel::Impl& k, Solid::Boundary* boundary) {
  double t0 = Now();
  Core& core = k.core;
  NodeId root = BuildBsp(core, boundary->faces, k.options.heuristic, k.options.seed);
  if (!CentroidsMatchTree(core, boundary->faces, root)) {
    // The faces cross each other: the solid is where they wind positively around (the union
    // of overlapping shells), not what the cells' last faces happen to say.
    std::vector<WindingOracle::Tri> tris;
    if (GridTriangles(core, boundary->faces, &tris))
      root = RelabelCells(core, root, k.lo, k.hi, WindingOracle(std::move(tris)));
    boundary->faces = ExtractBoundary(core, root, boundary->faces);
    boundary->SetBox(core);
    ++k.stats.boundaryFallbacks;
  }
  k.stats.secondsBuild += Now() - t0;
  return root;
}

// A tree of the solid with boundary `faces` inside the box lo..hi only (OUT outside it): the
// six box planes on top, then the autopartition of the faces' pieces inside the box, built on
// demand as the other operand's boundary is clipped against it. That boundary lies in the box
// where it meets this solid, so it is clipped exactly as against the whole tree. None when no
// face reaches into the box (the box is then all inside or all outside: only the whole tree
// knows).
std::unique_ptr<LazyBsp> TreeInBox(Kernel::Impl& k, const std::vector<Poly>& faces,
                                   const int64_t lo[3], const int64_t hi[3], NodeId* root,
                                   BoxedTree* boxed) {
  Core& core = k.core;
  std::array<HalfSpace, 6> box;
  double center[3];
  BoxPlanes(core.planes, lo, hi, &box, center);
  std::vector<Poly> pieces;
  Poly piece, back, front;
  for (const Poly& f : faces) {
    // A face a grid step clear of the box is skipped (positions within far less than a step
    // of the exact ones), one a step inside it taken whole; the others are cut to it exactly.
    bool apart = false, within = true;
    for (int a = 0; a < 3 && !apart; ++a) {
      double fl = INFINITY, fh = -INFINITY;
      for (VertexId v : f.v) {
        const double x = core.verts.Get(v).x[a];
        fl = std::min(fl, x), fh = std::max(fh, x);
      }
      apart = fh < double(lo[a]) - 1 || fl > double(hi[a]) + 1;
      within = within && fl > double(lo[a]) + 1 && fh < double(hi[a]) - 1;
    }
    if (apart) continue;
    if (within) {
      pieces.push_back(f);
      continue;
    }
    piece = f;
    bool inside = true;
    for (HalfSpace h : box) {  // behind every box plane is inside
      const PolySide side = SplitPoly(piece, h, core.verts, &back, &front);
      if (side == PolySide::kFront) {
        inside = false;
        break;
      }
      if (side == PolySide::kSpanning) std::swap(piece, back);
    }
    if (inside) pieces.push_back(piece);
  }
  if (pieces.empty()) return nullptr;
  auto tree =
      std::make_unique<LazyBsp>(core, std::move(pieces), k.options.heuristic, k.options.seed);
  NodeId r = tree->Root();
  boxed->inner = r;
  for (int a = 0; a < 3; ++a) boxed->lo[a] = lo[a], boxed->hi[a] = hi[a];
  for (int a = 2; a >= 0; --a) {
    r = tree->Wrap(box[2 * a], r, kOut);
    r = tree->Wrap(box[2 * a + 1], r, kOut);
  }
  *root = r;
  return tree;
}
}  // namespace

Solid Kernel::Boolean(Op op, const Solid& a, const Solid& b, ResultTree tree) {
  Core& core = impl_->core;
  using Kind = Solid::Pending::Kind;
  // An operand whose build is pending stays unbuilt when the result is only meshed (below).
  auto unbuilt = [&](const Solid& s) {
    return tree == ResultTree::kOnDemand && Solid::Pending::Unbuilt(s);
  };
  const bool lazyA = unbuilt(a), lazyB = unbuilt(b);
  constexpr NodeId kNotBuilt = ~NodeId(0);  // not a leaf: an unbuilt solid has faces
  const NodeId rootA = lazyA ? kNotBuilt : TreeOf(a), rootB = lazyB ? kNotBuilt : TreeOf(b);
  OpTable t = TableOf(op);
  double t0 = Now();
  Solid r;
  static const std::vector<Poly> kNone;
  const auto& fa = a.boundary_ ? a.boundary_->faces : kNone;
  const auto& fb = b.boundary_ ? b.boundary_->faces : kNone;
  // Operands an axis plane h separates: A ∪ B is the node (h, A, B) with both boundaries as
  // they are, A ∩ B is empty, A − B is A. Exact: each solid's IN set lies strictly on its side.
  int axis = 0;
  int64_t c = 0;
  bool aBelow = true;
  const bool haveBoxes =
      !IsLeaf(rootA) && !IsLeaf(rootB) && HasBox(a.boundary_.get()) && HasBox(b.boundary_.get());
  const double* loA = haveBoxes ? a.boundary_->lo : nullptr;
  const double* hiA = haveBoxes ? a.boundary_->hi : nullptr;
  const double* loB = haveBoxes ? b.boundary_->lo : nullptr;
  const double* hiB = haveBoxes ? b.boundary_->hi : nullptr;
  if (haveBoxes && SeparatingPlane(loA, hiA, loB, hiB, &axis, &c, &aBelow)) {
    ++impl_->stats.separatedBooleans;
    if (op == Op::kDifference) return a;
    auto boundary = std::make_shared<Solid::Boundary>();
    boundary->bounded = true;
    if (op == Op::kIntersection) {
      r.boundary_ = std::move(boundary);
      return r;  // empty
    }
    int64_t n[3] = {0, 0, 0};
    n[axis] = 1;
    HalfSpace h = core.planes.Intern(n, -exact::Int128(c));  // x_axis <= c
    if (lazyA || lazyB) {
      auto pending = std::make_shared<Solid::Pending>();
      pending->kind = Kind::kJoin;
      pending->a = std::make_shared<const Solid>(a), pending->b = std::make_shared<const Solid>(b);
      pending->plane = h, pending->aBelow = aBelow;
      r.pending_ = std::move(pending);
    } else {
      r.root_ = core.nodes.MakeNode(h, aBelow ? rootA : rootB, aBelow ? rootB : rootA);
    }
    boundary->faces.reserve(fa.size() + fb.size());
    boundary->faces.insert(boundary->faces.end(), fa.begin(), fa.end());
    boundary->faces.insert(boundary->faces.end(), fb.begin(), fb.end());
    boundary->boxed = true;  // the two boxes' hull: the faces are both operands' own
    for (int k = 0; k < 3; ++k)
      boundary->lo[k] = std::min(loA[k], loB[k]), boundary->hi[k] = std::max(hiA[k], hiB[k]);
    r.boundary_ = std::move(boundary);
    impl_->stats.secondsMerge += Now() - t0;
    return r;
  }
  // The trees each boundary is clipped against. An unbuilt operand (the result is only meshed)
  // gets a tree of its part inside the boxes' overlap O only: the other boundary meets it
  // nowhere else. Without that tree (no boxes, no face in O, a face that disagrees), both
  // operands are built whole and the boolean starts again.
  NodeId clipA = rootA, clipB = rootB;
  BoxedTree boxedA, boxedB;
  std::unique_ptr<LazyBsp> treeA, treeB;
  int64_t lo[3], hi[3];
  if (lazyA || lazyB) {
    const double t2 = Now();
    bool ok = haveBoxes && OverlapBox(impl_->lo, impl_->hi, loA, hiA, loB, hiB, lo, hi);
    if (ok && lazyA) ok = (treeA = TreeInBox(*impl_, fa, lo, hi, &clipA, &boxedA)) != nullptr;
    if (ok && lazyB) ok = (treeB = TreeInBox(*impl_, fb, lo, hi, &clipB, &boxedB)) != nullptr;
    impl_->stats.secondsBuild += Now() - t2;
    if (!ok) {
      TreeOf(a), TreeOf(b);
      return Boolean(op, a, b, tree);
    }
  }
  auto pending = std::make_shared<Solid::Pending>();
  pending->kind = Kind::kMerge;
  pending->table = t;
  pending->a = std::make_shared<const Solid>(a), pending->b = std::make_shared<const Solid>(b);
  r.pending_ = std::move(pending);
  if (tree == ResultTree::kMerged) r.root_ = TreeOf(r), r.pending_.reset();
  double t1 = Now();
  auto boundary = std::make_shared<Solid::Boundary>();
  // Union, intersection, difference and xor of bounded sets are bounded when A is (and for
  // union and xor B too; intersection needs either).
  bool ba = a.boundary_ && a.boundary_->bounded, bb = b.boundary_ && b.boundary_->bounded;
  boundary->bounded = op == Op::kIntersection ? (ba || bb) : op == Op::kDifference ? ba : ba && bb;
  if (treeB)
    ClipBoundary(core, fa, *treeB, clipB, t, true, &boundary->faces, loB, hiB, &boxedB);
  else
    ClipBoundary(core, fa, clipB, t, true, &boundary->faces, loB, hiB);
  if (treeA)
    ClipBoundary(core, fb, *treeA, clipA, t, false, &boundary->faces, loA, hiA, &boxedA);
  else
    ClipBoundary(core, fb, clipA, t, false, &boundary->faces, loA, hiA);
  // The faces the clipping made the trees stand for must bound them (as FromMesh's check of the
  // whole tree): otherwise a mesh crosses itself where the other boundary met it, and both are
  // built and checked whole.
  if ((treeA && !ConsumedMatchTree(core, *treeA, lo, hi)) ||
      (treeB && !ConsumedMatchTree(core, *treeB, lo, hi))) {
    TreeOf(a), TreeOf(b);
    return Boolean(op, a, b, tree);
  }
  impl_->stats.lazyTrees += (treeA != nullptr) + (treeB != nullptr);
  boundary->SetBox(core);
  impl_->stats.fragments += boundary->faces.size();
  r.boundary_ = std::move(boundary);
  impl_->stats.secondsBoundary += Now() - t1;
  return r;
}

Solid Kernel::BooleanN(Op op, const std::vector<Solid>& operands) {
  using Kind = Solid::Pending::Kind;
  const OpTable t = TableOf(op);
  // The tree of the result, on demand: balanced pairs of pending merges (nothing done now).
  auto pendingTree = [&](std::vector<Solid> v) {
    while (v.size() > 1) {
      std::vector<Solid> next;
      for (size_t i = 0; i + 1 < v.size(); i += 2) {
        Solid r;
        auto p = std::make_shared<Solid::Pending>();
        p->kind = Kind::kMerge, p->table = t;
        p->a = std::make_shared<const Solid>(v[i]), p->b = std::make_shared<const Solid>(v[i + 1]);
        r.pending_ = std::move(p);
        next.push_back(std::move(r));
      }
      if (v.size() % 2) next.push_back(v.back());
      v.swap(next);
    }
    return v.empty() ? Solid() : v[0];
  };
  auto pairs = [&] {  // balanced pairs of Boolean, the last one on demand
    std::vector<Solid> v = operands;
    while (v.size() > 1) {
      std::vector<Solid> next;
      for (size_t i = 0; i + 1 < v.size(); i += 2)
        next.push_back(Boolean(op, v[i], v[i + 1],
                               v.size() == 2 ? ResultTree::kOnDemand : ResultTree::kMerged));
      if (v.size() % 2) next.push_back(v.back());
      v.swap(next);
    }
    return v.empty() ? Solid() : v[0];
  };
  bool usable = (op == Op::kUnion || op == Op::kIntersection) && operands.size() > 2 &&
                operands.size() <= Kernel::kMaxNaryOperands;
  for (const Solid& s : operands)
    usable = usable && HasBox(s.boundary_.get()) && !s.boundary_->faces.empty();
  if (!usable) return pairs();
  Core& core = impl_->core;
  const double t0 = Now();
  const size_t n = operands.size();
  // Each operand's tree: built already, or built on demand over all its faces.
  std::vector<std::unique_ptr<LazyBsp>> lazy(n);
  std::vector<NodeId> roots(n);
  for (size_t i = 0; i < n; ++i) {
    const Solid& s = operands[i];
    if (Solid::Pending::Unbuilt(s)) {
      lazy[i] = std::make_unique<LazyBsp>(core, s.boundary_->faces, impl_->options.heuristic,
                                          impl_->options.seed);
      roots[i] = lazy[i]->Root();
    } else {
      roots[i] = TreeOf(s);
    }
  }
  impl_->stats.secondsBuild += Now() - t0;
  const double t1 = Now();
  auto boundary = std::make_shared<Solid::Boundary>();
  boundary->bounded = true;
  auto overlap = [&](size_t i, size_t j) {
    const Solid::Boundary &A = *operands[i].boundary_, &B = *operands[j].boundary_;
    for (int k = 0; k < 3; ++k)
      if (A.hi[k] < B.lo[k] - kBoxMargin || A.lo[k] > B.hi[k] + kBoxMargin) return false;
    return true;
  };
  // The volume of two operands' boxes' overlap (0: apart).
  auto shared = [&](size_t i, size_t j) {
    const Solid::Boundary &A = *operands[i].boundary_, &B = *operands[j].boundary_;
    double v = 1;
    for (int k = 0; k < 3; ++k)
      v *= std::max(0.0, std::min(A.hi[k], B.hi[k]) - std::max(A.lo[k], B.lo[k]));
    return v;
  };
  std::vector<Poly> frags, next;
  std::vector<size_t> order;
  for (size_t i = 0; i < n; ++i) {
    frags = operands[i].boundary_->faces;
    // Against every other operand in turn, those whose boxes share the most with S_i's first
    // (they drop the most fragments, which then reach no later tree); coincident faces: the
    // lowest operand's is kept (it plays A against the later ones, B against the earlier), as
    // in a chain of booleans.
    order.clear();
    for (size_t j = 0; j < n; ++j)
      if (j != i) order.push_back(j);
    std::vector<double> vol(n, 0);
    for (size_t j : order) vol[j] = shared(i, j);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t x, size_t y) { return vol[x] > vol[y]; });
    for (size_t j : order) {
      if (frags.empty()) break;
      if (!overlap(i, j)) {
        if (op == Op::kIntersection) frags.clear();  // nothing of S_i lies in S_j
        continue;
      }
      next.clear();
      const double *lo = operands[j].boundary_->lo, *hi = operands[j].boundary_->hi;
      if (lazy[j])
        ClipBoundary(core, frags, *lazy[j], roots[j], t, i < j, &next, lo, hi, nullptr);
      else
        ClipBoundary(core, frags, roots[j], t, i < j, &next, lo, hi);
      frags.swap(next);
    }
    boundary->faces.insert(boundary->faces.end(), frags.begin(), frags.end());
  }
  // The faces the expanded nodes stand for must bound their trees (else: pairs, built whole).
  for (size_t i = 0; i < n; ++i)
    if (lazy[i] && !ConsumedMatchTree(core, *lazy[i], nullptr, nullptr)) {
      for (const Solid& s : operands) TreeOf(s);
      return pairs();
    }
  for (size_t i = 0; i < n; ++i) impl_->stats.lazyTrees += lazy[i] != nullptr;
  boundary->SetBox(core);
  impl_->stats.fragments += boundary->faces.size();
  Solid r = pendingTree(operands);
  r.boundary_ = std::move(boundary);
  impl_->stats.secondsBoundary += Now() - t1;
  return r;
}

uint32_t Kernel::TreeOf(const Solid& s) const {
  if (!s.pending_) return s.root_;
  Solid::Pending& p = *s.pending_;
  if (p.done) return p.root;
  using Kind = Solid::Pending::Kind;
  if (p.kind == Kind::kBuild) {
    p.root = BuildChecked(*impl_, p.boundary.get());
    p.boundary.reset();
  } else {
    const NodeId a = TreeOf(*p.a), b = TreeOf(*p.b);  // may replace their faces (and boxes)
    double t0 = Now();
    Core& core = impl_->core;
    if (p.kind == Kind::kJoin) {
      p.root = core.nodes.MakeNode(p.plane, p.aBelow ? a : b, p.aBelow ? b : a);
    } else {
      const Solid::Boundary *ba = p.a->boundary_.get(), *bb = p.b->boundary_.get();
      p.root =
          !IsLeaf(a) && !IsLeaf(b) && HasBox(ba) && HasBox(bb)
              ? MergeInOverlap(core, impl_->lo, impl_->hi, p.table, a, b, ba->lo, ba->hi, bb->lo,
                               bb->hi, &impl_->stats)
              : MergeTrees(core, a, b, p.table, &impl_->stats, nullptr, nullptr, Copies::kShare);
    }
    p.a.reset(), p.b.reset();
    impl_->stats.secondsMerge += Now() - t0;
  }
  p.done = true;
  return p.root;
}

Solid Kernel::Complement(const Solid& a) {
  Solid r;
  r.root_ = ComplementTree(impl_->core, TreeOf(a));
  auto boundary = std::make_shared<Solid::Boundary>();
  if (a.boundary_) boundary->faces = a.boundary_->faces;
  for (Poly& p : boundary->faces) FlipPoly(&p);
  r.boundary_ = std::move(boundary);
  return r;
}

namespace {
// The image of a solid of core `a` in core `b` under an exact map of space that sends planes to
// planes and grid points to grid points: x -> P x + t with P a signed axis permutation (the
// identity for Import). Planes, vertices and nodes are re-interned, so the copy is collapsed and
// shares everything it can with what `b` already holds. Returns false when an image plane or
// point leaves the grid's bit budget or bounds.
struct AxisMap {
  std::array<int, 3> axis{0, 1, 2}, sign{1, 1, 1};
  GridPoint t{0, 0, 0};
  bool Reflects() const {
    int parity = (axis[0] > axis[1]) + (axis[0] > axis[2]) + (axis[1] > axis[2]);
    return sign[0] * sign[1] * sign[2] * (parity % 2 ? -1 : 1) < 0;
  }
};
constexpr exact::Int128 kMaxOffset = exact::Int128(3) << 78;  // |d| budget of exact.h

bool CopySolid(const Core& a, Core& b, const AxisMap& m, const int64_t lo[3], const int64_t hi[3],
               NodeId root, const std::vector<Poly>* faces, NodeId* outRoot,
               std::vector<Poly>* outFaces) {
  std::vector<uint32_t> planeMap(a.planes.Size(), UINT32_MAX);  // source plane → half-space
  bool ok = true;
  auto plane = [&](uint32_t p) {
    if (planeMap[p] == UINT32_MAX) {
      const Plane& P = a.planes.Get(p);
      int64_t n[3];
      exact::Int128 d = P.d;
      for (int i = 0; i < 3; ++i) {
        n[i] = m.sign[i] * P.n[m.axis[i]];
        d -= exact::Int128(n[i]) * m.t[i];
      }
      if (d > kMaxOffset || d < -kMaxOffset) ok = false, d = 0;
      planeMap[p] = b.planes.Intern(n, d);
    }
    return planeMap[p];
  };
  auto half = [&](HalfSpace h) { return plane(PlaneOf(h)) ^ (h & 1u); };
  FlatMap64<NodeId> nodeMap;
  std::vector<std::pair<NodeId, bool>> stack{{root, false}};  // post-order: trees can be deep
  while (!stack.empty() && ok) {
    auto [n, expanded] = stack.back();
    stack.pop_back();
    if (IsLeaf(n) || nodeMap.Contains(n)) continue;
    const Node& N = a.nodes.Get(n);
    if (!expanded) {
      stack.push_back({n, true});
      stack.push_back({N.below, false});
      stack.push_back({N.above, false});
      continue;
    }
    auto get = [&](NodeId c) { return IsLeaf(c) ? c : *nodeMap.Find(c); };
    NodeId made = b.nodes.MakeNode(plane(N.plane), get(N.below), get(N.above));
    nodeMap[n] = made;
  }
  if (!ok) return false;
  *outRoot = IsLeaf(root) ? root : *nodeMap.Find(root);
  if (!faces) return true;
  FlatMap64<VertexId> vertMap;
  auto vert = [&](VertexId v) {
    if (const VertexId* it = vertMap.Find(v)) return *it;
    const Vertex& V = a.verts.Get(v);
    VertexId r;
    if (V.isGrid) {
      GridPoint g;
      for (int i = 0; i < 3; ++i) {
        g[i] = m.sign[i] * V.grid[m.axis[i]] + m.t[i];
        if (g[i] < lo[i] || g[i] > hi[i]) ok = false;
      }
      r = b.verts.AddGrid(g);
    } else {
      for (int i = 0; i < 3; ++i) {  // approximate position: a bounds check, not a decision
        double x = m.sign[i] * V.x[m.axis[i]] + double(m.t[i]);
        if (x < double(lo[i]) - 1 || x > double(hi[i]) + 1) ok = false;
      }
      uint32_t p0 = V.planes[0], p1 = V.planes[1], p2 = V.planes[2];  // V dies on a regrow
      r = b.verts.AddIntersection(PlaneOf(plane(p0)), PlaneOf(plane(p1)), PlaneOf(plane(p2)));
    }
    vertMap[v] = r;
    return r;
  };
  bool reflect = m.Reflects();
  outFaces->reserve(outFaces->size() + faces->size());
  for (const Poly& p : *faces) {
    Poly q;
    q.support = half(p.support);
    q.tag = p.tag;
    size_t k = p.v.size();
    q.v.resize(k);
    q.e.resize(k);
    for (size_t i = 0; i < k; ++i) {
      if (!reflect) {
        q.v[i] = vert(p.v[i]);
        q.e[i] = half(p.e[i]);
      } else {  // a mirror turns the cycle around: v'[j] = v[k-1-j], edge (v'[j], v'[j+1]) =
                // e[k-2-j]
        q.v[i] = vert(p.v[k - 1 - i]);
        q.e[i] = half(p.e[(2 * k - 2 - i) % k]);
      }
    }
    outFaces->push_back(std::move(q));
  }
  return ok;
}
}  // namespace

bool Kernel::Import(const Kernel& from, const Solid& s, Solid* out, bool shared) {
  const Impl& src = *from.impl_;
  Impl& dst = *impl_;
  for (int k = 0; k < 3; ++k)
    if (src.lo[k] != dst.lo[k] || src.hi[k] != dst.hi[k]) return false;
  if (src.exponent != dst.exponent) return false;
  using Kind = Solid::Pending::Kind;
  const bool unbuilt = !shared && Solid::Pending::Unbuilt(s);
  Solid r;
  auto boundary = std::make_shared<Solid::Boundary>();
  if (!CopySolid(src.core, dst.core, AxisMap{}, dst.lo, dst.hi, unbuilt ? kOut : from.TreeOf(s),
                 s.boundary_ ? &s.boundary_->faces : nullptr, &r.root_, &boundary->faces))
    return false;
  boundary->bounded = s.boundary_ && s.boundary_->bounded;
  boundary->SetBox(impl_->core);
  if (unbuilt) {  // as FromMesh leaves a clean mesh: built when first needed
    auto pending = std::make_shared<Solid::Pending>();
    pending->kind = Kind::kBuild;
    pending->boundary = boundary;
    r.pending_ = std::move(pending);
  }
  r.boundary_ = std::move(boundary);
  *out = std::move(r);
  return true;
}

bool Kernel::Transform(const Solid& s, const std::array<int, 3>& axis,
                       const std::array<int, 3>& sign, const std::array<int64_t, 3>& offset,
                       Solid* out) {
  AxisMap m;
  m.axis = axis;
  m.sign = sign;
  m.t = offset;
  bool seen[3] = {false, false, false};
  for (int i = 0; i < 3; ++i) {
    if (axis[i] < 0 || axis[i] > 2 || seen[axis[i]] || (sign[i] != 1 && sign[i] != -1))
      return false;
    seen[axis[i]] = true;
  }
  Impl& k = *impl_;
  Solid r;
  auto boundary = std::make_shared<Solid::Boundary>();
  // Source and destination are one core: CopySolid reads the source tables while interning
  // into them, so it works on a snapshot of the sizes it maps (new ids are only appended).
  if (!CopySolid(k.core, k.core, m, k.lo, k.hi, TreeOf(s),
                 s.boundary_ ? &s.boundary_->faces : nullptr, &r.root_, &boundary->faces))
    return false;
  boundary->bounded = s.boundary_ && s.boundary_->bounded;
  boundary->SetBox(impl_->core);
  r.boundary_ = std::move(boundary);
  *out = std::move(r);
  return true;
}

TriMesh Kernel::ToMesh(const Solid& s) {
  double t0 = Now();
  TriMesh m;
  if (!s.pending_ && s.root_ == kOut) return m;  // empty, whatever fragments a boolean left
  // A mesh solid meshed as it is: its faces are checked against its tree first (and replaced
  // by the tree's own boundary where the mesh self-intersects).
  if (s.pending_ && s.pending_->kind == Solid::Pending::Kind::kBuild) TreeOf(s);
  if (s.boundary_) m = AssembleMesh(impl_->core, s.boundary_->faces, impl_->step);
  // A tree left pending is merged only here, when its boundary does not close.
  const bool closed = CheckEdges(m).ClosedManifold();
  NodeId root = s.pending_ && closed ? kIn : TreeOf(s);
  if (root == kOut) {
    impl_->stats.secondsMesh += Now() - t0;
    return TriMesh();  // empty, whatever fragments the boolean left
  }
  if (!IsLeaf(root) && !closed) {
    // The incremental boundary did not close (a self-intersecting snapped input): take the
    // boundary of the tree itself, which always does.
    static const std::vector<Poly> kNone;
    std::vector<Poly> faces =
        ExtractBoundary(impl_->core, root, s.boundary_ ? s.boundary_->faces : kNone);
    TriMesh x = AssembleMesh(impl_->core, faces, impl_->step);
    ++impl_->stats.boundaryFallbacks;
    if (CheckEdges(x).ClosedManifold()) m = std::move(x);
  }
  impl_->stats.secondsMesh += Now() - t0;
  return m;
}

namespace {
int SideOfDouble(const Core& core, HalfSpace h, const double x[3]) {
  double err, v = core.planes.EvalFloat(h, x, &err);
  if (v > err) return 1;
  if (v < -err) return -1;
  // Exact: x = X / 2^k with integers X (k chosen so every coordinate is an integer).
  int k = 0;
  for (int i = 0; i < 3; ++i) {
    if (x[i] == 0) continue;
    int ex;
    std::frexp(x[i], &ex);
    k = std::max(k, 53 - ex);
  }
  k = std::min(k, 120);
  const Plane& P = core.planes.Get(PlaneOf(h));
  exact::Int256 acc = exact::Wide(P.d) << k;
  for (int i = 0; i < 3; ++i) {
    double scaled = std::ldexp(x[i], k);
    exact::Int256 X = exact::Int256(int64_t(0));
    // scaled is an integer below 2^(25 + 120); split into two 64-bit halves.
    double hiPart = std::floor(std::ldexp(scaled, -64));
    double loPart = scaled - std::ldexp(hiPart, 64);
    X = exact::Int256(int64_t(hiPart));
    X <<= 64;
    X += exact::Int256(int64_t(std::llround(loPart)));
    acc += X * exact::Int256(P.n[i]);
  }
  int s = acc.sign();
  return IsFlipped(h) ? -s : s;
}

// Point membership where the point may lie on node planes. Merges share subtrees whose nodes
// are not pruned to their cells, so a plane through the point can have a side that is empty
// near it: only sides that meet the point's neighbourhood within the path are followed.
// Near x the path is the cone of directions d with v·d < 0 for the normals v (oriented to the
// side kept) of the path's planes through x; a side w of a further plane through x meets it
// unless 0 is a positive combination of w and at most three of them (Gordan; Carathéodory in
// R^3). Exact: normals below 2^53 (planes through grid points), so dot products of dot
// products and 3x3 determinants stay below 2^230.
using Dir = std::array<int64_t, 3>;

exact::Int256 DotW(const Dir& a, const Dir& b) {
  return exact::Int256(a[0]) * b[0] + exact::Int256(a[1]) * b[1] + exact::Int256(a[2]) * b[2];
}

bool OpensCone(const std::vector<Dir>& cone, const Dir& w) {
  const size_t k = cone.size();
  auto parallel = [](const Dir& a, const Dir& b) {  // a × b = 0
    return exact::Int128(a[1]) * b[2] == exact::Int128(a[2]) * b[1] &&
           exact::Int128(a[2]) * b[0] == exact::Int128(a[0]) * b[2] &&
           exact::Int128(a[0]) * b[1] == exact::Int128(a[1]) * b[0];
  };
  // (a × b)·(c × e) by Binet–Cauchy.
  auto crossDot = [](const Dir& a, const Dir& b, const Dir& c, const Dir& e) {
    return DotW(a, c) * DotW(b, e) - DotW(a, e) * DotW(b, c);
  };
  auto sameStrictSign = [](std::initializer_list<int> signs) {  // all > 0 or all < 0
    int pos = 0, neg = 0;
    for (int x : signs) pos += x > 0, neg += x < 0;
    return pos == int(signs.size()) || neg == int(signs.size());
  };
  for (size_t i = 0; i < k; ++i) {
    const Dir& a = cone[i];
    if (parallel(w, a) && DotW(w, a).sign() < 0) return false;
    for (size_t j = i + 1; j < k; ++j) {
      const Dir& b = cone[j];
      if (exact::Det3(w.data(), a.data(), b.data()).sign() == 0) {
        // Coplanar: with m a non-zero one of w × a, a × b, b × w, the coefficients of w, a, b in
        // the vanishing combination are (a × b)·m, (b × w)·m, (w × a)·m.
        const Dir* m0 = &w;
        const Dir* m1 = &a;
        if (parallel(w, a)) m0 = &a, m1 = &b;
        if (parallel(*m0, *m1)) m0 = &b, m1 = &w;
        if (parallel(*m0, *m1)) continue;  // all three parallel: the pair test decides
        int s0 = crossDot(a, b, *m0, *m1).sign(), s1 = crossDot(b, w, *m0, *m1).sign(),
            s2 = crossDot(w, a, *m0, *m1).sign();
        if (sameStrictSign({s0, s1, s2})) return false;
        continue;
      }
      for (size_t l = j + 1; l < k; ++l) {
        const Dir& c = cone[l];
        // Σ (-1)^i det(the other three) p_i = 0 for p = (w, a, b, c).
        int s0 = exact::Det3(a.data(), b.data(), c.data()).sign();
        int s1 = -exact::Det3(w.data(), b.data(), c.data()).sign();
        int s2 = exact::Det3(w.data(), a.data(), c.data()).sign();
        int s3 = -exact::Det3(w.data(), a.data(), b.data()).sign();
        if (sameStrictSign({s0, s1, s2, s3})) return false;
      }
    }
  }
  return true;
}

struct Descender {
  const Core& core;
  const double* x;
  std::vector<uint32_t> planes;  // the path's planes through x ...
  std::vector<int8_t> sides;     // ... the side kept (-1 behind, +1 in front) ...
  std::vector<Dir> dirs;         // ... and its outward normal (the cone's constraints)

  Membership Run(NodeId n) {
    const size_t mark = planes.size();
    auto done = [&](Membership m) {
      planes.resize(mark), sides.resize(mark), dirs.resize(mark);
      return m;
    };
    while (!IsLeaf(n)) {
      const Node& N = core.nodes.Get(n);
      const int s = SideOfDouble(core, N.plane << 1, x);
      if (s != 0) {
        n = s < 0 ? N.below : N.above;
        continue;
      }
      size_t i = 0;
      while (i < planes.size() && planes[i] != N.plane) ++i;
      if (i < planes.size()) {  // the path keeps one side of this plane already
        n = sides[i] < 0 ? N.below : N.above;
        continue;
      }
      const int64_t* nn = core.planes.Get(N.plane).n;
      const Dir behind = {nn[0], nn[1], nn[2]}, front = {-nn[0], -nn[1], -nn[2]};
      const bool openBehind = OpensCone(dirs, behind), openFront = OpensCone(dirs, front);
      auto enter = [&](int side, const Dir& d) {
        planes.push_back(N.plane), sides.push_back(int8_t(side)), dirs.push_back(d);
      };
      if (openBehind && openFront) {
        enter(-1, behind);
        const NodeId below = N.below, above = N.above;
        Membership a = Run(below);
        sides.back() = 1, dirs.back() = front;
        Membership b = Run(above);
        return done(a == b ? a : Membership::kOnBoundary);
      }
      // One side only (the cone is non-empty, so some side meets it).
      if (openBehind) enter(-1, behind), n = N.below;
      else enter(1, front), n = N.above;
    }
    return done(n == kIn ? Membership::kInside : Membership::kOutside);
  }
};

}  // namespace

namespace kernel {
Membership ClassifyPoint(const Core& core, NodeId root, const double x[3]) {
  Descender d{core, x, {}, {}, {}};
  return d.Run(root);
}
}  // namespace kernel

Membership Kernel::Classify(const Solid& s, const Vec3& p) const {
  double x[3] = {p[0] / impl_->step, p[1] / impl_->step, p[2] / impl_->step};
  for (int k = 0; k < 3; ++k)
    if (!(x[k] > double(impl_->lo[k]) && x[k] < double(impl_->hi[k]))) return Membership::kOutside;
  return kernel::ClassifyPoint(impl_->core, TreeOf(s), x);
}

Membership Kernel::ClassifyGrid(const Solid& s, const std::array<int64_t, 3>& g) const {
  double x[3] = {double(g[0]), double(g[1]), double(g[2])};
  for (int k = 0; k < 3; ++k)
    if (!(g[k] > impl_->lo[k] && g[k] < impl_->hi[k])) return Membership::kOutside;
  return kernel::ClassifyPoint(impl_->core, TreeOf(s), x);
}

SolidSizes Kernel::Sizes(const Solid& s) const { return TreeSizes(impl_->core, TreeOf(s)); }

namespace kernel {
SolidSizes TreeSizes(const Core& core, NodeId root) {
  // Post-order DP for the uncollapsed size; the distinct count is the memo's size.
  std::unordered_map<NodeId, double> memo;
  std::vector<std::pair<NodeId, bool>> work = {{root, false}};
  while (!work.empty()) {
    auto [n, expanded] = work.back();
    work.pop_back();
    if (memo.count(n)) continue;
    if (IsLeaf(n)) {
      memo[n] = 1;
      continue;
    }
    const Node& N = core.nodes.Get(n);
    if (!expanded) {
      work.push_back({n, true});
      if (!memo.count(N.below)) work.push_back({N.below, false});
      if (!memo.count(N.above)) work.push_back({N.above, false});
    } else {
      memo[n] = 1 + memo[N.below] + memo[N.above];
    }
  }
  SolidSizes r;
  double total = memo[root];
  r.treeSize = total > 1.8e19 ? UINT64_MAX : uint64_t(total);
  r.collapsedSize = memo.size();
  r.height = core.nodes.Height(root);
  return r;
}
}  // namespace kernel

double Kernel::CellVolume(const Solid& s) {
  double v = kernel::CellVolume(impl_->core, TreeOf(s), impl_->lo, impl_->hi);
  return v * impl_->step * impl_->step * impl_->step;
}

}  // namespace bspcsg
