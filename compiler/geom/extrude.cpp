// geom/extrude.cpp — linear_extrude (slices, twist, scale) and rotate_extrude (full, partial)
// following OpenSCAD 2021.01's construction face by face (see extrude.h for the caps).
#include "geom/extrude.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "geom/predicates.h"
#include "geom/soup.h"
#include "geom/triangulate.h"

namespace bspcsg::geom {
namespace {

std::string Num(double v) {  // "%g": a slice count of 1e300 is not 300 digits
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
constexpr double kGridFine = 0.00000095367431640625;  // 2^-20: OpenSCAD's GRID_FINE
constexpr double kDegToRad = M_PI / 180.0;

size_t VertexCount(const Polygon2d& s) {
  size_t n = 0;
  for (const Outline2d& o : s.outlines) n += o.vertices.size();
  return n;
}

// Scaling(sx, sy) * rotate_degrees(-rot) as Eigen evaluates it: matrix first, then M·v + 0.
struct SliceTransform {
  double m00, m01, m10, m11;
  SliceTransform(double sx, double sy, double rot) {
    double c = CosDeg(-rot), s = SinDeg(-rot);
    m00 = sx * c;
    m01 = sx * -s;
    m10 = sy * s;
    m11 = sy * c;
  }
  Vec2 operator()(const Vec2& v) const {
    return {(m00 * v[0] + m01 * v[1]) + 0.0, (m10 * v[0] + m11 * v[1]) + 0.0};
  }
};

// sgn_vdiff: compares lengths, equal within 10 ppm of their mean.
int LengthSign(const Vec2& a, const Vec2& b) {
  constexpr double kRatio = 1e5;
  // Eigen's norm(): sqrt of the squared norm (not hypot, which may differ in the last bit).
  double l1 = std::sqrt(a[0] * a[0] + a[1] * a[1]), l2 = std::sqrt(b[0] * b[0] + b[1] * b[1]);
  double scale = l1 + l2, diff = 2 * std::fabs(l1 - l2) * kRatio;
  return diff > scale ? (l1 < l2 ? -1 : 1) : 0;
}

Vec2 Sub(const Vec2& a, const Vec2& b) { return {a[0] - b[0], a[1] - b[1]}; }

// Calc::get_helix_slices / get_conical_helix_slices / get_diagonal_slices (2021.01), in double
// so that a hostile $fn cannot overflow the int conversion.
double HelixSlices(double rSqr, double height, double twist, double scale, bool conical,
                   const FragmentParams& fp) {
  twist = std::fabs(twist);
  double minSlices = std::max(std::ceil(twist / 120.0), 1.0);
  double r = std::sqrt(rSqr);
  if (r < kGridFine || std::isinf(fp.fn) || std::isnan(fp.fn)) return minSlices;
  if (fp.fn > 0.0)
    return std::max(conical ? std::ceil(twist * fp.fn / 360) : std::ceil(twist / 360.0 * fp.fn),
                    minSlices);
  double faSlices = std::ceil(twist / fp.fa);
  double length;
  if (!conical) {
    double t = twist * kDegToRad, c = height / t;
    length = t * std::sqrt(rSqr + c * c);
  } else {
    double rads = twist * kDegToRad;
    double end = scale > 1 ? rads * scale / (scale - 1) : rads / (1 - scale);
    double start = end - rads, a = r / end;
    auto arch = [&](double th) { return 0.5 * a * (th * std::sqrt(1 + th * th) + std::asinh(th)); };
    double spiral = arch(end) - arch(start);
    length = std::sqrt(spiral * spiral + height * height);
  }
  double fsSlices = std::ceil(length / fp.fs);
  return std::max(std::min(faSlices, fsSlices), minSlices);
}

double DiagonalSlices(double deltaSqr, double height, const FragmentParams& fp) {
  if (std::sqrt(deltaSqr) < kGridFine || std::isinf(fp.fn) || std::isnan(fp.fn)) return 1;
  if (fp.fn > 0.0) return std::max(std::trunc(fp.fn), 1.0);
  return std::max(std::ceil(std::sqrt(deltaSqr + height * height) / fp.fs), 1.0);
}

// Maps the cap triangulation of `shape` through `place` (2D vertex → 3D), reversing if asked.
template <class F>
void AddCap(const Polygon2d& shape, const std::vector<Tri>& tris, bool reverse, F place,
            Soup* soup) {
  std::vector<Vec3> flat;
  for (const Outline2d& o : shape.outlines)
    for (size_t i = 0; i < o.vertices.size(); ++i) flat.push_back(place(o, i));
  for (const Tri& t : tris) {
    if (reverse)
      soup->push_back({flat[t[2]], flat[t[1]], flat[t[0]]});
    else
      soup->push_back({flat[t[0]], flat[t[1]], flat[t[2]]});
  }
}

// With exactly one zero top scale the top level is a line (a ridge) and the walls' top edges
// overlap along it with different end points (T-junctions; OpenSCAD leaves them). Inserting
// every ridge vertex that lies inside a wall's ridge edge makes the mesh closed by index; the
// faces stay planar polygons (the inserted vertices are collinear with their edge).
void SplitRidgeEdges(PolyMesh* mesh, double z) {
  std::vector<uint32_t> ridge;
  for (uint32_t i = 0; i < mesh->vertices.size(); ++i)
    if (mesh->vertices[i][2] == z) ridge.push_back(i);
  auto xy = [&](uint32_t i) { return Vec2{mesh->vertices[i][0], mesh->vertices[i][1]}; };
  for (auto& face : mesh->faces) {
    std::vector<uint32_t> out;
    for (size_t k = 0; k < face.size(); ++k) {
      uint32_t u = face[k], v = face[(k + 1) % face.size()];
      out.push_back(u);
      if (mesh->vertices[u][2] != z || mesh->vertices[v][2] != z) continue;
      Vec2 a = xy(u), b = xy(v);
      std::vector<std::pair<double, uint32_t>> inside;
      for (uint32_t w : ridge) {
        if (w == u || w == v) continue;
        Vec2 c = xy(w);
        if (pred::Orient2d(a, b, c) != 0) continue;
        double t = (c[0] - a[0]) * (b[0] - a[0]) + (c[1] - a[1]) * (b[1] - a[1]);
        double len = (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]);
        if (t > 0 && t < len && c != a && c != b) inside.push_back({t, w});
      }
      std::sort(inside.begin(), inside.end());
      for (const auto& [t, w] : inside) out.push_back(w);
    }
    face = std::move(out);
  }
}

}  // namespace

Result<int> LinearExtrudeSlices(const Polygon2d& shape, const LinearExtrudeParams& p) {
  double sx = std::max(p.scaleX, 0.0), sy = std::max(p.scaleY, 0.0);
  double n = 1;
  if (p.slices > 0) {
    n = p.slices;
  } else if (p.twist != 0) {
    double rSqr = 0;
    for (const Outline2d& o : shape.outlines)
      for (const Vec2& v : o.vertices) rSqr = std::fmax(rSqr, v[0] * v[0] + v[1] * v[1]);
    bool conical = !((sx == 1.0 && sy == 1.0) || sx != sy);
    n = HelixSlices(rSqr, p.height, p.twist, sx, conical, p.fp);
  } else if (sx != sy) {
    double dSqr = 0;
    for (const Outline2d& o : shape.outlines)
      for (const Vec2& v : o.vertices) {
        double dx = v[0] - v[0] * sx, dy = v[1] - v[1] * sy;
        dSqr = std::fmax(dSqr, dx * dx + dy * dy);
      }
    n = DiagonalSlices(dSqr, p.height, p.fp);
  }
  if (std::isnan(n)) return Result<int>::Fail("cannot compute the slice count");
  if (n > kMaxSlices)
    return Result<int>::Fail("too many slices: " + Num(n) + " (limit kMaxSlices = " +
                             std::to_string(kMaxSlices) + ")");
  return Success(static_cast<int>(n));
}

Result<PolyMesh> LinearExtrude(const Polygon2d& shape, const LinearExtrudeParams& p) {
  for (double v : {p.height, p.twist, p.scaleX, p.scaleY})
    if (!std::isfinite(v)) return Result<PolyMesh>::Fail("non-finite parameter");
  if (p.height <= 0 || shape.Empty()) return Success(PolyMesh{});
  for (const Outline2d& o : shape.outlines)
    for (const Vec2& v : o.vertices)
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
        return Result<PolyMesh>::Fail("non-finite 2D point");
  Result<int> ns = LinearExtrudeSlices(shape, p);
  if (!ns.Ok()) return Result<PolyMesh>::Fail(ns.error);
  int slices = ns.value;
  if (double vertices = (slices + 1.0) * VertexCount(shape); vertices > kMaxPrimitiveVertices)
    return Result<PolyMesh>::Fail(TooManyVertices(vertices));
  double sx = std::max(p.scaleX, 0.0), sy = std::max(p.scaleY, 0.0);
  double h1 = p.center ? -p.height / 2.0 : 0, h2 = p.center ? p.height / 2.0 : p.height;

  std::vector<Tri> tris = TriangulateShape(shape);
  Soup soup;
  // Bottom: translate_PolySet adds (0, 0, h1), which turns -0 into +0 like the side rings.
  AddCap(
      shape, tris, true,
      [&](const Outline2d& o, size_t i) {
        return Vec3{o.vertices[i][0] + 0.0, o.vertices[i][1] + 0.0, 0.0 + h1};
      },
      &soup);
  // Top (omitted when a scale is 0): OpenSCAD transforms by (scale, −twist) directly; we take
  // the last slice's transform so the cap shares its vertices with the walls bit for bit.
  SliceTransform topT(1 - (1 - sx) * slices / slices, 1 - (1 - sy) * slices / slices,
                      p.twist * slices / slices);
  if (sx > 0 && sy > 0) {
    AddCap(
        shape, tris, false,
        [&](const Outline2d& o, size_t i) {
          Vec2 q = topT(o.vertices[i]);
          return Vec3{q[0] + 0.0, q[1] + 0.0, 0.0 + h2};
        },
        &soup);
  }
  for (int j = 0; j < slices; ++j) {
    double rot1 = p.twist * j / slices, rot2 = p.twist * (j + 1) / slices;
    double z1 = h1 + (h2 - h1) * j / slices, z2 = h1 + (h2 - h1) * (j + 1) / slices;
    SliceTransform t1(1 - (1 - sx) * j / slices, 1 - (1 - sy) * j / slices, rot1);
    double s2x = 1 - (1 - sx) * (j + 1) / slices, s2y = 1 - (1 - sy) * (j + 1) / slices;
    SliceTransform t2(s2x, s2y, rot2);
    bool anyZero = s2x == 0 || s2y == 0, anyNonZero = s2x != 0 || s2y != 0;
    bool backTwist = rot2 <= rot1;
    for (const Outline2d& o : shape.outlines) {
      size_t n = o.vertices.size();
      if (n == 0) continue;
      Vec2 prev1 = t1(o.vertices[0]), prev2 = t2(o.vertices[0]);
      bool flip = (!o.positive) != backTwist;
      for (size_t i = 1; i <= n; ++i) {
        Vec2 curr1 = t1(o.vertices[i % n]), curr2 = t2(o.vertices[i % n]);
        int d = LengthSign(Sub(prev1, curr2), Sub(curr1, prev2));
        bool splitFirst = d == -1 || (d == 0 && !flip);
        Vec3 P1{prev1[0], prev1[1], z1}, C1{curr1[0], curr1[1], z1};
        Vec3 P2{prev2[0], prev2[1], z2}, C2{curr2[0], curr2[1], z2};
        bool second = !anyZero || (anyNonZero && prev2 != curr2);
        if (splitFirst != anyZero) {
          soup.push_back({C1, C2, P1});
          if (second) soup.push_back({P2, P1, C2});
        } else {
          soup.push_back({C1, P2, P1});
          if (second) soup.push_back({C1, C2, P2});
        }
        prev1 = curr1;
        prev2 = curr2;
      }
    }
  }
  PolyMesh mesh = IndexSoup(soup);
  if ((sx == 0) != (sy == 0)) SplitRidgeEdges(&mesh, h2);
  return Success(std::move(mesh));
}

Result<PolyMesh> RotateExtrude(const Polygon2d& shape, const RotateExtrudeParams& p) {
  double angle = p.angle;
  if (!std::isfinite(angle))
    return Result<PolyMesh>::Fail("angle must be finite");
  if (angle <= -360 || angle > 360) angle = 360;
  if (angle == 0 || shape.Empty()) return Success(PolyMesh{});
  double minX = 0, maxX = 0;
  for (const Outline2d& o : shape.outlines)
    for (const Vec2& v : o.vertices) {
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
        return Result<PolyMesh>::Fail("non-finite 2D point");
      minX = std::fmin(minX, v[0]);
      maxX = std::fmax(maxX, v[0]);
      if ((maxX - minX) > maxX && (maxX - minX) > std::fabs(minX)) {
        char buf[160];
        snprintf(buf, sizeof buf,
                 "all points for rotate_extrude() must have the same X coordinate sign (range is "
                 "%.2f -> %.2f)",
                 minX, maxX);
        return Result<PolyMesh>::Fail(buf);
      }
    }
  Result<int> f = Fragments(maxX - minX, p.fp);
  if (!f.Ok()) return Result<PolyMesh>::Fail(f.error);
  int fragments = static_cast<int>(std::fmax(f.value * std::fabs(angle) / 360, 1));
  if (double vertices = (fragments + 1.0) * VertexCount(shape); vertices > kMaxPrimitiveVertices)
    return Result<PolyMesh>::Fail(TooManyVertices(vertices));
  bool full = angle == 360;
  bool flipFaces = (minX >= 0 && angle > 0 && !full) || (minX < 0 && (angle < 0 || full));

  auto ringAngle = [&](int j) {  // polar position of ring j, in OpenSCAD's sin/cos convention
    return full ? -90 + (j % fragments) * 360.0 / fragments : 90 - j * angle / fragments;
  };
  auto ringPoint = [](const Vec2& v, double a) {
    return Vec3{v[0] * SinDeg(a), v[0] * CosDeg(a), v[1]};
  };
  Soup soup;
  if (!full) {
    // Caps at the first and last ring (OpenSCAD rotates the tessellated shape there with
    // exact-degree matrices; the rings' own points are used so the caps share them exactly).
    std::vector<Tri> tris = TriangulateShape(shape);
    double aEnd = ringAngle(fragments);
    AddCap(
        shape, tris, !flipFaces,
        [&](const Outline2d& o, size_t i) { return ringPoint(o.vertices[i], 90); }, &soup);
    AddCap(
        shape, tris, flipFaces,
        [&](const Outline2d& o, size_t i) { return ringPoint(o.vertices[i], aEnd); }, &soup);
  }
  for (const Outline2d& o : shape.outlines) {
    size_t n = o.vertices.size();
    if (n == 0) continue;
    auto fill = [&](double a) {
      std::vector<Vec3> ring(n);
      for (size_t i = 0; i < n; ++i) ring[i] = ringPoint(o.vertices[flipFaces ? n - 1 - i : i], a);
      return ring;
    };
    std::vector<Vec3> r0 = fill(full ? -90 : 90);
    for (int j = 0; j < fragments; ++j) {
      std::vector<Vec3> r1 = fill(ringAngle(j + 1));
      for (size_t i = 0; i < n; ++i) {
        size_t k = (i + 1) % n;
        soup.push_back({r0[k], r1[k], r0[i]});
        soup.push_back({r1[k], r1[i], r0[i]});
      }
      r0 = std::move(r1);
    }
  }
  return Success(IndexSoup(soup));
}

}  // namespace bspcsg::geom
