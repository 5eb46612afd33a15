// geom/svg_path.h — private to the SVG reader (svg.cpp): SVG path data and the basic shapes
// flattened into point lists the way OpenSCAD 2021.01's libsvg does it: fixed segment counts
// (Béziers kSvgCurveSteps, circles and ellipses kSvgEllipsePoints, rounded-rect corners
// kSvgCornerPoints, arcs |Δθ|/18° + 4), independent of $fn/$fa/$fs. Coordinates are user
// units, before any transform. Errors carry the byte offset of the offending character within
// the attribute value.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "geom/polygon2d.h"

namespace bspcsg::geom::svg {

inline constexpr int kSvgCurveSteps = 20;     // points per quadratic / cubic Bézier segment
inline constexpr int kSvgEllipsePoints = 40;  // points of a circle or an ellipse
inline constexpr int kSvgCornerPoints = 10;   // points of one rounded corner of a rect (0°..90°)
// Most points one file may produce (beyond: an error, before memory runs out).
inline constexpr size_t kMaxSvgPoints = size_t(1) << 24;

struct Subpath {
  std::vector<Vec2> points;
  // A closepath came before the end of this subpath, in it or in an earlier one: 2021.01 fills
  // every subpath after the first Z, whatever its ends ("M0 0 h9 v9 z M20 0 h9" fills both).
  bool closed = false;
};

// A syntax error in an attribute value: `at` = byte offset within that value.
struct SyntaxError {
  size_t at;
  std::string message;
};

// Adds to *budget the points produced and fails (SyntaxError{0, ...}) when it passes
// kMaxSvgPoints.
struct PointBudget {
  size_t used = 0;
  void Take(size_t n);
};

// The subpaths of `d` (M L H V C S Q T A Z, absolute and relative, implicit repeats; numbers as
// the SVG grammar: "1.5e-3", "-.5.5" = -.5 .5, compact arc flags). Z appends the subpath's first
// point. Throws SyntaxError.
std::vector<Subpath> ParsePathData(std::string_view d, PointBudget* budget);

// The points of a polyline/polygon `points` attribute (pairs; an odd count is an error).
std::vector<Vec2> ParsePoints(std::string_view s, PointBudget* budget);

// Numbers of an attribute (a list, commas or blanks between): the values, in order.
std::vector<double> ParseNumberList(std::string_view s);

// A length: number and unit (the unit text after the number, trimmed; "" when none). False if
// `s` does not start with a number.
bool ParseLength(std::string_view s, double* value, std::string* unit);

// Closed outlines of the basic shapes (first point repeated at the end, as libsvg).
std::vector<Vec2> EllipsePoints(double cx, double cy, double rx, double ry);
std::vector<Vec2> RectPoints(double x, double y, double w, double h, double rx, double ry);

}  // namespace bspcsg::geom::svg
