// geom/clipper_bridge.h — private: Polygon2d ⇄ Clipper paths, mirroring OpenSCAD 2021.01's
// ClipperUtils (scale 2^16, truncation toward zero, CleanPolygon on the way back).
#pragma once
#include <clipper.hpp>

#include "geom/polygon2d.h"

namespace bspcsg::geom::clip {

// Throws nothing; fails (false) if a coordinate is non-finite or beyond kMaxClipperCoord.
bool ToPath(const Outline2d& outline, bool keepOrientation, ClipperLib::Path* out);
bool ToPaths(const Polygon2d& poly, ClipperLib::Paths* out);
// PolyTree (pre-order) → sanitised Polygon2d; outlines cleaned, < 3 vertices dropped.
Polygon2d FromTree(const ClipperLib::PolyTree& tree);
// Even-odd union of the paths (ClipperUtils::sanitize).
void SanitizeTree(const ClipperLib::Paths& paths, ClipperLib::PolyTree* out);
// The paths of a shape as OpenSCAD feeds them to a boolean: sanitised first if needed.
bool SanitizedPaths(const Polygon2d& poly, ClipperLib::Paths* out);
// Non-zero union of the inputs (the first one the subject, as OpenSCAD adds them). Up to
// kMinClusteredUnion inputs: one Clipper run, as OpenSCAD. Beyond it, inputs whose x extents
// do not touch are unioned in separate runs (Clipper's scanline is quadratic in the shapes side
// by side: 10000 glyphs of one text() took minutes); the same set, outlines grouped by run.
inline constexpr size_t kMinClusteredUnion = 64;
Polygon2d UnionPaths(const std::vector<ClipperLib::Paths>& inputs);
// FromTree(SanitizeTree(paths)), with the same grouping of the paths beyond kMinClusteredUnion.
Polygon2d Sanitized(const ClipperLib::Paths& paths);

}  // namespace bspcsg::geom::clip
