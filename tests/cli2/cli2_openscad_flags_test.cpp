// tests/cli2/cli2_openscad_flags_test.cpp — OpenSCAD command-line flags that scripts and CI
// jobs pass: --render/--preview/--csglimit are accepted (every output is the full render),
// --projection, --view=edges, --viewall/--autocenter and --colorscheme change the PNG,
// --hardwarnings turns a warning into exit 1 with nothing written, `-o -` is stdout, --animate
// writes one file per frame.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/cli_test_util.h"

namespace bspcsg::testing {
namespace {

class OpenscadFlags : public ::testing::Test {
 protected:
  void SetUp() override { WriteText(dir_ / "c.scad", "cube([3, 2, 1]);\n"); }
  std::string Png(const std::string& name, std::vector<std::string> flags) {
    std::vector<std::string> args = {dir_ / "c.scad", "-o", dir_ / name, "--imgsize=64,48"};
    args.insert(args.end(), flags.begin(), flags.end());
    RunResult r = RunBspcsg(dir_, args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return ReadText(dir_ / name);
  }
  TempDir dir_;
};

TEST_F(OpenscadFlags, RenderPreviewAndCsglimitChangeNothing) {
  std::string plain = Png("a.png", {});
  ASSERT_FALSE(plain.empty());
  EXPECT_TRUE(Png("b.png", {"--render"}) == plain);
  EXPECT_TRUE(Png("c.png", {"--preview=throwntogether", "--csglimit=10"}) == plain);
}

TEST_F(OpenscadFlags, ProjectionEdgesAndViewallChangeThePicture) {
  std::string plain = Png("a.png", {});
  std::string ortho = Png("o.png", {"--projection=o"});
  EXPECT_FALSE(ortho == plain);
  EXPECT_TRUE(Png("p.png", {"--projection=p"}) == plain);
  EXPECT_TRUE(Png("o2.png", {"--projection", "o"}) == ortho);  // "--flag value" too
  EXPECT_FALSE(Png("e.png", {"--view=axes,edges"}) == plain);
  std::string far = Png("f.png", {"--camera=0,0,0,55,0,25,500"});
  EXPECT_FALSE(far == plain);
  EXPECT_FALSE(Png("v.png", {"--camera=0,0,0,55,0,25,500", "--viewall", "--autocenter"}) == far);
}

TEST_F(OpenscadFlags, BadProjectionOrViewIsAUsageError) {
  RunResult r = RunBspcsg(dir_, {dir_ / "c.scad", "-o", dir_ / "x.png", "--projection=x"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "bspcsg: error: --projection is o(rtho) or p(erspective), not 'x'");
  r = RunBspcsg(dir_, {dir_ / "c.scad", "-o", dir_ / "x.png", "--view=foo"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x.png"));
}

TEST_F(OpenscadFlags, ColorschemeChangesThePictureUnknownIsAUsageError) {
  std::string plain = Png("a.png", {});
  EXPECT_TRUE(Png("c.png", {"--colorscheme=Cornfield"}) == plain);
  EXPECT_FALSE(Png("t.png", {"--colorscheme=Tomorrow Night"}) == plain);
  RunResult r = RunBspcsg(dir_, {dir_ / "c.scad", "-o", dir_ / "x.png", "--colorscheme=Nope"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "bspcsg: error: --colorscheme: unknown scheme 'Nope' (use Cornfield, Metallic, Sunset, "
            "Starnight, BeforeDawn, Nature, DeepOcean, Solarized, Tomorrow, Tomorrow Night, "
            "Monotone)");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x.png"));
}

TEST_F(OpenscadFlags, HardwarningsFailsOnAWarningAndWritesNothing) {
  WriteText(dir_ / "w.scad", "echo(nope);\ncube(1);\n");
  RunResult r = RunBspcsg(dir_, {dir_ / "w.scad", "-o", dir_ / "w.stl", "--hardwarnings"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("warning: Ignoring unknown variable 'nope'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((dir_ / "w.scad") +
                       ": error: --hardwarnings: a warning is an error; nothing written\n"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "w.stl"));
  r = RunBspcsg(dir_, {dir_ / "w.scad", "-o", dir_ / "w.stl"});  // without: a warning only
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "w.stl"));
  // A fold warning (an object thinner than the grid) counts too.
  WriteText(dir_ / "thin.scad", "cube(1e6); translate([0, 0, 2e6]) cube(1e-9);\n");
  r = RunBspcsg(dir_, {dir_ / "thin.scad", "-o", dir_ / "t.stl", "--hardwarnings"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("object vanishes"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "t.stl"));
}

// `-o -` writes to stdout (as OpenSCAD), the format from --export-format; the bytes are the
// file's. A .gltf (it names a separate .bin) is refused; a failed build prints nothing there.
TEST_F(OpenscadFlags, DashOutputIsStdout) {
  RunResult r = RunBspcsg(dir_, {dir_ / "c.scad", "-o", "-", "--export-format", "off"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_EQ(RunBspcsg(dir_, {dir_ / "c.scad", "-o", dir_ / "c.off"}).exitCode, 0);
  EXPECT_EQ(r.out, ReadText(dir_ / "c.off"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "-"));
  r = RunBspcsg(dir_, {dir_ / "c.scad", "-o", "-", "--export-format", "gltf"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("-: error: a .gltf names a separate .bin file; write .glb to stdout"),
            std::string::npos)
      << r.err;
  WriteText(dir_ / "bad.scad", "assert(false);\ncube(1);\n");
  r = RunBspcsg(dir_, {dir_ / "bad.scad", "-o", "-", "--export-format", "stl"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.out, "");
}

// --animate N: N builds with $t = i/N (echo as OpenSCAD's), files named out00000.off ...
TEST_F(OpenscadFlags, AnimateWritesOneFilePerFrame) {
  WriteText(dir_ / "a.scad", "echo($t);\ntranslate([$t * 10, 0, 0]) cube(1);\n");
  RunResult r = RunBspcsg(dir_, {dir_ / "a.scad", "--animate", "3", "-o", dir_ / "f.off"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "ECHO: 0\nECHO: 0.333333\nECHO: 0.666667\n");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "f.off"));
  EXPECT_NE(ReadText(dir_ / "f00000.off").find("\n1 1 1\n"), std::string::npos);
  EXPECT_NE(ReadText(dir_ / "f00001.off").find("\n4.333333333333333 1 1\n"), std::string::npos);
  EXPECT_NE(ReadText(dir_ / "f00002.off").find("\n7.666666666666666 1 1\n"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "f00003.off"));
  r = RunBspcsg(dir_, {dir_ / "a.scad", "--animate=0", "-o", dir_ / "g.off"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "bspcsg: error: --animate needs a frame count from 1 to 100000, not '0'");
  r = RunBspcsg(dir_,
                {dir_ / "a.scad", "--animate", "2", "-o", dir_ / "g.off", "-d", dir_ / "g.d"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "g00000.off"));
}

// OpenSCAD's deprecated -s FILE.stl / -x FILE.dxf still work (with its deprecation warning).
TEST_F(OpenscadFlags, DeprecatedStlAndDxfOptions) {
  RunResult r = RunBspcsg(dir_, {dir_ / "c.scad", "-s", dir_ / "old.stl"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "bspcsg: warning: -s is deprecated (as in OpenSCAD); use -o " +
                       (dir_ / "old.stl") + "\n");
  ASSERT_EQ(RunBspcsg(dir_, {dir_ / "c.scad", "-o", dir_ / "new.stl"}).exitCode, 0);
  EXPECT_TRUE(ReadText(dir_ / "old.stl") == ReadText(dir_ / "new.stl"));
  WriteText(dir_ / "sq.scad", "square(2);\n");
  r = RunBspcsg(dir_, {dir_ / "sq.scad", "-x", dir_ / "old.dxf"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(ReadText(dir_ / "old.dxf").substr(0, 22), "  0\nSECTION\n  2\nBLOCKS");
}

}  // namespace
}  // namespace bspcsg::testing
