// tests/fold2/fold2_test.cpp — FoldDag on scripts held in memory: repeated instances under grid
// translations and mirrors are exact images of one build (FoldStats::transformReuses), volumes
// are the analytic ones, colours stay per instance, and outputs are byte-identical for -j 1, 2, 4.
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <thread>

#include "eval/evaluator.h"
#include "fold.h"
#include "front/diagnostics.h"
#include "front/source.h"
#include "io/mesh_io.h"

namespace bspcsg::cli {
namespace {

struct Folded {
  FoldResult result;
  bool evaluated = false;
};

Folded FoldScript(const std::string& text, FoldOptions options = {}) {
  Folded f;
  front::SourceManager sources;
  front::Diagnostics diags(&sources);
  std::ostringstream sink;
  diags.SetStream(&sink);
  uint32_t id = sources.AddString("t.scad", text);
  std::ostringstream echo;
  eval::EvalOptions eo;
  eo.echo = &echo;
  eval::EvalResult r = eval::Evaluate(sources, diags, id, eo);
  f.evaluated = r.ok && r.dag.Root();
  if (f.evaluated) f.result = FoldDag(*r.dag.Root(), options);
  return f;
}

double Volume(const TriMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6;
}

std::string Encode(const TriMesh& m, const std::string& path) {
  std::string bytes, error;
  EXPECT_TRUE(io::EncodeMesh(path, m, &bytes, &error)) << error;
  return bytes;
}

// A 4x4x4 block with a 2x2 hole through it: 64 - 16 = 48.
const char* kPart =
    "module part() difference() { cube([4, 4, 4]); translate([1, 1, -1]) cube([2, 2, 6]); }\n";

TEST(Fold2Reuse, EightTranslatedAndOneMirroredCopyOfABooleanBuiltOnce) {
  std::string script = std::string(kPart) +
                       "for (i = [0 : 7]) translate([i * 10, 0, 0]) part();\n"
                       "translate([-10, 0, 0]) mirror([1, 0, 0]) part();\n";
  std::string first;
  for (int jobs : {1, 3}) {  // the images' source is imported by several tasks at once
    FoldOptions o;
    o.jobs = jobs;
    Folded f = FoldScript(script, o);
    ASSERT_TRUE(f.evaluated);
    ASSERT_EQ(f.result.error, "");
    const FoldStats& s = f.result.stats;
    EXPECT_EQ(s.transformReuses, 8u);  // 7 translations and the mirror of the first instance
    EXPECT_EQ(s.transformFallbacks, 0u);
    EXPECT_EQ(s.leaves, 2u);  // the block and the hole, once
    EXPECT_TRUE(CheckEdges(f.result.mesh).ClosedManifold());
    EXPECT_NEAR(Volume(f.result.mesh), 9 * 48.0, 1e-9);
    // The mirrored copy lies in x ∈ [-14, -10], the others in [10 i, 10 i + 4].
    double lo = 1e300, hi = -1e300;
    for (const Vec3& v : f.result.mesh.vertices) lo = std::min(lo, v[0]), hi = std::max(hi, v[0]);
    EXPECT_EQ(lo, -14.0);
    EXPECT_EQ(hi, 74.0);
    std::string off = Encode(f.result.mesh, "x.off");
    if (jobs == 1) first = off;
    EXPECT_TRUE(off == first);
  }
}

TEST(Fold2Reuse, NonGridTranslationsAreBuiltSeparately) {
  // 5.1 is no multiple of a power-of-two grid step: each copy is built from its own mesh.
  std::string script =
      std::string(kPart) + "for (i = [0 : 3]) translate([i * 5.1, 0, 0]) part();\n";
  Folded f = FoldScript(script);
  ASSERT_EQ(f.result.error, "");
  EXPECT_EQ(f.result.stats.transformReuses, 0u);
  EXPECT_EQ(f.result.stats.leaves, 8u);
  EXPECT_NEAR(Volume(f.result.mesh), 4 * 48.0, 1e-6);
}

TEST(Fold2Reuse, QuarterTurnsAndNestedCopiesAreImages) {
  // rotate by 90 degrees is an exact axis permutation; the row of rows reuses the first row.
  std::string script = std::string(kPart) +
                       "module row() for (i = [0 : 3]) translate([i * 8, 0, 0]) part();\n"
                       "for (j = [0 : 2]) translate([0, j * 8, 0]) row();\n"
                       "translate([0, -20, 0]) rotate([0, 0, 90]) part();\n";
  Folded f = FoldScript(script);
  ASSERT_EQ(f.result.error, "");
  // Rows 1 and 2 are images of row 0 (row 0's parts: 3 images of its first), the turned part
  // an image of part 0.
  EXPECT_EQ(f.result.stats.transformReuses, 3u + 2u + 1u);
  EXPECT_EQ(f.result.stats.leaves, 2u);
  EXPECT_TRUE(CheckEdges(f.result.mesh).ClosedManifold());
  EXPECT_NEAR(Volume(f.result.mesh), 13 * 48.0, 1e-9);
}

TEST(Fold2Reuse, ColoursStayPerInstance) {
  std::string script = std::string(kPart) +
                       "for (i = [0 : 3]) translate([i * 10, 0, 0]) color(\"red\") part();\n"
                       "for (i = [4 : 7]) translate([i * 10, 0, 0]) color(\"blue\") part();\n";
  Folded f = FoldScript(script);
  ASSERT_EQ(f.result.error, "");
  const TriMesh& m = f.result.mesh;
  EXPECT_EQ(f.result.stats.transformReuses, 6u);  // 3 red images, 3 blue images
  ASSERT_EQ(m.materials.size(), 3u);              // default, red, blue
  ASSERT_EQ(m.triangleMaterial.size(), m.triangles.size());
  std::set<uint32_t> left, right;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    double x = (m.vertices[m.triangles[t][0]][0] + m.vertices[m.triangles[t][1]][0] +
                m.vertices[m.triangles[t][2]][0]) /
               3;
    (x < 40 ? left : right).insert(m.triangleMaterial[t]);
  }
  ASSERT_EQ(left.size(), 1u);
  ASSERT_EQ(right.size(), 1u);
  EXPECT_EQ(m.materials[*left.begin()].r, 1.0f);
  EXPECT_EQ(m.materials[*left.begin()].b, 0.0f);
  EXPECT_EQ(m.materials[*right.begin()].b, 1.0f);
  EXPECT_EQ(m.materials[*right.begin()].r, 0.0f);
}

// Several independent subtrees (differences, an intersection, curved leaves, images).
const char* kIndependent =
    "$fn = 24;\n"
    "difference() { sphere(10); cylinder(r = 4, h = 30, center = true); }\n"
    "translate([25, 0, 0]) intersection() { cube(16, center = true); sphere(10); }\n"
    "translate([0, 25, 0]) difference() { cylinder(r = 8, h = 10); translate([0, 0, 2])"
    " cylinder(r = 6, h = 10); }\n"
    "for (i = [0 : 3]) translate([i * 9, -25, 0]) rotate([0, 0, 45]) cube([6, 6, 6 + i]);\n"
    "translate([25, 25, 0]) union() { sphere(6); translate([4, 0, 0]) sphere(6); }\n";

TEST(Fold2Jobs, ByteIdenticalStlAndOffForOneTwoAndFourThreads) {
  std::string stl[3], off[3];
  size_t tasks = 0;
  int jobs[3] = {1, 2, 4};
  for (int i = 0; i < 3; ++i) {
    FoldOptions o;
    o.jobs = jobs[i];
    Folded f = FoldScript(kIndependent, o);
    ASSERT_EQ(f.result.error, "");
    ASSERT_TRUE(CheckEdges(f.result.mesh).ClosedManifold());
    stl[i] = Encode(f.result.mesh, "x.stl");
    off[i] = Encode(f.result.mesh, "x.off");
    if (i == 0) tasks = f.result.stats.tasks;
    EXPECT_EQ(f.result.stats.tasks, tasks);
  }
  EXPECT_GT(tasks, 10u);
  EXPECT_FALSE(off[0].empty());
  for (int i = 1; i < 3; ++i) {
    EXPECT_TRUE(stl[i] == stl[0]) << "-j " << jobs[i] << " STL differs from -j 1";
    EXPECT_TRUE(off[i] == off[0]) << "-j " << jobs[i] << " OFF differs from -j 1";
  }
}

TEST(Fold2Jobs, ZeroMeansAllCoresAndGivesTheSameBytes) {
  FoldOptions one, all;
  one.jobs = 1, all.jobs = 0;
  Folded a = FoldScript(kIndependent, one), b = FoldScript(kIndependent, all);
  ASSERT_EQ(a.result.error, "");
  ASSERT_EQ(b.result.error, "");
  EXPECT_TRUE(Encode(a.result.mesh, "x.off") == Encode(b.result.mesh, "x.off"));
}

TEST(Fold2Progress, CalledOnTheCallingThreadUpToTheTaskCount) {
  for (int jobs : {1, 3}) {
    std::vector<std::pair<size_t, size_t>> calls;
    std::set<std::thread::id> threads;
    FoldOptions o;
    o.jobs = jobs;
    o.progress = [&](size_t done, size_t total) {
      calls.push_back({done, total});
      threads.insert(std::this_thread::get_id());
    };
    Folded f = FoldScript(kIndependent, o);
    ASSERT_EQ(f.result.error, "");
    ASSERT_FALSE(calls.empty());
    EXPECT_EQ(threads.size(), 1u);
    EXPECT_EQ(*threads.begin(), std::this_thread::get_id());
    for (size_t i = 0; i < calls.size(); ++i) {
      EXPECT_LE(calls[i].first, calls[i].second);
      EXPECT_EQ(calls[i].second, f.result.stats.tasks);
      if (i) {
        EXPECT_GE(calls[i].first, calls[i - 1].first);
      }
    }
    EXPECT_EQ(calls.back().first, f.result.stats.tasks);  // the last report: all done
  }
}

TEST(Fold2Errors, SameFirstErrorForEveryJobs) {
  // Two open tetrahedra in independent subtrees (one face missing, two faces missing): the
  // first in plan order is reported whatever finishes first.
  std::string script =
      "p = [[0,0,0],[4,0,0],[0,4,0],[0,0,4]];\n"
      "sphere(5, $fn = 16);\n"
      "translate([20, 0, 0]) difference() { cube(5); polyhedron(p, [[0,1,2],[0,3,1],[0,2,3]]); }\n"
      "translate([40, 0, 0]) polyhedron(p, [[0,1,2],[0,3,1]]);\n";
  for (int jobs : {1, 2, 4}) {
    FoldOptions o;
    o.jobs = jobs;
    Folded f = FoldScript(script, o);
    ASSERT_TRUE(f.evaluated);
    EXPECT_EQ(f.result.error, "geometry error: mesh is not closed (3 unmatched edges)");
  }
}

}  // namespace
}  // namespace bspcsg::cli

namespace bspcsg::cli {
namespace {

TEST(Fold2Warnings, CubeThinnerThanTheGridStepVanishesWithAWarningAtItsLine) {
  // The model spans 2e6, so the grid step is 2e6 / 2^26 rounded up to a power of two (0.0625):
  // the 0.001 cube snaps to nothing. Its line and column are reported once, for every -j.
  std::string script = "cube(1e6);\ntranslate([2e6, 0, 0]) cube(0.001);\n";
  for (int jobs : {1, 2}) {
    FoldOptions o;
    o.jobs = jobs;
    Folded f = FoldScript(script, o);
    ASSERT_TRUE(f.evaluated);
    ASSERT_TRUE(f.result.error.empty()) << f.result.error;
    EXPECT_DOUBLE_EQ(Volume(f.result.mesh), 1e18);
    ASSERT_EQ(f.result.warnings.size(), 1u);
    EXPECT_EQ(f.result.warnings[0].first.line, 2u);
    EXPECT_EQ(f.result.warnings[0].first.col, 24u);
    EXPECT_NE(f.result.warnings[0].second.find("vanishes"), std::string::npos);
    EXPECT_NE(f.result.warnings[0].second.find("0.0625"), std::string::npos);
  }
}

TEST(Fold2Warnings, RepeatedInstancesOfOneVanishingNodeWarnOnce) {
  std::string script = "cube(1e6);\nfor (x = [0 : 3]) translate([2e6 + x, 0, 0]) cube(0.001);\n";
  Folded f = FoldScript(script);
  ASSERT_TRUE(f.evaluated);
  EXPECT_EQ(f.result.warnings.size(), 1u);
}

TEST(Fold2Warnings, NoWarningWhenEveryLeafSurvives) {
  Folded f = FoldScript("cube(10);\ntranslate([20, 0, 0]) cube(0.001);\n");
  ASSERT_TRUE(f.evaluated);
  EXPECT_TRUE(f.result.warnings.empty());
  EXPECT_EQ(f.result.mesh.triangles.size(), 24u);  // both boxes
  EXPECT_NEAR(Volume(f.result.mesh), 1000 + 1e-9, 1e-10);
}

}  // namespace
}  // namespace bspcsg::cli

namespace bspcsg::cli {
namespace {
// The model's top-level union of many parts is one n-ary boolean (Kernel::BooleanN: each part's
// boundary clipped against the others', no merge): the same solid as the binary fold of the
// union as an operand (here minus a small cube inside it, same bounds so the same grid), with
// one copy of the face two equal cubes share, the same bytes for every -j.
TEST(Fold2Nary, TopLevelUnionOfManyPartsIsTheSameSolidAsTheBinaryFold) {
  const std::string parts =
      "for (i = [0:6]) rotate([0, 0, i * 360 / 7]) translate([1, 0, 0]) sphere(0.6, $fn = 20);\n"
      "cube([1, 1, 1]); cube([1, 1, 1]); translate([1, 0, 0]) cube([1, 1, 1]);\n";
  const std::string minus =
      "difference() { union() {\n" + parts + "} translate([1, 0.25, 0.25]) cube(0.125); }\n";
  FoldOptions o;
  o.treeSizes = true;  // the n-ary result's tree, merged on demand, as well
  Folded n = FoldScript(parts, o), b = FoldScript(minus, o);
  ASSERT_EQ(n.result.error, "");
  ASSERT_EQ(b.result.error, "");
  ASSERT_TRUE(CheckEdges(n.result.mesh).ClosedManifold());
  ASSERT_TRUE(CheckEdges(b.result.mesh).ClosedManifold());
  EXPECT_EQ(n.result.stats.naryParts, 3u);  // the loop's union, the cube (twice: one), the other
  EXPECT_EQ(b.result.stats.naryParts, 0u);
  EXPECT_EQ(n.result.stats.gridStep, b.result.stats.gridStep);
  EXPECT_NEAR(Volume(n.result.mesh) - Volume(b.result.mesh), 0.125 * 0.125 * 0.125, 1e-12);
  EXPECT_GT(n.result.stats.sizes.collapsedSize, 100u);
  for (int jobs : {1, 2}) {
    FoldOptions oj;
    oj.jobs = jobs;
    Folded j = FoldScript(parts, oj);
    EXPECT_EQ(Encode(j.result.mesh, "x.off"), Encode(n.result.mesh, "x.off")) << jobs;
  }
}

// More parts than Kernel::kMaxNaryOperands (BooleanN pairs every two boxes) take the balanced
// binary fold; up to it, the n-ary one. A row of overlapping unit cubes, 0.5 apart.
TEST(Fold2Nary, MorePartsThanTheLimitTakeTheBinaryFold) {
  for (size_t count : {Kernel::kMaxNaryOperands, Kernel::kMaxNaryOperands + 1}) {
    SCOPED_TRACE(count);
    Folded f = FoldScript("for (i = [0:" + std::to_string(count - 1) +
                          "]) translate([i * 0.5, 0, 0]) cube(1);\n");
    ASSERT_EQ(f.result.error, "");
    ASSERT_TRUE(CheckEdges(f.result.mesh).ClosedManifold());
    EXPECT_NEAR(Volume(f.result.mesh), 0.5 * double(count - 1) + 1, 1e-9);
    EXPECT_EQ(f.result.stats.naryParts, count <= Kernel::kMaxNaryOperands ? count : 0u);
  }
}
// The last boolean's operands are meshes built in two tasks' kernels; one moves into the other's
// kernel as its faces only, so both trees are built on demand, inside the operands' overlap
// (KernelStats::lazyTrees), not whole. The same solid as with whole trees (treeSizes merges them).
TEST(Fold2Lazy, ImportedMeshOperandOfTheLastBooleanIsNotBuiltWhole) {
  const std::string s =
      "rotate_extrude($fn = 24) polygon([[0, 0], [3, 0], [3, 1], [1, 2], [1, 4], [0, 4]]);\n"
      "translate([0, 0, 4.5]) sphere(1.5, $fn = 24);\n";
  Folded lazy = FoldScript(s);
  FoldOptions o;
  o.treeSizes = true;
  Folded whole = FoldScript(s, o);
  ASSERT_EQ(lazy.result.error, "");
  ASSERT_EQ(whole.result.error, "");
  ASSERT_TRUE(CheckEdges(lazy.result.mesh).ClosedManifold());
  EXPECT_EQ(lazy.result.stats.leaves, 2u);
  EXPECT_EQ(lazy.result.stats.kernel.lazyTrees, 2u);
  EXPECT_NEAR(Volume(lazy.result.mesh), Volume(whole.result.mesh), 1e-9);
  EXPECT_GT(Volume(lazy.result.mesh), 30.0);
}
}  // namespace
}  // namespace bspcsg::cli
