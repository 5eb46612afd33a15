// tests/eval/hostile_test.cpp — hostile or unusual scripts, -D values and source files that used
// to crash, hang, exhaust memory or give a silently wrong result: each case asserts the exact
// diagnostics or the exact output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "eval/eval_harness.h"
#include "geom/ops2d.h"
#include "geom/primitives.h"
#include "geom/surface.h"
#include "geom/text.h"

namespace bspcsg::eval {
namespace {

using testing::RunScript;

// rands() used to return only its first 1e7 values, silently.
TEST(Hostile, RandsOverLimit) {
  auto r = RunScript("echo(len(rands(0, 1, 1e9)));");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.diagnostics,
            "t.scad:1:15: error: rands(): too many values (1e+9; limit kMaxRands = 1e+7)\n");
  EXPECT_EQ(RunScript("echo(len(rands(0, 1, 1000)));").echo, "ECHO: 1000\n");
}

// A literal of a million digits used to be quoted whole in its error (a megabyte line).
TEST(Hostile, HugeNumberLiteralMessage) {
  auto r = RunScript("echo(" + std::string(1000000, '9') + ");");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.diagnostics, "t.scad:1:6: error: number '" + std::string(40, '9') +
                               "...' is out of range\n");
}

// -D 'a b=1' used to bind a variable named "a b" (exit 0); OpenSCAD rejects it.
TEST(Hostile, DefineNameNotIdentifier) {
  for (const char* d : {"a b=1", "x[0]=1", "$=1", " =1"}) {
    auto r = RunScript("echo(1);", {d});
    EXPECT_FALSE(r.ok) << d;
    EXPECT_EQ(r.diagnostics,
              std::string("error: -D expects name=value with a variable name, got '") + d + "'\n");
  }
}

// OpenSCAD accepts blanks around the name and a trailing ';' (its "name=value;" line).
TEST(Hostile, DefineBlanksAndSemicolon) {
  auto r = RunScript("x = 1; echo(x, $y);", {" x = 2; ", "$y=3"});
  EXPECT_TRUE(r.ok) << r.diagnostics;
  EXPECT_EQ(r.echo, "ECHO: 2, 3\n");
  EXPECT_EQ(r.diagnostics, "");
}

// A script name linked to /dev/zero used to be read forever (memory without bound).
TEST(Hostile, SourceLinkedToDevice) {
  std::string dir = ::testing::TempDir() + "hostile_src_XXXXXX";
  ASSERT_NE(::mkdtemp(dir.data()), nullptr);
  std::string path = dir + "/zero.scad";
  ASSERT_EQ(::symlink("/dev/zero", path.c_str()), 0);
  front::SourceManager sources;
  std::string error;
  EXPECT_FALSE(sources.LoadFile(path, &error).has_value());
  EXPECT_EQ(error, "not a regular file (a device)");
  std::filesystem::remove_all(dir);
}

// Clipper's scanline is quadratic in shapes side by side: a text() of 10000 glyphs took 44 s
// (union of the glyphs, then the polygon's sanitise), 20000 squares in a row 5 s.
TEST(Hostile, TextTenThousandGlyphs) {
  geom::TextParams tp;
  tp.text = std::string(10000, 'W');
  geom::DetectTextProperties(&tp);
  std::string warning;
  geom::Result<geom::Polygon2d> text = geom::RenderText(tp, &warning);
  ASSERT_TRUE(text.Ok()) << text.error;
  ASSERT_EQ(text.value.outlines.size(), 10000u);
  // The fold rebuilds it as a polygon (as the node prints it): sanitised again.
  std::vector<geom::Vec2> points;
  std::vector<std::vector<int64_t>> paths;
  for (const geom::Outline2d& o : text.value.outlines) {
    paths.emplace_back();
    for (const geom::Vec2& v : o.vertices) {
      paths.back().push_back(static_cast<int64_t>(points.size()));
      points.push_back(v);
    }
  }
  geom::Result<geom::Polygon2d> poly = geom::Polygon(points, paths);
  ASSERT_TRUE(poly.Ok()) << poly.error;
  EXPECT_EQ(poly.value.outlines.size(), 10000u);
  EXPECT_DOUBLE_EQ(geom::SignedArea(poly.value), geom::SignedArea(text.value));
}

// Union of many 2D shapes: separate runs where x extents do not touch, one where they do.
TEST(Hostile, UnionOfSquaresInARow) {
  auto row = [](size_t n, double pitch) {
    std::vector<geom::Polygon2d> squares;
    for (size_t i = 0; i < n; ++i) {
      geom::Polygon2d sq = geom::Square({1, 1}, false).value;
      for (geom::Vec2& v : sq.outlines[0].vertices) v[0] += pitch * static_cast<double>(i);
      squares.push_back(sq);
    }
    return geom::Boolean2d(geom::Op2d::kUnion, squares);
  };
  geom::Result<geom::Polygon2d> apart = row(20000, 2);
  ASSERT_TRUE(apart.Ok());
  ASSERT_EQ(apart.value.outlines.size(), 20000u);
  EXPECT_GE(apart.value.outlines[19999].vertices[0][0], 39998.0);  // runs in input order
  EXPECT_DOUBLE_EQ(geom::SignedArea(apart.value), 20000);
  geom::Result<geom::Polygon2d> touching = row(1000, 1);  // one run: one 1000 x 1 rectangle
  ASSERT_TRUE(touching.Ok());
  ASSERT_EQ(touching.value.outlines.size(), 1u);
  EXPECT_EQ(touching.value.outlines[0].vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(geom::SignedArea(touching.value), 1000);
}

// One primitive of 1e8 vertices (linear_extrude(slices=99999) of a $fn=1000 circle) used to run
// for minutes toward 50 GB; the budget kMaxPrimitiveVertices (1e6) refuses it with the count.
TEST(Hostile, PrimitiveVertexBudget) {
  EXPECT_EQ(geom::TooManyVertices(1e8), "too many vertices: 1e+08 (limit kMaxPrimitiveVertices = 1e+06)");
  geom::FragmentParams fine;
  fine.fn = 4000;  // 4000 x 2000 rings
  geom::Result<PolyMesh> sphere = geom::Sphere(1, fine);
  EXPECT_FALSE(sphere.Ok());
  EXPECT_EQ(sphere.error, "too many vertices: 8e+06 (limit kMaxPrimitiveVertices = 1e+06)");
  fine.fn = 1416;  // 1416 x 708 = 1002528 vertices: just beyond
  EXPECT_EQ(geom::Sphere(1, fine).error,
            "too many vertices: 1.00253e+06 (limit kMaxPrimitiveVertices = 1e+06)");
  fine.fn = 1000;  // 5e5 vertices: built
  sphere = geom::Sphere(1, fine);
  ASSERT_TRUE(sphere.Ok()) << sphere.error;
  EXPECT_EQ(sphere.value.vertices.size(), 500000u);
}

// surface() of a big .dat matrix was parsed whole (a map entry per value, ~80 bytes) before its
// size was checked; now reading stops once the values are beyond kMaxPrimitiveVertices, and a
// file beyond kMaxSurfaceFileBytes is not read at all. Within the budget it is still a surface.
TEST(Hostile, SurfaceMatrixBeyondTheVertexBudgetStopsEarly) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("bspcsg_hostile_surface_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  auto write = [&](const char* name, int rows, int columns) {
    std::ofstream f(dir / name);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < columns; ++c) f << (r + c) % 7 << ' ';
      f << '\n';
    }
    return (dir / name).string();
  };
  std::string warning;
  std::string big = write("big.dat", 1000, 600);  // 6e5 values, 1.2e6 vertices
  geom::Result<geom::HeightMap> m = geom::ReadHeightMap(big, false, &warning);
  EXPECT_FALSE(m.Ok());
  EXPECT_EQ(m.error, "surface(): too many values: more than 500000 in '" + big +
                         "' (limit kMaxPrimitiveVertices = 1e+06, two vertices a value)");
  std::string ok = write("ok.dat", 100, 600);  // 6e4 values
  m = geom::ReadHeightMap(ok, false, &warning);
  ASSERT_TRUE(m.Ok()) << m.error;
  EXPECT_EQ(m.value.rows, 100);
  EXPECT_EQ(m.value.columns, 600);
  std::string huge = (dir / "huge.dat").string();
  {
    std::ofstream f(huge);
    f.seekp((std::streamoff(256) << 20) + 10);  // sparse: 256 MiB + 11 bytes
    f << '\n';
  }
  m = geom::ReadHeightMap(huge, false, &warning);
  EXPECT_FALSE(m.Ok());
  EXPECT_EQ(m.error, "surface(): file '" + huge +
                         "' too large: 268435467 bytes (limit kMaxSurfaceFileBytes = 268435456)");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace bspcsg::eval
