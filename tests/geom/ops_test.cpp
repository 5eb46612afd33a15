// tests/geom/ops_test.cpp — exact 3D hull, Minkowski pieces, ear clipping, projection.
#include <algorithm>
#include <cmath>
#include <random>

#include "geom/extrude.h"
#include "geom/fragments.h"
#include "geom/hull3d.h"
#include "geom/minkowski.h"
#include "geom/ops2d.h"
#include "geom/primitives.h"
#include "geom/triangulate.h"
#include "geom_test_util.h"

using namespace bspcsg;
using namespace bspcsg::geom;
using namespace geomtest;

TEST(Hull3D, CubeCornersWithInteriorAndCoplanarPoints) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i)
    pts.push_back({double(i & 1), double(i >> 1 & 1), double(i >> 2 & 1)});
  // face centres, edge midpoints, interior points, duplicates: none may become vertices
  pts.push_back({0.5, 0.5, 0});
  pts.push_back({0.5, 0, 0});
  pts.push_back({1, 0.5, 1});
  pts.push_back({0.5, 0.5, 0.5});
  pts.push_back({0, 0, 0});
  auto h = Hull3D(pts);
  ASSERT_TRUE(h.Ok()) << h.error;
  EXPECT_EQ(h.value.vertices.size(), 8u);
  EXPECT_EQ(h.value.faces.size(), 12u);
  ExpectClosed(h.value);
  EXPECT_DOUBLE_EQ(Volume(h.value), 1);
}

TEST(Hull3D, NearlyCoplanarPointsDecidedExactly) {
  // A point 1 ulp above the top face must become a vertex; one exactly on it must not.
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i)
    pts.push_back({double(i & 1), double(i >> 1 & 1), double(i >> 2 & 1)});
  pts.push_back({0.3, 0.6, 1.0});
  auto on = Hull3D(pts);
  EXPECT_EQ(on.value.vertices.size(), 8u);
  pts.back()[2] = std::nextafter(1.0, 2.0);
  auto above = Hull3D(pts);
  EXPECT_EQ(above.value.vertices.size(), 9u);
  ExpectClosed(above.value);
}

TEST(Hull3D, RandomSphereCloud) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  std::vector<Vec3> pts;
  for (int i = 0; i < 2000; ++i) {
    Vec3 p{g(rng), g(rng), g(rng)};
    double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    double r = i % 2 ? 1.0 : 0.5;
    pts.push_back({p[0] / n * r, p[1] / n * r, p[2] / n * r});
  }
  auto h = Hull3D(pts);
  ASSERT_TRUE(h.Ok());
  ExpectClosed(h.value);
  EXPECT_EQ(h.value.vertices.size(), 1000u);  // exactly the points on the unit sphere
  EXPECT_LT(Volume(h.value), 4.0 / 3 * M_PI);
  EXPECT_GT(Volume(h.value), 4.0);
  EXPECT_TRUE(IsConvex(h.value));
}

// No volume is the empty solid (OpenSCAD renders nothing); only non-finite points are errors.
TEST(Hull3D, DegenerateInputsAreEmpty) {
  for (const std::vector<Vec3>& pts : std::vector<std::vector<Vec3>>{
           {},
           {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}},    // coplanar
           {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}}) {  // collinear
    auto h = Hull3D(pts);
    ASSERT_TRUE(h.Ok()) << h.error;
    EXPECT_TRUE(h.value.faces.empty());
  }
  EXPECT_FALSE(Hull3D({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, NAN}}).Ok());
}

TEST(Minkowski, ConvexCubePlusCubeIsOneHull) {
  auto a = Cube({1, 1, 1}, false).value, b = Cube({2, 2, 2}, true).value;
  EXPECT_TRUE(IsConvex(a));
  auto r = Minkowski(a, b);
  ASSERT_TRUE(r.Ok()) << r.error;
  ASSERT_EQ(r.value.size(), 1u);
  ExpectClosed(r.value[0]);
  EXPECT_DOUBLE_EQ(Volume(r.value[0]), 27);
}

TEST(Minkowski, TwoFineSpheresPassTheSumLimitAndFailCleanly) {
  // $fn = 200: 20,000 vertices each, 4e8 sums (over kMaxMinkowskiSums): an error, at once.
  FragmentParams fine;
  fine.fn = 200;
  auto s = Sphere(10, fine).value;
  ASSERT_EQ(s.vertices.size(), 20000u);
  auto r = Minkowski(s, s);
  ASSERT_FALSE(r.Ok());
  EXPECT_NE(r.error.find("kMaxMinkowskiSums"), std::string::npos) << r.error;
  // A cube rounded by the same sphere is 8 x 20,000 sums: fine.
  auto rounded = Minkowski(Cube({1, 1, 1}, false).value, s);
  ASSERT_TRUE(rounded.Ok()) << rounded.error;
  ASSERT_EQ(rounded.value.size(), 1u);
  EXPECT_GT(Volume(rounded.value[0]), 4.0 / 3 * M_PI * 1000 * 0.99);
}

TEST(Minkowski, NonConvexGivesConvexPieces) {
  // L-shaped prism (non-convex) ⊕ small cube: one hull per convex planar patch of triangles
  // (each L cap's four triangles make its two convex quads, each side quad's two make one) and
  // the translated copy: 2 + 2 + 6 + 1 = 11 pieces, not one per triangle (20 + 1).
  auto l = Polygon({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}, std::nullopt).value;
  PolyMesh prism;
  {
    // extrude by hand through Polyhedron-free route: reuse Hull-free LinearExtrude
  }
  auto cube = Cube({1, 1, 1}, false).value;
  std::vector<Vec3> pts;
  PolyMesh lmesh;
  lmesh.vertices = {{0, 0, 0}, {3, 0, 0}, {3, 1, 0}, {1, 1, 0}, {1, 3, 0}, {0, 3, 0},
                    {0, 0, 1}, {3, 0, 1}, {3, 1, 1}, {1, 1, 1}, {1, 3, 1}, {0, 3, 1}};
  lmesh.faces = {{5, 4, 3, 0}, {3, 2, 1, 0}, {6, 7, 8, 9}, {6, 9, 10, 11}};
  for (uint32_t i = 0; i < 6; ++i) lmesh.faces.push_back({i, (i + 1) % 6, (i + 1) % 6 + 6, i + 6});
  ExpectClosed(lmesh);
  EXPECT_FALSE(IsConvex(lmesh));
  EXPECT_DOUBLE_EQ(Volume(lmesh), 5);
  auto r = Minkowski(lmesh, cube);
  ASSERT_TRUE(r.Ok()) << r.error;
  EXPECT_EQ(Triangulate(lmesh).triangles.size(), 20u);
  EXPECT_EQ(r.value.size(), 11u);
  for (const auto& piece : r.value) ExpectClosed(piece);
  // Both orders give the same pieces count (commutative).
  EXPECT_EQ(Minkowski(cube, lmesh).value.size(), r.value.size());
  EXPECT_FALSE(Minkowski(lmesh, lmesh).Ok());
  (void)l;
  (void)prism;
  (void)pts;
}

TEST(Triangulate, SquareWithHoleUsesEveryVertex) {
  auto s =
      Boolean2d(Op2d::kDifference, {Square({4, 4}, true).value, Square({2, 2}, true).value}).value;
  ASSERT_EQ(s.outlines.size(), 2u);
  auto tris = TriangulateShape(s);
  EXPECT_EQ(tris.size(), 8u);  // n + 2h - 2 = 8 + 2 - 2
  double area = 0;
  std::vector<Vec2> flat;
  for (const auto& o : s.outlines) flat.insert(flat.end(), o.vertices.begin(), o.vertices.end());
  for (const auto& t : tris) {
    const Vec2 &a = flat[t[0]], &b = flat[t[1]], &c = flat[t[2]];
    double ar = ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
    EXPECT_GT(ar, 0);
    area += ar;
  }
  EXPECT_DOUBLE_EQ(area, 12);
}

TEST(Triangulate, ManyHolesAndNonConvexOuter) {
  // Comb-shaped outer with 3 holes in its body.
  std::vector<Vec2> pts = {{0, 0}, {10, 0}, {10, 6}, {8, 6}, {8, 3}, {6, 3},
                           {6, 6}, {4, 6},  {4, 3},  {2, 3}, {2, 6}, {0, 6}};
  std::vector<std::vector<int64_t>> paths = {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}};
  for (int h = 0; h < 3; ++h) {
    int64_t b = pts.size();
    double x = 1 + 3 * h;
    pts.insert(pts.end(), {{x, 1}, {x + 1, 1}, {x + 1, 2}, {x, 2}});
    paths.push_back({b, b + 1, b + 2, b + 3});
  }
  auto s = Polygon(pts, paths).value;
  auto tris = TriangulateShape(s);
  size_t n = 0;
  for (const auto& o : s.outlines) n += o.vertices.size();
  EXPECT_EQ(tris.size(), n + 2 * 3 - 2);
  std::vector<Vec2> flat;
  for (const auto& o : s.outlines) flat.insert(flat.end(), o.vertices.begin(), o.vertices.end());
  double area = 0;
  for (const auto& t : tris) {
    const Vec2 &a = flat[t[0]], &b = flat[t[1]], &c = flat[t[2]];
    area += ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
  }
  EXPECT_DOUBLE_EQ(area, 60 - 2 * 6 - 3);  // two notches of 2×3, three unit×1 holes
}

TEST(Projection, ShadowAndCutMatchOpenScad) {
  // OpenSCAD: projection(cut=true) translate([0,0,-1]) cylinder(h=2, r1=2, r2=1, $fn=8).
  auto cyl = Cylinder(2, 2, 1, false, {8, 2, 12}).value;
  for (auto& v : cyl.vertices) v[2] -= 1;
  auto cut = Projection(cyl, true);
  ASSERT_TRUE(cut.Ok());
  auto want = ReadSvg(DataPath("2d_projection_cut.svg"));
  ASSERT_EQ(cut.value.outlines.size(), want.size());
  ASSERT_EQ(cut.value.outlines[0].vertices.size(), want[0].vertices.size());
  EXPECT_NEAR(SignedArea(cut.value), SignedArea(want[0]), 1e-4);
  // Shadow of a cube rotated by [30,20,0]: compare the area with OpenSCAD's outline.
  auto cube = Cube({1, 2, 3}, false).value;
  // OpenSCAD's rotate([30,20,0]) matrix (Ry·Rx, exact-degree trig).
  double sx = SinDeg(30), cx = CosDeg(30), sy = SinDeg(20), cy = CosDeg(20);
  double M[3][3] = {{cy, sx * sy, cx * sy}, {0, cx, -sx}, {-sy, cy * sx, cx * cy}};
  for (auto& v : cube.vertices) {
    Vec3 p = v;
    for (int i = 0; i < 3; ++i) v[i] = M[i][0] * p[0] + M[i][1] * p[1] + M[i][2] * p[2];
  }
  auto shadow = Projection(cube, false);
  ASSERT_TRUE(shadow.Ok());
  auto want2 = ReadSvg(DataPath("2d_projection.svg"));
  ASSERT_EQ(shadow.value.outlines.size(), want2.size());
  EXPECT_EQ(shadow.value.outlines[0].vertices.size(), want2[0].vertices.size());
  EXPECT_NEAR(SignedArea(shadow.value), SignedArea(want2[0]), 1e-4);
  for (size_t i = 0; i < want2[0].vertices.size(); ++i)
    for (int k = 0; k < 2; ++k)
      EXPECT_TRUE(SamePrinted(shadow.value.outlines[0].vertices[i][k], want2[0].vertices[i][k]))
          << i << " " << k << " " << shadow.value.outlines[0].vertices[i][k] << " "
          << want2[0].vertices[i][k];
  for (size_t i = 0; i < want[0].vertices.size(); ++i)
    for (int k = 0; k < 2; ++k)
      EXPECT_TRUE(SamePrinted(cut.value.outlines[0].vertices[i][k], want[0].vertices[i][k]))
          << i << " " << k << " " << cut.value.outlines[0].vertices[i][k] << " "
          << want[0].vertices[i][k];
  // A cube lying on z = 0 is cut at its bottom face.
  auto onFloor = Projection(Cube({1, 1, 1}, false).value, true);
  EXPECT_NEAR(SignedArea(onFloor.value), 1, 1e-9);
}

// Random unions/differences of squares and circles, as Clipper returns them (touching
// vertices, holes, islands in holes): the caps must cover the area exactly and the extrusion
// must be closed.
TEST(Triangulate, RandomClipperShapesExtrudeClosed) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> pos(-5, 5), size(0.5, 3);
  std::uniform_int_distribution<int> fn(3, 12);
  for (int iter = 0; iter < 300; ++iter) {  // 3000 checked once by hand
    std::vector<Polygon2d> add, sub;
    for (int k = 0; k < 9; ++k) {
      Polygon2d p = k % 2 ? Circle(size(rng), {double(fn(rng)), 2, 12}).value
                          : Square({size(rng), size(rng)}, true).value;
      double x = pos(rng), y = pos(rng);
      if (iter % 2) x = std::round(x * 2) / 2, y = std::round(y * 2) / 2;  // touching vertices
      p = Transform(p, {1, 0, x, 0, 1, y}).value;
      (k < 5 ? add : sub).push_back(p);
    }
    Polygon2d u = Boolean2d(Op2d::kUnion, add).value;
    std::vector<Polygon2d> d = {u};
    d.insert(d.end(), sub.begin(), sub.end());
    Polygon2d s = Boolean2d(Op2d::kDifference, d).value;
    if (s.Empty()) continue;
    auto tris = TriangulateShape(s);
    std::vector<Vec2> flat;
    for (const auto& o : s.outlines) flat.insert(flat.end(), o.vertices.begin(), o.vertices.end());
    double area = 0;
    for (const auto& t : tris) {
      const Vec2 &a = flat[t[0]], &b = flat[t[1]], &c = flat[t[2]];
      double ar = ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
      EXPECT_GT(ar, 0) << "iteration " << iter;  // no flipped or flat triangle: no overlap
      area += ar;
    }
    EXPECT_NEAR(area, SignedArea(s), 1e-9 * (1 + std::fabs(SignedArea(s)))) << "iteration " << iter;
    LinearExtrudeParams p;
    p.height = 1;
    p.twist = iter % 3 ? 0 : 40;
    auto m = LinearExtrude(s, p);
    ASSERT_TRUE(m.Ok());
    ExpectClosed(m.value);
    if (p.twist == 0) {
      EXPECT_NEAR(Volume(m.value), SignedArea(s), 1e-9 * (1 + SignedArea(s)));
    }
  }
}

TEST(Triangulate, GridOfHoles) {
  // 20×20 octagonal holes in a square: every bridge must avoid the holes not yet bridged.
  std::vector<Polygon2d> shapes = {Square({20, 20}, false).value};
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      shapes.push_back(
          Transform(Circle(0.3, {8, 2, 12}).value, {1, 0, i + 0.5, 0, 1, j + 0.5}).value);
  auto s = Boolean2d(Op2d::kDifference, shapes).value;
  ASSERT_EQ(s.outlines.size(), 401u);
  auto tris = TriangulateShape(s);
  EXPECT_EQ(tris.size(), 4 + 400 * 8 + 2 * 400 - 2u);
  std::vector<Vec2> flat;
  for (const auto& o : s.outlines) flat.insert(flat.end(), o.vertices.begin(), o.vertices.end());
  double area = 0;
  size_t flipped = 0;
  for (const auto& t : tris) {
    const Vec2 &a = flat[t[0]], &b = flat[t[1]], &c = flat[t[2]];
    double ar = ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
    flipped += ar <= 0;
    area += ar;
  }
  EXPECT_EQ(flipped, 0u);
  EXPECT_NEAR(area, SignedArea(s), 1e-9);
}

TEST(Hull3D, ShuffledGridWithInexactSteps) {
  // 11³ points on a 0.1 grid (not exact in binary): faces full of coplanar and collinear
  // points; only the 8 corners survive.
  std::vector<Vec3> pts;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j)
      for (int k = 0; k <= 10; ++k) pts.push_back({i * 0.1, j * 0.1, k * 0.1});
  std::mt19937 rng(3);
  std::shuffle(pts.begin(), pts.end(), rng);
  auto h = Hull3D(pts);
  ASSERT_TRUE(h.Ok());
  EXPECT_EQ(h.value.vertices.size(), 8u);
  EXPECT_EQ(h.value.faces.size(), 12u);
  ExpectClosed(h.value);
  EXPECT_NEAR(Volume(h.value), 1.0, 1e-12);
}

// Outlines that touch themselves at a vertex (Clipper's even-odd output for a pentagram; a
// hole meeting its outer at one corner): no folded (negative) or overlapping triangles, the
// triangles cover exactly the outline's area, and the extrusion's volume is that area.
TEST(Triangulate, PinchedOutlines) {
  auto check = [](const std::vector<Vec2>& ring, double want) {
    Polygon2d s;
    s.outlines.push_back(Outline2d{ring, true});
    s.sanitized = true;
    auto tris = TriangulateShape(s);
    double area = 0;
    for (const auto& t : tris) {
      const Vec2 &a = ring[t[0]], &b = ring[t[1]], &c = ring[t[2]];
      double ar = ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
      EXPECT_GE(ar, 0) << a[0] << "," << a[1] << " " << b[0] << "," << b[1] << " " << c[0] << "," << c[1];
      area += ar;
    }
    EXPECT_NEAR(area, want, 1e-9);
    LinearExtrudeParams p;
    p.height = 1;
    auto m = LinearExtrude(s, p);
    ASSERT_TRUE(m.Ok());
    EXPECT_NEAR(Volume(m.value), want, 1e-9);
  };
  // Two points of a pentagram meeting at (-5.729..., 0).
  check({{-1.7705078125, -5.449066162109375}, {-5.7294921875, 0}, {-1.7705078125, 5.449066162109375},
         {-12.13525390625, 8.8167724609375}, {-5.7294921875, 0}, {-12.13525390625, -8.8167724609375}},
        69.81088383495808);
  // A square with a triangular hole touching its top edge at (4, 8).
  check({{8, 8}, {4, 8}, {6, 4}, {2, 4}, {4, 8}, {0, 8}, {0, 0}, {8, 0}}, 64 - 8);
}
