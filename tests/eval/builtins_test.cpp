// tests/eval/builtins_test.cpp — builtin functions; expected ECHO lines captured from OpenSCAD
// 2021.01 for the same expressions.
#include "eval/builtins.h"

#include <gtest/gtest.h>

#include "eval_harness.h"

namespace bspcsg::eval {
namespace {

using testing::RunScript;

std::string Echo(const std::string& expr) { return RunScript("echo(" + expr + ");").echo; }

TEST(Trig, ExactDegrees) {
  EXPECT_EQ(SinDeg(30), 0.5);
  EXPECT_EQ(CosDeg(90), 0.0);
  EXPECT_EQ(CosDeg(60), 0.5);
  EXPECT_EQ(SinDeg(180), 0.0);
  EXPECT_EQ(SinDeg(-30), -0.5);
  EXPECT_EQ(CosDeg(-60), 0.5);
  EXPECT_EQ(SinDeg(270), -1.0);
  EXPECT_EQ(SinDeg(45), CosDeg(45));
  EXPECT_EQ(TanDeg(45), 1.0);
  EXPECT_EQ(TanDeg(90), INFINITY);
  EXPECT_EQ(TanDeg(270), -INFINITY);
  EXPECT_TRUE(std::isnan(SinDeg(1e300)));
}

TEST(Trig, EchoMatchesOpenScad) {
  EXPECT_EQ(Echo("sin(45), cos(45), sin(60), cos(30), sin(90), sin(180), cos(180), sin(-30), "
                 "cos(-60), sin(270), sin(360), tan(30), tan(60), tan(135), asin(1), acos(-1), "
                 "atan(1e300)"),
            "ECHO: 0.707107, 0.707107, 0.866025, 0.866025, 1, 0, -1, -0.5, 0.5, -1, 0, 0.57735, "
            "1.73205, -1, 90, 180, 90\n");
  EXPECT_EQ(Echo("sin(1), cos(1), tan(1), sin(0.1)"),
            "ECHO: 0.0174524, 0.999848, 0.0174551, 0.00174533\n");
  EXPECT_EQ(Echo("atan2(1,1), asin(0.5), acos(0.5), atan(1), tan(45), tan(90)"),
            "ECHO: 45, 30, 60, 45, 1, inf\n");
}

TEST(MathBuiltins, Basic) {
  EXPECT_EQ(Echo("abs(-3), sign(-2), floor(2.5), round(-2.5), ceil(1.2), ln(2), log(100), "
                 "log(2,8), pow(2,10), sqrt(2), exp(1)"),
            "ECHO: 3, -1, 2, -3, 2, 0.693147, 2, 3, 1024, 1.41421, 2.71828\n");
  EXPECT_EQ(Echo("min(1,2), max([1,5,3]), min([]), max(1,[2]), norm([3,4]), "
                 "cross([1,0,0],[0,1,0]), cross([1,2],[3,4])"),
            "ECHO: 1, 5, undef, undef, 5, [0, 0, 1], -2\n");
}

TEST(MathBuiltins, WrongArgumentsWarn) {
  auto r = RunScript("echo(sin(\"a\"), sin(), abs(undef), len(5));");
  EXPECT_EQ(r.echo, "ECHO: undef, undef, undef, undef\n");
  EXPECT_EQ(r.diagnostics,
            "t.scad:1:9: warning: sin() parameter could not be converted\n"
            "t.scad:1:19: warning: sin() number of parameters does not match\n"
            "t.scad:1:26: warning: abs() parameter could not be converted\n"
            "t.scad:1:38: warning: len() parameter could not be converted\n");
}

TEST(ListBuiltins, ConcatLookupSearch) {
  EXPECT_EQ(
      Echo("concat([1],[2,3],4,\"ab\"), lookup(1.5, [[1,10],[2,20]]), search(\"a\",\"abcabc\"),"
           " search(3,[1,2,3]), search([1,2],[[1,\"a\"],[2,\"b\"]])"),
      "ECHO: [1, 2, 3, 4, \"ab\"], 15, [0], [2], [0, 1]\n");
  EXPECT_EQ(Echo("search(\"abc\", \"xbcxa\"), search(\"abc\",\"xbcxa\",0), "
                 "search([\"b\",\"zz\"],[\"ab\",\"bc\"]), search([[1,2]], [[1,2],[3,4]])"),
            "ECHO: [4, 1, 2], [[4], [1], [2]], [[], []], [0]\n");
  EXPECT_EQ(Echo("lookup(5, [[1,2],[3,4]]), lookup(0, [[1,2],[3,4]]), lookup(2, 5)"),
            "ECHO: 4, 2, undef\n");
}

TEST(StringBuiltins, StrChrOrdLen) {
  EXPECT_EQ(Echo("chr(65), chr([66,67]), ord(\"AB\"), ord(\"\"), str(undef), str(1.5,\"x\",[1]), "
                 "len(\"héllo\"), \"héllo\"[1]"),
            "ECHO: \"A\", \"BC\", 65, undef, \"undef\", \"1.5x[1]\", 5, \"é\"\n");
  // chr(0) is skipped, chr(1) and chr(2) are control characters (as OpenSCAD prints them).
  EXPECT_EQ(Echo("chr(-1), chr(0), chr(\"a\"), chr(1.9e6), chr(65.7), chr([0:2])"),
            "ECHO: \"\", \"\", \"\", \"\", \"A\", \"\x01\x02\"\n");
}

TEST(TypeBuiltins, IsFamily) {
  EXPECT_EQ(Echo("is_undef(q), is_num(0/0), is_list([]), is_bool(true), is_string(\"s\"), "
                 "is_function(function(x) x), is_num(1/0)"),
            "ECHO: true, false, true, true, true, true, true\n");
  // is_undef of an unknown name is silent.
  EXPECT_EQ(RunScript("echo(is_undef(nope));").diagnostics, "");
}

TEST(RandsBuiltin, SeededLikeOpenScad) {
  EXPECT_EQ(Echo("rands(0,1,2,42)"), "ECHO: [0.796543, 0.183435]\n");
  EXPECT_EQ(Echo("rands(1,0,3,7), rands(1,1,2), rands(0,1,0.5,1)"),
            "ECHO: [0.227339, 0.318972, 0.978223], [1, 1], []\n");
}

TEST(VersionBuiltins, Are2021) {
  EXPECT_EQ(Echo("version(), version_num(), version_num([2021,1])"),
            "ECHO: [2021, 1, 0], 2.02101e+7, 2.02101e+7\n");
}

}  // namespace
}  // namespace bspcsg::eval
