// tests/geom/openscad_compat_test.cpp — every model of tests/data/geom/cases.txt built with
// bspcsg_geom and compared with OpenSCAD 2021.01's export of the same source.
//
// Comparison: numbers at OpenSCAD's print precision (6 significant digits), counts exactly.
//  * kExact: vertex list in the same order, faces with the same indices (primitives, full
//    rotate_extrude: OpenSCAD's OFF exporter numbers vertices by first appearance, as we do).
//  * kCaps: extrusions with caps. OpenSCAD triangulates caps with libtess2, we by ear clipping:
//    same vertex set (compared sorted), same face count, the side-wall faces (all faces after
//    the caps) identical by coordinates and order, same volume.
//  * kHull: hull()/minkowski() of convex operands (OpenSCAD: CGAL hull, triangulated): same
//    sorted vertex set, same face count, same volume.
//  * 2D (SVG): outlines in the same order, each with the same vertices from the same start.
#include <algorithm>
#include <functional>
#include <map>

#include "geom/extrude.h"
#include "geom/hull3d.h"
#include "geom/minkowski.h"
#include "geom/ops2d.h"
#include "geom/primitives.h"
#include "geom/triangulate.h"
#include "geom_test_util.h"

using namespace bspcsg;
using namespace bspcsg::geom;
using namespace geomtest;

namespace {

enum class Mode { kExact, kCaps, kHull };
struct Case3 {
  std::function<Result<PolyMesh>()> build;
  Mode mode = Mode::kExact;
  size_t caps = 0;     // kCaps: leading cap faces (ours and OpenSCAD's)
  bool ridge = false;  // one zero top scale: our wall faces gain the ridge vertices
};

FragmentParams Fn(double fn) { return {fn, 2, 12}; }
FragmentParams FaFs(double fa, double fs) { return {0, fs, fa}; }
const FragmentParams kDefault{};

Polygon2d Must(Result<Polygon2d> r) {
  EXPECT_TRUE(r.Ok()) << r.error;
  return r.value;
}
Polygon2d Translate(const Polygon2d& p, double x, double y) {
  return Must(Transform(p, {1, 0, x, 0, 1, y}));
}

// Linear extrusion case: caps = bottom + (top unless a scale is 0) triangles.
Case3 Lin(std::function<Polygon2d()> shape, LinearExtrudeParams p) {
  Case3 c;
  c.mode = Mode::kCaps;
  c.build = [shape, p]() { return LinearExtrude(shape(), p); };
  Polygon2d s = shape();
  size_t tris = TriangulateShape(s).size();
  c.caps = tris * ((p.scaleX > 0 && p.scaleY > 0) ? 2 : 1);
  c.ridge = (p.scaleX == 0) != (p.scaleY == 0);
  return c;
}
Case3 Rot(std::function<Polygon2d()> shape, RotateExtrudeParams p) {
  Case3 c;
  c.build = [shape, p]() { return RotateExtrude(shape(), p); };
  if (p.angle != 360) {
    c.mode = Mode::kCaps;
    c.caps = 2 * TriangulateShape(shape()).size();
  }
  return c;
}
LinearExtrudeParams LinP(double h, double twist = 0, int slices = 0, double sx = 1, double sy = 1,
                         bool center = false, FragmentParams fp = {}) {
  LinearExtrudeParams p;
  p.height = h, p.twist = twist, p.slices = slices, p.scaleX = sx, p.scaleY = sy;
  p.center = center, p.fp = fp;
  return p;
}

std::map<std::string, Case3> Cases3() {
  std::map<std::string, Case3> m;
  auto prim = [&](const char* name, std::function<Result<PolyMesh>()> f) { m[name] = {f}; };
  prim("sphere_fn6", [] { return Sphere(1, Fn(6)); });
  prim("sphere_fn5", [] { return Sphere(1, Fn(5)); });
  prim("sphere_fn3_r2", [] { return Sphere(2, Fn(3)); });
  prim("sphere_default_r1", [] { return Sphere(1, kDefault); });
  prim("sphere_default_r10", [] { return Sphere(10, kDefault); });
  prim("sphere_fa5_fs05_r5", [] { return Sphere(5, FaFs(5, 0.5)); });
  prim("sphere_fn7p5", [] { return Sphere(0.5, Fn(7.5)); });
  prim("sphere_fn2", [] { return Sphere(1, Fn(2)); });
  prim("sphere_fa30_fs1_r3", [] { return Sphere(3, FaFs(30, 1)); });
  prim("sphere_tiny", [] { return Sphere(1e-7, kDefault); });
  prim("sphere_fn1", [] { return Sphere(1, Fn(1)); });
  prim("sphere_fn24_r7", [] { return Sphere(7, Fn(24)); });
  prim("cylinder_fn4", [] { return Cylinder(2, 1, 1, false, Fn(4)); });
  prim("cylinder_cone_fn5", [] { return Cylinder(2, 1, 0, false, Fn(5)); });
  prim("cylinder_invcone_fn6", [] { return Cylinder(2, 0, 2, false, Fn(6)); });
  prim("cylinder_frustum_center", [] { return Cylinder(3, 2, 1, true, FaFs(10, 0.5)); });
  prim("cylinder_default_r10", [] { return Cylinder(5, 10, 10, false, kDefault); });
  prim("cylinder_fn3", [] { return Cylinder(1, 3, 3, false, Fn(3)); });
  prim("cylinder_default_small", [] { return Cylinder(1, 0.3, 0.3, false, kDefault); });
  prim("cylinder_fs_limited", [] { return Cylinder(4, 4, 4, false, FaFs(1, 1.5)); });
  prim("cube_123", [] { return Cube({1, 2, 3}, false); });
  prim("cube_center", [] { return Cube({2, 2, 2}, true); });
  prim("polyhedron_tetra", [] {
    return Polyhedron({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                      {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}});
  });

  m["lin_square"] = Lin([] { return Must(Square({1, 2}, false)); }, LinP(2));
  m["lin_circle_fn16"] = Lin([] { return Must(Circle(5, Fn(16))); }, LinP(3));
  m["lin_twist90_slices1"] = Lin([] { return Must(Square({1, 2}, false)); }, LinP(2, 90, 1));
  m["lin_twist180_default"] = Lin([] { return Must(Circle(2, Fn(8))); }, LinP(10, 180));
  m["lin_twist_neg45_scale"] =
      Lin([] { return Must(Circle(3, Fn(8))); }, LinP(4, -45, 5, 0.5, 0.5));
  m["lin_scale_xy_diag"] = Lin([] { return Must(Square({2, 1}, true)); }, LinP(5, 0, 0, 2, 0.5));
  m["lin_scale0_cone"] = Lin([] { return Must(Circle(1, Fn(7))); }, LinP(3, 0, 0, 0, 0));
  m["lin_scale_y0"] = Lin([] { return Must(Square({1, 2}, false)); }, LinP(2, 30, 2, 0.5, 0));
  m["lin_center_twist360"] = Lin([] { return Translate(Must(Circle(0.5, Fn(6))), 1, 0); },
                                 LinP(6, 360, 0, 1, 1, true, Fn(6)));
  m["lin_hole_twist30"] = Lin(
      [] {
        return Must(
            Boolean2d(Op2d::kDifference, {Must(Square({4, 4}, true)), Must(Square({2, 2}, true))}));
      },
      LinP(2, 30));
  m["lin_conical_default"] =
      Lin([] { return Must(Circle(3, kDefault)); }, LinP(5, 60, 0, 1.5, 1.5));
  m["lin_conical_fs"] = Lin(
      [] {
        return Must(Square({2, 2}, false));
      },
      LinP(5, 100, 0, 0.4, 0.4, false, FaFs(12, 0.5)));
  m["lin_polygon_quant"] = Lin(
      [] {
        return Must(Polygon({{0, 0}, {1.00001, 0}, {0.3, 0.7}, {0, 1}}, std::nullopt));
      },
      LinP(1));
  m["lin_diag_fn"] = Lin([] { return Must(Circle(1, Fn(5))); }, LinP(2, 0, 0, 1, 3, false, Fn(4)));

  auto rp = [](double angle, FragmentParams fp) {
    RotateExtrudeParams p;
    p.angle = angle, p.fp = fp;
    return p;
  };
  m["rot_full_circle"] =
      Rot([] { return Translate(Must(Circle(1, Fn(8))), 2, 0); }, rp(360, Fn(12)));
  m["rot_full_square_fn4"] = Rot(
      [] {
        return Translate(Must(Square({1, 2}, false)), 1, 0);
      },
      rp(360, Fn(4)));
  m["rot_partial90"] = Rot(
      [] {
        return Translate(Must(Square({1, 2}, false)), 1, 0);
      },
      rp(90, Fn(8)));
  m["rot_partial_neg120"] = Rot(
      [] {
        return Translate(Must(Square({1, 2}, false)), 1, 0);
      },
      rp(-120, Fn(9)));
  m["rot_partial270_default"] =
      Rot([] { return Translate(Must(Circle(1, Fn(6))), 3, 0); }, rp(270, kDefault));
  m["rot_negx_full"] = Rot(
      [] {
        return Translate(Must(Square({1, 1}, false)), -3, 0);
      },
      rp(360, Fn(6)));
  m["rot_negx_partial"] = Rot(
      [] {
        return Translate(Must(Square({1, 1}, false)), -3, 0);
      },
      rp(100, Fn(10)));
  m["rot_axis_touch"] = Rot([] { return Must(Square({1, 1}, false)); }, rp(360, Fn(5)));
  m["rot_default_r"] =
      Rot([] { return Translate(Must(Circle(1, FaFs(12, 0.5))), 5, 0); }, rp(360, kDefault));
  auto hull = [&](const char* name, std::function<Result<PolyMesh>()> f) {
    m[name] = {f, Mode::kHull};
  };
  auto moved = [](PolyMesh mesh, Vec3 d) {
    for (Vec3& v : mesh.vertices) v = {v[0] + d[0], v[1] + d[1], v[2] + d[2]};
    return mesh;
  };
  auto points = [](std::vector<PolyMesh> ms) {
    std::vector<Vec3> p;
    for (const auto& m : ms) p.insert(p.end(), m.vertices.begin(), m.vertices.end());
    return p;
  };
  auto one = [](Result<std::vector<PolyMesh>> r) {
    if (!r.Ok()) return Result<PolyMesh>::Fail(r.error);
    if (r.value.size() != 1) return Result<PolyMesh>::Fail("expected one convex piece");
    return Success(r.value[0]);
  };
  hull("hull3d_cube_sphere", [=] {
    return Hull3D(points({Cube({1, 1, 1}, false).value, moved(Sphere(1, Fn(8)).value, {2, 0, 0})}));
  });
  hull("hull3d_cylinders", [=] {
    return Hull3D(points({Cylinder(1, 1, 1, false, Fn(6)).value,
                          moved(Cylinder(1, 0.5, 0.5, false, Fn(5)).value, {0, 3, 2})}));
  });
  hull("minkowski_cube_sphere", [=] {
    return one(Minkowski(Cube({2, 1, 1}, false).value, Sphere(0.5, Fn(8)).value));
  });
  hull("minkowski_cube_cylinder", [=] {
    return one(Minkowski(Cube({1, 1, 1}, true).value, Cylinder(1, 1, 1, false, Fn(6)).value));
  });
  auto holed = [](double r1, double r2, FragmentParams f1, FragmentParams f2, bool squares) {
    return [=] {
      Polygon2d a = squares ? Must(Square({r1, r1}, true)) : Must(Circle(r1, f1));
      Polygon2d b = squares ? Must(Square({r2, r2}, true)) : Must(Circle(r2, f2));
      return Must(Boolean2d(Op2d::kDifference, {Translate(a, 3, 0), Translate(b, 3, 0)}));
    };
  };
  m["rot_full_hole"] = Rot(holed(2, 1, {}, {}, true), rp(360, Fn(8)));
  m["rot_polygon"] = Rot(
      [] {
        return Must(Polygon({{1, 0}, {2, 0}, {1.5, 1}}, std::nullopt));
      },
      rp(360, Fn(7)));
  m["rot_partial_hole"] = Rot(holed(1, 0.5, Fn(8), Fn(6), false), rp(135, Fn(16)));
  m["lin_union_circles"] = Lin(
      [] {
        return Must(Boolean2d(Op2d::kUnion,
                              {Must(Circle(1, Fn(8))), Translate(Must(Circle(1, Fn(8))), 1, 0)}));
      },
      LinP(2, 20, 3));
  m["lin_offset_scale"] = Lin(
      [] {
        OffsetParams o;
        o.amount = 0.5, o.fp = Fn(8);
        return Must(Offset(Must(Square({1, 1}, false)), o));
      },
      LinP(1, 0, 2, 0.5, 2));
  return m;
}

std::map<std::string, std::function<Result<Polygon2d>()>> Cases2() {
  std::map<std::string, std::function<Result<Polygon2d>()>> m;
  m["2d_circle_fn5"] = [] { return Circle(1, Fn(5)); };
  m["2d_circle_default_r10"] = [] { return Circle(10, kDefault); };
  m["2d_circle_fa7_fs03"] = [] { return Circle(3, FaFs(7, 0.3)); };
  m["2d_square_center"] = [] { return Square({2, 3}, true); };
  auto off = [](double amount, bool round, bool chamfer, FragmentParams fp) {
    OffsetParams p;
    p.amount = amount, p.round = round, p.chamfer = chamfer, p.fp = fp;
    return p;
  };
  m["2d_offset_r"] = [=] {
    return Offset(Must(Square({2, 2}, false)), off(1, true, false, Fn(8)));
  };
  m["2d_offset_r_default"] = [=] {
    return Offset(Must(Square({3, 1}, false)), off(0.5, true, false, kDefault));
  };
  m["2d_offset_delta"] = [=] {
    return Offset(Must(Polygon({{0, 0}, {4, 0}, {2, 1}, {4, 3}, {0, 3}}, std::nullopt)),
                  off(0.5, false, false, kDefault));
  };
  m["2d_offset_chamfer"] = [=] {
    return Offset(Must(Square({2, 2}, false)), off(0.5, false, true, kDefault));
  };
  m["2d_offset_neg"] = [=] {
    return Offset(Must(Circle(2, Fn(12))), off(-0.5, true, false, Fn(12)));
  };
  m["2d_difference"] = [] {
    return Boolean2d(Op2d::kDifference, {Must(Square({4, 4}, true)), Must(Circle(1, Fn(6)))});
  };
  m["2d_union"] = [] {
    return Boolean2d(Op2d::kUnion,
                     {Must(Circle(1, Fn(8))), Translate(Must(Circle(1, Fn(8))), 1, 0)});
  };
  m["2d_intersection"] = [] {
    return Boolean2d(Op2d::kIntersection,
                     {Must(Square({2, 2}, false)), Translate(Must(Circle(1.5, Fn(10))), 1, 1),
                      Must(Square({3, 1.5}, false))});
  };
  m["2d_hull"] = [] {
    return Hull2d({Must(Circle(1, Fn(6))), Translate(Must(Square({1, 1}, false)), 3, 1)});
  };
  m["2d_polygon_holes"] = [] {
    return Polygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {2, 2}, {8, 2}, {8, 8}, {2, 8}},
                   std::vector<std::vector<int64_t>>{{0, 1, 2, 3}, {4, 5, 6, 7}});
  };
  m["2d_minkowski_square_circle"] = [] {
    return Minkowski2d({Must(Square({3, 1}, false)), Must(Circle(0.5, Fn(8)))});
  };
  m["2d_minkowski_hole"] = [] {
    return Minkowski2d({Must(Boolean2d(Op2d::kDifference,
                                       {Must(Square({6, 6}, true)), Must(Square({4, 4}, true))})),
                        Must(Square({0.5, 0.5}, true))});
  };
  m["2d_minkowski_three"] = [] {
    return Minkowski2d({Must(Square({1, 1}, false)), Must(Circle(0.3, Fn(6))),
                        Must(Polygon({{0, 0}, {1, 0}, {0, 1}}, std::nullopt))});
  };
  m["2d_mirror"] = [] { return Transform(Must(Circle(1, Fn(5))), {-1, 0, 0, 0, 1, 0}); };
  return m;
}

// OpenSCAD's minkowski() output passes through CGAL Nef conversions that move vertices by up to
// ~1e-6 from the exact sums (which we output); both sides are rounded to 6 digits before the
// sorted comparison, so those cases allow print rounding twice plus that drift.
constexpr double kLooseTolerance = 1.2e-5;
void CompareVertex(const Vec3& ours, const Vec3& theirs, const std::string& what,
                   bool loose = false) {
  for (int k = 0; k < 3; ++k)
    EXPECT_TRUE(loose ? std::fabs(ours[k] - theirs[k]) <=
                            kLooseTolerance * std::max(1.0, std::fabs(theirs[k]))
                      : SamePrinted(ours[k], theirs[k]))
        << what << " coord " << k << ": ours " << ours[k] << " openscad " << theirs[k];
}

// kCaps canonical form: vertices merged when they print alike. OpenSCAD rotates the end cap of
// a partial rotate_extrude with a matrix, so its points can differ from the last ring's in the
// last bit (duplicates in its OFF); we use the ring's points so the mesh is closed.
PolyMesh MergePrinted(const PolyMesh& m) {
  std::map<std::string, uint32_t> index;
  std::vector<uint32_t> remap(m.vertices.size());
  PolyMesh out;
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    std::ostringstream s;
    s << m.vertices[i][0] + 0.0 << ' ' << m.vertices[i][1] + 0.0 << ' ' << m.vertices[i][2] + 0.0;
    auto [it, added] = index.try_emplace(s.str(), static_cast<uint32_t>(out.vertices.size()));
    if (added) out.vertices.push_back(m.vertices[i]);
    remap[i] = it->second;
  }
  for (const auto& f : m.faces) {
    std::vector<uint32_t> g;
    for (uint32_t i : f) g.push_back(remap[i]);
    out.faces.push_back(g);
  }
  return out;
}

class OpenScad3d : public ::testing::TestWithParam<std::string> {};
class OpenScad2d : public ::testing::TestWithParam<std::string> {};

TEST_P(OpenScad3d, SameTessellation) {
  static const auto cases = Cases3();
  const Case3& c = cases.at(GetParam());
  PolyMesh want;
  ASSERT_TRUE(ReadOff(DataPath(GetParam() + ".off"), &want)) << GetParam();
  // Canonical form: OpenSCAD keeps faces that degenerate when coincident points merge (rings
  // on the rotation axis); we drop them, after numbering vertices over all faces as it does.
  std::erase_if(want.faces, [](std::vector<uint32_t>& f) {
    std::vector<uint32_t> g;
    for (uint32_t i : f)
      if (g.empty() || g.back() != i) g.push_back(i);
    while (g.size() > 1 && g.front() == g.back()) g.pop_back();
    f = g;
    return f.size() < 3;
  });
  Result<PolyMesh> got = c.build();
  ASSERT_TRUE(got.Ok()) << got.error;
  ExpectClosed(got.value);
  if (c.mode == Mode::kCaps) want = MergePrinted(want);
  const PolyMesh m = c.mode == Mode::kCaps ? MergePrinted(got.value) : got.value;
  ASSERT_EQ(m.vertices.size(), want.vertices.size());
  ASSERT_EQ(m.faces.size(), want.faces.size());
  if (c.mode == Mode::kExact) {
    for (size_t i = 0; i < m.vertices.size(); ++i)
      CompareVertex(m.vertices[i], want.vertices[i], "vertex " + std::to_string(i));
    for (size_t f = 0; f < m.faces.size(); ++f)
      EXPECT_EQ(m.faces[f], want.faces[f]) << "face " << f;
  } else {
    if (c.mode == Mode::kHull) {
      EXPECT_NEAR(Volume(m), Volume(want), 1e-4 * std::fabs(Volume(want)));
    }
    // Sort both lists by the printed (6-digit) value, so that equal prints line up.
    auto sorted = [](std::vector<Vec3> v) {
      for (Vec3& p : v)
        for (double& x : p) {
          std::ostringstream s;
          s << x;
          x = std::stod(s.str()) + 0.0;
        }
      std::sort(v.begin(), v.end());
      return v;
    };
    std::vector<Vec3> a = sorted(m.vertices), b = sorted(want.vertices);
    bool loose = GetParam().rfind("minkowski", 0) == 0;
    for (size_t i = 0; i < a.size(); ++i)
      CompareVertex(a[i], b[i], "sorted vertex " + std::to_string(i), loose);
    for (size_t f = c.caps; c.mode == Mode::kCaps && f < m.faces.size(); ++f) {
      if (c.ridge && m.faces[f].size() > want.faces[f].size()) continue;  // split ridge edge
      ASSERT_EQ(m.faces[f].size(), want.faces[f].size()) << "face " << f;
      for (size_t k = 0; k < m.faces[f].size(); ++k)
        CompareVertex(m.vertices[m.faces[f][k]], want.vertices[want.faces[f][k]],
                      "side face " + std::to_string(f) + " vertex " + std::to_string(k));
    }
    if (c.mode == Mode::kCaps) {
      EXPECT_NEAR(Volume(m), Volume(want), 1e-4 * std::fabs(Volume(want)) + 1e-9);
    }
  }
}

TEST_P(OpenScad2d, SameOutlines) {
  static const auto cases = Cases2();
  std::vector<Outline2d> want = ReadSvg(DataPath(GetParam() + ".svg"));
  Result<Polygon2d> got = cases.at(GetParam())();
  ASSERT_TRUE(got.Ok()) << got.error;
  ASSERT_EQ(got.value.outlines.size(), want.size());
  for (size_t o = 0; o < want.size(); ++o) {
    const auto& gv = got.value.outlines[o].vertices;
    ASSERT_EQ(gv.size(), want[o].vertices.size()) << "outline " << o;
    for (size_t i = 0; i < gv.size(); ++i)
      for (int k = 0; k < 2; ++k)
        EXPECT_TRUE(SamePrinted(gv[i][k], want[o].vertices[i][k]))
            << "outline " << o << " vertex " << i << " coord " << k << ": ours " << gv[i][k]
            << " openscad " << want[o].vertices[i][k];
  }
}

std::vector<std::string> Names3() {
  std::vector<std::string> n;
  for (const auto& [k, v] : Cases3()) n.push_back(k);
  return n;
}
std::vector<std::string> Names2() {
  std::vector<std::string> n;
  for (const auto& [k, v] : Cases2()) n.push_back(k);
  return n;
}

INSTANTIATE_TEST_SUITE_P(Geom, OpenScad3d, ::testing::ValuesIn(Names3()),
                         [](const auto& info) { return info.param; });
INSTANTIATE_TEST_SUITE_P(Geom, OpenScad2d, ::testing::ValuesIn(Names2()),
                         [](const auto& info) { return info.param; });

// Every case of cases.txt has a builder here (so regenerated data is never silently unused).
TEST(OpenScadData, EveryCaseHasABuilder) {
  auto c3 = Cases3();
  auto c2 = Cases2();
  std::istringstream in(ReadText(DataPath("cases.txt")));
  std::string line;
  size_t n = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::string name = line.substr(0, line.find('|'));
    if (name == "2d_projection" || name == "2d_projection_cut") continue;  // ops_test.cpp
    ++n;
    EXPECT_TRUE(c3.count(name) || c2.count(name)) << name;
  }
  EXPECT_EQ(n, c3.size() + c2.size());
  EXPECT_GE(n, 40u);
}

}  // namespace
