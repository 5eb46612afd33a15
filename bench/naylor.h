// bench/naylor.h — the baseline merge of Table 2: BSP tree merging in the style of Naylor,
// Amanatides & Thibault 1990, where the emptiness of a cell is decided by polygon clipping
// (the method the paper's Alg. 2 replaces with an LP).
//
// Same recursion as the kernel's MergeTrees (insert B into the taller A, dominance leaves,
// MakeNode collapse), same node arena and input trees: only the feasibility test differs.
// For each partition plane h of A met inside the current cell R (the intersection of the
// partitions above it, starting from the kernel's bounding box), the test builds the
// "enormous polygon" of h (the box's cross-section on h, projected along h's dominant axis)
// and clips it against every half-space of R with the kernel's exact SplitPoly. If a piece
// with area survives, h cuts R's interior and both sides are merged; otherwise R's interior
// lies on one side of h, read from a facet polygon of R kept on a stack. Cost per node:
// |R| clips of a polygon (the paper's O(d h^(1 + floor((d-1)/2))) for Naylor's partitioning).
#pragma once
#include <cstdint>
#include <vector>

#include "internal.h"

namespace bspcsg::bench {

struct NaylorStats {
  uint64_t mergeCalls = 0;
  uint64_t sideTests = 0;      // partition planes tested against a cell
  uint64_t clips = 0;          // SplitPoly calls on partition polygons
  uint64_t oneSided = 0;       // tests that found the cell on one side only (a side pruned)
  double uncollapsedSize = 0;  // nodes of the result built without collapse (Alg. 1 off)
};

// A op B on the kernel's core, exact. The result is a collapsed tree in core.nodes.
kernel::NodeId NaylorMerge(kernel::Core& core, kernel::NodeId a, kernel::NodeId b,
                           kernel::OpTable op, NaylorStats* stats = nullptr);

// Trees with Alg. 1 off, for Table 1's "No Collapse" of a repeated operation: nodes are
// appended as they are made (no sharing, make(h, X, X) kept), so an operation's uncollapsed
// result feeds the next one as it is. Ids 0 and 1 are OUT and IN.
class PlainTrees {
 public:
  kernel::Node Get(kernel::NodeId n) const { return nodes_[n]; }
  uint32_t Height(kernel::NodeId n) const { return nodes_[n].height; }
  kernel::NodeId Make(kernel::HalfSpace h, kernel::NodeId in, kernel::NodeId out);
  // A copy of a collapsed tree with every shared subtree expanded.
  kernel::NodeId Expand(const kernel::NodeArena& arena, kernel::NodeId n);
  double Size(kernel::NodeId n) const;  // nodes, leaves included (each occurrence)

 private:
  std::vector<kernel::Node> nodes_{{0, kernel::kOut, kernel::kOut, 0},
                                   {0, kernel::kIn, kernel::kIn, 0}};
};

// The same merge with its result built in `trees` (operands are ids of `trees`).
kernel::NodeId NaylorMergePlain(kernel::Core& core, PlainTrees& trees, kernel::NodeId a,
                                kernel::NodeId b, kernel::OpTable op, NaylorStats* stats = nullptr);

}  // namespace bspcsg::bench
