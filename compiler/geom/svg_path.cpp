// geom/svg_path.cpp — SVG path data, point lists, lengths and the basic shapes as point lists
// (svg_path.h). One linear pass over each attribute value; every number is finite (a number out
// of double's range is a SyntaxError, an underflow is 0).
#include "geom/svg_path.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <system_error>

namespace bspcsg::geom::svg {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// The SVG number grammar over one attribute value.
class Lexer {
 public:
  explicit Lexer(std::string_view s) : s_(s) {}
  size_t Pos() const { return i_; }
  bool End() {
    SkipBlank();
    return i_ >= s_.size();
  }
  char Peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void Advance() { ++i_; }
  void SkipBlank() {
    while (i_ < s_.size() && IsBlank(s_[i_])) ++i_;
  }
  // comma-wsp: blanks, at most one comma, blanks.
  void SkipSeparator() {
    SkipBlank();
    if (i_ < s_.size() && s_[i_] == ',') ++i_, SkipBlank();
  }
  bool AtNumber() {
    SkipBlank();
    if (i_ >= s_.size()) return false;
    char c = s_[i_];
    return IsDigit(c) || c == '.' || c == '-' || c == '+';
  }
  // A number, then the separator after it.
  double Number() {
    SkipBlank();
    const size_t start = i_;
    size_t j = i_;
    if (j < s_.size() && (s_[j] == '+' || s_[j] == '-')) ++j;
    size_t digits = 0;
    while (j < s_.size() && IsDigit(s_[j])) ++j, ++digits;
    if (j < s_.size() && s_[j] == '.') {
      ++j;
      while (j < s_.size() && IsDigit(s_[j])) ++j, ++digits;
    }
    if (digits == 0) throw SyntaxError{start, "expected a number"};
    bool negativeExponent = false;
    if (j < s_.size() && (s_[j] == 'e' || s_[j] == 'E')) {
      size_t k = j + 1;
      if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) negativeExponent = s_[k] == '-', ++k;
      if (k < s_.size() && IsDigit(s_[k])) {
        while (k < s_.size() && IsDigit(s_[k])) ++k;
        j = k;
      }
    }
    const char* first = s_.data() + start + (s_[start] == '+' ? 1 : 0);
    double v = 0;
    auto r = std::from_chars(first, s_.data() + j, v);
    if (r.ec == std::errc::result_out_of_range) {
      if (!negativeExponent) throw SyntaxError{start, "number out of range"};
      v = 0;  // underflow
    } else if (r.ec != std::errc() || r.ptr != s_.data() + j || !std::isfinite(v)) {
      throw SyntaxError{start, "malformed number"};
    }
    i_ = j;
    SkipSeparator();
    return v;
  }
  // An arc flag: a single '0' or '1' (may be followed directly by the next number).
  bool Flag() {
    SkipBlank();
    if (i_ >= s_.size() || (s_[i_] != '0' && s_[i_] != '1'))
      throw SyntaxError{i_, "expected an arc flag (0 or 1)"};
    bool f = s_[i_++] == '1';
    SkipSeparator();
    return f;
  }

 private:
  std::string_view s_;
  size_t i_ = 0;
};

Vec2 Add(Vec2 a, Vec2 b) { return {a[0] + b[0], a[1] + b[1]}; }

// SVG 1.1 F.6.5: an endpoint arc as centre, start angle and sweep (radii enlarged per F.6.6
// when too small), flattened into floor(|Δθ|·10/180 + 4) segments as libsvg does.
void ArcTo(std::vector<Vec2>* out, Vec2 p1, double rx, double ry, double angleDeg, bool large,
           bool sweep, Vec2 p2, PointBudget* budget) {
  if (p1 == p2) return;  // F.6.2: omitted
  rx = std::fabs(rx), ry = std::fabs(ry);
  if (rx == 0 || ry == 0) {  // a straight line
    budget->Take(1);
    out->push_back(p2);
    return;
  }
  const double phi = angleDeg * kPi / 180, c = std::cos(phi), s = std::sin(phi);
  const double dx = (p1[0] - p2[0]) / 2, dy = (p1[1] - p2[1]) / 2;
  const double x1 = c * dx + s * dy, y1 = -s * dx + c * dy;
  const double lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
  if (lambda > 1) rx *= std::sqrt(lambda), ry *= std::sqrt(lambda);
  double num = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
  double den = rx * rx * y1 * y1 + ry * ry * x1 * x1;
  double k = den > 0 && num > 0 ? std::sqrt(num / den) : 0;
  if (large == sweep) k = -k;
  const double cx1 = k * rx * y1 / ry, cy1 = -k * ry * x1 / rx;
  const double cx = c * cx1 - s * cy1 + (p1[0] + p2[0]) / 2;
  const double cy = s * cx1 + c * cy1 + (p1[1] + p2[1]) / 2;
  // F.6.5.4 literally: ±arccos(u·v / (|u||v|)), the sign of u×v (libsvg's rounding).
  auto angle = [](double ux, double uy, double vx, double vy) {
    const double cosine = (ux * vx + uy * vy) / (std::sqrt(ux * ux + uy * uy) *
                                                 std::sqrt(vx * vx + vy * vy));
    const double a = std::acos(std::max(-1.0, std::min(1.0, cosine)));
    return ux * vy - uy * vx < 0 ? -a : a;
  };
  const double ux = (x1 - cx1) / rx, uy = (y1 - cy1) / ry;
  const double vx = (-x1 - cx1) / rx, vy = (-y1 - cy1) / ry;
  const double theta1 = angle(1, 0, ux, uy);
  double delta = angle(ux, uy, vx, vy);
  if (!sweep && delta > 0) delta -= 2 * kPi;
  if (sweep && delta < 0) delta += 2 * kPi;
  const unsigned long steps =
      static_cast<unsigned long>(std::fabs(delta * 180 / kPi) * 10.0 / 180 + 4);
  // libsvg: the points at θ1 + Δθ·i/steps for i = 1..steps (the last is the end point up to
  // rounding), angles in degrees, offsets from the centre added last.
  budget->Take(steps);
  const double theta1Deg = theta1 * 180 / kPi, deltaDeg = delta * 180 / kPi;
  for (unsigned long i = 1; i <= steps; ++i) {
    const double t = (theta1Deg + deltaDeg * double(i) / double(steps)) * kPi / 180;
    const double xx = c * std::cos(t) * rx - s * std::sin(t) * ry;
    const double yy = s * std::cos(t) * rx + c * std::sin(t) * ry;
    out->push_back({xx + cx, yy + cy});
  }
}

}  // namespace

void PointBudget::Take(size_t n) {
  used += n;
  if (used > kMaxSvgPoints) throw SyntaxError{0, "too many points (limit kMaxSvgPoints = 2^24)"};
}

std::vector<Subpath> ParsePathData(std::string_view d, PointBudget* budget) {
  std::vector<Subpath> out;
  Lexer lx(d);
  Subpath cur;
  Vec2 p{0, 0}, start{0, 0};
  Vec2 lastCubic{0, 0}, lastQuad{0, 0};  // the last control point, for S and T
  char prev = 0;                         // the previous segment's command (upper case)
  char cmd = 0;
  bool closedSeen = false;
  auto flush = [&] {
    cur.closed = closedSeen;
    if (!cur.points.empty()) out.push_back(std::move(cur));
    cur = Subpath{};
  };
  // The current point starts a subpath drawn without a moveto, except right after a closepath:
  // there 2021.01 (libsvg) leaves it out, so "M0 0 h10 v10 h-10 z l5 0 0 5 -5 0 z" cuts a
  // triangle, not a square, out of the first square.
  bool afterClose = false;
  auto begin = [&] {
    if (cur.points.empty() && !afterClose) budget->Take(1), cur.points.push_back(p);
  };
  auto lineTo = [&](Vec2 q) {
    begin();
    budget->Take(1);
    cur.points.push_back(q);
    p = q;
  };
  while (!lx.End()) {
    const size_t at = lx.Pos();
    char c = lx.Peek();
    if (std::isalpha(static_cast<unsigned char>(c))) {
      if (!std::strchr("MmLlHhVvCcSsQqTtAaZz", c))
        throw SyntaxError{at, std::string("unknown path command '") + c + "'"};
      if (cmd == 0 && c != 'M' && c != 'm')
        throw SyntaxError{at, "path data must begin with a moveto (M or m)"};
      lx.Advance();
      cmd = c;
    } else if (cmd == 0) {
      throw SyntaxError{at, "path data must begin with a moveto (M or m)"};
    } else if (cmd == 'Z' || cmd == 'z') {
      throw SyntaxError{at, "numbers after a closepath (Z)"};
    }
    const bool rel = std::islower(static_cast<unsigned char>(cmd));
    const Vec2 base = rel ? p : Vec2{0, 0};
    const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(cmd)));
    switch (up) {
      case 'Z':
        if (!cur.points.empty()) {
          start = cur.points.front();
          budget->Take(1);
          cur.points.push_back(start);
        }
        closedSeen = true;
        flush();
        p = start;
        afterClose = true;
        break;
      case 'M': {
        double x = lx.Number(), y = lx.Number();
        flush();
        afterClose = false;
        p = start = Add(base, {x, y});
        budget->Take(1);
        cur.points.push_back(p);
        cmd = rel ? 'l' : 'L';  // further pairs are linetos
        break;
      }
      case 'L': {
        double x = lx.Number(), y = lx.Number();
        lineTo(Add(base, {x, y}));
        break;
      }
      case 'H': {
        double x = lx.Number();
        lineTo({rel ? p[0] + x : x, p[1]});
        break;
      }
      case 'V': {
        double y = lx.Number();
        lineTo({p[0], rel ? p[1] + y : y});
        break;
      }
      case 'C':
      case 'S':
      case 'Q':
      case 'T': {
        Vec2 c1, c2, q;
        const bool cubic = up == 'C' || up == 'S';
        if (up == 'C') {
          double a = lx.Number(), b = lx.Number(), e = lx.Number(), f = lx.Number();
          double g = lx.Number(), h = lx.Number();
          c1 = Add(base, {a, b}), c2 = Add(base, {e, f}), q = Add(base, {g, h});
        } else if (up == 'S') {
          c1 = prev == 'C' || prev == 'S' ? Vec2{2 * p[0] - lastCubic[0], 2 * p[1] - lastCubic[1]}
                                          : p;
          double e = lx.Number(), f = lx.Number(), g = lx.Number(), h = lx.Number();
          c2 = Add(base, {e, f}), q = Add(base, {g, h});
        } else if (up == 'Q') {
          double a = lx.Number(), b = lx.Number(), g = lx.Number(), h = lx.Number();
          c1 = Add(base, {a, b}), q = Add(base, {g, h});
        } else {
          c1 = prev == 'Q' || prev == 'T' ? Vec2{2 * p[0] - lastQuad[0], 2 * p[1] - lastQuad[1]}
                                          : p;
          double g = lx.Number(), h = lx.Number();
          q = Add(base, {g, h});
        }
        begin();
        budget->Take(kSvgCurveSteps);
        const Vec2 p0 = p;
        for (int i = 1; i <= kSvgCurveSteps; ++i) {
          // t = i·(1/steps) and powers, the form whose rounding matches 2021.01's vertices
          // best (measured: after its truncations, a last-bit difference moves a vertex).
          const double t = i * (1.0 / kSvgCurveSteps), u = 1 - t;
          Vec2 v;
          for (int k = 0; k < 2; ++k)
            v[k] = cubic ? std::pow(u, 3) * p0[k] + 3 * std::pow(u, 2) * t * c1[k] +
                               3 * u * std::pow(t, 2) * c2[k] + std::pow(t, 3) * q[k]
                         : std::pow(u, 2) * p0[k] + 2 * u * t * c1[k] + std::pow(t, 2) * q[k];
          cur.points.push_back(v);
        }
        p = q;
        if (cubic)
          lastCubic = c2;
        else
          lastQuad = c1;
        break;
      }
      case 'A': {
        double rx = lx.Number(), ry = lx.Number(), angle = lx.Number();
        bool large = lx.Flag(), sweep = lx.Flag();
        double x = lx.Number(), y = lx.Number();
        Vec2 q = Add(base, {x, y});
        begin();
        ArcTo(&cur.points, p, rx, ry, angle, large, sweep, q, budget);
        p = q;
        break;
      }
    }
    prev = up;
  }
  flush();
  return out;
}

std::vector<Vec2> ParsePoints(std::string_view s, PointBudget* budget) {
  Lexer lx(s);
  std::vector<Vec2> out;
  while (!lx.End()) {
    double x = lx.Number();
    if (lx.End()) throw SyntaxError{lx.Pos(), "odd number of coordinates"};
    double y = lx.Number();
    budget->Take(1);
    out.push_back({x, y});
  }
  return out;
}

std::vector<double> ParseNumberList(std::string_view s) {
  Lexer lx(s);
  std::vector<double> out;
  while (!lx.End()) out.push_back(lx.Number());
  return out;
}

bool ParseLength(std::string_view s, double* value, std::string* unit) {
  Lexer lx(s);
  if (!lx.AtNumber()) return false;
  *value = lx.Number();
  std::string_view rest = s.substr(lx.Pos());
  while (!rest.empty() && IsBlank(rest.back())) rest.remove_suffix(1);
  *unit = std::string(rest);
  return true;
}

std::vector<Vec2> EllipsePoints(double cx, double cy, double rx, double ry) {
  std::vector<Vec2> out;
  for (int i = 0; i < kSvgEllipsePoints; ++i) {
    const double a = 2 * kPi * i / kSvgEllipsePoints;
    out.push_back({cx + rx * std::cos(a), cy + ry * std::sin(a)});
  }
  out.push_back(out.front());
  return out;
}

std::vector<Vec2> RectPoints(double x, double y, double w, double h, double rx, double ry) {
  std::vector<Vec2> out;
  if (rx <= 0 && ry <= 0) {
    out = {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}, {x, y}};
    return out;
  }
  if (rx <= 0) rx = ry;
  if (ry <= 0) ry = rx;
  rx = std::min(rx, w / 2), ry = std::min(ry, h / 2);
  // Corners clockwise on screen (y down) from the top right, each kSvgCornerPoints points 10°
  // apart over its quarter; the top left one runs from −180° to −90° (so that, as in libsvg,
  // the rounding of cos/sin at the quarter ends falls the same way: the same vertices after
  // OpenSCAD's truncation to 2^-16). 2021.01 sometimes gives one corner 9 points (its sweep
  // angle rounds below 90°: seen with non-integer sizes); this always gives 10.
  const Vec2 centres[4] = {
      {x + w - rx, y + ry}, {x + w - rx, y + h - ry}, {x + rx, y + h - ry}, {x + rx, y + ry}};
  const double firstDeg[4] = {-90, 0, 90, -180};
  for (int c = 0; c < 4; ++c) {
    for (int i = 0; i < kSvgCornerPoints; ++i) {
      const double a = (firstDeg[c] + 90.0 * i / (kSvgCornerPoints - 1)) * kPi / 180;
      out.push_back({centres[c][0] + rx * std::cos(a), centres[c][1] + ry * std::sin(a)});
    }
  }
  out.push_back(out.front());
  return out;
}

}  // namespace bspcsg::geom::svg
