// tests/front/malformed_test.cpp — runs every tests/front/malformed/*.scad script and compares
// its diagnostics, exactly and in order, with the script's leading `// expect: ` lines
// ("line:col: severity: message"; the script's directory is stripped from messages).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_util.h"

namespace bspcsg::front::testing {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> MalformedScripts() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(BSPCSG_FRONT_MALFORMED_DIR)) {
    if (e.path().extension() == ".scad") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string ExpectedOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line, expected;
  const std::string tag = "// expect: ";
  while (std::getline(in, line) && line.rfind(tag, 0) == 0)
    expected += line.substr(tag.size()) + "\n";
  return expected;
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += to.size()) {
    s.replace(p, from.size(), to);
  }
  return s;
}

TEST(Malformed, AtLeastThirtyScripts) { EXPECT_GE(MalformedScripts().size(), 30u); }

TEST(Malformed, EveryScriptGivesExactlyItsExpectedDiagnostics) {
  for (const fs::path& file : MalformedScripts()) {
    SCOPED_TRACE(file.filename().string());
    std::string expected = ExpectedOf(file);
    ASSERT_FALSE(expected.empty()) << "no // expect: line";
    SourceManager sm;
    Diagnostics d(&sm);
    d.SetQuiet(true);
    auto id = sm.LoadFile(file.string());
    ASSERT_TRUE(id.has_value());
    ParsedFile parsed = Parse(sm, *id, d);
    std::string actual = Replace(DiagLines(d), file.parent_path().string() + "/", "");
    EXPECT_EQ(actual, expected);
    EXPECT_EQ(parsed.errorCount, d.ErrorCount());
    EXPECT_GT(parsed.errorCount, 0);
  }
}

// The printed form: header, source line, caret.
TEST(Malformed, PrintedWithSourceLineAndCaret) {
  SourceManager sm;
  Diagnostics d(&sm);
  std::ostringstream out;
  d.SetStream(&out);
  ParseString(sm, "model.scad", "a = 1;\ncube([1, 2, 3];\n", d);
  EXPECT_EQ(out.str(),
            "model.scad:2:15: error: expected ')' before ';' (to close '(' at 2:5)\n"
            "cube([1, 2, 3];\n"
            "              ^\n");
}

}  // namespace
}  // namespace bspcsg::front::testing
