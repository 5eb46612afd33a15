// Booleans of boxes: exact analytic volumes, closed manifold output, membership.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "bspcsg/kernel.h"
#include "shapes.h"

using namespace bspcsg;
using namespace bspcsg::testing;

namespace {
struct Pair {
  std::unique_ptr<Kernel> k;
  Solid a, b;
};
Pair MakePair(const PolyMesh& ma, const PolyMesh& mb) {
  Box box = BoundsOf({&ma, &mb});
  Pair p{std::make_unique<Kernel>(box), {}, {}};
  std::string msg;
  EXPECT_EQ(p.k->FromMesh(ma, 0, &p.a, &msg), Status::kOk) << msg;
  EXPECT_EQ(p.k->FromMesh(mb, 1, &p.b, &msg), Status::kOk) << msg;
  return p;
}
}  // namespace

TEST(Boolean, SingleBoxRoundTrip) {
  PolyMesh m = BoxMesh({0, 0, 0}, {1, 2, 3});
  Kernel k(BoundsOf({&m}));
  Solid s;
  std::string msg;
  ASSERT_EQ(k.FromMesh(m, 0, &s, &msg), Status::kOk) << msg;
  TriMesh t = k.ToMesh(s);
  ExpectClosedManifold(t);
  EXPECT_DOUBLE_EQ(SignedVolume(t), 6.0);
  EXPECT_EQ(k.Classify(s, {0.5, 0.5, 0.5}), Membership::kInside);
  EXPECT_EQ(k.Classify(s, {1.5, 0.5, 0.5}), Membership::kOutside);
  EXPECT_EQ(k.Classify(s, {1.0, 0.5, 0.5}), Membership::kOnBoundary);
}

TEST(Boolean, OverlappingBoxesAllOps) {
  Vec3 alo{0, 0, 0}, ahi{2, 2, 2}, blo{1, 1, 1}, bhi{3, 3, 3};
  Pair p = MakePair(BoxMesh(alo, ahi), BoxMesh(blo, bhi));
  const double va = 8, vb = 8, vi = 1;
  struct Case {
    Op op;
    double volume;
  } cases[] = {{Op::kUnion, va + vb - vi}, {Op::kIntersection, vi}, {Op::kDifference, va - vi},
               {Op::kXor, va + vb - 2 * vi}};
  for (const Case& c : cases) {
    Solid r = p.k->Boolean(c.op, p.a, p.b);
    TriMesh t = p.k->ToMesh(r);
    SCOPED_TRACE(int(c.op));
    ExpectClosedManifold(t);  // xor touches itself along two edges: sheets are kept apart
    EXPECT_DOUBLE_EQ(SignedVolume(t), c.volume);
  }
}

TEST(Boolean, CoplanarSameOrientationFacesUnion) {
  // Two boxes side by side sharing the face x = 1, and coplanar top/bottom faces.
  Pair p = MakePair(BoxMesh({0, 0, 0}, {1, 1, 1}), BoxMesh({1, 0, 0}, {2, 1, 1}));
  Solid r = p.k->Boolean(Op::kUnion, p.a, p.b);
  TriMesh t = p.k->ToMesh(r);
  ExpectClosedManifold(t);
  EXPECT_DOUBLE_EQ(SignedVolume(t), 2.0);
  EXPECT_EQ(p.k->Classify(r, {1.0, 0.5, 0.5}), Membership::kInside);
}

TEST(Boolean, IdenticalSolidsAllOps) {
  PolyMesh m = BoxMesh({0, 0, 0}, {1, 1, 1});
  Pair p = MakePair(m, m);
  EXPECT_DOUBLE_EQ(SignedVolume(p.k->ToMesh(p.k->Boolean(Op::kUnion, p.a, p.b))), 1.0);
  EXPECT_DOUBLE_EQ(SignedVolume(p.k->ToMesh(p.k->Boolean(Op::kIntersection, p.a, p.b))), 1.0);
  TriMesh d = p.k->ToMesh(p.k->Boolean(Op::kDifference, p.a, p.b));
  EXPECT_EQ(d.triangles.size(), 0u);
  Solid self = p.k->Boolean(Op::kDifference, p.a, p.a);
  EXPECT_TRUE(self.IsEmpty());
  EXPECT_EQ(p.k->ToMesh(p.k->Boolean(Op::kXor, p.a, p.b)).triangles.size(), 0u);
}

TEST(Boolean, SubtractFlushFaceLeavesNoSliver) {
  // B's face coincides with A's face (x = 2): difference must not leave a zero-thick skin.
  Pair p = MakePair(BoxMesh({0, 0, 0}, {2, 2, 2}), BoxMesh({1, -1, -1}, {2, 3, 3}));
  TriMesh t = p.k->ToMesh(p.k->Boolean(Op::kDifference, p.a, p.b));
  ExpectClosedManifold(t);
  EXPECT_DOUBLE_EQ(SignedVolume(t), 4.0);
}

TEST(Boolean, TJunctionsAreRemoved) {
  // A small box on top of a big one: the big top face meets the small box's edges.
  Pair p = MakePair(BoxMesh({0, 0, 0}, {4, 4, 1}), BoxMesh({1, 1, 1}, {2, 2, 2}));
  TriMesh t = p.k->ToMesh(p.k->Boolean(Op::kUnion, p.a, p.b));
  ExpectClosedManifold(t);
  EXPECT_DOUBLE_EQ(SignedVolume(t), 17.0);
}

TEST(Boolean, OctahedronMinusBoxMaterials) {
  Pair p = MakePair(OctaMesh({0, 0, 0}, {2, 2, 2}), BoxMesh({0, 0, 0}, {3, 3, 3}));
  Solid r = p.k->Boolean(Op::kDifference, p.a, p.b);
  TriMesh t = p.k->ToMesh(r);
  ExpectClosedManifold(t);
  // Octahedron volume 4/3 r^3 = 32/3; one octant removed.
  EXPECT_NEAR(SignedVolume(t), 32.0 / 3.0 * 7.0 / 8.0, 1e-12);
  bool sawA = false, sawB = false;
  for (uint32_t m : t.triangleMaterial) (m == 0 ? sawA : sawB) = true;
  EXPECT_TRUE(sawA && sawB);
}

TEST(CellVolume, MatchesMeshVolumeForBoxesAndOctahedra) {
  Pair p = MakePair(OctaMesh({1, 1, 1}, {1.5, 1.0, 2.0}), BoxMesh({0.5, 0.5, 0.5}, {3, 3, 3}));
  for (Op op : {Op::kUnion, Op::kIntersection, Op::kDifference, Op::kXor}) {
    Solid r = p.k->Boolean(op, p.a, p.b);
    double mesh = SignedVolume(p.k->ToMesh(r));
    double cells = p.k->CellVolume(r);
    EXPECT_NEAR(mesh, cells, 1e-9 * std::max(1.0, std::fabs(mesh))) << int(op);
  }
  EXPECT_NEAR(p.k->CellVolume(p.a), 4.0 / 3.0 * 1.5 * 1.0 * 2.0, 1e-9);
}

TEST(Sheets, CubesSharingAnEdgeStayManifold) {
  Pair p = MakePair(BoxMesh({0, 0, 0}, {1, 1, 1}), BoxMesh({1, 1, 0}, {2, 2, 1}));
  TriMesh t = p.k->ToMesh(p.k->Boolean(Op::kUnion, p.a, p.b));
  ExpectClosedManifold(t);
  EXPECT_DOUBLE_EQ(SignedVolume(t), 2.0);
  // The shared edge x = y = 1 has two copies of each end vertex.
  int atCorner = 0;
  for (const Vec3& v : t.vertices) atCorner += v[0] == 1 && v[1] == 1 && v[2] == 0;
  EXPECT_EQ(atCorner, 2);
}

TEST(Sheets, CubesSharingAVertexStayManifold) {
  Pair p = MakePair(BoxMesh({0, 0, 0}, {1, 1, 1}), BoxMesh({1, 1, 1}, {2, 2, 2}));
  TriMesh t = p.k->ToMesh(p.k->Boolean(Op::kUnion, p.a, p.b));
  ExpectClosedManifold(t);
  EXPECT_DOUBLE_EQ(SignedVolume(t), 2.0);
}

TEST(Boolean, ImportFromOtherKernelKeepsSetAndBoundary) {
  // A union built in one kernel, imported into another made with the same bounds, then
  // combined there: same volumes and membership as building everything in one kernel.
  PolyMesh ma = BoxMesh({0, 0, 0}, {2, 2, 2}), mb = OctaMesh({2, 1, 1}, {1.5, 0.75, 0.75});
  PolyMesh mc = BoxMesh({1, 1, -1}, {3, 1.5, 3});
  Box box = BoundsOf({&ma, &mb, &mc});
  Kernel side(box), main(box);
  Solid a, b, c, cMain;
  std::string msg;
  ASSERT_EQ(side.FromMesh(ma, 0, &a, &msg), Status::kOk);
  ASSERT_EQ(side.FromMesh(mb, 1, &b, &msg), Status::kOk);
  ASSERT_EQ(main.FromMesh(mc, 2, &cMain, &msg), Status::kOk);
  Solid ab = side.Boolean(Op::kUnion, a, b);
  Solid imported;
  ASSERT_TRUE(main.Import(side, ab, &imported));
  EXPECT_EQ(main.Sizes(imported).collapsedSize, side.Sizes(ab).collapsedSize);
  Solid r = main.Boolean(Op::kDifference, imported, cMain);
  TriMesh t = main.ToMesh(r);
  ExpectClosedManifold(t);
  // The reference: all in one kernel.
  Kernel one(box);
  Solid a1, b1, c1;
  ASSERT_EQ(one.FromMesh(ma, 0, &a1, &msg), Status::kOk);
  ASSERT_EQ(one.FromMesh(mb, 1, &b1, &msg), Status::kOk);
  ASSERT_EQ(one.FromMesh(mc, 2, &c1, &msg), Status::kOk);
  Solid r1 = one.Boolean(Op::kDifference, one.Boolean(Op::kUnion, a1, b1), c1);
  TriMesh t1 = one.ToMesh(r1);
  EXPECT_NEAR(SignedVolume(t), SignedVolume(t1), 1e-12);
  EXPECT_EQ(t.triangles.size(), t1.triangles.size());
  EXPECT_GT(SignedVolume(t), 7.0);
  for (double x = -0.25; x < 3.6; x += 0.37)
    for (double y = -0.2; y < 2.3; y += 0.29)
      for (double z = -1.1; z < 3.2; z += 0.41)
        ASSERT_EQ(main.Classify(r, {x, y, z}), one.Classify(r1, {x, y, z})) << x << " " << y << " " << z;
  // A kernel with other bounds has another grid: refused.
  Box far = box;
  far.Extend(Vec3{1000, 0, 0});
  Kernel other(far);
  Solid dummy;
  EXPECT_FALSE(other.Import(side, ab, &dummy));
}

namespace {
PolyMesh MapMesh(PolyMesh m, const std::array<int, 3>& axis, const std::array<int, 3>& sign,
                 Vec3 t) {
  for (Vec3& v : m.vertices) {
    Vec3 x = v;
    for (int i = 0; i < 3; ++i) v[i] = sign[i] * x[axis[i]] + t[i];
  }
  int parity = (axis[0] > axis[1]) + (axis[0] > axis[2]) + (axis[1] > axis[2]);
  if (sign[0] * sign[1] * sign[2] * (parity % 2 ? -1 : 1) < 0)
    for (auto& f : m.faces) std::reverse(f.begin(), f.end());  // keep faces outward
  return m;
}
}  // namespace

TEST(Boolean, TransformByGridVectorMirrorAndRotationEqualsRebuild) {
  // (box − octahedron) mapped by translations, a mirror and a 90-degree turn, compared with the
  // same solid rebuilt from the mapped meshes: same volume, same membership everywhere sampled.
  PolyMesh ma = BoxMesh({0, 0, 0}, {2, 1.5, 1}), mb = OctaMesh({2, 1, 1}, {1.5, 0.75, 0.75});
  struct Case {
    std::array<int, 3> axis, sign;
    Vec3 t;
  } cases[] = {{{0, 1, 2}, {1, 1, 1}, {0.5, -0.25, 1}},
               {{0, 1, 2}, {-1, 1, 1}, {3, 0, 0}},
               {{1, 0, 2}, {-1, 1, 1}, {0, 2, -1}},
               {{2, 0, 1}, {1, -1, -1}, {1, 1, 1}}};
  for (const Case& c : cases) {
    PolyMesh ta = MapMesh(ma, c.axis, c.sign, c.t), tb = MapMesh(mb, c.axis, c.sign, c.t);
    Box box = BoundsOf({&ma, &mb, &ta, &tb});
    Kernel k(box);
    Solid a, b, a2, b2;
    std::string msg;
    ASSERT_EQ(k.FromMesh(ma, 0, &a, &msg), Status::kOk);
    ASSERT_EQ(k.FromMesh(mb, 1, &b, &msg), Status::kOk);
    ASSERT_EQ(k.FromMesh(ta, 0, &a2, &msg), Status::kOk);
    ASSERT_EQ(k.FromMesh(tb, 1, &b2, &msg), Status::kOk);
    Solid r = k.Boolean(Op::kDifference, a, b);
    Solid rebuilt = k.Boolean(Op::kDifference, a2, b2);
    std::array<int64_t, 3> off = k.ToGrid(c.t);
    Solid mapped;
    ASSERT_TRUE(k.Transform(r, c.axis, c.sign, off, &mapped));
    TriMesh tm = k.ToMesh(mapped), tr = k.ToMesh(rebuilt);
    ExpectClosedManifold(tm);
    EXPECT_NEAR(SignedVolume(tm), SignedVolume(tr), 1e-12);
    EXPECT_GT(SignedVolume(tm), 2.0);
    // Unioned with its rebuild it is unchanged; the xor of the two is empty.
    EXPECT_NEAR(SignedVolume(k.ToMesh(k.Boolean(Op::kUnion, mapped, rebuilt))), SignedVolume(tr),
                1e-12);
    EXPECT_TRUE(k.ToMesh(k.Boolean(Op::kXor, mapped, rebuilt)).triangles.empty());
    for (double x = -3.1; x < 5; x += 0.43)
      for (double y = -1.2; y < 4; y += 0.37)
        for (double z = -2.3; z < 4; z += 0.41)
          ASSERT_EQ(k.Classify(mapped, {x, y, z}), k.Classify(rebuilt, {x, y, z}))
              << x << " " << y << " " << z;
  }
}

TEST(Boolean, TransformOutOfGridRefused) {
  PolyMesh m = BoxMesh({0, 0, 0}, {1, 1, 1});
  Kernel k(BoundsOf({&m}));
  Solid s, out;
  std::string msg;
  ASSERT_EQ(k.FromMesh(m, 0, &s, &msg), Status::kOk);
  EXPECT_FALSE(k.Transform(s, {0, 1, 2}, {1, 1, 1}, {int64_t(1) << 30, 0, 0}, &out));
  EXPECT_FALSE(k.Transform(s, {0, 0, 2}, {1, 1, 1}, {0, 0, 0}, &out));  // not a permutation
}

namespace {
// OpenSCAD's sphere tessellation, fan-triangulated as bench/peers/peers.py writes it: `rings` =
// (segs + 1) / 2 rings at polar angles (i + 0.5) / rings * 180 degrees.
PolyMesh ScadSphere(Vec3 c, double r, int segs) {
  PolyMesh m;
  int rings = (segs + 1) / 2;
  for (int i = 0; i < rings; ++i) {
    double phi = M_PI * (i + 0.5) / rings, rr = r * std::sin(phi), z = r * std::cos(phi);
    for (int j = 0; j < segs; ++j) {
      double t = 2 * M_PI * j / segs;
      m.vertices.push_back({c[0] + rr * std::cos(t), c[1] + rr * std::sin(t), c[2] + z});
    }
  }
  std::vector<uint32_t> cap;
  for (int j = 0; j < segs; ++j) cap.push_back(uint32_t(j));
  m.faces.push_back(cap);
  for (int i = 0; i + 1 < rings; ++i)
    for (int j = 0; j < segs; ++j) {
      uint32_t a = uint32_t(i * segs), b = uint32_t((i + 1) * segs), k = uint32_t((j + 1) % segs);
      m.faces.push_back({a + j, b + j, b + k, a + k});
    }
  cap.clear();
  for (int j = segs - 1; j >= 0; --j) cap.push_back(uint32_t((rings - 1) * segs + j));
  m.faces.push_back(cap);
  std::vector<std::vector<uint32_t>> fan;
  for (const auto& f : m.faces)
    for (size_t i = 1; i + 1 < f.size(); ++i) fan.push_back({f[0], f[i], f[i + 1]});
  m.faces.swap(fan);
  return m;
}
}  // namespace

TEST(Boolean, TJunctionVertexSubGridBeyondEdgeEnd) {
  // Two 48-segment spheres of the peers benchmark (#5 and #6 of the ring of 20). One face of
  // the second sphere gets a corner fragment whose vertices are 4e-11 apart (1/1000 of a grid
  // step): a vertex on the edge's line just beyond its end must not be inserted into it. An
  // insertion decided by float positions made a folded double sliver (a non-manifold edge).
  auto at = [](int i) {
    double a = 2 * M_PI * i / 20;
    return Vec3{std::cos(a), std::sin(a), 0.15 * std::sin(3 * a)};
  };
  PolyMesh ma = ScadSphere(at(5), 0.45, 48), mb = ScadSphere(at(6), 0.45, 48);
  Pair p = MakePair(ma, mb);
  Solid u = p.k->Boolean(Op::kUnion, p.a, p.b);
  TriMesh t = p.k->ToMesh(u);
  ExpectClosedManifold(t);
  EXPECT_NEAR(SignedVolume(t), p.k->CellVolume(u), 1e-8);
  EXPECT_NEAR(SignedVolume(t), 0.5724941, 1e-6);  // manifold3d on the same two meshes
}

namespace {
// The lattice sample (a 48-segment sphere ∩ 12 bars) written as doubles and read back into a
// fresh kernel. Its sub-grid cap slivers (an apex a fraction of a grid step from the long
// edge's line) fold when snapped.
struct Reimported {
  double meshVolume = 0;
  std::unique_ptr<Kernel> k;
  Solid r;
};
Reimported ReimportLattice() {
  std::vector<PolyMesh> in = {ScadSphere({0, 0, 0}, 20, 48)};
  for (double i = -20; i <= 20; i += 8) {
    in.push_back(BoxMesh({i - 1.5, -25, -25}, {i + 1.5, 25, 25}));
    in.push_back(BoxMesh({-25, i - 1.5, -25}, {25, i + 1.5, 25}));
  }
  std::vector<const PolyMesh*> ptrs;
  for (auto& m : in) ptrs.push_back(&m);
  Kernel k(BoundsOf(ptrs));
  std::vector<Solid> s(in.size());
  std::string msg;
  for (size_t i = 0; i < in.size(); ++i) EXPECT_EQ(k.FromMesh(in[i], 0, &s[i], &msg), Status::kOk);
  Solid bars = s[1];
  for (size_t i = 2; i < s.size(); ++i) bars = k.Boolean(Op::kUnion, bars, s[i]);
  TriMesh t = k.ToMesh(k.Boolean(Op::kIntersection, s[0], bars));
  ExpectClosedManifold(t);
  Reimported out;
  out.meshVolume = SignedVolume(t);
  PolyMesh back = AsPolyMesh(t);
  out.k = std::make_unique<Kernel>(BoundsOf({&back}));
  EXPECT_EQ(out.k->FromMesh(back, 0, &out.r, &msg), Status::kOk) << msg;
  return out;
}
}  // namespace

TEST(Boolean, ReimportOfCurvedResultWithCapSliversKeepsBoundary) {
  // Repair must flip folded caps into their neighbours; collapsing their shortest edge (several
  // grid units long) moved vertices far: the boundary gained ~2.8 of volume.
  Reimported re = ReimportLattice();
  TriMesh t2 = re.k->ToMesh(re.k->Boolean(Op::kUnion, re.r, re.r));
  ExpectClosedManifold(t2);
  EXPECT_NEAR(SignedVolume(t2), re.meshVolume, 1e-7 * re.meshVolume);
  EXPECT_NEAR(re.meshVolume, 19903.5186, 1e-3);  // Manifold's volume of the same model
}

// CellVolume clips cells in doubles; the tree of the re-imported lattice has sliver cells that
// float clipping mangled (IN + OUT added up to 63,983 of the box's 64,000, 3% high). Sides the
// region test certifies empty are no longer clipped, and a plane already on the path does not
// cut the cell again: the oracle now reads the boundary's volume.
TEST(Boolean, ReimportOfCurvedResultCellVolumeMatchesBoundary) {
  Reimported re = ReimportLattice();
  EXPECT_NEAR(re.k->CellVolume(re.r), re.meshVolume, 1e-7 * re.meshVolume);
}

namespace {
// Builds m (whose faces do not bound the tree built from them) in a fresh kernel: the kernel
// must take the tree's own boundary, closed.
struct TreeSolid {
  std::unique_ptr<Kernel> k;
  Solid s;
  double volume = 0;
};
TreeSolid BuildTakingTreeBoundary(const PolyMesh& m) {
  TreeSolid r{std::make_unique<Kernel>(BoundsOf({&m})), {}, 0};
  std::string msg;
  EXPECT_EQ(r.k->FromMesh(m, 0, &r.s, &msg), Status::kOk) << msg;
  TriMesh t = r.k->ToMesh(r.s);  // builds the tree (a clean mesh's is built on first use)
  EXPECT_EQ(r.k->Stats().boundaryFallbacks, 1u);
  ExpectClosedManifold(t);
  r.volume = SignedVolume(t);
  return r;
}
}  // namespace

TEST(Boolean, SelfIntersectingInputBecomesTheTreesSolid) {
  // One mesh made of two overlapping boxes: its faces are not the boundary of any solid. The
  // kernel keeps the BSP built from them, its cells labelled by where the faces wind around
  // (positively: the union, as a slicer reads such a file), and takes that tree's own boundary,
  // so the output is closed, matches membership, and booleans with it stay consistent. (Before
  // the winding-number labels, the cells' last faces decided: some set between the overlap and
  // the union.)
  const PolyMesh m = Joined(BoxMesh({0, 0, 0}, {2, 2, 2}), BoxMesh({1, 1, 1}, {3, 3, 3}));
  TreeSolid ts = BuildTakingTreeBoundary(m);
  Kernel& k = *ts.k;
  const Solid& s = ts.s;
  std::string msg;
  const double v = ts.volume;
  const TriMesh t = k.ToMesh(s);
  EXPECT_DOUBLE_EQ(v, k.CellVolume(s));
  EXPECT_DOUBLE_EQ(v, 15.0);                                       // the union
  EXPECT_EQ(k.Classify(s, {0.5, 0.5, 0.5}), Membership::kInside);  // A only
  EXPECT_EQ(k.Classify(s, {2.5, 2.5, 2.5}), Membership::kInside);  // B only
  EXPECT_EQ(k.Classify(s, {1.5, 1.5, 1.5}), Membership::kInside);  // both
  EXPECT_EQ(k.Classify(s, {0.5, 2.5, 0.5}), Membership::kOutside);
  EXPECT_TRUE(k.ToMesh(k.Boolean(Op::kDifference, s, s)).triangles.empty());
  EXPECT_DOUBLE_EQ(SignedVolume(k.ToMesh(k.Boolean(Op::kUnion, s, s))), v);
  const PolyMesh back = AsPolyMesh(t);  // read back: a valid solid with the same points inside
  Kernel k2(BoundsOf({&m}));
  Solid s2;
  ASSERT_EQ(k2.FromMesh(back, 0, &s2, &msg), Status::kOk) << msg;
  EXPECT_EQ(k2.Stats().boundaryFallbacks, 0u);
  for (double x = -0.25; x < 3.3; x += 0.5)
    for (double y = -0.25; y < 3.3; y += 0.5)
      for (double z = -0.25; z < 3.3; z += 0.5)
        ASSERT_EQ(k2.Classify(s2, {x, y, z}), k.Classify(s, {x, y, z})) << x << " " << y << " " << z;
}

TEST(Boolean, ShellGivenTwiceIsReadOnce) {
  // One mesh holding the same closed box twice (every face repeated, same orientation): each
  // copy lies on the other, so the faces pass the checks against their tree, and used as the
  // boundary they gave a doubled surface of volume 2. The solid is where they wind around
  // (twice here): the box, with one surface.
  const PolyMesh a = BoxMesh({0, 0, 0}, {1, 2, 3}), m = Joined(a, a);
  TreeSolid ts = BuildTakingTreeBoundary(m);
  Kernel& k = *ts.k;
  const Solid& s = ts.s;
  EXPECT_DOUBLE_EQ(ts.volume, 6.0);
  EXPECT_EQ(k.ToMesh(s).vertices.size(), 8u);
  EXPECT_DOUBLE_EQ(SignedVolume(k.ToMesh(k.Boolean(Op::kUnion, s, s))), 6.0);
  EXPECT_EQ(k.Classify(s, {0.5, 1, 1.5}), Membership::kInside);
}

TEST(Boolean, ReimportWithFoldedSliversGivesAClosedConsistentSolid) {
  // bspcsg's own output of samples/import_mesh.bspcsg (a tetrahedron minus a sphere), read
  // back. Rounding to doubles turned some of its needle triangles over already, and snapping
  // folds more: the faces do not bound the tree built from them. The kernel keeps that tree
  // and its own boundary: closed, equal to the cell volume, stable under A op A. The tree was
  // 3.4e-6 off the file's volume (2.4e-3 before face pieces crumpled across a face plane by
  // snapping were consumed by that plane's node: split on later, they labelled a slab through
  // the whole model IN); 1.6e-9 since the cells of a tree whose faces disagree with it are
  // labelled by the snapped surface's winding number.
  std::ifstream in(std::string(BSPCSG_TEST_DATA) + "/runtime/reimport_tetra_minus_sphere.off");
  ASSERT_TRUE(in.good());
  std::string head;
  size_t nv = 0, nf = 0, ne = 0;
  in >> head >> nv >> nf >> ne;
  PolyMesh m;
  m.vertices.resize(nv);
  for (auto& v : m.vertices) in >> v[0] >> v[1] >> v[2];
  for (size_t i = 0; i < nf; ++i) {
    size_t n = 0;
    in >> n;
    std::vector<uint32_t> f(n);
    for (auto& x : f) in >> x;
    m.faces.push_back(f);
  }
  ASSERT_EQ(m.faces.size(), 1658u);
  const double fileVolume = SignedVolume(m);
  TreeSolid ts = BuildTakingTreeBoundary(m);
  Kernel& k = *ts.k;
  const Solid& s = ts.s;
  const double v = ts.volume;
  // CellVolume clips the cells in doubles and misreads sliver cells (see the DISABLED test
  // above): 5e-6 here, so this oracle is held to 1e-5.
  EXPECT_NEAR(v, k.CellVolume(s), 1e-5 * v);
  EXPECT_NEAR(v, fileVolume, 1e-7 * fileVolume);
  EXPECT_TRUE(k.ToMesh(k.Boolean(Op::kDifference, s, s)).triangles.empty());
  TriMesh u = k.ToMesh(k.Boolean(Op::kUnion, s, s));
  ExpectClosedManifold(u);
  EXPECT_NEAR(SignedVolume(u), v, 1e-9 * v);
}

namespace {
// Six cubes minus spheres, turned by 0, 15, ..., 75 degrees about z and set 3 apart (they
// overlap), unioned: the sphere's cuts leave sub-grid caps and needles at the turned faces.
// Returns the output, its vertices rounded to floats when `asFloat` (an STL file's).
PolyMesh TurnedCubesMinusSpheres(bool asFloat, double* volume) {
  std::vector<PolyMesh> parts;
  for (int i = 0; i < 6; ++i) {
    const double a = i * 15 * M_PI / 180, c = std::cos(a), s = std::sin(a);
    for (PolyMesh m : {BoxMesh({-2, -2, -2}, {2, 2, 2}), ScadSphere({0, 0, 0}, 2.5, 20)}) {
      for (Vec3& v : m.vertices) v = {c * v[0] - s * v[1] + 3 * i, s * v[0] + c * v[1], v[2]};
      parts.push_back(std::move(m));
    }
  }
  std::vector<const PolyMesh*> ptrs;
  for (auto& m : parts) ptrs.push_back(&m);
  Kernel k(BoundsOf(ptrs));
  std::vector<Solid> s(parts.size());
  std::string msg;
  for (size_t i = 0; i < parts.size(); ++i)
    EXPECT_EQ(k.FromMesh(parts[i], 0, &s[i], &msg), Status::kOk);
  Solid u = k.Boolean(Op::kDifference, s[0], s[1]);
  for (size_t i = 2; i < s.size(); i += 2)
    u = k.Boolean(Op::kUnion, u, k.Boolean(Op::kDifference, s[i], s[i + 1]));
  TriMesh t = k.ToMesh(u);
  ExpectClosedManifold(t);
  PolyMesh out = AsPolyMesh(t);
  if (asFloat)
    for (Vec3& v : out.vertices) v = {float(v[0]), float(v[1]), float(v[2])};
  *volume = SignedVolume(out);
  return out;
}
}  // namespace

// Read back, these meshes fold once snapped, and no build's path-end faces label every cell
// right: a cap whose flip was refused had its shortest (long) edge collapsed, moving a vertex
// 0.33 units (the file's double output: 2.5e-4 too much volume), and a folded sliver ending a
// path labelled a large cell (float output: 8.7e-3). Now a refused cap stays folded and the
// cells are labelled by the snapped surface's winding number.
TEST(Boolean, ReimportOfTurnedCubesMinusSpheresKeepsTheFilesVolume) {
  for (bool asFloat : {false, true}) {
    SCOPED_TRACE(asFloat ? "float vertices" : "double vertices");
    double fileVolume = 0;
    const PolyMesh m = TurnedCubesMinusSpheres(asFloat, &fileVolume);
    EXPECT_NEAR(BuildTakingTreeBoundary(m).volume, fileVolume, 1e-6 * fileVolume);
    EXPECT_NEAR(fileVolume, 60.8556, 1e-3);
  }
}

// A box whose top is turned by 10 degrees: its four side quads are not planar, so each is two
// triangles, and which diagonal splits it changes the volume (by 12 % here). The kernel reads
// such a face as the fan from its first corner, as trimesh and Manifold do (quadknot.obj was
// 0.36 % off that reading when the first ear cut the other diagonal).
TEST(Boolean, NonPlanarQuadsAreFannedFromTheirFirstCorner) {
  PolyMesh m;
  const double t = 10 * M_PI / 180;
  const double sq[4][2] = {{-2, -2}, {2, -2}, {2, 2}, {-2, 2}};
  for (const auto& p : sq) m.vertices.push_back({p[0], p[1], 0});
  for (const auto& p : sq)
    m.vertices.push_back(
        {std::cos(t) * p[0] - std::sin(t) * p[1], std::sin(t) * p[0] + std::cos(t) * p[1], 4});
  m.faces = {{3, 2, 1, 0}, {4, 5, 6, 7}};
  for (uint32_t i = 0; i < 4; ++i) m.faces.push_back({i, (i + 1) % 4, 4 + (i + 1) % 4, 4 + i});
  PolyMesh turned = m;  // the same faces fanned from their second corner
  for (auto& f : turned.faces) std::rotate(f.begin(), f.begin() + 1, f.end());
  const double fan = SignedVolume(m), other = SignedVolume(turned);
  ASSERT_GT(std::fabs(fan - other), 1e-3 * fan);
  Kernel k(BoundsOf({&m}));
  Solid s;
  std::string msg;
  ASSERT_EQ(k.FromMesh(m, 0, &s, &msg), Status::kOk) << msg;
  TriMesh out = k.ToMesh(s);
  ExpectClosedManifold(out);
  EXPECT_NEAR(SignedVolume(out), fan, 1e-7 * fan);  // snapping the turned corners: 3.8e-8
}

// Operands an axis plane separates skip the merge (Kernel::Boolean): the result must still be
// the exact set, with both boundaries, and later merges must see a valid tree.
TEST(Separated, BoxesApartAllOpsWithoutMerge) {
  Pair p = MakePair(BoxMesh({0, 0, 0}, {1, 1, 1}), BoxMesh({3, 0, 0}, {4, 2, 1}));
  struct Case {
    Op op;
    double volume;
  } cases[] = {{Op::kUnion, 3}, {Op::kIntersection, 0}, {Op::kDifference, 1}, {Op::kXor, 3}};
  for (const Case& c : cases) {
    SCOPED_TRACE(int(c.op));
    uint64_t before = p.k->Stats().separatedBooleans, merges = p.k->Stats().mergeCalls;
    Solid r = p.k->Boolean(c.op, p.a, p.b);
    EXPECT_EQ(p.k->Stats().separatedBooleans, before + 1);
    EXPECT_EQ(p.k->Stats().mergeCalls, merges);
    TriMesh t = p.k->ToMesh(r);
    if (c.volume == 0) {
      EXPECT_TRUE(r.IsEmpty());
      EXPECT_TRUE(t.triangles.empty());
      continue;
    }
    ExpectClosedManifold(t);
    EXPECT_DOUBLE_EQ(SignedVolume(t), c.volume);
    EXPECT_DOUBLE_EQ(p.k->CellVolume(r), c.volume);
    EXPECT_EQ(p.k->Classify(r, {0.5, 0.5, 0.5}), Membership::kInside);
    EXPECT_EQ(p.k->Classify(r, {3.5, 1.5, 0.5}),
              c.op == Op::kDifference ? Membership::kOutside : Membership::kInside);
    EXPECT_EQ(p.k->Classify(r, {2.0, 0.5, 0.5}), Membership::kOutside);
  }
  // The union's tree in a later merge: (A ∪ B) ∩ C with C across the gap.
  PolyMesh mc = BoxMesh({0.5, 0.25, 0.25}, {3.5, 0.75, 0.75});
  Solid c;
  std::string msg;
  ASSERT_EQ(p.k->FromMesh(mc, 2, &c, &msg), Status::kOk) << msg;
  Solid u = p.k->Boolean(Op::kUnion, p.a, p.b);
  TriMesh t = p.k->ToMesh(p.k->Boolean(Op::kIntersection, u, c));
  ExpectClosedManifold(t);
  EXPECT_DOUBLE_EQ(SignedVolume(t), 2 * 0.5 * 0.5 * 0.5);
}

TEST(Separated, TouchingBoxesAreMergedNotStacked) {
  // A shared face: no strict separation, so the merge runs and the face pair disappears.
  Pair p = MakePair(BoxMesh({0, 0, 0}, {1, 1, 1}), BoxMesh({1, 0, 0}, {2, 1, 1}));
  Solid r = p.k->Boolean(Op::kUnion, p.a, p.b);
  EXPECT_EQ(p.k->Stats().separatedBooleans, 0u);
  TriMesh t = p.k->ToMesh(r);
  ExpectClosedManifold(t);
  EXPECT_DOUBLE_EQ(SignedVolume(t), 2.0);
  EXPECT_EQ(p.k->Classify(r, {1.0, 0.5, 0.5}), Membership::kInside);
}

TEST(Separated, ComplementIsUnboundedSoNeverSeparated) {
  // ¬A's faces have A's box, but its IN set is everything else: ¬A ∩ B is B, not empty.
  Pair p = MakePair(BoxMesh({0, 0, 0}, {1, 1, 1}), BoxMesh({3, 0, 0}, {4, 1, 1}));
  Solid na = p.k->Complement(p.a);
  Solid r = p.k->Boolean(Op::kIntersection, na, p.b);
  EXPECT_EQ(p.k->Stats().separatedBooleans, 0u);
  TriMesh t = p.k->ToMesh(r);
  ExpectClosedManifold(t);
  EXPECT_DOUBLE_EQ(SignedVolume(t), 1.0);
  Solid u = p.k->Boolean(Op::kUnion, na, p.b);
  EXPECT_EQ(p.k->Classify(u, {2.0, 0.5, 0.5}), Membership::kInside);
  EXPECT_EQ(p.k->Classify(u, {0.5, 0.5, 0.5}), Membership::kOutside);
}

// Overlapping boxes: the merge runs inside the overlap box only, the slabs around it take the
// operand present there whole (Kernel::Boolean). Each op, both operand orders (the slab on
// each side comes from a different operand), exact volumes and the tree's own cell volume.
TEST(Overlap, PartlyOverlappingBoxesAllOpsBothOrders) {
  Pair p = MakePair(BoxMesh({0, 0, 0}, {4, 1, 1}), BoxMesh({3, 0.5, 0.25}, {7, 1.5, 0.75}));
  const double va = 4, vb = 2, vi = 0.25;
  struct Case {
    Op op;
    double ab, ba;
  } cases[] = {{Op::kUnion, va + vb - vi, va + vb - vi},
               {Op::kIntersection, vi, vi},
               {Op::kDifference, va - vi, vb - vi},
               {Op::kXor, va + vb - 2 * vi, va + vb - 2 * vi}};
  for (const Case& c : cases) {
    for (int order = 0; order < 2; ++order) {
      SCOPED_TRACE(std::to_string(int(c.op)) + (order ? " b op a" : " a op b"));
      Solid r = order ? p.k->Boolean(c.op, p.b, p.a) : p.k->Boolean(c.op, p.a, p.b);
      TriMesh t = p.k->ToMesh(r);
      ExpectClosedManifold(t);
      EXPECT_DOUBLE_EQ(SignedVolume(t), order ? c.ba : c.ab);
      EXPECT_DOUBLE_EQ(p.k->CellVolume(r), order ? c.ba : c.ab);
      // A point of A only, of B only, of both, of neither (inside the overlap box's slabs).
      const bool inA = order == 0;  // A is the left operand
      auto expect = [&](bool a, bool b) {
        bool x = inA ? a : b, y = inA ? b : a;  // (left operand, right operand)
        bool v = c.op == Op::kUnion ? x || y : c.op == Op::kIntersection ? x && y
                 : c.op == Op::kDifference ? x && !y : x != y;
        return v ? Membership::kInside : Membership::kOutside;
      };
      EXPECT_EQ(p.k->Classify(r, {0.5, 0.5, 0.5}), expect(true, false));
      EXPECT_EQ(p.k->Classify(r, {6.5, 1.25, 0.5}), expect(false, true));
      EXPECT_EQ(p.k->Classify(r, {3.5, 0.75, 0.5}), expect(true, true));
      EXPECT_EQ(p.k->Classify(r, {5.5, 0.25, 0.5}), expect(false, false));
    }
  }
}

// Merges share an operand's subtree where the other operand is a leaf, without pruning its
// nodes to the cell (Copies::kShare): a node plane through a query point may then have a side
// that is empty near the point. Membership must follow only the sides that meet the point's
// neighbourhood: at the corner where eight unit cubes meet, on the planes of all of them.
TEST(Membership, PointWhereEightCubesMeetIsInsideTheirUnion) {
  std::vector<PolyMesh> cubes;
  for (int i = 0; i < 8; ++i)
    cubes.push_back(BoxMesh({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)},
                            {double(i & 1) + 1, double((i >> 1) & 1) + 1, double((i >> 2) & 1) + 1}));
  std::vector<const PolyMesh*> ptrs;
  for (const auto& c : cubes) ptrs.push_back(&c);
  Kernel k(BoundsOf(ptrs));
  std::string msg;
  auto solid = [&](int i) {
    Solid s;
    EXPECT_EQ(k.FromMesh(cubes[size_t(i)], uint32_t(i), &s, &msg), Status::kOk) << msg;
    return s;
  };
  Solid all = solid(0), seven = solid(0);
  for (int i = 1; i < 8; ++i) {
    Solid c = solid(i);
    all = k.Boolean(Op::kUnion, all, c);
    if (i != 7) seven = k.Boolean(Op::kUnion, seven, c);  // octant [1,2]^3 left out
  }
  EXPECT_DOUBLE_EQ(SignedVolume(k.ToMesh(all)), 8.0);
  EXPECT_NEAR(k.CellVolume(all), 8.0, 1e-9);
  EXPECT_EQ(k.Classify(all, {1, 1, 1}), Membership::kInside);  // on three planes
  EXPECT_EQ(k.Classify(all, {1, 1, 0.5}), Membership::kInside);  // on an edge of four cubes
  EXPECT_EQ(k.Classify(all, {1, 0.5, 0.5}), Membership::kInside);
  EXPECT_EQ(k.Classify(all, {2, 1, 1}), Membership::kOnBoundary);
  EXPECT_EQ(k.Classify(all, {2, 2, 2}), Membership::kOnBoundary);
  EXPECT_EQ(k.Classify(all, {1, 1, 2.5}), Membership::kOutside);
  EXPECT_DOUBLE_EQ(SignedVolume(k.ToMesh(seven)), 7.0);
  EXPECT_NEAR(k.CellVolume(seven), 7.0, 1e-9);
  EXPECT_EQ(k.Classify(seven, {1, 1, 1}), Membership::kOnBoundary);  // the missing octant's corner
  EXPECT_EQ(k.Classify(seven, {1.5, 1.5, 1}), Membership::kOnBoundary);
  EXPECT_EQ(k.Classify(seven, {1.5, 1.5, 0.5}), Membership::kInside);
  EXPECT_EQ(k.Classify(seven, {1.5, 1.5, 1.5}), Membership::kOutside);
  EXPECT_EQ(k.Classify(seven, {1, 1, 0.5}), Membership::kInside);
  // A minus itself collapses to the empty tree (its planes are on the region stack: pruned even
  // where subtrees are shared); the union minus every cube is empty as a set, though shared
  // subtrees may keep nodes there that no cell reaches.
  EXPECT_TRUE(k.Boolean(Op::kDifference, all, all).IsEmpty());
  Solid rest = all;
  for (int i = 0; i < 8; ++i) rest = k.Boolean(Op::kDifference, rest, solid(i));
  EXPECT_EQ(k.ToMesh(rest).triangles.size(), 0u);
  EXPECT_NEAR(k.CellVolume(rest), 0.0, 1e-12);
  EXPECT_EQ(k.Classify(rest, {0.5, 0.5, 0.5}), Membership::kOutside);
  EXPECT_EQ(k.Classify(rest, {1, 1, 1}), Membership::kOutside);
}

// A box below 2^-1048 made the grid exponent log2(0) = -inf (then ~2^31 loop steps: a hang);
// an infinite one looped for ever. The step is clamped to 2^-1020 and only finite boxes scale it.
TEST(Kernel, DenormalAndInfiniteBoxesGetAGridWithoutHanging) {
  Box tiny;
  tiny.Extend(Vec3{0, 0, 0});
  tiny.Extend(Vec3{1e-318, 1e-318, 1e-318});
  Kernel k(tiny);
  EXPECT_EQ(k.GridExponent(), -1020);
  EXPECT_EQ(k.GridStep(), std::ldexp(1.0, -1020));
  PolyMesh cube = BoxMesh({0, 0, 0}, {1e-318, 1e-318, 1e-318});
  Solid s;
  std::string msg;
  Status st = k.FromMesh(cube, 0, &s, &msg);
  EXPECT_TRUE(st != Status::kOk || s.IsEmpty()) << msg;  // snaps to one grid point
  Box huge;
  huge.Extend(Vec3{0, 0, 0});
  huge.Extend(Vec3{INFINITY, 0, 0});
  Kernel k2(huge);
  EXPECT_EQ(k2.GridExponent(), -30);
}

// ResultTree::kOnDemand: the boundary now, the tree only when asked for. The mesh must be the
// one a merged result gives (same triangles, same coordinates), the solid must classify points
// and serve as an operand like a merged one, and A − A must still mesh to nothing.
TEST(Boolean, PendingTreeMeshesClassifiesAndMergesLikeAMergedOne) {
  Pair p = MakePair(BoxMesh({0, 0, 0}, {2, 2, 2}), BoxMesh({1, 1, 1}, {3, 3, 3}));
  for (Op op : {Op::kUnion, Op::kIntersection, Op::kDifference, Op::kXor}) {
    SCOPED_TRACE(int(op));
    Solid merged = p.k->Boolean(op, p.a, p.b);
    Solid pending = p.k->Boolean(op, p.a, p.b, ResultTree::kOnDemand);
    EXPECT_FALSE(pending.IsEmpty());  // unknown until merged: never claimed empty
    TriMesh tm = p.k->ToMesh(merged), tp = p.k->ToMesh(pending);
    ExpectClosedManifold(tp);
    EXPECT_EQ(tp.triangles, tm.triangles);
    EXPECT_EQ(tp.vertices, tm.vertices);
    for (const Vec3& x : {Vec3{0.5, 0.5, 0.5}, Vec3{1.5, 1.5, 1.5}, Vec3{2.5, 2.5, 2.5},
                          Vec3{2.0, 1.5, 1.5}, Vec3{0.5, 2.5, 0.5}})
      EXPECT_EQ(p.k->Classify(pending, x), p.k->Classify(merged, x));
    // As an operand: (A op B) ∪ C, with C = A ∩ A (A again, through a merge), overlapping it.
    Solid c = p.k->Boolean(Op::kIntersection, p.a, p.a);
    EXPECT_DOUBLE_EQ(SignedVolume(p.k->ToMesh(p.k->Boolean(Op::kUnion, pending, c))),
                     SignedVolume(p.k->ToMesh(p.k->Boolean(Op::kUnion, merged, c))));
  }
  Solid none = p.k->Boolean(Op::kDifference, p.a, p.a, ResultTree::kOnDemand);
  EXPECT_EQ(p.k->ToMesh(none).triangles.size(), 0u);
  EXPECT_EQ(p.k->Classify(none, {0.5, 0.5, 0.5}), Membership::kOutside);
}

namespace {
// A UV sphere: `slices` around z, `stacks` from pole to pole, outward.
PolyMesh UvSphere(Vec3 c, double r, int slices, int stacks) {
  PolyMesh m;
  m.vertices.push_back({c[0], c[1], c[2] + r});
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const double t = M_PI * i / stacks, p = 2 * M_PI * j / slices;
      m.vertices.push_back({c[0] + r * std::sin(t) * std::cos(p),
                            c[1] + r * std::sin(t) * std::sin(p), c[2] + r * std::cos(t)});
    }
  m.vertices.push_back({c[0], c[1], c[2] - r});
  const uint32_t s = uint32_t(slices), south = uint32_t(m.vertices.size() - 1);
  auto ring = [&](int i, int j) { return 1 + uint32_t(i - 1) * s + uint32_t(j % slices); };
  for (int j = 0; j < slices; ++j) {
    m.faces.push_back({0, ring(1, j), ring(1, j + 1)});
    m.faces.push_back({south, ring(stacks - 1, j + 1), ring(stacks - 1, j)});
    for (int i = 1; i + 1 < stacks; ++i)
      m.faces.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1), ring(i, j + 1)});
  }
  return m;
}

// A torus around the z axis through c: `slices` around z, `sides` around the tube, outward.
PolyMesh Torus(Vec3 c, double big, double small, int slices, int sides) {
  PolyMesh m;
  for (int i = 0; i < slices; ++i)
    for (int j = 0; j < sides; ++j) {
      const double p = 2 * M_PI * i / slices, t = 2 * M_PI * j / sides;
      const double r = big + small * std::cos(t);
      m.vertices.push_back(
          {c[0] + r * std::cos(p), c[1] + r * std::sin(p), c[2] + small * std::sin(t)});
    }
  auto at = [&](int i, int j) { return uint32_t((i % slices) * sides + j % sides); };
  for (int i = 0; i < slices; ++i)
    for (int j = 0; j < sides; ++j)
      m.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  return m;
}

Membership ApplyOp(Op op, bool a, bool b) {
  bool in = op == Op::kUnion          ? a || b
            : op == Op::kIntersection ? a && b
            : op == Op::kDifference   ? a && !b
                                      : a != b;
  return in ? Membership::kInside : Membership::kOutside;
}
}  // namespace

// A boolean whose result is only meshed clips each unbuilt mesh operand's boundary against the
// other's tree built inside the boxes' overlap only: same solid as with the whole trees, and the
// result's tree (built and merged when asked for) has the same points inside.
TEST(Boolean, UnbuiltMeshOperandsAreClippedAgainstTreesOfTheOverlapOnly) {
  const PolyMesh ma = UvSphere({0, 0, 0}, 1.0, 24, 12);
  const PolyMesh mb = BoxMesh({0.3, -0.4, -0.5}, {2, 0.7, 0.6});
  for (Op op : {Op::kUnion, Op::kIntersection, Op::kDifference, Op::kXor}) {
    SCOPED_TRACE(int(op));
    Pair lazy = MakePair(ma, mb), eager = MakePair(ma, mb);
    eager.k->Sizes(eager.a), eager.k->Sizes(eager.b);  // the whole trees, built first
    const Solid rl = lazy.k->Boolean(op, lazy.a, lazy.b, ResultTree::kOnDemand);
    const Solid re = eager.k->Boolean(op, eager.a, eager.b, ResultTree::kOnDemand);
    const TriMesh tl = lazy.k->ToMesh(rl), te = eager.k->ToMesh(re);
    EXPECT_EQ(lazy.k->Stats().lazyTrees, 2u);
    EXPECT_EQ(eager.k->Stats().lazyTrees, 0u);
    ExpectClosedManifold(tl);
    EXPECT_GT(SignedVolume(tl), 0.1);
    EXPECT_NEAR(SignedVolume(tl), SignedVolume(te), 1e-12);
    int checked = 0;
    for (double x = -1.05; x < 2.1; x += 0.1)
      for (double y = -1.05; y < 1.1; y += 0.1)
        for (double z = -1.05; z < 1.1; z += 0.25) {
          const Membership a = lazy.k->Classify(lazy.a, {x, y, z});
          const Membership b = lazy.k->Classify(lazy.b, {x, y, z});
          if (a == Membership::kOnBoundary || b == Membership::kOnBoundary) continue;
          ++checked;
          ASSERT_EQ(lazy.k->Classify(rl, {x, y, z}),
                    ApplyOp(op, a == Membership::kInside, b == Membership::kInside))
              << x << " " << y << " " << z;
        }
    EXPECT_GT(checked, 5000);
  }
}

// The same for non-convex operands that reach out of the overlap box: tori, a torus and a
// box, crossing and side by side (a tree of the faces in the box alone, not closed by the box
// planes, calls cells beyond it IN; faces left whole instead of cut to the box label cells
// in it by faces outside it).
TEST(Boolean, UnbuiltNonConvexOperandsGiveTheWholeTreesSolid) {
  const PolyMesh torus = Torus({0, 0, 0}, 1.0, 0.35, 24, 10);
  const std::vector<std::pair<PolyMesh, PolyMesh>> pairs = {
      {torus, Torus({1.2, 0.3, 0.1}, 1.0, 0.35, 20, 9)},
      {torus, BoxMesh({0.5, -0.3, -1}, {3, 0.25, 1})},
      {BoxMesh({-0.2, -2, -0.1}, {0.3, 2, 0.2}), torus},
      {torus, UvSphere({1.1, 0.2, 0.3}, 0.5, 16, 8)},
  };
  int lazyBuilds = 0;
  for (size_t i = 0; i < pairs.size(); ++i)
    for (Op op : {Op::kUnion, Op::kIntersection, Op::kDifference, Op::kXor}) {
      SCOPED_TRACE(std::to_string(i) + " " + std::to_string(int(op)));
      Pair lazy = MakePair(pairs[i].first, pairs[i].second);
      Pair eager = MakePair(pairs[i].first, pairs[i].second);
      eager.k->Sizes(eager.a), eager.k->Sizes(eager.b);
      const TriMesh tl = lazy.k->ToMesh(lazy.k->Boolean(op, lazy.a, lazy.b, ResultTree::kOnDemand));
      const TriMesh te =
          eager.k->ToMesh(eager.k->Boolean(op, eager.a, eager.b, ResultTree::kOnDemand));
      lazyBuilds += int(lazy.k->Stats().lazyTrees);
      ExpectClosedManifold(tl);
      EXPECT_EQ(lazy.k->Stats().boundaryFallbacks, 0u);
      EXPECT_NEAR(SignedVolume(tl), SignedVolume(te), 1e-12);
    }
  EXPECT_EQ(lazyBuilds, 2 * 16);
}

// Where no face of an unbuilt operand reaches into the overlap box, the box is all inside it or
// all outside: only the whole tree tells, so both are built whole.
TEST(Boolean, UnbuiltOperandWithoutFacesInTheOverlapIsBuiltWhole) {
  Pair p = MakePair(BoxMesh({0, 0, 0}, {4, 4, 4}), OctaMesh({2, 2, 2}, {1, 1, 1}));
  const TriMesh t = p.k->ToMesh(p.k->Boolean(Op::kDifference, p.a, p.b, ResultTree::kOnDemand));
  ExpectClosedManifold(t);
  EXPECT_NEAR(SignedVolume(t), 64 - 4.0 / 3, 1e-12);
  EXPECT_EQ(p.k->Stats().lazyTrees, 0u);
}

// A self-intersection inside the overlap box shows in the centroid check of the box's tree:
// the operand is then built and checked whole, and takes its tree's boundary, as when its tree
// is built first. (One away from the other operand's box is not looked for: the faces there
// are passed through as they are.)
TEST(Boolean, SelfIntersectionInsideTheOverlapBoxFallsBackToTheWholeCheckedTree) {
  const PolyMesh m = Joined(BoxMesh({0, 0, 0}, {2, 2, 2}), BoxMesh({1, 1, 1}, {3, 3, 3}));
  const PolyMesh c = BoxMesh({-1, -1, -1}, {2.5, 2.5, 1.5});  // meets [1, 2]^3, where they cross
  Pair lazy = MakePair(m, c), eager = MakePair(m, c);
  eager.k->ToMesh(eager.a);  // checked whole first: takes the tree's boundary
  ASSERT_EQ(eager.k->Stats().boundaryFallbacks, 1u);
  const TriMesh tl =
      lazy.k->ToMesh(lazy.k->Boolean(Op::kUnion, lazy.a, lazy.b, ResultTree::kOnDemand));
  const TriMesh te =
      eager.k->ToMesh(eager.k->Boolean(Op::kUnion, eager.a, eager.b, ResultTree::kOnDemand));
  ExpectClosedManifold(tl);
  EXPECT_EQ(lazy.k->Stats().boundaryFallbacks, 1u);
  EXPECT_EQ(lazy.k->Stats().lazyTrees, 0u);
  EXPECT_NEAR(SignedVolume(tl), SignedVolume(te), 1e-12);
}

// The n-ary union and intersection clip each operand's boundary against the others' trees in
// turn: the same solid as a chain of booleans, one copy of faces several operands share (three
// equal boxes, boxes sharing a face, a box touching another from outside), and the result's
// tree, merged on demand, has the same points inside.
TEST(Boolean, ManyOperandsClippedInTurnGiveTheChainsSolid) {
  const std::vector<PolyMesh> meshes = {
      UvSphere({0, 0, 0}, 1.0, 16, 8),          BoxMesh({0, 0, 0}, {1.5, 1, 1}),
      BoxMesh({0, 0, 0}, {1.5, 1, 1}),          BoxMesh({0, 0, 0}, {1.5, 1, 1}),
      BoxMesh({1.5, 0, 0}, {2.5, 1, 1}),        BoxMesh({-1.5, -0.5, -0.5}, {-0.2, 0.5, 0.5}),
      Torus({0.5, 0.2, 0.1}, 0.8, 0.25, 16, 8), OctaMesh({0.3, 0.3, 0.3}, {0.9, 0.7, 1.2})};
  for (Op op : {Op::kUnion, Op::kIntersection}) {
    for (size_t count : {3, 5, 8}) {
      SCOPED_TRACE(std::to_string(int(op)) + " " + std::to_string(count));
      std::vector<const PolyMesh*> all;
      for (size_t i = 0; i < count; ++i) all.push_back(&meshes[i]);
      Kernel kn(BoundsOf(all)), kc(BoundsOf(all));
      std::vector<Solid> sn, sc;
      std::string msg;
      for (size_t i = 0; i < count; ++i) {
        Solid x;
        ASSERT_EQ(kn.FromMesh(meshes[i], 0, &x, &msg), Status::kOk) << msg;
        sn.push_back(x);
        ASSERT_EQ(kc.FromMesh(meshes[i], 0, &x, &msg), Status::kOk) << msg;
        sc.push_back(x);
      }
      const Solid rn = kn.BooleanN(op, sn);
      Solid rc = sc[0];
      for (size_t i = 1; i < count; ++i) rc = kc.Boolean(op, rc, sc[i]);
      const TriMesh tn = kn.ToMesh(rn), tc = kc.ToMesh(rc);
      EXPECT_EQ(kn.Stats().boundaryFallbacks, 0u);
      EXPECT_EQ(kn.Stats().lazyTrees, count);  // every operand's tree built on demand
      ExpectClosedManifold(tn);
      EXPECT_NEAR(SignedVolume(tn), SignedVolume(tc), 1e-12);
      for (double x = -1.05; x < 2.6; x += 0.15)
        for (double y = -1.05; y < 1.1; y += 0.15)
          for (double z = -1.05; z < 1.1; z += 0.3) {
            const Membership c = kc.Classify(rc, {x, y, z});
            if (c == Membership::kOnBoundary) continue;
            ASSERT_EQ(kn.Classify(rn, {x, y, z}), c) << x << " " << y << " " << z;
          }
    }
  }
}
