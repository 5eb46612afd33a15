// tests/cli/cli_boolean_test.cpp — `bspcsg boolean` and `bspcsg diff` through the kernel: two
// overlapping cubes, every operation into every format; outputs closed manifold with the
// analytic volume; diff exit codes and JSON.
#include <gtest/gtest.h>

#include <cstdlib>

#include "cli/cli_test_util.h"
#include "mesh_check.h"
#include "mesh_io.h"

namespace bspcsg::testing {
namespace {

// A = [0,2]^3 and B = [1,3]^3 overlap in [1,2]^3: |A| = |B| = 8, |A∩B| = 1.
struct CubePair {
  TempDir dir;
  std::string a = dir / "a.off", b = dir / "b.obj";
  CubePair() {
    WriteText(a, OffText(Cube({0, 0, 0}, {2, 2, 2})));
    std::ostringstream obj;  // with v/vt/vn face indices
    obj << "vt 0 0\nvn 0 0 1\n";
    PolyMesh m = Cube({1, 1, 1}, {2, 2, 2});
    for (const auto& v : m.vertices) obj << "v " << v[0] << " " << v[1] << " " << v[2] << "\n";
    for (const auto& f : m.faces) {
      obj << "f";
      for (auto i : f) obj << " " << i + 1 << "/1/1";
      obj << "\n";
    }
    WriteText(b, obj.str());
  }
};

// Reads an output back (STL corners welded) and returns its triangulation.
TriMesh ReadBack(const std::string& path) {
  PolyMesh m;
  std::string error;
  EXPECT_TRUE(io::ReadMesh(path, &m, &error)) << error;
  return Triangulate(m);
}

std::string Describe(const EdgeReport& e) {
  return std::to_string(e.boundaryEdges) + " boundary, " + std::to_string(e.nonManifoldEdges) +
         " non-manifold, " + std::to_string(e.misorientedEdges) + " misoriented, " +
         std::to_string(e.degenerateTriangles) + " degenerate";
}

// Reads an output back and checks it is a closed, consistently oriented manifold.
double ClosedVolume(const std::string& path) {
  TriMesh t = ReadBack(path);
  EdgeReport e = CheckEdges(t);
  EXPECT_TRUE(e.ClosedManifold()) << path << ": " << Describe(e);
  return SignedVolume(t);
}

TEST(CliBoolean, OverlappingCubesEveryOpEveryFormat) {
  CubePair p;
  const std::pair<const char*, double> ops[] = {
      {"union", 15}, {"intersection", 1}, {"difference", 7}};
  for (const auto& [op, volume] : ops)
    for (const char* ext : {".stl", ".off", ".obj", ".ply"}) {
      SCOPED_TRACE(std::string(op) + ext);
      std::string out = p.dir / (std::string(op) + ext);
      RunResult r = RunBspcsg(p.dir, {"boolean", op, p.a, p.b, "-o", out});
      ASSERT_EQ(r.exitCode, 0) << r.err;
      EXPECT_EQ(r.err, "");
      EXPECT_DOUBLE_EQ(ClosedVolume(out), volume);
    }
}

// A xor B of overlapping solids: A−B and B−A touch along the curves where the two boundaries
// cross (here 6 edges of [1,2]^3), so the point set itself is not edge-manifold there. Checked:
// volume, closed, consistently oriented; the kernel keeps the sheets apart there (see
// XorOverlappingCubesIsEdgeManifold).
TEST(CliBoolean, XorOverlappingCubesEveryFormat) {
  CubePair p;
  for (const char* ext : {".stl", ".off", ".obj", ".ply"}) {
    SCOPED_TRACE(ext);
    std::string out = p.dir / (std::string("xor") + ext);
    RunResult r = RunBspcsg(p.dir, {"boolean", "xor", p.a, p.b, "-o", out});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    TriMesh t = ReadBack(out);
    EdgeReport e = CheckEdges(t);
    EXPECT_EQ(e.boundaryEdges, 0u) << Describe(e);
    EXPECT_EQ(e.misorientedEdges, 0u) << Describe(e);
    EXPECT_EQ(e.degenerateTriangles, 0u) << Describe(e);
    EXPECT_DOUBLE_EQ(SignedVolume(t), 14);
  }
}

TEST(CliBoolean, XorOverlappingCubesIsEdgeManifold) {
  CubePair p;
  std::string out = p.dir / "xor.off";
  RunResult r = RunBspcsg(p.dir, {"boolean", "xor", p.a, p.b, "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_DOUBLE_EQ(ClosedVolume(out), 14);
}

// B strictly inside A: A xor B is A with a cavity (two shells), a proper closed manifold.
TEST(CliBoolean, XorNestedCubesIsCavity) {
  TempDir dir;
  std::string a = dir / "a.off", b = dir / "b.off", out = dir / "out.obj";
  WriteText(a, OffText(Cube({0, 0, 0}, {2, 2, 2})));
  WriteText(b, OffText(Cube({0.5, 0.5, 0.5}, {1, 1, 1})));
  RunResult r = RunBspcsg(dir, {"boolean", "xor", a, b, "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_DOUBLE_EQ(ClosedVolume(out), 7);
}

TEST(CliBoolean, AsciiStlAndHeuristics) {
  CubePair p;
  for (const char* h : {"fewest", "balanced", "axis"}) {
    SCOPED_TRACE(h);
    std::string out = p.dir / (std::string(h) + ".stl");
    RunResult r = RunBspcsg(
        p.dir, {"boolean", "difference", p.a, p.b, "-o", out, "--ascii-stl", "--heuristic", h});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(ReadText(out).substr(0, 13), "solid bspcsg\n");
    EXPECT_DOUBLE_EQ(ClosedVolume(out), 7);
  }
}

// A − B − C with C = [0,1]^3 (inside A, disjoint from B): 8 − 1 − 1.
TEST(CliBoolean, DifferenceOfThree) {
  CubePair p;
  std::string c = p.dir / "c.off", out = p.dir / "out.off";
  WriteText(c, OffText(Cube({0, 0, 0}, {1, 1, 1})));
  RunResult r = RunBspcsg(p.dir, {"boolean", "difference", p.a, p.b, c, "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_DOUBLE_EQ(ClosedVolume(out), 6);
  r = RunBspcsg(p.dir, {"boolean", "union", p.a, p.b, c, "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_DOUBLE_EQ(ClosedVolume(out), 15);
}

TEST(CliBoolean, InsideOutInputIsReversedWithWarning) {
  CubePair p;
  PolyMesh m = Cube({1, 1, 1}, {2, 2, 2});
  io::ReverseFaces(&m);
  std::string inv = p.dir / "inv.off", out = p.dir / "out.off";
  WriteText(inv, OffText(m));
  RunResult r = RunBspcsg(p.dir, {"boolean", "intersection", p.a, inv, "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err,
            inv + ": warning: mesh is inside out (negative volume); its faces were reversed\n");
  EXPECT_DOUBLE_EQ(ClosedVolume(out), 1);
}

TEST(CliBoolean, StatsGoToStderr) {
  CubePair p;
  std::string out = p.dir / "out.off";
  RunResult r = RunBspcsg(p.dir, {"boolean", "union", p.a, p.b, "-o", out, "--stats"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("bspcsg: stats: input " + p.a + ": BSP "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bspcsg: stats: result: BSP "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bspcsg: stats: kernel: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bspcsg: stats: time: read "), std::string::npos) << r.err;
  PolyMesh m;
  std::string error;
  ASSERT_TRUE(io::ReadMesh(out, &m, &error)) << error;
  EXPECT_NE(r.err.find("bspcsg: stats: output: " + std::to_string(m.faces.size()) + " triangles"),
            std::string::npos)
      << r.err;
}

TEST(CliBoolean, EmptyResultWarns) {
  TempDir dir;
  std::string a = dir / "a.off", b = dir / "b.off", out = dir / "out.off";
  WriteText(a, OffText(Cube({0, 0, 0})));
  WriteText(b, OffText(Cube({5, 0, 0})));
  RunResult r = RunBspcsg(dir, {"boolean", "intersection", a, b, "-o", out});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.err, "bspcsg: warning: the result of 'intersection' is empty; " + out +
                       " has no triangles\n");
  EXPECT_EQ(ReadText(out), "OFF\n0 0 0\n");
}

// Coplanar contact: two unit cubes sharing the face x = 1 fuse into one 2x1x1 box.
TEST(CliBoolean, UnionSharingAFace) {
  TempDir dir;
  std::string a = dir / "a.off", b = dir / "b.off", out = dir / "out.off";
  WriteText(a, OffText(Cube({0, 0, 0})));
  WriteText(b, OffText(Cube({1, 0, 0})));
  RunResult r = RunBspcsg(dir, {"boolean", "union", a, b, "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_DOUBLE_EQ(ClosedVolume(out), 2);
  r = RunBspcsg(dir, {"diff", out, a});
  EXPECT_EQ(r.exitCode, 3);
  EXPECT_EQ(r.out,
            "{\"volume_a\":2,\"volume_b\":1,\"a_minus_b\":1,\"b_minus_a\":0,"
            "\"symmetric_difference\":1,\"relative\":0.5,\"tolerance\":1e-06,"
            "\"within_tolerance\":false,\"read_error_a\":0,\"read_error_b\":0}\n");
}

// An input whose two cubes touch along one edge (welded: the edge is in four faces, two each
// way), as OpenSCAD writes such models: a valid solid. Filling the corner gives an L of three.
TEST(CliBoolean, InputWithCubesTouchingAlongAnEdge) {
  TempDir dir;
  std::string a = dir / "edge.off", b = dir / "fill.off", out = dir / "out.off";
  WriteText(a, OffText(Concat(Cube(), Cube({1, 1, 0}))));
  WriteText(b, OffText(Cube({1, 0, 0})));
  RunResult r = RunBspcsg(dir, {"boolean", "union", a, b, "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_DOUBLE_EQ(ClosedVolume(out), 3);
  r = RunBspcsg(dir, {"diff", a, a});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"volume_a\":2,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"read_error_a\":0,"), std::string::npos) << r.out;
}

TEST(CliBoolean, SelfDifferenceIsEmpty) {
  CubePair p;
  std::string out = p.dir / "out.stl";
  RunResult r = RunBspcsg(p.dir, {"boolean", "difference", p.a, p.a, "-o", out});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.err,
            "bspcsg: warning: the result of 'difference' is empty; " + out + " has no triangles\n");
  EXPECT_EQ(ReadText(out).size(), 84u);  // binary STL header + count 0
}

TEST(CliBoolean, UnwritableOutputLeavesNothing) {
  CubePair p;
  std::string out = p.dir / "missing/out.stl";
  RunResult r = RunBspcsg(p.dir, {"boolean", "union", p.a, p.b, "-o", out});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, out + ": error: cannot create temporary file: No such file or directory\n");
  EXPECT_EQ(p.dir.List(), (std::vector<std::string>{"a.off", "b.obj"}));
}

TEST(CliDiff, SameFileIsZero) {
  CubePair p;
  RunResult r = RunBspcsg(p.dir, {"diff", p.a, p.a});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out,
            "{\"volume_a\":8,\"volume_b\":8,\"a_minus_b\":0,\"b_minus_a\":0,"
            "\"symmetric_difference\":0,\"relative\":0,\"tolerance\":1e-06,"
            "\"within_tolerance\":true,\"read_error_a\":0,\"read_error_b\":0}\n");
}

// The same cube written as OFF quads and as a binary STL of triangles is the same solid.
TEST(CliDiff, SameSolidDifferentFormats) {
  CubePair p;
  std::string stl = p.dir / "a.stl", error;
  ASSERT_TRUE(io::WriteMesh(stl, Triangulate(Cube({0, 0, 0}, {2, 2, 2})), &error)) << error;
  RunResult r = RunBspcsg(p.dir, {"diff", p.a, stl});
  EXPECT_EQ(r.exitCode, 0) << r.err << r.out;
}

TEST(CliDiff, DifferentCubesExit3) {
  CubePair p;
  RunResult r = RunBspcsg(p.dir, {"diff", p.a, p.b});
  EXPECT_EQ(r.exitCode, 3) << r.err;
  EXPECT_EQ(r.out,
            "{\"volume_a\":8,\"volume_b\":8,\"a_minus_b\":7,\"b_minus_a\":7,"
            "\"symmetric_difference\":14,\"relative\":1.75,\"tolerance\":1e-06,"
            "\"within_tolerance\":false,\"read_error_a\":0,\"read_error_b\":0}\n");
  r = RunBspcsg(p.dir, {"diff", p.a, p.b, "--tolerance", "2"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
}

// A file full of sub-grid slivers (bspcsg's own float output of a tetrahedron minus a sphere)
// cannot be read exactly onto the grid: diff says by how much, instead of a silent verdict.
TEST(CliDiff, SubGridSliversAreReported) {
  // A file whose snapped faces fold: read 1.6e-9 off its own volume (3.4e-6 before cells were
  // labelled by the winding number, 2.4e-3 before splinters were consumed). Under the default
  // tolerance (warnings from 1e-7) nothing is said; asked for 1e-9, the residue is reported.
  TempDir dir;
  std::string f = std::string(BSPCSG_TEST_DATA) + "/runtime/reimport_tetra_minus_sphere.off";
  const std::string warn = "bspcsg: warning: '" + f + "' read onto the grid encloses ";
  RunResult r = RunBspcsg(dir, {"diff", f, f});
  EXPECT_EQ(r.exitCode, 0) << r.err;  // the same solid twice: no difference
  EXPECT_NE(r.out.find("\"relative\":0,"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find(warn), std::string::npos) << r.err;
  size_t at = r.out.find("\"read_error_a\":");
  ASSERT_NE(at, std::string::npos);
  double e = std::atof(r.out.c_str() + at + 15);
  EXPECT_GT(e, 0);  // not exact: the day it is, this test must change
  EXPECT_LT(e, 1e-8);
  r = RunBspcsg(dir, {"diff", f, f, "--tolerance", "1e-9"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  size_t first = r.err.find(warn), second = r.err.find(warn, first + 1);
  EXPECT_NE(first, std::string::npos) << r.err;
  EXPECT_NE(second, std::string::npos) << r.err;
  EXPECT_NE(r.err.find("relative more than the file (sub-grid slivers, or faces crossing each "
                       "other); the comparison is no more accurate than that\n"),
            std::string::npos)
      << r.err;
}

// bspcsg's own output of OpenSCAD's example001 (sphere minus three cylinders): once snapped, a few
// of its sliver faces fold, so the faces cannot match any tree, and which cells the leaves call
// IN depends on the build's random choices: read error 1.5e-4. Keeping the tree of 5 builds
// nearest the file's volume: 7.4e-10; cells labelled by the winding number (one build): 1.1e-10.
TEST(CliDiff, FoldedSliversAreLabelledByTheWindingNumber) {
  TempDir dir;
  std::string f = std::string(BSPCSG_TEST_DATA) + "/runtime/reimport_example001.off";
  RunResult r = RunBspcsg(dir, {"diff", f, f});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  size_t at = r.out.find("\"read_error_a\":");
  ASSERT_NE(at, std::string::npos) << r.out;
  double e = std::atof(r.out.c_str() + at + 15);
  EXPECT_LT(e, 1e-8) << r.out;
  at = r.out.find("\"volume_a\":");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::atof(r.out.c_str() + at + 11), 18241.62343, 1e-3) << r.out;
}

}  // namespace
}  // namespace bspcsg::testing
