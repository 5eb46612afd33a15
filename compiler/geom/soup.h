// geom/soup.h — polygon soup (OpenSCAD's PolySet) and its conversion to an indexed PolyMesh.
#pragma once
#include <vector>

#include "bspcsg/mesh.h"

namespace bspcsg::geom {

// Faces as coordinate lists, counter-clockwise seen from outside, in OpenSCAD's emission order.
using Soup = std::vector<std::vector<Vec3>>;

// Indexes a soup the way OpenSCAD 2021.01's OFF/STL exporters do: vertices merged by exact
// equality (-0 == +0; the first occurrence's bits are kept) and numbered by first appearance
// over the faces in order. Consecutive repeated vertices inside a face are removed and faces
// left with fewer than 3 vertices are dropped, so coincident points (a cone apex) become one.
PolyMesh IndexSoup(const Soup& soup);

}  // namespace bspcsg::geom
