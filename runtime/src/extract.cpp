// extract.cpp — the boundary of a BSP's IN set from the tree alone (the classic BSP → B-rep
// conversion): each node's plane, cut to the node's cell, is pushed down both of its subtrees
// with the same two-sided descent as boundary clipping; the pieces whose two sides differ are
// the boundary, facing the OUT side. The union of convex cells always has a closed boundary,
// so this is the fallback when the incremental boundary of a solid does not close (it can
// not, when snapping made an input mesh self-intersect). Exact: only SplitPoly and MakeNode
// data are used. Cost: about (uncollapsed tree size) × (depth) polygon splits.
#include <unordered_map>

#include "internal.h"

namespace bspcsg::kernel {

namespace {
struct Extractor {
  Core& core;
  const std::unordered_map<uint32_t, uint32_t>& tags;  // plane → material of a face on it
  std::vector<Poly>* out;
  std::vector<HalfSpace> path;  // half-spaces whose intersection is the current cell

  // h ∩ the kernel's box as a polygon on support h (unflipped), or false if they miss. For a
  // box plane itself (onBox) that is the box's face.
  bool BoxSection(HalfSpace h, Poly* p, bool onBox = false) {
    const Plane& P = core.planes.Get(PlaneOf(h));
    int k = 0;
    for (int a = 1; a < 3; ++a)
      if (std::llabs(P.n[a]) > std::llabs(P.n[k])) k = a;
    const int i = (k + 1) % 3, j = (k + 2) % 3;  // (i, j, k) right-handed
    // box[2a]: x_a <= hi_a, box[2a + 1]: x_a >= lo_a (the box lies behind both).
    const HalfSpace iHi = core.box[2 * i], iLo = core.box[2 * i + 1];
    const HalfSpace jHi = core.box[2 * j], jLo = core.box[2 * j + 1];
    auto corner = [&](HalfSpace a, HalfSpace b) {
      return core.verts.AddIntersection(PlaneOf(h), PlaneOf(a), PlaneOf(b));
    };
    // Counter-clockwise seen from +k: (lo, lo) → (hi, lo) → (hi, hi) → (lo, hi) in (i, j).
    p->support = h;
    auto it = tags.find(PlaneOf(h));
    p->tag = it == tags.end() ? 0 : it->second;
    p->v = {corner(iLo, jLo), corner(iHi, jLo), corner(iHi, jHi), corner(iLo, jHi)};
    p->e = {jLo, iHi, jHi, iLo};
    if (P.n[k] < 0) {  // the normal points to −k: the same cycle is clockwise around it
      p->v = {p->v[0], p->v[3], p->v[2], p->v[1]};
      p->e = {iLo, jHi, iHi, jLo};
    }
    return onBox || (Keep(p, core.box[2 * k]) && Keep(p, core.box[2 * k + 1]));
  }

  // Cuts p to the part behind e; false if nothing with area is left.
  bool Keep(Poly* p, HalfSpace e) {
    Poly back, front;
    switch (SplitPoly(*p, e, core.verts, &back, &front)) {
      case PolySide::kBack: return true;
      case PolySide::kFront: return false;
      case PolySide::kSpanning: *p = std::move(back); return true;
      case PolySide::kCoplanar: return false;
    }
    return false;
  }

  // At a leaf of the descent: keep the pieces whose two sides differ, facing the OUT side.
  bool operator()(Poly&& f, NodeId vFront, NodeId vBack) {
    if (vFront == vBack) return true;
    if (vBack == kOut) FlipPoly(&f);
    out->push_back(std::move(f));
    return true;
  }

  void Walk(NodeId n) {
    if (IsLeaf(n)) return;
    const Node N = core.nodes.Get(n);
    const HalfSpace h = N.plane << 1;
    bool again = false;  // an ancestor on the same plane already produced this part of it
    for (HalfSpace e : path) again |= PlaneOf(e) == N.plane;
    if (!again) {
      Poly p;
      bool alive = BoxSection(h, &p);
      for (size_t i = 0; alive && i < path.size(); ++i) alive = Keep(&p, path[i]);
      if (alive) DescendTwoSided(core, std::move(p), n, n, *this);
    }
    path.push_back(h);  // below: behind h
    Walk(N.below);
    path.back() = Flip(h);
    Walk(N.above);
    path.pop_back();
  }
};
}  // namespace

std::vector<Poly> ExtractBoundary(Core& core, NodeId root, const std::vector<Poly>& hint) {
  std::unordered_map<uint32_t, uint32_t> tags;
  for (const Poly& p : hint) tags.emplace(PlaneOf(p.support), p.tag);
  std::vector<Poly> out;
  Extractor x{core, tags, &out, {}};
  x.Walk(root);
  // Where IN cells reach the box, the box's faces close them (outside the box is OUT).
  for (HalfSpace b : core.box) {
    Poly p;
    x.BoxSection(b & ~1u, &p, true);
    if (IsFlipped(b)) FlipPoly(&p);  // made on the unflipped plane: face out of the box
    DescendTwoSided(core, std::move(p), kOut, root, x);
  }
  return out;
}

}  // namespace bspcsg::kernel
