// geom/dxf.h — DXF drawings as 2D shapes, read as OpenSCAD 2021.01's DxfData does: LINE,
// LWPOLYLINE, POLYLINE/VERTEX, CIRCLE, ARC, ELLIPSE and INSERT of BLOCKS, points snapped to a
// 2^-10 grid, segments chained into paths (open paths closed), even-odd fill downstream.
#pragma once
#include <string>
#include <vector>

#include "geom/fragments.h"
#include "geom/polygon2d.h"
#include "geom/result.h"

namespace bspcsg::geom {

struct DxfOptions {
  std::string layer;                // "" → every layer
  double originX = 0, originY = 0;  // subtracted from entity coordinates (import's origin)
  double scale = 1;                 // applied after the origin
  FragmentParams fp;                // circles, arcs and ellipses
};

// The outlines, unsanitised (polygon() paths). `warnings` receives OpenSCAD's messages
// (unsupported entities, illegal group codes).
Result<Polygon2d> ReadDxf(const std::string& path, const DxfOptions& options,
                          std::vector<std::string>* warnings);

}  // namespace bspcsg::geom
