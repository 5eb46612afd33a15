// geom/fragments.cpp — fragment count and exact-degree trig, as OpenSCAD 2021.01 computes them.
#include "geom/fragments.h"

#include <cmath>
#include <string>

namespace bspcsg::geom {
namespace {
constexpr double kGridFine = 0.00000095367431640625;  // 2^-20: OpenSCAD's GRID_FINE
constexpr double kDegToRad = M_PI / 180.0;
constexpr double kSin60 = 0.86602540378443864676;

std::string Num(double v) {
  char buf[64];
  snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Reduces x to [0, 360) the way OpenSCAD does (only when outside).
double Reduce(double x) {
  if (!(x < 360.0 && x >= 0.0)) x -= 360.0 * std::floor(x / 360.0);
  return x;
}
}  // namespace

Result<int> Fragments(double r, double fn, double fs, double fa) {
  if (r < kGridFine || std::isinf(fn) || std::isnan(fn)) return Success(3);
  double n;
  if (fn > 0.0) {
    n = fn >= 3 ? std::trunc(fn) : 3;
  } else {
    n = std::ceil(std::fmax(std::fmin(360.0 / fa, r * 2 * M_PI / fs), 5));
  }
  if (std::isnan(n))
    return Result<int>::Fail("cannot compute the number of fragments ($fa=" + Num(fa) +
                             ", $fs=" + Num(fs) + ")");
  if (n > kMaxFragments)
    return Result<int>::Fail("too many fragments: " + Num(n) + " (limit kMaxFragments = " +
                             std::to_string(kMaxFragments) + "; check $fn/$fa/$fs)");
  return Success(static_cast<int>(n));
}

std::string TooManyVertices(double n) {
  return "too many vertices: " + Num(n) + " (limit kMaxPrimitiveVertices = " +
         Num(kMaxPrimitiveVertices) + ")";
}

double SinDeg(double x) {
  x = Reduce(x);
  bool oppose = x >= 180.0;
  if (oppose) x -= 180.0;
  if (x > 90.0) x = 180.0 - x;
  double result;
  if (x < 45.0) {
    result = x == 30.0 ? 0.5 : std::sin(kDegToRad * x);
  } else if (x == 45.0) {
    result = M_SQRT1_2;
  } else if (x == 60.0) {
    result = kSin60;
  } else {  // also inf/NaN
    result = std::cos(kDegToRad * (90.0 - x));
  }
  return oppose ? -result : result;
}

double CosDeg(double x) {
  x = Reduce(x);
  bool oppose = x >= 180.0;
  if (oppose) x -= 180.0;
  if (x > 90.0) {
    x = 180.0 - x;
    oppose = !oppose;
  }
  double result;
  if (x > 45.0) {
    result = x == 60.0 ? 0.5 : std::sin(kDegToRad * (90.0 - x));
  } else if (x == 45.0) {
    result = M_SQRT1_2;
  } else if (x == 30.0) {
    result = kSin60;
  } else {  // also inf/NaN
    result = std::cos(kDegToRad * x);
  }
  return oppose ? -result : result;
}

}  // namespace bspcsg::geom
