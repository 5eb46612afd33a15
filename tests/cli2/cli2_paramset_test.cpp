// tests/cli2/cli2_paramset_test.cpp — `-p FILE.json -P NAME`, OpenSCAD's customizer parameter
// sets: values typed by the parameter's default (the echo of set "big" is OpenSCAD 2021.01's,
// byte for byte), names that are not parameters skipped with a warning, -D over the set, the
// JSON file in the depfile, and the errors (missing set, bad JSON, -p without -P).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/cli_test_util.h"

namespace bspcsg::testing {
namespace {

constexpr const char* kModel =
    "width = 10;\n"
    "label = \"A\";\n"
    "hollow = false;\n"
    "size = [1, 2, 3];\n"
    "other = width * 2;\n"
    "echo(width=width, label=label, hollow=hollow, size=size, other=other);\n"
    "cube([width, size[1], size[2]]);\n";

constexpr const char* kSets = R"({
  "parameterSets": {
    "big": { "width": "25", "label": "hello \"world\"", "hollow": "true", "size": "[4, 5, 6]",
             "other": "7", "nope": "1" },
    "typed": { "width": 12.5, "label": "x", "hollow": false, "size": [7, 8, 9] }
  },
  "fileFormatVersion": "1"
})";

class ParamSet : public ::testing::Test {
 protected:
  void SetUp() override {
    WriteText(dir_ / "box.scad", kModel);
    WriteText(dir_ / "box.json", kSets);
  }
  TempDir dir_;
};

TEST_F(ParamSet, StringValuesAreTypedByTheDefault) {
  RunResult r = RunBspcsg(dir_, {dir_ / "box.scad", "-p", dir_ / "box.json", "-P", "big"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string json = dir_ / "box.json";
  EXPECT_EQ(r.err, json +
                       ": warning: parameter set 'big': 'nope' is not a parameter of the model (a "
                       "top-level assignment of a literal); ignored\n" +
                       json +
                       ": warning: parameter set 'big': 'other' is not a parameter of the model "
                       "(a top-level assignment of a literal); ignored\n"
                       "ECHO: width = 25, label = \"hello \"world\"\", hollow = true, size = "
                       "[4, 5, 6], other = 50\n");
}

TEST_F(ParamSet, JsonTypedValuesAndDefineWins) {
  RunResult r = RunBspcsg(dir_, {dir_ / "box.scad", "-p", dir_ / "box.json", "-P", "typed", "-D",
                                 "width=3", "-o", dir_ / "b.off", "-d", dir_ / "b.d"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "ECHO: width = 3, label = \"x\", hollow = false, size = [7, 8, 9], other = 6\n");
  // The box is 3 x 8 x 9: its OFF has those extents.
  EXPECT_NE(ReadText(dir_ / "b.off").find("\n3 8 9\n"), std::string::npos);
  std::string d = ReadText(dir_ / "b.d");
  EXPECT_NE(d.find(dir_ / "box.json"), std::string::npos) << d;
}

TEST_F(ParamSet, MissingSetNamesTheSets) {
  RunResult r = RunBspcsg(
      dir_, {dir_ / "box.scad", "-p", dir_ / "box.json", "-P", "none", "-o", dir_ / "n.stl"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, (dir_ / "box.json") +
                       ": error: no parameter set 'none' (it has 'big', "
                       "'typed')\n");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "n.stl"));
}

TEST_F(ParamSet, BadJsonAndMissingFile) {
  WriteText(dir_ / "bad.json", "{\"parameterSets\": {\"a\": ");
  RunResult r = RunBspcsg(dir_, {dir_ / "box.scad", "-p", dir_ / "bad.json", "-P", "a"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, (dir_ / "bad.json") + ": error: not a valid JSON file\n");
  r = RunBspcsg(dir_, {dir_ / "box.scad", "-p", dir_ / "gone.json", "-P", "a"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err.substr(0, r.err.find(':', 16)),
            "bspcsg: error: cannot open parameter file '" + (dir_ / "gone.json") + "'");
}

TEST_F(ParamSet, SetWithoutFileIsAUsageError) {
  RunResult r = RunBspcsg(dir_, {dir_ / "box.scad", "-P", "big"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "bspcsg: error: -P NAME needs -p FILE.json (the parameter file)");
  r = RunBspcsg(dir_, {dir_ / "box.scad", "-p", dir_ / "box.json"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.substr(0, r.err.find('\n')),
            "bspcsg: error: -p FILE.json needs -P NAME (the parameter set to use)");
}

// `bspcsg build` passes -p/-P to every model (they take a value, like -D), and refuses -d (one
// depfile for every model would be overwritten).
TEST_F(ParamSet, BatchBuildTakesTheSetAndRefusesOneDepfile) {
  RunResult r = RunBspcsg(dir_, {"build", dir_ / "box.scad", "--out-dir", dir_ / "out", "--format",
                                 "off", "-p", dir_ / "box.json", "-P", "typed", "-q",
                                 "--projection", "o"});  // a value option, not a model
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "bspcsg build: 1 built, 0 failed\n");
  EXPECT_NE(ReadText(dir_ / "out/box.off").find("\n12.5 8 9\n"), std::string::npos);
  r = RunBspcsg(dir_, {"build", dir_ / "box.scad", "--out-dir", dir_ / "out2", "-d", dir_ / "x.d"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("bspcsg build: error: no -d here"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out2"));
}

// A JSON array nested a million deep is refused in linear time (its text was once built level by
// level: quadratic, minutes for 5 million).
TEST_F(ParamSet, DeeplyNestedArrayIsRefused) {
  const size_t n = 1000000;
  WriteText(dir_ / "deep.json", "{\"parameterSets\": {\"s\": {\"size\": " + std::string(n, '[') +
                                    std::string(n, ']') + "}}}");
  RunResult r = RunBspcsg(dir_, {dir_ / "box.scad", "-p", dir_ / "deep.json", "-P", "s"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(r.err, (dir_ / "deep.json") +
                       ": error: parameter set 's': the value of 'size' is not a string, number, "
                       "boolean or array (nested at most 1000 deep)\n");
}

}  // namespace
}  // namespace bspcsg::testing
