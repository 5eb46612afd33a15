// geom/minkowski.h — 3D Minkowski sum as convex pieces whose union is the result.
#pragma once
#include <vector>

#include "bspcsg/mesh.h"
#include "geom/result.h"

namespace bspcsg::geom {

// Is the closed mesh convex? Every edge locally convex, folds up to a rounding-level tolerance
// allowed (see minkowski.cpp); open or non-manifold meshes: false.
bool IsConvex(const PolyMesh& mesh);

// Supported cases:
//  * a and b convex: one piece, Hull3D of all pairwise vertex sums;
//  * exactly one of them non-convex (say a; the sum is commutative): for every triangle t of a,
//    Hull3D(t ⊕ b), plus a translated by b's first vertex (fills a's interior); the caller
//    unions the pieces with the exact kernel;
//  * both non-convex: error (decompose one of them into convex parts first).
// Empty operands give an empty list. Degenerate triangles of a (zero area) are skipped.
// More vertex sums than kMaxMinkowskiSums (|a| × |b| when both are convex, 3 × triangles ×
// |convex| otherwise) is an error naming the limit: two $fn = 200 spheres would need 4e8 sums
// (~10 GB) before the hulls even start.
inline constexpr double kMaxMinkowskiSums = 1e7;
// With a non-convex operand the pieces (one hull per convex planar patch of its triangles) are
// unioned by the kernel, at ~70 us per vertex sum (they overlap their neighbours): sphere($fn=40)
// minus cube(10) ⊕ sphere($fn=16), 1442 triangles in 1258 patches, 3.6e5 sums: 25 s and 0.6 GB
// (one hull per triangle: 5.5e5 sums, 88 s, 1.3 GB; OpenSCAD 2021.01, which decomposes the
// solid into a few convex parts, 1.9 s). Beyond kMaxMinkowskiPieceSums (Σ patch vertices ×
// |convex|) it is an error: under kMaxMinkowskiSums the same model could run for half an hour.
inline constexpr double kMaxMinkowskiPieceSums = 4e5;
Result<std::vector<PolyMesh>> Minkowski(const PolyMesh& a, const PolyMesh& b);

}  // namespace bspcsg::geom
