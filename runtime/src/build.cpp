// build.cpp — mesh → BSP construction by autopartition with the paper's heuristics
// (fewest split faces; a few balanced random levels first) and the default: axis-aligned
// median splits near the top (they bound subtrees so merges stay local), then a random face.
//
// Leaf rule: a cell child gets a leaf only under a face plane f: with no polygons left in front
// of f the front half-cell is OUT (it touches f's outside), with none behind it is IN. Axis
// splits are used only when both sides keep polygons, so every leaf comes from that rule.
#include <algorithm>
#include <cmath>

#include "internal.h"

namespace bspcsg::kernel {

namespace {
constexpr int kAxisMaxDepth = 24;      // axis-aligned median splits at most this deep
constexpr size_t kAxisMinPolys = 24;   // ... and only for cells with at least this many faces
constexpr int kBalancedLevels = 4;     // then this many levels of balanced random splits
constexpr int kCandidates = 6;         // splitting-plane candidates scored per node (paper's
                                       // heuristics; under axis splits one random face does
                                       // better: scoring cost more than it saved, measured)
constexpr size_t kScoreSample = 160;   // faces sampled to score a candidate
constexpr size_t kPoolLists = 8;       // spent face lists kept for reuse ...
constexpr size_t kPoolMaxFaces = 4096; // ... when they hold at most this many faces

struct Builder {
  Builder(Core& c, Heuristic h, uint64_t seed, double s)
      : core(c), heuristic(h), rng(seed), splinter(s) {}
  Core& core;
  Heuristic heuristic;
  uint64_t rng;

  double splinter;  // grid steps (0: off)

  bool Splinter(const Poly& p, const Plane& H) const {
    for (VertexId v : p.v) {
      const double* x = core.verts.Get(v).x;
      if (std::fabs(H.un[0] * x[0] + H.un[1] * x[1] + H.un[2] * x[2] + H.ud) > splinter)
        return false;
    }
    return true;
  }

  // Under `splinter` grid steps high (twice the area over the longest edge): a sliver.
  bool Sliver(const Poly& p) const {
    double longest = 0;
    for (size_t i = 0; i < p.v.size(); ++i) {
      const double* a = core.verts.Get(p.v[i]).x;
      const double* b = core.verts.Get(p.v[(i + 1) % p.v.size()]).x;
      longest = std::max(longest, std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]));
    }
    return Area(p) < splinter * longest;
  }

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

  // Spent face lists keep their storage for the next node's: a node's two lists are reserved
  // at its face count (no regrowth moves), and allocating them fresh was a fifth of a build.
  std::vector<std::vector<Poly>> pool;
  std::vector<Poly> Take(size_t n) {
    std::vector<Poly> v;
    if (!pool.empty()) v = std::move(pool.back()), pool.pop_back();
    v.reserve(n);
    return v;
  }
  void Give(std::vector<Poly>&& v) {
    v.clear();
    if (pool.size() < kPoolLists && v.capacity() <= kPoolMaxFaces) pool.push_back(std::move(v));
    else std::vector<Poly>().swap(v);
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

  std::vector<double> cent;  // AxisSplit's face centroids along one axis (reused)

  // Sides of vertices against the current node's plane: a vertex is shared by ~6 faces of a
  // cell, so each is classified once per node. Entry (stamp << 2) | (side + 1); a new stamp
  // per node invalidates every entry at once.
  // The cache is the core's (Core::sideCache), shared by every builder on it: a lazy tree per
  // operand each with its own vertex-indexed cache cost 4 bytes x vertices x trees.
  std::vector<int8_t> sideBuf;

  void NextStamp() {
    uint32_t& stamp = core.sideStamp;
    if (++stamp == (1u << 30)) std::fill(core.sideCache.begin(), core.sideCache.end(), 0), stamp = 1;
  }
  const int8_t* Sides(const Poly& p, HalfSpace h) {
    const size_t n = p.v.size();
    if (sideBuf.size() < n) sideBuf.resize(n);
    std::vector<uint32_t>& cache = core.sideCache;
    if (cache.size() < core.verts.Size()) cache.resize(core.verts.Size() * 3 / 2 + 64, 0);
    const uint32_t stamp = core.sideStamp;
    for (size_t i = 0; i < n; ++i) {
      uint32_t& c = cache[p.v[i]];
      if ((c >> 2) != stamp) c = (stamp << 2) | uint32_t(core.verts.Side(h, p.v[i]) + 1);
      sideBuf[i] = int8_t(int(c & 3) - 1);
    }
    return sideBuf.data();
  }

  bool AxisSplit(const std::vector<Poly>& polys, HalfSpace* out) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const Poly& p : polys)
      for (VertexId v : p.v) {
        const double* x = core.verts.Get(v).x;
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
      }
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int a, int b) { return hi[a] - lo[a] > hi[b] - lo[b]; });
    for (int k : order) {
      // Centroids along axis k only (most cells split on their longest axis).
      auto& c = cent;
      c.clear();
      for (const Poly& p : polys) {
        double sum = 0;
        for (VertexId v : p.v) sum += core.verts.Get(v).x[k];
        c.push_back(sum / double(p.v.size()));
      }
      std::nth_element(c.begin(), c.begin() + c.size() / 2, c.end());
      double m = std::floor(c[c.size() / 2]);
      if (!(m > lo[k] && m < hi[k])) m = std::floor((lo[k] + hi[k]) / 2);
      if (!(m > lo[k] && m < hi[k])) continue;
      // lo < m < hi: the faces reaching lo and hi keep pieces on both sides (up to the
      // rounding of the positions; Build falls back to a face plane if a side is left empty).
      int64_t n[3] = {0, 0, 0};
      n[k] = 1;
      *out = core.planes.Intern(n, -exact::Int128(int64_t(m)));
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

  // One node's step: its plane h, the faces behind and in front of it, and whether the empty
  // half-cell in front is OUT. `consumed` (if given) receives the faces lying on h the same way
  // round (the ones the node stands for).
  struct Step {
    HalfSpace h;
    std::vector<Poly> backs, fronts;
    bool frontIsOut;
  };
  void Partition(std::vector<Poly>& polys, int depth, bool allowAxis, Step* st,
                 std::vector<Poly>* consumed) {
    HalfSpace h;
    bool axis = false;
    if (allowAxis && heuristic == Heuristic::kAxisBalanced && depth < kAxisMaxDepth &&
        polys.size() >= kAxisMinPolys && AxisSplit(polys, &h)) {
      axis = true;
    } else if (heuristic == Heuristic::kAxisBalanced) {
      h = polys[Next() % polys.size()].support;  // a random face (see kCandidates)
    } else {
      const int balancedUntil = heuristic == Heuristic::kBalanced ? kBalancedLevels : 0;
      h = FaceSplit(polys, depth < balancedUntil && polys.size() > 8);
    }
    std::vector<Poly> backs = Take(polys.size()), fronts = Take(polys.size());
    Poly b, f;
    double vote = 0;
    const Plane& H = core.planes.Get(PlaneOf(h));
    const double hs = IsFlipped(h) ? -1 : 1;
    // A piece within `splinter` grid steps of h all along is a snapped face crumpled across
    // h: h's face as far as the grid can tell, consumed by the node and voting like one.
    auto keep = [&](Poly&& p, std::vector<Poly>& side) {
      if (axis || splinter <= 0 || !Splinter(p, H)) {
        side.push_back(std::move(p));
        return;
      }
      const Plane& S = core.planes.Get(PlaneOf(p.support));
      double dot = (IsFlipped(p.support) ? -1 : 1) * hs *
                   (S.un[0] * H.un[0] + S.un[1] * H.un[1] + S.un[2] * H.un[2]);
      vote += (dot >= 0 ? 1 : -1) * Area(p);
    };
    NextStamp();
    for (Poly& p : polys) {
      const PolySide side = PlaneOf(p.support) == PlaneOf(h)
                                ? PolySide::kCoplanar
                                : SplitPolySided(p, h, core.verts, Sides(p, h), &b, &f);
      switch (side) {
        case PolySide::kBack: keep(std::move(p), backs); break;
        case PolySide::kFront: keep(std::move(p), fronts); break;
        case PolySide::kSpanning:
          keep(std::move(b), backs);
          keep(std::move(f), fronts);
          b = Poly(), f = Poly();
          break;
        case PolySide::kCoplanar: {
          const bool same = p.support == h;
          if (splinter > 0 && Sliver(p)) {  // snapped fold artefact: consumed, outvoted
            vote += (same ? 1 : -1) * Area(p);
          } else if (axis) {  // to the side where its solid is
            (same ? backs : fronts).push_back(std::move(p));
          } else if (same) {  // consumed by the node; votes (by area) for its solid's side
            vote += Area(p);
            if (consumed) consumed->push_back(std::move(p));
          } else if (splinter > 0) {
            vote -= Area(p);  // snapped: an opposite face may be an artefact too; outvoted
          } else {
            // A sheet of a solid touching h from the other side: to that side, where it labels
            // the cells next to it (consumed here, it would cancel the other faces' vote).
            fronts.push_back(std::move(p));
          }
          break;
        }
      }
    }
    if (axis && (backs.empty() || fronts.empty())) {
      // The sampled score missed: both sides must keep faces. Fall back to a face plane.
      polys = std::move(backs.empty() ? fronts : backs);
      Give(std::move(backs.empty() ? backs : fronts));
      Partition(polys, depth, false, st, consumed);
      return;
    }
    Give(std::move(polys));
    // An empty half-cell touches the faces consumed on h from their inside (back); snapped
    // slivers that flipped are outvoted by area.
    st->h = h;
    st->frontIsOut = vote >= 0;
    st->backs = std::move(backs);
    st->fronts = std::move(fronts);
  }

  NodeId Build(std::vector<Poly>& polys, int depth) {
    Step st;
    Partition(polys, depth, true, &st, nullptr);
    NodeId in = st.frontIsOut ? kIn : kOut, out = st.frontIsOut ? kOut : kIn;
    if (st.backs.empty())
      Give(std::move(st.backs));
    else
      in = Build(st.backs, depth + 1);
    if (st.fronts.empty())
      Give(std::move(st.fronts));
    else
      out = Build(st.fronts, depth + 1);
    return core.nodes.MakeNode(st.h, in, out);
  }
};
}  // namespace

NodeId BuildBsp(Core& core, std::vector<Poly> polys, Heuristic heuristic, uint64_t seed,
                double splinter) {
  if (polys.empty()) return kOut;
  Builder b(core, heuristic, seed | 1, splinter);
  return b.Build(polys, 0);
}

// LazyBsp: nodes[n] is final once pending[n].open is false. A node's random stream is its
// own (a mix of its parent's state and its side), so the tree does not depend on the order in
// which the clipping asks for nodes.
struct LazyBsp::Impl {
  struct Open {
    std::vector<Poly> polys;
    int depth = 0;
    uint64_t rng = 0;
    bool open = false;
  };
  Impl(Core& c, Heuristic h, uint64_t seed) : builder(c, h, seed | 1, 0) {}
  Builder builder;
  std::vector<Node> nodes = std::vector<Node>(2);  // 0, 1: the leaves (unused entries)
  std::vector<Open> pending = std::vector<Open>(2);
  std::vector<Poly> consumed;
  NodeId root = kOut;

  // The node (h, in behind h, out in front) in NodeArena's canonical form (its unflipped plane).
  static Node Canonical(HalfSpace h, NodeId in, NodeId out) {
    const bool flip = IsFlipped(h);
    return {PlaneOf(h), flip ? out : in, flip ? in : out, 0};
  }

  static uint64_t Mix(uint64_t x, uint64_t side) {
    x += 0x9E3779B97F4A7C15ull * (side + 1);
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return (x ^ (x >> 31)) | 1;
  }
  NodeId Add(std::vector<Poly>&& polys, int depth, uint64_t rng) {
    const NodeId id = NodeId(nodes.size());
    nodes.push_back({0, kOut, kOut, 0});
    // A side's list is reserved at its parent's face count; a pending node may wait for the
    // whole clipping, so it keeps a list of its own size (an open frontier of reserved lists
    // held 13x its faces on a sphere union) and the big one goes back to the pool.
    if (polys.capacity() > 2 * polys.size() + 16) {
      std::vector<Poly> fitted(std::make_move_iterator(polys.begin()),
                               std::make_move_iterator(polys.end()));
      builder.Give(std::move(polys));
      polys = std::move(fitted);
    }
    pending.push_back({std::move(polys), depth, rng, true});
    return id;
  }
  void Expand(NodeId n) {
    Open o = std::move(pending[n]);
    pending[n].open = false;
    builder.rng = o.rng;
    Builder::Step st;
    builder.Partition(o.polys, o.depth, true, &st, &consumed);
    const uint64_t after = builder.rng;
    auto child = [&](std::vector<Poly>& polys, NodeId leaf, uint64_t side) {
      if (polys.empty()) {
        builder.Give(std::move(polys));
        return leaf;
      }
      return Add(std::move(polys), o.depth + 1, Mix(after, side));
    };
    const NodeId in = child(st.backs, st.frontIsOut ? kIn : kOut, 0);
    const NodeId out = child(st.fronts, st.frontIsOut ? kOut : kIn, 1);
    nodes[n] = Canonical(st.h, in, out);
  }
};

LazyBsp::LazyBsp(Core& core, std::vector<Poly> polys, Heuristic heuristic, uint64_t seed)
    : impl_(std::make_unique<Impl>(core, heuristic, seed)) {
  if (!polys.empty()) impl_->root = impl_->Add(std::move(polys), 0, seed | 1);
}
LazyBsp::~LazyBsp() = default;
NodeId LazyBsp::Root() const { return impl_->root; }
NodeId LazyBsp::Wrap(HalfSpace h, NodeId in, NodeId out) {
  const NodeId id = NodeId(impl_->nodes.size());
  impl_->nodes.push_back(Impl::Canonical(h, in, out));
  impl_->pending.emplace_back();
  return id;
}
Node LazyBsp::Get(NodeId n) {
  if (impl_->pending[n].open) impl_->Expand(n);
  return impl_->nodes[n];
}
const Node* LazyBsp::Peek(NodeId n) const {
  return impl_->pending[n].open ? nullptr : &impl_->nodes[n];
}
const std::vector<Poly>& LazyBsp::Consumed() const { return impl_->consumed; }

}  // namespace bspcsg::kernel
