// internal.h — the private core shared by the kernel's phases (one .cpp each):
//   build.cpp     mesh polygons → BSP (autopartition heuristics)
//   merge.cpp     Alg. 2 merge with the region LP (region.cpp), complement
//   boundary.cpp  incremental boundary clipping of ∂A against B and ∂B against A
//   extract.cpp   the boundary of a tree from its own planes (fallback of ToMesh)
//   assemble.cpp  fragments → welded, T-junction-free, triangulated 2-manifold mesh
//   kernel.cpp    the public API (bspcsg/kernel.h)
#pragma once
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
    case Op::kUnion: return 0b1110;
    case Op::kIntersection: return 0b1000;
    case Op::kDifference: return 0b0100;  // a ∧ ¬b: bit (1*2+0)
    case Op::kXor: return 0b0110;
  }
  return 0;
}
inline NodeId Apply(OpTable t, NodeId a, NodeId b) { return (t >> (a * 2 + b)) & 1; }
inline OpTable Transpose(OpTable t) {  // t^T(a, b) = t(b, a)
  return OpTable((t & 0b1001) | ((t & 0b0010) << 1) | ((t & 0b0100) >> 1));
}

struct Core {
  PlaneTable planes;
  VertexTable verts{&planes};
  NodeArena nodes;
  std::array<HalfSpace, 6> box{};
  double boxCenter[3] = {0, 0, 0};
  double scale = 1;
  std::unordered_map<NodeId, NodeId> complementMemo;
};

NodeId BuildBsp(Core& core, std::vector<Poly> polys, Heuristic heuristic, uint64_t seed);
NodeId MergeTrees(Core& core, NodeId a, NodeId b, OpTable op, KernelStats* stats);
NodeId ComplementTree(Core& core, NodeId a);
// Uncollapsed tree size, distinct reachable nodes and height of the tree under root.
SolidSizes TreeSizes(const Core& core, NodeId root);

// Fragments of ∂A kept in ∂(A op B) (asA) or of ∂B (B's faces, classified in A's tree).
void ClipBoundary(Core& core, const std::vector<Poly>& faces, NodeId other, OpTable op,
                  bool facesAreA, std::vector<Poly>* out);

// True when every piece of every face separates OUT (in front) from IN (behind) in `root`:
// the faces are the tree's boundary, as booleans assume. False for a self-intersecting input.
bool BoundaryMatchesTree(Core& core, const std::vector<Poly>& faces, NodeId root);
// The cheap version: one point per face (its first three vertices' centroid), O(depth) each.
bool CentroidsMatchTree(const Core& core, const std::vector<Poly>& faces, NodeId root);

// The boundary of the IN cells of `root` from the tree alone (extract.cpp): always closed;
// the fallback when the incremental boundary does not assemble to a closed mesh. Materials
// come from `hint` (faces on the same plane).
std::vector<Poly> ExtractBoundary(Core& core, NodeId root, const std::vector<Poly>& hint);

double CellVolume(const Core& core, NodeId root, const int64_t lo[3], const int64_t hi[3]);

TriMesh AssembleMesh(Core& core, const std::vector<Poly>& faces, double gridStep);

}  // namespace bspcsg::kernel
