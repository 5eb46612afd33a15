// geom/predicates.h — private: exact orientation signs on double coordinates. A floating-point
// filter with Shewchuk's static error bound answers almost always; uncertain cases are decided
// exactly with rational arithmetic (every double is a rational).
#pragma once
#include "bspcsg/mesh.h"
#include "geom/polygon2d.h"

namespace bspcsg::geom::pred {

// Sign of det[b−a, c−a]: +1 when a, b, c turn counter-clockwise.
int Orient2d(const Vec2& a, const Vec2& b, const Vec2& c);
// Sign of det[b−a, c−a, d−a]: +1 when d lies on the side of plane (a, b, c) that a
// counter-clockwise (a, b, c) faces (right-hand rule), −1 on the other side.
int Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

}  // namespace bspcsg::geom::pred
