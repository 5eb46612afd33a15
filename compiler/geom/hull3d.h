// geom/hull3d.h — exact 3D convex hull of double points (hull() of 3D children).
#pragma once
#include <vector>

#include "bspcsg/mesh.h"
#include "geom/result.h"

namespace bspcsg::geom {

// Quickhull with exact orientation predicates (filtered, rational fallback): every vertex of
// the result is an input point and a strict hull vertex (no collinear or coplanar extras).
// Facets are triangulated (coplanar triangles are not merged). Output: closed, outward-oriented.
// Fewer than 4 non-coplanar points: an empty mesh with an error ("no volume").
Result<PolyMesh> Hull3D(const std::vector<Vec3>& points);

}  // namespace bspcsg::geom
