// boundary.cpp — incremental boundary clipping (Naylor et al. 1990, as the paper did).
//
// A fragment f of ∂A is pushed down B's tree with two positions: the node reached by the
// points just in front of f and the one reached by the points just behind it. Away from B's
// planes both move together; on a node plane coplanar with f they part. At the leaves, f keeps
// the pieces where the result differs across it: op(OUT, B_front) != op(IN, B_back), flipped
// when the result is inside in front. ∂B against A likewise, except that pieces where A itself
// changes across them lie on ∂A too and are dropped: A's copy of the face is the one kept, so
// coincident faces yield exactly one face.
#include <algorithm>
#include <cmath>

#include "internal.h"

namespace bspcsg::kernel {

namespace {
// What becomes of a (piece of a) fragment: dropped, kept as is, kept reversed, or split into
// pieces with different fates (those already emitted).
enum class Fate : uint8_t { kDrop, kKeep, kKeepFlipped, kMixed };

// The other solid's tree: the arena's, or one built on demand (LazyBsp).
struct ArenaTree {
  const NodeArena& nodes;
  Node Get(NodeId n) const { return nodes.Get(n); }
  const Node* Peek(NodeId n) const { return &nodes.Get(n); }
};

template <class Tree>
struct Clipper {
  Core& core;
  Tree& tree;
  OpTable op;
  bool facesAreA;
  std::vector<Poly>* out;

  Fate AtLeaf(NodeId vFront, NodeId vBack) const {
    NodeId rFront, rBack;
    if (facesAreA) {
      rFront = Apply(op, kOut, vFront);
      rBack = Apply(op, kIn, vBack);
    } else {
      if (vFront != vBack) return Fate::kDrop;  // on ∂A as well: A's fragment represents it
      rFront = Apply(op, vFront, kOut);
      rBack = Apply(op, vBack, kIn);
    }
    if (rFront == rBack) return Fate::kDrop;
    return rBack == kOut ? Fate::kKeepFlipped : Fate::kKeep;
  }

  void Emit(Poly&& f, Fate fate) {
    if (fate != Fate::kKeep && fate != Fate::kKeepFlipped) return;
    if (fate == Fate::kKeepFlipped) FlipPoly(&f);
    out->push_back(std::move(f));
  }

  // The two-sided descent of DescendTwoSided, but a split whose two pieces meet the same fate
  // reports that fate and leaves the emitting to the caller: a face that B's planes cut while
  // all of it stays in the result is emitted whole, not as the pieces the planes made (most
  // splits of a boundary happen away from the other solid). The pieces' vertices on the
  // splitting planes are not lost: assembly splits edges at vertices lying on them.
  // From its second node on, a fragment tests its box first (PolyBox); from its first when
  // the caller has its box already (`known`, widened).
  Fate Clip(const Poly& f, NodeId nf, NodeId nb, const PolyBox* known = nullptr) {
    PolyBox box;
    if (known) box = *known;
    bool haveBox = known != nullptr;
    int nodes = 0;
    for (;;) {
      NodeId n = !IsLeaf(nf) ? nf : nb;
      if (IsLeaf(n)) return AtLeaf(nf, nb);
      const Node N = tree.Get(n);
      if (PlaneOf(f.support) == N.plane) {  // coplanar: the two sides part here
        if (nf == n) nf = IsFlipped(f.support) ? N.below : N.above;
        if (nb == n) nb = IsFlipped(f.support) ? N.above : N.below;
        continue;
      }
      Poly back, front;
      PolySide side = PolySide::kSpanning;  // not known yet
      if (!haveBox && ++nodes == 2) box.Of(core.verts, f), haveBox = true;
      if (haveBox) side = box.Side(core.planes, N.plane << 1);
      if (side == PolySide::kSpanning) side = SplitPoly(f, N.plane << 1, core.verts, &back, &front);
      auto step = [&](NodeId cur, NodeId child) { return cur == n ? child : cur; };
      if (side == PolySide::kBack) {
        nf = step(nf, N.below), nb = step(nb, N.below);
        continue;
      }
      if (side == PolySide::kFront) {
        nf = step(nf, N.above), nb = step(nb, N.above);
        continue;
      }
      Fate fb = Clip(back, step(nf, N.below), step(nb, N.below));
      Fate ff = Clip(front, step(nf, N.above), step(nb, N.above));
      if (fb == ff) return fb;
      Emit(std::move(back), fb);
      Emit(std::move(front), ff);
      return Fate::kMixed;
    }
  }
};
}  // namespace

namespace {
template <class Tree>
void Clip(Core& core, const std::vector<Poly>& faces, Tree& tree, NodeId other, OpTable op,
          bool facesAreA, std::vector<Poly>* out, const double* otherLo, const double* otherHi,
          const BoxedTree* boxed) {
  Clipper<Tree> c{core, tree, op, facesAreA, out};
  const Fate away = c.AtLeaf(kOut, kOut);  // a face where the other solid is not
  for (const Poly& f : faces) {
    bool apart = false, within = boxed != nullptr;
    // Set when the boxes are compared; the descent then starts with it.
    PolyBox box;
    if (otherLo || boxed) {  // the face's box against the other's (by a margin, so exactly)
      box.Enclose(core.verts, f);
      const double *lo = box.lo, *hi = box.hi;
      for (int k = 0; k < 3; ++k) {
        if (otherLo) apart |= hi[k] < otherLo[k] - kBoxMargin || lo[k] > otherHi[k] + kBoxMargin;
        if (boxed)
          within = within && lo[k] > double(boxed->lo[k]) + kBoxMargin &&
                   hi[k] < double(boxed->hi[k]) - kBoxMargin;
      }
      box.Widen();
    }
    const NodeId start = within ? boxed->inner : other;
    Fate fate = apart ? away : c.Clip(f, start, start, otherLo || boxed ? &box : nullptr);
    if (fate == Fate::kKeep || fate == Fate::kKeepFlipped) c.Emit(Poly(f), fate);
  }
}
}  // namespace

void ClipBoundary(Core& core, const std::vector<Poly>& faces, NodeId other, OpTable op,
                  bool facesAreA, std::vector<Poly>* out, const double* otherLo,
                  const double* otherHi, const BoxedTree* boxed) {
  ArenaTree tree{core.nodes};
  Clip(core, faces, tree, other, op, facesAreA, out, otherLo, otherHi, boxed);
}

void ClipBoundary(Core& core, const std::vector<Poly>& faces, LazyBsp& tree, NodeId other,
                  OpTable op, bool facesAreA, std::vector<Poly>* out, const double* otherLo,
                  const double* otherHi, const BoxedTree* boxed) {
  Clip(core, faces, tree, other, op, facesAreA, out, otherLo, otherHi, boxed);
}

bool BoundaryMatchesTree(Core& core, const std::vector<Poly>& faces, NodeId root) {
  // Same descent, no output: false as soon as a piece of a face does not separate OUT in front
  // from IN behind (the face's solid and the tree disagree there).
  auto consistent = [](Poly&&, NodeId vFront, NodeId vBack) {
    return vFront == kOut && vBack == kIn;
  };
  for (const Poly& f : faces)
    if (!DescendTwoSided(core, f, root, root, consistent)) return false;
  return true;
}

namespace {
// The centroid check over any tree: a descent that reaches a node Peek does not know (a
// pending node of a LazyBsp) gives no verdict.
template <class Tree>
bool CentroidsMatch(const Core& core, const std::vector<Poly>& faces, const Tree& tree, NodeId root,
                    const int64_t* lo, const int64_t* hi) {
  for (const Poly& f : faces) {
    // 3 × the centroid of the first three vertices, when they are grid points: an integer
    // point (|x| < 3 · 2^25) on the face, exact against any plane in 128 bits.
    if (f.v.size() < 3) continue;
    const Vertex &A = core.verts.Get(f.v[0]), &B = core.verts.Get(f.v[1]),
                 &C = core.verts.Get(f.v[2]);
    if (!A.isGrid || !B.isGrid || !C.isGrid) continue;
    exact::Int128 p[3];
    for (int k = 0; k < 3; ++k) p[k] = exact::Int128(A.grid[k]) + B.grid[k] + C.grid[k];
    bool inBox = true;
    for (int k = 0; lo && k < 3; ++k)
      inBox = inBox && p[k] > 3 * exact::Int128(lo[k]) && p[k] < 3 * exact::Int128(hi[k]);
    if (!inBox) continue;
    const double pf[3] = {double(p[0]), double(p[1]), double(p[2])};  // exact: |p| < 2^27
    NodeId nf = root, nb = root;
    bool known = true;
    while (known) {
      NodeId n = !IsLeaf(nf) ? nf : nb;
      if (IsLeaf(n)) break;
      const Node* node = tree.Peek(n);
      if (!node) break;
      const Node& N = *node;
      if (PlaneOf(f.support) == N.plane) {
        if (nf == n) nf = IsFlipped(f.support) ? N.below : N.above;
        if (nb == n) nb = IsFlipped(f.support) ? N.above : N.below;
        continue;
      }
      const Plane& P = core.planes.Get(N.plane);
      // Float filter first (p is exact in doubles, n too; d and every operation round by at
      // most eps relative: 10 eps of the terms' magnitudes bounds the error), then 128 bits.
      const double t0 = P.fn[0] * pf[0], t1 = P.fn[1] * pf[1], t2 = P.fn[2] * pf[2],
                   t3 = 3 * P.fd;
      const double fv = (t0 + t1) + (t2 + t3);
      const double err = 10 * exact::kUnitRoundoff *
                         (std::fabs(t0) + std::fabs(t1) + std::fabs(t2) + std::fabs(t3));
      int sign;
      if (fv > err) {
        sign = 1;
      } else if (fv < -err) {
        sign = -1;
      } else {
        exact::Int128 v = P.n[0] * p[0] + P.n[1] * p[1] + P.n[2] * p[2] + 3 * P.d;
        sign = v < 0 ? -1 : (v > 0 ? 1 : 0);
      }
      if (sign == 0) known = false;  // the point lies on another plane: no verdict from it
      NodeId child = sign < 0 ? N.below : N.above;
      if (nf == n) nf = child;
      if (nb == n) nb = child;
    }
    if (known && IsLeaf(nf) && IsLeaf(nb) && !(nf == kOut && nb == kIn)) return false;
  }
  return true;
}
}  // namespace

bool CentroidsMatchTree(const Core& core, const std::vector<Poly>& faces, NodeId root) {
  return CentroidsMatch(core, faces, ArenaTree{core.nodes}, root, nullptr, nullptr);
}

bool ConsumedMatchTree(const Core& core, const LazyBsp& tree, const int64_t* lo,
                       const int64_t* hi) {
  return CentroidsMatch(core, tree.Consumed(), tree, tree.Root(), lo, hi);
}

}  // namespace bspcsg::kernel
