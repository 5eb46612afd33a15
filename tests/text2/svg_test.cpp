// tests/text2/svg_test.cpp — SVG import (geom/svg.h, geom/svg_path.h): path data, shapes,
// transforms, units and viewBox, strokes, fill rules, centring, warnings, errors with their
// line:col, hostile files. Expected boxes, areas and vertex counts are OpenSCAD 2021.01's,
// measured from its exports of the same drawings (`openscad -o x.svg`).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "eval/eval_harness.h"
#include "geom/svg.h"
#include "geom/svg_path.h"

namespace bspcsg::geom {
namespace {

constexpr char kPage[] = R"(width="100mm" height="100mm")";

std::string Doc(const std::string& body, const std::string& attrs = kPage) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" " + attrs + ">" + body + "</svg>";
}

Polygon2d Read(const std::string& svg, SvgOptions opt = {},
               std::vector<std::string>* warnings = nullptr) {
  std::vector<std::string> w;
  Result<Polygon2d> r = ParseSvg(svg, "t.svg", opt, warnings ? warnings : &w);
  EXPECT_TRUE(r.Ok()) << r.error;
  return r.value;
}

std::string Error(const std::string& svg) {
  std::vector<std::string> w;
  Result<Polygon2d> r = ParseSvg(svg, "t.svg", {}, &w);
  EXPECT_FALSE(r.Ok());
  return r.error;
}

size_t Vertices(const Polygon2d& p) {
  size_t n = 0;
  for (const auto& o : p.outlines) n += o.vertices.size();
  return n;
}

struct Box {
  double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
};
Box Bounds(const Polygon2d& p) {
  Box b;
  for (const auto& o : p.outlines)
    for (const Vec2& v : o.vertices)
      b.x0 = std::min(b.x0, v[0]), b.y0 = std::min(b.y0, v[1]), b.x1 = std::max(b.x1, v[0]),
      b.y1 = std::max(b.y1, v[1]);
  return b;
}

// Within the 2^-16 quantisation of the result (and 2021.01's 6-digit exports).
void ExpectBox(const Polygon2d& p, double x0, double y0, double x1, double y1,
               double tol = 2e-5) {
  Box b = Bounds(p);
  EXPECT_NEAR(b.x0, x0, tol);
  EXPECT_NEAR(b.y0, y0, tol);
  EXPECT_NEAR(b.x1, x1, tol);
  EXPECT_NEAR(b.y1, y1, tol);
}

const std::string kRect = R"(<rect x="10" y="5" width="20" height="10"/>)";

// ---- units, viewBox, dpi, centre -------------------------------------------------------------

TEST(Svg, NoViewBoxIsMillimetresFlippedAboutTheHeight) {
  ExpectBox(Read(Doc(kRect)), 10, 85, 30, 95);  // y' = 100 − y
  // px height at 72 dpi (2021.01's default): 50 px = 17.6389 mm; user units stay millimetres.
  ExpectBox(Read(Doc(kRect, R"(width="100" height="50")")), 10, 2.638889, 30, 12.638889);
  SvgOptions o;
  o.dpi = 96;
  ExpectBox(Read(Doc(kRect, R"(width="100px" height="50px")"), o), 10, -1.770833, 30, 8.229167);
  // pt, pc and in do not depend on dpi; em, ex and % without a viewBox: no height.
  ExpectBox(Read(Doc(kRect, R"(height="1pc")"), o), 10, -10.766667, 30, -0.766667);
  ExpectBox(Read(Doc(kRect, R"(height="10pt")"), o), 10, -11.472222, 30, -1.472222);
  ExpectBox(Read(Doc(kRect, R"(height="1in")"), o), 10, 10.4, 30, 20.4);
  ExpectBox(Read(Doc(kRect, R"(height="1cm")")), 10, -5, 30, 5);
  ExpectBox(Read(Doc(kRect, R"(width="10em" height="10ex")")), 10, -15, 30, -5);
  ExpectBox(Read(Doc(kRect, "")), 10, -15, 30, -5);
}

TEST(Svg, ViewBoxScalesIntoThePage) {
  ExpectBox(Read(Doc(kRect, R"(width="100mm" height="50mm" viewBox="0 0 200 100")")), 5, 42.5,
            15, 47.5);
  // 2021.01 adds the viewBox's y offset (and subtracts the x one).
  ExpectBox(Read(Doc(kRect, R"(width="100mm" height="50mm" viewBox="10 20 200 100")")), 0,
            32.5, 10, 37.5);
  // No width/height: the viewBox in px.
  ExpectBox(Read(Doc(kRect, R"(viewBox="0 0 200 100")")), 3.527778, 29.986111, 10.583333,
            33.513889);
  // %: the viewBox size in mm.
  ExpectBox(Read(Doc(kRect, R"(width="50%" height="100%" viewBox="0 0 200 100")")), 10, 85, 30,
            95);
  SvgOptions o;
  o.dpi = 25.4;
  ExpectBox(Read(Doc(kRect, R"(width="100" height="50" viewBox="0 0 200 100")"), o), 5, 42.5,
            15, 47.5);
}

TEST(Svg, PreserveAspectRatio) {
  const std::string page = R"(width="100mm" height="100mm" viewBox="0 0 200 100")";
  ExpectBox(Read(Doc(kRect, page)), 5, 67.5, 15, 72.5);  // xMidYMid meet
  ExpectBox(Read(Doc(kRect, page + R"( preserveAspectRatio="xMinYMin meet")")), 5, 92.5, 15,
            97.5);
  ExpectBox(Read(Doc(kRect, page + R"( preserveAspectRatio="xMaxYMax slice")")), -90, 85, -70,
            95);
  Polygon2d none = Read(Doc(kRect, page + R"( preserveAspectRatio="none")"));
  ExpectBox(none, 5, 85, 15, 95);
  EXPECT_NEAR(SignedArea(none), 100, 1e-9);
  ExpectBox(Read(Doc(kRect, R"(width="200mm" height="50mm" viewBox="0 0 200 100")")), 55, 42.5,
            65, 47.5);
}

TEST(Svg, CentreKeepsTheViewBoxOffset) {
  SvgOptions o;
  o.center = true;
  const std::string r = R"(<rect x="20" y="10" width="60" height="30"/>)";
  ExpectBox(Read(Doc(r, R"(width="100mm" height="50mm" viewBox="0 0 200 100")"), o), -15, -7.5,
            15, 7.5);
  ExpectBox(Read(Doc(r, R"(width="100mm" height="50mm" viewBox="10 20 200 100")"), o), -20,
            -17.5, 10, -2.5);
}

// ---- shapes and segment counts ---------------------------------------------------------------

TEST(Svg, BasicShapesUseLibsvgSegmentCounts) {
  Polygon2d c = Read(Doc(R"(<circle cx="50" cy="50" r="10"/>)"));
  EXPECT_EQ(Vertices(c), 40u);  // whatever $fn says: fixed
  EXPECT_NEAR(SignedArea(c), 0.5 * 40 * 100 * std::sin(2 * M_PI / 40), 1e-3);
  ExpectBox(c, 40, 40, 60, 60);
  EXPECT_EQ(Vertices(Read(Doc(R"(<circle cx="50" cy="50" r="1"/>)"))), 40u);
  EXPECT_EQ(Vertices(Read(Doc(R"(<ellipse cx="50" cy="50" rx="10" ry="5"/>)"))), 40u);
  Polygon2d rr = Read(Doc(R"(<rect x="10" y="10" width="20" height="10" rx="2"/>)"));
  EXPECT_EQ(Vertices(rr), 40u);
  EXPECT_NEAR(SignedArea(rr), 196.503, 1e-3);
  EXPECT_NEAR(SignedArea(Read(Doc(R"(<rect x="10" y="10" width="20" height="10" rx="2" ry="3"/>)"))),
              194.754, 1e-3);
  // rx beyond half the width: clamped, the corners meet (36 distinct points).
  EXPECT_EQ(Vertices(Read(Doc(R"(<rect x="10" y="5" width="20" height="10" rx="15"/>)"))), 36u);
  Polygon2d poly = Read(Doc(R"(<polygon points="0,0 10,0 10,10"/>)"));
  EXPECT_EQ(Vertices(poly), 3u);
  EXPECT_DOUBLE_EQ(SignedArea(poly), 50);
  // Degenerate sizes draw nothing.
  EXPECT_TRUE(Read(Doc(R"(<rect width="0" height="5"/><circle r="-1"/><ellipse rx="3"/>)")).Empty());
}

TEST(Svg, CurvesAndArcs) {
  Polygon2d q = Read(Doc(R"(<path d="M 0 0 Q 10 0 20 10 Z"/>)"));
  EXPECT_EQ(Vertices(q), 21u);  // start + 20
  EXPECT_NEAR(SignedArea(q), 33.25, 1e-3);
  // The closing line meets the cubic at its midpoint: two lobes, the midpoint in both.
  Polygon2d c = Read(Doc(R"(<path d="M 0 0 C 10 0 10 10 20 10 Z"/>)"));
  EXPECT_EQ(Vertices(c), 22u);
  EXPECT_NEAR(std::fabs(SignedArea(c)), 18.5625, 1e-3);
  EXPECT_EQ(Vertices(Read(Doc(R"(<path d="M0 0 C0 10 10 10 10 0 S 20 -10 20 0 Z"/>)"))), 42u);
  EXPECT_EQ(Vertices(Read(Doc(R"(<path d="M0 0 Q5 10 10 0 T 20 0 Z"/>)"))), 42u);
  // Arcs: floor(|sweep|·10/180 + 4) segments.
  EXPECT_EQ(Vertices(Read(Doc(R"(<path d="M 0 0 A 10 10 0 0 1 20 0 Z"/>)"))), 15u);
  EXPECT_EQ(Vertices(Read(Doc(R"(<path d="M 0 0 A 10 10 0 0 1 10 10 Z"/>)"))), 10u);
  EXPECT_EQ(Vertices(Read(Doc(R"(<path d="M 0 0 A 100 100 0 0 1 10 10 Z"/>)"))), 5u);
  Polygon2d half = Read(Doc(R"(<path d="M 0 0 A 10 10 0 0 1 20 0 Z"/>)"));
  EXPECT_NEAR(SignedArea(half), 155.764, 1e-3);
  ExpectBox(half, 0, 100, 20, 110);
}

TEST(Svg, PathDataGrammar) {
  svg::PointBudget b;
  // "-.5.5" is two numbers, exponents, implicit linetos after a moveto.
  auto sp = svg::ParsePathData("M1.5e-3-.5.5.5 1E1,0", &b);
  ASSERT_EQ(sp.size(), 1u);
  ASSERT_EQ(sp[0].points.size(), 3u);
  EXPECT_DOUBLE_EQ(sp[0].points[0][0], 0.0015);
  EXPECT_DOUBLE_EQ(sp[0].points[0][1], -0.5);
  EXPECT_DOUBLE_EQ(sp[0].points[1][0], 0.5);
  EXPECT_DOUBLE_EQ(sp[0].points[2][0], 10);
  // Relative moveto pairs are relative linetos; H/V; Z back to the start.
  sp = svg::ParsePathData("m10,10 20,0 0,10 h-20 V10 z", &b);
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_EQ(sp[0].points.size(), 6u);
  EXPECT_TRUE(sp[0].closed);
  EXPECT_EQ(sp[0].points[3], (Vec2{10, 20}));
  EXPECT_EQ(sp[0].points.back(), (Vec2{10, 10}));
  // Compact arc flags (SVG's grammar; 2021.01 cannot read them).
  sp = svg::ParsePathData("M0 0 a5 5 0 1010 0", &b);
  ASSERT_EQ(sp.size(), 1u);
  EXPECT_NEAR(sp[0].points.back()[0], 10, 1e-9);
  EXPECT_NEAR(sp[0].points.back()[1], 0, 1e-9);
  EXPECT_EQ(sp[0].points.size(), 1u + 14u);
  EXPECT_DOUBLE_EQ(SignedArea(Read(Doc(R"(<path d="M10,10L30,10,30,20,10,20z"/>)"))), 200);
  EXPECT_DOUBLE_EQ(SignedArea(Read(Doc(R"(<path d="m10,10 20,0 0,10 -20,0z"/>)"))), 200);
}

TEST(Svg, Transforms) {
  const std::string r = R"(<rect x="10" y="5" width="20" height="10")";
  ExpectBox(Read(Doc("<g transform=\"translate(5,7)\">" + r + "/></g>")), 15, 78, 35, 88);
  ExpectBox(Read(Doc("<g transform=\"translate(5)\">" + r + "/></g>")), 15, 85, 35, 95);
  ExpectBox(Read(Doc("<g transform=\"scale(2,3)\">" + r + " transform=\"translate(1,1)\"/></g>")),
            22, 52, 62, 82);
  ExpectBox(Read(Doc(r + " transform=\"rotate(90)\"/>")), -15, 70, -5, 90);
  ExpectBox(Read(Doc(r + " transform=\"rotate(90,10,5)\"/>")), 0, 75, 10, 95);
  Polygon2d sk = Read(Doc(r + " transform=\"skewX(45)\"/>"));
  ExpectBox(sk, 15, 85, 45, 95);
  EXPECT_NEAR(SignedArea(sk), 200, 1e-6);
  ExpectBox(Read(Doc(r + " transform=\"skewY(45)\"/>")), 10, 55, 30, 85);
  ExpectBox(Read(Doc(r + " transform=\"matrix(1,0,0,1,3,4)\"/>")), 13, 81, 33, 91);
  ExpectBox(Read(Doc(r + " transform=\"translate(3,4) scale(2)\"/>")), 23, 66, 63, 86);
  ExpectBox(Read(Doc(r + " transform=\"scale(2),translate(3,4)\"/>")), 26, 62, 66, 82);
  ExpectBox(Read(Doc("<g transform=\"translate(100,0)\"><g transform=\"scale(0.5)\">" + r +
                     "/></g></g>")),
            105, 92.5, 115, 97.5);
}

// ---- fill and stroke ---------------------------------------------------------------------------

TEST(Svg, EvenOddWithinAnElementUnionAcross) {
  // The inner square is a hole whichever way it winds; fill-rule is ignored (2021.01).
  for (const char* d : {"M 0 0 H 20 V 20 H 0 Z M 5 5 H 15 V 15 H 5 Z",
                        "M 0 0 H 20 V 20 H 0 Z M 5 5 V 15 H 15 V 5 Z"}) {
    Polygon2d p = Read(Doc(std::string("<path fill-rule=\"nonzero\" d=\"") + d + "\"/>"));
    EXPECT_EQ(p.outlines.size(), 2u);
    EXPECT_DOUBLE_EQ(SignedArea(p), 300);
  }
  Polygon2d u = Read(Doc(R"(<rect width="20" height="20"/><rect x="5" y="5" width="10" height="10"/>)"));
  EXPECT_EQ(u.outlines.size(), 1u);
  EXPECT_DOUBLE_EQ(SignedArea(u), 400);
  // fill="none", display:none and visibility are ignored too.
  EXPECT_DOUBLE_EQ(SignedArea(Read(Doc(
                       R"(<rect width="20" height="20" fill="none" style="display:none"/>)"))),
                   400);
}

TEST(Svg, SubpathsAfterAClosepath) {
  // After Z, 2021.01 starts the next subpath without the current point: a triangle is cut.
  Polygon2d p = Read(Doc(R"(<path d="M0 0 l10 0 v10 h-10 z l5 0 0 5 -5 0 z"/>)"));
  EXPECT_EQ(Vertices(p), 8u);
  EXPECT_DOUBLE_EQ(SignedArea(p), 87.5);
  // and every subpath after a Z is filled, open or not.
  EXPECT_DOUBLE_EQ(SignedArea(Read(Doc(R"(<path d="M0 0 L10 0 L10 10 Z M 20 0 L 30 0 L 30 10"/>)"))),
                   100);
  EXPECT_DOUBLE_EQ(SignedArea(Read(Doc(R"(<path d="M 20 0 L 30 0 L 30 10 M0 0 L10 0 L10 10 Z"/>)"))),
                   71);
}

TEST(Svg, OpenPathsAreStrokes) {
  Polygon2d pl = Read(Doc(R"(<polyline points="0,0 10,0 10,10"/>)"));
  EXPECT_EQ(Vertices(pl), 6u);  // square caps, a miter join
  EXPECT_DOUBLE_EQ(SignedArea(pl), 21);
  ExpectBox(pl, -0.5, 89.5, 10.5, 100.5);
  EXPECT_DOUBLE_EQ(SignedArea(Read(Doc(R"(<path d="M 0 0 L 10 0 L 10 10" fill="red"/>)"))), 21);
  EXPECT_DOUBLE_EQ(SignedArea(Read(Doc(R"(<polyline points="0,0 10,0 10,10" stroke-width="2"/>)"))),
                   44);
  EXPECT_DOUBLE_EQ(
      SignedArea(Read(Doc(R"(<polyline points="0,0 10,0 10,10" style="stroke-width:2"/>)"))), 44);
  EXPECT_DOUBLE_EQ(SignedArea(Read(Doc(R"(<line x2="10" style="stroke-linecap:butt"/>)"))), 10);
  EXPECT_EQ(Vertices(Read(Doc(R"(<line x2="10" stroke-linecap="round"/>)"))), 316u);
  EXPECT_EQ(Vertices(Read(Doc(
                R"(<polyline points="0,0 10,0 10,10" style="stroke-width:2;stroke-linecap:round"/>)"))),
            444u);
  // Below 0.01 the width is libsvg's default 1; stroke-width is not inherited from groups.
  EXPECT_DOUBLE_EQ(SignedArea(Read(Doc(R"(<line x2="10" stroke-width="0.001"/>)"))), 11);
  EXPECT_NEAR(SignedArea(Read(Doc(R"(<line x2="10" stroke-width="0.01"/>)"))), 0.1001, 1e-4);
  EXPECT_DOUBLE_EQ(SignedArea(Read(Doc(
                       R"(<g style="stroke-width:3"><line x2="10" stroke-linecap="butt"/></g>)"))),
                   10);
  // The stroke is drawn before the transform.
  EXPECT_DOUBLE_EQ(SignedArea(Read(Doc(
                       R"x(<polyline points="0,0 10,0" transform="scale(2)" stroke-linecap="butt"/>)x"))),
                   40);
  // A polyline back to its start is still a stroke (a ring); a path within 0.1 of it is filled.
  EXPECT_EQ(Read(Doc(R"(<polyline points="0,0 10,0 10,10 0,0"/>)")).outlines.size(), 2u);
  Polygon2d nearly = Read(Doc(R"(<path d="M 0 0 L 10 0 L 10 10 L 0 0.05"/>)"));
  EXPECT_NEAR(SignedArea(nearly), 50.25, 1e-4);
  EXPECT_EQ(Read(Doc(R"(<path d="M 0 0 L 10 0 L 10 10 L 0 0.2"/>)")).outlines.size(), 2u);
}

TEST(Svg, HiddenAndUnsupportedElements) {
  std::vector<std::string> w;
  Polygon2d p = Read(Doc(R"(<defs><rect width="50" height="50"/></defs>
      <clipPath><rect width="50" height="50"/></clipPath><metadata><x/></metadata>
      <text x="0" y="10">hi</text><text/><image width="5" height="5"/><use href="#r"/>
      <rect width="2" height="2"/>)"),
                     {}, &w);
  EXPECT_DOUBLE_EQ(SignedArea(p), 4);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], "ignored unsupported elements: <text> (2), <image>, <use>");
  EXPECT_TRUE(Read(Doc("")).Empty());
}

TEST(Svg, AttributeValuesDecodeReferences) {
  // As libxml2 hands them to 2021.01: &#32; &#x20; are blanks, &amp; is '&' ("2&" is no number:
  // width 1, as "2px" and " 2 " in libsvg); a tab or newline written as a reference is a blank here (2021.01's path
  // parser rejects it and draws nothing).
  EXPECT_DOUBLE_EQ(SignedArea(Read(Doc(R"(<path d="M0 0&#32;L10 0&#x20;L10&#10;10z"/>)"))), 50);
  for (const char* w : {"2&amp;", "2px", " 2 ", "2mm"})
    EXPECT_DOUBLE_EQ(SignedArea(Read(Doc(std::string("<line x2=\"10\" style=\"stroke-width:") + w +
                                         ";stroke-linecap:butt\"/>"))),
                     10)
        << w;
  EXPECT_DOUBLE_EQ(SignedArea(Read(Doc(R"(<line x2="10" style="stroke-width:2.5e0;stroke-linecap:butt"/>)"))),
                   25);
  // An error inside a decoded value names the place in the file.
  EXPECT_EQ(Error("<svg><path d=\"M0 0&#32;L x\"/></svg>"), "t.svg:1:26: expected a number");
}

// ---- errors and hostile files ------------------------------------------------------------------

TEST(Svg, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(Error("<svg>\n<path d=\"M0 0 L nan 0\"/></svg>"), "t.svg:2:17: expected a number");
  EXPECT_EQ(Error("<svg><path d=\"M0 0 L 1e400 0\"/></svg>"), "t.svg:1:22: number out of range");
  EXPECT_EQ(Error("<svg><path d=\"L 1 0\"/></svg>"),
            "t.svg:1:15: path data must begin with a moveto (M or m)");
  EXPECT_EQ(Error("<svg><path d=\"M0 0 X 1\"/></svg>"), "t.svg:1:20: unknown path command 'X'");
  EXPECT_EQ(Error("<svg><path d=\"M0 0 z 1 1\"/></svg>"),
            "t.svg:1:22: numbers after a closepath (Z)");
  EXPECT_EQ(Error("<svg><polyline points=\"0,0 1\"/></svg>"),
            "t.svg:1:29: odd number of coordinates");
  EXPECT_EQ(Error("<svg><g transform=\"rotate(1 2)\"/></svg>"),
            "t.svg:1:20: wrong number of arguments to rotate()");
  EXPECT_EQ(Error("<svg><g transform=\"spin(3)\"/></svg>"), "t.svg:1:20: unknown transform 'spin'");
  EXPECT_EQ(Error("<svg><g></svg>"), "t.svg:1:9: mismatched end tag </svg> (open: <g>)");
  EXPECT_EQ(Error("<svg><rect x=\"0\" "), "t.svg:1:18: malformed XML: unterminated tag <rect>");
  EXPECT_EQ(Error("<svg><rect/>"), "t.svg:1:13: truncated: <svg> is never closed");
  EXPECT_EQ(Error("<html/>"), "t.svg:1:1: not an SVG file (the root element is <html>)");
  EXPECT_EQ(Error(""), "t.svg:1:1: not an SVG file (no <svg> element)");
  EXPECT_EQ(Error("<svg/><svg/>"), "t.svg:1:7: content after the <svg> element");
  EXPECT_EQ(Error("<svg><path d=\"M0 0 L 1e300 0 L 1 1 Z\"/></svg>"),
            "t.svg:1:6: coordinates out of range (limit kMaxClipperCoord)");
  EXPECT_EQ(Error("<svg><polyline points=\"0,0 1e300,0\"/></svg>"),
            "t.svg:1:6: coordinate out of range for a stroke");
  EXPECT_EQ(Error("<svg width=\"1e308mm\" height=\"1e308mm\" viewBox=\"0 0 1e-308 1e-308\">"
                  "<rect width=\"1\" height=\"1\"/></svg>"),
            "t.svg:1:67: coordinates out of range (limit kMaxClipperCoord)");
  // A bad viewBox is ignored with a warning.
  std::vector<std::string> w;
  Read(Doc(kRect, R"(viewBox="0 0 0 0")"), {}, &w);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("viewBox \"0 0 0 0\" ignored"), std::string::npos);
}

TEST(Svg, DeepNestingIsBounded) {
  std::string deep;
  // <svg>, 254 groups and the rect: kMaxSvgDepth elements deep, the most allowed.
  for (size_t i = 0; i < kMaxSvgDepth - 2; ++i) deep += "<g transform=\"translate(0.01)\">";
  deep += kRect;
  for (size_t i = 0; i < kMaxSvgDepth - 2; ++i) deep += "</g>";
  ExpectBox(Read("<svg width=\"1mm\" height=\"100mm\">" + deep + "</svg>"), 10 + 0.01 * 254, 85,
            30 + 0.01 * 254, 95, 1e-4);
  std::string deeper = "<svg>";
  for (size_t i = 0; i < 100000; ++i) deeper += "<g>";
  EXPECT_NE(Error(deeper).find("elements nested deeper than 256 (limit kMaxSvgDepth)"),
            std::string::npos);
}

TEST(Svg, AMillionPathCommands) {
  // A staircase of 10^6 commands (h1 v1 ...) and back: read in well under a few seconds.
  std::string d = "M0 0";
  for (int i = 0; i < 500000; ++i) d += " h1 v1";
  d += " H0 Z";
  auto start = std::chrono::steady_clock::now();
  Polygon2d p = Read("<svg width=\"10mm\" height=\"10mm\"><path d=\"" + d + "\"/></svg>");
  double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 30);
  EXPECT_EQ(Vertices(p), 1000002u);  // both corners of every step, (0, N) and the origin
  EXPECT_DOUBLE_EQ(SignedArea(p), 500000.0 * 500001.0 / 2);
}

TEST(Svg, TooManyPointsIsAnError) {
  std::string d = "M0 0";
  const size_t curves = svg::kMaxSvgPoints / svg::kSvgCurveSteps + 1;
  d.reserve(curves * 12);
  for (size_t i = 0; i < curves; ++i) d += "c1 1 1 1 1 1";
  EXPECT_EQ(Error("<svg><path d=\"" + d + "\"/></svg>"),
            "t.svg:1:15: too many points (limit kMaxSvgPoints = 2^24)");  // the d value
}

TEST(Svg, MutatedDocumentsFailCleanly) {
  // 3000 deterministic mutations (bytes replaced, deleted, duplicated, cut) of a document using
  // most features: every parse ends in a shape or one "t.svg:line:col: ..." error.
  const std::string base = Doc(
      R"x(<g transform="translate(5 5) rotate(30, 2, 2) skewX(10)"><path d="M0 0 C 10 0 10 10 20 10 )x"
      R"x(s 5 5 10 0 Q 3 3 6 0 T 9 0 A 5 3 20 1 1 0 4 z m 30 0 h 5 v 5 H 30 V 0"/>)x"
      R"x(<rect x="1" y="2" width="8" height="4" rx="1"/><circle cx="3" cy="3" r="2"/></g>)x"
      R"x(<polyline points="0,0 5,5 10,0" style="stroke-width:0.5;stroke-linecap:round"/>)x"
      R"x(<ellipse cx="50" cy="50" rx="4" ry="2"/><line x1="0" y1="0" x2="3" y2="4"/>)x",
      R"x(width="40mm" height="30mm" viewBox="0 0 80 60" preserveAspectRatio="xMinYMax slice")x");
  const std::string alphabet = "<>/=\"' MmLlCcAaZz0123456789.-e,()&#;x";
  uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<size_t>(state >> 33);
  };
  size_t ok = 0, failed = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string d = base;
    for (int k = 1 + next() % 4; k > 0; --k) {
      const size_t at = next() % d.size();
      switch (next() % 4) {
        case 0: d[at] = alphabet[next() % alphabet.size()]; break;
        case 1: d.erase(at, 1 + next() % 8); break;
        case 2: d.insert(at, d.substr(at, 1 + next() % 16)); break;
        default: d.resize(at); break;
      }
      if (d.empty()) d = "<";
    }
    std::vector<std::string> w;
    Result<Polygon2d> r = ParseSvg(d, "t.svg", {}, &w);
    if (r.Ok()) {
      ++ok;
    } else {
      ++failed;
      ASSERT_EQ(r.error.rfind("t.svg:", 0), 0u) << r.error;
    }
  }
  EXPECT_GT(ok, 100u);  // the mutations do not all break the document
  EXPECT_GT(failed, 100u);
}

// ---- import() ----------------------------------------------------------------------------------

TEST(Svg, ImportDpiWarningAndMissingFile) {
  auto dir = std::filesystem::temp_directory_path() / "bspcsg_text2";
  std::filesystem::create_directories(dir);
  std::string path = (dir / "dpi.svg").string();
  std::ofstream(path) << Doc(kRect, R"(width="100" height="50")");
  auto r = eval::testing::RunScript("import(\"" + path + "\", dpi = 0);");
  EXPECT_TRUE(r.ok) << r.diagnostics;
  EXPECT_NE(r.diagnostics.find("warning: Invalid dpi value giving, using default of 72 dpi"),
            std::string::npos)
      << r.diagnostics;
  r = eval::testing::RunScript("import(\"" + (dir / "missing.svg").string() + "\");");
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.diagnostics.find("cannot open file"), std::string::npos) << r.diagnostics;
}

}  // namespace
}  // namespace bspcsg::geom
