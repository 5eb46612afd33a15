// tests/front/parser_test.cpp — every grammar production of grammar/bspcsg.ebnf, checked through
// the S-expression dump of front/ast_dump.h, plus source locations of nodes.
#include <gtest/gtest.h>

#include "front/ast_dump.h"
#include "test_util.h"

namespace bspcsg::front::testing {
namespace {

// ---- file / use_decl -------------------------------------------------------------------------

TEST(ParserFile, Empty) {
  EXPECT_EQ(Dump1(""), "");
  EXPECT_EQ(Dump1("  // only a comment\n/* and another */"), "");
}

TEST(ParserFile, UseDeclsAreRecordedNotStatements) {
  ParseResult r = ParseText("use <a.scad>\ncube();\nuse <b/c.scad>");
  EXPECT_EQ(r.dump, "(use \"a.scad\")\n(use \"b/c.scad\")\n(inst cube ())\n");
  EXPECT_EQ(r.statements, 1u);
  EXPECT_EQ(r.diags,
            "1:1: warning: Can't open library 'a.scad'.\n"
            "3:1: warning: Can't open library 'b/c.scad'.\n");
  EXPECT_EQ(r.errors, 0);
}

// ---- statement -------------------------------------------------------------------------------

TEST(ParserStatement, EmptyStatementsProduceNothing) { EXPECT_EQ(Dump1(";;; ;"), ""); }

TEST(ParserStatement, BlocksAreFlattened) {
  EXPECT_EQ(Dump1("{ a = 1; { cube(); } ; } sphere();"),
            "(= a 1)\n(inst cube ())\n(inst sphere ())");
}

TEST(ParserStatement, Assignment) {
  EXPECT_EQ(Dump1("a = 1;"), "(= a 1)");
  EXPECT_EQ(Dump1("$fn = 32;"), "(= $fn 32)");
}

TEST(ParserStatement, FunctionDefinition) {
  EXPECT_EQ(Dump1("function f() = 1;"), "(function f () 1)");
  EXPECT_EQ(Dump1("function f(a, b = 2, $c) = a + b;"), "(function f (a (= b 2) $c) (+ a b))");
}

TEST(ParserStatement, ModuleDefinition) {
  EXPECT_EQ(Dump1("module m() cube();"), "(module m () (inst cube ()))");
  EXPECT_EQ(Dump1("module m(s = 1) { x = s; cube(x); module n() sphere(); function g() = 2; }"),
            "(module m ((= s 1)) (= x s) (inst cube (x)) (module n () (inst sphere ())) "
            "(function g () 2))");
  EXPECT_EQ(Dump1("module m();"), "(module m ())");
  EXPECT_EQ(Dump1("module m() a = 1;"), "(module m () (= a 1))");
}

TEST(ParserStatement, DefinitionsInFileLevelBlocks) {
  EXPECT_EQ(Dump1("{ function f() = 1; module m() {} }"), "(function f () 1)\n(module m ())");
}

TEST(ParserStatement, ParamsCommas) {
  // 2021.01: repeated and trailing commas in parameter lists.
  EXPECT_EQ(Dump1("module m(a,, b,) {}"), "(module m (a b))");
}

// ---- instantiation / child -------------------------------------------------------------------

TEST(ParserInstantiation, Simple) {
  EXPECT_EQ(Dump1("cube();"), "(inst cube ())");
  EXPECT_EQ(Dump1("cube(10, center = true);"), "(inst cube (10 (= center true)))");
}

TEST(ParserInstantiation, SingleChildAndChains) {
  EXPECT_EQ(Dump1("translate([1, 2, 3]) rotate(45) cube();"),
            "(inst translate ((vec 1 2 3)) (inst rotate (45) (inst cube ())))");
  // The next line's instantiation is the child when no ';' ends the first.
  EXPECT_EQ(Dump1("union()\ncube();"), "(inst union () (inst cube ()))");
}

TEST(ParserInstantiation, ChildBlock) {
  EXPECT_EQ(Dump1("union() { cube(); a = 2; { sphere(a); } ; }"),
            "(inst union () (inst cube ()) (= a 2) (inst sphere (a)))");
  EXPECT_EQ(Dump1("union() {}"), "(inst union ())");
  EXPECT_EQ(Dump1("union();"), "(inst union ())");
}

TEST(ParserInstantiation, ArgsCommas) {
  // Repeated commas are accepted (2021.01); a trailing comma is not (only newer versions).
  EXPECT_EQ(Dump1("f(1,, 2);"), "(inst f (1 2))");
  ParseResult r = ParseText("f(1, 2,);\nx = g(a,,);\nfor (i = [0:1],) cube();");
  EXPECT_EQ(r.diags,
            "1:8: error: trailing ',' in an argument list\n"
            "2:10: error: trailing ',' in an argument list\n"
            "3:16: error: trailing ',' in an argument list\n");
  // Reported, then accepted: the tree is complete.
  EXPECT_EQ(r.dump,
            "(inst f (1 2))\n(= x (call g a))\n(inst for ((= i (range 0 1))) (inst cube ()))\n");
}

TEST(ParserInstantiation, Modifiers) {
  EXPECT_EQ(Dump1("!cube();"), "(inst mods:! cube ())");
  EXPECT_EQ(Dump1("#cube();"), "(inst mods:# cube ())");
  EXPECT_EQ(Dump1("%cube();"), "(inst mods:% cube ())");
  EXPECT_EQ(Dump1("!#%cube();"), "(inst mods:!#% cube ())");
  EXPECT_EQ(Dump1("translate([1,0,0]) #cube();"),
            "(inst translate ((vec 1 0 0)) (inst mods:# cube ()))");
}

TEST(ParserInstantiation, DisableModifierDropsTheWholeSubtree) {
  EXPECT_EQ(Dump1("*translate([1,0,0]) cube(); sphere();"), "(inst sphere ())");
  EXPECT_EQ(Dump1("union() { *cube(); sphere(); }"), "(inst union () (inst sphere ()))");
  EXPECT_EQ(Dump1("#*cube();"), "");
  EXPECT_EQ(Dump1("*if (a) cube();"), "");
}

TEST(ParserInstantiation, KeywordCallNames) {
  EXPECT_EQ(Dump1("for (i = [0:3], j = [1, 2]) cube(i);"),
            "(inst for ((= i (range 0 3)) (= j (vec 1 2))) (inst cube (i)))");
  EXPECT_EQ(Dump1("intersection_for (i = [1:2]) cube(i);"),
            "(inst intersection_for ((= i (range 1 2))) (inst cube (i)))");
  EXPECT_EQ(Dump1("let (a = 1, b = a) cube(b);"), "(inst let ((= a 1) (= b a)) (inst cube (b)))");
  EXPECT_EQ(Dump1("echo(\"hi\", x = 2);"), "(inst echo (\"hi\" (= x 2)))");
  EXPECT_EQ(Dump1("assert(x > 0, \"msg\") cube();"),
            "(inst assert ((> x 0) \"msg\") (inst cube ()))");
  EXPECT_EQ(Dump1("each(v);"), "(inst each (v))");
}

TEST(ParserInstantiation, IfElse) {
  EXPECT_EQ(Dump1("if (a) cube();"), "(if a ((inst cube ())))");
  EXPECT_EQ(Dump1("if (a) cube(); else sphere();"), "(if a ((inst cube ())) ((inst sphere ())))");
  EXPECT_EQ(Dump1("if (a) { b = 1; cube(b); } else { }"), "(if a ((= b 1) (inst cube (b))) ())");
  EXPECT_EQ(Dump1("if (a) ; else ;"), "(if a () ())");
}

TEST(ParserInstantiation, ElseBindsToNearestIf) {
  EXPECT_EQ(Dump1("if (a) if (b) x(); else y();"), "(if a ((if b ((inst x ())) ((inst y ())))))");
  EXPECT_EQ(Dump1("if (a) { if (b) x(); } else y();"),
            "(if a ((if b ((inst x ())))) ((inst y ())))");
  EXPECT_EQ(Dump1("if (a) x(); else if (b) y(); else z();"),
            "(if a ((inst x ())) ((if b ((inst y ())) ((inst z ())))))");
}

TEST(ParserInstantiation, ModifiersOnIf) {
  EXPECT_EQ(Dump1("#if (a) cube();"), "(if mods:# a ((inst cube ())))");
  EXPECT_EQ(Dump1("translate(v) %if (a) cube();"),
            "(inst translate (v) (if mods:% a ((inst cube ()))))");
}

// ---- expr: prefix forms ------------------------------------------------------------------------

TEST(ParserExpr, FunctionLiteral) {
  EXPECT_EQ(DumpE("function(x) x + 1"), "(function (x) (+ x 1))");
  EXPECT_EQ(DumpE("function() 0"), "(function () 0)");
  EXPECT_EQ(DumpE("function(a, b = 2) function(c) a + b + c"),
            "(function (a (= b 2)) (function (c) (+ (+ a b) c)))");
  // The body extends as far right as possible: `(2)` calls 1.
  EXPECT_EQ(DumpE("function(x) x + 1 (2)"), "(function (x) (+ x (call 1 2)))");
  EXPECT_EQ(DumpE("(function(x) x + 1)(2)"), "(call (function (x) (+ x 1)) 2)");
}

TEST(ParserExpr, LetExpression) {
  EXPECT_EQ(DumpE("let(a = 1, b = a * 2) a + b"), "(let ((= a 1) (= b (* a 2))) (+ a b))");
  EXPECT_EQ(DumpE("let() 1"), "(let () 1)");
  EXPECT_EQ(DumpE("let(a = 1) let(b = 2) a ? b : 0"), "(let ((= a 1)) (let ((= b 2)) (? a b 0)))");
}

TEST(ParserExpr, AssertAndEchoExpressions) {
  EXPECT_EQ(DumpE("assert(x > 0, \"neg\") x"), "(assert ((> x 0) \"neg\") x)");
  EXPECT_EQ(DumpE("assert(true)"), "(assert (true))");
  EXPECT_EQ(DumpE("echo(\"v\", v) v * 2"), "(echo (\"v\" v) (* v 2))");
  EXPECT_EQ(DumpE("echo(1)"), "(echo (1))");
  // A body that starts with a unary operator is still a body.
  EXPECT_EQ(DumpE("echo(1) -2"), "(echo (1) (neg 2))");
  EXPECT_EQ(DumpE("[echo(1), assert(2)]"), "(vec (echo (1)) (assert (2)))");
}

TEST(ParserExpr, PrefixFormsInTernaryBranches) {
  EXPECT_EQ(DumpE("c ? let(a = 1) a : function(x) x"), "(? c (let ((= a 1)) a) (function (x) x))");
}

// ---- expr: operators ---------------------------------------------------------------------------

TEST(ParserExpr, TernaryIsRightAssociative) {
  EXPECT_EQ(DumpE("a ? b : c ? d : e"), "(? a b (? c d e))");
  EXPECT_EQ(DumpE("a ? b ? c : d : e"), "(? a (? b c d) e)");
  EXPECT_EQ(DumpE("a || b ? 1 : 2"), "(? (|| a b) 1 2)");
}

TEST(ParserExpr, PrecedenceLevels) {
  EXPECT_EQ(DumpE("a || b && c"), "(|| a (&& b c))");
  EXPECT_EQ(DumpE("a && b == c"), "(&& a (== b c))");
  EXPECT_EQ(DumpE("a == b < c"), "(== a (< b c))");
  EXPECT_EQ(DumpE("a != b >= c"), "(!= a (>= b c))");
  EXPECT_EQ(DumpE("a < b + c"), "(< a (+ b c))");
  EXPECT_EQ(DumpE("a <= b - c"), "(<= a (- b c))");
  EXPECT_EQ(DumpE("a > b * c"), "(> a (* b c))");
  EXPECT_EQ(DumpE("a + b * c"), "(+ a (* b c))");
  EXPECT_EQ(DumpE("a - b / c"), "(- a (/ b c))");
  EXPECT_EQ(DumpE("a * -b"), "(* a (neg b))");
  EXPECT_EQ(DumpE("a % b ^ c"), "(% a (^ b c))");
  EXPECT_EQ(DumpE("(a + b) * c"), "(* (+ a b) c)");
}

TEST(ParserExpr, BitwiseOperatorsAreReportedButParsed) {
  // Newer OpenSCAD's | & << >> ~ (between comparison and +/-): an error in 2021.01 syntax;
  // the tree is still built with their precedence so recovery is exact.
  ParseResult r = ParseText("x = a < b | c & d << e >> f + g;\ny = ~a;");
  EXPECT_EQ(
      r.diags,
      "1:11: error: operator '|' is not supported (OpenSCAD 2021.01 has no bitwise operators)\n"
      "1:15: error: operator '&' is not supported (OpenSCAD 2021.01 has no bitwise operators)\n"
      "1:19: error: operator '<<' is not supported (OpenSCAD 2021.01 has no bitwise operators)\n"
      "1:24: error: operator '>>' is not supported (OpenSCAD 2021.01 has no bitwise operators)\n"
      "2:5: error: operator '~' is not supported (OpenSCAD 2021.01 has no bitwise operators)\n");
  EXPECT_EQ(r.dump, "(= x (< a (| b (& c (>> (<< d e) (+ f g))))))\n(= y (bitnot a))\n");
}

TEST(ParserExpr, BinaryLevelsAreLeftAssociative) {
  EXPECT_EQ(DumpE("a - b - c"), "(- (- a b) c)");
  EXPECT_EQ(DumpE("a / b * c % d"), "(% (* (/ a b) c) d)");
  EXPECT_EQ(DumpE("a < b < c"), "(< (< a b) c)");
  EXPECT_EQ(DumpE("a == b != c"), "(!= (== a b) c)");
  EXPECT_EQ(DumpE("a || b || c"), "(|| (|| a b) c)");
  EXPECT_EQ(DumpE("a && b && c"), "(&& (&& a b) c)");
}

TEST(ParserExpr, Unary) {
  EXPECT_EQ(DumpE("-a"), "(neg a)");
  EXPECT_EQ(DumpE("+a"), "(pos a)");
  EXPECT_EQ(DumpE("!a"), "(not a)");
  EXPECT_EQ(DumpE("- -!+a"), "(neg (neg (not (pos a))))");
  EXPECT_EQ(DumpE("!a == b"), "(== (not a) b)");
}

TEST(ParserExpr, PowerBindsTighterThanUnaryAndIsRightAssociative) {
  EXPECT_EQ(DumpE("-2^2"), "(neg (^ 2 2))");
  EXPECT_EQ(DumpE("2^-1"), "(^ 2 (neg 1))");
  EXPECT_EQ(DumpE("2^3^2"), "(^ 2 (^ 3 2))");
  EXPECT_EQ(DumpE("a^b[0]"), "(^ a (index b 0))");
  EXPECT_EQ(DumpE("2*3^2"), "(* 2 (^ 3 2))");
  EXPECT_EQ(DumpE("-a^-b^c"), "(neg (^ a (neg (^ b c))))");
}

TEST(ParserExpr, Postfix) {
  EXPECT_EQ(DumpE("f(1)(2)"), "(call (call f 1) 2)");
  EXPECT_EQ(DumpE("v[0][1]"), "(index (index v 0) 1)");
  EXPECT_EQ(DumpE("p.x"), "(member p x)");
  EXPECT_EQ(DumpE("a.b[2](c).d"), "(member (call (index (member a b) 2) c) d)");
  EXPECT_EQ(DumpE("[1, 2][0]"), "(index (vec 1 2) 0)");
  EXPECT_EQ(DumpE("\"abc\"[1]"), "(index \"abc\" 1)");
  EXPECT_EQ(DumpE("f(a = 1, 2, $fn = 3)"), "(call f (= a 1) 2 (= $fn 3))");
  EXPECT_EQ(DumpE("-f(x)[0]"), "(neg (index (call f x) 0))");
}

// ---- expr: primary -------------------------------------------------------------------------

TEST(ParserExpr, Literals) {
  EXPECT_EQ(DumpE("true"), "true");
  EXPECT_EQ(DumpE("false"), "false");
  EXPECT_EQ(DumpE("undef"), "undef");
  EXPECT_EQ(DumpE("1.25e2"), "125");
  EXPECT_EQ(DumpE("0.1"), "0.1");
  EXPECT_EQ(DumpE("\"a\\\"b\""), "\"a\\\"b\"");
  EXPECT_EQ(DumpE("PI"), "PI");
  EXPECT_EQ(DumpE("$t"), "$t");
  EXPECT_EQ(DumpE("((1))"), "1");
}

TEST(ParserExpr, Vectors) {
  EXPECT_EQ(DumpE("[]"), "(vec)");
  EXPECT_EQ(DumpE("[1]"), "(vec 1)");
  EXPECT_EQ(DumpE("[1, [2, 3], \"a\"]"), "(vec 1 (vec 2 3) \"a\")");
  // 2021.01 commas: repeated and trailing; `[,]` is empty.
  EXPECT_EQ(DumpE("[1,, 2,,]"), "(vec 1 2)");
  EXPECT_EQ(DumpE("[,]"), "(vec)");
  EXPECT_EQ(DumpE("[,,]"), "(vec)");
}

TEST(ParserExpr, Ranges) {
  EXPECT_EQ(DumpE("[0:10]"), "(range 0 10)");
  EXPECT_EQ(DumpE("[0:2:10]"), "(range 0 2 10)");
  EXPECT_EQ(DumpE("[-1 : 0.5 : a + 1]"), "(range (neg 1) 0.5 (+ a 1))");
  // A ternary inside the first part.
  EXPECT_EQ(DumpE("[c ? 1 : 2 : 5]"), "(range (? c 1 2) 5)");
}

// ---- element / comprehension -------------------------------------------------------------------

TEST(ParserComprehension, For) {
  EXPECT_EQ(DumpE("[for (i = [0:3]) i * i]"), "(vec (lc-for ((= i (range 0 3))) (* i i)))");
  EXPECT_EQ(DumpE("[for (i = a, j = b) [i, j]]"), "(vec (lc-for ((= i a) (= j b)) (vec i j)))");
}

TEST(ParserComprehension, CStyleFor) {
  EXPECT_EQ(DumpE("[for (i = 0, s = 0; i < 5; i = i + 1, s = s + i) s]"),
            "(vec (lc-forc ((= i 0) (= s 0)) (< i 5) ((= i (+ i 1)) (= s (+ s i))) s))");
  EXPECT_EQ(DumpE("[for (i = 0; i < 3; ) i]"), "(vec (lc-forc ((= i 0)) (< i 3) () i))");
}

TEST(ParserComprehension, IfElse) {
  EXPECT_EQ(DumpE("[if (a) 1]"), "(vec (lc-if a 1))");
  EXPECT_EQ(DumpE("[if (a) 1 else 2]"), "(vec (lc-if a 1 2))");
  EXPECT_EQ(DumpE("[for (i = v) if (i > 0) i else -i]"),
            "(vec (lc-for ((= i v)) (lc-if (> i 0) i (neg i))))");
  EXPECT_EQ(DumpE("[if (a) if (b) 1 else 2]"), "(vec (lc-if a (lc-if b 1 2)))");
}

TEST(ParserComprehension, Each) {
  EXPECT_EQ(DumpE("[each v]"), "(vec (lc-each v))");
  EXPECT_EQ(DumpE("[0, each [1, 2], 3]"), "(vec 0 (lc-each (vec 1 2)) 3)");
  EXPECT_EQ(DumpE("[for (p = ps) each p]"), "(vec (lc-for ((= p ps)) (lc-each p)))");
  EXPECT_EQ(DumpE("[each for (i = v) [i]]"), "(vec (lc-each (lc-for ((= i v)) (vec i))))");
}

TEST(ParserComprehension, LetIsAComprehensionOnlyBeforeOne) {
  EXPECT_EQ(DumpE("[let (a = 1) for (i = v) i + a]"),
            "(vec (lc-let ((= a 1)) (lc-for ((= i v)) (+ i a))))");
  EXPECT_EQ(DumpE("[let (a = 1) let (b = 2) each [a, b]]"),
            "(vec (lc-let ((= a 1)) (lc-let ((= b 2)) (lc-each (vec a b)))))");
  // Otherwise it is a let expression.
  EXPECT_EQ(DumpE("[let (a = 1) a, 2]"), "(vec (let ((= a 1)) a) 2)");
  EXPECT_EQ(DumpE("[let (a = f(1)) (a) + 1]"), "(vec (let ((= a (call f 1))) (+ a 1)))");
  EXPECT_EQ(DumpE("[for (i = v) let (t = i * 2) [t, t]]"),
            "(vec (lc-for ((= i v)) (let ((= t (* i 2))) (vec t t))))");
}

TEST(ParserComprehension, ParenthesisedComprehensionIsNot2021Syntax) {
  EXPECT_EQ(DumpE("[(1), (2 + 3)]"), "(vec 1 (+ 2 3))");
  // Not around the first element, nor two levels deep (2021.01).
  ParseResult r = ParseText("x = [(for (i = v) i), (if (c) 1)];\ny = [0, ((each a))];");
  EXPECT_EQ(r.diags,
            "1:6: error: a list comprehension cannot be put in parentheses here\n"
            "2:10: error: a list comprehension cannot be put in parentheses here\n");
  EXPECT_EQ(r.dump,
            "(= x (vec (lc-for ((= i v)) i) (lc-if c 1)))\n"
            "(= y (vec 0 (lc-each a)))\n");
}

TEST(ParserComprehension, ParenthesisedComprehensionAllowedElsewhere) {
  EXPECT_EQ(DumpE("[for (i = [1:2]) (if (i > 1) i)]"),
            "(vec (lc-for ((= i (range 1 2))) (lc-if (> i 1) i)))");
  EXPECT_EQ(DumpE("[for (i = v) (for (j = w) j)]"),
            "(vec (lc-for ((= i v)) (lc-for ((= j w)) j)))");
  EXPECT_EQ(DumpE("[0, (for (i = v) i)]"), "(vec 0 (lc-for ((= i v)) i))");
  EXPECT_EQ(DumpE("[let (a = 1) (each a)]"), "(vec (lc-let ((= a 1)) (lc-each a)))");
  EXPECT_EQ(DumpE("[each (for (i = v) i)]"), "(vec (lc-each (lc-for ((= i v)) i)))");
  EXPECT_EQ(DumpE("[if (c) (each a) else (for (i = v) i)]"),
            "(vec (lc-if c (lc-each a) (lc-for ((= i v)) i)))");
  EXPECT_EQ(DumpE("[for (i = [1:2]) (i)]"), "(vec (lc-for ((= i (range 1 2))) i))");
}

TEST(ParserComprehension, MixedElements) {
  EXPECT_EQ(DumpE("[1, for (i = v) i, if (c) 2, each w, let (z = 0) if (z) 3]"),
            "(vec 1 (lc-for ((= i v)) i) (lc-if c 2) (lc-each w) (lc-let ((= z 0)) (lc-if z 3)))");
}

// ---- a real-model sized example --------------------------------------------------------------

TEST(ParserFile, RealisticModel) {
  const char* text = R"(
// A bracket.
$fn = 48;
wall = 2;   // mm
holes = [[5, 5], [25, 5]];
function inset(p, d = wall) = [for (q = p) q + [d, d]];
module plate(size = [30, 10, wall]) {
  difference() {
    cube(size);
    for (h = inset(holes, 0)) translate([h.x, h.y, -1]) cylinder(r = 1.5, h = size.z + 2);
  }
}
plate();
translate([0, 0, wall]) rotate([90, 0, 0]) #plate([30, 20, wall]);
)";
  EXPECT_EQ(Dump1(text),
            "(= $fn 48)\n"
            "(= wall 2)\n"
            "(= holes (vec (vec 5 5) (vec 25 5)))\n"
            "(function inset (p (= d wall)) (vec (lc-for ((= q p)) (+ q (vec d d)))))\n"
            "(module plate ((= size (vec 30 10 wall))) (inst difference () (inst cube (size)) "
            "(inst for ((= h (call inset holes 0))) (inst translate ((vec (member h x) "
            "(member h y) (neg 1))) (inst cylinder ((= r 1.5) (= h (+ (member size z) 2))))))))\n"
            "(inst plate ())\n"
            "(inst translate ((vec 0 0 wall)) (inst rotate ((vec 90 0 0)) "
            "(inst mods:# plate ((vec 30 20 wall)))))");
}

// ---- locations -------------------------------------------------------------------------------

TEST(ParserLocations, NodesCarrySourceLocations) {
  SourceManager sm;
  Diagnostics d(&sm);
  ParsedFile f = ParseString(sm, "t.scad", "a = 1 +\n  f(2)[0];\nmodule m(x) {\n  #cube(x);\n}", d);
  ASSERT_EQ(f.statements.size(), 2u);
  const auto& a = f.statements[0]->As<AssignmentStmt>();
  EXPECT_EQ(a.loc, (SourceLoc{f.fileId, 1, 1}));
  const auto& plus = a.value->As<BinaryExpr>();
  EXPECT_EQ(plus.loc, (SourceLoc{f.fileId, 1, 7}));
  EXPECT_EQ(plus.lhs->loc, (SourceLoc{f.fileId, 1, 5}));
  const auto& index = plus.rhs->As<IndexExpr>();
  EXPECT_EQ(index.loc, (SourceLoc{f.fileId, 2, 7}));
  const auto& call = index.object->As<CallExpr>();
  EXPECT_EQ(call.loc, (SourceLoc{f.fileId, 2, 4}));
  EXPECT_EQ(call.callee->loc, (SourceLoc{f.fileId, 2, 3}));
  EXPECT_EQ(call.args[0].loc, (SourceLoc{f.fileId, 2, 5}));
  const auto& m = f.statements[1]->As<ModuleDefStmt>();
  EXPECT_EQ(m.loc, (SourceLoc{f.fileId, 3, 1}));
  EXPECT_EQ(m.nameLoc, (SourceLoc{f.fileId, 3, 8}));
  EXPECT_EQ(m.params[0].loc, (SourceLoc{f.fileId, 3, 10}));
  const auto& cube = m.body[0]->As<ModuleCallStmt>();
  EXPECT_EQ(cube.loc, (SourceLoc{f.fileId, 4, 4}));
  EXPECT_EQ(cube.modifierLoc, (SourceLoc{f.fileId, 4, 3}));
  EXPECT_EQ(cube.modifiers, kModHighlight);
}

TEST(ParserLocations, KindsAndNames) {
  SourceManager sm;
  Diagnostics d(&sm);
  ParsedFile f = ParseString(sm, "t.scad", "x = [for (i = v) i]; if (x) y();", d);
  const Expr& v = *f.statements[0]->As<AssignmentStmt>().value;
  EXPECT_EQ(v.kind, ExprKind::kVector);
  EXPECT_TRUE(v.As<VectorExpr>().elements[0]->IsComprehension());
  EXPECT_STREQ(ExprKindName(v.As<VectorExpr>().elements[0]->kind), "list for");
  EXPECT_STREQ(StmtKindName(f.statements[1]->kind), "if");
  EXPECT_STREQ(BinaryOpText(BinaryOp::kPow), "^");
  EXPECT_STREQ(UnaryOpText(UnaryOp::kNot), "!");
}

TEST(ParserSymbols, IdentifiersAreInterned) {
  SourceManager sm;
  Diagnostics d(&sm);
  ParsedFile f = ParseString(sm, "t.scad", "abc = abc;", d);
  const auto& a = f.statements[0]->As<AssignmentStmt>();
  EXPECT_EQ(a.name, a.value->As<IdentExpr>().name);
  EXPECT_EQ(a.name, Symbol::Intern("abc"));
  EXPECT_NE(a.name, Symbol::Intern("abd"));
  EXPECT_TRUE(Symbol::Intern("$fn").IsSpecial());
  EXPECT_TRUE(Symbol().Empty());
  EXPECT_EQ(Symbol(), Symbol::Intern(""));
}

// ---- ParseExpression (for -D name=value) ----------------------------------------------------

TEST(ParserExpression, SingleExpression) {
  SourceManager sm;
  Diagnostics d(&sm);
  d.SetQuiet(true);
  uint32_t id = sm.AddString("-D", "[1, 2] * 3");
  ExprPtr e = ParseExpression(sm, id, d);
  ASSERT_TRUE(e);
  EXPECT_EQ(DumpExpr(*e), "(* (vec 1 2) 3)");
  EXPECT_EQ(d.ErrorCount(), 0);
}

TEST(ParserExpression, TrailingTokensAreAnError) {
  SourceManager sm;
  Diagnostics d(&sm);
  d.SetQuiet(true);
  uint32_t id = sm.AddString("-D", "1 2");
  EXPECT_FALSE(ParseExpression(sm, id, d));
  EXPECT_EQ(DiagLines(d), "1:3: error: unexpected token '2' after the expression\n");
  uint32_t id2 = sm.AddString("-D", "");
  d.Clear();
  EXPECT_FALSE(ParseExpression(sm, id2, d));
  EXPECT_EQ(DiagLines(d), "1:1: error: expected expression before end of file\n");
}

}  // namespace
}  // namespace bspcsg::front::testing
