// tests/cli2/cli2_export2d_test.cpp — a 2D top-level object written as .svg and .dxf (as
// `openscad -o x.svg` does): exact file contents, outlines sanitised as OpenSCAD's (outer CCW,
// holes CW, quantised to 1/65536), y negated in SVG; mesh formats refuse a 2D object and
// .svg/.dxf a 3D one, leaving no file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "backend.h"
#include "cli/cli_test_util.h"

namespace bspcsg::testing {
namespace {

// A 10 x 10 square with a hexagonal hole, and a 3 x 4 square apart: three outlines.
constexpr const char* kShape =
    "difference() { square(10); translate([5, 5]) circle(2, $fn = 6); }\n"
    "translate([20, 0]) square([3, 4]);\n";

TEST(Export2d, SvgOfSquareWithHexagonHoleAndSecondSquare) {
  TempDir dir;
  WriteText(dir / "s.scad", kShape);
  RunResult r = RunBspcsg(dir, {dir / "s.scad", "-o", dir / "s.svg"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  // The hexagon's vertices are quantised to 1/65536 (5 + 2 sin 60° -> 6.7320404052734375).
  EXPECT_EQ(ReadText(dir / "s.svg"),
            "<?xml version=\"1.0\" standalone=\"no\"?>\n"
            "<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG 1.1//EN\" "
            "\"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd\">\n"
            "<svg width=\"23mm\" height=\"10mm\" viewBox=\"0 -10 23 10\" "
            "xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\">\n"
            "<title>bspcsg model</title>\n"
            "<path d=\"\n"
            "M 10,-10 L 0,-10 L 0,0 L 10,0 z\n"
            "M 4,-3.2679443359375 L 3,-5 L 4,-6.7320404052734375 L 6,-6.7320404052734375 L 7,-5 "
            "L 6,-3.2679443359375 z\n"
            "M 23,-4 L 20,-4 L 20,0 L 23,0 z\n"
            "\" stroke=\"black\" fill=\"lightgray\" stroke-width=\"0.5\"/>\n"
            "</svg>\n");
}

TEST(Export2d, DxfHasOneLinePerEdge) {
  TempDir dir;
  WriteText(dir / "s.scad", kShape);
  RunResult r = RunBspcsg(dir, {dir / "s.scad", "-o", dir / "s.dxf"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::string d = ReadText(dir / "s.dxf");
  const std::string head =
      "  0\nSECTION\n  2\nBLOCKS\n  0\nENDSEC\n  0\nSECTION\n  2\nENTITIES\n  0\nLINE\n";
  const std::string tail = "\n  0\nENDSEC\n  0\nEOF\n";
  ASSERT_GT(d.size(), head.size() + tail.size());
  EXPECT_EQ(d.substr(0, head.size()), head);
  EXPECT_EQ(d.substr(d.size() - tail.size()), tail);
  // 4 + 6 + 4 edges, each from one outline vertex to the next (the outer square's first edge).
  size_t lines = 0;
  for (size_t at = d.find("\nLINE\n"); at != std::string::npos; at = d.find("\nLINE\n", at + 1))
    ++lines;
  EXPECT_EQ(lines, 14u);
  EXPECT_NE(d.find("  0\nLINE\n  8\n0\n 10\n10\n 20\n10\n 11\n0\n 21\n10\n"), std::string::npos);
}

// A negative-determinant transform turns an exact square clockwise; the export sanitises it.
TEST(Export2d, MirroredSquareIsWrittenCounterClockwise) {
  TempDir dir;
  WriteText(dir / "m.scad", "mirror([1, 0]) square([2, 1]);\n");
  RunResult r = RunBspcsg(dir, {dir / "m.scad", "--export-format", "svg", "-o", dir / "m.out"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::string s = ReadText(dir / "m.out");
  size_t at = s.find("<path d=\"\n");
  ASSERT_NE(at, std::string::npos) << s;
  // y negated: a counter-clockwise outline in the model is clockwise in SVG's y-down frame.
  EXPECT_EQ(s.substr(at + 10, s.find(" z\n", at) - at - 10), "M 0,-1 L -2,-1 L -2,0 L 0,0");
}

TEST(Export2d, MeshFormatOfA2dObjectFailsAndWritesNothing) {
  TempDir dir;
  WriteText(dir / "s.scad", kShape);
  RunResult r = RunBspcsg(dir, {dir / "s.scad", "-o", dir / "s.stl"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, (dir / "s.stl") +
                       ": error: the top-level object is 2D: write it as .svg or .dxf, or "
                       "extrude it (linear_extrude, rotate_extrude) to write a mesh\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "s.stl"));
}

TEST(Export2d, SvgOfA3dObjectFailsAndWritesNothing) {
  TempDir dir;
  WriteText(dir / "c.scad", "cube(1);\n");
  RunResult r = RunBspcsg(dir, {dir / "c.scad", "-o", dir / "c.svg", "-o", dir / "c.off"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, (dir / "c.svg") +
                       ": error: the top-level object is 3D: .svg and .dxf take a 2D object "
                       "(projection() makes one)\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "c.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir / "c.off"));  // the other -o is still written
}

TEST(Export2d, EmptyShapeIsAnError) {
  TempDir dir;
  WriteText(dir / "e.scad", "difference() { square(1); square(2); }\n");
  RunResult r = RunBspcsg(dir, {dir / "e.scad", "-o", dir / "e.svg"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("the top-level object is empty; nothing to export"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "e.svg"));
}

// The encoders alone: shortest round-trip numbers, no "-0".
TEST(Export2d, EncodersWriteShortestNumbers) {
  std::vector<backend::Outline2> tri = {{{0.1, 0}, {1.0 / 3, 0}, {0, -0.0}}};
  std::string svg = backend::EncodeSvg(tri);
  EXPECT_NE(svg.find("M 0.1,0 L 0.3333333333333333,0 L 0,0 z\n"), std::string::npos) << svg;
  EXPECT_NE(svg.find("viewBox=\"0 0 1 0\""), std::string::npos) << svg;  // whole mm
  std::string dxf = backend::EncodeDxf(tri);
  EXPECT_NE(dxf.find(" 10\n0.3333333333333333\n 20\n0\n 11\n0\n 21\n0\n"), std::string::npos)
      << dxf;
}

}  // namespace
}  // namespace bspcsg::testing
