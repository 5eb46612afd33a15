// build.cpp — mesh → BSP construction by autopartition with the paper's heuristics
// (fewest split faces; a few balanced random levels first) and axis-aligned median splits
// near the top (they bound subtrees so merges stay local).
//
// Leaf rule: a cell child gets a leaf only under a face plane f: with no polygons left in front
// of f the front half-cell is OUT (it touches f's outside), with none behind it is IN. Axis
// splits are used only when both sides keep polygons, so every leaf comes from that rule.
#include <algorithm>
#include <cmath>

#include "internal.h"

namespace bspcsg::kernel {

namespace {
constexpr int kAxisMaxDepth = 16;      // octree-aligned splits at most this deep
constexpr size_t kAxisMinPolys = 64;   // ... and only for cells with at least this many faces
constexpr int kBalancedLevels = 4;     // then this many levels of balanced random splits
constexpr int kCandidates = 5;         // splitting-plane candidates scored per node
constexpr size_t kScoreSample = 48;    // faces sampled to score a candidate

struct Cell {
  int64_t lo[3], hi[3];
};

struct Builder {
  Core& core;
  Heuristic heuristic;
  uint64_t rng;

  double Area(const Poly& p) const {
    double n[3] = {0, 0, 0};
    const double* o = core.verts.Get(p.v[0]).x;
    for (size_t i = 1; i + 1 < p.v.size(); ++i) {
      const double* a = core.verts.Get(p.v[i]).x;
      const double* b = core.verts.Get(p.v[i + 1]).x;
      double u[3] = {a[0] - o[0], a[1] - o[1], a[2] - o[2]};
      double w[3] = {b[0] - o[0], b[1] - o[1], b[2] - o[2]};
      n[0] += u[1] * w[2] - u[2] * w[1];
      n[1] += u[2] * w[0] - u[0] * w[2];
      n[2] += u[0] * w[1] - u[1] * w[0];
    }
    return std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }

  uint64_t Next() {
    rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
    return rng;
  }

  // Scores candidate h on a sample: splits and imbalance.
  void Score(const std::vector<Poly>& polys, HalfSpace h, int* splits, int* front, int* back) {
    *splits = *front = *back = 0;
    size_t n = polys.size();
    size_t step = n > kScoreSample ? n / kScoreSample : 1;
    for (size_t i = 0; i < n; i += step) {
      int dummy;
      switch (ClassifyPoly(polys[i], h, core.verts, &dummy)) {
        case PolySide::kBack: ++*back; break;
        case PolySide::kFront: ++*front; break;
        case PolySide::kSpanning: ++*splits; break;
        case PolySide::kCoplanar: break;
      }
    }
  }

  // Octree-aligned split: the midplane of the cell box (the kernel's box halved at each level,
  // so two solids of one kernel share these planes and their merges stay local). While the
  // faces' bounding box lies on one side of the midplane, the cell shrinks to that half.
  bool AxisSplit(const std::vector<Poly>& polys, Cell* cell, HalfSpace* out, int* axisOut,
                 int64_t* at) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const Poly& p : polys)
      for (VertexId v : p.v) {
        const double* x = core.verts.Get(v).x;
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
      }
    for (int guard = 0; guard < 64; ++guard) {
      int k = 0;
      for (int a = 1; a < 3; ++a)
        if (cell->hi[a] - cell->lo[a] > cell->hi[k] - cell->lo[k]) k = a;
      if (cell->hi[k] - cell->lo[k] < 2) return false;
      int64_t m = cell->lo[k] + (cell->hi[k] - cell->lo[k]) / 2;
      if (hi[k] <= double(m)) {
        cell->hi[k] = m;
        continue;
      }
      if (lo[k] >= double(m)) {
        cell->lo[k] = m;
        continue;
      }
      int64_t n[3] = {0, 0, 0};
      n[k] = 1;
      *out = core.planes.Intern(n, -exact::Int128(m));
      *axisOut = k;
      *at = m;
      return true;
    }
    return false;
  }

  HalfSpace FaceSplit(const std::vector<Poly>& polys, bool balanced) {
    HalfSpace best = polys[0].support;
    double bestScore = 1e300;
    int cands = std::min<int>(kCandidates, int(polys.size()));
    for (int c = 0; c < cands; ++c) {
      const Poly& p = polys[polys.size() <= size_t(kCandidates) ? c : Next() % polys.size()];
      int s, f, b;
      Score(polys, p.support, &s, &f, &b);
      double score = balanced ? std::abs(f - b) + 0.5 * s : s * 4.0 + 0.25 * std::abs(f - b);
      if (score < bestScore) bestScore = score, best = p.support;
    }
    return best;
  }

  NodeId Build(std::vector<Poly>& polys, int depth, Cell cell, bool allowAxis = true) {
    HalfSpace h;
    bool axis = false;
    int axisK = 0;
    int64_t axisAt = 0;
    if (allowAxis && heuristic == Heuristic::kAxisBalanced && depth < kAxisMaxDepth &&
        polys.size() >= kAxisMinPolys && AxisSplit(polys, &cell, &h, &axisK, &axisAt)) {
      axis = true;
    } else {
      int balancedUntil = heuristic == Heuristic::kFewestSplits ? 0
                          : heuristic == Heuristic::kBalanced   ? kBalancedLevels
                                                                : kAxisMaxDepth + kBalancedLevels;
      h = FaceSplit(polys, depth < balancedUntil && polys.size() > 8);
    }
    std::vector<Poly> backs, fronts;
    Poly b, f;
    double vote = 0;
    for (Poly& p : polys) {
      switch (SplitPoly(p, h, core.verts, &b, &f)) {
        case PolySide::kBack: backs.push_back(std::move(p)); break;
        case PolySide::kFront: fronts.push_back(std::move(p)); break;
        case PolySide::kSpanning:
          backs.push_back(std::move(b));
          fronts.push_back(std::move(f));
          b = Poly(), f = Poly();
          break;
        case PolySide::kCoplanar:
          // On an axis plane a face goes to the side where its solid is; on a face plane it
          // is consumed by the node, and votes (by area) on which side its solid lies.
          if (axis) (p.support == h ? backs : fronts).push_back(std::move(p));
          else vote += (p.support == h ? 1 : -1) * Area(p);
          break;
      }
    }
    if (axis && (backs.empty() || fronts.empty())) {
      // The sampled score missed: both sides must keep faces. Fall back to a face plane.
      polys = std::move(backs.empty() ? fronts : backs);
      return Build(polys, depth, cell, false);
    }
    polys.clear();
    polys.shrink_to_fit();
    // An empty half-cell touches the faces on h from their outside (front) or inside (back).
    // For a valid mesh all of them agree; snapped slivers that flipped are outvoted by area.
    const bool frontIsOut = vote >= 0;
    Cell backCell = cell, frontCell = cell;
    if (axis) backCell.hi[axisK] = axisAt, frontCell.lo[axisK] = axisAt;
    NodeId in = backs.empty() ? (frontIsOut ? kIn : kOut) : Build(backs, depth + 1, backCell);
    NodeId out = fronts.empty() ? (frontIsOut ? kOut : kIn) : Build(fronts, depth + 1, frontCell);
    return core.nodes.MakeNode(h, in, out);
  }
};
}  // namespace

NodeId BuildBsp(Core& core, std::vector<Poly> polys, Heuristic heuristic, uint64_t seed) {
  if (polys.empty()) return kOut;
  Builder b{core, heuristic, seed | 1};
  Cell cell;
  for (int k = 0; k < 3; ++k) {
    cell.hi[k] = int64_t(-core.planes.Get(PlaneOf(core.box[2 * k])).d);
    cell.lo[k] = int64_t(-core.planes.Get(PlaneOf(core.box[2 * k + 1])).d);
  }
  return b.Build(polys, 0, cell);
}

}  // namespace bspcsg::kernel
