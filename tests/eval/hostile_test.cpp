// tests/eval/hostile_test.cpp — hostile or unusual scripts, -D values and source files that used
// to crash, hang, exhaust memory or give a silently wrong result: each case asserts the exact
// diagnostics or the exact output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "eval/eval_harness.h"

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

}  // namespace
}  // namespace bspcsg::eval
