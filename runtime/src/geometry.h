// geometry.h — the interned plane table, the vertex table and the exact predicates on them.
//
// Notation: a *plane* index p names canonical integers (a, b, c, d): gcd-reduced, first
// non-zero of (a, b, c) positive, so equal planes are one index. A *half-space* id h is
// p << 1 | flip; Eval(h, x) = (flip ? -1 : 1) * (n·x + d), and h denotes {x : Eval(h, x) <= 0}
// ("behind" h). For a face, h is its oriented support plane: the solid lies behind it.
// A vertex is a grid point or the intersection of three planes; classification of a vertex
// against a plane is exact (float filter first, then 256-bit integers).
#pragma once
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "exact.h"
#include "pod_vector.h"

namespace bspcsg::kernel {

using HalfSpace = uint32_t;
inline HalfSpace Flip(HalfSpace h) { return h ^ 1u; }
inline uint32_t PlaneOf(HalfSpace h) { return h >> 1; }
inline bool IsFlipped(HalfSpace h) { return h & 1u; }

using GridPoint = std::array<int64_t, 3>;

struct Plane {
  int64_t n[3];
  exact::Int128 d;
  double fn[3], fd;   // the same numbers as doubles (n exact, d rounded)
  double un[3], ud;   // unit-normal form, for the float LP only
};

class PlaneTable {
 public:
  // Interns the plane through three grid points (counter-clockwise: normal by right hand).
  // Returns false for collinear points.
  bool FromPoints(const GridPoint& a, const GridPoint& b, const GridPoint& c, HalfSpace* out);
  // Interns n·x + d = 0 (oriented: the half-space is n·x + d <= 0). n must be non-zero.
  HalfSpace Intern(const int64_t n[3], exact::Int128 d);
  const Plane& Get(uint32_t p) const { return planes_[p]; }
  size_t Size() const { return planes_.size(); }

  // Sign of Eval(h, g) for a grid point: float filter (EvalFloat's bound; grid coordinates
  // are exact doubles), else exact in 128 bits.
  int SideOfGrid(HalfSpace h, const GridPoint& g) const {
    const Plane& P = planes_[PlaneOf(h)];
    {
      const double x[3] = {double(g[0]), double(g[1]), double(g[2])};
      double err, f = EvalFloat(h, x, &err);
      if (f > err) return 1;
      if (f < -err) return -1;
    }
    exact::Int128 v = exact::Int128(P.n[0]) * g[0] + exact::Int128(P.n[1]) * g[1] +
                      exact::Int128(P.n[2]) * g[2] + P.d;
    int s = exact::Sign(v);
    return IsFlipped(h) ? -s : s;
  }
  // Float Eval(h, x) with an absolute error bound: the sign is certain when |v| > err.
  // Bound: n and d are rounded to doubles (eps each), the products (eps) and three sums (3 eps
  // of the sum of magnitudes): at most 5 eps Σ|t| + 4 eps |d|; 8 eps covers it and the rounding
  // of the bound itself.
  double EvalFloat(HalfSpace h, const double x[3], double* err) const {
    constexpr double kEps = exact::kUnitRoundoff;
    const Plane& P = planes_[PlaneOf(h)];
    double t0 = P.fn[0] * x[0], t1 = P.fn[1] * x[1], t2 = P.fn[2] * x[2];
    double v = t0 + t1 + t2 + P.fd;
    *err = 8 * kEps * (std::fabs(t0) + std::fabs(t1) + std::fabs(t2) + std::fabs(P.fd));
    return IsFlipped(h) ? -v : v;
  }

 private:
  static uint64_t Hash(const int64_t n[3], exact::Int128 d);
  void Grow();
  std::vector<Plane> planes_;
  // Open addressing over planes_: plane id + 1, 0 = empty; at most half full.
  std::vector<uint32_t> slots_ = std::vector<uint32_t>(1 << 10, 0);
  size_t mask_ = (1 << 10) - 1;
};

// Vertices are referenced by 32-bit ids into the VertexTable.
using VertexId = uint32_t;

struct Vertex {
  double fX[4];     // homogeneous X, Y, Z, W in doubles ...
  double eX[4];     // ... with absolute error bounds (0 for grid points)
  double x[3];      // approximate position X/W (heuristics only; never for decisions)
  uint32_t planes[3];
  bool isGrid = false;
  GridPoint grid{};  // valid when isGrid
  int32_t exact = -1;  // index into the lazily computed exact coordinates
};

struct ExactPoint {
  exact::Int256 X, Y, Z, W;  // W > 0
  double rounded[3];         // X/W, Y/W, Z/W correctly rounded: the output position
};

class VertexTable {
 public:
  explicit VertexTable(const PlaneTable* planes) : planes_(planes) {}
  VertexId AddGrid(const GridPoint& g);
  // Intersection of three independent planes (deduplicated by the unordered triple).
  VertexId AddIntersection(uint32_t p0, uint32_t p1, uint32_t p2);
  const Vertex& Get(VertexId v) const { return verts_[v]; }
  size_t Size() const { return verts_.size(); }

  // Exact sign of Eval(h, v): -1 behind, 0 on, +1 in front. The float filter is inline (the
  // build and the clipping call it millions of times); the exact path is SideExact.
  int Side(HalfSpace h, VertexId v) const {
    const Vertex& V = verts_[v];
    if (V.isGrid) return planes_->SideOfGrid(h, V.grid);
    const uint32_t p = PlaneOf(h);
    if (p == V.planes[0] || p == V.planes[1] || p == V.planes[2]) return 0;  // a defining plane
    const Plane& P = planes_->Get(p);
    constexpr double kEps = exact::kUnitRoundoff;
    const double t0 = P.fn[0] * V.fX[0], t1 = P.fn[1] * V.fX[1], t2 = P.fn[2] * V.fX[2],
                 t3 = P.fd * V.fX[3];
    const double val = (t0 + t1) + (t2 + t3);
    double bound = std::fabs(P.fn[0]) * V.eX[0] + std::fabs(P.fn[1]) * V.eX[1] +
                   std::fabs(P.fn[2]) * V.eX[2] + std::fabs(P.fd) * V.eX[3] +
                   8 * kEps * (std::fabs(t0) + std::fabs(t1) + std::fabs(t2) + std::fabs(t3));
    bound *= 1.0 + 16 * kEps;
    int s;
    if (val > bound && V.fX[3] > V.eX[3]) s = 1;
    else if (val < -bound && V.fX[3] > V.eX[3]) s = -1;
    else s = SideExact(p, v);
    return IsFlipped(h) ? -s : s;
  }
  // The exact point (computed on first use) and its correctly rounded coordinates.
  const ExactPoint& Exact(VertexId v) const;
  // An interval per coordinate that holds the exact point, from the float filter's bounds (no
  // exact arithmetic; within ~1e-15 relative of it): enough for box tests with a margin.
  void Enclose(VertexId v, double lo[3], double hi[3]) const {
    const Vertex& V = verts_[v];
    if (V.isGrid) {
      for (int k = 0; k < 3; ++k) lo[k] = hi[k] = V.x[k];
      return;
    }
    const double wLo = V.fX[3] - V.eX[3], wHi = V.fX[3] + V.eX[3];
    if (!(wLo > 0)) {  // W's sign not certain in floats: the exact point
      const double* r = Exact(v).rounded;
      for (int k = 0; k < 3; ++k) lo[k] = hi[k] = r[k];
      return;
    }
    constexpr double kWiden = 4 * exact::kUnitRoundoff;  // the division's rounding, and more
    for (int k = 0; k < 3; ++k) {
      const double xLo = V.fX[k] - V.eX[k], xHi = V.fX[k] + V.eX[k];
      const double l = xLo / (xLo >= 0 ? wHi : wLo), h = xHi / (xHi >= 0 ? wLo : wHi);
      lo[k] = l - std::fabs(l) * kWiden - 1e-300;
      hi[k] = h + std::fabs(h) * kWiden + 1e-300;
    }
  }
  mutable uint64_t exactFallbacks = 0;

 private:
  static size_t HashTriple(const std::array<uint32_t, 3>& t) {
    uint64_t x = t[0] * 0x9E3779B97F4A7C15ull ^ (uint64_t(t[1]) << 21) ^ (uint64_t(t[2]) << 42);
    x ^= x >> 29;
    x *= 0xBF58476D1CE4E5B9ull;
    return size_t(x ^ (x >> 32));
  }
  static size_t HashGrid(const GridPoint& g) {
    uint64_t x = uint64_t(g[0]) * 0x9E3779B97F4A7C15ull ^ uint64_t(g[1]) * 0xC2B2AE3D27D4EB4Full ^
                 uint64_t(g[2]) * 0x165667B19E3779F9ull;
    x ^= x >> 31;
    x *= 0xBF58476D1CE4E5B9ull;
    return size_t(x ^ (x >> 29));
  }
  int SideExact(uint32_t plane, VertexId v) const;  // sign of n·X + d·W, 256-bit
  VertexId Insert(const Vertex& v, size_t slot, uint64_t hash);  // appends v, indexes it at slot
  void Grow();
  const PlaneTable* planes_;
  PodVector<Vertex> verts_;
  mutable std::vector<ExactPoint> exact_;
  // One open-addressing index of every vertex by its key (grid point or sorted plane triple):
  // low 32 bits vertex id + 1 (0 = empty), high 32 bits the key's hash (its low half), so a
  // probe reads a vertex only when the hashes agree and growing reads no vertex; at most half
  // full.
  static uint64_t Slot(VertexId id, uint64_t hash) { return hash << 32 | (id + 1); }
  static bool Tagged(uint64_t slot, uint64_t hash) { return (slot >> 32) == uint32_t(hash); }
  std::vector<uint64_t> slots_ = std::vector<uint64_t>(1 << 12, 0);
  size_t mask_ = (1 << 12) - 1;
};

}  // namespace bspcsg::kernel
