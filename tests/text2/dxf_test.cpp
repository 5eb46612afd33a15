// tests/text2/dxf_test.cpp — DXF import: entities (LINE, CIRCLE, ARC, LWPOLYLINE, POLYLINE,
// ELLIPSE, INSERT), fragments, the 2^-10 grid, layers, origin/scale, warnings and the .csg
// lines OpenSCAD 2021.01 writes (timestamps aside). Drawings are generated here.
#include "geom/dxf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include "eval/eval_harness.h"
#include "geom/primitives.h"

namespace bspcsg::geom {
namespace {

struct Dxf {
  std::ostringstream s;
  Dxf() {
    s.precision(17);
    Pair(0, "SECTION"), Pair(2, "ENTITIES");
  }
  Dxf& Pair(int code, const std::string& v) {
    s << code << "\n" << v << "\n";
    return *this;
  }
  Dxf& Pair(int code, double v) {
    s << code << "\n" << v << "\n";
    return *this;
  }
  Dxf& Line(const char* layer, double x1, double y1, double x2, double y2) {
    Pair(0, "LINE").Pair(8, layer).Pair(10, x1).Pair(20, y1).Pair(11, x2).Pair(21, y2);
    return *this;
  }
  std::string Write(const std::string& name) {
    Pair(0, "ENDSEC").Pair(0, "EOF");
    auto dir = std::filesystem::temp_directory_path() / "bspcsg_text2";
    std::filesystem::create_directories(dir);
    std::string path = (dir / name).string();
    std::ofstream(path) << s.str();
    return path;
  }
};

Polygon2d Sanitized(const Polygon2d& raw) {
  std::vector<Vec2> pts;
  std::vector<std::vector<int64_t>> paths;
  for (const auto& o : raw.outlines) {
    paths.emplace_back();
    for (const auto& v : o.vertices) {
      paths.back().push_back(static_cast<int64_t>(pts.size()));
      pts.push_back(v);
    }
  }
  return Polygon(pts, paths).value;
}

Polygon2d Read(const std::string& path, DxfOptions opt = {},
               std::vector<std::string>* warnings = nullptr) {
  std::vector<std::string> w;
  Result<Polygon2d> r = ReadDxf(path, opt, warnings ? warnings : &w);
  EXPECT_TRUE(r.Ok()) << r.error;
  return r.value;
}

TEST(Dxf2, LinesChainIntoOneOutline) {
  // Written out of order and in mixed directions: chaining still finds the loop.
  std::string p = Dxf()
                      .Line("a", 0, 0, 10, 0)
                      .Line("a", 0, 6, 10, 6)
                      .Line("a", 10, 0, 10, 6)
                      .Line("a", 0, 0, 0, 6)
                      .Write("rect.dxf");
  Polygon2d raw = Read(p);
  ASSERT_EQ(raw.outlines.size(), 1u);
  EXPECT_EQ(raw.outlines[0].vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(std::fabs(SignedArea(raw)), 60);
}

TEST(Dxf2, OpenPathsAreClosedAndLayersFilter) {
  std::string p = Dxf()
                      .Line("open", 0, 0, 4, 0)
                      .Line("open", 4, 0, 4, 3)
                      .Line("x", 9, 9, 9, 10)
                      .Write("open.dxf");
  DxfOptions opt;
  opt.layer = "open";
  Polygon2d raw = Read(p, opt);
  ASSERT_EQ(raw.outlines.size(), 1u);
  EXPECT_EQ(raw.outlines[0].vertices.size(), 3u);  // the open polyline closed: a triangle
  EXPECT_DOUBLE_EQ(std::fabs(SignedArea(raw)), 6);
  opt.layer = "none";
  EXPECT_TRUE(Read(p, opt).outlines.empty());
}

TEST(Dxf2, CircleFragmentsGridAndEvenOdd) {
  std::string p = Dxf()
                      .Pair(0, "CIRCLE")
                      .Pair(8, "c")
                      .Pair(10, 20)
                      .Pair(20, 3)
                      .Pair(40, 4)
                      .Pair(0, "CIRCLE")
                      .Pair(8, "c")
                      .Pair(10, 21)
                      .Pair(20, 3.5)
                      .Pair(40, 1.5)
                      .Write("circles.dxf");
  Polygon2d raw = Read(p);
  ASSERT_EQ(raw.outlines.size(), 2u);
  // get_fragments_from_r: r=4 → ceil(2π·4/2) = 13; r=1.5 → 5.
  std::vector<size_t> sizes{raw.outlines[0].vertices.size(), raw.outlines[1].vertices.size()};
  std::sort(sizes.begin(), sizes.end());
  EXPECT_EQ(sizes, (std::vector<size_t>{5, 13}));
  for (const auto& o : raw.outlines)
    for (const auto& v : o.vertices) {  // every point on the 2^-10 grid
      EXPECT_EQ(v[0] * 1024, std::round(v[0] * 1024));
      EXPECT_EQ(v[1] * 1024, std::round(v[1] * 1024));
    }
  // Even-odd: the small circle is a hole. Regular polygons' areas (n/2)·r²·sin(2π/n), up to
  // the grid (a point moves by at most 2^-11 per axis).
  double expected =
      13 / 2.0 * 16 * std::sin(2 * M_PI / 13) - 5 / 2.0 * 2.25 * std::sin(2 * M_PI / 5);
  EXPECT_NEAR(SignedArea(Sanitized(raw)), expected, 0.02);
  DxfOptions fine;
  fine.fp.fn = 40;
  Polygon2d many = Read(p, fine);
  EXPECT_EQ(many.outlines[0].vertices.size() + many.outlines[1].vertices.size(), 80u);
}

TEST(Dxf2, ArcWithClosingLine) {
  // Half disc: ARC 270° → 90° (sweep 180°), r = 3 → ceil(10·180/360) = 5 segments, + a LINE.
  std::string p = Dxf()
                      .Pair(0, "ARC")
                      .Pair(8, "d")
                      .Pair(10, 0)
                      .Pair(20, 0)
                      .Pair(40, 3)
                      .Pair(50, 270)
                      .Pair(51, 90)
                      .Line("d", 0, 3, 0, -3)
                      .Write("arc.dxf");
  Polygon2d raw = Read(p);
  ASSERT_EQ(raw.outlines.size(), 1u);
  EXPECT_EQ(raw.outlines[0].vertices.size(), 6u);
  EXPECT_NEAR(std::fabs(SignedArea(raw)), 5 / 2.0 * 9 * std::sin(M_PI / 5), 0.01);
}

TEST(Dxf2, PolylinesEllipseAndInsert) {
  Dxf d;
  d.Pair(0, "LWPOLYLINE").Pair(8, "lw").Pair(90, 6).Pair(70, 1);
  for (auto [x, y] : {std::pair{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 6}, {0, 6}})
    d.Pair(10, x).Pair(20, y);
  d.Pair(0, "POLYLINE").Pair(8, "pl").Pair(66, 1).Pair(70, 1);
  for (auto [x, y] : {std::pair{0, 0}, {5, 0}, {5, 5}, {2, 7}, {0, 5}})
    d.Pair(0, "VERTEX").Pair(8, "pl").Pair(10, x).Pair(20, y);
  d.Pair(0, "SEQEND");
  d.Pair(0, "ELLIPSE")
      .Pair(8, "el")
      .Pair(10, 0)
      .Pair(20, 0)
      .Pair(11, 5)
      .Pair(21, 0)
      .Pair(40, 0.4)
      .Pair(41, 0)
      .Pair(42, 2 * M_PI);
  std::string p = d.Write("poly.dxf");
  auto area = [&](const char* layer) {
    DxfOptions o;
    o.layer = layer;
    return std::fabs(SignedArea(Read(p, o)));
  };
  EXPECT_DOUBLE_EQ(area("lw"), 20);  // closed L (flag 70 = 1)
  EXPECT_DOUBLE_EQ(area("pl"), 30);  // POLYLINE/VERTEX/SEQEND (OpenSCAD 2021.01 ignores these)
  // Ellipse a = 5, b = 2 in 16 segments (the fragments of the major radius, 2π·5/2 → 16).
  EXPECT_NEAR(area("el"), 16 / 2.0 * 10 * std::sin(2 * M_PI / 16), 0.01);

  // A BLOCK of one unit square inserted twice: scaled 2×3 and rotated by 90°.
  std::ostringstream b;
  b << "0\nSECTION\n2\nBLOCKS\n0\nBLOCK\n2\nsq\n";
  for (auto [x1, y1, x2, y2] : {std::array{0, 0, 1, 0}, {1, 0, 1, 1}, {1, 1, 0, 1}, {0, 1, 0, 0}})
    b << "0\nLINE\n8\n0\n10\n" << x1 << "\n20\n" << y1 << "\n11\n" << x2 << "\n21\n" << y2 << "\n";
  b << "0\nENDBLK\n0\nENDSEC\n0\nSECTION\n2\nENTITIES\n";
  b << "0\nINSERT\n8\n0\n2\nsq\n10\n10\n20\n0\n41\n2\n42\n3\n";
  b << "0\nINSERT\n8\n0\n2\nsq\n10\n-10\n20\n0\n50\n90\n";
  b << "0\nENDSEC\n0\nEOF\n";
  auto dir = std::filesystem::temp_directory_path() / "bspcsg_text2";
  std::string bp = (dir / "insert.dxf").string();
  std::ofstream(bp) << b.str();
  Polygon2d ins = Read(bp);
  ASSERT_EQ(ins.outlines.size(), 2u);
  EXPECT_NEAR(std::fabs(SignedArea(ins.outlines[0])) + std::fabs(SignedArea(ins.outlines[1])), 7,
              1e-5);
}

TEST(Dxf2, OriginScaleAndWarnings) {
  std::string p = Dxf()
                      .Line("a", 1, 2, 3, 2)
                      .Line("a", 3, 2, 3, 5)
                      .Line("a", 3, 5, 1, 2)
                      .Pair(0, "SPLINE")
                      .Pair(8, "a")
                      .Pair(10, 0)
                      .Pair(20, 0)
                      .Write("warn.dxf");
  DxfOptions opt;
  opt.originX = 1, opt.originY = 2, opt.scale = 2;
  std::vector<std::string> w;
  Polygon2d raw = Read(p, opt, &w);
  EXPECT_DOUBLE_EQ(std::fabs(SignedArea(raw)), 12);  // 3·4/2 scaled by 4
  double minX = 1e9, minY = 1e9;
  for (const auto& v : raw.outlines[0].vertices)
    minX = std::min(minX, v[0]), minY = std::min(minY, v[1]);
  EXPECT_EQ(minX, 0);
  EXPECT_EQ(minY, 0);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0], "Unsupported DXF Entity 'SPLINE' (1) in \"" + p + "\".");
  // A group code that is not a number ends the reading (binary garbage shown printable).
  std::string bad = (std::filesystem::temp_directory_path() / "bspcsg_text2" / "bad.dxf").string();
  std::ofstream(bad) << "0\nSECTION\n2\nENTITIES\n\x7f" << std::string(50, 'E') << "\nx\n";
  std::vector<std::string> wb;
  EXPECT_TRUE(Read(bad, {}, &wb).outlines.empty());
  ASSERT_EQ(wb.size(), 1u);
  EXPECT_EQ(wb[0], "Illegal ID '?" + std::string(39, 'E') + "...' in \"" + bad + "\".");
}

TEST(Dxf2, CsgLinesMatchOpenScad) {
  std::string p =
      Dxf().Line("a", 0, 0, 1, 0).Line("a", 1, 0, 1, 1).Line("a", 1, 1, 0, 0).Write("csg.dxf");
  auto r = eval::testing::RunScript("import(\"" + p +
                                    "\", layer=\"a\");\n"
                                    "linear_extrude(height=3, file=\"" +
                                    p +
                                    "\", layer=\"a\");\n"
                                    "rotate_extrude(file=\"" +
                                    p +
                                    "\");\n"
                                    "import(file=\"" +
                                    p + "\", scale=2, origin=[3,4], $fn=10);\n");
  ASSERT_TRUE(r.ok) << r.diagnostics;
  // OpenSCAD 2021.01's .csg export of the same script, its timestamps written as 0.
  const std::string f = "\"" + p + "\"";
  EXPECT_EQ(
      eval::DumpCsg(*r.result.dag.Root()),
      "import(file = " + f +
          ", layer = \"a\", origin = [0, 0], scale = 1, convexity = 1, "
          "$fn = 0, $fa = 12, $fs = 2, timestamp = 0);\n"
          "linear_extrude(file = " +
          f +
          ", layer = \"a\", origin = [0, 0], timestamp = 0, "
          "height = 3, center = false, convexity = 1, scale = [1, 1], $fn = 0, $fa = 12, $fs = "
          "2);\n"
          "rotate_extrude(file = " +
          f +
          ", layer = \"\", origin = [0, 0], scale = 1, timestamp "
          "= 0, angle = 360, convexity = 2, $fn = 0, $fa = 12, $fs = 2);\n"
          "import(file = " +
          f +
          ", layer = \"\", origin = [3, 4], scale = 2, convexity = 1, $fn "
          "= 10, $fa = 12, $fs = 2, timestamp = 0);\n\n");
  const auto& kids = r.result.dag.Root()->children;
  EXPECT_EQ(kids[0]->dim, 2);
  EXPECT_EQ(kids[1]->dim, 3);
  EXPECT_EQ(kids[1]->children.size(), 1u);  // the DXF shape, extruded by the fold as usual
  EXPECT_EQ(kids[2]->dim, 3);
}

}  // namespace
}  // namespace bspcsg::geom
