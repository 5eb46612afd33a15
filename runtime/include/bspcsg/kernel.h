// bspcsg/kernel.h — the one public header of the exact solid-BSP geometry kernel.
//
// A Kernel owns one integer grid (a power-of-two step chosen from the model's bounding box so
// that every coordinate fits in kGridBits bits), one plane table and one hash-consed node arena.
// Solids are values: a collapsed BSP root plus the boundary as exact plane-based polygons.
// Every geometric decision is exact; only ToMesh rounds (exact point → nearest double).
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bspcsg/mesh.h"

namespace bspcsg {

enum class Op : uint8_t { kUnion, kIntersection, kDifference, kXor };
enum class Membership : uint8_t { kOutside, kInside, kOnBoundary };

// Mesh → BSP splitting-plane choice. kAxisBalanced: axis-aligned median splits near the top
// (bounds subtrees, keeps merges local), then the paper's balanced heuristic, then fewest splits.
enum class Heuristic : uint8_t { kFewestSplits, kBalanced, kAxisBalanced };

struct Box {
  Vec3 min{1e300, 1e300, 1e300};
  Vec3 max{-1e300, -1e300, -1e300};
  bool Empty() const { return min[0] > max[0] || min[1] > max[1] || min[2] > max[2]; }
  void Extend(const Vec3& p) {
    for (int i = 0; i < 3; ++i) {
      if (p[i] < min[i]) min[i] = p[i];
      if (p[i] > max[i]) max[i] = p[i];
    }
  }
  void Extend(const Box& b) {
    if (!b.Empty()) { Extend(b.min); Extend(b.max); }
  }
};

struct KernelOptions {
  Heuristic heuristic = Heuristic::kAxisBalanced;
  uint32_t seed = 0x5eed;  // construction randomness is seeded: builds are deterministic
};

struct KernelStats {
  uint64_t mergeCalls = 0;
  uint64_t lpCalls = 0;          // feasibility questions asked
  uint64_t lpWitnessHits = 0;    // answered by the parent's witness point (O(1))
  uint64_t lpSolves = 0;         // answered by an LP solve
  uint64_t prunedRegions = 0;    // certified empty (exact Farkas certificate)
  uint64_t uncertified = 0;      // float said empty, no exact certificate: kept (costs size only)
  uint64_t exactFallbacks = 0;   // predicate evaluations that left the float filter
  uint64_t fragments = 0;        // boundary fragments produced by clipping
  uint64_t boundaryFallbacks = 0;  // ToMesh took the boundary from the tree (see extract.cpp)
  uint64_t separatedBooleans = 0;  // operands an axis plane separates: no merge (Boolean)
  uint64_t lazyTrees = 0;          // mesh solids' trees built on demand (LazyBsp) by a boolean
  double secondsBuild = 0, secondsMerge = 0, secondsBoundary = 0, secondsMesh = 0;
};

enum class Status : uint8_t { kOk, kEmptyMesh, kNonFinite, kOutOfRange, kOpenMesh, kNonManifold };
const char* ToString(Status s);

class Kernel;

// What Boolean does with the result's tree.
enum class ResultTree : uint8_t {
  kMerged,    // merged now (Alg. 2): the result can be an operand, classified, imported
  kOnDemand,  // only the boundary now; the tree is merged when something first asks for it
              // (ToMesh's fallback for a boundary that does not close, Sizes, Classify, ...).
              // For a result that is only meshed: the last boolean of a model.
};

// A solid: value type, cheap to copy. Only meaningful with the Kernel that made it.
class Solid {
 public:
  Solid() = default;
  // Node 0 is OUT, node 1 is IN; a tree not built or merged yet (a mesh solid's, or a
  // ResultTree::kOnDemand result's) is neither.
  bool IsEmpty() const { return !pending_ && root_ == 0; }
  bool IsFull() const { return !pending_ && root_ == 1; }
  uint32_t Root() const { return root_; }  // of a built tree

  // Defined in the kernel only.
  struct Boundary;  // the boundary polygons and their box
  struct Pending;   // a build or merge of the tree not done yet, and its result once done

 private:
  friend class Kernel;
  uint32_t root_ = 0;
  std::shared_ptr<const Boundary> boundary_;
  std::shared_ptr<Pending> pending_;
};

struct SolidSizes {
  uint64_t treeSize = 0;       // nodes of the uncollapsed tree (internal nodes + leaves)
  uint64_t collapsedSize = 0;  // distinct nodes reachable from the root (incl. leaves)
  uint32_t height = 0;
};

class Kernel {
 public:
  static constexpr int kGridBits = 26;  // |coordinate| < 2^25 grid steps; see exact.h budgets
  // BooleanN pairs every operand's box with every other's (quadratic): with more operands than
  // this it takes balanced pairs of Boolean.
  static constexpr size_t kMaxNaryOperands = 256;

  explicit Kernel(const Box& modelBounds, KernelOptions options = {});
  ~Kernel();
  Kernel(const Kernel&) = delete;
  Kernel& operator=(const Kernel&) = delete;

  double GridStep() const;  // a power of two
  int GridExponent() const;

  // Builds a solid from a closed, consistently oriented (outward) polygon mesh.
  // Vertices are snapped to the grid; faces that become degenerate are dropped; non-planar
  // faces are triangulated. On failure returns the status and a one-line message.
  Status FromMesh(const PolyMesh& mesh, uint32_t material, Solid* out, std::string* message);

  Solid Boolean(Op op, const Solid& a, const Solid& b, ResultTree tree = ResultTree::kMerged);
  // The union or intersection of several solids, for a result that is only meshed (its tree is
  // merged on demand, in balanced pairs): each operand's boundary is clipped against the
  // others' trees in turn, the unbuilt ones built only where it reaches them. Other ops,
  // operands without a box, or more than kMaxNaryOperands take balanced pairs of Boolean.
  Solid BooleanN(Op op, const std::vector<Solid>& operands);
  Solid Complement(const Solid& a);  // within the kernel's bounding region

  // Copies a solid made by another kernel into this one (planes, vertices and nodes
  // re-interned exactly, so the result is the same set with the same boundary). Both kernels
  // must have been made with the same bounds (same grid); returns false otherwise. This is
  // how independent subtrees are built on other threads, each in its own kernel. A mesh solid
  // whose tree is not built yet is copied as its faces only unless `shared` (the solid goes to
  // several kernels: its tree is then built once, in `from`, and copied); its tree is built
  // here when first needed, or only in part by a boolean whose result is only meshed.
  bool Import(const Kernel& from, const Solid& s, Solid* out, bool shared = true);

  // The exact image of a solid under y_i = sign[i] * x[axis[i]] + offset[i] (offset in grid
  // units; axis a permutation of 0..2, sign ±1): translations by grid vectors, mirrors and
  // 90-degree rotations, without rebuilding. Returns false when the image leaves the grid.
  bool Transform(const Solid& s, const std::array<int, 3>& axis, const std::array<int, 3>& sign,
                 const std::array<int64_t, 3>& offset, Solid* out);

  // The boundary as a closed, consistently oriented 2-manifold triangle mesh (empty when the
  // solid is empty). triangleMaterial holds the material of each triangle's source face.
  TriMesh ToMesh(const Solid& s);

  Membership Classify(const Solid& s, const Vec3& point) const;
  // Exact-grid variant: point given in grid units.
  Membership ClassifyGrid(const Solid& s, const std::array<int64_t, 3>& point) const;

  // Volume of the IN cells (in model units), integrated over the cells of the tree.
  double CellVolume(const Solid& s);
  SolidSizes Sizes(const Solid& s) const;
  size_t DistinctNodes() const;  // nodes in the arena
  size_t PlaneCount() const;

  KernelStats& Stats();

  // Converts model coordinates to grid units (rounded to nearest) and back.
  std::array<int64_t, 3> ToGrid(const Vec3& p) const;
  Vec3 FromGrid(const std::array<int64_t, 3>& g) const;

  struct Impl;

 private:
  // The solid's tree: its root, or the merge a kOnDemand Boolean left pending, done now (once).
  uint32_t TreeOf(const Solid& s) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bspcsg
