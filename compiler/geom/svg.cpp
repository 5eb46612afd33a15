// geom/svg.cpp — the SVG document (svg.h): the element walk over the shared XML scanner
// (io/xml_scan.h) with a stack of transforms, strokes through Clipper's offset (libsvg's: user
// units scaled by 10^4 and truncated, miter joins with Clipper's default limit, delta = width/2),
// the viewport mapping to millimetres, centring, and the union of the elements (ops2d).
#include "geom/svg.h"

#include <clipper.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <map>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include "geom/clipper_bridge.h"
#include "geom/svg_path.h"
#include "io/xml_scan.h"

namespace bspcsg::geom {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStrokeScale = 10000;      // libsvg's integer grid for strokes (user units)
constexpr double kOpenPathDistance = 0.1;   // ends farther apart: an open subpath (stroked)
constexpr double kMinStrokeWidth = 0.01;    // thinner (or absent): libsvg's default width 1
constexpr double kMaxStrokeCoord = 4.0e14;  // |user coordinate| a stroke accepts (Clipper range)
constexpr size_t kMaxEntityLength = 10;     // "&#x0000020;": longer is not a reference here

struct Failure {  // an error at a byte offset of the file
  size_t at;
  std::string message;
};

// SVG's matrix(a b c d e f): x' = a x + c y + e, y' = b x + d y + f.
struct Matrix {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2 Apply(Vec2 p) const { return {a * p[0] + c * p[1] + e, b * p[0] + d * p[1] + f}; }
};
Matrix Mul(const Matrix& m, const Matrix& n) {  // m·n: n applied first
  return {m.a * n.a + m.c * n.b, m.b * n.a + m.d * n.b, m.a * n.c + m.c * n.d,
          m.b * n.c + m.d * n.d, m.a * n.e + m.c * n.f + m.e, m.b * n.e + m.d * n.f + m.f};
}

// A transform list: "translate(1 2) scale(2), rotate(30 5 5)". Throws SyntaxError.
Matrix ParseTransform(std::string_view s) {
  Matrix m;
  size_t i = 0;
  auto blank = [&] {
    while (i < s.size() && (std::isspace(static_cast<unsigned char>(s[i])) || s[i] == ',')) ++i;
  };
  for (blank(); i < s.size(); blank()) {
    const size_t start = i;
    while (i < s.size() && std::isalpha(static_cast<unsigned char>(s[i]))) ++i;
    std::string_view name = s.substr(start, i - start);
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (name.empty() || i >= s.size() || s[i] != '(')
      throw svg::SyntaxError{start, "malformed transform"};
    const size_t close = s.find(')', i);
    if (close == std::string_view::npos) throw svg::SyntaxError{i, "unterminated transform"};
    std::vector<double> v;
    try {
      v = svg::ParseNumberList(s.substr(i + 1, close - i - 1));
    } catch (const svg::SyntaxError& e) {
      throw svg::SyntaxError{i + 1 + e.at, e.message};
    }
    auto arity = [&](std::initializer_list<size_t> ok) {
      for (size_t n : ok)
        if (v.size() == n) return;
      throw svg::SyntaxError{start, "wrong number of arguments to " + std::string(name) + "()"};
    };
    Matrix t;
    if (name == "matrix") {
      arity({6});
      t = {v[0], v[1], v[2], v[3], v[4], v[5]};
    } else if (name == "translate") {
      arity({1, 2});
      t.e = v[0], t.f = v.size() > 1 ? v[1] : 0;
    } else if (name == "scale") {
      arity({1, 2});
      t.a = v[0], t.d = v.size() > 1 ? v[1] : v[0];
    } else if (name == "rotate") {
      arity({1, 3});
      const double r = v[0] * kPi / 180, c = std::cos(r), sn = std::sin(r);
      t = {c, sn, -sn, c, 0, 0};
      if (v.size() == 3)  // about (cx, cy): translate(c) rotate translate(-c)
        t = Mul(Mul(Matrix{1, 0, 0, 1, v[1], v[2]}, t), Matrix{1, 0, 0, 1, -v[1], -v[2]});
    } else if (name == "skewX") {
      arity({1});
      t.c = std::tan(v[0] * kPi / 180);
    } else if (name == "skewY") {
      arity({1});
      t.b = std::tan(v[0] * kPi / 180);
    } else {
      throw svg::SyntaxError{start, "unknown transform '" + std::string(name) + "'"};
    }
    m = Mul(m, t);
    i = close + 1;
  }
  return m;
}

// The value of `key` in a style attribute ("a:b; c:d"), as written (libsvg does not trim it);
// "" when absent.
std::string StyleValue(std::string_view style, std::string_view key) {
  std::string found;
  size_t i = 0;
  while (i < style.size()) {
    size_t semi = style.find(';', i);
    if (semi == std::string_view::npos) semi = style.size();
    std::string_view decl = style.substr(i, semi - i);
    size_t colon = decl.find(':');
    if (colon != std::string_view::npos) {
      auto trim = [](std::string_view t) {
        while (!t.empty() && std::isspace(static_cast<unsigned char>(t.front()))) t.remove_prefix(1);
        while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.remove_suffix(1);
        return t;
      };
      if (trim(decl.substr(0, colon)) == key) found = std::string(decl.substr(colon + 1));
    }
    i = semi + 1;
  }
  return found;
}

class Reader {
 public:
  Reader(std::string_view data, const SvgOptions& opt, std::vector<std::string>* warnings)
      : data_(data), opt_(opt), warnings_(warnings) {}

  Polygon2d Run() {
    io::XmlScanner x(data_);
    struct Frame {
      std::string_view name;
      Matrix m;
      bool skip;
    };
    std::vector<Frame> stack;
    bool done = false;
    for (io::XmlEvent e = x.Next(); e.kind != io::XmlEvent::kDone; e = x.Next()) {
      if (e.kind == io::XmlEvent::kText) continue;
      if (done) {
        if (e.kind == io::XmlEvent::kStart)
          throw Failure{e.at, "content after the <svg> element"};
        continue;
      }
      if (e.kind == io::XmlEvent::kEnd) {
        if (stack.empty() || stack.back().name != e.name)
          throw Failure{e.at, "mismatched end tag </" + io::Printable(e.name, 40) + ">" +
                                  (stack.empty() ? "" : " (open: <" +
                                                            io::Printable(stack.back().name, 40) +
                                                            ">)")};
        stack.pop_back();
        done = stack.empty();
        continue;
      }
      if (stack.size() >= kMaxSvgDepth)
        throw Failure{e.at, "elements nested deeper than " + std::to_string(kMaxSvgDepth) +
                                " (limit kMaxSvgDepth)"};
      Frame f{e.name, {}, false};
      if (stack.empty()) {
        if (e.name != "svg")
          throw Failure{e.at, "not an SVG file (the root element is <" +
                                  io::Printable(e.name, 40) + ">)"};
        Viewport(e);
        f.m = Transform(e);
      } else {
        const Frame& parent = stack.back();
        f.skip = parent.skip || !Drawn(e);
        if (!f.skip) {
          f.m = Mul(parent.m, Transform(e));
          Shape(e, f.m);
        }
      }
      stack.push_back(f);
    }
    if (!stack.empty())
      throw Failure{data_.size(), "truncated: <" + io::Printable(stack.back().name, 40) +
                                      "> is never closed"};
    if (!done) throw Failure{0, "not an SVG file (no <svg> element)"};
    if (!ignored_.empty()) {  // one warning: "ignored unsupported elements: <text> (2), <image>"
      std::string w = "ignored unsupported elements:";
      for (size_t i = 0; i < ignored_.size(); ++i) {
        w.append(i ? ", <" : " <").append(ignored_[i].first).append(">");
        if (ignored_[i].second > 1) w.append(" (").append(std::to_string(ignored_[i].second)).append(")");
      }
      warnings_->push_back(std::move(w));
    }
    return Assemble();
  }

 private:
  // Whether an element's subtree is drawn; warns (once per kind) about what is ignored.
  bool Drawn(const io::XmlEvent& e) {
    static const std::set<std::string_view> kContainers = {"g", "a", "switch", "svg"};
    static const std::set<std::string_view> kShapes = {"path",    "rect",     "circle", "ellipse",
                                                       "line",    "polyline", "polygon"};
    static const std::set<std::string_view> kVisible = {"text", "image", "use",
                                                        "foreignObject"};
    if (kContainers.count(e.name) || kShapes.count(e.name)) {
      if (e.name == "svg" && warned_.insert("svg").second)
        warnings_->push_back("nested <svg> elements are drawn as groups (their viewport ignored)");
      return true;
    }
    if (kVisible.count(e.name)) {
      auto it = std::find_if(ignored_.begin(), ignored_.end(),
                             [&](const auto& k) { return k.first == e.name; });
      if (it == ignored_.end())
        ignored_.push_back({std::string(e.name), 1});
      else
        ++it->second;
    }
    return false;  // defs, clipPath, mask, marker, pattern, symbol, metadata, style, ...
  }

  // An attribute's value with XML's entity and character references decoded (&amp; &lt; &gt;
  // &quot; &apos; &#N; &#xH;), as libxml2 gives them to 2021.01; undecodable ones stay as
  // written. A decoded value lives in decoded_; Position maps a character of it back to where
  // it was written.
  std::string_view Attr(const io::XmlEvent& e, std::string_view name) {
    std::string_view raw = io::XmlAttr(e, name);
    if (raw.find('&') == std::string_view::npos) return raw;
    std::string out;
    std::vector<size_t> from;  // file offset of each character of `out`
    const size_t base = size_t(raw.data() - data_.data());
    for (size_t i = 0; i < raw.size(); ++i) {
      const size_t semi = raw[i] == '&' ? raw.find(';', i) : std::string_view::npos;
      from.push_back(base + i);
      if (semi == std::string_view::npos || semi - i > kMaxEntityLength) {
        out += raw[i];
        continue;
      }
      const std::string_view ref = raw.substr(i + 1, semi - i - 1);
      long code = -1;
      if (ref == "amp") code = '&';
      else if (ref == "lt") code = '<';
      else if (ref == "gt") code = '>';
      else if (ref == "quot") code = '"';
      else if (ref == "apos") code = '\'';
      else if (ref.size() > 1 && ref[0] == '#') {
        const bool hex = ref[1] == 'x' || ref[1] == 'X';
        const std::string digits(ref.substr(hex ? 2 : 1));
        char* end = nullptr;
        code = digits.empty() ? -1 : std::strtol(digits.c_str(), &end, hex ? 16 : 10);
        if (!end || *end != '\0') code = -1;
      }
      if (code < 0 || code > 0x7f) {  // not one this reader needs (path data is ASCII): kept
        out += raw[i];
        continue;
      }
      out += static_cast<char>(code);
      i = semi;
    }
    from.push_back(base + raw.size());  // the end of the value
    decoded_.push_back(std::move(out));
    decodedAt_[decoded_.back().data()] = std::move(from);
    return decoded_.back();
  }

  // The file offset of character `at` of an attribute value (Attr's).
  size_t Position(std::string_view value, size_t at) const {
    if (value.data() >= data_.data() && value.data() <= data_.data() + data_.size())
      return size_t(value.data() - data_.data()) + at;
    auto it = decodedAt_.find(value.data());
    if (it == decodedAt_.end() || it->second.empty()) return 0;
    return it->second[std::min(at, it->second.size() - 1)];
  }

  template <class F>
  auto Attribute(std::string_view value, F&& parse) {
    try {
      return parse(value);
    } catch (const svg::SyntaxError& err) {
      throw Failure{Position(value, err.at), err.message};
    }
  }

  Matrix Transform(const io::XmlEvent& e) {
    if (!io::XmlHas(e, "transform")) return {};
    return Attribute(Attr(e, "transform"), ParseTransform);
  }

  double Num(const io::XmlEvent& e, std::string_view name) {
    std::string_view v = Attr(e, name);
    double x = 0;
    std::string unit;
    Attribute(v, [&](std::string_view s) { return svg::ParseLength(s, &x, &unit); });
    return x;
  }

  // A length of the root element in millimetres; *percent when given in %.
  double Millimetres(double v, const std::string& unit, bool* percent) const {
    *percent = unit == "%";
    if (unit.empty() || unit == "px") return v * 25.4 / opt_.dpi;
    if (unit == "pt") return v * 25.4 / 72;
    if (unit == "pc") return v * 25.4 / 6;
    if (unit == "mm") return v;
    if (unit == "cm") return v * 10;
    if (unit == "in") return v * 25.4;
    return 0;  // em, ex, %: no absolute size (2021.01)
  }

  void Viewport(const io::XmlEvent& e) {
    double w = 0, h = 0;
    bool hasW = false, hasH = false, wPct = false, hPct = false;
    std::string unit;
    double v;
    if (io::XmlHas(e, "width") &&
        Attribute(Attr(e, "width"), [&](auto s) { return svg::ParseLength(s, &v, &unit); }))
      w = Millimetres(v, unit, &wPct), hasW = true;
    if (io::XmlHas(e, "height") &&
        Attribute(Attr(e, "height"), [&](auto s) { return svg::ParseLength(s, &v, &unit); }))
      h = Millimetres(v, unit, &hPct), hasH = true;
    std::vector<double> vb;
    if (io::XmlHas(e, "viewBox")) {
      vb = Attribute(Attr(e, "viewBox"), svg::ParseNumberList);
      if (vb.size() != 4 || !(vb[2] > 0) || !(vb[3] > 0)) {
        warnings_->push_back("viewBox \"" + io::Printable(Attr(e, "viewBox"), 40) +
                             "\" ignored (four numbers, positive width and height expected)");
        vb.clear();
      }
    }
    height_ = h;
    if (vb.empty()) return;  // one user unit = 1 mm, y flipped about the height
    if (!hasW) w = vb[2] * 25.4 / opt_.dpi;
    if (!hasH) h = vb[3] * 25.4 / opt_.dpi;
    if (wPct) w = vb[2];
    if (hPct) h = vb[3];
    height_ = h;
    sx_ = w / vb[2], sy_ = h / vb[3];
    vx_ = vb[0], vy_ = vb[1];
    // preserveAspectRatio: [defer] <align> [meet|slice]; default xMidYMid meet.
    std::string par(Attr(e, "preserveAspectRatio"));
    std::istringstream words(par);
    std::string align = "xMidYMid", mode = "meet", word;
    while (words >> word) {
      if (word == "defer") continue;
      if (word == "meet" || word == "slice")
        mode = word;
      else
        align = word;
    }
    if (align == "none") return;
    const double s = mode == "slice" ? std::max(sx_, sy_) : std::min(sx_, sy_);
    sx_ = sy_ = s;
    const double freeX = w - vb[2] * s, freeY = h - vb[3] * s;
    if (align.find("xMid") != std::string::npos) tx_ = freeX / 2;
    if (align.find("xMax") != std::string::npos) tx_ = freeX;
    if (align.find("YMid") != std::string::npos) ty_ = freeY / 2;
    if (align.find("YMax") != std::string::npos) ty_ = freeY;
  }

  // Stroke outlines of an open point list (libsvg: Clipper offset on a 10^4 grid).
  void Stroke(const std::vector<Vec2>& pts, double width, ClipperLib::EndType cap,
              std::vector<std::vector<Vec2>>* out, size_t at) {
    ClipperLib::Path line;
    for (const Vec2& p : pts) {
      if (!(std::fabs(p[0]) <= kMaxStrokeCoord) || !(std::fabs(p[1]) <= kMaxStrokeCoord))
        throw Failure{at, "coordinate out of range for a stroke"};
      line.emplace_back(static_cast<ClipperLib::cInt>(p[0] * kStrokeScale),
                        static_cast<ClipperLib::cInt>(p[1] * kStrokeScale));
    }
    if (width * kStrokeScale > kMaxStrokeCoord) throw Failure{at, "stroke-width out of range"};
    ClipperLib::ClipperOffset co;
    co.AddPath(line, ClipperLib::jtMiter, cap);
    ClipperLib::Paths result;
    co.Execute(result, width * kStrokeScale / 2);
    for (const ClipperLib::Path& r : result) {
      std::vector<Vec2> o;
      budget_.used += r.size();
      for (const ClipperLib::IntPoint& ip : r)
        o.push_back({ip.X / kStrokeScale, ip.Y / kStrokeScale});
      out->push_back(std::move(o));
    }
    if (budget_.used > svg::kMaxSvgPoints)
      throw Failure{at, "too many points (limit kMaxSvgPoints = 2^24)"};
  }

  void Shape(const io::XmlEvent& e, const Matrix& m) {
    const std::string_view n = e.name;
    if (n == "g" || n == "a" || n == "switch" || n == "svg") return;
    std::vector<std::vector<Vec2>> fill, open;
    try {
      if (n == "path") {
        std::string_view d = Attr(e, "d");
        for (svg::Subpath& sp : Attribute(d, [&](auto s) { return svg::ParsePathData(s, &budget_); })) {
          const Vec2 a = sp.points.front(), b = sp.points.back();
          if (!sp.closed && std::hypot(a[0] - b[0], a[1] - b[1]) > kOpenPathDistance)
            open.push_back(std::move(sp.points));
          else
            fill.push_back(std::move(sp.points));
        }
      } else if (n == "polyline" || n == "polygon") {
        std::vector<Vec2> pts = Attribute(
            Attr(e, "points"), [&](auto s) { return svg::ParsePoints(s, &budget_); });
        if (n == "polyline")
          open.push_back(std::move(pts));
        else
          fill.push_back(std::move(pts));
      } else if (n == "line") {
        open.push_back({{Num(e, "x1"), Num(e, "y1")}, {Num(e, "x2"), Num(e, "y2")}});
      } else if (n == "rect") {
        const double w = Num(e, "width"), h = Num(e, "height");
        if (w > 0 && h > 0)
          fill.push_back(svg::RectPoints(Num(e, "x"), Num(e, "y"), w, h, Num(e, "rx"), Num(e, "ry")));
      } else if (n == "circle") {
        const double r = Num(e, "r");
        if (r > 0) fill.push_back(svg::EllipsePoints(Num(e, "cx"), Num(e, "cy"), r, r));
      } else if (n == "ellipse") {
        const double rx = Num(e, "rx"), ry = Num(e, "ry");
        if (rx > 0 && ry > 0) fill.push_back(svg::EllipsePoints(Num(e, "cx"), Num(e, "cy"), rx, ry));
      }
    } catch (const svg::SyntaxError& err) {  // the point budget
      throw Failure{e.at, err.message};
    }
    if (!open.empty()) {
      double width = 0;
      std::string unit;
      std::string style(Attr(e, "style"));
      std::string sw = StyleValue(style, "stroke-width");
      if (sw.empty()) sw = std::string(Attr(e, "stroke-width"));
      // libsvg: the whole value a plain number ("2px", "2 ", "2&" are unreadable: width 1).
      try {
        if (!svg::ParseLength(sw, &width, &unit) || !unit.empty() || sw.empty() ||
            std::isspace(static_cast<unsigned char>(sw.front())) ||
            std::isspace(static_cast<unsigned char>(sw.back())) || !(width >= kMinStrokeWidth))
          width = 1;
      } catch (const svg::SyntaxError&) {
        width = 1;
      }
      std::string cap = StyleValue(style, "stroke-linecap");
      if (cap.empty()) cap = std::string(Attr(e, "stroke-linecap"));
      const ClipperLib::EndType end = cap == "butt"    ? ClipperLib::etOpenButt
                                      : cap == "round" ? ClipperLib::etOpenRound
                                                       : ClipperLib::etOpenSquare;
      for (const auto& pts : open) Stroke(pts, width, end, &fill, e.at);
    }
    if (fill.empty()) return;
    Polygon2d shape;
    for (auto& pts : fill) {
      Outline2d o;
      for (const Vec2& p : pts) o.vertices.push_back(m.Apply(p));
      shape.outlines.push_back(std::move(o));
    }
    shapes_.push_back(std::move(shape));
    shapeAt_.push_back(e.at);
  }

  // User units (after transforms) to millimetres, y up; centred; the union of the elements.
  Polygon2d Assemble() {
    // As 2021.01: x' = sx·(x − vx) + tx, y' = sy·(−vy − y) + (h − ty). Centred, the page
    // offsets tx, h − ty are replaced by minus the centre of the user-unit bounding box, scaled
    // (so a viewBox offset survives centring, as in 2021.01).
    double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
    for (const Polygon2d& s : shapes_)
      for (const Outline2d& o : s.outlines)
        for (const Vec2& p : o.vertices)
          for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    double offX = tx_, offY = height_ - ty_;
    if (opt_.center && lo[0] <= hi[0])
      offX = -sx_ * ((lo[0] + hi[0]) / 2), offY = sy_ * ((lo[1] + hi[1]) / 2);
    for (size_t i = 0; i < shapes_.size(); ++i)
      for (Outline2d& o : shapes_[i].outlines)
        for (Vec2& p : o.vertices) {
          p = {sx_ * (-vx_ + p[0]) + offX, sy_ * (-vy_ - p[1]) + offY};
          if (!(std::fabs(p[0]) * kClipperScale <= kMaxClipperCoord) ||
              !(std::fabs(p[1]) * kClipperScale <= kMaxClipperCoord))
            throw Failure{shapeAt_[i], "coordinates out of range (limit kMaxClipperCoord)"};
        }
    if (shapes_.empty()) return {};
    // ClipperUtils::apply(shapes, union) as 2021.01's import: each element sanitised (even-odd),
    // then one non-zero union, even of a single element.
    std::vector<ClipperLib::Paths> all(shapes_.size());
    for (size_t i = 0; i < shapes_.size(); ++i)
      if (!clip::SanitizedPaths(shapes_[i], &all[i]))
        throw Failure{shapeAt_[i], "coordinates out of range (limit kMaxClipperCoord)"};
    try {
      return clip::UnionPaths(all);
    } catch (const std::exception& e) {
      throw Failure{0, std::string("2D union failed: ") + e.what()};
    }
  }

  std::string_view data_;
  SvgOptions opt_;
  std::vector<std::string>* warnings_;
  std::set<std::string, std::less<>> warned_;
  std::vector<std::pair<std::string, size_t>> ignored_;  // unsupported visible kinds, counts
  svg::PointBudget budget_;
  std::vector<Polygon2d> shapes_;
  std::deque<std::string> decoded_;                // attribute values with references decoded
  std::map<const char*, std::vector<size_t>> decodedAt_;  // decoded value → file offsets
  std::vector<size_t> shapeAt_;  // where each shape's element starts in the file
  double height_ = 0, sx_ = 1, sy_ = 1, vx_ = 0, vy_ = 0, tx_ = 0, ty_ = 0;
};

}  // namespace

Result<Polygon2d> ParseSvg(std::string_view data, const std::string& shownName,
                           const SvgOptions& options, std::vector<std::string>* warnings) {
  auto fail = [&](size_t at, const std::string& message) {
    auto [line, column] = io::LineColumn(data, at);
    return Result<Polygon2d>::Fail(shownName + ":" + std::to_string(line) + ":" +
                                   std::to_string(column) + ": " + message);
  };
  try {
    return Success(Reader(data, options, warnings).Run());
  } catch (const Failure& f) {
    return fail(f.at, f.message);
  } catch (const io::ParseError& e) {
    return fail(e.at == std::string::npos ? 0 : e.at, e.message);
  }
}

Result<Polygon2d> ReadSvg(const std::string& path, const SvgOptions& options,
                          std::vector<std::string>* warnings) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return Result<Polygon2d>::Fail("import(): cannot open SVG file '" + path + "'");
  std::string data((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  return ParseSvg(data, path, options, warnings);
}

}  // namespace bspcsg::geom
