// tests/front/fuzz_test.cpp — deterministic mutation fuzzing of the front end: thousands of
// mutated models must parse to completion with consistent, in-bounds diagnostics, and give the
// same result when parsed twice.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "front/ast_dump.h"
#include "test_util.h"

namespace bspcsg::front::testing {
namespace {

const char* const kSeeds[] = {
    R"(// seed 1
$fn = 48;
wall = 2;
holes = [[5, 5], [25, 5]];
function inset(p, d = wall) = [for (q = p) q + [d, d]];
module plate(size = [30, 10, wall]) {
  difference() {
    cube(size);
    for (h = inset(holes, 0)) translate([h.x, h.y, -1]) cylinder(r = 1.5, h = size.z + 2);
  }
}
plate();
!#translate([0, 0, wall]) rotate([90, 0, 0]) %plate([30, 20, wall]);
)",
    R"(s = "a\tb\"c\x41\u263A"; /* block
comment */ v = [for (i = 0; i < 3; i = i + 1) let (t = i ^ 2) if (t % 2 == 0) t else -t, each [1:2:9]];
f = function(x, y = 1) x > y ? echo("big") x : assert(x >= 0, "neg") y;
if (len(v) > 2 && !false || undef == v[0]) { echo(v); } else if (f(2)) cube(); else *sphere();
intersection_for (i = [0:3]) rotate(i * 30) cube([10, 1, 1], center = true);
let (a = 1, b = a + 1) echo(a, b) children([0:$children - 1]);
)",
};

// The only characters mutations insert: the language's punctuation plus a few letters.
const char kAlphabet[] = "(){}[];,.=+-*/%^!#<>?:\"\\ \n\tax1$e_";

std::string Mutate(const std::string& s, std::mt19937& rng) {
  std::string m = s;
  int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !m.empty(); ++e) {
    size_t pos = rng() % m.size();
    switch (rng() % 5) {
      case 0:
        m.erase(pos, 1 + rng() % 3);
        break;
      case 1:
        m.insert(pos, 1, kAlphabet[rng() % (sizeof kAlphabet - 1)]);
        break;
      case 2:
        m[pos] = kAlphabet[rng() % (sizeof kAlphabet - 1)];
        break;
      case 3: {  // duplicate a slice
        size_t len = std::min<size_t>(1 + rng() % 40, m.size() - pos);
        m.insert(rng() % m.size(), m.substr(pos, len));
        break;
      }
      default:
        m.resize(pos);
        break;  // truncate
    }
  }
  return m;
}

struct Outcome {
  std::string dump;
  std::string diags;
  int errors;
  int reported;
};

Outcome ParseAndCheck(const std::string& text) {
  SourceManager sm;
  Diagnostics d(&sm);
  d.SetQuiet(true);
  uint32_t id = sm.AddString("f.scad", text);
  ParsedFile f = Parse(sm, id, d);
  size_t lines = 1;
  for (char c : text) lines += c == '\n';
  for (const Diagnostic& x : d.All()) {
    EXPECT_TRUE(x.loc.Valid()) << x.message;
    EXPECT_EQ(x.loc.file, id);
    EXPECT_GE(x.loc.line, 1u);
    EXPECT_LE(x.loc.line, lines) << x.message;
    EXPECT_LE(x.loc.col, sm.LineText(x.loc).size() + 1) << x.message;
    EXPECT_FALSE(x.message.empty());
  }
  return Outcome{DumpFile(f), DiagLines(d), f.errorCount, d.ErrorCount()};
}

TEST(ParserFuzz, MutatedModelsParseWithConsistentDiagnostics) {
  std::mt19937 rng(20210100);
  int withErrors = 0, total = 0;
  for (const char* seed : kSeeds) {
    Outcome clean = ParseAndCheck(seed);
    ASSERT_EQ(clean.diags, "") << seed;
    for (int i = 0; i < 1500; ++i) {
      std::string text = Mutate(seed, rng);
      SCOPED_TRACE(text);
      Outcome a = ParseAndCheck(text);
      EXPECT_EQ(a.errors, a.reported);  // every counted error was reported
      EXPECT_LE(a.reported, kMaxSyntaxErrors + 1);
      Outcome b = ParseAndCheck(text);  // deterministic
      EXPECT_EQ(a.dump, b.dump);
      EXPECT_EQ(a.diags, b.diags);
      withErrors += a.errors > 0;
      ++total;
      if (::testing::Test::HasFailure()) return;
    }
  }
  // Most mutations break the syntax; some (inside comments/strings) do not.
  EXPECT_GT(withErrors, total / 2);
  EXPECT_LT(withErrors, total);
}

TEST(ParserFuzz, LexicalErrorFloodIsCapped) {
  ParseResult r = ParseText(std::string(10000, '@'));
  EXPECT_EQ(r.errors, kMaxSyntaxErrors + 1);
  EXPECT_NE(r.diags.find("1:50: error: invalid character '@'\n"), std::string::npos);
  EXPECT_NE(r.diags.find("error: too many errors, giving up (limit kMaxSyntaxErrors = 50)\n"),
            std::string::npos);
}

TEST(ParserFuzz, EveryByteValueAlone) {
  const std::string tokenStart =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_$.\"(){}[];,=+-*/%^!#<>?:~&|";
  for (int b = 0; b < 256; ++b) {
    std::string text = "a = 1;\n" + std::string(1, static_cast<char>(b)) + "\nb = 2;";
    ParseResult r = ParseText(text);
    bool space = b == ' ' || b == '\t' || b == '\r' || b == '\n' || b == 0xA0 || b == ';';
    if (space) {
      EXPECT_EQ(r.diags, "") << b;
    } else if (tokenStart.find(static_cast<char>(b)) == std::string::npos) {
      // A byte that starts no token: one lexical error, and both statements survive.
      EXPECT_EQ(r.errors, 1) << b;
      EXPECT_EQ(r.dump, "(= a 1)\n(= b 2)\n") << b;
    } else {
      EXPECT_GE(r.errors, 1) << b;  // it joins the next statement, which then fails
      EXPECT_NE(r.dump.find("(= a 1)\n"), std::string::npos) << b;
    }
  }
}

}  // namespace
}  // namespace bspcsg::front::testing
