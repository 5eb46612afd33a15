// geom/svg.h — SVG drawings as 2D shapes, read as OpenSCAD 2021.01's import() (libsvg) does.
// Elements: path (every command), rect (rx/ry), circle, ellipse, line, polyline, polygon, inside
// svg/g/a/switch with their transforms (matrix, translate, scale, rotate about a centre, skewX,
// skewY, lists). Closed subpaths are filled even-odd within their element, elements are
// unioned (non-zero); open subpaths (ends more than 0.1 apart, and no Z earlier in the path),
// polylines and lines are their stroke outline instead (stroke-width a plain number, default
// 1, below 0.01 taken as 1; caps butt / round / square, the default square; miter joins),
// whatever fill and stroke say. Attribute values decode XML's references. Curves use fixed
// segment counts (svg_path.h), not $fn/$fa/$fs. Units: with no viewBox one user unit is 1 mm
// and y is flipped about the height in mm; with a viewBox, width/height (px at `dpi`, pt, pc,
// mm, cm, in; % = the viewBox size in mm; absent = the viewBox size in px) scale it, with
// preserveAspectRatio. Like 2021.01, the viewBox's y offset is added, not subtracted. <defs>
// (and clipPath, mask, marker, pattern, symbol) are not drawn; text, image, use and
// foreignObject are ignored with a warning (2021.01 ignores them silently). Malformed files
// (XML, path data, numbers out of range, nesting beyond kMaxSvgDepth, more than kMaxSvgPoints)
// give one error "FILE:line:col: message".
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "geom/polygon2d.h"
#include "geom/result.h"

namespace bspcsg::geom {

inline constexpr size_t kMaxSvgDepth = 256;  // element nesting

struct SvgOptions {
  double dpi = 72;      // px per inch (import's dpi; OpenSCAD 2021.01's default)
  bool center = false;  // centre the bounding box on the origin
};

// The shape, sanitised (quantised as OpenSCAD's union of the elements). `warnings` receives the
// ignored elements, once per kind.
Result<Polygon2d> ReadSvg(const std::string& path, const SvgOptions& options,
                          std::vector<std::string>* warnings);
// The same from the file's contents; `shownName` prefixes messages.
Result<Polygon2d> ParseSvg(std::string_view data, const std::string& shownName,
                           const SvgOptions& options, std::vector<std::string>* warnings);

}  // namespace bspcsg::geom
