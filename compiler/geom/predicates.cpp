// geom/predicates.cpp — filtered exact orientation predicates (double filter, rational fallback).
#include "geom/predicates.h"

#include <boost/multiprecision/cpp_int.hpp>
#include <cfloat>
#include <cmath>

namespace bspcsg::geom::pred {
namespace {
using Rat = boost::multiprecision::cpp_rational;
constexpr double kEps = DBL_EPSILON / 2;  // unit roundoff
// Shewchuk's static bounds for the naive determinant (valid when no overflow/underflow occurs).
constexpr double kOrient2Bound = (3.0 + 16.0 * kEps) * kEps;
constexpr double kOrient3Bound = (7.0 + 56.0 * kEps) * kEps;

int Sign(const Rat& r) { return r.sign(); }
}  // namespace

int Orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  double l = (a[0] - c[0]) * (b[1] - c[1]);
  double r = (a[1] - c[1]) * (b[0] - c[0]);
  double det = l - r;
  double bound = kOrient2Bound * (std::fabs(l) + std::fabs(r));
  if (std::isfinite(det) && std::fabs(det) > bound && std::fabs(det) > 1e-290)
    return det > 0 ? 1 : -1;
  Rat ax(a[0]), ay(a[1]), bx(b[0]), by(b[1]), cx(c[0]), cy(c[1]);
  return Sign((ax - cx) * (by - cy) - (ay - cy) * (bx - cx));
}

int Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // det[b−a, c−a, d−a] = det[a−d, b−d, c−d] (same sign, as in Shewchuk with reversed convention).
  double adx = a[0] - d[0], ady = a[1] - d[1], adz = a[2] - d[2];
  double bdx = b[0] - d[0], bdy = b[1] - d[1], bdz = b[2] - d[2];
  double cdx = c[0] - d[0], cdy = c[1] - d[1], cdz = c[2] - d[2];
  double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  double cdxady = cdx * ady, adxcdy = adx * cdy;
  double adxbdy = adx * bdy, bdxady = bdx * ady;
  double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  double perm = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * std::fabs(adz) +
                (std::fabs(cdxady) + std::fabs(adxcdy)) * std::fabs(bdz) +
                (std::fabs(adxbdy) + std::fabs(bdxady)) * std::fabs(cdz);
  // det[a−d, b−d, c−d] = −det[b−a, c−a, d−a]·(−1)^? — fixed by the sign convention below.
  int s;
  if (std::isfinite(det) && std::fabs(det) > kOrient3Bound * perm && std::fabs(det) > 1e-290) {
    s = det > 0 ? 1 : -1;
  } else {
    Rat Ax = Rat(a[0]) - Rat(d[0]), Ay = Rat(a[1]) - Rat(d[1]), Az = Rat(a[2]) - Rat(d[2]);
    Rat Bx = Rat(b[0]) - Rat(d[0]), By = Rat(b[1]) - Rat(d[1]), Bz = Rat(b[2]) - Rat(d[2]);
    Rat Cx = Rat(c[0]) - Rat(d[0]), Cy = Rat(c[1]) - Rat(d[1]), Cz = Rat(c[2]) - Rat(d[2]);
    Rat e = Az * (Bx * Cy - Cx * By) + Bz * (Cx * Ay - Ax * Cy) + Cz * (Ax * By - Bx * Ay);
    s = Sign(e);
  }
  // det[a−d, b−d, c−d] is the volume sign of tetra (d; a, b, c) = −sign of det[b−a, c−a, d−a].
  return -s;
}

}  // namespace bspcsg::geom::pred
