// cells.cpp — walks over a BSP's cells: each cell is the box clipped by the half-spaces on its
// path (convex polytope clipping in doubles). CellVolume: the IN cells' volume by the divergence
// theorem. RelabelCells: the cells' labels from a winding-number oracle.
// An independent check of the boundary mesh (tests compare the two). Sides of a node that the
// region test certifies empty are skipped: merges share subtrees whose nodes are not pruned to
// their cells, and clipping a cell in doubles by a plane that only grazes it makes slivers.
#include <algorithm>
#include <array>
#include <cmath>

#include "internal.h"
#include "winding.h"

namespace bspcsg::kernel {

namespace {
using P3 = std::array<double, 3>;
using Face = std::vector<P3>;
using Polytope = std::vector<Face>;

double FaceVolume(const Face& f) {
  double v = 0;
  for (size_t i = 2; i < f.size(); ++i) {
    const P3 &a = f[0], &b = f[i - 1], &c = f[i];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6;
}

// Keeps the part of `poly` with n·x + d <= 0; the new cap faces outward along +n.
Polytope Clip(const Polytope& poly, const double n[3], double d) {
  // A plane that does not cut the cell keeps it whole or drops it: no cap, which would double
  // a face of the cell lying on the plane (trees whose nodes are not pruned to their cells
  // have such planes, e.g. a whole operand under a slab node of Kernel::Boolean).
  bool anyBelow = false, anyAbove = false;
  for (const Face& f : poly)
    for (const P3& a : f) {
      double va = n[0] * a[0] + n[1] * a[1] + n[2] * a[2] + d;
      anyBelow |= va<0, anyAbove |= va> 0;
    }
  if (!anyAbove) return poly;
  if (!anyBelow) return {};
  Polytope out;
  std::vector<P3> cap;
  for (const Face& f : poly) {
    Face g;
    const size_t m = f.size();
    for (size_t i = 0; i < m; ++i) {
      const P3& a = f[i];
      const P3& b = f[(i + 1) % m];
      double va = n[0] * a[0] + n[1] * a[1] + n[2] * a[2] + d;
      double vb = n[0] * b[0] + n[1] * b[1] + n[2] * b[2] + d;
      if (va <= 0) g.push_back(a);
      if ((va < 0 && vb > 0) || (va > 0 && vb < 0)) {
        double t = va / (va - vb);
        P3 x = {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
        g.push_back(x);
        cap.push_back(x);
      } else if (va == 0) {
        cap.push_back(a);
      }
    }
    if (g.size() >= 3) out.push_back(std::move(g));
  }
  if (cap.size() >= 3) {
    P3 c = {0, 0, 0};
    for (auto& p : cap)
      for (int k = 0; k < 3; ++k) c[k] += p[k] / double(cap.size());
    // Basis (u, w) of the plane with u × w = n.
    double u[3] = {1, 0, 0};
    if (std::fabs(n[0]) > 0.9) u[0] = 0, u[1] = 1;
    double dot = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
    for (int k = 0; k < 3; ++k) u[k] -= dot * n[k];
    double l = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double& x : u) x /= l;
    double w[3] = {n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]};
    std::sort(cap.begin(), cap.end(), [&](const P3& a, const P3& b) {
      double aa = std::atan2((a[0] - c[0]) * w[0] + (a[1] - c[1]) * w[1] + (a[2] - c[2]) * w[2],
                             (a[0] - c[0]) * u[0] + (a[1] - c[1]) * u[1] + (a[2] - c[2]) * u[2]);
      double bb = std::atan2((b[0] - c[0]) * w[0] + (b[1] - c[1]) * w[1] + (b[2] - c[2]) * w[2],
                             (b[0] - c[0]) * u[0] + (b[1] - c[1]) * u[1] + (b[2] - c[2]) * u[2]);
      return aa < bb;
    });
    out.push_back(std::move(cap));
  }
  return out;
}

P3 VertexCentroid(const Polytope& cell) {
  P3 c = {0, 0, 0};
  size_t k = 0;
  for (const Face& f : cell)
    for (const P3& p : f) c[0] += p[0], c[1] += p[1], c[2] += p[2], ++k;
  for (double& x : c) x /= double(k);
  return c;
}

// Visits the sides of node N that the path's region keeps, as visit(child, sub, isBelow) with
// the side on the region: sub is the cell clipped to the side, or null for a side kept without
// a certified witness (Region::Thin: of no measurable volume). Sides certified empty are not
// visited. A plane already on the path: only the side the path is on, the cell unclipped
// (clipping in doubles by a plane through one of the cell's faces would cut it along float
// noise).
template <class Visit>
void ForEachSide(const Core& core, Region& region, const Node N, const Polytope& cell,
                 Visit&& visit) {
  if (int side = region.SideOnStack(N.plane)) {
    visit(side < 0 ? N.below : N.above, &cell, side < 0);
    return;
  }
  const Plane& P = core.planes.Get(N.plane);
  const double un[3] = {P.un[0], P.un[1], P.un[2]}, ud = P.ud;
  const double neg[3] = {-un[0], -un[1], -un[2]};
  const HalfSpace h = N.plane << 1;  // behind h = N.below
  if (region.Push(h)) {
    if (region.Thin()) {
      visit(N.below, nullptr, true);
    } else {
      const Polytope sub = Clip(cell, un, ud);
      visit(N.below, &sub, true);
    }
    region.Pop();
  }
  if (region.Push(Flip(h))) {
    if (region.Thin()) {
      visit(N.above, nullptr, false);
    } else {
      const Polytope sub = Clip(cell, neg, -ud);
      visit(N.above, &sub, false);
    }
    region.Pop();
  }
}

struct CellWalker {
  const Core& core;
  Region region;  // the path's half-spaces: sides certified empty are not clipped at all
  double volume = 0;
  void Walk(NodeId n, const Polytope& cell) {
    if (cell.size() < 4) return;
    if (n == kIn) {
      // Relative to a point of the cell: an ill-ordered cap of a sliver cell then costs about
      // its area times the cell's thickness, not times its distance from the origin.
      const P3 c = VertexCentroid(cell);
      for (const Face& f : cell) {
        Face g = f;
        for (P3& p : g) p[0] -= c[0], p[1] -= c[1], p[2] -= c[2];
        volume += FaceVolume(g);
      }
      return;
    }
    if (n == kOut) return;
    ForEachSide(core, region, core.nodes.Get(n), cell,
                [&](NodeId child, const Polytope* sub, bool) {
                  if (sub) Walk(child, *sub);  // thin sides: no volume
                });
  }
};

// Rebuilds a tree with every cell of measurable volume labelled by the oracle at its vertex
// centroid. Sides certified empty collapse into their sibling; thin sides keep their subtree.
constexpr NodeId kEmptySide = ~NodeId(0);

struct Relabeler {
  Core& core;
  const WindingOracle& oracle;
  Region region;
  NodeId Walk(NodeId n, const Polytope& cell) {
    if (n == kIn || n == kOut) {
      if (cell.size() < 4) return n;
      const P3 c = VertexCentroid(cell);
      return oracle.Winding(c.data()) > 0 ? kIn : kOut;
    }
    const Node N = core.nodes.Get(n);  // a copy: MakeNode below may move the arena
    NodeId below = kEmptySide, above = kEmptySide;
    ForEachSide(core, region, N, cell, [&](NodeId child, const Polytope* sub, bool isBelow) {
      (isBelow ? below : above) = sub ? Walk(child, *sub) : child;
    });
    if (below == kEmptySide && above == kEmptySide) return n;
    if (below == kEmptySide) return above;
    if (above == kEmptySide) return below;
    return core.nodes.MakeNode(N.plane << 1, below, above);
  }
};

Polytope BoxPolytope(const int64_t lo[3], const int64_t hi[3]) {
  Polytope box;
  auto V = [&](int i) {
    return P3{double((i & 1) ? hi[0] : lo[0]), double((i & 2) ? hi[1] : lo[1]),
              double((i & 4) ? hi[2] : lo[2])};
  };
  int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (auto& f : faces) box.push_back({V(f[0]), V(f[1]), V(f[2]), V(f[3])});
  return box;
}
}  // namespace

double CellVolume(const Core& core, NodeId root, const int64_t lo[3], const int64_t hi[3]) {
  CellWalker w{core, Region(&core.planes, core.box, core.boxCenter, core.scale)};
  w.Walk(root, BoxPolytope(lo, hi));
  return w.volume;
}

NodeId RelabelCells(Core& core, NodeId root, const int64_t lo[3], const int64_t hi[3],
                    const WindingOracle& oracle) {
  Relabeler r{core, oracle, Region(&core.planes, core.box, core.boxCenter, core.scale)};
  return r.Walk(root, BoxPolytope(lo, hi));
}

}  // namespace bspcsg::kernel
