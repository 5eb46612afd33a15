// tests/front/limits_test.cpp — hostile and large inputs: nesting limits (no stack overflow),
// the error limit, and a large generated file.
#include <gtest/gtest.h>

#include <chrono>

#include "front/ast_dump.h"
#include "test_util.h"

namespace bspcsg::front::testing {
namespace {

std::string Repeat(const std::string& s, int n) {
  std::string r;
  r.reserve(s.size() * n);
  for (int i = 0; i < n; ++i) r += s;
  return r;
}

const std::string kNestingError = "error: nesting too deep (limit kMaxNesting = 1000)\n";

TEST(Limits, HundredThousandOpenParens) {
  ParseResult r = ParseText("a = " + Repeat("(", 100000) + "1" + Repeat(")", 100000) + ";");
  // One error, at the first '(' beyond the limit, then the parser stops.
  EXPECT_EQ(r.diags, "1:1005: " + kNestingError);
  EXPECT_EQ(r.errors, 1);
}

TEST(Limits, UnclosedParensAtEndOfFile) {
  ParseResult r = ParseText("a = " + Repeat("(", 100000));
  EXPECT_EQ(r.diags, "1:1005: " + kNestingError);
}

TEST(Limits, NestingJustBelowTheLimitParses) {
  ParseResult r = ParseText("a = " + Repeat("(", 999) + "1" + Repeat(")", 999) + ";");
  EXPECT_EQ(r.diags, "");
  EXPECT_EQ(r.dump, "(= a 1)\n");
}

TEST(Limits, DeepBrackets) {
  ParseResult r = ParseText("a = " + Repeat("[", 100000));
  EXPECT_EQ(r.diags, "1:1005: " + kNestingError);
}

TEST(Limits, DeepUnaryMinus) {
  ParseResult r = ParseText("a = " + Repeat("-", 100000) + "1;");
  EXPECT_EQ(r.diags, "1:1004: " + kNestingError);
}

TEST(Limits, DeepPowerChain) {
  ParseResult r = ParseText("a = 2" + Repeat("^2", 100000) + ";");
  EXPECT_EQ(r.errors, 1);
  EXPECT_NE(r.diags.find(kNestingError), std::string::npos);
}

TEST(Limits, LongLeftAssociativeChain) {
  // a+b+c... builds a left-deep tree: its length counts as nesting (the evaluator recurses).
  ParseResult r = ParseText("a = 1" + Repeat("+1", 100000) + ";");
  EXPECT_EQ(r.diags, "1:2004: " + kNestingError);
  ParseResult ok = ParseText("a = 1" + Repeat("+1", 900) + ";");
  EXPECT_EQ(ok.diags, "");
}

TEST(Limits, LongPostfixChain) {
  ParseResult r = ParseText("a = v" + Repeat("[0]", 100000) + ";");
  EXPECT_EQ(r.errors, 1);
  EXPECT_NE(r.diags.find(kNestingError), std::string::npos);
}

TEST(Limits, DeepBlocks) {
  ParseResult r = ParseText(Repeat("{", 100000) + Repeat("}", 100000));
  EXPECT_EQ(r.diags, "1:1001: " + kNestingError);
}

TEST(Limits, DeepInstantiationChain) {
  ParseResult r = ParseText(Repeat("translate([1,0,0]) ", 100000) + "cube();");
  EXPECT_EQ(r.errors, 1);
  EXPECT_NE(r.diags.find(kNestingError), std::string::npos);
}

TEST(Limits, DeepFunctionLiterals) {
  ParseResult r = ParseText("f = " + Repeat("function(x) ", 100000) + "x;");
  EXPECT_EQ(r.errors, 1);
  EXPECT_NE(r.diags.find(kNestingError), std::string::npos);
}

TEST(Limits, DeepComprehensions) {
  ParseResult r = ParseText("v = [" + Repeat("for (i = x) ", 100000) + "i];");
  EXPECT_EQ(r.errors, 1);
  EXPECT_NE(r.diags.find(kNestingError), std::string::npos);
}

TEST(Limits, DeepComprehensionLookaheadOverParens) {
  // The comprehension lookahead skips '(' iteratively (no recursion) before finding that this
  // element is an expression.
  ParseResult r = ParseText("v = [" + Repeat("(", 100000) + "1];");
  EXPECT_EQ(r.errors, 1);
  EXPECT_NE(r.diags.find(kNestingError), std::string::npos);
}

TEST(Limits, ElseIfChain) {
  ParseResult ok = ParseText("if (a) x();" + Repeat(" else if (a) x();", 200));
  EXPECT_EQ(ok.diags, "");
  ParseResult r = ParseText("if (a) x();" + Repeat(" else if (a) x();", 100000));
  EXPECT_EQ(r.errors, 1);
  EXPECT_NE(r.diags.find(kNestingError), std::string::npos);
}

TEST(Limits, TooManyErrorsStopsTheParser) {
  ParseResult r = ParseText(Repeat("a = ;\n", 200));
  EXPECT_EQ(r.errors, 51);
  std::string last = r.diags.substr(r.diags.rfind('\n', r.diags.size() - 2) + 1);
  EXPECT_EQ(last, "50:5: error: too many errors, giving up (limit kMaxSyntaxErrors = 50)\n");
  EXPECT_NE(r.diags.find("49:5: error: expected expression before ';'\n"), std::string::npos);
}

// A generated 100,000-statement file (about 5 MB) parses completely.
TEST(Limits, LargeGeneratedFile) {
  std::string text;
  const int kGroups = 25000;
  for (int i = 0; i < kGroups; ++i) {
    std::string n = std::to_string(i);
    text += "module part" + n + "(a = 1, b = [1, 2, 3]) { translate([" + n + " * 0.5, sin(" + n +
            ") * 2, 3]) rotate([0, 0, " + n + "]) cube([a, b[1], 2.5e-1], center = true); }\n";
    text += "v" + n + " = [for (k = [0:10]) let (t = k * " + n +
            " / 7) [cos(t) * 10, sin(t) * 10, t ^ 2 % 5]];\n";
    text += "part" + n + "(a = " + n + ", b = [" + n + ", 1, 2]);  // comment " + n + "\n";
    text += "if (v" + n + "[0].x > 1) { echo(str(\"big \", " + n + ")); } else sphere(1);\n";
  }
  SourceManager sm;
  Diagnostics d(&sm);
  d.SetQuiet(true);
  uint32_t id = sm.AddString("big.scad", text);
  auto t0 = std::chrono::steady_clock::now();
  ParsedFile f = Parse(sm, id, d);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("MBps", std::to_string(text.size() / 1e6 / seconds));
  EXPECT_EQ(d.ErrorCount(), 0);
  ASSERT_EQ(f.statements.size(), 4u * kGroups);
  EXPECT_EQ(DumpStmt(*f.statements[4 * 7 + 2]), "(inst part7 ((= a 7) (= b (vec 7 1 2))))");
  EXPECT_EQ(DumpStmt(*f.statements.back()),
            "(if (> (member (index v24999 0) x) 1) ((inst echo ((call str \"big \" 24999)))) "
            "((inst sphere (1))))");
}

}  // namespace
}  // namespace bspcsg::front::testing
