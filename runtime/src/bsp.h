// bsp.h — the hash-consed solid-BSP node arena (Alg. 1 as a property of MakeNode) and the
// plane-based convex polygons that carry every solid's boundary.
//
// Notation: node 0 is OUT, node 1 is IN. An internal node stores an unflipped plane p and
// two children: `below` (p's n·x + d < 0 side) and `above`. MakeNode(h, in, out) takes a
// half-space h (in = behind h) and canonicalises, so (h, A, B) and (Flip(h), B, A) are one node,
// make(h, A, A) = A, and equal triples share one id: every tree is collapsed as it is built.
#pragma once
#include <cstdint>
#include <vector>

#include "geometry.h"
#include "small_vec.h"

namespace bspcsg::kernel {

using NodeId = uint32_t;
constexpr NodeId kOut = 0;
constexpr NodeId kIn = 1;
inline bool IsLeaf(NodeId n) { return n <= kIn; }

struct Node {  // 16 bytes
  uint32_t plane;
  NodeId below;
  NodeId above;
  uint32_t height;  // longest path to a leaf (leaves: 0)
};

class NodeArena {
 public:
  NodeArena();
  NodeId MakeNode(HalfSpace h, NodeId in, NodeId out);
  const Node& Get(NodeId n) const { return nodes_[n]; }
  size_t Size() const { return nodes_.size(); }
  uint32_t Height(NodeId n) const { return nodes_[n].height; }
  // The child holding the points where Eval(h) < 0 / > 0, for the node's own plane.
  NodeId Behind(NodeId n, HalfSpace h) const {
    const Node& N = nodes_[n];
    return IsFlipped(h) ? N.above : N.below;
  }
  NodeId InFront(NodeId n, HalfSpace h) const {
    const Node& N = nodes_[n];
    return IsFlipped(h) ? N.below : N.above;
  }

 private:
  void Grow();
  PodVector<Node> nodes_;
  std::vector<uint32_t> slots_;  // open addressing: node id + 1, 0 = empty
  size_t mask_ = 0;
};

// A convex polygon on the oriented support plane `support` (outward normal: the solid is
// behind it). v[i] → v[i+1] runs along edge plane e[i]; the polygon is behind every e[i].
struct Poly {
  HalfSpace support;
  uint32_t tag;  // material of the source face
  SmallVec<VertexId, 8> v;
  SmallVec<HalfSpace, 8> e;
};

enum class PolySide : uint8_t { kBack, kFront, kSpanning, kCoplanar };

// Classifies `p` against h; when spanning, splits it exactly into the part behind h (back)
// and in front of h (front). New vertices are intersections (support, edge, h).
PolySide SplitPoly(const Poly& p, HalfSpace h, VertexTable& verts, Poly* back, Poly* front);
// The same with the sides of p's vertices already known (side[i] = verts.Side(h, p.v[i])).
PolySide SplitPolySided(const Poly& p, HalfSpace h, VertexTable& verts, const int8_t* side,
                        Poly* back, Poly* front);
PolySide ClassifyPoly(const Poly& p, HalfSpace h, const VertexTable& verts, int* spanCount);
void FlipPoly(Poly* p);

}  // namespace bspcsg::kernel
