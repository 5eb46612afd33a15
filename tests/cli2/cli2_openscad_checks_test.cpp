// tests/cli2/cli2_openscad_checks_test.cpp — OpenSCAD 2021.01's --info, -m make_cmd,
// --check-parameters, --check-parameter-ranges and --debug: accepted as OpenSCAD takes them
// (boolean values true/false, 1/0, on/off; a missing or other value is a usage error, exit 2),
// with 2021.01's effects: false drops the unknown-argument warnings of module calls only, true
// adds its size warnings of cube/square/sphere/circle/cylinder, -m makes a missing import first.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/cli_test_util.h"

namespace bspcsg::testing {
namespace {

// The "file:line:col: warning: ..." lines of stderr, without the source excerpts.
std::string Warnings(const std::string& err) {
  std::string out;
  for (size_t at = 0; at < err.size();) {
    size_t end = err.find('\n', at);
    if (end == std::string::npos) end = err.size();
    std::string line = err.substr(at, end - at);
    if (line.find(": warning: ") != std::string::npos) out += line + "\n";
    at = end + 1;
  }
  return out;
}

class OpenscadChecks : public ::testing::Test {
 protected:
  TempDir dir_;
};

TEST_F(OpenscadChecks, InfoPrintsAndExits) {
  RunResult r = RunBspcsg(dir_, {"--info"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, 16), "bspcsg version: ");
  EXPECT_NE(r.out.find("\nCompiler: "), std::string::npos) << r.out;
  WriteText(dir_ / "c.scad", "cube(1);\n");
  r = RunBspcsg(dir_, {dir_ / "c.scad", "--info", "-o", dir_ / "c.stl"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "c.stl"));  // as OpenSCAD: nothing else is done
}

TEST_F(OpenscadChecks, CheckParametersFalseDropsModuleCallWarningsOnly) {
  WriteText(dir_ / "p.scad",
            "module m(a) { cube(1); }\nm(1, 2, b = 3, a = 4);\nfunction f(x) = x;\n"
            "echo(f(y = 2));\n");
  const std::string all =
      dir_ / "p.scad" + ":2:1: warning: Too many unnamed arguments supplied\n" + dir_ /
      "p.scad" + ":2:9: warning: variable b not specified as parameter\n" + dir_ / "p.scad" +
      ":2:16: warning: argument a supplied more than once\n" + dir_ / "p.scad" +
      ":4:8: warning: variable y not specified as parameter\n";
  RunResult r = RunBspcsg(dir_, {dir_ / "p.scad"});
  EXPECT_EQ(Warnings(r.err), all);
  for (const char* on : {"--check-parameters=true", "--check-parameters=1"})
    EXPECT_EQ(Warnings(RunBspcsg(dir_, {dir_ / "p.scad", on}).err), all) << on;
  const std::string kept = dir_ / "p.scad" + ":2:16: warning: argument a supplied more than once\n" +
                           dir_ / "p.scad" + ":4:8: warning: variable y not specified as parameter\n";
  for (std::vector<std::string> off : {std::vector<std::string>{"--check-parameters=false"},
                                       {"--check-parameters", "off"}, {"--check-parameters=0"}}) {
    std::vector<std::string> args = {dir_ / "p.scad"};
    args.insert(args.end(), off.begin(), off.end());
    r = RunBspcsg(dir_, args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(Warnings(r.err), kept) << off[0];
  }
}

TEST_F(OpenscadChecks, CheckParameterRangesWarnsAsOpenscad) {
  WriteText(dir_ / "r.scad",
            "cube(-1);\ncube([1, 0, 1]);\nsphere(d = -2);\ncylinder(h = 0, r = 1);\n"
            "cylinder(h = 1, r1 = -1, r2 = 1);\ncylinder(h = 1, r1 = 0, r2 = 0);\nsquare([1, 0]);\n"
            "circle(d = -1);\ncube(2);\ncylinder(h = 2, r1 = 0, r2 = 1);\n");
  EXPECT_EQ(Warnings(RunBspcsg(dir_, {dir_ / "r.scad"}).err), "");  // off by default
  EXPECT_EQ(Warnings(RunBspcsg(dir_, {dir_ / "r.scad", "--check-parameter-ranges=false"}).err), "");
  RunResult r = RunBspcsg(dir_, {dir_ / "r.scad", "--check-parameter-ranges=true"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  const std::string f = dir_ / "r.scad";
  EXPECT_EQ(Warnings(r.err), f + ":1:1: warning: cube(size=-1, ...)\n" + f +
                                 ":2:1: warning: cube(size=[1, 0, 1], ...)\n" + f +
                                 ":3:1: warning: sphere(r=-1)\n" + f +
                                 ":4:1: warning: cylinder(h=0, ...)\n" + f +
                                 ":5:1: warning: cylinder(r1=-1, r2=1, ...)\n" + f +
                                 ":6:1: warning: cylinder(r1=0, r2=0, ...)\n" + f +
                                 ":7:1: warning: square(size=[1, 0], ...)\n" + f +
                                 ":8:1: warning: circle(r=-0.5)\n");
}

TEST_F(OpenscadChecks, BadValuesAreUsageErrorsDebugIsAccepted) {
  WriteText(dir_ / "c.scad", "cube(1);\n");
  RunResult r = RunBspcsg(dir_, {dir_ / "c.scad", "--check-parameters=yes"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "bspcsg: error: --check-parameters takes true or false (1/0, on/off), not 'yes'");
  r = RunBspcsg(dir_, {dir_ / "c.scad", "--check-parameter-ranges"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "bspcsg: error: option --check-parameter-ranges needs a value");
  r = RunBspcsg(dir_, {dir_ / "c.scad", "-m"});
  EXPECT_EQ(r.exitCode, 2);
  r = RunBspcsg(dir_, {dir_ / "c.scad", "--debug=all", "-o", dir_ / "c.stl"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(std::filesystem::exists(dir_ / "c.stl"));
}

TEST_F(OpenscadChecks, MakeCommandMakesAMissingImport) {
  // The command gets the absolute path next to the script, quoted; the file made is imported
  // and listed in the depfile.
  WriteText(dir_ / "mk.sh",
            "#!/bin/sh\necho \"$1\" >> \"$(dirname \"$1\")/calls.txt\"\n"
            "echo 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3' > \"$1\"\n");
  std::filesystem::permissions(dir_ / "mk.sh", std::filesystem::perms::owner_all);
  WriteText(dir_ / "m.scad", "import(\"gen it.off\");\n");
  RunResult r = RunBspcsg(dir_, {dir_ / "m.scad", "-m", dir_ / "mk.sh", "-o", dir_ / "m.stl",
                                 "-d", dir_ / "m.d"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(ReadText(dir_ / "calls.txt"), dir_ / "gen it.off" + "\n");
  EXPECT_NE(ReadText(dir_ / "m.d").find("gen\\ it.off"), std::string::npos) << ReadText(dir_ / "m.d");
  // Present now: not made again.
  r = RunBspcsg(dir_, {dir_ / "m.scad", "-m", dir_ / "mk.sh", "-o", dir_ / "m.stl"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(ReadText(dir_ / "calls.txt"), dir_ / "gen it.off" + "\n");
  // A command that fails: a warning, then the usual missing-file error.
  WriteText(dir_ / "n.scad", "import(\"none.stl\");\n");
  r = RunBspcsg(dir_, {dir_ / "n.scad", "-m", "false", "-o", dir_ / "n.stl"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("warning: -m: 'false '"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cannot open file"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace bspcsg::testing
