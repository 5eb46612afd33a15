// merge.cpp — Alg. 2 (Lysenko et al.): merge of two collapsed solid BSPs within the region R.
//
// Notation: A, B trees; op a truth table; R the region stack (region.h). Written in the shape
// of a BDD apply step: terminal cases, operand order, split on A's plane, make-node.
#include <algorithm>
#include <utility>

#include "internal.h"

namespace bspcsg::kernel {

namespace {
constexpr NodeId kNull = 0xFFFFFFFFu;  // "region empty": no tree

struct Merger {
  Core& core;
  Region region;
  Copies copies;
  uint64_t calls = 0;

  NodeId Merge(NodeId a, NodeId b, OpTable op) {
    ++calls;
    if (IsLeaf(a) && IsLeaf(b)) return Apply(op, a, b);  // leaf op leaf
    // Insert B into A: A must be a node; split by the taller tree first (heuristic_swap).
    if (IsLeaf(a) || (!IsLeaf(b) && core.nodes.Height(b) > core.nodes.Height(a))) {
      std::swap(a, b);
      op = Transpose(op);
    }
    if (IsLeaf(b)) {
      NodeId r0 = Apply(op, kOut, b), r1 = Apply(op, kIn, b);
      if (r0 == r1) return r0;  // dominance (Eqn. 9): OUT ∩ X = OUT, IN ∪ X = IN, ...
      // Otherwise A op b is A or its complement. Alg. 2 goes on splitting A to prune the nodes
      // whose region misses R; shared, A's subtree is the same set on R without those LP tests
      // (a third of the solves on mesh pairs), keeping nodes empty in R: a later merge prunes
      // them where it visits them. Nodes that cheap tests show one-sided in R (a plane on the
      // stack: coincident faces, A op A) are still pruned, so such results collapse.
      if (copies == Copies::kShare && !region.OneSidedCheaply(core.nodes.Get(a).plane << 1))
        return r1 == kIn ? a : ComplementTree(core, a);
    }
    const Node& N = core.nodes.Get(a);
    const HalfSpace h = N.plane << 1;  // behind h = N.below
    const NodeId below = N.below, above = N.above;
    NodeId tIn = kNull, tOut = kNull;
    if (region.Push(h)) {
      tIn = Merge(below, b, op);
      region.Pop();
    }
    if (region.Push(Flip(h))) {
      tOut = Merge(above, b, op);
      region.Pop();
    }
    if (tIn == kNull) return tOut;
    if (tOut == kNull) return tIn;
    return core.nodes.MakeNode(h, tIn, tOut);
  }
};
}  // namespace

NodeId MergeTrees(Core& core, NodeId a, NodeId b, OpTable op, KernelStats* stats,
                  const std::array<HalfSpace, 6>* box, const double* center, Copies copies) {
  Merger m{core,
           Region(&core.planes, box ? *box : core.box, box ? center : core.boxCenter, core.scale),
           copies};
  NodeId r = m.Merge(a, b, op);
  if (r == kNull) r = kOut;  // the whole box is empty: cannot happen for a box with volume
  if (stats) {
    stats->mergeCalls += m.calls;
    stats->lpCalls += m.region.stats.calls;
    stats->lpWitnessHits += m.region.stats.witnessHits;
    stats->lpSolves += m.region.stats.solves;
    stats->prunedRegions += m.region.stats.pruned;
    stats->uncertified += m.region.stats.uncertified;
  }
  return r;
}

NodeId ComplementTree(Core& core, NodeId a) {
  if (a == kIn) return kOut;
  if (a == kOut) return kIn;
  auto it = core.complementMemo.find(a);
  if (it != core.complementMemo.end()) return it->second;
  const Node N = core.nodes.Get(a);
  NodeId r = core.nodes.MakeNode(N.plane << 1, ComplementTree(core, N.below),
                                 ComplementTree(core, N.above));
  core.complementMemo.emplace(a, r);
  core.complementMemo.emplace(r, a);
  return r;
}

}  // namespace bspcsg::kernel
