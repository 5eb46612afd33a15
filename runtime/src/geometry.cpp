// geometry.cpp — plane interning, vertex construction and the exact side-of-plane predicate.
#include "geometry.h"

#include <cmath>
#include <cstdlib>

namespace bspcsg::kernel {

using exact::Int128;
using exact::Int256;

namespace {
constexpr double kEps = 1.1102230246251565e-16;  // 2^-53

Int128 Gcd(Int128 a, Int128 b) {
  if (a < 0) a = -a;
  if (b < 0) b = -b;
  while (b != 0) {
    Int128 t = a % b;
    a = b;
    b = t;
  }
  return a;
}
}  // namespace

size_t PlaneTable::KeyHash::operator()(const Key& k) const {
  uint64_t h = uint64_t(k.a) * 0x9E3779B97F4A7C15ull;
  h ^= uint64_t(k.b) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
  h ^= uint64_t(k.c) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
  h ^= uint64_t(k.d) * 0x27D4EB2F165667C5ull + uint64_t(k.d >> 64) + (h << 6) + (h >> 2);
  return size_t(h ^ (h >> 31));
}

HalfSpace PlaneTable::Intern(const int64_t nIn[3], Int128 dIn) {
  Int128 g = Gcd(Gcd(nIn[0], nIn[1]), Gcd(nIn[2], dIn));
  Int128 n[3] = {nIn[0] / g, nIn[1] / g, nIn[2] / g};
  Int128 d = dIn / g;
  bool flip = false;
  int lead = n[0] != 0 ? 0 : (n[1] != 0 ? 1 : 2);
  if (n[lead] < 0) {
    flip = true;
    for (auto& v : n) v = -v;
    d = -d;
  }
  Key key{int64_t(n[0]), int64_t(n[1]), int64_t(n[2]), d};
  auto it = index_.find(key);
  uint32_t id;
  if (it != index_.end()) {
    id = it->second;
  } else {
    id = uint32_t(planes_.size());
    Plane P;
    for (int i = 0; i < 3; ++i) P.n[i] = key.a * (i == 0) + key.b * (i == 1) + key.c * (i == 2);
    P.d = d;
    for (int i = 0; i < 3; ++i) P.fn[i] = double(P.n[i]);
    P.fd = double(d);
    double len = std::sqrt(P.fn[0] * P.fn[0] + P.fn[1] * P.fn[1] + P.fn[2] * P.fn[2]);
    for (int i = 0; i < 3; ++i) P.un[i] = P.fn[i] / len;
    P.ud = P.fd / len;
    planes_.push_back(P);
    index_.emplace(key, id);
  }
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

double PlaneTable::EvalFloat(HalfSpace h, const double x[3], double* err) const {
  const Plane& P = planes_[PlaneOf(h)];
  double t0 = P.fn[0] * x[0], t1 = P.fn[1] * x[1], t2 = P.fn[2] * x[2];
  double v = t0 + t1 + t2 + P.fd;
  *err = 4 * kEps * (std::fabs(t0) + std::fabs(t1) + std::fabs(t2) + 2 * std::fabs(P.fd));
  return IsFlipped(h) ? -v : v;
}

VertexId VertexTable::AddGrid(const GridPoint& g) {
  auto it = byGrid_.find(g);
  if (it != byGrid_.end()) return it->second;
  Vertex V;
  V.isGrid = true;
  V.grid = g;
  V.X = g[0];
  V.Y = g[1];
  V.Z = g[2];
  V.W = 1;
  for (int i = 0; i < 3; ++i) V.x[i] = V.fX[i] = double(g[i]);
  V.fX[3] = 1;
  VertexId id = VertexId(verts_.size());
  verts_.push_back(V);
  byGrid_.emplace(g, id);
  return id;
}

VertexId VertexTable::AddIntersection(uint32_t p0, uint32_t p1, uint32_t p2) {
  std::array<uint32_t, 3> key = {p0, p1, p2};
  if (key[0] > key[1]) std::swap(key[0], key[1]);
  if (key[1] > key[2]) std::swap(key[1], key[2]);
  if (key[0] > key[1]) std::swap(key[0], key[1]);
  auto it = byTriple_.find(key);
  if (it != byTriple_.end()) return it->second;
  const Plane& A = planes_->Get(key[0]);
  const Plane& B = planes_->Get(key[1]);
  const Plane& C = planes_->Get(key[2]);
  // Solve n_i·x = -d_i by Cramer's rule: x = (X, Y, Z) / W.
  Int256 W = exact::Det3(A.n, B.n, C.n);
  Int256 dA = exact::Wide(-A.d), dB = exact::Wide(-B.d), dC = exact::Wide(-C.d);
  auto det3mixed = [&](int col) {
    // Determinant of the normal matrix with column `col` replaced by (-d).
    Int256 m[3][3];
    const Plane* rows[3] = {&A, &B, &C};
    Int256 rhs[3] = {dA, dB, dC};
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) m[r][k] = (k == col) ? rhs[r] : Int256(rows[r]->n[k]);
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  Vertex V;
  V.X = det3mixed(0);
  V.Y = det3mixed(1);
  V.Z = det3mixed(2);
  V.W = W;
  if (V.W.sign() < 0) {
    V.X = -V.X;
    V.Y = -V.Y;
    V.Z = -V.Z;
    V.W = -V.W;
  }
  // A grid point reached as an intersection is stored once, as the grid vertex.
  if (V.W == 1 || (V.X % V.W == 0 && V.Y % V.W == 0 && V.Z % V.W == 0)) {
    GridPoint g = {(V.X / V.W).convert_to<int64_t>(), (V.Y / V.W).convert_to<int64_t>(),
                   (V.Z / V.W).convert_to<int64_t>()};
    VertexId id = AddGrid(g);
    byTriple_.emplace(key, id);
    return id;
  }
  V.fX[0] = exact::ToDouble(V.X);
  V.fX[1] = exact::ToDouble(V.Y);
  V.fX[2] = exact::ToDouble(V.Z);
  V.fX[3] = exact::ToDouble(V.W);
  V.x[0] = exact::RoundedQuotient(V.X, V.W);
  V.x[1] = exact::RoundedQuotient(V.Y, V.W);
  V.x[2] = exact::RoundedQuotient(V.Z, V.W);
  VertexId id = VertexId(verts_.size());
  verts_.push_back(std::move(V));
  byTriple_.emplace(key, id);
  return id;
}

int VertexTable::Side(HalfSpace h, VertexId vid) const {
  const Vertex& V = verts_[vid];
  if (V.isGrid) return planes_->SideOfGrid(h, V.grid);
  const Plane& P = planes_->Get(PlaneOf(h));
  // Filter: each product has relative error <= 3 eps (inputs rounded, product rounded),
  // the sum of four adds <= 3 eps of the absolute sum.
  double t0 = P.fn[0] * V.fX[0], t1 = P.fn[1] * V.fX[1], t2 = P.fn[2] * V.fX[2],
         t3 = P.fd * V.fX[3];
  double v = (t0 + t1) + (t2 + t3);
  double bound = 8 * kEps * (std::fabs(t0) + std::fabs(t1) + std::fabs(t2) + std::fabs(t3));
  int s;
  if (v > bound) {
    s = 1;
  } else if (v < -bound) {
    s = -1;
  } else {
    ++exactFallbacks;
    Int256 e = Int256(P.n[0]) * V.X + Int256(P.n[1]) * V.Y + Int256(P.n[2]) * V.Z +
               exact::Wide(P.d) * V.W;
    s = e.sign();
  }
  return IsFlipped(h) ? -s : s;
}

}  // namespace bspcsg::kernel
