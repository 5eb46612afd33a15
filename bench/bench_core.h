// bench/bench_core.h — a bare kernel::Core for benchmarks that must reach below the public
// Kernel API: the grid and bounding box set up as Kernel's constructor does, mesh import into
// exact plane-based polygons, BSP construction, tree sizes and exact point membership.
// Only Core, NodeArena, PlaneTable, VertexTable, Poly, BuildBsp and MergeTrees are used.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "bspcsg/kernel.h"
#include "bspcsg/mesh.h"
#include "internal.h"

namespace bspcsg::bench {

class BenchCore {
 public:
  explicit BenchCore(const Box& bounds);
  kernel::Core& Core() { return core_; }
  const kernel::Core& Core() const { return core_; }
  kernel::GridPoint ToGrid(const Vec3& p) const;
  double GridStep() const { return step_; }
  const int64_t* Lo() const { return lo_; }
  const int64_t* Hi() const { return hi_; }

  // Mesh → exact polygons: every face is fan-triangulated after snapping (so non-planar faces
  // are fine); triangles that snap to a line are dropped. Returns false when none is left.
  bool Polygons(const PolyMesh& mesh, uint32_t tag, std::vector<kernel::Poly>* out);
  // Mesh → BSP (kernel::BuildBsp with the given heuristic). kOut for an empty mesh.
  kernel::NodeId Build(const PolyMesh& mesh, Heuristic heuristic, uint32_t seed = 0x5eed);

 private:
  kernel::Core core_;
  double step_ = 1;
  int64_t lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};
};

// Uncollapsed size (every path expanded), distinct nodes reachable (collapsed) and height.
using kernel::TreeSizes;  // the kernel's own size walk (internal.h)

// Exact membership of a grid point: the kernel's own descent (kernel::ClassifyPoint).
Membership ClassifyGrid(const kernel::Core& core, kernel::NodeId root, const kernel::GridPoint& g);

// Generated closed meshes (outward, CCW), so smoke tests need no mesh files.
PolyMesh BoxMesh(Vec3 lo, Vec3 hi);
// Surface of revolution about z of a profile (r, z) running from the bottom pole (r = 0) to the
// top pole (r = 0), with `segments` around.
PolyMesh RevolveMesh(const std::vector<std::array<double, 2>>& profile, int segments);
PolyMesh SphereMesh(Vec3 c, double r, int segments, int rings);
PolyMesh TorusMesh(Vec3 c, double major, double minor, int segments, int sides);
// A mushroom: a sphere cap on a cylinder stem (about 1100 faces with the defaults).
PolyMesh MushroomMesh(Vec3 base, double height, int segments = 36);
// Uniform scale and translation: the mesh's bounding box is centred on `center` with its
// largest side equal to `size`.
void Normalize(PolyMesh* mesh, Vec3 center, double size);

}  // namespace bspcsg::bench
