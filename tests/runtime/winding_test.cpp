// WindingOracle: exact ray-cast winding numbers, including rays through edges and vertices.
#include "winding.h"

#include <gtest/gtest.h>

using bspcsg::kernel::WindingOracle;

namespace {
using P = std::array<int64_t, 3>;
// The box lo..hi as 12 outward counter-clockwise triangles (each quad split on a diagonal).
void AddBox(std::vector<WindingOracle::Tri>* t, P lo, P hi, bool inward = false) {
  auto v = [&](int i) {
    return P{(i & 1) ? hi[0] : lo[0], (i & 2) ? hi[1] : lo[1], (i & 4) ? hi[2] : lo[2]};
  };
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    WindingOracle::Tri a = {v(q[0]), v(q[1]), v(q[2])}, b = {v(q[0]), v(q[2]), v(q[3])};
    if (inward) std::swap(a[1], a[2]), std::swap(b[1], b[2]);
    t->push_back(a);
    t->push_back(b);
  }
}
}  // namespace

TEST(Winding, RayThroughEdgeDiagonalAndVertexOfABoxCountsOnce) {
  std::vector<WindingOracle::Tri> t;
  AddBox(&t, {0, 0, 0}, {4, 4, 4});
  const WindingOracle w(t);
  // Rays along +x from inside, through the far face's middle and through its split diagonal
  // (y = z on x = 4, where two triangles meet).
  const double inside[][3] = {{1, 1, 3}, {1, 2, 2}, {3.5, 1, 1}, {0.5, 3, 3}, {2, 2, 2}};
  for (const auto& p : inside) EXPECT_EQ(w.Winding(p), 1) << p[0] << " " << p[1] << " " << p[2];
  // Outside, with rays that graze the box along an edge line or pass a vertex exactly.
  const double outside[][3] = {{-1, 4, 4}, {-1, 0, 0}, {-1, 0, 2}, {-1, 4, 2}, {-1, 2, 4},
                               {5, 2, 2},  {2, 5, 2},  {-1, 2, 2}, {-1, 5, 5}};
  for (const auto& p : outside) EXPECT_EQ(w.Winding(p), 0) << p[0] << " " << p[1] << " " << p[2];
  // From inside through the diagonal of the far face: 2 triangles meet there, 1 crossing.
  const double diag[3] = {1, 3, 3};
  EXPECT_EQ(w.Winding(diag), 1);
}

TEST(Winding, NestedAndInvertedShellsAddUp) {
  std::vector<WindingOracle::Tri> t;
  AddBox(&t, {0, 0, 0}, {10, 10, 10});
  AddBox(&t, {2, 2, 2}, {8, 8, 8});        // a second outward shell: 2 inside it
  AddBox(&t, {3, 3, 3}, {5, 5, 5}, true);  // an inward shell (a cavity): back to 1
  const WindingOracle w(std::move(t));
  const double a[3] = {1, 1, 1}, b[3] = {6, 6, 6}, c[3] = {4, 4, 4}, d[3] = {11, 5, 5};
  EXPECT_EQ(w.Winding(a), 1);
  EXPECT_EQ(w.Winding(b), 2);
  EXPECT_EQ(w.Winding(c), 1);
  EXPECT_EQ(w.Winding(d), 0);
}

TEST(Winding, SubStepQueryPointsAtLargeCoordinates) {
  // Coordinates near the grid limit (2^25) and a query a fraction of a step inside a face.
  const int64_t L = (int64_t(1) << 25) - 16;
  std::vector<WindingOracle::Tri> t;
  AddBox(&t, {-L, -L, -L}, {L, L, L});
  const WindingOracle w(t);
  const double in[3] = {double(L) - 0.25, double(L) - 0.5, 0.125};
  const double out[3] = {double(L) + 0.25, 0, 0};
  EXPECT_EQ(w.Winding(in), 1);
  EXPECT_EQ(w.Winding(out), 0);
}
