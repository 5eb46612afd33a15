// tests/cli2/cli2_outputs_test.cpp — runs `bspcsg MODEL` with several -o: every file is written,
// byte-identical to a run with that -o alone; the depfile names every output as a target;
// --export-format needs a single -o; -j; failures leave no file and keep an older good one.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli/cli_test_util.h"
#include "cli2/pty_util.h"

namespace bspcsg::testing {
namespace {

// ECHOs once per evaluation; $preview adds a cube to the preview (.csg) tree only.
constexpr const char* kModel =
    "include <inc.scad>\n"
    "echo(\"built\", w);\n"
    "color(\"red\") difference() { cube(10); translate([5, 5, 5]) sphere(4, $fn = 12); }\n"
    "if ($preview) translate([20, 0, 0]) cube(2);\n";

class Cli2Outputs : public ::testing::Test {
 protected:
  void SetUp() override {
    WriteText(dir_ / "m.scad", kModel);
    WriteText(dir_ / "inc.scad", "w = 3;\n");
  }
  bool Exists(const std::string& name) const { return std::filesystem::exists(dir_ / name); }
  TempDir dir_;
};

TEST_F(Cli2Outputs, SeveralOutputsEqualSingleRuns) {
  const std::vector<std::string> exts = {"glb", "stl", "off", "csg", "gltf", "png", "obj"};
  std::vector<std::string> args = {dir_ / "m.scad", "--imgsize=64,48"};
  for (const auto& e : exts) {
    args.push_back("-o");
    args.push_back(dir_ / ("all." + e));
  }
  RunResult all = RunBspcsg(dir_, args);
  ASSERT_EQ(all.exitCode, 0) << all.err;
  // One evaluation is heard (the .csg's silent preview evaluation is not); stderr is not a
  // terminal, so no progress bar either.
  EXPECT_EQ(all.err, "ECHO: \"built\", 3\n");
  for (const auto& e : exts) {
    RunResult one =
        RunBspcsg(dir_, {dir_ / "m.scad", "--imgsize=64,48", "-o", dir_ / ("one." + e)});
    ASSERT_EQ(one.exitCode, 0) << e << ": " << one.err;
    std::string a = ReadText(dir_ / ("all." + e)), b = ReadText(dir_ / ("one." + e));
    EXPECT_FALSE(a.empty()) << e;
    if (e == "gltf") {  // names its buffer file (NAME.bin), written beside it
      size_t at = b.find("\"one.bin\"");
      ASSERT_NE(at, std::string::npos);
      b.replace(at, 9, "\"all.bin\"");
      EXPECT_EQ(b.find("one.bin"), std::string::npos);
      std::string binAll = ReadText(dir_ / "all.bin");
      EXPECT_FALSE(binAll.empty());
      EXPECT_TRUE(binAll == ReadText(dir_ / "one.bin")) << "the .gltf's .bin differs";
    }
    EXPECT_TRUE(a == b) << "." << e << " differs from a single -o run";
  }
  // The .csg is the preview's tree (with the $preview cube), the meshes are not.
  EXPECT_NE(ReadText(dir_ / "all.csg").find("cube(size = [2, 2, 2]"), std::string::npos);
  EXPECT_EQ(ReadText(dir_ / "all.off").substr(0, 4), "OFF\n");
}

TEST_F(Cli2Outputs, DepfileListsEveryOutputAsATarget) {
  RunResult r = RunBspcsg(dir_, {dir_ / "m.scad", "-o", dir_ / "a.glb", "-o", dir_ / "a b.stl",
                                 "-o", dir_ / "a.csg", "-d", dir_ / "a.d"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::string d = dir_.path();
  EXPECT_EQ(ReadText(dir_ / "a.d"), d + "/a.glb " + d + "/a\\ b.stl " + d + "/a.csg: \\\n  " + d +
                                        "/m.scad \\\n  " + d + "/inc.scad\n");
}

TEST_F(Cli2Outputs, ExportFormatWithTwoOutputsIsAUsageError) {
  RunResult r = RunBspcsg(dir_, {dir_ / "m.scad", "-o", dir_ / "a.stl", "-o", dir_ / "b.stl",
                                 "--export-format", "stl"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "bspcsg: error: --export-format applies to a single -o; with several -o each format "
            "comes from its file's extension");
  EXPECT_NE(r.err.find("\nusage: bspcsg MODEL [-o OUT]... [options]\n"), std::string::npos);
  EXPECT_FALSE(Exists("a.stl"));
  EXPECT_FALSE(Exists("b.stl"));
}

TEST_F(Cli2Outputs, ExportFormatWithOneOutputOverridesTheExtension) {
  RunResult r =
      RunBspcsg(dir_, {dir_ / "m.scad", "-o", dir_ / "mesh.bin", "--export-format", "off"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_EQ(RunBspcsg(dir_, {dir_ / "m.scad", "-o", dir_ / "mesh.off"}).exitCode, 0);
  EXPECT_EQ(ReadText(dir_ / "mesh.bin"), ReadText(dir_ / "mesh.off"));
  RunResult bad = RunBspcsg(dir_, {dir_ / "m.scad", "-o", dir_ / "x.off", "--export-format=3ds"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("bspcsg: error: unknown export format '3ds'"), std::string::npos);
}

TEST_F(Cli2Outputs, UnknownExtensionAmongSeveralIsAUsageError) {
  RunResult r = RunBspcsg(dir_, {dir_ / "m.scad", "-o", dir_ / "a.stl", "-o", dir_ / "a.3ds"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("bspcsg: error: unknown output format for '" + (dir_ / "a.3ds") + "'"),
            std::string::npos);
  EXPECT_FALSE(Exists("a.stl"));
}

// A failed build writes nothing: neither output, and a good file from an earlier run survives.
TEST_F(Cli2Outputs, FailingModelLeavesNeitherFile) {
  WriteText(dir_ / "bad.scad", "cube(1);\nassert(false, \"boom\");\n");
  WriteText(dir_ / "old.stl", "good old file");
  RunResult r = RunBspcsg(dir_, {dir_ / "bad.scad", "-o", dir_ / "old.stl", "-o", dir_ / "new.glb",
                                 "-d", dir_ / "bad.d"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("bad.scad:2:1: error: Assertion 'false' failed"), std::string::npos)
      << r.err;
  EXPECT_EQ(ReadText(dir_ / "old.stl"), "good old file");
  EXPECT_EQ(dir_.List(), (std::vector<std::string>{"bad.scad", "inc.scad", "m.scad", "old.stl"}));
}

// The fold fails (an open imported mesh) after evaluation succeeded: not even the .csg, whose
// tree was fine, is written.
TEST_F(Cli2Outputs, FoldFailureWritesNoCsgEither) {
  WriteText(dir_ / "open.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  WriteText(dir_ / "imp.scad", "import(\"open.off\");\n");
  RunResult r = RunBspcsg(dir_, {dir_ / "imp.scad", "-o", dir_ / "i.csg", "-o", dir_ / "i.stl"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("open.off: error: mesh is not closed"), std::string::npos) << r.err;
  // ... followed by the import() that read it.
  EXPECT_NE(r.err.find("\n" + (dir_ / "imp.scad") + ":1:1: note: imported here\n"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(Exists("i.csg"));
  EXPECT_FALSE(Exists("i.stl"));
}

// Nothing 3D to write: an empty top level names the script, a 2D one names the mesh output (it
// could be written as .svg or .dxf); exit 1, no file.
TEST_F(Cli2Outputs, EmptyOrFlatTopLevelNamesTheScript) {
  WriteText(dir_ / "empty.scad", "cube(0);\n");
  RunResult r = RunBspcsg(dir_, {dir_ / "empty.scad", "-o", dir_ / "e.stl"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, (dir_ / "empty.scad") +
                       ": error: the top-level object is empty; nothing to export\n");
  WriteText(dir_ / "flat.scad", "square(1);\n");
  r = RunBspcsg(dir_, {dir_ / "flat.scad", "-o", dir_ / "f.stl"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, (dir_ / "f.stl") +
                       ": error: the top-level object is 2D: write it as .svg or .dxf, or "
                       "extrude it (linear_extrude, rotate_extrude) to write a mesh\n");
  EXPECT_FALSE(Exists("e.stl"));
  EXPECT_FALSE(Exists("f.stl"));
}

// Like make -k: an output that cannot be written is reported, the others are still written
// (complete), the exit code is 1, and no depfile claims the failed target.
TEST_F(Cli2Outputs, UnwritableOutputReportedOthersWritten) {
  RunResult r = RunBspcsg(dir_, {dir_ / "m.scad", "-o", dir_ / "no/a.stl", "-o", dir_ / "ok.off",
                                 "-o", dir_ / "no/b.glb", "-d", dir_ / "x.d"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(dir_ / "no/a.stl"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(dir_ / "no/b.glb"), std::string::npos) << r.err;
  ASSERT_EQ(RunBspcsg(dir_, {dir_ / "m.scad", "-o", dir_ / "single.off"}).exitCode, 0);
  EXPECT_EQ(ReadText(dir_ / "ok.off"), ReadText(dir_ / "single.off"));
  EXPECT_FALSE(Exists("x.d"));
  EXPECT_FALSE(Exists("no"));
}

TEST_F(Cli2Outputs, JobsGiveTheSameBytes) {
  for (const char* j : {"1", "2", "0"}) {
    std::string name = std::string("j") + j + ".glb";
    RunResult r = RunBspcsg(dir_, {dir_ / "m.scad", "-j", j, "-o", dir_ / name});
    ASSERT_EQ(r.exitCode, 0) << j << ": " << r.err;
  }
  RunResult glued = RunBspcsg(dir_, {dir_ / "m.scad", "-j3", "-o", dir_ / "j3.glb"});
  ASSERT_EQ(glued.exitCode, 0) << glued.err;
  std::string one = ReadText(dir_ / "j1.glb");
  ASSERT_FALSE(one.empty());
  EXPECT_TRUE(ReadText(dir_ / "j2.glb") == one);
  EXPECT_TRUE(ReadText(dir_ / "j0.glb") == one);
  EXPECT_TRUE(ReadText(dir_ / "j3.glb") == one);
}

TEST_F(Cli2Outputs, BadJobsIsAUsageError) {
  for (const char* j : {"x", "", "1.5", "-1"}) {
    RunResult r = RunBspcsg(dir_, {dir_ / "m.scad", "-o", dir_ / "a.stl", "-j", j});
    EXPECT_EQ(r.exitCode, 2) << "-j '" << j << "'";
    EXPECT_NE(r.err.find(std::string("bspcsg: error: -j needs a thread count (0 or more), not '") +
                         j + "'"),
              std::string::npos)
        << r.err;
  }
  EXPECT_FALSE(Exists("a.stl"));
}

TEST_F(Cli2Outputs, HelpDescribesSeveralOutputsJobsAndProgress) {
  RunResult r = RunBspcsg(dir_, {"--help"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("                 repeatable: the model is built once and every FILE "
                       "written\n"),
            std::string::npos);
  EXPECT_NE(r.out.find("  -j N           fold independent subtrees on N threads (default and "
                       "0: all cores); the\n"),
            std::string::npos);
  EXPECT_NE(r.out.find("A progress bar is drawn on stderr when it is a terminal and the build "
                       "takes over 1 s.\n"),
            std::string::npos);
  EXPECT_EQ(r.out.find("accepted"), std::string::npos);
}

// On a terminal, a build that takes under a second shows no progress bar: stderr gets exactly
// the ECHO line (the terminal turns "\n" into "\r\n"), and no '\r' of a bar.
TEST_F(Cli2Outputs, FastBuildOnATerminalShowsNoBar) {
  PseudoTerminal pty;
  if (!pty.terminal()) GTEST_SKIP() << "no pseudo-terminal available";
  WriteText(dir_ / "tiny.scad", "echo(\"built\", 3);\ncube(1);\n");  // well under a second
  std::string cmd = ShellQuote(BSPCSG_EXE) + " " + ShellQuote(dir_ / "tiny.scad") + " -o " +
                    ShellQuote(dir_ / "t.glb") + " 2>" + ShellQuote(pty.Name()) + " </dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_EQ(pty.Drain(), "ECHO: \"built\", 3\r\n");
  EXPECT_FALSE(ReadText(dir_ / "t.glb").empty());
}

// `bspcsg build` still compiles each model as `bspcsg MODEL -o DIR/NAME.FORMAT`.
TEST_F(Cli2Outputs, BatchBuildStillWorks) {
  WriteText(dir_ / "n.scad", "cylinder(h = 3, r = 2, $fn = 8);\n");
  RunResult r = RunBspcsg(dir_, {"build", dir_ / "m.scad", dir_ / "n.scad", "--out-dir",
                                 dir_ / "out", "--format", "off", "-j", "2", "-q"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "bspcsg build: 2 built, 0 failed\n");
  for (const char* m : {"m", "n"}) {
    std::string single = dir_ / (std::string(m) + "_single.off");
    ASSERT_EQ(RunBspcsg(dir_, {dir_ / (std::string(m) + ".scad"), "-o", single}).exitCode, 0);
    EXPECT_EQ(ReadText(dir_ / ("out/" + std::string(m) + ".off")), ReadText(single)) << m;
  }
  RunResult withO =
      RunBspcsg(dir_, {"build", dir_ / "m.scad", "--out-dir", dir_ / "out2", "-o", dir_ / "x.stl"});
  EXPECT_EQ(withO.exitCode, 2);
  EXPECT_NE(withO.err.find("bspcsg build: error: no -o here"), std::string::npos);
}

}  // namespace
}  // namespace bspcsg::testing
