// geom/polygon2d.cpp — Polygon2d basics (area, affine transform) and the Clipper bridge.
#include "geom/polygon2d.h"

#include <algorithm>
#include <cmath>

#include "geom/clipper_bridge.h"

namespace bspcsg::geom {
namespace clip {

bool ToPath(const Outline2d& outline, bool keepOrientation, ClipperLib::Path* out) {
  out->clear();
  out->reserve(outline.vertices.size());
  for (const Vec2& v : outline.vertices) {
    double x = v[0] * kClipperScale, y = v[1] * kClipperScale;
    if (!std::isfinite(x) || !std::isfinite(y) || std::fabs(x) > kMaxClipperCoord ||
        std::fabs(y) > kMaxClipperCoord)
      return false;
    // OpenSCAD: IntPoint(v * CLIPPER_SCALE) — the double → cInt conversion truncates.
    out->emplace_back(static_cast<ClipperLib::cInt>(x), static_cast<ClipperLib::cInt>(y));
  }
  // "Make sure all polygons point up" (OpenSCAD), unless the shape is already sanitised.
  if (!keepOrientation && !ClipperLib::Orientation(*out)) std::reverse(out->begin(), out->end());
  return true;
}

bool ToPaths(const Polygon2d& poly, ClipperLib::Paths* out) {
  out->clear();
  for (const Outline2d& o : poly.outlines) {
    ClipperLib::Path p;
    if (!ToPath(o, poly.sanitized, &p)) return false;
    out->push_back(std::move(p));
  }
  return true;
}

Polygon2d FromTree(const ClipperLib::PolyTree& tree) {
  Polygon2d result;
  for (const ClipperLib::PolyNode* node = tree.GetFirst(); node; node = node->GetNext()) {
    Outline2d outline;
    outline.positive = ClipperLib::Orientation(node->Contour);
    ClipperLib::Path cleaned;
    ClipperLib::CleanPolygon(node->Contour, cleaned);
    if (cleaned.size() < 3) continue;
    for (const ClipperLib::IntPoint& ip : cleaned)
      outline.vertices.push_back({1.0 * ip.X / kClipperScale, 1.0 * ip.Y / kClipperScale});
    result.outlines.push_back(std::move(outline));
  }
  result.sanitized = true;
  return result;
}

void SanitizeTree(const ClipperLib::Paths& paths, ClipperLib::PolyTree* out) {
  // Inputs went through ToPath (range-checked), so Clipper's range exception cannot fire;
  // guard anyway: a failed sanitise yields an empty shape, as OpenSCAD's "skipping" does.
  try {
    ClipperLib::Clipper clipper;
    clipper.AddPaths(paths, ClipperLib::ptSubject, true);
    clipper.Execute(ClipperLib::ctUnion, *out, ClipperLib::pftEvenOdd);
  } catch (...) {
    out->Clear();
  }
}

bool SanitizedPaths(const Polygon2d& poly, ClipperLib::Paths* out) {
  if (!ToPaths(poly, out)) return false;
  if (!poly.sanitized) {
    ClipperLib::PolyTree tree;
    SanitizeTree(*out, &tree);
    ClipperLib::PolyTreeToPaths(tree, *out);
  }
  return true;
}

namespace {
// x extent of a set of paths; lo > hi when it has no points.
std::pair<ClipperLib::cInt, ClipperLib::cInt> XExtent(const ClipperLib::Path* begin,
                                                      const ClipperLib::Path* end) {
  std::pair<ClipperLib::cInt, ClipperLib::cInt> e{1, 0};
  bool any = false;
  for (const ClipperLib::Path* path = begin; path != end; ++path)
    for (const ClipperLib::IntPoint& pt : *path) {
      e.first = any ? std::min(e.first, pt.X) : pt.X;
      e.second = any ? std::max(e.second, pt.X) : pt.X;
      any = true;
    }
  return e;
}

// Indices of the items grouped by touching x extents (transitively): items of different
// groups cannot overlap. Empty items are left out; each group in input order, the groups in
// the order of their first item (deterministic).
std::vector<std::vector<size_t>> TouchingGroups(
    const std::vector<std::pair<ClipperLib::cInt, ClipperLib::cInt>>& extents) {
  std::vector<size_t> order;
  for (size_t i = 0; i < extents.size(); ++i)
    if (extents[i].first <= extents[i].second) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return extents[a].first != extents[b].first ? extents[a].first < extents[b].first : a < b;
  });
  std::vector<std::vector<size_t>> groups;
  ClipperLib::cInt groupHi = 0;
  for (size_t i : order) {
    if (groups.empty() || extents[i].first > groupHi) {
      groups.emplace_back();
      groupHi = extents[i].second;
    }
    groups.back().push_back(i);
    groupHi = std::max(groupHi, extents[i].second);
  }
  for (auto& g : groups) std::sort(g.begin(), g.end());
  std::sort(groups.begin(), groups.end(),
            [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return groups;
}

void Append(Polygon2d&& part, Polygon2d* out) {
  for (Outline2d& o : part.outlines) out->outlines.push_back(std::move(o));
}
}  // namespace

Polygon2d UnionPaths(const std::vector<ClipperLib::Paths>& inputs) {
  auto run = [&](const std::vector<size_t>& items, Polygon2d* out) {
    ClipperLib::Clipper clipper;
    for (size_t k = 0; k < items.size(); ++k)
      clipper.AddPaths(inputs[items[k]], k == 0 ? ClipperLib::ptSubject : ClipperLib::ptClip,
                       true);
    ClipperLib::PolyTree tree;
    clipper.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    Append(FromTree(tree), out);
  };
  Polygon2d result;
  result.sanitized = true;
  if (inputs.size() <= kMinClusteredUnion) {
    std::vector<size_t> all(inputs.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = i;
    run(all, &result);
    return result;
  }
  std::vector<std::pair<ClipperLib::cInt, ClipperLib::cInt>> extents;
  for (const ClipperLib::Paths& p : inputs)
    extents.push_back(XExtent(p.data(), p.data() + p.size()));
  for (const auto& g : TouchingGroups(extents)) run(g, &result);
  return result;
}

Polygon2d Sanitized(const ClipperLib::Paths& paths) {
  auto run = [](const ClipperLib::Paths& group, Polygon2d* out) {
    ClipperLib::PolyTree tree;
    SanitizeTree(group, &tree);
    Append(FromTree(tree), out);
  };
  Polygon2d result;
  result.sanitized = true;
  if (paths.size() <= kMinClusteredUnion) {
    run(paths, &result);
    return result;
  }
  std::vector<std::pair<ClipperLib::cInt, ClipperLib::cInt>> extents;
  for (const ClipperLib::Path& p : paths) extents.push_back(XExtent(&p, &p + 1));
  ClipperLib::Paths group;
  for (const auto& g : TouchingGroups(extents)) {
    group.clear();
    for (size_t i : g) group.push_back(paths[i]);
    run(group, &result);
  }
  return result;
}

}  // namespace clip

double SignedArea(const Outline2d& o) {
  double a = 0;
  size_t n = o.vertices.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& p = o.vertices[i];
    const Vec2& q = o.vertices[(i + 1) % n];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return a / 2;
}

double SignedArea(const Polygon2d& poly) {
  double a = 0;
  for (const Outline2d& o : poly.outlines) a += SignedArea(o);
  return a;
}

Result<Polygon2d> Transform(const Polygon2d& poly, const Affine2& m) {
  double det = m.a * m.d - m.b * m.c;
  for (double v : {m.a, m.b, m.c, m.d, m.tx, m.ty})
    if (!std::isfinite(v)) return Result<Polygon2d>::Fail("non-finite 2D transform");
  Polygon2d out;
  if (det == 0) return Success(out);
  out = poly;
  for (Outline2d& o : out.outlines)
    for (Vec2& v : o.vertices) {
      Vec2 p = v;
      v = {m.a * p[0] + m.b * p[1] + m.tx, m.c * p[0] + m.d * p[1] + m.ty};
    }
  if (det < 0) {
    // Mirroring flips orientation; OpenSCAD re-sanitises (quantises) the result.
    ClipperLib::Paths paths;
    out.sanitized = false;
    if (!clip::ToPaths(out, &paths))
      return Result<Polygon2d>::Fail("2D coordinates out of range (limit kMaxClipperCoord)");
    return Success(clip::Sanitized(paths));
  }
  return Success(out);
}

}  // namespace bspcsg::geom
