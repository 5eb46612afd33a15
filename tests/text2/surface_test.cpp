// tests/text2/surface_test.cpp — surface(): .dat and PNG height maps, the solid's shape
// (closed, analytic volume: each cell contributes its corner mean minus the floor), the .csg
// text. Volumes of the same files agree with OpenSCAD 2021.01 (tests/compare/models/surface_*).
#include <gtest/gtest.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "eval/eval_harness.h"
#include "geom/surface.h"

namespace bspcsg::geom {
namespace {

std::string TempFile(const std::string& name, const std::string& bytes) {
  auto dir = std::filesystem::temp_directory_path() / "bspcsg_text2";
  std::filesystem::create_directories(dir);
  std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// Signed volume (positive when faces are clockwise seen from outside, polyhedron() order).
double Volume(const SurfaceMesh& m) {
  double v = 0;
  for (const auto& f : m.faces)
    for (size_t i = 1; i + 1 < f.size(); ++i) {
      const auto &a = m.points[f[0]], &b = m.points[f[i + 1]], &c = m.points[f[i]];
      v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
           a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
  return v / 6;
}

// Every directed edge appears once and its reverse once: closed and consistently oriented.
void ExpectClosed(const SurfaceMesh& m) {
  std::map<std::pair<int64_t, int64_t>, int> edges;
  for (const auto& f : m.faces)
    for (size_t i = 0; i < f.size(); ++i) ++edges[{f[i], f[(i + 1) % f.size()]}];
  for (const auto& [e, n] : edges) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(edges.count({e.second, e.first}), 1u) << e.first << "->" << e.second;
  }
}

HeightMap Read(const std::string& path, bool invert = false, std::string* warning = nullptr) {
  std::string w;
  Result<HeightMap> r = ReadHeightMap(path, invert, warning ? warning : &w);
  EXPECT_TRUE(r.Ok()) << r.error;
  return r.value;
}

TEST(Surface2, DatVolumeIsAnalytic) {
  std::string path = TempFile("m.dat", "# rows are y\n1 2 3\n4 5 6\n\n   \n0 -1 2.5\n");
  HeightMap m = Read(path);
  ASSERT_EQ(m.rows, 3);
  ASSERT_EQ(m.columns, 3);
  EXPECT_EQ(m.At(2, 1), -1);
  SurfaceMesh s = SurfaceSolid(m, false);
  ExpectClosed(s);
  // floor = min(0, -1 - 1) = -2; cells: means 3, 4, 2, 3.125 → (3+2)+(4+2)+(2+2)+(3.125+2).
  EXPECT_DOUBLE_EQ(Volume(s), 20.125);       // OpenSCAD 2021.01: 20.125 as well
  EXPECT_EQ(s.points.size(), 9u + 4u + 8u);  // grid, cell centres, floor ring
  EXPECT_EQ(s.faces.size(), 16u + 8u + 1u);  // 4 per cell, one per border segment, bottom
  SurfaceMesh c = SurfaceSolid(m, true);
  EXPECT_DOUBLE_EQ(Volume(c), 20.125);
  double minX = 1e9, maxX = -1e9;
  for (const auto& p : c.points) minX = std::min(minX, p[0]), maxX = std::max(maxX, p[0]);
  EXPECT_EQ(minX, -1);
  EXPECT_EQ(maxX, 1);
}

TEST(Surface2, DatShortRowsAreZeroAndBadTokensStop) {
  std::string w;
  HeightMap m = Read(TempFile("short.dat", "3 3 3\n3\n3 3 x 9\n1 1 1\n"), false, &w);
  EXPECT_EQ(m.rows, 3);  // the partial third row is kept, reading stops there
  EXPECT_EQ(m.columns, 3);
  EXPECT_EQ(m.At(1, 1), 0);
  EXPECT_EQ(m.At(2, 1), 3);
  EXPECT_EQ(m.At(2, 2), 0);
  EXPECT_NE(w.find("Illegal value in '"), std::string::npos);
}

TEST(Surface2, SingleRowHasNoSolid) {
  HeightMap m = Read(TempFile("row.dat", "1 2 3\n"));
  EXPECT_TRUE(SurfaceSolid(m, false).faces.empty());
}

TEST(Surface2, PngLumaMapping) {
  // 2×2 RGB: top row red, green; bottom row blue, white.
  const unsigned char px[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255};
  int len = 0;
  unsigned char* png = stbi_write_png_to_mem(px, 6, 2, 2, 3, &len);
  ASSERT_NE(png, nullptr);
  std::string path = TempFile("rgb.png", std::string(reinterpret_cast<char*>(png), len));
  STBIW_FREE(png);
  HeightMap m = Read(path);
  ASSERT_EQ(m.rows, 2);
  // Row 0 is the image's bottom row.
  EXPECT_NEAR(m.At(0, 0), 100.0 / 255 * 0.0722 * 255, 1e-12);
  EXPECT_NEAR(m.At(0, 1), 100.0 / 255 * 255, 1e-9);
  EXPECT_NEAR(m.At(1, 0), 100.0 / 255 * 0.2126 * 255, 1e-12);
  EXPECT_NEAR(m.At(1, 1), 100.0 / 255 * 0.7152 * 255, 1e-12);
  HeightMap inv = Read(path, true);
  EXPECT_NEAR(inv.At(1, 1), 100.0 / 255 * (1 - 0.7152 * 255), 1e-12);  // 2021.01's formula
  SurfaceMesh s = SurfaceSolid(m, false);
  ExpectClosed(s);
  double mean = (m.At(0, 0) + m.At(0, 1) + m.At(1, 0) + m.At(1, 1)) / 4;
  // The floor is min(0, smallest − 1) = 0 here (every value ≥ 1): the volume is the mean, 50.
  EXPECT_NEAR(Volume(s), mean, 1e-9);
  EXPECT_NEAR(mean, 50, 1e-9);
}

TEST(Surface2, CsgTextAndMissingFile) {
  std::string path = TempFile("c.dat", "1 2\n3 4\n");
  auto r = eval::testing::RunScript("surface(\"" + path +
                                    "\", center=true, convexity=4);\n"
                                    "surface(file=\"" +
                                    path + "\", invert=true);");
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_EQ(eval::DumpCsg(*r.result.dag.Root()),
            "surface(file = \"" + path + "\", center = true, invert = false, timestamp = 0);\n" +
                "surface(file = \"" + path +
                "\", center = false, invert = true, timestamp = 0);\n\n");
  EXPECT_EQ(r.result.dag.Root()->children[0]->dim, 3);
  auto bad = eval::testing::RunScript("surface(\"/nonexistent/x.dat\");");
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.diagnostics,
            "t.scad:1:1: error: surface(\"/nonexistent/x.dat\"): cannot open file "
            "'/nonexistent/x.dat'\n");
}

}  // namespace
}  // namespace bspcsg::geom
