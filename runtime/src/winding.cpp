// winding.cpp — exact ray-cast winding numbers over a bucketed triangle surface.
//
// Bit budget: triangle coordinates < 2^26 grid steps, the query point rounded to 2^-20 steps
// (kFrac), so scaled differences are < 2^47; a 2-D orientation is < 2^95 and the plane side
// n·(q − a) (n from unscaled coordinates: < 2^54 per component) is < 2^103: both in Int128.
#include "winding.h"

#include <algorithm>
#include <cmath>

#include "exact.h"

namespace bspcsg::kernel {

namespace {
constexpr int kFrac = 20;
using exact::Int128;

int Sign(Int128 v) { return (v > 0) - (v < 0); }

// Orientation of q (scaled) left of a → b in the (y, z) plane, with q perturbed by (ε, ε²):
// never 0 unless a = b.
int Orient2(const int64_t a[2], const int64_t b[2], const int64_t q[2]) {
  const Int128 du = Int128(b[0] - a[0]), dv = Int128(b[1] - a[1]);
  int s = Sign(du * Int128(q[1] - a[1]) - dv * Int128(q[0] - a[0]));
  if (s) return s;
  if (dv != 0) return dv > 0 ? -1 : 1;  // + ε·(−dv)
  return Sign(du);                      // + ε²·du
}
}  // namespace

WindingOracle::WindingOracle(std::vector<Tri> tris) : tris_(std::move(tris)) {
  if (tris_.empty()) return;
  int64_t lo[2] = {INT64_MAX, INT64_MAX}, hi[2] = {INT64_MIN, INT64_MIN};
  maxX_.resize(tris_.size());
  for (size_t t = 0; t < tris_.size(); ++t) {
    int64_t mx = INT64_MIN;
    for (const auto& v : tris_[t]) {
      mx = std::max(mx, v[0]);
      for (int k = 0; k < 2; ++k)
        lo[k] = std::min(lo[k], v[k + 1]), hi[k] = std::max(hi[k], v[k + 1]);
    }
    maxX_[t] = mx;
  }
  const int side = std::clamp(int(std::sqrt(double(tris_.size()))), 1, 2048);
  for (int k = 0; k < 2; ++k) {
    lo_[k] = lo[k];
    cells_[k] = side;
    cell_[k] = std::max(1.0, double(hi[k] - lo[k] + 1) / side);
  }
  auto range = [&](const Tri& t, int k, int* a, int* b) {
    int64_t mn = std::min({t[0][k + 1], t[1][k + 1], t[2][k + 1]});
    int64_t mx = std::max({t[0][k + 1], t[1][k + 1], t[2][k + 1]});
    *a = std::clamp(int(double(mn - lo_[k]) / cell_[k]), 0, cells_[k] - 1);
    *b = std::clamp(int(double(mx - lo_[k]) / cell_[k]), 0, cells_[k] - 1);
  };
  std::vector<uint32_t> count(size_t(cells_[0]) * cells_[1] + 1, 0);
  for (const Tri& t : tris_) {
    int a0, b0, a1, b1;
    range(t, 0, &a0, &b0);
    range(t, 1, &a1, &b1);
    for (int i = a0; i <= b0; ++i)
      for (int j = a1; j <= b1; ++j) ++count[size_t(i) * cells_[1] + j + 1];
  }
  for (size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
  start_ = count;
  items_.resize(count.back());
  for (uint32_t t = 0; t < tris_.size(); ++t) {
    int a0, b0, a1, b1;
    range(tris_[t], 0, &a0, &b0);
    range(tris_[t], 1, &a1, &b1);
    for (int i = a0; i <= b0; ++i)
      for (int j = a1; j <= b1; ++j) items_[count[size_t(i) * cells_[1] + j]++] = t;
  }
}

int WindingOracle::Winding(const double p[3]) const {
  if (tris_.empty()) return 0;
  const double scale = std::ldexp(1.0, kFrac);
  const int64_t q[3] = {std::llround(p[0] * scale), std::llround(p[1] * scale),
                        std::llround(p[2] * scale)};
  // Bucket of q's (y, z); outside the surface's (y, z) box the ray meets nothing.
  int idx[2];
  for (int k = 0; k < 2; ++k) {
    const double c = std::floor((std::ldexp(double(q[k + 1]), -kFrac) - double(lo_[k])) / cell_[k]);
    if (c < 0 || c >= cells_[k]) return 0;
    idx[k] = int(c);
  }
  const size_t b = size_t(idx[0]) * cells_[1] + idx[1];
  const int64_t qx = q[0] >> kFrac;  // floor(q.x): a triangle wholly at x < qx is behind q
  const int64_t qyz[2] = {q[1], q[2]};
  int w = 0;
  for (uint32_t i = start_[b]; i < start_[b + 1]; ++i) {
    const uint32_t t = items_[i];
    if (maxX_[t] < qx) continue;
    const Tri& T = tris_[t];
    int64_t s[3][2];
    for (int k = 0; k < 3; ++k)
      s[k][0] = T[k][1] * (int64_t(1) << kFrac), s[k][1] = T[k][2] * (int64_t(1) << kFrac);
    // Normal's x component: the projected triangle's orientation (0: seen edge-on, no crossing).
    const int64_t ux = T[1][0] - T[0][0], uy = T[1][1] - T[0][1], uz = T[1][2] - T[0][2];
    const int64_t vx = T[2][0] - T[0][0], vy = T[2][1] - T[0][1], vz = T[2][2] - T[0][2];
    const Int128 nx = Int128(uy) * vz - Int128(uz) * vy;
    if (nx == 0) continue;
    const int o = Orient2(s[0], s[1], qyz);
    if (o != Orient2(s[1], s[2], qyz) || o != Orient2(s[2], s[0], qyz)) continue;
    // The crossing is ahead of q (t > 0) when n·(q − a) and n_x differ in sign; q on the plane
    // counts as just ahead of it (perturbed along +x): no crossing.
    const Int128 ny = Int128(uz) * vx - Int128(ux) * vz, nz = Int128(ux) * vy - Int128(uy) * vx;
    const Int128 side = nx * Int128(q[0] - T[0][0] * (int64_t(1) << kFrac)) +
                        ny * Int128(q[1] - s[0][0]) + nz * Int128(q[2] - s[0][1]);
    if (Sign(side) == -Sign(nx)) w += nx > 0 ? 1 : -1;
  }
  return w;
}

}  // namespace bspcsg::kernel
