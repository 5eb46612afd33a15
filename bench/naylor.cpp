// bench/naylor.cpp — Naylor et al. 1990 style merge with polygon-clipping feasibility
// (see naylor.h for the method and the reason for each choice).
//
// Notation: A, B trees; op a truth table; R the cell (stack of half-spaces, box first);
// P the partition polygon of plane h inside R; F the facet stack (F.back() is a polygon with
// area lying on one of R's planes and inside R, oriented so R is behind its support).
//
// Why a partition polygon and not a carried polytope: a polytope must be clipped with its cap
// face on every cut (dropping the caps loses vertices such as the corner where three cuts meet,
// and with them the emptiness answer), and chaining cap edges exactly costs as much code as
// the merge. Clipping one polygon of h against all of R is exactly the test the paper
// attributes to Naylor ("project an enormous polytope onto it and then clip it against R");
// its answer is exact here because every split is SplitPoly on plane-based polygons.
#include "naylor.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace bspcsg::bench {

using namespace kernel;

namespace {
enum Sides : uint8_t { kBehindOnly = 1, kFrontOnly = 2, kBoth = 3 };

struct NaylorMerger {
  Core& core;
  std::vector<HalfSpace> region;  // R
  std::vector<Poly> facets;       // F
  NaylorStats stats;

  // The cross-section quad of the kernel box on plane h, projected along h's dominant axis k:
  // vertices (h ∩ x_i = lo/hi ∩ x_j = lo/hi), counter-clockwise about h's outward normal,
  // each edge on a box plane with the quad behind it.
  Poly Seed(HalfSpace h) const {
    const Plane& P = core.planes.Get(PlaneOf(h));
    int k = 0;
    for (int a = 1; a < 3; ++a)
      if (std::llabs(P.n[a]) > std::llabs(P.n[k])) k = a;
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    // Box half-spaces: box[2a] is x_a <= hi_a, box[2a+1] is x_a >= lo_a.
    const uint32_t hiI = PlaneOf(core.box[2 * i]), loI = PlaneOf(core.box[2 * i + 1]);
    const uint32_t hiJ = PlaneOf(core.box[2 * j]), loJ = PlaneOf(core.box[2 * j + 1]);
    const uint32_t hp = PlaneOf(h);
    Poly p;
    p.support = h;
    p.tag = 0;
    // Counter-clockwise about +k: (lo,lo) → (hi,lo) → (hi,hi) → (lo,hi); edge planes follow.
    VertexId c[4] = {
        core.verts.AddIntersection(hp, loI, loJ), core.verts.AddIntersection(hp, hiI, loJ),
        core.verts.AddIntersection(hp, hiI, hiJ), core.verts.AddIntersection(hp, loI, hiJ)};
    HalfSpace e[4] = {core.box[2 * j + 1], core.box[2 * i], core.box[2 * j], core.box[2 * i + 1]};
    const bool up = (P.n[k] > 0) != IsFlipped(h);  // outward normal has +k component
    if (up) {
      p.v.assign(c, c + 4);
      p.e.assign(e, e + 4);
    } else {  // reversed cycle: v'[m] = c[3-m], edge v'[m] → v'[m+1] is old edge 2-m
      for (int m = 0; m < 4; ++m) p.v.push_back(c[3 - m]), p.e.push_back(e[(6 - m) % 4]);
    }
    return p;
  }

  // Which sides of h meet the interior of R; on kBoth, *cut = plane(h) ∩ R (area > 0).
  Sides Test(HalfSpace h, Poly* cut) {
    ++stats.sideTests;
    Poly p = Seed(h), back, front;
    bool alive = true;
    for (HalfSpace g : region) {
      if (PlaneOf(g) == PlaneOf(h)) {  // h is a plane of R: R lies on one side of it
        ++stats.oneSided;
        return g == h ? kBehindOnly : kFrontOnly;
      }
      ++stats.clips;
      PolySide s = SplitPoly(p, g, core.verts, &back, &front);
      if (s == PolySide::kFront) {  // nothing of h's plane inside g: h misses R
        alive = false;
        break;
      }
      if (s == PolySide::kSpanning) std::swap(p, back);
    }
    if (alive) {  // a polygon with area inside R on a plane that is not R's: h cuts R
      *cut = std::move(p);
      return kBoth;
    }
    ++stats.oneSided;
    const Poly& f = facets.back();
    for (VertexId v : f.v) {
      int s = core.verts.Side(h, v);
      if (s != 0) return s < 0 ? kBehindOnly : kFrontOnly;
    }
    return f.support == h ? kBehindOnly : kFrontOnly;  // the facet lies on h's plane
  }

  // *size receives the size of the result tree built without collapse (Alg. 1 off). Store:
  // the kernel's arena (MakeNode collapses) or PlainTrees (nodes appended as made).
  template <class Store>
  NodeId Merge(Store& store, NodeId a, NodeId b, OpTable op, double* size) {
    ++stats.mergeCalls;
    *size = 1;
    if (IsLeaf(a) && IsLeaf(b)) return Apply(op, a, b);  // leaf op leaf
    // Insert B into A, splitting by the taller tree first (the kernel's heuristic_swap).
    if (IsLeaf(a) || (!IsLeaf(b) && store.Height(b) > store.Height(a))) {
      std::swap(a, b);
      op = Transpose(op);
    }
    if (IsLeaf(b)) {
      NodeId r0 = Apply(op, kOut, b), r1 = Apply(op, kIn, b);
      if (r0 == r1) return r0;  // dominance: OUT ∩ X = OUT, IN ∪ X = IN, ...
    }
    const Node N = store.Get(a);
    const HalfSpace h = N.plane << 1;  // behind h = N.below
    const NodeId below = N.below, above = N.above;
    Poly cut;
    Sides sides = Test(h, &cut);
    // A one-sided cell: R ∩ h = R (or R ∩ h^C = R), so R and F stay as they are.
    if (sides == kBehindOnly) return Merge(store, below, b, op, size);
    if (sides == kFrontOnly) return Merge(store, above, b, op, size);
    region.push_back(h);
    facets.push_back(cut);
    double sizeIn, sizeOut;
    NodeId tIn = Merge(store, below, b, op, &sizeIn);
    region.back() = Flip(h);
    FlipPoly(&facets.back());
    NodeId tOut = Merge(store, above, b, op, &sizeOut);
    region.pop_back();
    facets.pop_back();
    *size = 1 + sizeIn + sizeOut;
    return store.Make(h, tIn, tOut);
  }
};
}  // namespace

namespace {
struct ArenaStore {  // the kernel's hash-consed arena: Alg. 1 on
  NodeArena& nodes;
  Node Get(NodeId n) const { return nodes.Get(n); }
  uint32_t Height(NodeId n) const { return nodes.Height(n); }
  NodeId Make(HalfSpace h, NodeId in, NodeId out) { return nodes.MakeNode(h, in, out); }
};

template <class Store>
NodeId Run(Core& core, Store& store, NodeId a, NodeId b, OpTable op, NaylorStats* stats) {
  NaylorMerger m{core, {core.box.begin(), core.box.end()}, {}, {}};
  // F starts with the box face on box[0]: the seed polygon of box[0] clipped by the others.
  Poly face = m.Seed(core.box[0]), back, front;
  for (int k = 1; k < 6; ++k)
    if (SplitPoly(face, core.box[k], core.verts, &back, &front) == PolySide::kSpanning)
      std::swap(face, back);
  m.facets.push_back(std::move(face));
  double size;
  NodeId r = m.Merge(store, a, b, op, &size);
  if (stats) {
    stats->uncollapsedSize = size;
    stats->mergeCalls += m.stats.mergeCalls;
    stats->sideTests += m.stats.sideTests;
    stats->clips += m.stats.clips;
    stats->oneSided += m.stats.oneSided;
  }
  return r;
}
}  // namespace

NodeId NaylorMerge(Core& core, NodeId a, NodeId b, OpTable op, NaylorStats* stats) {
  ArenaStore store{core.nodes};
  return Run(core, store, a, b, op, stats);
}

NodeId PlainTrees::Make(HalfSpace h, NodeId in, NodeId out) {
  const bool flip = IsFlipped(h);
  const NodeId below = flip ? out : in, above = flip ? in : out;
  nodes_.push_back(
      {PlaneOf(h), below, above, 1 + std::max(nodes_[below].height, nodes_[above].height)});
  return NodeId(nodes_.size() - 1);
}

NodeId PlainTrees::Expand(const NodeArena& arena, NodeId n) {
  if (IsLeaf(n)) return n;
  const Node& N = arena.Get(n);
  const NodeId below = Expand(arena, N.below), above = Expand(arena, N.above);
  return Make(N.plane << 1, below, above);
}

double PlainTrees::Size(NodeId n) const {
  if (IsLeaf(n)) return 1;
  return 1 + Size(nodes_[n].below) + Size(nodes_[n].above);
}

NodeId NaylorMergePlain(Core& core, PlainTrees& trees, NodeId a, NodeId b, OpTable op,
                        NaylorStats* stats) {
  return Run(core, trees, a, b, op, stats);
}

}  // namespace bspcsg::bench
