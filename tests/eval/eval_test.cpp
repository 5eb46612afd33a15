// tests/eval/eval_test.cpp — the interpreter: scoping, functions, modules, children(),
// comprehensions, echo/assert formats, recursion limits, -D. Expected texts from OpenSCAD 2021.01.
#include <gtest/gtest.h>

#include "eval_harness.h"

namespace bspcsg::eval {
namespace {

using testing::RunScript;

TEST(Scoping, LastAssignmentWinsAtFirstPosition) {
  auto r = RunScript("x = 1;\necho(x);\nx = 2;\n");
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.echo, "ECHO: 2\n");
  EXPECT_EQ(r.diagnostics, "t.scad:3:1: warning: x was assigned on line 1 but was overwritten\n");
}

TEST(Scoping, AssignmentsBeforeInstantiations) {
  EXPECT_EQ(RunScript("echo(a); a = 1;").echo, "ECHO: 1\n");
  EXPECT_EQ(RunScript("a=1; module m(){ b=a; a=2; echo(b,a); } m();").echo, "ECHO: 1, 2\n");
}

TEST(Scoping, SpecialVariablesAreDynamic) {
  EXPECT_EQ(RunScript("module p() echo($v); module q(){ $v=2; p(); } q();").echo, "ECHO: 2\n");
  EXPECT_EQ(RunScript("function f() = $x; module m() { $x = 3; echo(f()); } m();").echo,
            "ECHO: 3\n");
  // A module's $fn reaches its children.
  EXPECT_EQ(RunScript("module fine() { $fn = 100; children(); } fine() echo($fn);").echo,
            "ECHO: 100\n");
}

TEST(Scoping, FunctionsAreLexicalAndHoisted) {
  EXPECT_EQ(RunScript("echo(f(2)); function f(x) = x * k; k = 10;").echo, "ECHO: 20\n");
  EXPECT_EQ(RunScript("function make(a) = function(x) x + a; g = make(5); echo(g(1));").echo,
            "ECHO: 6\n");
}

TEST(Scoping, UnknownVariableWarns) {
  auto r = RunScript("echo(nope);");
  EXPECT_EQ(r.echo, "ECHO: undef\n");
  EXPECT_EQ(r.diagnostics, "t.scad:1:6: warning: Ignoring unknown variable 'nope'\n");
}

TEST(Scoping, CommandLineDefinesOverride) {
  auto r = RunScript("x = 1; y = x + 1; echo(x, y, z);", {"x=5", "z=[1,2]"});
  EXPECT_EQ(r.echo, "ECHO: 5, 6, [1, 2]\n");
  EXPECT_EQ(r.diagnostics, "");
}

TEST(Arguments, Warnings) {
  auto r = RunScript("module m(a, b=2) { echo(a=a, b=b, c=$children); }\nm(1, 2, 3);\nm(c=5);\n");
  EXPECT_EQ(r.echo, "ECHO: a = 1, b = 2, c = 0\nECHO: a = undef, b = 2, c = 0\n");
  EXPECT_EQ(r.diagnostics,
            "t.scad:2:1: warning: Too many unnamed arguments supplied\n"
            "t.scad:3:3: warning: variable c not specified as parameter\n");
}

TEST(Functions, Literals) {
  auto r = RunScript("f = function(x, y=2) let(a=x) a+y; echo(f, f(1));");
  EXPECT_EQ(r.echo, "ECHO: function(x, y = 2) let(a = x) (a + y), 3\n");
}

TEST(Recursion, TailCallsLoopAMillionTimes) {
  auto r = RunScript("function f(n) = n == 0 ? 0 : f(n - 1); echo(f(1000000));");
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.echo, "ECHO: 0\n");
}

TEST(Recursion, RunawayTailCallStops) {
  auto r = RunScript("function f(n) = f(n + 1); echo(f(0));");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.diagnostics,
            "t.scad:1:18: error: Recursion detected calling function 'f' (tail calls exceed "
            "kMaxTailCalls = 1000000)\n");
}

TEST(Recursion, RunawayFunctionStops) {
  auto r = RunScript("function f(n) = 1 + f(n + 1); echo(f(0));");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.echo, "");
  EXPECT_EQ(r.diagnostics,
            "t.scad:1:22: error: Recursion detected calling function 'f' (call depth exceeds "
            "kMaxCallDepth = 10000)\n");
}

TEST(Recursion, RunawayModuleStops) {
  auto r = RunScript("module m(n) { m(n + 1); }\nm(0);\n");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.diagnostics,
            "t.scad:1:15: error: Recursion detected calling module 'm' (call depth exceeds "
            "kMaxCallDepth = 10000)\n");
}

TEST(ValueLimits, StrDoublingStopsAtTheStringLimit) {
  auto r = RunScript("function d(s, n) = n == 0 ? s : d(str(s, s), n - 1);\necho(len(d(\"a\", 40)));");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.echo, "");
  EXPECT_EQ(r.diagnostics,
            "t.scad:1:38: error: string too long (limit kMaxStringBytes = 67108864 bytes)\n");
}

TEST(ValueLimits, ConcatDoublingStopsAtTheVectorLimit) {
  auto r = RunScript("function d(l, n) = n == 0 ? l : d(concat(l, l), n - 1);\necho(len(d([1], 40)));");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.diagnostics,
            "t.scad:1:41: error: vector too long (limit kMaxVectorElements = 16777216 elements)\n");
}

TEST(ValueLimits, PrintingASelfSharingListStopsAtTheStringLimit) {
  // x = [x, x] forty times is 2^40 leaves in 40 small vectors: fine to hold, not to print.
  auto r = RunScript("function d(x, n) = n == 0 ? x : d([x, x], n - 1);\nx = d(1, 40);\n"
                     "echo(len(x));\necho(x);\n");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.echo, "ECHO: 2\n");
  EXPECT_EQ(r.diagnostics,
            "t.scad:4:1: error: string too long (limit kMaxStringBytes = 67108864 bytes)\n");
}

TEST(ValueLimits, ListsJustUnderTheLimitsAreFine) {
  auto r = RunScript("function d(l, n) = n == 0 ? l : d(concat(l, l), n - 1);\necho(len(d([1], 16)));");
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.echo, "ECHO: 65536\n");
}

TEST(Recursion, DeepNonTailRecursionWorks) {
  auto r = RunScript("function f(n) = n == 0 ? 0 : 1 + f(n - 1); echo(f(9000));");
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.echo, "ECHO: 9000\n");
}

TEST(Assert, FailureMessageLikeOpenScad) {
  auto r = RunScript("x = 3;\nassert(x > 5 && true, \"too small\");\necho(\"not reached\");\n");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.echo, "");
  EXPECT_EQ(r.diagnostics,
            "t.scad:2:1: error: Assertion '((x > 5) && true)' failed: \"too small\"\n");
  auto e = RunScript("y = assert(1 + 2 == 4) 5;");
  EXPECT_EQ(e.diagnostics, "t.scad:1:5: error: Assertion '((1 + 2) == 4)' failed\n");
}

TEST(Comprehensions, AllForms) {
  EXPECT_EQ(RunScript("echo([for (i=[0:2], j=[1,2]) if (i) j else 0]);").echo,
            "ECHO: [0, 0, 1, 2, 1, 2]\n");
  EXPECT_EQ(
      RunScript("echo([each [1,2], each \"ab\", each 5, for (a=0, b=1; a<20; a=b, b=a+b) a]);")
          .echo,
      "ECHO: [1, 2, \"a\", \"b\", 5, 0, 1, 2, 4, 8, 16]\n");
  EXPECT_EQ(RunScript("echo([for (i=[0:0.1:0.3]) i], [for (c=\"hé\") c]);").echo,
            "ECHO: [0, 0.1, 0.2, 0.3], [\"h\", \"é\"]\n");
}

TEST(Comprehensions, MillionElementsAreFast) {
  auto r = RunScript("x = [for (i = [0:999998]) i * 2]; echo(len(x), x[999998]);");
  EXPECT_EQ(r.echo, "ECHO: 999999, 2e+6\n");
}

TEST(Comprehensions, TooLongRangeWarnsLikeOpenScad) {
  auto r = RunScript("x = [for (i = [0:999999]) i]; echo(len(x));");
  EXPECT_EQ(r.echo, "ECHO: 0\n");
  EXPECT_EQ(r.diagnostics,
            "t.scad:1:15: warning: Bad range parameter in for statement: too many elements "
            "(1000000)\n");
}

TEST(Children, IndexingForms) {
  auto r = RunScript(
      "module m() { echo($children); children(1); children([0, 2]); children([1:2]); }\n"
      "m() { echo(\"a\"); echo(\"b\"); echo(\"c\"); }\n");
  EXPECT_EQ(r.echo, "ECHO: 3\nECHO: \"b\"\nECHO: \"a\"\nECHO: \"c\"\nECHO: \"b\"\nECHO: \"c\"\n");
}

TEST(Echo, NamedArgumentsAndStrings) {
  EXPECT_EQ(RunScript("echo(str(\"a\",1,[1,\"b\"]), a=3, \"q\");").echo,
            "ECHO: \"a1[1, \"b\"]\", a = 3, \"q\"\n");
}

TEST(Echo, BinaryOperandsRightFirst) {
  EXPECT_EQ(RunScript("function t(x) = echo(x) x; echo(t(1) + t(2));").echo,
            "ECHO: 2\nECHO: 1\nECHO: 3\n");
}

TEST(Files, ImportNeedsSupportedFormat) {
  auto r = RunScript("import(\"model.xyz\");");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.diagnostics,
            "t.scad:1:1: error: import(\"model.xyz\"): unsupported file format '.xyz' (bspcsg "
            "imports STL, OFF, OBJ, PLY, 3MF, AMF, DXF and SVG)\n");
}

TEST(Files, SurfaceNeedsItsFile) {  // text() and surface() are tested in tests/text2
  auto r = RunScript("surface(\"/nonexistent/hi.dat\");");
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.diagnostics,
            "t.scad:1:1: error: surface(\"/nonexistent/hi.dat\"): cannot open file "
            "'/nonexistent/hi.dat'\n");
}

}  // namespace
}  // namespace bspcsg::eval
