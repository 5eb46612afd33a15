// internal.h — the private core shared by the kernel's phases (one .cpp each):
//   faces.cpp     mesh faces → plane-based polygons (support and edge planes)
//   build.cpp     mesh polygons → BSP (autopartition heuristics)
//   merge.cpp     Alg. 2 merge with the region LP (region.cpp), complement
//   boundary.cpp  incremental boundary clipping of ∂A against B and ∂B against A
//   extract.cpp   the boundary of a tree from its own planes (fallback of ToMesh)
//   assemble.cpp  fragments → welded, T-junction-free, triangulated 2-manifold mesh
//   kernel.cpp    the public API (bspcsg/kernel.h)
#pragma once
#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_map>
#include <vector>

#include "bsp.h"
#include "bspcsg/kernel.h"
#include "geometry.h"
#include "region.h"

namespace bspcsg::kernel {

// Truth table of a boolean op: bit (a * 2 + b) is op(a, b) for leaves a, b in {0 = OUT, 1 = IN}.
using OpTable = uint8_t;
inline OpTable TableOf(Op op) {
  switch (op) {
    case Op::kUnion:
      return 0b1110;
    case Op::kIntersection:
      return 0b1000;
    case Op::kDifference:
      return 0b0100;  // a ∧ ¬b: bit (1*2+0)
    case Op::kXor:
      return 0b0110;
  }
  return 0;
}
inline NodeId Apply(OpTable t, NodeId a, NodeId b) { return (t >> (a * 2 + b)) & 1; }
inline OpTable Transpose(OpTable t) {  // t^T(a, b) = t(b, a)
  return OpTable((t & 0b1001) | ((t & 0b0010) << 1) | ((t & 0b0100) >> 1));
}

// Union-find over 0..n-1 (path halving); Join(a, b) puts a's class under b's root.
struct Dsu {
  std::vector<uint32_t> parent;
  explicit Dsu(size_t n) : parent(n) {
    for (size_t i = 0; i < n; ++i) parent[i] = uint32_t(i);
  }
  uint32_t Find(uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void Join(uint32_t a, uint32_t b) { parent[Find(a)] = Find(b); }
};

struct Core {
  PlaneTable planes;
  VertexTable verts{&planes};
  NodeArena nodes;
  std::array<HalfSpace, 6> box{};
  double boxCenter[3] = {0, 0, 0};
  double scale = 1;
  std::unordered_map<NodeId, NodeId> complementMemo;
  // BSP construction's per-node vertex sides (build.cpp): entry (stamp << 2) | (side + 1), one
  // stamp per partition step, shared by every builder on this core (one thread per core).
  std::vector<uint32_t> sideCache;
  uint32_t sideStamp = 0;
};

// Polygons of convex planar faces on grid vertices; faces without area are left out.
std::vector<Poly> FacePolygons(Core& core, const std::vector<std::vector<VertexId>>& faces,
                               uint32_t tag);
// splinter > 0 (snapped input): a face piece within that many grid steps of a face plane h all
// along is consumed by h's node like a face on h (snapping crumpled it across h); otherwise
// such splinters would be split on later and label large empty cells.
NodeId BuildBsp(Core& core, std::vector<Poly> polys, Heuristic heuristic, uint64_t seed,
                double splinter = 0);
// A BSP of faces built on demand (same construction as BuildBsp, its own random stream per
// node): node n >= 2 is partitioned the first time Get asks for it; leaves are kOut and kIn.
// Its ids are its own, not the NodeArena's. A boundary clipped against it expands only the
// cells it reaches.
class LazyBsp {
 public:
  LazyBsp(Core& core, std::vector<Poly> polys, Heuristic heuristic, uint64_t seed);
  ~LazyBsp();
  LazyBsp(const LazyBsp&) = delete;
  LazyBsp& operator=(const LazyBsp&) = delete;
  NodeId Root() const;
  NodeId Wrap(HalfSpace h, NodeId in, NodeId out);  // a node above others (in: behind h)
  Node Get(NodeId n);                               // expands n first if it is pending
  const Node* Peek(NodeId n) const;                 // nullptr while n is pending
  // The faces the expanded nodes stand for (on the node's plane, the same way round).
  const std::vector<Poly>& Consumed() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};
// Where one operand is a leaf that does not dominate, the result is the other operand's subtree
// or its complement: kPrune restricts it to the region R node by node (Alg. 2 as the paper has
// it: the smallest tree), kShare returns it as it is (the same set on R, no LP tests; nodes
// whose region misses R stay until a later merge visits them).
enum class Copies : uint8_t { kPrune, kShare };
// Merges within the kernel's box, or within `box` (six half-spaces as Core::box, centre
// strictly inside): the result is then only meaningful inside that box.
NodeId MergeTrees(Core& core, NodeId a, NodeId b, OpTable op, KernelStats* stats,
                  const std::array<HalfSpace, 6>* box = nullptr, const double* center = nullptr,
                  Copies copies = Copies::kPrune);
NodeId ComplementTree(Core& core, NodeId a);
// Uncollapsed tree size, distinct reachable nodes and height of the tree under root.
SolidSizes TreeSizes(const Core& core, NodeId root);
// Membership of the point x (grid units) in the tree under root: exact, and right for trees
// whose nodes may be empty near x (shared copies, Copies::kShare): of a plane through x it
// follows only the sides that meet x's neighbourhood within the path (an exact cone test).
Membership ClassifyPoint(const Core& core, NodeId root, const double x[3]);

// Margin (grid units) for deciding from rounded coordinates that boxes miss each other: far
// above a correctly rounded coordinate's error (< 2^-27 at |x| < 2^25).
constexpr double kBoxMargin = 1e-3;

// A box holding a polygon's exact vertices (their enclosures widened by kBoxMargin): a plane
// clear of it by the float bound has every vertex strictly on one side, which is what the
// exact vertex tests would find, without loading the vertices. Descents that carry a fragment
// past several planes test its box first.
struct PolyBox {
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  void Of(const VertexTable& verts, const Poly& f) {
    Enclose(verts, f);
    Widen();
  }
  // The union of the vertices' enclosures (VertexTable::Enclose), not widened.
  void Enclose(const VertexTable& verts, const Poly& f) {
    for (int k = 0; k < 3; ++k) lo[k] = INFINITY, hi[k] = -INFINITY;
    for (VertexId v : f.v) {
      double l[3], h[3];
      verts.Enclose(v, l, h);
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], l[k]), hi[k] = std::max(hi[k], h[k]);
    }
  }
  void Widen() {
    for (int k = 0; k < 3; ++k) lo[k] -= kBoxMargin, hi[k] += kBoxMargin;
  }
  // kBack / kFront when the box lies strictly on that side of h (an unflipped half-space),
  // kSpanning when the float bound cannot tell.
  PolySide Side(const PlaneTable& planes, HalfSpace h) const {
    const Plane& P = planes.Get(PlaneOf(h));
    double top[3], bottom[3];  // the corners where n·x + d is largest / smallest
    for (int k = 0; k < 3; ++k) {
      top[k] = P.n[k] > 0 ? hi[k] : lo[k];
      bottom[k] = P.n[k] > 0 ? lo[k] : hi[k];
    }
    double err, v = planes.EvalFloat(h, top, &err);
    if (v < -err) return PolySide::kBack;
    v = planes.EvalFloat(h, bottom, &err);
    if (v > err) return PolySide::kFront;
    return PolySide::kSpanning;
  }
};

// Two-sided descent (Naylor et al. 1990) of polygon f in a tree: nf / nb follow the points just
// in front of / just behind f. Away from the tree's planes both move together, f split where a
// plane spans it; on a node plane coplanar with f they part. At the leaves calls
// leaf(piece, vFront, vBack); stops as soon as leaf returns false (and returns false).
template <class Leaf>
bool DescendTwoSided(Core& core, Poly f, NodeId nf, NodeId nb, Leaf& leaf) {
  Poly back, front;
  PolyBox box;
  int nodes = 0;  // planes f met since its last split: the box from the second on
  for (;;) {
    NodeId n = !IsLeaf(nf) ? nf : nb;
    if (IsLeaf(n)) return leaf(std::move(f), nf, nb);
    const Node N = core.nodes.Get(n);
    if (PlaneOf(f.support) == N.plane) {  // coplanar: the two sides part here
      if (nf == n) nf = core.nodes.InFront(n, f.support);
      if (nb == n) nb = core.nodes.Behind(n, f.support);
      continue;
    }
    PolySide side = PolySide::kSpanning;
    if (++nodes == 2) box.Of(core.verts, f);
    if (nodes >= 2) side = box.Side(core.planes, N.plane << 1);
    if (side == PolySide::kSpanning) side = SplitPoly(f, N.plane << 1, core.verts, &back, &front);
    auto step = [&](NodeId cur, NodeId child) { return cur == n ? child : cur; };
    if (side == PolySide::kBack) {
      nf = step(nf, N.below), nb = step(nb, N.below);
    } else if (side == PolySide::kFront) {
      nf = step(nf, N.above), nb = step(nb, N.above);
    } else {
      if (!DescendTwoSided(core, std::move(back), step(nf, N.below), step(nb, N.below), leaf))
        return false;
      f = std::move(front);
      nodes = 0;
      back = Poly(), front = Poly();
      nf = step(nf, N.above), nb = step(nb, N.above);
    }
  }
}

// A tree that is `inner` inside the box lo..hi (grid units) and OUT outside it, as six box
// nodes over `inner`: a face well inside the box starts its descent at `inner`.
struct BoxedTree {
  NodeId inner;
  int64_t lo[3], hi[3];
};
// Fragments of ∂A kept in ∂(A op B) (asA) or of ∂B (B's faces, classified in A's tree).
// With the other solid's box (grid units, from enclosures of the vertices), faces whose box
// misses it are decided without descending its tree.
void ClipBoundary(Core& core, const std::vector<Poly>& faces, NodeId other, OpTable op,
                  bool facesAreA, std::vector<Poly>* out, const double* otherLo = nullptr,
                  const double* otherHi = nullptr, const BoxedTree* boxed = nullptr);
// The same against a tree built on demand (`other` and boxed->inner are its ids).
void ClipBoundary(Core& core, const std::vector<Poly>& faces, LazyBsp& tree, NodeId other,
                  OpTable op, bool facesAreA, std::vector<Poly>* out, const double* otherLo,
                  const double* otherHi, const BoxedTree* boxed);

// True when every piece of every face separates OUT (in front) from IN (behind) in `root`:
// the faces are the tree's boundary, as booleans assume. False for a self-intersecting input.
bool BoundaryMatchesTree(Core& core, const std::vector<Poly>& faces, NodeId root);
// The cheap version: one point per face (its first three vertices' centroid), O(depth) each.
bool CentroidsMatchTree(const Core& core, const std::vector<Poly>& faces, NodeId root);
// For a tree built on demand: its consumed faces whose point lies strictly inside the box (none:
// all of them), as far as the expanded nodes tell (a point whose descent reaches a pending
// node is not judged).
bool ConsumedMatchTree(const Core& core, const LazyBsp& tree, const int64_t* lo, const int64_t* hi);

// The boundary of the IN cells of `root` from the tree alone (extract.cpp): always closed;
// the fallback when the incremental boundary does not assemble to a closed mesh. Materials
// come from `hint` (faces on the same plane).
std::vector<Poly> ExtractBoundary(Core& core, NodeId root, const std::vector<Poly>& hint);

double CellVolume(const Core& core, NodeId root, const int64_t lo[3], const int64_t hi[3]);
// The same tree with each cell (of measurable volume) IN exactly when the oracle's winding number
// at the cell's vertex centroid is positive: for a tree built from a surface that self-intersects
// once snapped, whose path-end faces can label a large cell wrongly.
class WindingOracle;
NodeId RelabelCells(Core& core, NodeId root, const int64_t lo[3], const int64_t hi[3],
                    const WindingOracle& oracle);

TriMesh AssembleMesh(Core& core, const std::vector<Poly>& faces, double gridStep);

}  // namespace bspcsg::kernel
