// geometry.cpp — plane interning, vertex construction and the exact side-of-plane predicate.
#include "geometry.h"

#include <cmath>
#include <cstdlib>
#include <numeric>

namespace bspcsg::kernel {

using exact::Int128;
using exact::Int256;

namespace {
constexpr double kEps = exact::kUnitRoundoff;

// Binary GCD (no 128-bit divisions: they dominate plane interning otherwise).
Int128 Gcd(Int128 a, Int128 b) {
  using U = unsigned __int128;
  U x = a < 0 ? U(-a) : U(a), y = b < 0 ? U(-b) : U(b);
  if (x == 0) return Int128(y);
  if (y == 0) return Int128(x);
  if ((x >> 64) == 0 && (y >> 64) == 0) return Int128(std::gcd(uint64_t(x), uint64_t(y)));
  auto ctz = [](U v) {
    uint64_t lo = uint64_t(v);
    return lo ? __builtin_ctzll(lo) : 64 + __builtin_ctzll(uint64_t(v >> 64));
  };
  int shift = ctz(x | y);
  x >>= ctz(x);
  do {
    y >>= ctz(y);
    if (x > y) std::swap(x, y);
    y -= x;
  } while (y != 0);
  return Int128(x << shift);
}
}  // namespace

uint64_t PlaneTable::Hash(const int64_t n[3], Int128 d) {
  uint64_t h = uint64_t(n[0]) * 0x9E3779B97F4A7C15ull;
  h ^= uint64_t(n[1]) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
  h ^= uint64_t(n[2]) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
  h ^= uint64_t(d) * 0x27D4EB2F165667C5ull + uint64_t(d >> 64) + (h << 6) + (h >> 2);
  return h ^ (h >> 31);
}

void PlaneTable::Grow() {
  std::vector<uint32_t> slots(slots_.size() * 2, 0);
  size_t mask = slots.size() - 1;
  for (uint32_t id = 0; id < planes_.size(); ++id) {
    size_t i = Hash(planes_[id].n, planes_[id].d) & mask;
    while (slots[i]) i = (i + 1) & mask;
    slots[i] = id + 1;
  }
  slots_ = std::move(slots);
  mask_ = mask;
}

HalfSpace PlaneTable::Intern(const int64_t nIn[3], Int128 dIn) {
  // Canonical form: divided by the gcd of all four, leading non-zero coefficient positive. The
  // normal's gcd is found in 64 bits first; d takes part only when it is not already 1.
  uint64_t g64 = std::gcd(std::gcd(uint64_t(nIn[0] < 0 ? -nIn[0] : nIn[0]),
                                   uint64_t(nIn[1] < 0 ? -nIn[1] : nIn[1])),
                          uint64_t(nIn[2] < 0 ? -nIn[2] : nIn[2]));
  int64_t n[3] = {nIn[0], nIn[1], nIn[2]};
  Int128 d = dIn;
  if (g64 > 1) {
    Int128 g = Gcd(Int128(g64), dIn);
    if (g > 1) {
      for (auto& v : n) v = int64_t(v / g);
      d = dIn / g;
    }
  }
  bool flip = false;
  int lead = n[0] != 0 ? 0 : (n[1] != 0 ? 1 : 2);
  if (n[lead] < 0) {
    flip = true;
    for (auto& v : n) v = -v;
    d = -d;
  }
  size_t i = Hash(n, d) & mask_;
  for (; slots_[i]; i = (i + 1) & mask_) {
    const Plane& P = planes_[slots_[i] - 1];
    if (P.n[0] == n[0] && P.n[1] == n[1] && P.n[2] == n[2] && P.d == d)
      return (slots_[i] - 1) << 1 | (flip ? 1u : 0u);
  }
  uint32_t id = uint32_t(planes_.size());
  Plane P;
  for (int k = 0; k < 3; ++k) P.n[k] = n[k];
  P.d = d;
  for (int k = 0; k < 3; ++k) P.fn[k] = double(P.n[k]);
  P.fd = double(d);
  double len = std::sqrt(P.fn[0] * P.fn[0] + P.fn[1] * P.fn[1] + P.fn[2] * P.fn[2]);
  for (int k = 0; k < 3; ++k) P.un[k] = P.fn[k] / len;
  P.ud = P.fd / len;
  planes_.push_back(P);
  slots_[i] = id + 1;
  if (2 * planes_.size() > slots_.size()) Grow();
  return id << 1 | (flip ? 1u : 0u);
}

bool PlaneTable::FromPoints(const GridPoint& a, const GridPoint& b, const GridPoint& c,
                            HalfSpace* out) {
  int64_t u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  int64_t v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  int64_t n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  if (n[0] == 0 && n[1] == 0 && n[2] == 0) return false;
  Int128 d = -(Int128(n[0]) * a[0] + Int128(n[1]) * a[1] + Int128(n[2]) * a[2]);
  *out = Intern(n, d);
  return true;
}

VertexId VertexTable::Insert(const Vertex& v, size_t slot, uint64_t hash) {
  VertexId id = VertexId(verts_.size());
  verts_.push_back(v);
  slots_[slot] = Slot(id, hash);
  if (verts_.size() * 2 > slots_.size()) Grow();
  return id;
}

void VertexTable::Grow() {
  std::vector<uint64_t> old(slots_.size() * 2, 0);
  old.swap(slots_);
  mask_ = slots_.size() - 1;
  for (uint64_t s : old) {
    if (!s) continue;
    size_t i = (s >> 32) & mask_;  // the stored hash: mask_ < 2^32 slots
    while (slots_[i]) i = (i + 1) & mask_;
    slots_[i] = s;
  }
}

VertexId VertexTable::AddGrid(const GridPoint& g) {
  const uint64_t hash = HashGrid(g);
  size_t i = hash & mask_;
  while (uint64_t s = slots_[i]) {
    if (Tagged(s, hash)) {
      const Vertex& V = verts_[uint32_t(s) - 1];
      if (V.isGrid && V.grid == g) return uint32_t(s) - 1;
    }
    i = (i + 1) & mask_;
  }
  Vertex V;
  V.isGrid = true;
  V.grid = g;
  for (int k = 0; k < 3; ++k) V.x[k] = V.fX[k] = double(g[k]), V.eX[k] = 0;
  V.fX[3] = 1, V.eX[3] = 0;
  V.planes[0] = V.planes[1] = V.planes[2] = 0;
  return Insert(V, i, hash);
}

namespace {
// 3x3 determinant in doubles with a bound on its absolute error: 8 eps * permanent covers the
// rounding of the inputs (relative eps each), the products and the sums.
inline double Det3Float(const double r[3][3], double* err) {
  double c0 = r[1][1] * r[2][2] - r[1][2] * r[2][1];
  double c1 = r[1][0] * r[2][2] - r[1][2] * r[2][0];
  double c2 = r[1][0] * r[2][1] - r[1][1] * r[2][0];
  double p0 = std::fabs(r[1][1] * r[2][2]) + std::fabs(r[1][2] * r[2][1]);
  double p1 = std::fabs(r[1][0] * r[2][2]) + std::fabs(r[1][2] * r[2][0]);
  double p2 = std::fabs(r[1][0] * r[2][1]) + std::fabs(r[1][1] * r[2][0]);
  double perm = std::fabs(r[0][0]) * p0 + std::fabs(r[0][1]) * p1 + std::fabs(r[0][2]) * p2;
  *err = 8 * kEps * perm;
  return r[0][0] * c0 - r[0][1] * c1 + r[0][2] * c2;
}
}  // namespace

VertexId VertexTable::AddIntersection(uint32_t p0, uint32_t p1, uint32_t p2) {
  std::array<uint32_t, 3> key = {p0, p1, p2};
  if (key[0] > key[1]) std::swap(key[0], key[1]);
  if (key[1] > key[2]) std::swap(key[1], key[2]);
  if (key[0] > key[1]) std::swap(key[0], key[1]);
  const uint64_t hash = HashTriple(key);
  size_t slot = hash & mask_;
  while (uint64_t s = slots_[slot]) {
    if (Tagged(s, hash)) {
      const Vertex& V = verts_[uint32_t(s) - 1];
      if (!V.isGrid && V.planes[0] == key[0] && V.planes[1] == key[1] && V.planes[2] == key[2])
        return uint32_t(s) - 1;
    }
    slot = (slot + 1) & mask_;
  }
  const Plane* rows[3] = {&planes_->Get(key[0]), &planes_->Get(key[1]), &planes_->Get(key[2])};
  // Cramer's rule for n_i·x = -d_i: x = (X, Y, Z) / W, here in doubles with error bounds.
  Vertex V;
  for (int col = 0; col < 4; ++col) {
    double m[3][3];
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) m[r][k] = (k == col) ? -rows[r]->fd : rows[r]->fn[k];
    V.fX[col] = Det3Float(m, &V.eX[col]);
  }
  // col 3 did not replace anything: it is W = det(N).
  if (V.fX[3] < 0)
    for (double& v : V.fX) v = -v;
  for (int i = 0; i < 3; ++i) V.x[i] = V.fX[i] / V.fX[3];
  V.planes[0] = key[0], V.planes[1] = key[1], V.planes[2] = key[2];
  return Insert(V, slot, hash);
}

const ExactPoint& VertexTable::Exact(VertexId vid) const {
  const Vertex& V = verts_[vid];
  if (V.exact >= 0) return exact_[V.exact];
  ExactPoint E;
  if (V.isGrid) {
    E.X = V.grid[0], E.Y = V.grid[1], E.Z = V.grid[2], E.W = 1;
    for (int i = 0; i < 3; ++i) E.rounded[i] = double(V.grid[i]);
  } else {
    const Plane* rows[3] = {&planes_->Get(V.planes[0]), &planes_->Get(V.planes[1]),
                            &planes_->Get(V.planes[2])};
    // Cramer's rule by cofactors of the normal matrix N: the determinant with column c
    // replaced by the right-hand side -d is sum_r (-d_r) cof(r, c), and W = det N =
    // sum_r N(r, 0) cof(r, 0). A cofactor is a 2x2 minor of normal components (|n| <= 2^53,
    // so below 2^107: native 128 bits); only the nine products need 256.
    exact::Int128 cof[3][3];
    for (int r = 0; r < 3; ++r) {
      const int64_t* p = rows[r == 0 ? 1 : 0]->n;
      const int64_t* q = rows[r == 2 ? 1 : 2]->n;
      for (int c = 0; c < 3; ++c) {
        const int k = c == 0 ? 1 : 0, l = c == 2 ? 1 : 2;
        exact::Int128 minor = exact::Int128(p[k]) * q[l] - exact::Int128(p[l]) * q[k];
        cof[r][c] = (r + c) % 2 ? -minor : minor;
      }
    }
    // X = sum_r (-d_r) cof(r, 0) etc., W = sum_r N(r, 0) cof(r, 0): products below 2^187 and
    // 2^160, summed in 256-bit limbs (exact::Product), then stored as Int256.
    exact::Limbs256 c[4];
    for (int r = 0; r < 3; ++r) {
      const exact::Int128 rhs = -rows[r]->d;
      for (int k = 0; k < 3; ++k) exact::AddTo(&c[k], exact::Product(rhs, cof[r][k]));
      exact::AddTo(&c[3], exact::Product(exact::Int128(rows[r]->n[0]), cof[r][0]));
    }
    if (c[3].Negative())
      for (auto& x : c) exact::Negate(&x);
    E.X = exact::ToInt256(c[0]), E.Y = exact::ToInt256(c[1]), E.Z = exact::ToInt256(c[2]);
    E.W = exact::ToInt256(c[3]);
    for (int k = 0; k < 3; ++k) E.rounded[k] = exact::RoundedQuotient(c[k], c[3]);
  }
  const_cast<Vertex&>(V).exact = int32_t(exact_.size());
  exact_.push_back(std::move(E));
  return exact_.back();
}

int VertexTable::SideExact(uint32_t p, VertexId vid) const {
  ++exactFallbacks;
  const Plane& P = planes_->Get(p);
  const ExactPoint& E = Exact(vid);
  Int256 e = Int256(P.n[0]) * E.X + Int256(P.n[1]) * E.Y + Int256(P.n[2]) * E.Z +
             exact::Wide(P.d) * E.W;
  return e.sign();
}

}  // namespace bspcsg::kernel
