// geom/surface.h — surface(): a height map (.dat text matrix or PNG image) as OpenSCAD 2021.01's
// SurfaceNode builds it: four triangles per cell to the cell's mean height, vertical sides down
// to min(0, smallest value − 1), one bottom polygon.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geom/result.h"

namespace bspcsg::geom {

struct HeightMap {
  int rows = 0, columns = 0;
  std::vector<double> z;  // rows × columns, row r at y = r (row 0 is the first line / the
                          // bottom row of the image); missing .dat entries are 0
  double At(int r, int c) const { return z[static_cast<size_t>(r) * columns + c]; }
};

// PNG (by its signature) or .dat, as OpenSCAD reads them. PNG: RGBA 8 bit, z = 100/255 ·
// (0.2126 R + 0.7152 G + 0.0722 B), or 100/255 · (1 − that) with invert (OpenSCAD 2021.01's
// formula). .dat: whitespace-separated numbers, blank lines and '#' lines skipped, reading
// stops at the first token that is not a number (`warning` says so); invert is ignored.
Result<HeightMap> ReadHeightMap(const std::string& path, bool invert, std::string* warning);

// The closed solid, vertices shared, faces clockwise seen from outside (polyhedron() order).
// Fewer than 2 rows or columns: no solid (empty lists).
struct SurfaceMesh {
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<int64_t>> faces;
};
SurfaceMesh SurfaceSolid(const HeightMap& map, bool center);

}  // namespace bspcsg::geom
