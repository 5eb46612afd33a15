// tests/bench/naylor_test.cpp — the Naylor et al. 1990 baseline merge (bench/naylor.h) against
// Alg. 2 (kernel::MergeTrees) and against the exact membership of the operands: random boxes
// and octahedra combined by random chains of operations (also with Alg. 1 off throughout, as
// Table 1 counts a repeated operation), plus coplanar and checkerboard cases.
#include "naylor.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "bench_core.h"

using namespace bspcsg;
using namespace bspcsg::bench;
using kernel::NodeId;
using kernel::OpTable;

namespace {

PolyMesh OctaMesh(Vec3 c, Vec3 r) {
  PolyMesh m;
  m.vertices = {{c[0] + r[0], c[1], c[2]}, {c[0] - r[0], c[1], c[2]}, {c[0], c[1] + r[1], c[2]},
                {c[0], c[1] - r[1], c[2]}, {c[0], c[1], c[2] + r[2]}, {c[0], c[1], c[2] - r[2]}};
  m.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
             {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

// 1 inside, 0 outside, -1 on a boundary (not compared).
int Member(const kernel::Core& core, NodeId root, const kernel::GridPoint& g) {
  Membership m = ClassifyGrid(core, root, g);
  return m == Membership::kInside ? 1 : m == Membership::kOutside ? 0 : -1;
}

// A tree with Alg. 1 off, collapsed into the kernel's arena (the same set), so that membership
// is read by the kernel's exact point classification.
NodeId Collapsed(kernel::Core& core, const PlainTrees& t, NodeId n) {
  if (kernel::IsLeaf(n)) return n;
  const kernel::Node N = t.Get(n);
  return core.nodes.MakeNode(N.plane << 1, Collapsed(core, t, N.below),
                             Collapsed(core, t, N.above));
}

// Random points in the unit box, a quarter of them with a coordinate on a shape's grid value
// (so they lie on face planes: the degenerate positions).
std::vector<kernel::GridPoint> Points(const BenchCore& c, const std::vector<PolyMesh>& shapes,
                                      std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> u(-1.1, 1.1);
  std::vector<kernel::GridPoint> pts;
  for (int i = 0; i < count; ++i) {
    Vec3 p = {u(rng), u(rng), u(rng)};
    if (i % 4 == 0) {
      const PolyMesh& s = shapes[rng() % shapes.size()];
      const Vec3& v = s.vertices[rng() % s.vertices.size()];
      int k = int(rng() % 3);
      p[k] = v[k];
    }
    pts.push_back(c.ToGrid(p));
  }
  return pts;
}

struct Case {
  int compared = 0;
};

// Folds shapes[0] op1 shapes[1] op2 ... with both merges; checks every intermediate result.
void CheckChain(const std::vector<PolyMesh>& shapes, const std::vector<Op>& ops, uint64_t seed,
                Case* stats) {
  Box box;
  for (const auto& s : shapes)
    for (const auto& v : s.vertices) box.Extend(v);
  box.Extend(Vec3{-1.2, -1.2, -1.2});
  box.Extend(Vec3{1.2, 1.2, 1.2});
  BenchCore c(box);
  std::vector<NodeId> leaves;
  for (const auto& s : shapes) leaves.push_back(c.Build(s, Heuristic::kBalanced, uint32_t(seed)));
  std::mt19937_64 rng(seed);
  std::vector<kernel::GridPoint> pts = Points(c, shapes, rng, 600);
  // Reference membership of the chain: per point, folded from the operands' own trees.
  std::vector<int> ref(pts.size());
  for (size_t i = 0; i < pts.size(); ++i) ref[i] = Member(c.Core(), leaves[0], pts[i]);
  NodeId naylor = leaves[0], alg2 = leaves[0];
  // The same chain with Alg. 1 off in every operation (Table 1's "No Collapse" of a repeated
  // operation): each uncollapsed result is the next operand.
  PlainTrees plainTrees;
  NodeId plain = plainTrees.Expand(c.Core().nodes, leaves[0]);
  for (size_t k = 0; k < ops.size(); ++k) {
    OpTable t = kernel::TableOf(ops[k]);
    NodeId b = leaves[k + 1];
    NaylorStats st;
    naylor = NaylorMerge(c.Core(), naylor, b, t, &st);
    alg2 = kernel::MergeTrees(c.Core(), alg2, b, t, nullptr);
    plain = NaylorMergePlain(c.Core(), plainTrees, plain, plainTrees.Expand(c.Core().nodes, b), t);
    EXPECT_GE(st.uncollapsedSize, double(TreeSizes(c.Core(), naylor).collapsedSize) - 2);
    // One operation: its uncollapsed size is the baseline's count over the collapsed inputs;
    // later ones start from a bigger (uncollapsed) operand.
    if (k == 0)
      EXPECT_EQ(plainTrees.Size(plain), st.uncollapsedSize);
    else
      EXPECT_GE(plainTrees.Size(plain), st.uncollapsedSize);
    // The exact baseline never keeps more distinct nodes than Alg. 2 (which may keep regions
    // it cannot certify empty).
    EXPECT_LE(TreeSizes(c.Core(), naylor).collapsedSize, TreeSizes(c.Core(), alg2).collapsedSize);
    const NodeId plainAsTree = Collapsed(c.Core(), plainTrees, plain);
    for (size_t i = 0; i < pts.size(); ++i) {
      int mb = Member(c.Core(), b, pts[i]);
      if (ref[i] < 0 || mb < 0) {
        ref[i] = -1;  // on some operand's boundary: the set op does not fix the point
        continue;
      }
      ref[i] = kernel::Apply(t, NodeId(ref[i]), NodeId(mb));
      int mn = Member(c.Core(), naylor, pts[i]), ma = Member(c.Core(), alg2, pts[i]);
      ASSERT_EQ(mn, ref[i]) << "baseline, step " << k << ", point " << i;
      ASSERT_EQ(Member(c.Core(), plainAsTree, pts[i]), ref[i])
          << "Alg. 1 off, step " << k << ", point " << i;
      ASSERT_EQ(ma, ref[i]) << "Alg. 2, step " << k << ", point " << i;
      ++stats->compared;
    }
  }
}

TEST(BenchNaylor, RandomBoxesAndOctahedraMatchAlg2AndOperands) {
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> pos(-0.7, 0.7), size(0.15, 0.6);
  const Op kOps[] = {Op::kUnion, Op::kIntersection, Op::kDifference, Op::kXor};
  Case stats;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<PolyMesh> shapes;
    std::vector<Op> ops;
    const int n = 2 + int(rng() % 4);  // chains of 1-4 operations
    for (int i = 0; i < n; ++i) {
      Vec3 c = {pos(rng), pos(rng), pos(rng)}, r = {size(rng), size(rng), size(rng)};
      if (rng() % 2)
        shapes.push_back(BoxMesh({c[0] - r[0], c[1] - r[1], c[2] - r[2]},
                                 {c[0] + r[0], c[1] + r[1], c[2] + r[2]}));
      else
        shapes.push_back(OctaMesh(c, r));
      if (i) ops.push_back(kOps[rng() % 4]);
    }
    CheckChain(shapes, ops, 1000 + trial, &stats);
  }
  EXPECT_GT(stats.compared, 40 * 300);  // most points are off every boundary
}

// Boxes sharing face planes exactly (the coplanar cases the region test must get right).
TEST(BenchNaylor, CoplanarBoxesMatch) {
  std::vector<PolyMesh> shapes = {BoxMesh({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}),
                                  BoxMesh({0.5, -0.5, -0.5}, {1.0, 0.5, 0.5}),    // touching face
                                  BoxMesh({-0.5, -0.5, -0.5}, {0.25, 0.5, 0.5}),  // shared faces
                                  BoxMesh({-0.25, -0.25, 0.5}, {0.25, 0.25, 0.9})};
  Case stats;
  CheckChain(shapes, {Op::kUnion, Op::kDifference, Op::kUnion}, 7, &stats);
  CheckChain(shapes, {Op::kXor, Op::kIntersection, Op::kXor}, 8, &stats);
  EXPECT_GT(stats.compared, 1000);
}

// The paper's checkerboard: the baseline and Alg. 2 build the same tree, with the exact size.
TEST(BenchNaylor, CheckerboardSameTreeAsAlg2) {
  const int n = 5;
  Box box;
  box.Extend(Vec3{-1.2, -1.2, -1.2});
  box.Extend(Vec3{1.2, 1.2, 1.2});
  BenchCore c(box);
  NodeId h = kernel::kOut, v = kernel::kOut;
  const OpTable u = kernel::TableOf(Op::kUnion);
  for (int i = 0; i < n; ++i) {
    double z = -1 + 2.0 * (i + 0.25) / n, x = -1 + 2.0 * (i + 0.5) / n;
    h = kernel::MergeTrees(
        c.Core(), h, c.Build(BoxMesh({-1, -1, z}, {1, 1, z + 1.0 / n}), Heuristic::kFewestSplits),
        u, nullptr);
    v = kernel::MergeTrees(
        c.Core(), v,
        c.Build(BoxMesh({x, -0.9, -1.1}, {x + 1.0 / n, 0.9, 1.1}), Heuristic::kFewestSplits), u,
        nullptr);
  }
  const OpTable inter = kernel::TableOf(Op::kIntersection);
  NaylorStats st;
  NodeId a = NaylorMerge(c.Core(), h, v, inter, &st);
  NodeId b = kernel::MergeTrees(c.Core(), h, v, inter, nullptr);
  EXPECT_EQ(a, b);  // one hash-consed arena: equal trees are equal ids
  // n x n cells: every point at a cell centre is inside, between slabs outside.
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double z = -1 + 2.0 * (i + 0.25) / n + 0.5 / n, x = -1 + 2.0 * (j + 0.5) / n + 0.5 / n;
      EXPECT_EQ(ClassifyGrid(c.Core(), a, c.ToGrid({x, 0.0, z})), Membership::kInside);
      EXPECT_EQ(ClassifyGrid(c.Core(), a, c.ToGrid({x, 0.95, z})), Membership::kOutside);
      EXPECT_EQ(ClassifyGrid(c.Core(), a, c.ToGrid({x - 0.75 / n, 0.0, z})), Membership::kOutside);
    }
  EXPECT_GT(st.oneSided, 0u);  // the baseline pruned cells by clipping
}

}  // namespace
