// tests/eval/csg_test.cpp — the CSG DAG: hash-consing shares identical subtrees, node
// parameters (matrices, colours, fragments), and the .csg dump byte-identical to OpenSCAD 2021.01.
#include "eval/csg.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "eval_harness.h"

namespace bspcsg::eval {
namespace {

using testing::RunScript;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Dag, IdenticalSubtreesAreOneNode) {
  auto r = RunScript("translate([1,0,0]) cube(2);\ntranslate([1,0,0]) cube(2);\n");
  ASSERT_TRUE(r.ok);
  const Node* root = r.result.dag.Root();
  ASSERT_EQ(root->children.size(), 2u);
  EXPECT_EQ(root->children[0], root->children[1]);
  EXPECT_EQ(r.result.dag.Size(), 3u);  // cube, multmatrix, root
}

TEST(Dag, DifferentParametersAreDifferentNodes) {
  auto r = RunScript("cube(2); cube(2, center=true); sphere(1, $fn=8); sphere(1, $fn=9);");
  const Node* root = r.result.dag.Root();
  ASSERT_EQ(root->children.size(), 4u);
  EXPECT_NE(root->children[0], root->children[1]);
  EXPECT_NE(root->children[2], root->children[3]);
  EXPECT_EQ(root->children[2]->params.frag.fn, 8);
}

TEST(Dag, SharedAcrossModuleCalls) {
  auto r = RunScript(
      "module bolt() cylinder(h=10, r=2, $fn=12);\n"
      "for (i=[0:3]) translate([i*10,0,0]) bolt();\n");
  ASSERT_TRUE(r.ok);
  const Node* group = r.result.dag.Root()->children[0];
  ASSERT_EQ(group->children.size(), 4u);
  const Node* bolt = group->children[0]->children[0];
  for (const Node* t : group->children) EXPECT_EQ(t->children[0], bolt);
  EXPECT_EQ(bolt->kind, NodeKind::kGroup);
  EXPECT_EQ(bolt->children[0]->kind, NodeKind::kCylinder);
  EXPECT_EQ(bolt->dim, 3);
}

TEST(Dag, RotateMatchesOpenScadMatrix) {
  auto r = RunScript("rotate([0,0,90]) cube(); rotate(a=30, v=[1,1,0]) cube();");
  const Mat4& m = r.result.dag.Root()->children[0]->params.matrix;
  EXPECT_EQ(m[0][0], 0.0);  // exact-degree trig: cos(90) is exactly 0
  EXPECT_EQ(m[0][1], -1.0);
  EXPECT_EQ(m[1][0], 1.0);
  EXPECT_EQ(NodeText(*r.result.dag.Root()->children[1]),
            "multmatrix([[0.933013, 0.0669873, 0.353553, 0], [0.0669873, 0.933013, -0.353553, 0], "
            "[-0.353553, 0.353553, 0.866025, 0], [0, 0, 0, 1]])");
}

TEST(Dag, ColorsByName) {
  auto r =
      RunScript("color(\"Red\") cube(); color(\"#ff000080\") cube(); color(\"teal\", 0.5) cube();");
  const auto& c = r.result.dag.Root()->children;
  EXPECT_EQ(NodeText(*c[0]), "color([1, 0, 0, 1])");
  EXPECT_EQ(NodeText(*c[1]), "color([1, 0, 0, 0.501961])");
  EXPECT_EQ(NodeText(*c[2]), "color([0, 0.501961, 0.501961, 0.5])");
}

TEST(Dag, BackgroundAndDisableModifiers) {
  auto r = RunScript("%cube(); *sphere(); #cylinder();");
  const auto& c = r.result.dag.Root()->children;
  ASSERT_EQ(c.size(), 2u);
  EXPECT_TRUE(c[0]->Background());
  EXPECT_TRUE(c[1]->Highlight());
  EXPECT_EQ(DumpCsg(*r.result.dag.Root()),
            "%cube(size = [1, 1, 1], center = false);\n"
            "#cylinder($fn = 0, $fa = 12, $fs = 2, h = 1, r1 = 1, r2 = 1, center = false);\n\n");
}

TEST(Dag, DumpListsEachNodeOnce) {
  auto r = RunScript("union() { translate([1,0,0]) cube(2); translate([1,0,0]) cube(2); }");
  EXPECT_EQ(DumpDag(*r.result.dag.Root()),
            "n0 = cube(size = [2, 2, 2], center = false) dim=3\n"
            "n1 = multmatrix([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) dim=3 {n0}\n"
            "n2 = union() dim=3 {n1, n1}\n"
            "n3 = root() dim=3 {n2}\n");
}

class CsgDump : public ::testing::TestWithParam<const char*> {};

TEST_P(CsgDump, ByteIdenticalToOpenScad) {
  std::string base = std::string(BSPCSG_TEST_DATA) + "/eval/" + GetParam();
  auto r = testing::RunFile(base + ".scad");
  ASSERT_TRUE(r.ok) << r.diagnostics;
  EXPECT_EQ(DumpCsg(*r.result.dag.Root()), ReadFile(base + ".csg"));
}

INSTANTIATE_TEST_SUITE_P(OpenScad2021, CsgDump,
                         ::testing::Values("primitives", "degenerate", "root_modifier", "arguments",
                                           "modules", "children", "transform_conversions", "colors",
                                           "number_formats", "empty_groups"));

}  // namespace
}  // namespace bspcsg::eval

namespace bspcsg::eval {
namespace {

TEST(Files, UseImportsDefinitionsOnly) {
  auto r = testing::RunFile(std::string(BSPCSG_TEST_DATA) + "/eval/modules.scad");
  ASSERT_TRUE(r.ok);
  // lib/util.scad's echo() never runs; its functions see its own variables (lib_var).
  EXPECT_EQ(r.echo, "ECHO: parent = undef\nECHO: \"inner\", \"outer\", 2\n");
  ASSERT_EQ(r.result.filesRead.size(), 2u);
  EXPECT_NE(r.result.filesRead[0].find("modules.scad"), std::string::npos);
  EXPECT_NE(r.result.filesRead[1].find("lib/util.scad"), std::string::npos);
}

// A singular transform removes its 3D children (zero volume); 2021.01 warns only when they make a
// Nef polyhedron (several children, booleans of several), not for a PolySet it flattens
// silently (primitives, extrusions, hulls, imports, a lone child of a group/colour/render/
// resize, a minkowski of PolySets). Warning counts measured with openscad -o x.off.
TEST(Dag, ZeroScaleWarnsOnlyForNefChildren) {
  const std::string w = "warning: Scaling a 3D object with 0 - removing object";
  for (const char* quiet :
       {"scale([1,1,0]) cube(10);", "scale([1,1,0]) union(){cube(10);}",
        "scale([1,1,0]) linear_extrude(3) square(4);",
        "scale([1,1,0]) color(\"red\") translate([1,0,0]) sphere(2);",
        "scale([1,1,0]) hull() difference(){cube(1); sphere(0.5);}",
        "scale([1,1,0]) render() cube(1);", "scale([1,1,0]) resize([2,2,2]) cube(1);",
        "scale([1,1,0]) minkowski() {cube(1); sphere(1); cube(2);}",
        "scale([1,1,0]) { cube(1); %sphere(1); }",
        "multmatrix([[1,0,0,0],[0,1,0,0],[0,0,0,0]]) cube(2);"}) {
    auto r = RunScript(quiet);
    ASSERT_TRUE(r.ok) << quiet;
    EXPECT_EQ(r.diagnostics.find(w), std::string::npos) << quiet << "\n" << r.diagnostics;
    EXPECT_TRUE(r.result.dag.Root()->children.empty() ||
                r.result.dag.Root()->children[0]->children.empty())
        << quiet;  // removed all the same
  }
  for (const char* warned :
       {"scale([1,1,0]) difference(){cube(10); sphere(3);}",
        "scale([1,1,0]) {cube(10); translate([20,0,0]) cube(3);}",
        "scale([1,1,0]) intersection() {cube(1); sphere(1);}",
        "scale([1,1,0]) render() {cube(1); translate([3,0,0]) cube(1);}",
        "scale([1,1,0]) resize([2,2,2]) difference(){cube(1); sphere(0.5);}",
        "scale([1,1,0]) minkowski() {difference(){cube(1); sphere(0.5);} sphere(1);}"}) {
    auto r = RunScript(warned);
    ASSERT_TRUE(r.ok) << warned;
    EXPECT_NE(r.diagnostics.find(w), std::string::npos) << warned << "\n" << r.diagnostics;
  }
}

}  // namespace
}  // namespace bspcsg::eval
