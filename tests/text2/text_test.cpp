// tests/text2/text_test.cpp — text(): shapes compared with OpenSCAD 2021.01's SVG export of the
// same calls on a machine whose fontconfig resolves the default font "Liberation Sans" to DejaVu
// Sans (Debian 12 with fonts-dejavu-core only, as scripts/setup.sh leaves it). OpenSCAD prints 6
// significant digits, hence the tolerances. The .csg texts are OpenSCAD's `-o x.csg` output.
#include "geom/text.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "eval/eval_harness.h"

namespace bspcsg::geom {
namespace {

struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
};

Polygon2d Render(const TextParams& in) {
  TextParams p = in;
  DetectTextProperties(&p);
  std::string warning;
  Result<Polygon2d> r = RenderText(p, &warning);
  EXPECT_TRUE(r.Ok()) << r.error;
  return r.value;
}

Box BoxOf(const Polygon2d& s) {
  Box b;
  for (const auto& o : s.outlines)
    for (const auto& v : o.vertices) {
      b.x0 = std::min(b.x0, v[0]), b.y0 = std::min(b.y0, v[1]);
      b.x1 = std::max(b.x1, v[0]), b.y1 = std::max(b.y1, v[1]);
    }
  return b;
}

// The reference numbers were measured where fontconfig resolves these names to Debian 12's
// fonts-dejavu-core files; elsewhere (Liberation fonts installed, another distribution) the
// shapes differ legitimately and the tests that compare numbers are skipped (tests/compare still
// compares with OpenSCAD on the same machine).
bool ReferenceFonts() {
  return ResolvedFontFile("") == "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" &&
         ResolvedFontFile("DejaVu Sans Mono") ==
             "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf" &&
         ResolvedFontFile("DejaVu Serif:style=Bold") ==
             "/usr/share/fonts/truetype/dejavu/DejaVuSerif-Bold.ttf";
}
#define REQUIRE_REFERENCE_FONTS() \
  if (!ReferenceFonts()) GTEST_SKIP() << "fontconfig does not resolve the reference fonts here"

TextParams Text(const std::string& text, double size = 10) {
  TextParams p;
  p.text = text;
  p.size = size;
  return p;
}

TEST(Text2, GlyphAHasOpenScadsVertices) {
  REQUIRE_REFERENCE_FONTS();
  Polygon2d a = Render(Text("A"));
  ASSERT_EQ(a.outlines.size(), 2u);
  // OpenSCAD 2021.01: openscad -o a.svg of text("A") (y negated back).
  const std::vector<Vec2> outer = {{2.47519, 2.59839}, {7.03889, 2.59839}, {7.9612, 0},
                                   {9.3853, 0},        {5.52669, 10.1248}, {3.97379, 10.1248},
                                   {0.10849, 0},       {1.55289, 0}};
  const std::vector<Vec2> hole = {{2.88879, 3.73759}, {4.74689, 8.7755}, {6.61169, 3.73759}};
  for (const auto& [outline, expected] :
       {std::pair{a.outlines[0], outer}, std::pair{a.outlines[1], hole}}) {
    ASSERT_EQ(outline.vertices.size(), expected.size());
    for (const Vec2& e : expected) {
      bool found = false;
      for (const Vec2& v : outline.vertices)
        found = found || (std::fabs(v[0] - e[0]) < 2e-5 && std::fabs(v[1] - e[1]) < 2e-5);
      EXPECT_TRUE(found) << e[0] << "," << e[1];
    }
  }
  EXPECT_TRUE(a.outlines[0].positive);
  EXPECT_FALSE(a.outlines[1].positive);
}

struct Case {
  const char* call;  // as written in the OpenSCAD model (documentation of the row)
  TextParams params;
  double area;
  size_t outlines;
  Box box;
};

TEST(Text2, AreasAndBoxesMatchOpenScad) {
  REQUIRE_REFERENCE_FONTS();
  auto with = [](TextParams p, auto f) {
    f(p);
    return p;
  };
  const std::vector<Case> cases = {
      {"text(\"A\")", Text("A"), 31.191726, 2, {0.10849, 0, 9.3853, 10.1248}},
      {"text(\"Hello\")", Text("Hello"), 110.430590, 7, {1.36299, -0.198395, 33.8178, 10.5536}},
      {"text(\"A\", size=5, halign=\"right\", valign=\"top\")",
       with(Text("A", 5), [](TextParams& p) { p.halign = "right", p.valign = "top"; }),
       7.797853,
       2,
       {-4.58495, -4.94374, 0.0534363, 0.118637}},
      {"text(\"ab\", 3, \"DejaVu Sans Mono\", direction=\"ttb\", halign=\"center\", "
       "valign=\"center\")",
       with(Text("ab", 3),
            [](TextParams& p) {
              p.font = "DejaVu Sans Mono", p.direction = "ttb", p.halign = "center",
              p.valign = "center";
            }),
       4.969911,
       4,
       {-1.87585, -3.60997, 0.115799, 3.25667}},
      {"text(\"abc\", spacing=0.5)",
       with(Text("abc"), [](TextParams& p) { p.spacing = 0.5; }),
       62.614261,
       4,
       {0.834091, -0.198395, 15.235, 10.5536}},
      {"text(\"o\", $fn=80)",
       with(Text("o"), [](TextParams& p) { p.fn = 80; }),
       24.714243,
       2,
       {0.766296, -0.198395, 7.7374, 7.77599}},
      {"text(\"مرحبا\") (Arabic: rtl, joined forms)",
       Text("مرحبا"),
       72.739381,
       4,
       {1.30879, -3.39059, 30.4272, 10.5516}},
      {"text(\"g8\", valign=\"center\", halign=\"center\")",
       with(Text("g8"), [](TextParams& p) { p.halign = "center", p.valign = "center"; }),
       68.909521,
       5,
       {-7.85318, -6.5114, 7.87668, 6.68539}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.call);
    Polygon2d s = Render(c.params);
    EXPECT_EQ(s.outlines.size(), c.outlines);
    EXPECT_NEAR(SignedArea(s), c.area, 2e-5 * c.area);
    Box b = BoxOf(s);
    EXPECT_NEAR(b.x0, c.box.x0, 2e-5 * std::max(1.0, std::fabs(c.box.x0)));
    EXPECT_NEAR(b.y0, c.box.y0, 2e-5 * std::max(1.0, std::fabs(c.box.y0)));
    EXPECT_NEAR(b.x1, c.box.x1, 2e-5 * std::max(1.0, std::fabs(c.box.x1)));
    EXPECT_NEAR(b.y1, c.box.y1, 2e-5 * std::max(1.0, std::fabs(c.box.y1)));
  }
}

TEST(Text2, ResolvesFontsThroughFontconfig) {
  // Whatever the machine: the default and an unknown family resolve to some scalable font file.
  EXPECT_FALSE(ResolvedFontFile("").empty());
  EXPECT_FALSE(ResolvedFontFile("No Such Font Family").empty());
  EXPECT_EQ(ResolvedFontFile("  "), ResolvedFontFile(""));  // trimmed, as FontCache does
}

TEST(Text2, SizeScalesTheSameOutlines) {
  // The face is always hinted at size 100, so size 5 is size 10 halved (up to the 2^-16 grid)
  // when the curve segment count is the same ($fn); by default it follows the size.
  TextParams big = Text("Ag", 10), small = Text("Ag", 5);
  big.fn = small.fn = 40;
  double a10 = SignedArea(Render(big)), a5 = SignedArea(Render(small));
  EXPECT_NEAR(a10, 4 * a5, 1e-3);  // truncation to 2^-16 along ~150 units of outline
  EXPECT_GT(a10, 50);
  // Defaults: 4 segments per curve at size 10, 3 at size 5 (16 fragments) — visibly coarser.
  EXPECT_GT(SignedArea(Render(Text("Ag", 10))) - 4 * SignedArea(Render(Text("Ag", 5))), 0.01);
}

TEST(Text2, CurveSegmentsFollowFragments) {
  REQUIRE_REFERENCE_FONTS();
  auto segs = [](double size, double fn, double fa, double fs) {
    TextParams p = Text("o", size);
    p.fn = fn, p.fa = fa, p.fs = fs;
    return TextSegments(p).value;
  };
  EXPECT_EQ(segs(10, 0, 12, 2), 4);       // 30 fragments → 30/8 + 1
  EXPECT_EQ(segs(10, 80, 12, 2), 11);     // 80/8 + 1
  EXPECT_EQ(segs(10, 7, 12, 2), 2);       // at least 2
  EXPECT_EQ(segs(1.0 / 3, 0, 12, 2), 2);  // 5 fragments
  // More segments, more vertices, area closer to the true curve (which is larger: the chords
  // of the convex outer contour cut inside it).
  TextParams fine = Text("o");
  fine.fn = 80;
  Polygon2d coarse = Render(Text("o")), smooth = Render(fine);
  EXPECT_EQ(coarse.outlines[0].vertices.size(), 32u);  // 8 quadratic arcs × 4
  EXPECT_EQ(smooth.outlines[0].vertices.size(), 88u);  // 8 × 11
}

TEST(Text2, DetectsScriptAndDirection) {
  TextParams p = Text("مرحبا");
  DetectTextProperties(&p);
  EXPECT_EQ(p.script, "Arab");
  EXPECT_EQ(p.direction, "rtl");
  TextParams d = Text("12");
  DetectTextProperties(&d);
  EXPECT_EQ(d.script, "");
  EXPECT_EQ(d.direction, "ltr");
  TextParams l = Text("ab");
  l.script = "latin";
  l.direction = "btt";
  DetectTextProperties(&l);
  EXPECT_EQ(l.script, "Lati");  // HarfBuzz reads "latin" as the tag 'lati', as in OpenSCAD
  EXPECT_EQ(l.direction, "btt");
}

TEST(Text2, CsgMatchesOpenScad) {
  auto r = eval::testing::RunScript(
      "text(\"A\");\n"
      "text(\"Hello\", size=5.5, font=\"DejaVu Serif:style=Bold\", halign=\"center\", "
      "valign=\"top\", spacing=1.2, $fn=20);\n"
      "text(12);\n"
      "text(\"x\", size=\"big\", halign=3);\n"
      "text(\"ab\", 3, \"DejaVu Sans Mono\", script=\"latin\", direction=\"btt\", "
      "language=\"de\");\n"
      "text(\"a\", $fn=7, $fa=0.5, $fs=0.25, size=1/3);\n"
      "text(\"abc\", spacing=0.5);\n");
  ASSERT_TRUE(r.ok) << r.diagnostics;
  // openscad -o x.csg (2021.01) of the same script.
  EXPECT_EQ(eval::DumpCsg(*r.result.dag.Root()),
            "text(text = \"A\", size = 10, spacing = 1, font = \"\", direction = \"ltr\", "
            "language = \"en\", script = \"Latn\", halign = \"left\", valign = \"baseline\", $fn = "
            "0, $fa = 12, $fs = 2);\n"
            "text(text = \"Hello\", size = 5.5, spacing = 1.2, font = \"DejaVu Serif:style=Bold\", "
            "direction = \"ltr\", language = \"en\", script = \"Latn\", halign = \"center\", "
            "valign = \"top\", $fn = 20, $fa = 12, $fs = 2);\n"
            "text(text = \"\", size = 10, spacing = 1, font = \"\", direction = \"ltr\", language "
            "= \"en\", halign = \"left\", valign = \"baseline\", $fn = 0, $fa = 12, $fs = 2);\n"
            "text(text = \"x\", size = 10, spacing = 1, font = \"\", direction = \"ltr\", language "
            "= \"en\", script = \"Latn\", halign = \"left\", valign = \"baseline\", $fn = 0, $fa = "
            "12, $fs = 2);\n"
            "text(text = \"ab\", size = 3, spacing = 1, font = \"DejaVu Sans Mono\", direction = "
            "\"btt\", language = \"de\", script = \"Lati\", halign = \"left\", valign = "
            "\"baseline\", $fn = 0, $fa = 12, $fs = 2);\n"
            "text(text = \"a\", size = 0.333333, spacing = 1, font = \"\", direction = \"ltr\", "
            "language = \"en\", script = \"Latn\", halign = \"left\", valign = \"baseline\", $fn = "
            "7, $fa = 0.5, $fs = 0.25);\n"
            "text(text = \"abc\", size = 10, spacing = 0.5, font = \"\", direction = \"ltr\", "
            "language = \"en\", script = \"Latn\", halign = \"left\", valign = \"baseline\", $fn = "
            "0, $fa = 12, $fs = 2);\n"
            "\n");
}

TEST(Text2, NodesAreTwoDimensionalAndEmptyTextIsEmpty) {
  REQUIRE_REFERENCE_FONTS();
  auto r = eval::testing::RunScript("text(\"Hi\"); text(\"\"); text(\"  \");");
  ASSERT_TRUE(r.ok);
  const auto& kids = r.result.dag.Root()->children;
  ASSERT_EQ(kids.size(), 3u);
  EXPECT_EQ(kids[0]->dim, 2);
  EXPECT_EQ(kids[0]->params.faces.size(), 3u);  // H, i, the dot of i
  EXPECT_EQ(kids[1]->dim, 0);                   // no glyphs: no geometry (as OpenSCAD)
  EXPECT_EQ(kids[2]->dim, 0);                   // spaces have no outline
}

TEST(Text2, UnknownAlignmentWarns) {
  auto r = eval::testing::RunScript("text(\"x\", halign=\"middle\");");
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.diagnostics,
            "t.scad:1:1: warning: Unknown value for the halign parameter (use \"left\", \"right\" "
            "or \"center\"): 'middle'\n");
}

TEST(Text2, MissingFontFallsBackAsFontconfigDoes) {
  REQUIRE_REFERENCE_FONTS();
  // fontconfig always returns its best match; OpenSCAD renders with it.
  TextParams p = Text("A");
  p.font = "No Such Font Family";
  EXPECT_NEAR(SignedArea(Render(p)), 31.191726, 1e-3);
}

}  // namespace
}  // namespace bspcsg::geom
