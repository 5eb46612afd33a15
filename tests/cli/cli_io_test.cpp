// tests/cli/cli_io_test.cpp — `bspcsg boolean` / `bspcsg diff` usage and input errors: exact
// message, exit code 2 (usage) or 1 (input), and no output file left behind.
#include <gtest/gtest.h>

#include <cmath>

#include "cli/cli_test_util.h"

namespace bspcsg::testing {
namespace {

const std::string kBooleanUsage =
    "usage: bspcsg boolean union|intersection|difference|xor A B [C ...] -o OUT [--stats] "
    "[--heuristic fewest|balanced|axis] [--ascii-stl] [--ascii-ply]\n";
const std::string kDiffUsage =
    "usage: bspcsg diff A B [--tolerance T] [--heuristic fewest|balanced|axis]\n";

void ExpectUsage(const TempDir& dir, const std::vector<std::string>& args, const std::string& line,
                 const std::string& usage) {
  RunResult r = RunBspcsg(dir, args);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, line + "\n" + usage);
  EXPECT_EQ(r.out, "");
}

TEST(CliBoolean, UsageErrors) {
  TempDir dir;
  std::string a = dir / "a.off", b = dir / "b.off", out = dir / "out.stl";
  ExpectUsage(dir, {"boolean"}, "bspcsg: error: missing operation", kBooleanUsage);
  ExpectUsage(dir, {"boolean", "merge", a, b, "-o", out},
              "bspcsg: error: unknown operation 'merge' (expected union, intersection, difference "
              "or xor)",
              kBooleanUsage);
  ExpectUsage(dir, {"boolean", "union", a, "-o", out},
              "bspcsg: error: 'union' needs at least two input files", kBooleanUsage);
  ExpectUsage(dir, {"boolean", "union", a, b}, "bspcsg: error: missing output file (-o OUT)",
              kBooleanUsage);
  ExpectUsage(dir, {"boolean", "union", a, b, "-o"}, "bspcsg: error: option '-o' needs a file name",
              kBooleanUsage);
  ExpectUsage(dir, {"boolean", "union", a, b, "-o", out, "--fast"},
              "bspcsg: error: unknown option '--fast'", kBooleanUsage);
  ExpectUsage(dir, {"boolean", "union", a, b, "-o", out, "--heuristic", "random"},
              "bspcsg: error: --heuristic expects fewest, balanced or axis", kBooleanUsage);
  ExpectUsage(dir, {"boolean", "union", a, b, "-o", dir / "out.3ds"},
              dir / "out.3ds: error: unknown mesh format '.3ds' (expected .stl .off .obj .ply)",
              kBooleanUsage);
  EXPECT_TRUE(dir.List().empty());
}

// The result can be written as 3MF or AMF (the back end's writers) and read back by the same
// command: the union of two unit cubes overlapping by half has volume 1.5 either way.
TEST(CliBoolean, WritesAndReads3mfAndAmf) {
  TempDir dir;
  WriteText(dir / "a.off", OffText(Cube()));
  WriteText(dir / "b.off", OffText(Cube({0.5, 0, 0})));
  for (const char* ext : {"3mf", "amf"}) {
    const std::string out = dir / (std::string("u.") + ext);
    RunResult r = RunBspcsg(dir, {"boolean", "union", dir / "a.off", dir / "b.off", "-o", out});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = RunBspcsg(dir, {"diff", out, dir / "a.off"});
    EXPECT_EQ(r.exitCode, 3);  // differs from the cube: it is the union
    EXPECT_EQ(r.out.rfind("{\"volume_a\":1.5,\"volume_b\":1,\"a_minus_b\":0.5,", 0), 0u) << r.out;
  }
}

TEST(CliBoolean, Help) {
  TempDir dir;
  RunResult r = RunBspcsg(dir, {"boolean", "--help"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.out, kBooleanUsage);
}

TEST(CliDiff, UsageErrors) {
  TempDir dir;
  ExpectUsage(dir, {"diff", "a.off"}, "bspcsg: error: diff needs exactly two input files",
              kDiffUsage);
  ExpectUsage(dir, {"diff", "a.off", "b.off", "--tolerance", "-1"},
              "bspcsg: error: --tolerance expects a non-negative number", kDiffUsage);
  ExpectUsage(dir, {"diff", "a.off", "b.off", "--tolerance=x"},
              "bspcsg: error: --tolerance expects a non-negative number", kDiffUsage);
}

// Each bad input: exit 1, one line naming the file, no output (nor temporary) file.
class CliBadInput : public ::testing::Test {
 protected:
  void Expect(const std::string& name, const std::string& content, const std::string& problem) {
    SCOPED_TRACE(name);
    WriteText(dir_ / "good.off", OffText(Cube()));
    if (!content.empty() || name.find("empty") != std::string::npos)
      WriteText(dir_ / name, content);
    for (const char* op : {"union", "difference"}) {
      RunResult r =
          RunBspcsg(dir_, {"boolean", op, dir_ / "good.off", dir_ / name, "-o", dir_ / "out.off"});
      EXPECT_EQ(r.exitCode, 1);
      EXPECT_EQ(r.err, dir_ / name + problem + "\n");
    }
    RunResult r = RunBspcsg(dir_, {"diff", dir_ / name, dir_ / "good.off"});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err, dir_ / name + problem + "\n");
    EXPECT_EQ(r.out, "");
    std::vector<std::string> files = dir_.List();
    files.erase(std::remove(files.begin(), files.end(), "good.off"), files.end());
    files.erase(std::remove(files.begin(), files.end(), name), files.end());
    EXPECT_TRUE(files.empty()) << files[0];
  }
  TempDir dir_;
};

TEST_F(CliBadInput, MissingFile) { Expect("tray.stl", "", ": error: cannot open file"); }

TEST_F(CliBadInput, UnknownExtension) {
  Expect("x.foo", "OFF\n",
         ": error: unknown mesh format '.foo' (expected .stl .off .obj .ply .3mf .amf)");
}

TEST_F(CliBadInput, EmptyFile) { Expect("empty.stl", "", ": error: file contains no triangles"); }

TEST_F(CliBadInput, NaNCoordinate) {
  PolyMesh m = Cube();
  m.vertices[3][1] = std::nan("");
  Expect("nan.off", OffText(m), ": error: non-finite vertex coordinate (vertex 3)");
}

TEST_F(CliBadInput, OpenMesh) {
  PolyMesh m = Cube();
  m.faces.pop_back();
  Expect("open.off", OffText(m),
         ": error: mesh is not closed: 4 boundary edges (between vertices 1 and 3)");
}

TEST_F(CliBadInput, NonManifoldFin) {
  PolyMesh m = Cube();
  m.vertices.push_back({0.5, -1, 0});
  m.faces.push_back({0, 1, 8});
  Expect(
      "fin.off", OffText(m),
      ": error: mesh is not manifold: 1 edge in more than two faces (between vertices 0 and 1, in "
      "3 faces)");
}

TEST_F(CliBadInput, InconsistentOrientation) {
  PolyMesh m = Cube();
  std::reverse(m.faces[2].begin(), m.faces[2].end());
  Expect(
      "flip.off", OffText(m),
      ": error: inconsistent face orientation: 4 edges used twice in the same direction (between "
      "vertices 0 and 1)");
}

TEST_F(CliBadInput, SyntaxErrorWithLine) {
  Expect("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
         ":4: error: face index 4 out of range (3 vertices so far)");
}

}  // namespace
}  // namespace bspcsg::testing
