// geom/triangulate.h — ear-clipping triangulation of a 2D shape with holes (extrusion caps).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "geom/polygon2d.h"

namespace bspcsg::geom {

using Tri = std::array<uint32_t, 3>;

// Triangulates the filled region of `shape` (outer outlines and the holes inside them, told
// apart by orientation: positive area = outer). Indices refer to the concatenation of all
// outlines' vertices in order; triangles are counter-clockwise. Holes are bridged to their
// outer outline, then ears are clipped with exact orientation tests. Every outline vertex is
// used, so the cap shares every edge with the side walls (no T-junctions).
std::vector<Tri> TriangulateShape(const Polygon2d& shape);

}  // namespace bspcsg::geom
