// tests/hostile4/hostile4_cli_test.cpp — command lines that named one file twice: a depfile over
// the mesh (-o x.stl -d x.stl replaced the mesh by the depfile, exit 0), an output over the
// model script or the -p file. Each is a usage error (exit 2) that writes nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "cli_test_util.h"
#include "io/io_test_util.h"

namespace bspcsg::testing {
namespace {

constexpr char kSentinel[] = "a good file from an earlier build\n";

class Hostile4Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    WriteText(dir_ / "model.scad", "cube(1);\n");
    WriteText(dir_ / "x.stl", kSentinel);
  }
  // Runs bspcsg with `args`: exit 2, first stderr line `want`, model.scad and x.stl unchanged,
  // no other file created.
  void ExpectUsageError(const std::vector<std::string>& args, const std::string& want,
                        const std::vector<std::string>& files = {"model.scad", "x.stl"}) {
    RunResult r = RunBspcsg(dir_, args);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_EQ(r.err.substr(0, r.err.find('\n')), want);
    EXPECT_EQ(ReadText(dir_ / "model.scad"), "cube(1);\n");
    EXPECT_EQ(ReadText(dir_ / "x.stl"), kSentinel);
    EXPECT_EQ(dir_.List(), files);
  }
  TempDir dir_;
};

TEST_F(Hostile4Cli, DepfileOverAnOutputIsAUsageError) {
  ExpectUsageError({dir_ / "model.scad", "-o", dir_ / "x.stl", "-d", dir_ / "x.stl"},
                   "bspcsg: error: -d '" + dir_ / "x.stl" +
                       "' is the same file as an earlier -o or -d");
}

TEST_F(Hostile4Cli, OneFileTwiceUnderTwoSpellingsIsAUsageError) {
  ExpectUsageError({dir_ / "model.scad", "-o", dir_ / "x.stl", "-o", dir_ / "./x.stl"},
                   "bspcsg: error: -o '" + dir_ / "./x.stl" +
                       "' is the same file as an earlier -o or -d");
  // Not there yet: the folder and the name identify it.
  ExpectUsageError({dir_ / "model.scad", "-o", dir_ / "new.off", "-o", dir_ / "sub/../new.off"},
                   "bspcsg: error: -o '" + dir_ / "sub/../new.off" +
                       "' is the same file as an earlier -o or -d");
  ASSERT_EQ(::symlink((dir_ / "x.stl").c_str(), (dir_ / "link.stl").c_str()), 0);
  ExpectUsageError({dir_ / "model.scad", "-o", dir_ / "x.stl", "-o", dir_ / "link.stl"},
                   "bspcsg: error: -o '" + dir_ / "link.stl" +
                       "' is the same file as an earlier -o or -d",
                   {"link.stl", "model.scad", "x.stl"});
}

TEST_F(Hostile4Cli, OutputOverTheModelOrTheParameterFileIsAUsageError) {
  ExpectUsageError({dir_ / "model.scad", "-o", dir_ / "x.stl", "-d", dir_ / "model.scad"},
                   "bspcsg: error: -d '" + dir_ / "model.scad" + "' is the input model");
  // A script may have any extension, .csg too: -o over it replaced the script by its tree.
  WriteText(dir_ / "model.csg", "cube(1);\n");
  RunResult r = RunBspcsg(dir_, {dir_ / "model.csg", "-o", dir_ / "model.csg"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "bspcsg: error: -o '" + dir_ / "model.csg" + "' is the input model");
  EXPECT_EQ(ReadText(dir_ / "model.csg"), "cube(1);\n");
  WriteText(dir_ / "set.json", "{\"parameterSets\": {\"a\": {}}}\n");
  r = RunBspcsg(dir_, {dir_ / "model.scad", "-p", dir_ / "set.json", "-P", "a", "-o",
                       dir_ / "x.stl", "-d", dir_ / "set.json"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "bspcsg: error: -d '" + dir_ / "set.json" + "' is the -p parameter file");
  EXPECT_EQ(ReadText(dir_ / "set.json"), "{\"parameterSets\": {\"a\": {}}}\n");
  EXPECT_EQ(ReadText(dir_ / "x.stl"), kSentinel);
  // Distinct files still work.
  r = RunBspcsg(dir_, {dir_ / "model.scad", "-o", dir_ / "x.stl", "-o", dir_ / "y.off", "-d",
                       dir_ / "x.d"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
}

// The source excerpt under a script error showed the line's bytes raw: an included binary file
// put NULs and ESC sequences on the terminal, and bytes that are not UTF-8 garbled the line.
// They are shown as '?', byte for byte, so the caret stays under its column.
TEST(Hostile4Diagnostics, ExcerptOfBinaryBytesIsPrintable) {
  TempDir dir;
  WriteText(dir / "model.scad", std::string("x = 1;\ncube(\x1b[2J\xff\0t\xc3\xa9);\n", 24));
  RunResult r = RunBspcsg(dir, {dir / "model.scad", "-o", dir / "x.off"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n') + 1),
            dir / "model.scad:2:6: error: invalid character U+001B\n");
  EXPECT_NE(r.err.find("\ncube(?[2J??t\xc3\xa9);\n     ^\n"), std::string::npos) << r.err;
  for (char c : r.err)
    EXPECT_TRUE(static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t') << int(c);
  // An included binary file (an executable) is reported the same way.
  WriteText(dir / "bin.scad", "include <" + dir / "model.bin" + ">\ncube(1);\n");
  WriteText(dir / "model.bin", std::string("\x7f" "ELF\x02\x01\x01\0\0\0\x1b[31m", 16));
  r = RunBspcsg(dir, {dir / "bin.scad", "-o", dir / "x.off"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            dir / "model.bin:1:1: error: invalid character U+007F");
  for (char c : r.err)
    EXPECT_TRUE(static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t') << int(c);
  EXPECT_EQ(dir.List(), (std::vector<std::string>{"bin.scad", "model.bin", "model.scad"}));
}

}  // namespace
}  // namespace bspcsg::testing
