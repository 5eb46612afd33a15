// tests/geom/primitives_test.cpp — fragments, closedness and volumes of primitives and
// extrusions, and hostile inputs (errors, never crashes or hangs).
#include "geom/primitives.h"

#include <cmath>

#include "geom/extrude.h"
#include "geom/fragments.h"
#include "geom/ops2d.h"
#include "geom/resize.h"
#include "geom/soup.h"
#include "geom_test_util.h"

using namespace bspcsg;
using namespace bspcsg::geom;
using namespace geomtest;

TEST(Fragments, OpenScadRules) {
  EXPECT_EQ(Fragments(1, 0, 2, 12).value, 5);    // 2π/2 < 5 → minimum 5
  EXPECT_EQ(Fragments(10, 0, 2, 12).value, 30);  // 360/12
  EXPECT_EQ(Fragments(5, 0, 0.5, 5).value, 63);  // ceil(2π·5/0.5) = 63 < 72
  EXPECT_EQ(Fragments(1, 7.9, 2, 12).value, 7);  // $fn truncated
  EXPECT_EQ(Fragments(1, 2, 2, 12).value, 3);    // $fn ≥ 3
  EXPECT_EQ(Fragments(1, 1, 2, 12).value, 3);
  EXPECT_EQ(Fragments(1e-7, 100, 2, 12).value, 3);  // r < 2^-20
  EXPECT_EQ(Fragments(1, INFINITY, 2, 12).value, 3);
  EXPECT_EQ(Fragments(1, NAN, 2, 12).value, 3);
  EXPECT_EQ(Fragments(1, -4, 2, 12).value, 5);  // negative $fn ignored (2021.01)
}

TEST(Fragments, HostileFnIsAnError) {
  Result<int> r = Fragments(1, 1e9, 2, 12);
  EXPECT_FALSE(r.Ok());
  EXPECT_NE(r.error.find("kMaxFragments"), std::string::npos) << r.error;
  EXPECT_TRUE(Fragments(1, kMaxFragments, 2, 12).Ok());
  EXPECT_FALSE(Fragments(1, 0, 0, 0).Ok());       // $fa = $fs = 0: infinite
  EXPECT_EQ(Fragments(1, 0, NAN, NAN).value, 5);  // fmin/fmax drop NaN, as in OpenSCAD
}

TEST(DegreeTrig, ExactAtSpecialAngles) {
  EXPECT_EQ(SinDeg(30), 0.5);
  EXPECT_EQ(CosDeg(60), 0.5);
  EXPECT_EQ(SinDeg(180), -0.0);
  EXPECT_TRUE(std::signbit(SinDeg(180)));
  EXPECT_EQ(CosDeg(90), 0.0);
  EXPECT_EQ(SinDeg(-90), -1.0);
  EXPECT_EQ(CosDeg(720 + 45), M_SQRT1_2);
  EXPECT_EQ(SinDeg(120), 0.86602540378443864676);
}

TEST(Primitives, CubeClosedVolume) {
  auto c = Cube({1, 2, 3}, false);
  ASSERT_TRUE(c.Ok());
  ExpectClosed(c.value);
  EXPECT_DOUBLE_EQ(Volume(c.value), 6);
}

TEST(Primitives, SphereClosedVolumes) {
  for (double fn : {3.0, 4.0, 5.0, 6.0, 11.0, 32.0}) {
    auto s = Sphere(2, {fn, 2, 12});
    ASSERT_TRUE(s.Ok());
    ExpectClosed(s.value);
    int n = static_cast<int>(fn), rings = (n + 1) / 2;
    EXPECT_EQ(s.value.vertices.size(), size_t(n * rings)) << fn;
    double v = Volume(s.value);
    EXPECT_GT(v, 0);
    EXPECT_LT(v, 4.0 / 3.0 * M_PI * 8);
  }
  auto fine = Sphere(1, {200, 2, 12});
  EXPECT_NEAR(Volume(fine.value), 4.0 / 3.0 * M_PI, 2e-3);  // polyhedral error ≈ 4e-4
}

TEST(Primitives, CylinderConeAndFrustumVolumes) {
  int n = 6;
  double polyArea = n / 2.0 * std::sin(2 * M_PI / n);  // unit-radius n-gon
  auto cyl = Cylinder(2, 1, 1, false, {double(n), 2, 12});
  ExpectClosed(cyl.value);
  EXPECT_NEAR(Volume(cyl.value), 2 * polyArea, 1e-12);
  auto cone = Cylinder(3, 1, 0, true, {double(n), 2, 12});
  ExpectClosed(cone.value);
  EXPECT_EQ(cone.value.vertices.size(), size_t(n + 1));  // one apex
  EXPECT_NEAR(Volume(cone.value), polyArea * 3 / 3, 1e-12);
  auto inv = Cylinder(3, 0, 1, false, {double(n), 2, 12});
  ExpectClosed(inv.value);
  EXPECT_NEAR(Volume(inv.value), polyArea, 1e-12);
  auto fr = Cylinder(1, 2, 1, false, {double(n), 2, 12});
  ExpectClosed(fr.value);
  EXPECT_NEAR(Volume(fr.value), polyArea * (4 + 2 + 1) / 3, 1e-12);
}

TEST(Primitives, NegativeSizesMakeNothing) {  // as OpenSCAD 2021.01, silently
  for (auto r : {Sphere(-1, {}), Cylinder(1, -1, 1, false, {}), Cylinder(-5, 1, 1, false, {}),
                 Cube({1, -1, 1}, false)}) {
    ASSERT_TRUE(r.Ok()) << r.error;
    EXPECT_TRUE(r.value.faces.empty());
    EXPECT_TRUE(r.value.vertices.empty());
  }
}

TEST(Primitives, HostileInputsAreErrors) {
  EXPECT_FALSE(Sphere(NAN, {}).Ok());
  EXPECT_FALSE(Sphere(INFINITY, {}).Ok());
  EXPECT_FALSE(Sphere(1, {1e9, 2, 12}).Ok());
  EXPECT_FALSE(Cylinder(NAN, 1, 1, false, {}).Ok());
  EXPECT_FALSE(Cylinder(1, 1, 1, false, {1e9, 2, 12}).Ok());
  EXPECT_FALSE(Cube({1, NAN, 1}, false).Ok());
  EXPECT_FALSE(Circle(-2, {}).Ok());
  EXPECT_FALSE(Circle(1, {1e9, 2, 12}).Ok());
  EXPECT_FALSE(Square({NAN, 1}, false).Ok());
  // Zero sizes: empty, not errors (OpenSCAD renders nothing).
  EXPECT_TRUE(Sphere(0, {}).Ok());
  EXPECT_TRUE(Sphere(0, {}).value.faces.empty());
  EXPECT_TRUE(Cube({0, 1, 1}, false).value.faces.empty());
  EXPECT_TRUE(Cylinder(1, 0, 0, false, {}).value.faces.empty());
}

TEST(Polyhedron, ValidationErrors) {
  std::vector<Vec3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  auto bad = Polyhedron(pts, {{0, 1, 7}});
  EXPECT_FALSE(bad.Ok());
  EXPECT_NE(bad.error.find("out of range"), std::string::npos) << bad.error;
  EXPECT_FALSE(Polyhedron(pts, {{0, 1}}).Ok());
  EXPECT_FALSE(Polyhedron(pts, {{0, -1, 2}}).Ok());
  EXPECT_FALSE(Polyhedron({{0, 0, NAN}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}).Ok());
  auto good = Polyhedron(pts, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}});
  ASSERT_TRUE(good.Ok());
  ExpectClosed(good.value);
  EXPECT_DOUBLE_EQ(Volume(good.value), 1.0 / 6);  // clockwise input became outward faces
}

// Fewer than 3 points (points = [], or a list comprehension that made nothing) are an empty
// shape without an error, as in OpenSCAD 2021.01; non-finite points, bad path indices and
// coordinates beyond Clipper's range are errors.
TEST(Polygon2dPrimitive, FewerThanThreePointsAreEmptyBadPointsAreErrors) {
  auto none = Polygon({}, std::nullopt);
  ASSERT_TRUE(none.Ok());
  EXPECT_TRUE(none.value.outlines.empty());
  auto two = Polygon({{0, 0}, {1, 0}}, std::nullopt);
  ASSERT_TRUE(two.Ok());
  EXPECT_TRUE(two.value.outlines.empty());
  EXPECT_FALSE(Polygon({{0, 0}, {1, NAN}, {0, 1}}, std::nullopt).Ok());
  EXPECT_FALSE(
      Polygon({{0, 0}, {1, 0}, {0, 1}}, std::vector<std::vector<int64_t>>{{0, 1, 5}}).Ok());
  EXPECT_FALSE(Polygon({{0, 0}, {1e300, 0}, {0, 1}}, std::nullopt).Ok());  // beyond Clipper range
}

TEST(LinearExtrude, ClosedWithVolumes) {
  auto sq = Square({2, 3}, false).value;
  LinearExtrudeParams h4;
  h4.height = 4;
  auto a = LinearExtrude(sq, h4);
  ExpectClosed(a.value);
  EXPECT_DOUBLE_EQ(Volume(a.value), 24);
  // Pyramid (scale 0): area·h/3.
  LinearExtrudeParams p;
  p.height = 3, p.scaleX = 0, p.scaleY = 0;
  auto pyr = LinearExtrude(sq, p);
  ExpectClosed(pyr.value);
  EXPECT_NEAR(Volume(pyr.value), 6.0, 1e-12);
  // Twisted prism keeps the cross-section area only approximately; closedness exactly.
  auto circ = Circle(2, {12, 2, 12}).value;
  LinearExtrudeParams t;
  t.height = 5, t.twist = 270, t.scaleX = 0.5, t.scaleY = 0.5;
  auto tw = LinearExtrude(circ, t);
  ASSERT_TRUE(tw.Ok());
  ExpectClosed(tw.value);
  EXPECT_GT(Volume(tw.value), 0);
  // Frustum with uniform scale and no twist: exact volume h/3·(A1 + A2 + √(A1·A2)).
  double A = 12 / 2.0 * std::sin(2 * M_PI / 12) * 4;
  LinearExtrudeParams f;
  f.height = 2, f.scaleX = 0.5, f.scaleY = 0.5;
  auto fr = LinearExtrude(circ, f);
  ExpectClosed(fr.value);
  EXPECT_NEAR(Volume(fr.value), 2.0 / 3 * (A + A / 4 + A / 2), 1e-9);
}

TEST(LinearExtrude, HostileParameters) {
  auto sq = Square({1, 1}, false).value;
  LinearExtrudeParams p;
  p.twist = 360, p.fp.fn = 1e9;
  auto r = LinearExtrude(sq, p);
  EXPECT_FALSE(r.Ok());
  EXPECT_NE(r.error.find("kMaxSlices"), std::string::npos) << r.error;
  p = {};
  p.height = NAN;
  EXPECT_FALSE(LinearExtrude(sq, p).Ok());
  p = {};
  p.height = -1;
  EXPECT_TRUE(LinearExtrude(sq, p).value.faces.empty());
}

TEST(RotateExtrude, ClosedWithPappusVolumes) {
  // Square [1,2]×[0,2] around Z, n sections: volume = n/2·sin(2π/n)·(x2²−x1²)·h.
  auto sq = Transform(Square({1, 2}, false).value, {1, 0, 1, 0, 1, 0}).value;
  for (double fn : {3.0, 8.0, 30.0}) {
    auto r = RotateExtrude(sq, {360, {fn, 2, 12}});
    ASSERT_TRUE(r.Ok());
    ExpectClosed(r.value);
    EXPECT_NEAR(Volume(r.value), fn / 2 * std::sin(2 * M_PI / fn) * (4 - 1) * 2, 1e-9) << fn;
  }
  for (double angle : {90.0, -120.0, 200.0}) {
    auto r = RotateExtrude(sq, {angle, {36, 2, 12}});
    ASSERT_TRUE(r.Ok()) << angle;
    ExpectClosed(r.value);
    int n = static_cast<int>(36 * std::fabs(angle) / 360);
    double wedge = std::fabs(angle) * M_PI / 180 / n;
    EXPECT_NEAR(Volume(r.value), n / 2.0 * std::sin(wedge) * 3 * 2, 1e-9) << angle;
  }
}

TEST(RotateExtrude, MixedSignsAndHostileAngles) {
  auto sq = Square({2, 1}, true).value;  // x in [-1, 1]
  auto r = RotateExtrude(sq, {360, {}});
  EXPECT_FALSE(r.Ok());
  EXPECT_NE(r.error.find("same X coordinate sign"), std::string::npos);
  auto right = Transform(sq, {1, 0, 2, 0, 1, 0}).value;
  EXPECT_FALSE(RotateExtrude(right, {NAN, {}}).Ok());
  EXPECT_FALSE(RotateExtrude(right, {360, {1e9, 2, 12}}).Ok());
  EXPECT_TRUE(RotateExtrude(right, {0, {}}).value.faces.empty());
  // > 360 counts as 360 (OpenSCAD)
  EXPECT_EQ(RotateExtrude(right, {1000, {8, 2, 12}}).value.faces.size(),
            RotateExtrude(right, {360, {8, 2, 12}}).value.faces.size());
}

TEST(Resize, ScaleFactors) {
  auto s = ResizeScale({2, 4, 8}, {4, 0, 0}, {false, false, false});
  EXPECT_EQ(s.value, (Vec3{2, 1, 1}));
  s = ResizeScale({2, 4, 8}, {4, 0, 0}, {true, true, true});
  EXPECT_EQ(s.value, (Vec3{2, 2, 2}));
  s = ResizeScale({2, 4, 8}, {0, 2, 4}, {true, false, false});  // largest newsize: z
  EXPECT_EQ(s.value, (Vec3{0.5, 0.5, 0.5}));
  s = ResizeScale({2, 4, 8}, {0, 0, 0}, {true, true, true});
  EXPECT_EQ(s.value, (Vec3{1, 1, 1}));
  s = ResizeScale({2, 4, 0}, {1, 1, 0}, {false, false, true}, 2);
  EXPECT_EQ(s.value, (Vec3{0.5, 0.25, 1}));
  EXPECT_FALSE(ResizeScale({2, 0, 1}, {1, 1, 1}, {}).Ok());  // zero thickness
  EXPECT_FALSE(ResizeScale({2, 1, 1}, {NAN, 1, 1}, {}).Ok());
}

TEST(LinearExtrude, ZeroScaleOneAxisRidgeIsClosed) {
  // scale=[1,0]: the top collapses onto a line; wall edges along it are split at the ridge
  // vertices so the mesh is closed by index. Cross-section area falls about linearly: V ≈ A·h/2
  // (the walls' quads are not planar, so their triangulation shifts the volume a little).
  auto circ = Circle(2, {16, 2, 12}).value;
  double A = 16 / 2.0 * std::sin(2 * M_PI / 16) * 4;
  LinearExtrudeParams p;
  p.height = 3, p.scaleX = 1, p.scaleY = 0, p.slices = 4;
  auto r = LinearExtrude(circ, p);
  ASSERT_TRUE(r.Ok());
  ExpectClosed(r.value);
  EXPECT_NEAR(Volume(r.value), A * 3 / 2, 0.01 * A * 3 / 2);
}

TEST(Ops2d, HugeCoordinatesAreErrorsNotExceptions) {
  auto sq = Square({1, 1}, false).value;
  OffsetParams p;
  p.amount = 1e12;
  EXPECT_FALSE(Offset(sq, p).Ok());
  auto big = Square({1e7, 1e7}, false).value;  // fine for Clipper
  EXPECT_TRUE(Boolean2d(Op2d::kUnion, {big, sq}).Ok());
  auto huge = Square({1e200, 1}, false).value;
  EXPECT_FALSE(Boolean2d(Op2d::kUnion, {huge, sq}).Ok());
  EXPECT_FALSE(Minkowski2d({huge, sq}).Ok());
  auto nan = sq;
  nan.outlines[0].vertices[0][0] = NAN;
  EXPECT_FALSE(Boolean2d(Op2d::kDifference, {sq, nan}).Ok());
  EXPECT_FALSE(LinearExtrude(nan, {}).Ok());
  EXPECT_FALSE(RotateExtrude(nan, {}).Ok());
}

TEST(IndexSoup, MergesSignedZerosAndDropsDegenerateFaces) {
  Soup soup = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
               {{-0.0, 0, 0}, {0, -0.0, 0}, {1, 0, 0}},  // collapses to an edge: dropped
               {{0, 1, 0}, {1, 0, 0}, {0, 0, 1}}};
  PolyMesh m = IndexSoup(soup);
  EXPECT_EQ(m.vertices.size(), 4u);
  ASSERT_EQ(m.faces.size(), 2u);
  EXPECT_EQ(m.faces[0], (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(m.faces[1], (std::vector<uint32_t>{2, 1, 3}));
  EXPECT_FALSE(std::signbit(m.vertices[0][0]));  // first occurrence's bits are kept
}

TEST(Transform2d, ZeroDeterminantEmptiesNegativeResanitises) {
  auto c = Circle(1, {5, 2, 12}).value;
  EXPECT_TRUE(Transform(c, {1, 0, 0, 2, 0, 0}).value.Empty());  // rank 1
  auto m = Transform(c, {-1, 0, 0, 0, 1, 0}).value;             // mirror: quantised, CCW
  ASSERT_EQ(m.outlines.size(), 1u);
  EXPECT_TRUE(m.sanitized);
  EXPECT_GT(SignedArea(m), 0);
  for (const Vec2& v : m.outlines[0].vertices)
    for (double x : v) EXPECT_EQ(x * 65536, std::trunc(x * 65536));
  auto moved = Transform(c, {1, 0, 0.5, 0, 1, 0}).value;  // det > 0: stays exact
  EXPECT_FALSE(moved.sanitized);
  EXPECT_EQ(moved.outlines[0].vertices[0][0], 1.5);
  EXPECT_FALSE(Transform(c, {NAN, 0, 0, 0, 1, 0}).Ok());
}
