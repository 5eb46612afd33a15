// geom/primitives.h — OpenSCAD 2021.01 primitives: cube, sphere, cylinder, polyhedron (3D);
// square, circle, polygon (2D). Vertex positions and order are OpenSCAD's (see soup.h).
//
// Errors (negative/NaN/inf sizes, too many fragments, bad polyhedron indices) come back as
// Result::error with an empty value — what OpenSCAD renders in those cases — so a caller that
// wants OpenSCAD's leniency can print the message as a warning and go on. A zero size is not an
// error: the result is simply empty.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "bspcsg/mesh.h"
#include "geom/fragments.h"
#include "geom/polygon2d.h"
#include "geom/result.h"

namespace bspcsg::geom {

Result<PolyMesh> Cube(const Vec3& size, bool center);
Result<PolyMesh> Sphere(double r, const FragmentParams& fp);
// Cone/frustum when r1 != r2; a zero radius end becomes one apex vertex.
Result<PolyMesh> Cylinder(double h, double r1, double r2, bool center, const FragmentParams& fp);
// `faces` as OpenSCAD takes them: clockwise seen from outside (they are reversed here). A
// closed, consistently wound polyhedron whose faces all turn the other way encloses the same
// solid and is turned right side out (its signed volume was negative).
// Every index must be in range and every face must have ≥ 3 vertices.
Result<PolyMesh> Polyhedron(const std::vector<Vec3>& points,
                            const std::vector<std::vector<int64_t>>& faces);

Result<Polygon2d> Square(const Vec2& size, bool center);
Result<Polygon2d> Circle(double r, const FragmentParams& fp);
// No paths: one outline through all points. Several paths: even-odd fill (holes). The result is
// sanitised through Clipper immediately, as OpenSCAD 2021.01 does (coordinates quantised).
Result<Polygon2d> Polygon(const std::vector<Vec2>& points,
                          const std::optional<std::vector<std::vector<int64_t>>>& paths);

// The circle OpenSCAD's primitives share: n points from +X counter-clockwise, exact-degree trig.
std::vector<Vec2> CirclePoints(double r, int n);

}  // namespace bspcsg::geom
