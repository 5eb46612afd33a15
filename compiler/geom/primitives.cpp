// geom/primitives.cpp — OpenSCAD 2021.01 primitives (primitives.cc), face by face.
// Faces are emitted in OpenSCAD's order and orientation (its insert_vertex prepends, so the
// cycles below are the reversed insertion order), then indexed by first appearance (soup.h).
#include "geom/primitives.h"

#include <algorithm>
#include <clipper.hpp>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "geom/clipper_bridge.h"
#include "geom/soup.h"

namespace bspcsg::geom {
namespace {

bool Finite(double v) { return std::isfinite(v); }

template <class T>
Result<T> Bad(const std::string& what) {
  return Result<T>::Fail(what);
}

}  // namespace

std::vector<Vec2> CirclePoints(double r, int n) {
  std::vector<Vec2> pts(n);
  for (int i = 0; i < n; ++i) {
    double phi = (360.0 * i) / n;
    pts[i] = {r * CosDeg(phi), r * SinDeg(phi)};
  }
  return pts;
}

Result<PolyMesh> Cube(const Vec3& size, bool center) {
  for (double s : size)
    if (!Finite(s)) return Bad<PolyMesh>("size must be finite");
  // A size <= 0 makes nothing (OpenSCAD 2021.01: silently).
  if (size[0] <= 0 || size[1] <= 0 || size[2] <= 0) return Success(PolyMesh{});
  Vec3 lo{0, 0, 0}, hi = size;
  if (center)
    for (int i = 0; i < 3; ++i) lo[i] = -size[i] / 2, hi[i] = size[i] / 2;
  auto corner = [&](int i) -> Vec3 {
    return {i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]};
  };
  // top, bottom, front (y1), right (x2), back (y2), left (x1)
  static constexpr int kFaces[6][4] = {{4, 5, 7, 6}, {2, 3, 1, 0}, {0, 1, 5, 4},
                                       {1, 3, 7, 5}, {3, 2, 6, 7}, {2, 0, 4, 6}};
  Soup soup;
  for (const auto& f : kFaces)
    soup.push_back({corner(f[0]), corner(f[1]), corner(f[2]), corner(f[3])});
  return Success(IndexSoup(soup));
}

Result<PolyMesh> Sphere(double r, const FragmentParams& fp) {
  if (!Finite(r)) return Bad<PolyMesh>("radius must be finite");
  if (r <= 0) return Success(PolyMesh{});  // nothing, as OpenSCAD 2021.01 (silently)
  Result<int> f = Fragments(r, fp);
  if (!f.Ok()) return Bad<PolyMesh>(f.error);
  int n = f.value;
  int rings = (n + 1) / 2;
  if (double(n) * rings > kMaxPrimitiveVertices)
    return Bad<PolyMesh>(TooManyVertices(double(n) * rings));
  std::vector<std::vector<Vec3>> ring(rings);
  for (int i = 0; i < rings; ++i) {
    double phi = (180.0 * (i + 0.5)) / rings;
    double rr = r * SinDeg(phi), z = r * CosDeg(phi);
    for (const Vec2& p : CirclePoints(rr, n)) ring[i].push_back({p[0], p[1], z});
  }
  Soup soup;
  soup.push_back(ring[0]);
  for (int i = 0; i + 1 < rings; ++i) {
    const auto& a = ring[i];
    const auto& b = ring[i + 1];
    for (int k = 0; k < n; ++k) {
      int j = (k + 1) % n;
      soup.push_back({b[k], b[j], a[k]});
      soup.push_back({b[j], a[j], a[k]});
    }
  }
  soup.push_back(std::vector<Vec3>(ring[rings - 1].rbegin(), ring[rings - 1].rend()));
  return Success(IndexSoup(soup));
}

Result<PolyMesh> Cylinder(double h, double r1, double r2, bool center, const FragmentParams& fp) {
  if (!Finite(h) || !Finite(r1) || !Finite(r2))
    return Bad<PolyMesh>("height and radii must be finite");
  // A height <= 0 or a negative radius makes nothing (OpenSCAD 2021.01: silently).
  if (h <= 0 || r1 < 0 || r2 < 0 || (r1 == 0 && r2 == 0)) return Success(PolyMesh{});
  Result<int> f = Fragments(std::fmax(r1, r2), fp);
  if (!f.Ok()) return Bad<PolyMesh>(f.error);
  int n = f.value;
  double z1 = center ? -h / 2 : 0, z2 = center ? h / 2 : h;
  std::vector<Vec3> bot, top;
  for (const Vec2& p : CirclePoints(r1, n)) bot.push_back({p[0], p[1], z1});
  for (const Vec2& p : CirclePoints(r2, n)) top.push_back({p[0], p[1], z2});
  Soup soup;
  for (int k = 0; k < n; ++k) {
    int j = (k + 1) % n;
    if (r1 == r2) {
      soup.push_back({bot[j], top[j], top[k], bot[k]});
    } else {
      if (r1 > 0) soup.push_back({bot[j], top[k], bot[k]});
      if (r2 > 0) soup.push_back({bot[j], top[j], top[k]});
    }
  }
  if (r1 > 0) soup.push_back(std::vector<Vec3>(bot.rbegin(), bot.rend()));
  if (r2 > 0) soup.push_back(top);
  return Success(IndexSoup(soup));
}

namespace {

// A closed polyhedron wound inside out (faces counter-clockwise seen from outside, against
// OpenSCAD's convention) still encloses one solid, and OpenSCAD 2021.01's CGAL conversion reads
// it as that solid; without this the kernel would take it as the complement. Only a closed,
// consistently wound mesh is turned (anything else is left to the kernel's closedness check).
void OrientOutward(PolyMesh* m) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (const auto& f : m->faces)
    for (size_t i = 0; i < f.size(); ++i) ++directed[{f[i], f[(i + 1) % f.size()]}];
  for (const auto& [e, n] : directed) {
    auto back = directed.find({e.second, e.first});
    if (n != 1 || back == directed.end() || back->second != 1) return;
  }
  double six = 0;  // six times the signed volume (divergence theorem over fan triangles)
  for (const auto& f : m->faces) {
    const Vec3& a = m->vertices[f[0]];
    for (size_t i = 1; i + 1 < f.size(); ++i) {
      const Vec3& b = m->vertices[f[i]];
      const Vec3& c = m->vertices[f[i + 1]];
      six += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
             a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
  }
  if (six < 0)
    for (auto& f : m->faces) std::reverse(f.begin(), f.end());
}

}  // namespace

Result<PolyMesh> Polyhedron(const std::vector<Vec3>& points,
                            const std::vector<std::vector<int64_t>>& faces) {
  for (size_t i = 0; i < points.size(); ++i)
    for (double c : points[i])
      if (!Finite(c))
        return Bad<PolyMesh>("point " + std::to_string(i) + " is not finite");
  Soup soup;
  for (size_t fi = 0; fi < faces.size(); ++fi) {
    const auto& face = faces[fi];
    if (face.size() < 3)
      return Bad<PolyMesh>("face " + std::to_string(fi) + " has " +
                           std::to_string(face.size()) + " vertices (at least 3 needed)");
    std::vector<Vec3> poly;
    for (auto it = face.rbegin(); it != face.rend(); ++it) {
      if (*it < 0 || static_cast<uint64_t>(*it) >= points.size())
        return Bad<PolyMesh>("face " + std::to_string(fi) + " has index " +
                             std::to_string(*it) + ", out of range [0, " +
                             std::to_string(points.size()) + ")");
      poly.push_back(points[*it]);
    }
    soup.push_back(std::move(poly));
  }
  PolyMesh mesh = IndexSoup(soup);
  OrientOutward(&mesh);
  return Success(std::move(mesh));
}

Result<Polygon2d> Square(const Vec2& size, bool center) {
  for (double s : size)
    if (!Finite(s) || s < 0) return Bad<Polygon2d>("size must be finite and >= 0");
  if (size[0] == 0 || size[1] == 0) return Success(Polygon2d{});
  double x1 = 0, y1 = 0, x2 = size[0], y2 = size[1];
  if (center) x1 = -size[0] / 2, y1 = -size[1] / 2, x2 = size[0] / 2, y2 = size[1] / 2;
  Polygon2d p;
  p.outlines.push_back({{{x1, y1}, {x2, y1}, {x2, y2}, {x1, y2}}, true});
  return Success(p);
}

Result<Polygon2d> Circle(double r, const FragmentParams& fp) {
  if (!Finite(r) || r < 0) return Bad<Polygon2d>("radius must be finite and >= 0");
  if (r == 0) return Success(Polygon2d{});
  Result<int> f = Fragments(r, fp);
  if (!f.Ok()) return Bad<Polygon2d>(f.error);
  Polygon2d p;
  p.outlines.push_back({CirclePoints(r, f.value), true});
  return Success(p);
}

Result<Polygon2d> Polygon(const std::vector<Vec2>& points,
                          const std::optional<std::vector<std::vector<int64_t>>>& paths) {
  for (size_t i = 0; i < points.size(); ++i)
    if (!Finite(points[i][0]) || !Finite(points[i][1]))
      return Bad<Polygon2d>("point " + std::to_string(i) + " is not finite");
  Polygon2d raw;
  if (!paths) {
    // Fewer than 3 points (none: points = [] or a list comprehension that made nothing) are
    // an empty shape, silently, as in OpenSCAD 2021.01; so are no paths.
    if (points.size() < 3) return Success(Polygon2d{});
    raw.outlines.push_back({points, true});
  } else {
    for (size_t pi = 0; pi < paths->size(); ++pi) {
      Outline2d o;
      for (int64_t idx : (*paths)[pi]) {
        if (idx < 0 || static_cast<uint64_t>(idx) >= points.size())
          return Bad<Polygon2d>("path " + std::to_string(pi) + " has index " +
                                std::to_string(idx) + ", out of range [0, " +
                                std::to_string(points.size()) + ")");
        o.vertices.push_back(points[idx]);
      }
      raw.outlines.push_back(std::move(o));
    }
    if (raw.outlines.empty()) return Success(Polygon2d{});
  }
  ClipperLib::Paths cp;
  if (!clip::ToPaths(raw, &cp))
    return Bad<Polygon2d>("coordinates out of range (limit kMaxClipperCoord)");
  return Success(clip::Sanitized(cp));
}

}  // namespace bspcsg::geom
