// cli/fold.h — folds an evaluated CSG DAG into one collapsed solid BSP and its boundary mesh.
//
// Two phases. Lowering: transforms are pushed down to the primitives (exactly: each leaf mesh
// is built in world coordinates), 2D subtrees are evaluated with the 2D library and extruded,
// hull/minkowski/projection/resize are resolved (a sub-fold where they need a 3D result); the
// outcome is a plan of booleans over leaf meshes, each distinct (node, transform) once. Folding:
// one grid over the bounding box of all leaves; an instance of a DAG node whose transform is an
// earlier instance's composed with a signed axis permutation and whole grid steps is that
// instance's exact image (Kernel::Transform), not rebuilt; the rest becomes tasks (leaf → BSP,
// binary booleans, n-ary ones as k-d-ordered balanced trees, images), each in its own Kernel,
// run on `jobs` threads and imported into their users' kernels. Tasks and kernels depend only
// on the plan, so the output is byte-identical for every `jobs`.
#pragma once
#include <cstddef>
#include <functional>
#include <string>

#include "bspcsg/kernel.h"
#include "bspcsg/mesh.h"
#include "eval/csg.h"
#include "geom/polygon2d.h"

namespace bspcsg::cli {

struct FoldStats {
  size_t leaves = 0, booleans = 0;  // leaf meshes built into BSPs, binary booleans run
  size_t naryParts = 0;  // parts of the output's n-ary union or intersection (Kernel::BooleanN)
  size_t transformReuses = 0;       // instances made as exact grid images of an earlier one
  size_t transformFallbacks = 0;    // images that left the grid (those instances were built)
  size_t tasks = 0;                 // units of work (builds, booleans, images): progress total
  SolidSizes sizes;
  KernelStats kernel;
  double gridStep = 0;
  double secondsLower = 0, secondsFold = 0;
  // Run time of all tasks summed, and of the longest chain of dependent tasks: with enough idle
  // cores the tasks take about secondsCriticalPath (secondsFold adds the final ToMesh).
  double secondsTasks = 0, secondsCriticalPath = 0;
};

struct FoldResult {
  TriMesh mesh;               // closed 2-manifold, triangleMaterial indexes mesh.materials
  int dim = 3;                // 2: the top level is 2D (shape, no mesh); 0: empty
  geom::Polygon2d shape;      // dim 2: sanitised (quantised to 1/65536, outer CCW, holes CW)
  std::string error;          // non-empty: the model could not be built
  front::SourceLoc errorLoc;  // the instantiation the error comes from (when known)
  // Leaves lost to grid snapping (the instantiation, the message), in a -j independent order.
  std::vector<std::pair<front::SourceLoc, std::string>> warnings;
  FoldStats stats;
};

struct FoldOptions {
  int jobs = 1;  // threads for independent tasks (<= 0: all cores); output is the same for all
  // Called on the calling thread as work completes (done <= total; total may grow while the
  // plan is lowered). Used for the CLI's progress bar; may be empty.
  std::function<void(size_t done, size_t total)> progress;
  // stats.sizes: the result's BSP. The last boolean's tree is otherwise never merged (only its
  // boundary is meshed: ResultTree::kOnDemand), so asking for its size costs that merge.
  bool treeSizes = false;
};

FoldResult FoldDag(const eval::Node& root, const FoldOptions& options = {});

}  // namespace bspcsg::cli
